// OpenSim's wrap objects (WrapCylinder, WrapSphere, WrapEllipsoid) as OpenSim applies them
// to one straight segment of a muscle path, in the wrap object's frame O. The path-level
// algorithm (ranges, several wraps, the choice of segment) is in opensim_wrap_path.hpp.
//
// These are not girdle's obstacle sets (Garner & Pandy 2000; path_definition.hpp), whose
// obstacle always bends the segment between two given fixed points in a prescribed sense.
// An OpenSim wrap object bends a segment only when the straight line would penetrate it,
// or, for a cylinder or sphere whose `quadrant` restricts the wrap to one side (e.g. "+x",
// "-y"), also when the line passes on the excluded side. The semantics below were read from
// OpenSim's documentation and source (WrapCylinder, WrapSphere, WrapEllipsoid,
// GeometryPath::applyWrapObjects); the code is girdle's own. docs/osim-import.md lists them
// and the approximations.
//
// Cylinder (radius R, finite length ℓ along O's z, centred at O). An end point within R
// of the axis: kInside (no wrap). Unconstrained: the segment wraps (kMandatory) when it
// comes within R of the axis, between its end points. With a quadrant (axis x or y, sign
// s): if an end point lies on the active side (sign of its quadrant coordinate = s), the
// wrap is kMandatory when the segment comes within R of the axis, kWrapped when the end
// points are on opposite sides and the point of the segment nearest the axis is on the
// inactive side, and none otherwise; if both end points are on the inactive side the path
// is always wrapped round the active side (kWrapped). The path is the cylinder geodesic:
// straight tangent lines and a helix, which unrolls to a straight line (the limit of
// OpenSim's iterated spiral, which it makes tangent to within 1°). The sense is the short
// way round when unconstrained; with a quadrant, the way whose arc midpoint lies on the
// active side. No wrap if both tangent points lie beyond the cylinder's ends (|z| > ℓ/2).
//
// Sphere (radius R). kInside as for the cylinder; wraps only when the segment penetrates
// the sphere (kMandatory; kWrapped when a quadrant's active side holds neither end point).
// The path is the great circle in the plane of the two end points and the centre, the
// short way, or with a quadrant the way whose midpoint lies on the active side.
// Ellipsoid (semi-axes a, b, c along O's axes). An end point inside: kInside. Wraps only
// when the segment penetrates the ellipsoid (both intersections between the end points),
// kMandatory; the quadrant only chooses the side. The path lies in the plane through the
// two end points and a surface point c₁: the surface point nearest to the midpoint of the
// chord the segment cuts (OpenSim's "midpoint" method), moved to the active side by
// reflecting its quadrant coordinate. In that plane the ellipsoid's section is an ellipse;
// the path is the two tangent lines from the end points and the arc of the section that
// passes on c₁'s side. OpenSim's default "hybrid" and its "axial" method choose c₁ from a
// fan of such points or from the most parallel axis; girdle uses the midpoint rule for all
// three methods (docs/osim-import.md).
//
// Units: metres; all vectors in O.
#pragma once

#include <string>

#include "multibody/body_frame.hpp"

namespace girdle {

enum class OsimWrapShape { kCylinder, kSphere, kEllipsoid };

/// A wrap object fixed to a body. Frame O: origin p_BO_B, axes R_BO (columns, in B).
struct OsimWrapObject {
  std::string name;
  OsimWrapShape shape = OsimWrapShape::kCylinder;
  int body = kGround;
  Vec3 p_BO_B = Vec3::Zero();
  Mat3 R_BO = Mat3::Identity();
  double radius = 0.0;        ///< cylinder, sphere (m)
  double length = 0.0;        ///< cylinder (m)
  Vec3 radii = Vec3::Zero();  ///< ellipsoid semi-axes (m)
  int quadrant_axis = -1;     ///< 0, 1, 2 for x, y, z; −1: "all" (unconstrained)
  int quadrant_sign = 0;      ///< +1 or −1 with an axis
};

/// OpenSim's WrapAction values, in the order OpenSim ranks them.
enum class OsimWrapAction { kNoWrap, kInside, kWrapped, kMandatory };

struct OsimSegmentWrap {
  OsimWrapAction action = OsimWrapAction::kNoWrap;
  Vec3 r1 = Vec3::Zero();       ///< first tangent point (nearest p1), O frame
  Vec3 r2 = Vec3::Zero();       ///< last tangent point (nearest p2)
  double surface_length = 0.0;  ///< along the surface from r1 to r2 (m)
  /// Whether the segment is bent (kWrapped or kMandatory): r1, r2, surface_length are set.
  bool bent() const { return action == OsimWrapAction::kWrapped || action == OsimWrapAction::kMandatory; }
  /// |p1 − r1| + surface_length + |r2 − p2| for a bent segment (m).
  double length(const Vec3& p1, const Vec3& p2) const { return (r1 - p1).norm() + surface_length + (p2 - r2).norm(); }
};

/// Parses OpenSim's `quadrant` ("all", "x", "+x", "-x", "y", ... ; case-insensitive).
/// Returns false for anything else.
bool parseOsimQuadrant(const std::string& text, int& axis, int& sign);

/// Wraps the segment p1 → p2 (O frame) over the object.
OsimSegmentWrap wrapOsimSegment(const OsimWrapObject& object, const Vec3& p1, const Vec3& p2);

/// "WrapCylinder", "WrapSphere", "WrapEllipsoid".
const char* osimWrapTypeName(OsimWrapShape shape);

}  // namespace girdle
