// Reverse shoulder arthroplasty (RSA): the convex member (glenosphere) is fixed to the
// scapula, the concave one (cup) to the humerus.
//
// Geometry edit (scapula frame S: x = glenoid normal, towards the head; y = superior):
//   - the centre of rotation (COR) moves by −medialise·x − distalise·y; the humerus moves
//     with it (its GH point keeps its place in the humerus frame), so every muscle point stays
//     on its body and the paths follow the moved joint;
//   - the obstacles that stand for the humeral head (humeral_head.hpp) move with the COR
//     (the scapular ones; the humeral ones move with the humerus) and take the glenosphere's
//     radius: radius += R_glenosphere − R_head, and the humeral head-surface points move
//     radially by the same amount (the head is resected; the paths wrap the implant);
//   - the GH stability polygon is replaced by the cone about the cup axis (ReverseJoint →
//     optim ReverseGlenohumeralStability), half-angle θ = arccos(1 − depth/R_cup).
// The cup axis, in the humerus frame, leans from the proximal shaft axis (+y) towards medial
// (−z) by 180° − neck_shaft_deg (155° Grammont: 25°), and points out of the cup opening.
#pragma once

#include <string>
#include <vector>

#include "multibody/euler_parameters.hpp"
#include "optim/joint_stability.hpp"
#include "variants/variant_spec.hpp"

namespace girdle::variants {

class ModelDocument;

/// The implant as placed in the model (body frames, m).
struct ReverseJoint {
  ReverseArthroplastySpec spec;
  Vec3 centre_scapula_B = Vec3::Zero();          ///< new COR, scapula frame
  Vec3 centre_humerus_B = Vec3::Zero();          ///< the same point, humerus frame
  Vec3 native_centre_scapula_B = Vec3::Zero();   ///< the anatomical COR
  Vec3 glenoid_centre_scapula_B = Vec3::Zero();  ///< native glenoid face: native COR − R_head·x
  Vec3 cup_axis_humerus_B = Vec3::UnitY();       ///< unit, out of the cup opening
  double half_angle_rad = 0.0;                   ///< θ_cup
  double native_head_radius_m = 0.0;

  ReverseGlenohumeralStability stability() const;
};

/// Edits `doc` (not yet re-placed: the caller re-places the bodies) and returns the joint.
ReverseJoint applyReverseArthroplasty(ModelDocument& doc, const ReverseArthroplastySpec& spec,
                                      std::vector<std::string>& notes);

/// The cup axis in the humerus frame for a neck-shaft angle (deg).
Vec3 cupAxis(double neck_shaft_deg);

}  // namespace girdle::variants
