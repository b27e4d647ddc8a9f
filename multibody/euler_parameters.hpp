// Euler parameters (unit quaternions) for fully Cartesian multibody kinematics.
//
// Theory. A body's orientation is p = (e0, e) = (e0, e1, e2, e3), |p| = 1, with the
// Hamilton product, so that a body-frame vector s' maps to the global frame as
//     s = A(p) s' = p ⊗ (0, s') ⊗ p*,
//     A(p) = (e0² − eᵀe) I + 2 e eᵀ + 2 e0 ẽ,      ẽ the cross-product matrix of e.
// With G(p) = [−e, e0 I + ẽ] and L(p) = [−e, e0 I − ẽ] (3×4):
//     A = G Lᵀ,   ω = 2 G ṗ (global angular velocity),   ω' = 2 L ṗ (body frame),
//     ṗ = ½ Lᵀ ω' = ½ p ⊗ (0, ω').
// girdle's velocity coordinates are (ṙ, ω') per body; a velocity-space increment δω' is
// put onto p by p ← p ⊗ exp(δω'/2) (see integrateRotation), never by adding to p.
// The formulas hold for non-unit p as well (A is then |p|² times a rotation), which is
// what the derivative tests at non-unit quaternions exercise.
//
// Reference: Nikravesh, Computer-Aided Analysis of Mechanical Systems (1988), ch. 6, whose
// G and L are these with the sign of ẽ swapped (his A maps the other way round).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace girdle {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;  // Euler parameters (e0, e1, e2, e3)
using Mat3 = Eigen::Matrix3d;
using Mat34 = Eigen::Matrix<double, 3, 4>;

/// Cross-product matrix: skew(a) b = a × b.
Mat3 skew(const Vec3& a);

/// Hamilton product a ⊗ b.
Vec4 quatMultiply(const Vec4& a, const Vec4& b);
Vec4 quatConjugate(const Vec4& p);
/// Product with a pure quaternion: p ⊗ (0, w) and (0, w) ⊗ p.
Vec4 quatTimesPure(const Vec4& p, const Vec3& w);
Vec4 pureTimesQuat(const Vec3& w, const Vec4& p);

/// Rotation matrix A(p) mapping body-frame vectors to the global frame.
Mat3 rotationMatrix(const Vec4& p);
Mat34 matrixG(const Vec4& p);
Mat34 matrixL(const Vec4& p);

/// Euler parameters of a rotation matrix (Shepperd's method), e0 >= 0.
Vec4 eulerParametersFromMatrix(const Mat3& R);
/// Euler parameters of a rotation by |phi| about phi/|phi| (rotation vector).
Vec4 eulerParametersFromRotationVector(const Vec3& phi);
/// Rotation vector of a unit quaternion (inverse of the above, angle in [0, π]).
Vec3 rotationVectorFromEulerParameters(const Vec4& p);

/// p ⊗ exp(δω'/2): applies a body-frame rotation increment, keeps |p|.
Vec4 integrateRotation(const Vec4& p, const Vec3& delta_w_body);

/// True when R is orthonormal with det +1 to within tol (max element error).
bool isRotationMatrix(const Mat3& R, double tol);

}  // namespace girdle
