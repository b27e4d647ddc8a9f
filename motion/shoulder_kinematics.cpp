#include "motion/shoulder_kinematics.hpp"

#include "motion/euler_angles.hpp"
#include "multibody/kinematic_analysis.hpp"
#include "multibody/workspace.hpp"

namespace girdle::motion {

namespace {

int requireBody(const Model& model, const std::string& name) {
  const auto i = model.findBody(name);
  if (!i)
    throw MotionError("model '" + model.name() + "' has no body '" + name +
                      "': shoulder motions need the bodies of Quental et al. 2012 (Thorax, RibCage, Clavicle, "
                      "Scapula, Humerus, Ulna, Radius)");
  return *i;
}

Vec3 requireLandmark(const Model& model, const std::string& body, const std::string& name) {
  const auto i = model.findLandmark(body, name);
  if (!i)
    throw MotionError("model '" + model.name() + "' has no landmark " + body + "/" + name +
                      ": shoulder motions place the bodies by the Quental 2012 joint landmarks");
  return model.landmarks()[*i].p_BL_B;
}

Mat3 rotationOf(const Eigen::VectorXd& q, int body) {
  return rotationMatrix(q.segment<4>(kPositionCoordinatesPerBody * body + 3));
}
Vec3 originOf(const Eigen::VectorXd& q, int body) { return q.segment<3>(kPositionCoordinatesPerBody * body); }

void setBody(Eigen::VectorXd& q, int body, const Vec3& r, const Mat3& R) {
  q.segment<3>(kPositionCoordinatesPerBody * body) = r;
  q.segment<4>(kPositionCoordinatesPerBody * body + 3) = eulerParametersFromMatrix(R);
}

// P_bone: body axes → DSEM bone axes. The scapula's frame already has DSEM axes.
const Mat3& clavicleOrHumerusMap() { return isbToDsem(); }

}  // namespace

const std::array<std::string, kJointAngleCount>& jointAngleNames() {
  static const std::array<std::string, kJointAngleCount> names{
      "clavicle_protraction", "clavicle_elevation",       "clavicle_axial",
      "scapula_protraction",  "scapula_lateral_rotation", "scapula_tilt",
      "humerus_plane",        "humerus_elevation",        "humerus_axial",
      "elbow_flexion",        "forearm_rotation"};
  return names;
}

ShoulderKinematics::ShoulderKinematics(const Model& model) : model_(&model) {
  b_.thorax = requireBody(model, "Thorax");
  b_.rib_cage = requireBody(model, "RibCage");
  b_.clavicle = requireBody(model, "Clavicle");
  b_.scapula = requireBody(model, "Scapula");
  b_.humerus = requireBody(model, "Humerus");
  b_.ulna = requireBody(model, "Ulna");
  b_.radius = requireBody(model, "Radius");
  sc_T_ = requireLandmark(model, "Thorax", "SC");
  sc_C_ = requireLandmark(model, "Clavicle", "SC");
  ac_C_ = requireLandmark(model, "Clavicle", "AC");
  ac_S_ = requireLandmark(model, "Scapula", "AC");
  gh_S_ = requireLandmark(model, "Scapula", "GH");
  gh_H_ = requireLandmark(model, "Humerus", "GH");
  huc_H_ = requireLandmark(model, "Humerus", "HUC");
  ejc_U_ = requireLandmark(model, "Ulna", "EJC");
  ruc_U_ = requireLandmark(model, "Ulna", "RUC");
  ruc_R_ = requireLandmark(model, "Radius", "RUC");
  hu_axis_H_ = (requireLandmark(model, "Humerus", "PHUC") - huc_H_).normalized();
  ru_axis_U_ = (requireLandmark(model, "Ulna", "PRUC") - ruc_U_).normalized();

  Workspace ws(model);
  ProjectionOptions opt;
  opt.tolerance_m = 1e-13;
  const ProjectionResult ref =
      projectPositions(model, ws, model.referencePositions(), defaultKinematicWeights(model), opt);
  if (!ref.converged)
    throw MotionError("model '" + model.name() + "': the reference pose cannot be assembled (" + ref.message + ")");
  q_ref_ = ref.q;
  R_HU_ref_ = rotationOf(q_ref_, b_.humerus).transpose() * rotationOf(q_ref_, b_.ulna);
  R_UR_ref_ = rotationOf(q_ref_, b_.ulna).transpose() * rotationOf(q_ref_, b_.radius);
  a_ref_ = angles(q_ref_);
}

AngleVector ShoulderKinematics::angles(const Eigen::VectorXd& q) const {
  const Mat3& P = isbToDsem();
  const Mat3 R_T = rotationOf(q, b_.thorax);
  const Mat3 R_C = rotationOf(q, b_.clavicle), R_S = rotationOf(q, b_.scapula), R_H = rotationOf(q, b_.humerus);
  const Mat3 R_U = rotationOf(q, b_.ulna), R_R = rotationOf(q, b_.radius);
  AngleVector a;
  a.segment<3>(kClavicleProtraction) =
      eulerAngles(EulerSequence::kYZX, P * R_T.transpose() * R_C * clavicleOrHumerusMap().transpose());
  a.segment<3>(kScapulaProtraction) = eulerAngles(EulerSequence::kYZX, P * R_T.transpose() * R_S);
  a.segment<3>(kHumerusPlane) =
      eulerAngles(EulerSequence::kYZY, P * R_T.transpose() * R_H * clavicleOrHumerusMap().transpose());
  a[kElbowFlexion] = signedAngleAbout(R_H * hu_axis_H_, R_H.col(1), R_U.col(1));
  a[kForearmRotation] = signedAngleAbout(R_U * ru_axis_U_, R_U.col(0), R_R.col(0));
  return a;
}

Eigen::VectorXd ShoulderKinematics::pose(const AngleVector& a) const {
  const Mat3& P = isbToDsem();
  Eigen::VectorXd q = q_ref_;
  const Mat3 R_T = rotationOf(q, b_.thorax);
  const Vec3 r_T = originOf(q, b_.thorax);
  const Mat3 R_C = R_T * P.transpose() * eulerMatrix(EulerSequence::kYZX, a.segment<3>(kClavicleProtraction)) *
                   clavicleOrHumerusMap();
  const Mat3 R_S = R_T * P.transpose() * eulerMatrix(EulerSequence::kYZX, a.segment<3>(kScapulaProtraction));
  const Mat3 R_H =
      R_T * P.transpose() * eulerMatrix(EulerSequence::kYZY, a.segment<3>(kHumerusPlane)) * clavicleOrHumerusMap();
  const Mat3 R_U = R_H * rotationAbout(hu_axis_H_, a[kElbowFlexion] - a_ref_[kElbowFlexion]) * R_HU_ref_;
  const Mat3 R_R = R_U * rotationAbout(ru_axis_U_, a[kForearmRotation] - a_ref_[kForearmRotation]) * R_UR_ref_;

  const Vec3 r_C = r_T + R_T * sc_T_ - R_C * sc_C_;
  const Vec3 r_S = r_C + R_C * ac_C_ - R_S * ac_S_;
  const Vec3 r_H = r_S + R_S * gh_S_ - R_H * gh_H_;
  const Vec3 r_U = r_H + R_H * huc_H_ - R_U * ejc_U_;
  const Vec3 r_R = r_U + R_U * ruc_U_ - R_R * ruc_R_;
  setBody(q, b_.clavicle, r_C, R_C);
  setBody(q, b_.scapula, r_S, R_S);
  setBody(q, b_.humerus, r_H, R_H);
  setBody(q, b_.ulna, r_U, R_U);
  setBody(q, b_.radius, r_R, R_R);
  return q;
}

void ShoulderKinematics::bodyRates(const AngleVector& a, const AngleVector& da, const AngleVector& dda,
                                   Eigen::VectorXd& v, Eigen::VectorXd& vdot) const {
  const Eigen::VectorXd q = pose(a);
  const int n = model_->bodyCount();
  v = Eigen::VectorXd::Zero(kVelocityCoordinatesPerBody * n);
  vdot = Eigen::VectorXd::Zero(kVelocityCoordinatesPerBody * n);
  // Global angular velocity and acceleration of the bones given by Euler angles.
  const auto euler = [&](EulerSequence seq, int first, const Mat3& bone_map, int body, Vec3& w, Vec3& al) {
    const AngularKinematics k =
        eulerAngularKinematics(seq, a.segment<3>(first), da.segment<3>(first), dda.segment<3>(first));
    // ω' in DSEM bone axes → model body axes → global.
    const Mat3 R = rotationOf(q, body);
    w = R * (bone_map.transpose() * k.w_B);
    al = R * (bone_map.transpose() * k.dw_B);
  };
  Vec3 w_C, al_C, w_S, al_S, w_H, al_H;
  euler(EulerSequence::kYZX, kClavicleProtraction, clavicleOrHumerusMap(), b_.clavicle, w_C, al_C);
  euler(EulerSequence::kYZX, kScapulaProtraction, Mat3::Identity(), b_.scapula, w_S, al_S);
  euler(EulerSequence::kYZY, kHumerusPlane, clavicleOrHumerusMap(), b_.humerus, w_H, al_H);
  // The thorax is welded to the ground in these models: its rates are zero.

  const Vec3 h = rotationOf(q, b_.humerus) * hu_axis_H_;
  const Vec3 w_U = w_H + da[kElbowFlexion] * h;
  const Vec3 al_U = al_H + dda[kElbowFlexion] * h + da[kElbowFlexion] * w_H.cross(h);
  const Vec3 k = rotationOf(q, b_.ulna) * ru_axis_U_;
  const Vec3 w_R = w_U + da[kForearmRotation] * k;
  const Vec3 al_R = al_U + dda[kForearmRotation] * k + da[kForearmRotation] * w_U.cross(k);

  // Chain: body B hangs at point s_A of A and s_B of B: ṙ_B = ṙ_A + ω_A × (R_A s_A) − ω_B × (R_B s_B).
  struct Lin {
    Vec3 v = Vec3::Zero(), a = Vec3::Zero();
  };
  const auto pointMotion = [&](const Lin& body, int index, const Vec3& w, const Vec3& al, const Vec3& s) {
    const Vec3 d = rotationOf(q, index) * s;
    return Lin{body.v + w.cross(d), body.a + al.cross(d) + w.cross(w.cross(d))};
  };
  const auto hang = [&](const Lin& joint, int index, const Vec3& w, const Vec3& al, const Vec3& s) {
    const Vec3 d = rotationOf(q, index) * s;
    return Lin{joint.v - w.cross(d), joint.a - al.cross(d) - w.cross(w.cross(d))};
  };
  const Lin thorax;
  const Lin C = hang(thorax, b_.clavicle, w_C, al_C, sc_C_);
  const Lin S = hang(pointMotion(C, b_.clavicle, w_C, al_C, ac_C_), b_.scapula, w_S, al_S, ac_S_);
  const Lin H = hang(pointMotion(S, b_.scapula, w_S, al_S, gh_S_), b_.humerus, w_H, al_H, gh_H_);
  const Lin U = hang(pointMotion(H, b_.humerus, w_H, al_H, huc_H_), b_.ulna, w_U, al_U, ejc_U_);
  const Lin R = hang(pointMotion(U, b_.ulna, w_U, al_U, ruc_U_), b_.radius, w_R, al_R, ruc_R_);

  const auto put = [&](int index, const Lin& lin, const Vec3& w, const Vec3& al) {
    const Mat3 Rb = rotationOf(q, index);
    v.segment<3>(6 * index) = lin.v;
    v.segment<3>(6 * index + 3) = Rb.transpose() * w;
    vdot.segment<3>(6 * index) = lin.a;
    vdot.segment<3>(6 * index + 3) = Rb.transpose() * al;
  };
  put(b_.clavicle, C, w_C, al_C);
  put(b_.scapula, S, w_S, al_S);
  put(b_.humerus, H, w_H, al_H);
  put(b_.ulna, U, w_U, al_U);
  put(b_.radius, R, w_R, al_R);
}

Eigen::MatrixXd jointAngleMatrixIfShoulder(const Model& model, const Eigen::MatrixXd& q) {
  try {
    const ShoulderKinematics sk(model);
    Eigen::MatrixXd angles(kJointAngleCount, q.cols());
    for (Eigen::Index k = 0; k < q.cols(); ++k) angles.col(k) = sk.angles(q.col(k));
    return angles;
  } catch (const MotionError&) {
    return {};
  }
}

}  // namespace girdle::motion
