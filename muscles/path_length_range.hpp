// The range of every muscle segment's path length over a set of poses: what the working-range
// rule (working_range.hpp) needs, gathered the same way by the model generator's stage 2
// (`girdle model reference-lengths`) and by `girdle subject fit`.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/path_state.hpp"
#include "multibody/workspace.hpp"
#include "muscles/musculoskeletal_model.hpp"

namespace girdle {

class PathLengthRange {
 public:
  /// Keeps a reference to `model`, which must outlive this object.
  explicit PathLengthRange(const MusculoskeletalModel& model);
  /// Widens every segment's range by its path length (wrap included) at the pose q.
  void add(const Eigen::VectorXd& q);
  /// +∞ / −∞ while no pose was added.
  double min(int segment) const { return lo_[static_cast<std::size_t>(segment)]; }
  double max(int segment) const { return hi_[static_cast<std::size_t>(segment)]; }
  int poses() const { return poses_; }

 private:
  const MusculoskeletalModel& model_;
  Workspace ws_;
  std::vector<PathState> states_;
  std::vector<double> lo_, hi_;
  int poses_ = 0;
};

}  // namespace girdle
