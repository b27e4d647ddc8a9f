#include "variants/reverse_arthroplasty.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "variants/humeral_head.hpp"
#include "variants/model_document.hpp"

namespace girdle::variants {

Vec3 cupAxis(double neck_shaft_deg) {
  const double lean = (180.0 - neck_shaft_deg) * std::numbers::pi / 180.0;
  return Vec3(0.0, std::cos(lean), -std::sin(lean));
}

ReverseGlenohumeralStability ReverseJoint::stability() const {
  ReverseGlenohumeralStability s;
  s.humerus_body = "Humerus";
  s.cup_axis_B = cup_axis_humerus_B;
  s.half_angle_rad = half_angle_rad;
  return s;
}

ReverseJoint applyReverseArthroplasty(ModelDocument& doc, const ReverseArthroplastySpec& spec,
                                      std::vector<std::string>& notes) {
  const HumeralHead head = findHumeralHead(doc);
  ReverseJoint j;
  j.spec = spec;
  j.native_head_radius_m = head.radius_m;
  j.native_centre_scapula_B = head.centre_scapula_B;
  j.glenoid_centre_scapula_B = head.centre_scapula_B - head.radius_m * Vec3::UnitX();
  const Vec3 shift = -spec.medialise_mm * 1e-3 * Vec3::UnitX() - spec.distalise_mm * 1e-3 * Vec3::UnitY();
  const double dR = spec.glenosphere_radius_mm * 1e-3 - head.radius_m;
  std::vector<std::string> n = changeHeadRadius(doc, head, dR);
  moveCentreOnScapula(doc, head, shift);
  j.centre_scapula_B = head.centre_scapula_B + shift;
  j.centre_humerus_B = head.centre_humerus_B;
  j.cup_axis_humerus_B = cupAxis(spec.neck_shaft_deg);
  j.half_angle_rad = cupRimHalfAngle(spec.cup_radius_mm, spec.cup_depth_mm);
  std::ostringstream o;
  o << "reverse prosthesis: COR moved " << spec.medialise_mm << " mm medially and " << spec.distalise_mm
    << " mm distally in the scapula frame, with the humerus; glenosphere radius " << spec.glenosphere_radius_mm
    << " mm; stability cone about the cup axis (neck-shaft " << spec.neck_shaft_deg << " deg), half-angle "
    << j.half_angle_rad * 180.0 / std::numbers::pi << " deg (tan " << std::tan(j.half_angle_rad) << ")";
  notes.push_back(o.str());
  std::string list;
  for (const std::string& s : head.obstacles) list += (list.empty() ? "" : ", ") + s;
  notes.push_back("head obstacles moved/resized with the implant: " + list);
  notes.insert(notes.end(), n.begin(), n.end());
  return j;
}

}  // namespace girdle::variants
