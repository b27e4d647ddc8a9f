// The humeral head in the model document, and the anatomical-head edits: head radius, head
// offset (anatomical prosthesis) and the acromiohumeral interval (seed 002).
//
// What stands for the humeral head. The model has no head solid; the head is what the muscle
// paths wrap: the obstacles whose centre lies inside the head, i.e. within one head radius of
// their body's GH joint point (Humerus/GH or Scapula/GH). The head radius R0 is that of the
// sphere centred (within 1 mm) at Humerus/GH (Quental: BICl's sphere, 24.25 mm). In the
// Quental model the head obstacles are the humeral INFR and TMN stubs and BICl's sphere, and
// the scapular DLTa stub and BICs's first cylinder (the scapula carries them because the head
// centre is fixed in the scapula). Muscle points on the humerus within R0 + 10 mm of the head
// centre (cuff insertions on the tuberosities, via points over the head) are points on the
// head's surface.
//
// Edits (all in body frames; the bodies are then re-placed so that the joints meet):
//   head radius R:   every head obstacle's radius += R − R0; the humeral head-surface points
//                    move radially (from the head centre) by R − R0; the centre of rotation
//                    moves by R − R0 along the glenoid normal (the surface stays on the glenoid).
//   head offset o:   the head centre moves medially in the humerus frame (−z, the humerus z
//                    axis being lateral, Table 3) by o, with its obstacles and surface points;
//                    the centre of rotation stays in the scapula, so the humeral shaft sits o
//                    more laterally.
//   AHI a:           AHI = (Scapula/AC − Scapula/GH)·y_scapula − R (the model has no acromion
//                    landmark: the AC joint centre stands for the acromion's under-surface;
//                    Quental: 43.6 − 24.25 = 19.4 mm). The GH centre and the scapular head
//                    obstacles move along −y_scapula by a − AHI; the humerus follows.
#pragma once

#include <string>
#include <vector>

#include "variants/model_document.hpp"

namespace girdle::variants {

/// One obstacle of a path: muscles[segment].path[element], part −1 (single) or 0/1 (double cylinder).
struct ObstacleRef {
  int segment = 0, element = 0, part = -1;
};

struct HumeralHead {
  double radius_m = 0.0;                 ///< R0
  Vec3 centre_humerus_B = Vec3::Zero();  ///< Humerus/GH
  Vec3 centre_scapula_B = Vec3::Zero();  ///< Scapula/GH
  std::vector<std::string> obstacles;    ///< "INFR stub (Humerus)", ...
  std::vector<ObstacleRef> refs;         ///< the same obstacles
};

/// Finds the head (throws std::runtime_error naming what is missing).
HumeralHead findHumeralHead(ModelDocument& doc);

/// The AHI of the document's geometry with head radius `radius_m` (m).
double acromiohumeralInterval(const ModelDocument& doc, double radius_m);

/// Head-radius change dR (m) on the head obstacles and head-surface points; returns notes.
std::vector<std::string> changeHeadRadius(ModelDocument& doc, const HumeralHead& head, double dR);
/// Moves the head centre by d_B in the humerus frame (the head offset).
void moveHeadOnHumerus(ModelDocument& doc, const HumeralHead& head, const Vec3& d_B);
/// Moves the centre of rotation by d_S in the scapula frame, with the scapular head
/// obstacles (AHI, reverse prosthesis); the humerus follows when the bodies are re-placed.
void moveCentreOnScapula(ModelDocument& doc, const HumeralHead& head, const Vec3& d_S);

}  // namespace girdle::variants
