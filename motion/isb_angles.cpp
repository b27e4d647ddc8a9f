#include "motion/isb_angles.hpp"

#include <cmath>
#include <numbers>

#include <cctype>

#include "motion/euler_angles.hpp"

namespace girdle::motion {

namespace {

Vec3 requireLandmark(const Model& model, const std::string& body, const std::string& name, const std::string& why) {
  const auto i = model.findLandmark(body, name);
  if (!i) throw MotionError("model '" + model.name() + "' has no landmark " + body + "/" + name + ": " + why);
  return model.landmarks()[*i].p_BL_B;
}

Mat3 rotationOf(const Eigen::VectorXd& q, int body) {
  return rotationMatrix(q.segment<4>(kPositionCoordinatesPerBody * body + 3));
}

Mat3 columns(const Vec3& x, const Vec3& y, const Vec3& z) {
  Mat3 R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

}  // namespace

const char* toString(ScapulaFrame f) { return f == ScapulaFrame::kAA ? "AA" : "AC"; }

ScapulaFrame parseScapulaFrame(const std::string& s) {
  std::string u;
  for (char c : s) u += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (u == "AC") return ScapulaFrame::kAC;
  if (u == "AA") return ScapulaFrame::kAA;
  throw MotionError("ISB scapula frame must be 'AC' (Ludewig 2009) or 'AA' (ISB), got '" + s + "'");
}

const std::array<std::string, kIsbAngleCount>& isbAngleNames() {
  static const std::array<std::string, kIsbAngleCount> names{
      "isb_sc_y", "isb_sc_x",  "isb_sc_z", "isb_ac_y",  "isb_ac_x",  "isb_ac_z", "isb_st_y", "isb_st_x",
      "isb_st_z", "isb_ht_y1", "isb_ht_x", "isb_ht_y2", "isb_gh_y1", "isb_gh_x", "isb_gh_y2"};
  return names;
}

IsbAngleVector toVector(const IsbAngles& a) {
  IsbAngleVector v;
  v << a.sc, a.ac, a.st, a.ht, a.gh;
  return v;
}

IsbKinematics::IsbKinematics(const Model& model, ScapulaFrame scapula) : scapula_(scapula) {
  // Check the ISB's own needs first, so that a missing AA is named before anything else fails.
  if (scapula_ == ScapulaFrame::kAA)
    requireLandmark(model, "Scapula", "AA",
                    "the ISB scapula frame (ScapulaFrame::kAA) needs the acromial angle; ScapulaFrame::kAC uses AC as "
                    "Ludewig et al. 2009 do");
  const ShoulderKinematics sk(model);
  resolve(model, sk);
}

IsbKinematics::IsbKinematics(const ShoulderKinematics& sk, ScapulaFrame scapula) : scapula_(scapula) {
  resolve(sk.model(), sk);
}

void IsbKinematics::resolve(const Model& model, const ShoulderKinematics& sk) {
  const ShoulderBodies& b = sk.bodies();
  body_ = {b.thorax, b.clavicle, b.scapula, b.humerus};  // resolved (and required) by ShoulderKinematics

  // Thorax: its body axes.
  R_BF_[0] = Mat3::Identity();

  // Clavicle: from SC and AC at the assembled reference pose, then fixed in the body.
  const std::string chain = "ISB angles place the bone frames by the Quental 2012 landmarks";
  const Vec3 sc_C = requireLandmark(model, "Clavicle", "SC", chain);
  const Vec3 ac_C = requireLandmark(model, "Clavicle", "AC", chain);
  const Eigen::VectorXd& q_ref = sk.referencePose();
  const Mat3 R_T_ref = rotationOf(q_ref, b.thorax), R_C_ref = rotationOf(q_ref, b.clavicle);
  const Vec3 z_C = (R_C_ref * (ac_C - sc_C)).normalized();
  const Vec3 x_C = R_T_ref.col(1).cross(z_C).normalized();
  R_BF_[1] = R_C_ref.transpose() * columns(x_C, z_C.cross(x_C), z_C);

  // Scapula: AC (or AA), TS, AI, all in the body frame.
  const Vec3 lateral = scapula_ == ScapulaFrame::kAA
                           ? requireLandmark(model, "Scapula", "AA",
                                             "the ISB scapula frame (ScapulaFrame::kAA) needs the acromial angle; "
                                             "ScapulaFrame::kAC uses AC as Ludewig et al. 2009 do")
                           : requireLandmark(model, "Scapula", "AC", chain);
  const Vec3 ts = requireLandmark(model, "Scapula", "TS", chain);
  const Vec3 ai = requireLandmark(model, "Scapula", "AI", chain);
  const Vec3 z_S = (lateral - ts).normalized();
  const Vec3 x_S = (ts - ai).cross(lateral - ai).normalized();
  R_BF_[2] = columns(x_S, z_S.cross(x_S), z_S);

  // Humerus: Y from HUC to GH, X from the body's x axis.
  const Vec3 gh = requireLandmark(model, "Humerus", "GH", chain);
  const Vec3 huc = requireLandmark(model, "Humerus", "HUC", chain);
  const Vec3 y_H = (gh - huc).normalized();
  const Vec3 x_H = (Vec3::UnitX() - Vec3::UnitX().dot(y_H) * y_H).normalized();
  R_BF_[3] = columns(x_H, y_H, x_H.cross(y_H));
}

Mat3 IsbKinematics::frame(const Eigen::VectorXd& q, IsbBone bone) const {
  const int i = static_cast<int>(bone);
  return rotationOf(q, body_[static_cast<std::size_t>(i)]) * R_BF_[static_cast<std::size_t>(i)];
}

IsbAngles IsbKinematics::angles(const Eigen::VectorXd& q) const {
  const Mat3 T = frame(q, IsbBone::kThorax), C = frame(q, IsbBone::kClavicle);
  const Mat3 S = frame(q, IsbBone::kScapula), H = frame(q, IsbBone::kHumerus);
  IsbAngles a;
  a.sc = anglesYXZ(T.transpose() * C);
  a.ac = anglesYXZ(C.transpose() * S);
  a.st = anglesYXZ(T.transpose() * S);
  a.ht = anglesYXY(T.transpose() * H);
  a.gh = anglesYXY(S.transpose() * H);
  return a;
}

Eigen::MatrixXd isbAngleMatrix(const IsbKinematics& isb, const Eigen::MatrixXd& q) {
  Eigen::MatrixXd out(kIsbAngleCount, q.cols());
  for (Eigen::Index k = 0; k < q.cols(); ++k) out.col(k) = toVector(isb.angles(q.col(k)));
  return out;
}

Eigen::MatrixXd isbAngleMatrixIfShoulder(const Model& model, const Eigen::MatrixXd& q, ScapulaFrame scapula) {
  try {
    return isbAngleMatrix(IsbKinematics(model, scapula), q);
  } catch (const MotionError&) {
    return {};
  }
}

void unwrapAlongFrames(Eigen::MatrixXd& a) {
  const double turn = 2.0 * std::numbers::pi;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index k = 1; k < a.cols(); ++k) a(i, k) -= turn * std::round((a(i, k) - a(i, k - 1)) / turn);
}

}  // namespace girdle::motion
