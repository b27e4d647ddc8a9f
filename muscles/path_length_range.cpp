#include "muscles/path_length_range.hpp"

#include <algorithm>
#include <limits>

#include "multibody/assembly.hpp"

namespace girdle {

PathLengthRange::PathLengthRange(const MusculoskeletalModel& model)
    : model_(model),
      ws_(model.skeleton()),
      lo_(static_cast<std::size_t>(model.segmentCount()), std::numeric_limits<double>::infinity()),
      hi_(static_cast<std::size_t>(model.segmentCount()), -std::numeric_limits<double>::infinity()) {}

void PathLengthRange::add(const Eigen::VectorXd& q) {
  setPositions(model_.skeleton(), ws_, q);
  evaluateMusclePaths(model_, ws_.frames, states_);
  for (std::size_t i = 0; i < lo_.size(); ++i) {
    lo_[i] = std::min(lo_[i], states_[i].length);
    hi_[i] = std::max(hi_[i], states_[i].length);
  }
  ++poses_;
}

}  // namespace girdle
