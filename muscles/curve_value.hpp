// A curve's value together with its exact first derivative with respect to the curve's
// argument (normalised fibre length l̃ or normalised fibre velocity ṽ). Every Hill curve in
// muscles/ returns this pair, so that callers never difference a curve numerically.
// Units: both members are dimensionless (the curves map dimensionless to dimensionless).
#pragma once

namespace girdle {

struct CurveValue {
  double value = 0.0;       ///< the curve at the argument
  double derivative = 0.0;  ///< d value / d argument (one-sided where the curve has a kink; see each curve)
};

}  // namespace girdle
