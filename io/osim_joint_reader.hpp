// The joints of an OpenSim model file: each joint's frames, coordinates and the chain of
// steps of X_FM (multibody/joint_coordinates.hpp), and how girdle's Cartesian model holds it
// (docs/osim-import.md, "Joints").
//
// CustomJoint: its three translations (along F's axes) then its three rotations (about
// successively rotated axes), each a Constant, a LinearFunction of one coordinate, or a
// MultiplierFunction of either. PinJoint: one rotation about z. BallJoint: X-Y-Z rotations.
// WeldJoint: nothing. ScapulothoracicJoint: F turned by a quarter turn about P's z, then
// Rx(q1) Ry(q2) Rz(q3), M's origin on the ellipsoid of semi-axes (r_y, r_x, r_z) (the file's
// x and y radii swap with the quarter turn), a quarter turn back, and the winging rotation
// q4 about (−sin δ, cos δ, 0).
//
// The constraint follows from the joint's free coordinates (a locked coordinate is held at
// its default value): three translations and three rotations: none (free); no translation
// and three, two, one or no rotations: spherical, universal, revolute, weld. Other mixtures,
// coupled coordinates and other functions are noted as unsupported (osim_xml.hpp).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "io/osim_xml.hpp"
#include "multibody/joint_coordinates.hpp"
#include "multibody/point_on_ellipsoid.hpp"

namespace girdle::osim {

struct RawCoordinate {
  std::string name;
  pugi::xml_node node;
  double default_value = 0.0;
  double range_min = -1e300, range_max = 1e300;
  bool locked = false;
  bool rotational = true;            // derived from the axis the coordinate drives
  std::string declared_motion_type;  // 3.x files say it ("rotational", "translational")
};

/// A joint as the file gives it, in OpenSim body frames.
struct RawJoint {
  pugi::xml_node node;
  std::string type, name, parent, child;
  Vec3 p_parent = Vec3::Zero(), p_child = Vec3::Zero();  // joint frame origins (OpenSim body frames)
  Mat3 R_parent = Mat3::Identity(), R_child = Mat3::Identity();
  std::vector<RawCoordinate> coordinates;
};

/// 3.x and earlier: the joint inside its child body.
RawJoint nestedJoint(const Source& src, const pugi::xml_node& joint, const std::string& child);
/// 4.x: a joint of the JointSet, naming its frames by socket.
RawJoint jointSetJoint(const Source& src, const pugi::xml_node& joint);

/// The chain of X_FM with coordinate indices local to the joint, the extra turn of F
/// (R_PF ← R_PF · turn; a quarter turn for the ScapulothoracicJoint), and each
/// coordinate's kind. Sets `rotational` of the joint's coordinates.
struct JointChain {
  std::vector<JointStep> steps;
  Mat3 frame_turn = Mat3::Identity();
};
JointChain readJointChain(const Source& src, RawJoint& joint);

/// How the Cartesian model holds a tree joint, in girdle body frames (centre of mass origin).
struct JointConstraintSpec {
  std::string kind;  // "free", "weld", "revolute", "universal", "spherical", "scapulothoracic"
  Vec3 s_P = Vec3::Zero(), s_C = Vec3::Zero();          // joint centre on parent and child
  Vec3 axis_P = Vec3::UnitZ(), axis_C = Vec3::UnitZ();  // revolute: the hinge; universal: first and second axis
  Ellipsoid ellipsoid;                                  // scapulothoracic, on the parent
  Vec3 winging_C = Vec3::UnitY();                       // scapulothoracic, on the child
};
/// `x0`: all coordinates' default values (global indices, as the joint's steps use).
JointConstraintSpec jointConstraint(const Source& src, const RawJoint& raw, const TreeJoint& joint,
                                    const std::vector<JointCoordinate>& coordinates, const Eigen::VectorXd& x0);

}  // namespace girdle::osim
