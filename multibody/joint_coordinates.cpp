#include "multibody/joint_coordinates.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>

#include "multibody/workspace.hpp"

namespace girdle {

std::optional<int> JointCoordinates::findCoordinate(const std::string& name) const {
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    if (coordinates[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> JointCoordinates::findJoint(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

Eigen::VectorXd JointCoordinates::defaultValues() const {
  Eigen::VectorXd q(static_cast<Eigen::Index>(coordinates.size()));
  for (std::size_t i = 0; i < coordinates.size(); ++i) q[static_cast<Eigen::Index>(i)] = coordinates[i].default_value;
  return q;
}

namespace {

double angleOf(const JointRotation& r, const Eigen::VectorXd& x) {
  return r.coordinate < 0 ? r.offset : r.slope * x[r.coordinate] + r.offset;
}
double rateOf(const JointRotation& r, const Eigen::VectorXd& x) { return r.coordinate < 0 ? 0.0 : r.slope * x[r.coordinate]; }

/// Per rotation i: its axis in F (n_i, after the earlier rotations).
std::vector<Vec3> axesInF(const TreeJoint& j, const Eigen::VectorXd& q) {
  std::vector<Vec3> n;
  Mat3 R = Mat3::Identity();
  for (const JointRotation& r : j.rotations) {
    n.push_back(R * r.axis);
    R = R * Eigen::AngleAxisd(angleOf(r, q), r.axis).toRotationMatrix();
  }
  return n;
}

}  // namespace

Mat3 jointRotation(const TreeJoint& joint, const Eigen::VectorXd& coordinate) {
  Mat3 R = Mat3::Identity();
  for (const JointRotation& r : joint.rotations) R = R * Eigen::AngleAxisd(angleOf(r, coordinate), r.axis).toRotationMatrix();
  return R;
}

CartesianState composeState(const Model& model, const JointCoordinates& joints, const Eigen::VectorXd& x,
                            const Eigen::VectorXd& xd, const Eigen::VectorXd& xdd) {
  const int n = model.bodyCount();
  // Global kinematics per body: rotation, origin, and their first and second derivatives.
  std::vector<Mat3> R(n);
  std::vector<Vec3> r(n), rd(n, Vec3::Zero()), rdd(n, Vec3::Zero()), w(n, Vec3::Zero()), wd(n, Vec3::Zero());
  for (int i = 0; i < n; ++i) {
    R[i] = model.body(i).reference.R_GB;
    r[i] = model.body(i).reference.r_GB_G;
  }
  for (const TreeJoint& j : joints.joints) {
    const bool ground = j.parent == kGround;
    const Mat3 R_P = ground ? Mat3::Identity() : R[j.parent];
    const Vec3 r_P = ground ? Vec3::Zero() : r[j.parent];
    const Vec3 v_P = ground ? Vec3::Zero() : rd[j.parent];
    const Vec3 a_P = ground ? Vec3::Zero() : rdd[j.parent];
    const Vec3 w_P = ground ? Vec3::Zero() : w[j.parent];
    const Vec3 wd_P = ground ? Vec3::Zero() : wd[j.parent];
    const Mat3 R_GF = R_P * j.R_PF;
    // Relative angular velocity and acceleration of M in F, in F: Σ θ̇_i n_i and its
    // derivative, where n_i turns with the earlier rotations (ṅ_i = ω_{<i} × n_i).
    const std::vector<Vec3> nF = axesInF(j, x);
    Vec3 w_rel = Vec3::Zero(), wd_rel = Vec3::Zero();
    for (std::size_t i = 0; i < j.rotations.size(); ++i) {
      const double rate = rateOf(j.rotations[i], xd), acc = rateOf(j.rotations[i], xdd);
      wd_rel += acc * nF[i] + rate * w_rel.cross(nF[i]);
      w_rel += rate * nF[i];
    }
    const int c = j.child;
    R[c] = R_GF * jointRotation(j, x) * j.R_CM.transpose();
    const Vec3 w_rel_G = R_GF * w_rel;
    w[c] = w_P + w_rel_G;
    wd[c] = wd_P + w_P.cross(w_rel_G) + R_GF * wd_rel;
    const Vec3 d_P = R_P * j.s_PF;   // parent origin → joint centre
    const Vec3 d_C = R[c] * j.s_CM;  // child origin → joint centre
    const Vec3 o = r_P + d_P;
    const Vec3 od = v_P + w_P.cross(d_P);
    const Vec3 odd = a_P + wd_P.cross(d_P) + w_P.cross(w_P.cross(d_P));
    r[c] = o - d_C;
    rd[c] = od - w[c].cross(d_C);
    rdd[c] = odd - wd[c].cross(d_C) - w[c].cross(w[c].cross(d_C));
  }
  CartesianState s{Eigen::VectorXd(7 * n), Eigen::VectorXd(6 * n), Eigen::VectorXd(6 * n)};
  for (int i = 0; i < n; ++i) {
    s.q.segment<3>(7 * i) = r[i];
    s.q.segment<4>(7 * i + 3) = eulerParametersFromMatrix(R[i]);
    s.v.segment<3>(6 * i) = rd[i];
    s.v.segment<3>(6 * i + 3) = R[i].transpose() * w[i];
    s.vdot.segment<3>(6 * i) = rdd[i];
    s.vdot.segment<3>(6 * i + 3) = R[i].transpose() * wd[i];  // d/dt (Rᵀω) = Rᵀω̇ (ω × ω = 0)
  }
  return s;
}

Eigen::MatrixXd coordinateDriverRows(const Model& model, const Workspace& ws, const JointCoordinates& joints,
                                     const Eigen::VectorXd& x) {
  const int nc = static_cast<int>(joints.coordinates.size());
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(nc, model.velocityCoordinateCount());
  for (std::size_t ji = 0; ji < joints.joints.size(); ++ji) {
    const TreeJoint& j = joints.joints[ji];
    std::vector<int> coords;
    for (int c = 0; c < nc; ++c)
      if (joints.coordinates[c].joint == static_cast<int>(ji)) coords.push_back(c);
    if (coords.empty()) continue;
    // W: the relative angular velocity in F per unit rate of each coordinate; its
    // pseudo-inverse gives rows with D_c J_c' = δ_cc'.
    const std::vector<Vec3> nF = axesInF(j, x);
    Eigen::MatrixXd W = Eigen::MatrixXd::Zero(3, static_cast<Eigen::Index>(coords.size()));
    for (std::size_t k = 0; k < coords.size(); ++k)
      for (std::size_t i = 0; i < j.rotations.size(); ++i)
        if (j.rotations[i].coordinate == coords[k]) W.col(static_cast<Eigen::Index>(k)) += j.rotations[i].slope * nF[i];
    const Eigen::MatrixXd P = W.completeOrthogonalDecomposition().pseudoInverse();  // k × 3, acts on ω_rel in F
    const Mat3 R_GP = j.parent == kGround ? Mat3::Identity() : ws.frames[j.parent].R_GB;
    const Mat3 R_GF = R_GP * j.R_PF;
    for (std::size_t k = 0; k < coords.size(); ++k) {
      const Eigen::RowVector3d rF = P.row(static_cast<Eigen::Index>(k));
      const Eigen::RowVector3d rG = rF * R_GF.transpose();  // acts on ω_rel in G
      D.block<1, 3>(coords[k], 6 * j.child + 3) = rG * ws.frames[j.child].R_GB;
      if (j.parent != kGround) D.block<1, 3>(coords[k], 6 * j.parent + 3) = -rG * R_GP;
    }
  }
  return D;
}

}  // namespace girdle
