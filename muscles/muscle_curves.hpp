// The Hill curves of one muscle: a curve family and its constants, chosen per muscle.
//
// Theory: a rigid-tendon Hill muscle needs three dimensionless curves, the active
// force–length f_L(l̃), the force–velocity f_V(ṽ) and the passive force–length f_PE(l̃), with
// l̃ = l_M/L0 and ṽ = v_M/v_max (lengthening positive). Three families are offered:
//   CurveFamily::kDeGroote2016 (default) — smooth closed forms, De Groote et al. 2016
//                                          (muscles/degroote2016_curves.hpp);
//   CurveFamily::kThelen2003             — Thelen 2003 as OpenSim 4's Thelen2003Muscle
//                                          implements it (muscles/thelen2003_curves.hpp);
//   CurveFamily::kMillard2012            — the quintic-Bézier curves of OpenSim's
//                                          Millard2012EquilibriumMuscle
//                                          (muscles/millard2012_curves.hpp), for muscles
//                                          imported from .osim files (model files name the
//                                          first two only).
// Reference: reference/muscle-curves.md §4; docs/muscles.md.
//
// Dispatch is a switch on a std::variant index (no virtual call); a MuscleCurves is a small
// value that lives inside the immutable MuscleParameters.
#pragma once

#include <optional>
#include <string_view>
#include <variant>

#include "muscles/curve_value.hpp"
#include "muscles/degroote2016_curves.hpp"
#include "muscles/millard2012_curves.hpp"
#include "muscles/thelen2003_curves.hpp"

namespace girdle {

enum class CurveFamily { kDeGroote2016, kThelen2003, kMillard2012 };

/// "degroote2016", "thelen2003" or "millard2012"; curveFamilyFromName knows the first two, the
/// names model files use.
std::string_view curveFamilyName(CurveFamily family);
std::optional<CurveFamily> curveFamilyFromName(std::string_view name);

class MuscleCurves {
 public:
  /// De Groote 2016 with its original constants.
  MuscleCurves() = default;
  static MuscleCurves deGroote2016(const DeGroote2016Curves& c = DeGroote2016Curves::original()) {
    return MuscleCurves(c);
  }
  static MuscleCurves thelen2003(const Thelen2003Curves& c = Thelen2003Curves::openSim4()) { return MuscleCurves(c); }
  static MuscleCurves millard2012(const Millard2012Curves& c) { return MuscleCurves(c); }

  CurveFamily family() const {
    if (std::holds_alternative<Thelen2003Curves>(curves_)) return CurveFamily::kThelen2003;
    if (std::holds_alternative<Millard2012Curves>(curves_)) return CurveFamily::kMillard2012;
    return CurveFamily::kDeGroote2016;
  }
  /// The constants of the family in use; nullptr for the other families.
  const DeGroote2016Curves* deGroote() const { return std::get_if<DeGroote2016Curves>(&curves_); }
  const Thelen2003Curves* thelen() const { return std::get_if<Thelen2003Curves>(&curves_); }
  const Millard2012Curves* millard() const { return std::get_if<Millard2012Curves>(&curves_); }

  CurveValue activeForceLength(double norm_fibre_length) const;
  CurveValue passiveForceLength(double norm_fibre_length) const;
  /// f_V(ṽ). For Thelen 2003, at the fixed activation Thelen2003Curves::fv_activation, so
  /// that the active force stays linear in the activation (see thelen2003_curves.hpp).
  CurveValue forceVelocity(double norm_fibre_velocity) const;

 private:
  explicit MuscleCurves(const DeGroote2016Curves& c) : curves_(c) {}
  explicit MuscleCurves(const Thelen2003Curves& c) : curves_(c) {}
  explicit MuscleCurves(const Millard2012Curves& c) : curves_(c) {}
  std::variant<DeGroote2016Curves, Thelen2003Curves, Millard2012Curves> curves_;
};

}  // namespace girdle
