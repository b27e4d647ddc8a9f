// The generalised coordinates girdle reports moment arms and generalised forces about, for a
// model given as on the command line (a built-in name, a model file or an .osim file):
//   .osim model     its own coordinates (multibody/joint_coordinate_set.hpp), the joint tree
//                   read from the file again (MusculoskeletalModel keeps only the skeleton);
//   shoulder model  the arm's coordinates (arm_coordinates.hpp): GH plane of elevation,
//                   elevation and axial rotation, elbow flexion, forearm rotation. The girdle's
//                   four degrees of freedom (clavicle and scapula, closed on the rib cage) have
//                   no joint coordinates; their loads are in the joint reactions.
// Any other model has none: nullptr, and `reason` says why.
#pragma once

#include <memory>
#include <string>

#include "multibody/generalised_coordinates.hpp"
#include "multibody/model.hpp"

namespace girdle::motion {

/// `skeleton` must outlive the result (and be the model `model_spec` names, or a variant of it).
std::unique_ptr<GeneralisedCoordinates> modelCoordinates(const std::string& model_spec, const Model& skeleton,
                                                         std::string* reason = nullptr);

}  // namespace girdle::motion
