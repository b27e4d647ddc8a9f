#include "multibody/coordinate_function.hpp"

namespace girdle {

CoordinateFunction CoordinateFunction::constant(double value) {
  CoordinateFunction f;
  f.a_ = value;
  return f;
}

CoordinateFunction CoordinateFunction::linear(double slope, double intercept) {
  CoordinateFunction f;
  f.kind_ = Kind::kLinear;
  f.a_ = slope;
  f.b_ = intercept;
  return f;
}

CoordinateFunction CoordinateFunction::spline(SimmSpline spline) {
  CoordinateFunction f;
  f.kind_ = Kind::kSpline;
  f.spline_ = std::move(spline);
  return f;
}

CoordinateFunction CoordinateFunction::scaled(double factor) const {
  CoordinateFunction f = *this;
  f.scale_ *= factor;
  return f;
}

double CoordinateFunction::value(double x) const {
  switch (kind_) {
    case Kind::kConstant: return scale_ * a_;
    case Kind::kLinear: return scale_ * (a_ * x + b_);
    case Kind::kSpline: return scale_ * spline_->value(x);
  }
  return 0.0;
}

double CoordinateFunction::derivative(double x) const {
  switch (kind_) {
    case Kind::kConstant: return 0.0;
    case Kind::kLinear: return scale_ * a_;
    case Kind::kSpline: return scale_ * spline_->derivative(x);
  }
  return 0.0;
}

double CoordinateFunction::secondDerivative(double x) const {
  return kind_ == Kind::kSpline ? scale_ * spline_->secondDerivative(x) : 0.0;
}

}  // namespace girdle
