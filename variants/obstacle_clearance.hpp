// A geometric edit must not let an obstacle swallow the fixed points it acts between. After
// all geometric edits, at the re-placed reference pose, every obstacle whose surface comes
// closer to the fixed point just before or just after it in its path than min(the clearance
// in the base model, 1 mm) has its radius reduced to keep that clearance (the soft tissue the
// obstacle stands for is compressed). Example: DLTa's acromial origin lies only 4 mm outside
// its head stub in the Quental model, so a bigger or higher humeral head needs this at once.
// Points that were inside in the base model (DLTs's origin, models/quental2012/README.md
// §5.1) are not adjacent to their obstacle or keep their base clearance.
//
// "Closer" is the obstacle solid's surface distance (geometry/obstacle_solid.hpp), the one
// the collision checks use, with the obstacles of the models read from the two documents
// and each body at its document pose.
#pragma once

#include <string>
#include <vector>

#include "variants/model_document.hpp"

namespace girdle::variants {

/// Changes the diameters in `edited`; `edited_model` and `base_model` are the two documents
/// as read (ModelDocument::build). Returns one note per reduced obstacle ("DLTa stub radius
/// reduced by 2.1 mm ..."); none: `edited` is unchanged.
std::vector<std::string> keepObstaclesOffTheirPoints(ModelDocument& edited, const MusculoskeletalModel& edited_model,
                                                     const ModelDocument& base, const MusculoskeletalModel& base_model);

}  // namespace girdle::variants
