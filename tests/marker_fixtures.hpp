// Landmark trajectories made from a model's poses: the synthetic marker files of the
// landmark-driven motion tests.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "motion/measured_input.hpp"
#include "motion/motion.hpp"
#include "multibody/model.hpp"

namespace girdle::test {

/// The landmarks (body, name) of `model` at the poses of `m`, in a laboratory frame
/// p_lab = R_lab p + o_lab (default: the model's global frame). A landmark named HUC is written
/// as the marker EJC (the elbow centre's ISB name).
inline motion::MarkerTable landmarkTable(const Model& model, const motion::Motion& m,
                                         const std::vector<std::pair<std::string, std::string>>& lm,
                                         const std::string& source = "synthetic.trc",
                                         const Mat3& R_lab = Mat3::Identity(), const Vec3& o_lab = Vec3::Zero()) {
  motion::MarkerTable t;
  t.source = source;
  t.time = m.time;
  t.xyz.resize(m.frames(), 3 * static_cast<Eigen::Index>(lm.size()));
  for (std::size_t j = 0; j < lm.size(); ++j) {
    t.markers.push_back(lm[j].second == "HUC" ? "EJC" : lm[j].second);
    const int b = *model.findBody(lm[j].first);
    const Vec3 s = model.landmarks()[*model.findLandmark(lm[j].first, lm[j].second)].p_BL_B;
    for (int k = 0; k < m.frames(); ++k) {
      const Eigen::VectorXd q = m.q.col(k);
      const Vec3 p = q.segment<3>(7 * b) + rotationMatrix(q.segment<4>(7 * b + 3)) * s;
      t.xyz.row(k).segment<3>(3 * static_cast<Eigen::Index>(j)) = (R_lab * p + o_lab).transpose();
    }
  }
  for (int k = 0; k < m.frames(); ++k) {
    t.data_rows.push_back(k + 1);
    t.lines.push_back(k + 6);
  }
  return t;
}

}  // namespace girdle::test
