// Reads an OpenSim model file (.osim, XML) into girdle's Cartesian model plus the joint
// coordinates that prescribe it (multibody/joint_coordinates.hpp). docs/osim-import.md
// lists what is read and what is rejected.
//
// The subset: bodies (mass, mass_center, inertia), the joints of io/osim_joint_reader.hpp
// (WeldJoint, PinJoint, BallJoint, CustomJoint, ScapulothoracicJoint), PointConstraints
// (loop closures, onto which the default coordinates are assembled), coordinates with
// default value, range and lock, markers (as landmarks of their bodies) and gravity. Both
// layouts are read: joints inside bodies (OpenSim 1.9 to 3.x) and a JointSet with offset
// frames (4.x). Everything outside the subset is listed in one ModelError, each element
// with its type, name, field, line and what to do — never a silently different model.
//
// Frames. An OpenSim body frame has its origin where the file puts it, with the centre of
// mass at `mass_center`; a girdle body frame has the same axes and its origin at the
// centre of mass. Every body point is therefore shifted by −mass_center. The reference
// pose is the one of the coordinates' default values.
#pragma once

#include <string>
#include <vector>

#include "multibody/joint_coordinates.hpp"
#include "multibody/model.hpp"

namespace girdle {

struct OsimModel {
  Model model;                        // bodies, joints as constraints, gravity
  JointCoordinates joints;            // the joint tree and its coordinates
  std::vector<Vec3> mass_center;      // per body: the OpenSim mass_center (OpenSim body frame)
  int version = 0;                    // the file's OpenSimDocument Version
  std::vector<std::string> warnings;  // what was read but not imported (e.g. the forces)

  /// The OpenSim frame of body i (origin at the OpenSim body origin) at the cached pose.
  BodyFrame opensimBodyFrame(const BodyFrame& girdle_frame, int body) const;
};

OsimModel readOsimFile(const std::string& path);
/// OpenSim's orientation angles (joints, wrap objects): body-fixed X-Y-Z rotations (rad).
Mat3 osimBodyFixedXYZ(const Vec3& angles);
OsimModel readOsimString(const std::string& xml, const std::string& source_name);

}  // namespace girdle
