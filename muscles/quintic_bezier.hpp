// Curves made of quintic Bézier segments joined end to end, the construction behind OpenSim's
// Millard 2012 muscle curves (Millard, Uchida, Seth & Delp 2013, "Flexing computational
// muscle: modeling and simulation of musculotendon dynamics", J Biomech Eng 135:021005,
// appendix; OpenSim's SegmentedQuinticBezierToolkit and SmoothSegmentedFunction). The curves
// built from them are in muscles/millard2012_curves.hpp. Code and wording are girdle's own.
//
// One segment is the planar quintic Bézier curve with control points P_i = (x_i, y_i),
//   P(u) = Σ_{i=0..5} C(5,i) (1 − u)^(5−i) u^i P_i,   u ∈ [0, 1],
// with parametric derivatives (Bernstein polynomials B_{i,n} of one degree less each time)
//   P'(u)  = 5  Σ_{i=0..4} B_{i,4}(u) (P_{i+1} − P_i),
//   P''(u) = 20 Σ_{i=0..3} B_{i,3}(u) (P_{i+2} − 2 P_{i+1} + P_i).
// As a function y(x) (x(u) strictly increasing, below) the chain rule gives
//   dy/dx   = y'(u) / x'(u),
//   d²y/dx² = (y''(u) x'(u) − y'(u) x''(u)) / x'(u)³.
//
// Corner segment. Given two end points E0 = (x0, y0), E1 = (x1, y1) with slopes s0, s1, the
// two tangent lines meet at C = (xc, yc):
//   xc = (y1 − y0 − s1 x1 + s0 x0) / (s0 − s1),   yc = y1 + s1 (xc − x1)
// (xc = (x0 + x1)/2 when |s0 − s1| ≤ √ε: parallel lines). The control points are
//   P0 = E0,  P1 = P2 = E0 + c (C − E0),  P3 = P4 = E1 + c (C − E1),  P5 = E1,
// with the curviness c ∈ (0, 1] (c → 0: nearly the straight chord; c = 1: the sharp corner;
// OpenSim's muscle curves use c = 0.1 + 0.8 k for a user curviness k ∈ [0, 1]).
// Consequences used throughout:
//   · P1 − P0 is along the tangent line at E0 and P5 − P4 along the one at E1, so the
//     segment leaves E0 with slope s0 and arrives at E1 with slope s1;
//   · P2 − 2P1 + P0 = P0 − P1 is parallel to P'(0) = 5 (P1 − P0), so d²y/dx² = 0 at u = 0
//     (and likewise at u = 1): segments whose shared end has the same slope join C² (value,
//     slope and a zero curvature on both sides), and a segment meets a straight extension C².
// The corner must be C-shaped: the chord |E0E1| must be longer than both |E0C| and |E1C|
// (OpenSim refuses other inputs too: they would make an S), and, for y to be a function of
// x, x0 < xc < x1 (OpenSim does not check this; its muscle curves satisfy it).
// quinticBezierCorner throws std::invalid_argument otherwise.
//
// x → u. With x0 < xc < x1 and 0 < c the x control points satisfy
// x0 < x_{1,2} ≤ x_{3,4} < x1, so the differences of consecutive x control points are ≥ 0
// with the first and last > 0: x'(u) > 0 on [0, 1] and x(u) is strictly increasing. The u of a
// given x is the one root of x(u) − x in [0, 1], found by Newton's method kept inside a
// bisection bracket, to |Δu| ≤ 1e-15 (OpenSim starts Newton from a cubic-spline guess and
// stops at 100 ε). The value y(u) and the derivatives above are then exact to rounding.
//
// A QuinticBezierCurve is a sequence of segments, each starting where the previous one ends;
// on [x_begin, x_end] the segment containing x is evaluated, outside it the curve continues
// as the straight line through its end point with its end slope (OpenSim's linear
// extrapolation), so it is C² everywhere when its segments are corners as above.
// Units: none (the muscle curves are dimensionless).
#pragma once

#include <array>
#include <cstddef>

#include "muscles/curve_value.hpp"

namespace girdle {

struct QuinticBezierSegment {
  std::array<double, 6> x{};  ///< control points' x
  std::array<double, 6> y{};  ///< control points' y
};

/// The corner segment from (x0, y0) with slope dydx0 to (x1, y1) with slope dydx1 and
/// curviness c ∈ (0, 1] (header comment). Throws std::invalid_argument when x1 ≤ x0, c is
/// outside (0, 1] or the tangent lines do not make a C-shaped corner with x0 < xc < x1.
QuinticBezierSegment quinticBezierCorner(double x0, double y0, double dydx0, double x1, double y1, double dydx1,
                                         double curviness);

/// A point of one segment in u: x(u), y(u) and their first two parametric derivatives.
struct BezierPoint {
  double x = 0.0, y = 0.0;
  double dx = 0.0, dy = 0.0;    ///< dx/du, dy/du
  double ddx = 0.0, ddy = 0.0;  ///< d²x/du², d²y/du²
};
BezierPoint evaluateBezier(const QuinticBezierSegment& s, double u);

class QuinticBezierCurve {
 public:
  static constexpr std::size_t kMaxSegments = 5;  // the active force–length curve has five

  QuinticBezierCurve() = default;
  /// Segments in order of x; each must start where the previous one ends (to 1e-12) and
  /// have x0 < x5. The straight extensions take the end values of the first and last
  /// segments and the given end slopes (the corners' own slopes: the slope computed from the
  /// control points would carry rounding, and OpenSim also passes them in). Throws
  /// std::invalid_argument for segments that do not join or more than kMaxSegments.
  QuinticBezierCurve(const QuinticBezierSegment* segments, std::size_t count, double slope_begin, double slope_end);

  /// y(x) and dy/dx (linear extension outside [xBegin, xEnd]).
  CurveValue evaluate(double x) const;
  /// d²y/dx² (zero outside [xBegin, xEnd]).
  double secondDerivative(double x) const;

  double xBegin() const { return segments_[0].x[0]; }
  double xEnd() const { return segments_[count_ - 1].x[5]; }
  std::size_t segmentCount() const { return count_; }
  const QuinticBezierSegment& segment(std::size_t i) const { return segments_[i]; }
  /// The segment holding x (clamped to the first or last) and the u of x in it.
  std::size_t segmentOf(double x) const;
  double parameterOf(std::size_t segment, double x) const;

 private:
  std::array<QuinticBezierSegment, kMaxSegments> segments_{};
  std::size_t count_ = 0;
  double y_begin_ = 0.0, slope_begin_ = 0.0, y_end_ = 0.0, slope_end_ = 0.0;
};

}  // namespace girdle
