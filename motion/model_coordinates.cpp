#include "motion/model_coordinates.hpp"

#include <filesystem>

#include "io/builtin_models.hpp"
#include "io/osim_reader.hpp"
#include "motion/arm_coordinates.hpp"
#include "multibody/joint_coordinate_set.hpp"

namespace girdle::motion {

std::unique_ptr<GeneralisedCoordinates> modelCoordinates(const std::string& model_spec, const Model& skeleton,
                                                         std::string* reason) {
  if (isOsimFile(model_spec)) return std::make_unique<JointCoordinateSet>(skeleton, readOsimFile(model_spec).joints);
  try {
    return std::make_unique<ArmCoordinates>(skeleton);
  } catch (const MotionError& e) {
    if (reason) *reason = e.what();
    return nullptr;
  }
}

}  // namespace girdle::motion
