// Fitting an ellipsoid of known axes to points near its surface: the scapulothoracic gliding
// surface of a subject from the positions its scapula contact points take over a motion (as
// Seth et al. 2016 fit the thoracic ellipsoid of their scapulothoracic joint to measured
// scapula landmarks).
//
// Unknowns: the centre c and the semi-axes a (6 numbers); the axes are those of the frame the
// points are given in (the model's ellipsoid frame). Residual of point p: its radial distance
// from the surface,
//     d(p) = |p − c| (1 − 1/ρ),   ρ = |diag(a)⁻¹ (p − c)|,
// the distance along the ray from the centre (exact on a sphere, and within a few per cent of
// the normal distance for the mild eccentricities of a rib cage). Points of one motion cover
// only a patch of the surface, so the semi-axes and centre along directions the patch does
// not curve in are weakly determined; a prior keeps them near an initial ellipsoid (the
// scaled model's):
//     minimise  Σ_i d(p_i)²  +  N λ² (|a − a₀|² + |c − c₀|²),
// λ dimensionless (λ = 0.05: moving a semi-axis by 10 mm must buy 0.5 mm of RMS distance).
// Levenberg–Marquardt with a forward-difference Jacobian (6 columns: cheap and robust).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "multibody/euler_parameters.hpp"

namespace girdle {

struct EllipsoidFitOptions {
  double prior_weight = 0.05;  // λ (0: no prior)
  int max_iterations = 200;
  double min_semi_axis_m = 0.01;
};

struct EllipsoidFit {
  Vec3 centre = Vec3::Zero();
  Vec3 semi_axes = Vec3::Zero();
  double rms_m = 0.0;  // of d over the points
  double max_m = 0.0;
  int points = 0;
  int iterations = 0;
  bool converged = false;
  std::string message;
};

/// Points (3 × N) in the ellipsoid's frame; `centre0`, `semi_axes0` the start and prior.
EllipsoidFit fitEllipsoid(const Eigen::Matrix3Xd& points, const Vec3& centre0, const Vec3& semi_axes0,
                          const EllipsoidFitOptions& options = {});

/// The radial distance d(p) above.
double radialDistance(const Vec3& p, const Vec3& centre, const Vec3& semi_axes);

}  // namespace girdle
