#include "muscles/moment_arms.hpp"

#include "geometry/path_evaluation.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"

namespace girdle {

Eigen::MatrixXd momentArms(const std::vector<PathState>& states, const Eigen::MatrixXd& tangents, int body_count) {
  Eigen::MatrixXd r(static_cast<Eigen::Index>(states.size()), tangents.cols());
  for (std::size_t i = 0; i < states.size(); ++i)
    r.row(static_cast<Eigen::Index>(i)) = -(lengthGradient(states[i], body_count).transpose() * tangents);
  return r;
}

std::vector<Eigen::MatrixXd> momentArmsAlong(const MusculoskeletalModel& model,
                                             const GeneralisedCoordinates& coordinates, const Eigen::MatrixXd& q) {
  const Model& skel = model.skeleton();
  std::vector<Eigen::MatrixXd> out(static_cast<std::size_t>(coordinates.count()),
                                   Eigen::MatrixXd(model.segmentCount(), q.cols()));
  Workspace ws(skel);
  std::vector<PathState> states;
  for (Eigen::Index k = 0; k < q.cols(); ++k) {
    setPositions(skel, ws, q.col(k));
    evaluateMusclePaths(model, ws.frames, states);
    const Eigen::MatrixXd r = momentArms(states, coordinates.tangents(q.col(k)), skel.bodyCount());
    for (int c = 0; c < coordinates.count(); ++c) out[static_cast<std::size_t>(c)].col(k) = r.col(c);
  }
  return out;
}

MomentArmTable momentArmTable(const MusculoskeletalModel& model, const GeneralisedCoordinates& coordinates,
                              const std::vector<Eigen::MatrixXd>& arms) {
  MomentArmTable t;
  const int n = model.segmentCount();
  const Eigen::Index frames = arms.empty() ? 0 : arms.front().cols();
  t.values.resize(static_cast<Eigen::Index>(n) * coordinates.count(), frames);
  for (int c = 0; c < coordinates.count(); ++c)
    for (int i = 0; i < n; ++i) {
      t.labels.push_back(model.segment(i).name + "_" + coordinates.names()[static_cast<std::size_t>(c)]);
      t.values.row(static_cast<Eigen::Index>(c) * n + i) = arms[static_cast<std::size_t>(c)].row(i);
    }
  return t;
}

}  // namespace girdle
