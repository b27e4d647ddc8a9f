#include "motion/clavicle_rotation_prior.hpp"

#include <cmath>

#include "multibody/workspace.hpp"

namespace girdle::motion {

ClavicleRotation parseClavicleRotation(const std::string& text) {
  if (text == "ludewig2009") return ClavicleRotation::ludewig2009;
  if (text == "hold") return ClavicleRotation::hold;
  throw MotionError("clavicle rotation must be 'ludewig2009' (the bone-pin mean at the frame's elevation) or 'hold' "
                    "(kept where the previous frame had it), got '" + text + "'");
}

const char* toString(ClavicleRotation c) { return c == ClavicleRotation::hold ? "hold" : "ludewig2009"; }

ClavicleRotationPrior::ClavicleRotationPrior(const Model& model, double weight) : isb_(model), weight_(weight) {}

double ClavicleRotationPrior::target(const Eigen::VectorXd& q) const {
  const Vec3 ht = isb_.angles(q).ht;  // plane, −elevation, axial
  return rhythm_.at(ht[0], -ht[1]).sc[2];
}

double ClavicleRotationPrior::residual(const Workspace& ws, const Eigen::VectorXd& q, Eigen::VectorXd& gradient) const {
  const IsbAngles a = isb_.angles(q);
  const double b = a.sc[1], c = a.sc[2];
  const Vec3 dc_domega(std::tan(b) * std::sin(c), std::tan(b) * std::cos(c), 1.0);  // ċ per ω' (ISB axes)
  const Vec3 row_G = isb_.frame(q, IsbBone::clavicle) * dc_domega;                 // per global ω
  const int clavicle = isb_.body(IsbBone::clavicle), thorax = isb_.body(IsbBone::thorax);
  gradient.setZero();
  gradient.segment<3>(6 * clavicle + 3) += ws.frames[static_cast<std::size_t>(clavicle)].R_GB.transpose() * row_G;
  gradient.segment<3>(6 * thorax + 3) -= ws.frames[static_cast<std::size_t>(thorax)].R_GB.transpose() * row_G;
  return c - rhythm_.at(a.ht[0], -a.ht[1]).sc[2];
}

std::shared_ptr<const ClavicleRotationPrior> clavicleRotationPrior(const Model& model) {
  try {
    return std::make_shared<const ClavicleRotationPrior>(model);
  } catch (const MotionError&) {
    return nullptr;
  }
}

}  // namespace girdle::motion
