// Simple solids fixed to bones (or implants) that a muscle path must not pass through:
// spheres (a humeral head), capsules (a humeral shaft) and ellipsoids (the rib cage).
// The obstacle-set method only knows the obstacles of each path; these primitives let the
// collision check (path_collision.hpp) show a user a straight segment that runs through a
// bone the path's own obstacles do not model.
//
// Frames and units: the primitive's centre p_BC_B and axes R_BC (columns: the primitive's
// x, y, z axes written in the body frame B) are in the frame of `body`; metres.
//   sphere:    radius;
//   capsule:   the segment from −length/2 to +length/2 along the primitive's z axis, swept
//              by a sphere of `radius` (so its total length is length + 2 radius);
//   ellipsoid: semi_axes along the primitive's x, y, z axes.
#pragma once

#include <string>
#include <vector>

#include "multibody/body_frame.hpp"
#include "multibody/model.hpp"

namespace girdle {

struct BonePrimitive {
  enum class Shape { kSphere, kCapsule, kEllipsoid };

  std::string name;
  int body = kGround;
  Shape shape = Shape::kSphere;
  Vec3 p_BC_B = Vec3::Zero();
  Mat3 R_BC = Mat3::Identity();
  double radius = 0.0;            // sphere, capsule
  double length = 0.0;            // capsule: distance between the centres of its two caps
  Vec3 semi_axes = Vec3::Zero();  // ellipsoid

  static BonePrimitive sphere(std::string name, int body, const Vec3& centre_B, double radius);
  /// A capsule whose axis runs from p0_B to p1_B (body frame), of the given radius.
  static BonePrimitive capsule(std::string name, int body, const Vec3& p0_B, const Vec3& p1_B, double radius);
  static BonePrimitive ellipsoid(std::string name, int body, const Vec3& centre_B, const Mat3& axes_B,
                                 const Vec3& semi_axes);

  /// True when the global point lies strictly inside the primitive at the given body pose.
  bool contains(const BodyFrame& frame, const Vec3& p_G, double tolerance = 0.0) const;
};

/// Sizes of the default shoulder primitives (m).
struct ShoulderPrimitiveSizes {
  double humeral_head_radius = 0.022;  // Quental's BICl sphere, 24.25 mm, includes the tendon
  double humeral_shaft_radius = 0.011;
  double shaft_start = 0.25;  // fraction of GH → HUC where the shaft capsule starts
  double shaft_end = 0.92;    // ... and ends
};

/// Default primitives for a model with Quental's landmark names: the humeral head (sphere at
/// Humerus/GH), the humeral shaft (capsule along Humerus GH → HUC) and the rib cage (the
/// ellipsoid of the model's first point-on-ellipsoid constraint). Primitives whose landmarks
/// are missing are left out. These are rough bone shapes for a plausibility check, not
/// anatomy: check them against the bone geometry you have.
std::vector<BonePrimitive> shoulderBonePrimitives(const Model& model, const ShoulderPrimitiveSizes& sizes = {});

}  // namespace girdle
