// OpenSim's SimmSpline: the interpolating cubic spline of Forsythe, Malcolm & Moler
// (Computer Methods for Mathematical Computations, 1977, routine SPLINE), as OpenSim's
// SimmSpline evaluates it (read from opensim-core OpenSim/Common/SimmSpline.cpp; girdle's code
// is its own). It describes, among others, the MovingPathPoints of the thoracoscapular model
// (the LatissimusDorsi points on the thorax as functions of shoulder_elv).
//
// Theory. Knots x_0 < … < x_{n−1} with values y_i. On [x_i, x_{i+1}], with h = x − x_i,
//     s(x) = y_i + h (b_i + h (c_i + h d_i)),
// twice continuously differentiable. The scaled second derivatives σ_i = s''(x_i)/6 solve the
// tridiagonal system of C² continuity, closed by FMM's end conditions: the third derivative
// at each end equals that of the cubic interpolating the first (last) four points, so that
// data from one cubic polynomial are reproduced exactly. With three knots those cubics do not
// exist and the end rows demand equal σ at both ends of each end interval: the one parabola
// through the three points. With two knots the spline is the straight line.
//
// Outside [x_0, x_{n−1}] OpenSim extrapolates linearly with the end slope (b_0 at the left,
// the slope of the last cubic at x_{n−1} at the right); the second derivative is 0 there. A
// point within 2e-13 of an end knot takes that knot's value exactly (OpenSim's
// EQUAL_WITHIN_ERROR). Knot spacings below 1e-7 are raised to 1e-7 in the coefficients, as
// OpenSim's TINY_NUMBER does (girdle's reader refuses non-increasing knots before that).
//
// Units: whatever x and y carry (rad and m for a MovingPathPoint); derivatives in y per x.
#pragma once

#include <vector>

namespace girdle {

class SimmSpline {
 public:
  /// Throws std::invalid_argument unless x and y have the same size ≥ 2, every value is
  /// finite and x is strictly increasing.
  SimmSpline(std::vector<double> x, std::vector<double> y);

  double value(double x) const;
  double derivative(double x) const;
  double secondDerivative(double x) const;

  const std::vector<double>& knots() const { return x_; }
  const std::vector<double>& values() const { return y_; }

 private:
  /// The interval [x_k, x_{k+1}] holding x (x inside the knots).
  std::size_t interval(double x) const;

  std::vector<double> x_, y_;
  std::vector<double> b_, c_, d_;  // per knot: s = y + h (b + h (c + h d))
};

}  // namespace girdle
