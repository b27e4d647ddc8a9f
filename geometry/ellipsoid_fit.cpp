#include "geometry/ellipsoid_fit.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace girdle {

double radialDistance(const Vec3& p, const Vec3& centre, const Vec3& semi_axes) {
  const Vec3 d = p - centre;
  const double rho = d.cwiseQuotient(semi_axes).norm();
  if (rho == 0.0) return -semi_axes.minCoeff();  // at the centre: inside by at least the shortest axis
  return d.norm() * (1.0 - 1.0 / rho);
}

namespace {

using Params = Eigen::Matrix<double, 6, 1>;  // centre, semi-axes

Eigen::VectorXd residuals(const Eigen::Matrix3Xd& pts, const Params& x, const Params& x0, double lambda) {
  const Eigen::Index n = pts.cols();
  Eigen::VectorXd r(n + 6);
  for (Eigen::Index i = 0; i < n; ++i) r[i] = radialDistance(pts.col(i), x.head<3>(), x.tail<3>());
  r.tail<6>() = std::sqrt(static_cast<double>(n)) * lambda * (x - x0);
  return r;
}

}  // namespace

EllipsoidFit fitEllipsoid(const Eigen::Matrix3Xd& points, const Vec3& centre0, const Vec3& semi_axes0,
                          const EllipsoidFitOptions& o) {
  EllipsoidFit out;
  out.points = static_cast<int>(points.cols());
  Params x0;
  x0 << centre0, semi_axes0;
  Params x = x0;
  if (points.cols() < 6 && o.prior_weight <= 0.0) {
    out.message = "an ellipsoid fit without a prior needs at least 6 points";
    return out;
  }
  Eigen::VectorXd r = residuals(points, x, x0, o.prior_weight);
  double cost = r.squaredNorm(), mu = 1e-3;
  Eigen::MatrixXd J(r.size(), 6);
  for (int it = 0; it < o.max_iterations; ++it) {
    out.iterations = it + 1;
    for (int j = 0; j < 6; ++j) {
      Params xp = x;
      const double h = 1e-7 * std::max(1.0, std::abs(x[j]));
      xp[j] += h;
      J.col(j) = (residuals(points, xp, x0, o.prior_weight) - r) / h;
    }
    const Eigen::Matrix<double, 6, 6> H = J.transpose() * J;
    const Params g = J.transpose() * r;
    bool stepped = false;
    for (int tries = 0; tries < 30 && !stepped; ++tries) {
      Eigen::Matrix<double, 6, 6> A = H;
      A.diagonal() += mu * H.diagonal().cwiseMax(1e-12);
      Params xn = x - A.ldlt().solve(g);
      xn.tail<3>() = xn.tail<3>().cwiseMax(o.min_semi_axis_m);
      const Eigen::VectorXd rn = residuals(points, xn, x0, o.prior_weight);
      const double cn = rn.squaredNorm();
      if (std::isfinite(cn) && cn < cost) {
        const bool small = (xn - x).cwiseAbs().maxCoeff() < 1e-10 || cost - cn < 1e-14 * cost;
        x = xn;
        r = rn;
        cost = cn;
        mu = std::max(mu / 3.0, 1e-9);
        stepped = true;
        if (small) out.converged = true;
      } else {
        mu *= 4.0;
      }
    }
    if (!stepped) out.converged = true;  // no descent left: a minimum to round-off
    if (out.converged) break;
  }
  if (!out.converged)
    out.message = "the ellipsoid fit did not converge in " + std::to_string(o.max_iterations) + " iterations";
  out.centre = x.head<3>();
  out.semi_axes = x.tail<3>();
  if (points.cols() > 0) {
    const Eigen::VectorXd d = r.head(points.cols());
    out.rms_m = std::sqrt(d.squaredNorm() / static_cast<double>(points.cols()));
    out.max_m = d.cwiseAbs().maxCoeff();
  }
  return out;
}

}  // namespace girdle
