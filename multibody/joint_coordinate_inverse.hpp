// A tree joint's coordinates recovered from the poses of its two bodies, and the rows that
// turn the bodies' velocities into the joint's coordinate rates or into OpenSim's
// generalised speeds (multibody/joint_coordinates.hpp for the chain of steps).
//
// Why. Path evaluation and the sharing problem see a pose as body frames only. A quantity
// that OpenSim defines through a coordinate — a MovingPathPoint's location (a function of
// shoulder_elv in the thoracoscapular model), a CoordinateActuator's direction — is computed
// from the frames of that coordinate's joint, so that it depends on the pose alone, whatever
// made the pose (a coordinates file, marker fitting, a projection).
//
// Inversion. X_FM, the pose of the joint's child frame M in its parent frame F, is read from
// the frames (R_GB/|p|² for Euler parameters p, as geometry/body_poses.hpp). The joint's free
// coordinates x solve jointPose(joint, x) = X_FM.
//  - A CustomJoint form (translations along F's axes, then exactly three rotations by three
//    coordinates, constant steps between them: GlenoHumeral, the thorax) in closed form: the
//    translations by least squares, the rotations as Davenport angles. R = Rot(n1, θ1)
//    Rot(n2, θ2) Rot(n3, θ3) (constant steps folded into the axes) gives n1ᵀ R n3 =
//    A cos θ2 + B sin θ2 + C, so θ2 = φ ± acos(·) with φ = atan2(B, A), the branch point; θ1
//    turns Rot(n2, θ2) n3 onto R n3 about n1 (at the singular pose, where n1 and Rot(n2, θ2) n3
//    align, θ1 keeps its reference value and θ3 takes the rest), θ3 is the remaining rotation
//    about n3. Both branches reach the pose. The one kept: in range (periodic coordinates
//    first moved by multiples of 2π into their range), else the least range violation; when
//    both are in range, the one on the reference's side of φ (sin(θ2 − φ) of the sign the
//    defaults have). For the thoracoscapular GlenoHumeral joint φ = −0.0586 rad: its axial axis
//    (−0.0846, 0.9947, −0.0584) is not the plane axis y, so the second branch is not
//    (plane + π, −elevation, axial + π) but mirrors shoulder_elv about φ, and near φ both lie
//    in range. The pose cannot tell them apart there; girdle takes shoulder_elv ≥ φ, which
//    the measured motions keep (tests/test_joint_coordinate_inverse.cpp).
//  - Any other chain (the ScapulothoracicJoint's ellipsoid and winging, two-rotation joints) by
//    Gauss–Newton: residual e = (p_t − p(x), log(R_t R(x)ᵀ)) in F (m, rad), Jacobian the
//    joint's unit-rate relative twists W (jointMotion, as the driver rows), step δ = W⁺ e
//    through a complete orthogonal decomposition (minimum norm, so a direction the pose does
//    not determine keeps its start value). Up to 40 steps, until |e| ≤ 1e-13 or the step
//    ≤ 1e-15, from `reference` (the defaults); a solution outside the ranges, or a pose not
//    reached, leads to further starts (the reference with π added to every subset of the
//    periodic coordinates); kept: the pose reached, then the least range violation, then the
//    nearest the reference. The thoracoscapular scapula's ranges are ±π, so the reference
//    decides there; its other branch lies about π away in two angles.
// The closed-form branches are polished by the same Gauss–Newton (a pose the joint does not
// reach exactly: a projected one).
//
// Speeds. OpenSim's generalised speed of a coordinate is its rate, except for the three
// rotations of a Simbody ellipsoid mobilizer (the rotation steps before an ellipsoid-origin
// step: a ScapulothoracicJoint's abduction, elevation and upward rotation), whose speeds are
// the components of the angular velocity ω_FM in F (Simbody's RigidBodyNodeSpec_Ellipsoid).
// jointSpeedRows gives those rows: u_k = S_k v for the velocity blocks of child and parent; a
// generalised force f on speed k is the Cartesian force S_kᵀ f (virtual power f u_k).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "multibody/joint_coordinates.hpp"

namespace girdle {

struct JointCoordinateInverse {
  TreeJoint joint;
  std::vector<int> coordinates;              ///< global indices: the unlocked coordinates the joint's steps drive
  std::vector<double> range_min, range_max;  ///< per entry of `coordinates`
  std::vector<bool> periodic;                ///< per entry: 2π-periodic (every step of it a rotation with slope ±1)
  /// Per entry: −1 when OpenSim's speed is the rate; 0, 1, 2 when it is that component of
  /// ω_FM in F (the rotations of an ellipsoid mobilizer, in chain order).
  std::vector<int> angular_velocity_component;
  Eigen::VectorXd reference;  ///< all coordinates: the defaults (locked ones stay there)
};

/// The inverse of joint `joint` of `joints`. Throws std::out_of_range for a bad index.
JointCoordinateInverse jointCoordinateInverse(const JointCoordinates& joints, int joint);

struct JointCoordinateFit {
  Eigen::VectorXd x;             ///< all coordinates: the joint's solved, the others from the reference
  double residual = 0.0;         ///< |e| at the solution (m and rad mixed); ~1e-15 for a pose the joint reaches
  double range_violation = 0.0;  ///< Σ of the distances outside the ranges (0: all in range)
  int iterations = 0;            ///< Gauss–Newton steps over all starts
  int starts = 1;
};

/// The joint's coordinates at the pose given by `frames` (one per model body).
JointCoordinateFit fitJointCoordinates(const JointCoordinateInverse& inverse, const std::vector<BodyFrame>& frames);

/// OpenSim's generalised speed of each entry of inverse.coordinates at coordinates x, as rows
/// on the velocity blocks of the joint's child (columns 0–5) and parent (6–11).
JointDriverRows jointSpeedRows(const JointCoordinateInverse& inverse, const Eigen::VectorXd& x,
                               const std::vector<BodyFrame>& frames);

}  // namespace girdle
