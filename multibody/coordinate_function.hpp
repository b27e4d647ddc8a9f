// A function of one coordinate as OpenSim model files write them for the location of a
// MovingPathPoint: Constant, LinearFunction (slope · x + intercept), SimmSpline
// (multibody/simm_spline.hpp) and MultiplierFunction (scale × any of these, nested scales
// multiplying). Value and first and second derivatives with respect to the coordinate.
#pragma once

#include <optional>

#include "multibody/simm_spline.hpp"

namespace girdle {

class CoordinateFunction {
 public:
  /// The constant 0.
  CoordinateFunction() = default;
  static CoordinateFunction constant(double value);
  static CoordinateFunction linear(double slope, double intercept);
  static CoordinateFunction spline(SimmSpline spline);
  /// factor × this (OpenSim's MultiplierFunction).
  CoordinateFunction scaled(double factor) const;

  double value(double x) const;
  double derivative(double x) const;
  double secondDerivative(double x) const;
  /// True for a Constant (its derivative is zero everywhere).
  bool isConstant() const { return kind_ == Kind::kConstant; }

 private:
  enum class Kind { kConstant, kLinear, kSpline };
  Kind kind_ = Kind::kConstant;
  double scale_ = 1.0;
  double a_ = 0.0, b_ = 0.0;  // constant: value a; linear: a x + b
  std::optional<SimmSpline> spline_;
};

}  // namespace girdle
