// Building blocks shared by the joint constraints: each writes the residual, the two
// velocity-space Jacobian blocks and γ of one elementary condition. Derivations are in
// docs/conventions.md §3; each is tested against finite differences in
// tests/test_constraints.cpp.
#pragma once

#include "multibody/constraint.hpp"

namespace girdle::terms {

/// Three rows: (r_A + R_A s_A) − (r_B + R_B s_B) = 0 (a point of A meets a point of B).
void pointsCoincideResidual(const BodyFrame& a, const Vec3& s_A, const BodyFrame& b, const Vec3& s_B, double* out);
void pointsCoincideJacobian(const BodyFrame& a, const Vec3& s_A, const BodyFrame& b, const Vec3& s_B, RowBlock& ja,
                            RowBlock& jb, int row);
void pointsCoincideGamma(const BodyFrame& a, const Vec3& s_A, const BodyFrame& b, const Vec3& s_B, const BodyTwist& va,
                         const BodyTwist& vb, double* out);

/// One row: (R_A u_A) · (R_B u_B) = 0 (a vector of A stays perpendicular to a vector of B).
double perpendicularResidual(const BodyFrame& a, const Vec3& u_A, const BodyFrame& b, const Vec3& u_B);
void perpendicularJacobian(const BodyFrame& a, const Vec3& u_A, const BodyFrame& b, const Vec3& u_B, RowBlock& ja,
                           RowBlock& jb, int row);
double perpendicularGamma(const BodyFrame& a, const Vec3& u_A, const BodyFrame& b, const Vec3& u_B, const BodyTwist& va,
                          const BodyTwist& vb);

/// Three rows: 2·vec((p_A ⊗ c_AB)* ⊗ p_B) = 0, the orientation of B relative to A equals
/// c_AB. Near the solution the residual is the rotation-vector error (rad).
void orientationResidual(const BodyFrame& a, const Vec4& c_AB, const BodyFrame& b, double* out);
void orientationJacobian(const BodyFrame& a, const Vec4& c_AB, const BodyFrame& b, RowBlock& ja, RowBlock& jb, int row);
void orientationGamma(const BodyFrame& a, const Vec4& c_AB, const BodyFrame& b, const BodyTwist& va,
                      const BodyTwist& vb, double* out);

}  // namespace girdle::terms
