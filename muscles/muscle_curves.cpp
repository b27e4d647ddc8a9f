#include "muscles/muscle_curves.hpp"

namespace girdle {

std::string_view curveFamilyName(CurveFamily family) {
  switch (family) {
    case CurveFamily::kDeGroote2016: return "degroote2016";
    case CurveFamily::kThelen2003: return "thelen2003";
    case CurveFamily::kMillard2012: return "millard2012";
  }
  return "unknown";
}

std::optional<CurveFamily> curveFamilyFromName(std::string_view name) {
  if (name == "degroote2016") return CurveFamily::kDeGroote2016;
  if (name == "thelen2003") return CurveFamily::kThelen2003;
  return std::nullopt;
}

CurveValue MuscleCurves::activeForceLength(double l) const {
  if (const auto* t = thelen()) return thelenActiveForceLength(*t, l);
  if (const auto* m = millard()) return m->activeForceLength(l);
  return deGrooteActiveForceLength(*deGroote(), l);
}

CurveValue MuscleCurves::passiveForceLength(double l) const {
  if (const auto* t = thelen()) return thelenPassiveForceLength(*t, l);
  if (const auto* m = millard()) return m->passiveForceLength(l);
  return deGrootePassiveForceLength(*deGroote(), l);
}

CurveValue MuscleCurves::forceVelocity(double v) const {
  if (const auto* t = thelen()) return thelenForceVelocity(*t, v, t->fv_activation);
  if (const auto* m = millard()) return m->forceVelocity(v);
  return deGrooteForceVelocity(*deGroote(), v);
}

}  // namespace girdle
