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

double valueOf(const JointStep& s, const Eigen::VectorXd& x) {
  return s.coordinate < 0 ? s.offset : s.slope * x[s.coordinate] + s.offset;
}
double rateOf(const JointStep& s, const Eigen::VectorXd& x) {
  return s.coordinate < 0 ? 0.0 : s.slope * x[s.coordinate];
}

}  // namespace

RelativeMotion jointMotion(const TreeJoint& joint, const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                           const Eigen::VectorXd& xdd) {
  RelativeMotion m;
  for (const JointStep& s : joint.steps) {
    switch (s.kind) {
      case JointStep::Kind::kRotation: {
        const Vec3 n = m.R * s.axis;
        const double rate = rateOf(s, xd);
        m.w_rate += rateOf(s, xdd) * n + rate * m.w.cross(n);
        m.w += rate * n;
        m.R = m.R * Eigen::AngleAxisd(valueOf(s, x), s.axis).toRotationMatrix();
        break;
      }
      case JointStep::Kind::kTranslation: {
        const Vec3 a = m.R * s.axis;
        const Vec3 d = a * valueOf(s, x);
        const double rate = rateOf(s, xd);
        m.p_acc += m.w_rate.cross(d) + m.w.cross(m.w.cross(d)) + 2.0 * rate * m.w.cross(a) + rateOf(s, xdd) * a;
        m.p_rate += m.w.cross(d) + rate * a;
        m.p += d;
        break;
      }
      case JointStep::Kind::kEllipsoidOrigin: {
        const Vec3 n = m.R.col(2);
        const auto D = s.axis.asDiagonal();
        m.p = D * n;
        m.p_rate = D * m.w.cross(n);
        m.p_acc = D * (m.w_rate.cross(n) + m.w.cross(m.w.cross(n)));
        break;
      }
    }
  }
  return m;
}

RelativeMotion jointPose(const TreeJoint& joint, const Eigen::VectorXd& x) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(x.size());
  return jointMotion(joint, x, zero, zero);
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
    const RelativeMotion rel = jointMotion(j, x, xd, xdd);
    const int c = j.child;
    R[c] = R_GF * rel.R * j.R_CM.transpose();
    const Vec3 w_rel_G = R_GF * rel.w;
    w[c] = w_P + w_rel_G;
    wd[c] = wd_P + w_P.cross(w_rel_G) + R_GF * rel.w_rate;
    // M's origin o_M = r_P + R_P s_PF + R_GF p, differentiated with F turning at ω_P.
    const Vec3 d = R_P * j.s_PF + R_GF * rel.p;  // parent origin → M's origin
    const Vec3 p_rate_G = R_GF * rel.p_rate;
    const Vec3 o = r_P + d;
    const Vec3 od = v_P + w_P.cross(d) + p_rate_G;
    const Vec3 odd = a_P + wd_P.cross(d) + w_P.cross(w_P.cross(d)) + 2.0 * w_P.cross(p_rate_G) + R_GF * rel.p_acc;
    const Vec3 d_C = R[c] * j.s_CM;  // child origin → M's origin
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

JointDriverRows jointDriverRows(const TreeJoint& j, const std::vector<int>& coords, const Eigen::VectorXd& x,
                                const std::vector<BodyFrame>& frames) {
  const int nc = static_cast<int>(x.size());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nc);
  // W: the relative twist (ṗ, ω) of M in F per unit rate of each coordinate; its
  // pseudo-inverse gives rows with D_c J_c' = δ_cc'.
  Eigen::MatrixXd W(6, static_cast<Eigen::Index>(coords.size()));
  for (std::size_t k = 0; k < coords.size(); ++k) {
    const RelativeMotion unit = jointMotion(j, x, Eigen::VectorXd::Unit(nc, coords[k]), zero);
    W.col(static_cast<Eigen::Index>(k)) << unit.p_rate, unit.w;
  }
  const Eigen::MatrixXd P = W.completeOrthogonalDecomposition().pseudoInverse();  // k × 6, acts on (ṗ, ω) in F
  // (ṗ, ω) in F from the bodies' velocities: ω = R_GFᵀ(R_C ω'_C − R_P ω'_P) and
  // ṗ = R_GFᵀ(ṙ_C − R_C s̃_CM ω'_C − ṙ_P + R_P s̃_PF ω'_P + Δ̃ R_P ω'_P), Δ = o_M − o_F.
  const bool ground = j.parent == kGround;
  const Mat3 R_P = ground ? Mat3::Identity() : frames[j.parent].R_GB;
  const Vec3 r_P = ground ? Vec3::Zero() : frames[j.parent].r_GB_G;
  const BodyFrame& C = frames[j.child];
  const Mat3 R_GF = R_P * j.R_PF;
  const Vec3 delta = C.pointToGlobal(j.s_CM) - (r_P + R_P * j.s_PF);
  JointDriverRows D = JointDriverRows::Zero(static_cast<Eigen::Index>(coords.size()), 12);
  for (std::size_t k = 0; k < coords.size(); ++k) {
    const Eigen::Index row = static_cast<Eigen::Index>(k);
    const Eigen::RowVector3d lin = P.row(row).head<3>() * R_GF.transpose();
    const Eigen::RowVector3d ang = P.row(row).tail<3>() * R_GF.transpose();
    D.block<1, 3>(row, 0) = lin;
    D.block<1, 3>(row, 3) = ang * C.R_GB - lin * C.R_GB * skew(j.s_CM);
    if (!ground) {
      D.block<1, 3>(row, 6) = -lin;
      D.block<1, 3>(row, 9) = -ang * R_P + lin * (R_P * skew(j.s_PF) + skew(delta) * R_P);
    }
  }
  return D;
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
    const JointDriverRows rows = jointDriverRows(j, coords, x, ws.frames);
    for (std::size_t k = 0; k < coords.size(); ++k) {
      D.block<1, 6>(coords[k], 6 * j.child) = rows.block<1, 6>(static_cast<Eigen::Index>(k), 0);
      if (j.parent != kGround)
        D.block<1, 6>(coords[k], 6 * j.parent) = rows.block<1, 6>(static_cast<Eigen::Index>(k), 6);
    }
  }
  return D;
}

}  // namespace girdle
