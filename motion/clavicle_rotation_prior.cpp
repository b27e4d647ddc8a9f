#include "motion/clavicle_rotation_prior.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "motion/euler_angles.hpp"
#include "multibody/workspace.hpp"

namespace girdle::motion {

ClavicleRotation parseClavicleRotation(const std::string& text) {
  if (text == "ludewig2009") return ClavicleRotation::kLudewig2009;
  if (text == "hold") return ClavicleRotation::kHold;
  throw MotionError(
      "clavicle rotation must be 'ludewig2009' (the bone-pin mean at the frame's elevation) or 'hold' "
      "(kept where the previous frame had it), got '" +
      text + "'");
}

const char* toString(ClavicleRotation c) { return c == ClavicleRotation::kHold ? "hold" : "ludewig2009"; }

ClavicleRotationPrior::ClavicleRotationPrior(const Model& model, double weight) : isb_(model), weight_(weight) {}

double ClavicleRotationPrior::target(const Eigen::VectorXd& q) const {
  return targetAt(isb_.frame(q, IsbBone::kThorax), isb_.frame(q, IsbBone::kHumerus));
}

double ClavicleRotationPrior::targetAt(const Mat3& T, const Mat3& H) const {
  const Vec3 ht = anglesYXY(T.transpose() * H);
  return rhythm_.at(ht[0], -ht[1]).sc[2];  // plane, elevation
}

double ClavicleRotationPrior::residual(const Workspace& ws, const Eigen::VectorXd& q, Eigen::VectorXd& gradient) const {
  const Mat3 T = isb_.frame(q, IsbBone::kThorax), C = isb_.frame(q, IsbBone::kClavicle),
             H = isb_.frame(q, IsbBone::kHumerus);
  const Vec3 sc = anglesYXZ(T.transpose() * C);
  const double b = sc[1], c = sc[2];
  const Vec3 dc_domega(std::tan(b) * std::sin(c), std::tan(b) * std::cos(c), 1.0);  // ċ per ω' (ISB axes)
  const Vec3 row_G = C * dc_domega;                                                 // per global ω
  const int clavicle = isb_.body(IsbBone::kClavicle), thorax = isb_.body(IsbBone::kThorax);
  const int humerus = isb_.body(IsbBone::kHumerus);
  const Mat3& R_T = ws.frames[static_cast<std::size_t>(thorax)].R_GB;
  const Mat3& R_H = ws.frames[static_cast<std::size_t>(humerus)].R_GB;
  gradient.setZero();
  gradient.segment<3>(6 * clavicle + 3) += ws.frames[static_cast<std::size_t>(clavicle)].R_GB.transpose() * row_G;
  gradient.segment<3>(6 * thorax + 3) -= R_T.transpose() * row_G;
  // The target moves with the humerus (and the thorax): its gradient by central differences
  // of body-frame rotations (a smooth curve of two angles), so that the step sees it and
  // Gauss–Newton keeps its convergence.
  const Mat3& A_H = isb_.frameInBody(IsbBone::kHumerus);
  const Mat3& A_T = isb_.frameInBody(IsbBone::kThorax);
  constexpr double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    const Mat3 Rp = Eigen::AngleAxisd(h, Vec3::Unit(k)).toRotationMatrix(), Rm = Rp.transpose();
    gradient[6 * humerus + 3 + k] -= (targetAt(T, R_H * Rp * A_H) - targetAt(T, R_H * Rm * A_H)) / (2 * h);
    gradient[6 * thorax + 3 + k] -= (targetAt(R_T * Rp * A_T, H) - targetAt(R_T * Rm * A_T, H)) / (2 * h);
  }
  return c - targetAt(T, H);
}

std::shared_ptr<const ClavicleRotationPrior> clavicleRotationPrior(const Model& model) {
  try {
    return std::make_shared<const ClavicleRotationPrior>(model);
  } catch (const MotionError&) {
    return nullptr;
  }
}

}  // namespace girdle::motion
