#include "motion/elbow_range.hpp"

#include <array>
#include <sstream>
#include <vector>

#include "motion/euler_angles.hpp"
#include "motion/shoulder_kinematics.hpp"
#include "multibody/kinematic_analysis.hpp"
#include "multibody/workspace.hpp"

namespace girdle::motion {

Motion elbowRangeMotion(const Model& model, const Eigen::VectorXd& shoulder_pose) {
  // The shoulder stays exactly at the given pose, so that only the elbow and forearm muscles
  // (and the biarticular ones) see new lengths.
  const ShoulderKinematics sk(model);
  Workspace ws(model);
  const AngleVector start = sk.angles(shoulder_pose);
  const double elbow_ref = degrees(start[kElbowFlexion]);
  const double forearm_ref = degrees(start[kForearmRotation]);
  // Elbow 0 -> 120 deg (full extension to the functional range of Morrey et al. 1981; the
  // brachialis cannot stay within the window of l~ over more) at the reference forearm, then
  // the forearm over +-50 deg (the functional pronation and supination of Morrey et al.) at the
  // reference elbow, 2 deg a frame.
  std::vector<std::array<double, 2>> rows;
  for (double e = 0.0; e <= 120.0 + 1e-9; e += 2.0) rows.push_back({e, forearm_ref});
  for (double f = -50.0; f <= 50.0 + 1e-9; f += 2.0) rows.push_back({elbow_ref, forearm_ref + f});
  Motion m;
  m.resize(model, static_cast<int>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const int i = static_cast<int>(k);
    AngleVector a = start;
    a[kElbowFlexion] = radians(rows[k][0]);
    a[kForearmRotation] = radians(rows[k][1]);
    const ProjectionResult p = projectPositions(model, ws, sk.pose(a));
    m.time[i] = 0.1 * static_cast<double>(k);
    m.q.col(i) = p.q;
    m.max_residual_m[i] = p.max_residual;
    m.status[k] = p.converged ? FrameStatus::kOk : FrameStatus::kUnassembled;
    if (!p.converged) m.issues.push_back({i, -1, m.time[i], "", "frame " + std::to_string(i) + ": " + p.message});
  }
  std::ostringstream d;
  d << "elbow range: elbow flexion 0 to 120 deg (forearm " << forearm_ref << " deg), then forearm rotation +-50 deg "
    << "about " << forearm_ref << " deg (elbow " << elbow_ref
    << " deg), 2 deg a frame, the shoulder at the calibration "
    << "motion's first pose";
  m.description = d.str();
  return m;
}

}  // namespace girdle::motion
