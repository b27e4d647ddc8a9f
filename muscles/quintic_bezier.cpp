#include "muscles/quintic_bezier.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace girdle {

namespace {

std::string describePoint(double x, double y) {
  std::ostringstream s;
  s.precision(10);
  s << "(" << x << ", " << y << ")";
  return s.str();
}

// Value and first two derivatives of one coordinate's quintic Bézier polynomial at u, by the
// Bernstein forms of the header (degree 5, 4 and 3).
void bernstein(const std::array<double, 6>& p, double u, double& value, double& d1, double& d2) {
  const double v = 1.0 - u;
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  const double v2 = v * v, v3 = v2 * v, v4 = v3 * v, v5 = v4 * v;
  value =
      v5 * p[0] + 5.0 * v4 * u * p[1] + 10.0 * v3 * u2 * p[2] + 10.0 * v2 * u3 * p[3] + 5.0 * v * u4 * p[4] + u5 * p[5];
  d1 = 5.0 * (v4 * (p[1] - p[0]) + 4.0 * v3 * u * (p[2] - p[1]) + 6.0 * v2 * u2 * (p[3] - p[2]) +
              4.0 * v * u3 * (p[4] - p[3]) + u4 * (p[5] - p[4]));
  d2 = 20.0 * (v3 * (p[2] - 2.0 * p[1] + p[0]) + 3.0 * v2 * u * (p[3] - 2.0 * p[2] + p[1]) +
               3.0 * v * u2 * (p[4] - 2.0 * p[3] + p[2]) + u3 * (p[5] - 2.0 * p[4] + p[3]));
}

}  // namespace

QuinticBezierSegment quinticBezierCorner(double x0, double y0, double dydx0, double x1, double y1, double dydx1,
                                         double c) {
  if (!(std::isfinite(x0) && std::isfinite(y0) && std::isfinite(dydx0) && std::isfinite(x1) && std::isfinite(y1) &&
        std::isfinite(dydx1)))
    throw std::invalid_argument("corner points and slopes must be finite");
  if (!(x1 > x0))
    throw std::invalid_argument("corner end x " + std::to_string(x1) + " is not after start x " + std::to_string(x0));
  if (!(c > 0.0 && c <= 1.0)) throw std::invalid_argument("corner curviness must lie in (0, 1]");
  // Where the two tangent lines meet.
  const double xc = std::abs(dydx0 - dydx1) > std::sqrt(std::numeric_limits<double>::epsilon())
                        ? (y1 - y0 - dydx1 * x1 + dydx0 * x0) / (dydx0 - dydx1)
                        : 0.5 * (x0 + x1);
  const double yc = y1 + dydx1 * (xc - x1);
  const double a = (xc - x0) * (xc - x0) + (yc - y0) * (yc - y0);
  const double b = (xc - x1) * (xc - x1) + (yc - y1) * (yc - y1);
  const double chord = (x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0);
  if (!(chord > a && chord > b && xc > x0 && xc < x1))
    throw std::invalid_argument("the tangent lines from " + describePoint(x0, y0) + " (slope " + std::to_string(dydx0) +
                                ") and " + describePoint(x1, y1) + " (slope " + std::to_string(dydx1) + ") meet at " +
                                describePoint(xc, yc) + ", which does not make a C-shaped corner between them");
  QuinticBezierSegment s;
  const double xm0 = x0 + c * (xc - x0), ym0 = y0 + c * (yc - y0);
  const double xm1 = x1 + c * (xc - x1), ym1 = y1 + c * (yc - y1);
  s.x = {x0, xm0, xm0, xm1, xm1, x1};
  s.y = {y0, ym0, ym0, ym1, ym1, y1};
  return s;
}

BezierPoint evaluateBezier(const QuinticBezierSegment& s, double u) {
  BezierPoint p;
  bernstein(s.x, u, p.x, p.dx, p.ddx);
  bernstein(s.y, u, p.y, p.dy, p.ddy);
  return p;
}

QuinticBezierCurve::QuinticBezierCurve(const QuinticBezierSegment* segments, std::size_t count, double slope_begin,
                                       double slope_end)
    : count_(count), slope_begin_(slope_begin), slope_end_(slope_end) {
  if (count == 0 || count > kMaxSegments)
    throw std::invalid_argument("a quintic Bezier curve needs 1 to " + std::to_string(kMaxSegments) + " segments");
  for (std::size_t i = 0; i < count; ++i) {
    segments_[i] = segments[i];
    const QuinticBezierSegment& s = segments[i];
    for (int k = 1; k < 6; ++k)
      if (!(s.x[k] >= s.x[k - 1]))
        throw std::invalid_argument("segment " + std::to_string(i) + ": x control points must not decrease");
    if (!(s.x[5] > s.x[0])) throw std::invalid_argument("segment " + std::to_string(i) + " has no extent in x");
    if (i > 0) {
      const QuinticBezierSegment& prev = segments[i - 1];
      if (std::abs(prev.x[5] - s.x[0]) > 1e-12 || std::abs(prev.y[5] - s.y[0]) > 1e-12)
        throw std::invalid_argument("segment " + std::to_string(i) + " does not start where segment " +
                                    std::to_string(i - 1) + " ends");
    }
  }
  y_begin_ = segments_[0].y[0];
  y_end_ = segments_[count_ - 1].y[5];
}

std::size_t QuinticBezierCurve::segmentOf(double x) const {
  std::size_t i = 0;
  while (i + 1 < count_ && x > segments_[i].x[5]) ++i;
  return i;
}

double QuinticBezierCurve::parameterOf(std::size_t segment, double x) const {
  const QuinticBezierSegment& s = segments_[segment];
  if (!(x > s.x[0])) return 0.0;
  if (!(x < s.x[5])) return 1.0;
  // x(u) is strictly increasing (header comment): Newton's method, each step kept inside the
  // bracket [lo, hi] that holds the root (bisection when a step would leave it).
  double lo = 0.0, hi = 1.0;
  double u = (x - s.x[0]) / (s.x[5] - s.x[0]);
  for (int iteration = 0; iteration < 100; ++iteration) {
    double xu = 0.0, dxu = 0.0, ddxu = 0.0;
    bernstein(s.x, u, xu, dxu, ddxu);
    const double f = xu - x;
    if (f == 0.0) return u;
    if (f > 0.0)
      hi = u;
    else
      lo = u;
    double next = dxu > 0.0 ? u - f / dxu : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = std::abs(next - u);
    u = next;
    if (step <= 1e-15 || hi - lo <= 1e-15) break;
  }
  return u;
}

CurveValue QuinticBezierCurve::evaluate(double x) const {
  if (x < xBegin()) return {y_begin_ + slope_begin_ * (x - xBegin()), slope_begin_};
  if (x > xEnd()) return {y_end_ + slope_end_ * (x - xEnd()), slope_end_};
  const std::size_t i = segmentOf(x);
  const BezierPoint p = evaluateBezier(segments_[i], parameterOf(i, x));
  return {p.y, p.dy / p.dx};
}

double QuinticBezierCurve::secondDerivative(double x) const {
  if (x < xBegin() || x > xEnd()) return 0.0;
  const std::size_t i = segmentOf(x);
  const BezierPoint p = evaluateBezier(segments_[i], parameterOf(i, x));
  return (p.ddy * p.dx - p.dy * p.ddx) / (p.dx * p.dx * p.dx);
}

}  // namespace girdle
