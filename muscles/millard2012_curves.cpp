#include "muscles/millard2012_curves.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "multibody/model_error.hpp"

namespace girdle {

namespace {

const std::string kElement = "Millard2012 curves";
const double kRootEps = std::sqrt(std::numeric_limits<double>::epsilon());

std::string number(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

// Throws the ModelError of one parameter when `ok` fails.
void require(bool ok, const std::string& field, double value, const std::string& rule) {
  if (!ok) throw ModelError(kElement, field, "must satisfy " + rule + " (got " + number(value) + ")");
}

void requireCurviness(double k, const std::string& field) { require(k >= 0.0 && k <= 1.0, field, k, "0 <= k <= 1"); }

// A corner, with a failure blamed on the curve it belongs to.
QuinticBezierSegment corner(const std::string& curve, double x0, double y0, double s0, double x1, double y1, double s1,
                            double c) {
  try {
    return quinticBezierCorner(x0, y0, s0, x1, y1, s1, c);
  } catch (const std::invalid_argument& e) {
    throw ModelError(kElement, curve, std::string("its parameters make no smooth corner: ") + e.what());
  }
}

QuinticBezierCurve buildActiveForceLength(const Millard2012CurveParameters::ActiveForceLength& p) {
  const std::string f = "ActiveForceLengthCurve.";
  const double l0 = p.min_norm_active_fiber_length, l1 = p.transition_norm_fiber_length, l2 = 1.0;
  const double l3 = p.max_norm_active_fiber_length, s = p.shallow_ascending_slope, ymin = p.minimum_value;
  for (double v : {l0, l1, l3, s, ymin})
    if (!std::isfinite(v)) throw ModelError(kElement, "ActiveForceLengthCurve", "parameters must be finite");
  require(l0 >= 0.0, f + "min_norm_active_fiber_length", l0, "0 <= min_norm_active_fiber_length");
  require(l1 > l0 + kRootEps, f + "transition_norm_fiber_length", l1,
          "min_norm_active_fiber_length < transition_norm_fiber_length");
  require(l2 > l1 + kRootEps, f + "transition_norm_fiber_length", l1, "transition_norm_fiber_length < 1");
  require(l3 > l2 + kRootEps, f + "max_norm_active_fiber_length", l3, "1 < max_norm_active_fiber_length");
  require(ymin >= 0.0, f + "minimum_value", ymin, "minimum_value >= 0");
  require(s >= 0.0 && s < (1.0 - ymin) / (l2 - l1), f + "shallow_ascending_slope", s,
          "0 <= shallow_ascending_slope < (1 - minimum_value)/(1 - transition_norm_fiber_length) = " +
              number((1.0 - ymin) / (l2 - l1)));
  const double c = millardCornerCurviness(1.0);
  const double delta = 0.05 * l2;  // half-width of the plateau's shoulder
  const double ls = l2 - delta;
  const double y1 = 1.0 - s * (ls - l1);
  const double xb = l0 + 0.5 * (l1 - l0), yb = 0.5 * y1, sb = 1.25 * y1 / (l1 - l0);
  const double xc = l1 + 0.5 * (ls - l1), yc = y1 + 0.5 * (1.0 - y1);
  const double xe = (l2 + delta) + 0.5 * (l3 - (l2 + delta)), ye = 0.5, se = -1.0 / ((l3 - delta) - (l2 + delta));
  const std::string name = "ActiveForceLengthCurve";
  const QuinticBezierSegment segments[] = {
      corner(name, l0, ymin, 0.0, xb, yb, sb, c), corner(name, xb, yb, sb, xc, yc, s, c),
      corner(name, xc, yc, s, l2, 1.0, 0.0, c), corner(name, l2, 1.0, 0.0, xe, ye, se, c),
      corner(name, xe, ye, se, l3, ymin, 0.0, c)};
  return QuinticBezierCurve(segments, 5, 0.0, 0.0);
}

QuinticBezierCurve buildForceVelocity(const Millard2012CurveParameters::ForceVelocity& p) {
  const std::string f = "ForceVelocityCurve.";
  const double sc = p.concentric_slope_at_vmax, scn = p.concentric_slope_near_vmax, si = p.isometric_slope;
  const double se = p.eccentric_slope_at_vmax, sen = p.eccentric_slope_near_vmax;
  const double fe = p.max_eccentric_velocity_force_multiplier;
  for (double v : {sc, scn, si, se, sen, fe, p.concentric_curviness, p.eccentric_curviness})
    if (!std::isfinite(v)) throw ModelError(kElement, "ForceVelocityCurve", "parameters must be finite");
  require(fe > 1.0, f + "max_eccentric_velocity_force_multiplier", fe, "max_eccentric_velocity_force_multiplier > 1");
  require(sc >= 0.0 && sc < 1.0, f + "concentric_slope_at_vmax", sc, "0 <= concentric_slope_at_vmax < 1");
  require(scn > sc && scn <= 1.0, f + "concentric_slope_near_vmax", scn,
          "concentric_slope_at_vmax < concentric_slope_near_vmax <= 1");
  require(si > 1.0, f + "isometric_slope", si, "isometric_slope > 1");
  require(se >= 0.0 && se < fe - 1.0, f + "eccentric_slope_at_vmax", se,
          "0 <= eccentric_slope_at_vmax < max_eccentric_velocity_force_multiplier - 1");
  require(sen >= se && sen < fe - 1.0, f + "eccentric_slope_near_vmax", sen,
          "eccentric_slope_at_vmax <= eccentric_slope_near_vmax < max_eccentric_velocity_force_multiplier - 1");
  requireCurviness(p.concentric_curviness, f + "concentric_curviness");
  requireCurviness(p.eccentric_curviness, f + "eccentric_curviness");
  const double cc = millardCornerCurviness(p.concentric_curviness), ce = millardCornerCurviness(p.eccentric_curviness);
  const double y_near_c = 0.5 * (scn + sc) * 0.1, y_near_e = fe - 0.5 * (sen + se) * 0.1;
  const std::string name = "ForceVelocityCurve";
  const QuinticBezierSegment segments[] = {
      corner(name, -1.0, 0.0, sc, -0.9, y_near_c, scn, cc), corner(name, -0.9, y_near_c, scn, 0.0, 1.0, si, cc),
      corner(name, 0.0, 1.0, si, 0.9, y_near_e, sen, ce), corner(name, 0.9, y_near_e, sen, 1.0, fe, se, ce)};
  return QuinticBezierCurve(segments, 4, sc, se);
}

QuinticBezierCurve buildFiberForceLength(const Millard2012CurveParameters::FiberForceLength& p) {
  const std::string f = "FiberForceLengthCurve.";
  const int given = int(p.stiffness_at_low_force.has_value()) + int(p.stiffness_at_one_norm_force.has_value()) +
                    int(p.curviness.has_value());
  if (given != 0 && given != 3)
    throw ModelError(kElement, "FiberForceLengthCurve",
                     "stiffness_at_low_force, stiffness_at_one_norm_force and curviness must be given all three or "
                     "none (OpenSim's rule)");
  const double e0 = p.strain_at_zero_force, e1 = p.strain_at_one_norm_force;
  const double k_low = p.stiffnessAtLowForceInUse(), k_iso = p.stiffnessAtOneNormForceInUse(), k = p.curvinessInUse();
  for (double v : {e0, e1, k_low, k_iso, k})
    if (!std::isfinite(v)) throw ModelError(kElement, "FiberForceLengthCurve", "parameters must be finite");
  require(e1 > e0, f + "strain_at_one_norm_force", e1, "strain_at_one_norm_force > strain_at_zero_force");
  require(k_iso > 1.0 / (e1 - e0), f + "stiffness_at_one_norm_force", k_iso,
          "stiffness_at_one_norm_force > 1/(strain_at_one_norm_force - strain_at_zero_force)");
  require(k_low > 0.0 && k_low < 1.0 / (e1 - e0), f + "stiffness_at_low_force", k_low,
          "0 < stiffness_at_low_force < 1/(strain_at_one_norm_force - strain_at_zero_force)");
  requireCurviness(k, f + "curviness");
  const double c = millardCornerCurviness(k);
  const double x_zero = 1.0 + e0, x_iso = 1.0 + e1;
  const double delta = std::min(0.1 / k_iso, 0.1 * (x_iso - x_zero));
  const double x_low = x_zero + delta, y_low = k_low * 0.5 * delta;  // on the line of slope kLow from (xZ + Δ/2, 0)
  const std::string name = "FiberForceLengthCurve";
  const QuinticBezierSegment segments[] = {corner(name, x_zero, 0.0, 0.0, x_low, y_low, k_low, c),
                                           corner(name, x_low, y_low, k_low, x_iso, 1.0, k_iso, c)};
  return QuinticBezierCurve(segments, 2, 0.0, k_iso);
}

}  // namespace

Millard2012Curves::Millard2012Curves(const Millard2012CurveParameters& parameters)
    : parameters_(parameters),
      active_(buildActiveForceLength(parameters.active_force_length)),
      force_velocity_(buildForceVelocity(parameters.force_velocity)),
      passive_(buildFiberForceLength(parameters.fiber_force_length)) {}

Millard2012Curves Millard2012Curves::fromCurves(const QuinticBezierCurve& active_force_length,
                                                const QuinticBezierCurve& force_velocity,
                                                const QuinticBezierCurve& fiber_force_length) {
  return Millard2012Curves(active_force_length, force_velocity, fiber_force_length);
}

}  // namespace girdle
