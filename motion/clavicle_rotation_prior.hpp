// The clavicle's axial rotation where landmarks cannot see it.
//
// SC and AC both lie on the clavicle's long axis, so no landmark moves when the clavicle spins
// about it; with the conoid a force element (no kinematic constraint) the spin is free, and a
// marker fit left to itself keeps it wherever the previous frame had it: it drifts over a trial
// (measured on OrthoLoad S8R: 1.3° to 5.9° between rests of the same posture) and stays near
// zero at the top of an elevation, where bone pins show the clavicle rotated back by 20–25°. The
// spin decides how the clavicular muscles and the conoid act on the clavicle, so it matters for
// the forces even though it moves no marker.
//
// The prior: the ISB SC axial rotation (Y-X-Z, third angle; motion/isb_angles.hpp) is drawn to
// the bone-pin mean of Ludewig et al. (2009) at the frame's own humerothoracic plane and
// elevation (motion/bonepin_rhythm.hpp), the same curve the built-in abduction follows. As a
// PoseTarget of the marker fit: r = c − c_ref(plane, elevation); c_ref's gradient (through
// the humerus and thorax rotations) by central differences, and the rate of c from the relative angular velocity ω'
// (clavicle ISB axes) of R = R_y(a) R_x(b) R_z(c):  ċ = ω'_z + tan b (sin c ω'_x + cos c ω'_y), ω' = C_Gᵀ (R_C ω'_C −
// R_T ω'_T) (C_G the clavicle's ISB frame in ground; R_C, R_T the body rotations; ω' of each body in its own axes, as
// the velocity coordinates hold them). Weight 1e-4 m²/rad²: 10° costs as much as a 1.7 mm marker error, so a model
// whose markers do see the spin (a clavicle marker, or a conoid of constant length) keeps what they say.
#pragma once

#include "motion/bonepin_rhythm.hpp"
#include "motion/isb_angles.hpp"
#include "motion/marker_fit.hpp"

namespace girdle::motion {

/// Where a marker fit takes the clavicle's axial rotation from.
enum class ClavicleRotation { kLudewig2009, kHold };
/// "ludewig2009" or "hold"; MotionError otherwise.
ClavicleRotation parseClavicleRotation(const std::string& text);
const char* toString(ClavicleRotation c);

class ClavicleRotationPrior final : public PoseTarget {
 public:
  static constexpr double kDefaultWeight = 1e-4;  // m² per rad²
  explicit ClavicleRotationPrior(const Model& model, double weight = kDefaultWeight);

  double residual(const Workspace& ws, const Eigen::VectorXd& q, Eigen::VectorXd& gradient) const override;
  double weight() const override { return weight_; }
  /// The bone-pin axial rotation (rad) at pose q's humerothoracic plane and elevation.
  double target(const Eigen::VectorXd& q) const;

 private:
  /// The same from the thorax's and the humerus's ISB frames in ground.
  double targetAt(const Mat3& thorax, const Mat3& humerus) const;

  IsbKinematics isb_;
  Ludewig2009Rhythm rhythm_;
  double weight_;
};

/// The prior for a model with the Quental shoulder's bodies and landmarks; nullptr otherwise.
std::shared_ptr<const ClavicleRotationPrior> clavicleRotationPrior(const Model& model);

}  // namespace girdle::motion
