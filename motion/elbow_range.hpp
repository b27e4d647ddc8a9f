// The elbow and forearm ranges a model's elbow muscles must serve (the muscle-parameter rule's
// calibration motion besides the abduction, models/quental2012/README.md §6): the shoulder
// at a given pose (the first pose of the abduction the muscles are calibrated over); elbow flexion 0° → 120° (full
// extension to the upper end of the functional range of Morrey et al. 1981) at that pose's forearm rotation, then the
// forearm over ±50° about it (Morrey's functional pronation and supination) at that pose's
// elbow angle, 2° a frame. Poses by ShoulderKinematics, put on the constraints; rates not set
// (the motion serves path lengths only).
#pragma once

#include <Eigen/Core>

#include "motion/motion.hpp"
#include "multibody/model.hpp"

namespace girdle::motion {

Motion elbowRangeMotion(const Model& model, const Eigen::VectorXd& shoulder_pose);

}  // namespace girdle::motion
