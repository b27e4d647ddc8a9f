// The description of one muscle path (one muscle segment) in the obstacle-set method of
// Garner & Pandy (2000), as Quental et al. (2012, Table 5) print it: an origin, any number
// of via points and obstacles, an insertion.
//
// Elements, in path order:
//   FixedPoint      a point fixed to a body (origin, via point, insertion);
//   SphereObstacle  single sphere; CylinderObstacle single cylinder;
//   DoubleCylinderObstacle two cylinders (first U, then V; may be on different bodies);
//   StubObstacle    sphere-capped cylinder.
// The first and last elements are fixed points, and every obstacle sits between two fixed
// points: it acts on the straight segment joining them (the obstacle set). Two obstacles in
// a row are not allowed (give a fixed point between them).
//
// Frames and units. Body indices are model body indices (kGround = −1 for the global
// frame). Positions are in the body frame B (metres): p_BP_B for a point, p_BO_B for an
// obstacle centre. R_BO holds the obstacle's x, y, z axes, written in B, as its columns;
// the cylinder and stub axis is the obstacle z axis (for the sphere the axes are unused).
// diameter is the printed, signed diameter (m): radius = |diameter|/2, and its sign is the
// wrapping sense about +z (+ counter-clockwise seen from +z when travelling from the
// fixed point before the obstacle to the one after it; see docs/wrapping.md). The sign of a
// sphere's diameter is ignored.
//
// A PathDefinition is an immutable description; evaluatePath (path_evaluation.hpp) reads
// it with the body frames of one pose and keeps nothing between calls.
#pragma once

#include <array>
#include <string>
#include <variant>
#include <vector>

#include "geometry/opensim_wrap.hpp"
#include "multibody/body_frame.hpp"
#include "multibody/coordinate_function.hpp"
#include "multibody/joint_coordinate_inverse.hpp"

namespace girdle {

struct FixedPoint {
  int body = kGround;
  Vec3 p_BP_B = Vec3::Zero();
};

struct SphereObstacle {
  int body = kGround;
  Vec3 p_BO_B = Vec3::Zero();  // centre
  double diameter = 0.0;       // sign ignored
};

struct CylinderObstacle {
  int body = kGround;
  Vec3 p_BO_B = Vec3::Zero();    // a point of the axis (the printed centre)
  Mat3 R_BO = Mat3::Identity();  // columns: obstacle x, y, z axes in B; z = cylinder axis
  double diameter = 0.0;         // signed: the sign is the wrapping sense about +z
};

struct DoubleCylinderObstacle {
  CylinderObstacle first;   // U: wrapped first (nearer the origin)
  CylinderObstacle second;  // V
};

struct StubObstacle {
  int body = kGround;
  Vec3 p_BO_B = Vec3::Zero();    // centre of the cap (the printed centre)
  Mat3 R_BO = Mat3::Identity();  // columns: obstacle axes in B; the cylinder runs along −z
  double diameter = 0.0;         // signed: the sense of the cylinder part about +z
};

using PathElement = std::variant<FixedPoint, SphereObstacle, CylinderObstacle, DoubleCylinderObstacle, StubObstacle>;

/// An OpenSim PathWrap: a wrap object applied to the segments between two path points
/// (geometry/opensim_wrap_path.hpp). Indices are 0-based into `elements`; −1 is the first
/// (range_first) or last (range_last) point, as OpenSim's range "-1 -1".
struct OsimPathWrap {
  OsimWrapObject object;
  int range_first = -1;
  int range_last = -1;
};

/// An OpenSim MovingPathPoint: the FixedPoint at `element` whose location in its body follows
/// one joint coordinate x (geometry/moving_points.hpp). Its location in the girdle body frame
/// is (f_x(x̄), f_y(x̄), f_z(x̄)) + shift, x̄ = x clamped to [range_min, range_max] as OpenSim's
/// MovingPathPoint::getLocation clamps it; an axis that follows no coordinate is f(0). The
/// FixedPoint's own p_BP_B holds the location at the reference (default) coordinates, for
/// readers that take a path's points without a pose.
struct MovingPoint {
  int element = 0;
  std::array<CoordinateFunction, 3> location;     ///< OpenSim body-frame coordinates (m)
  std::array<bool, 3> follows{true, true, true};  ///< false: the axis follows no coordinate
  Vec3 shift = Vec3::Zero();                      ///< OpenSim body frame → girdle's (−mass_center)
  int source = 0;      ///< index into PathDefinition::coordinate_sources (the coordinate's joint)
  int coordinate = 0;  ///< the coordinate (index into the source's coordinate vector)
  double range_min = -1e300, range_max = 1e300;  ///< the coordinate's range (the clamp)
};

struct PathDefinition {
  std::string name;  // e.g. "DLTa"; used in error messages
  std::vector<PathElement> elements;
  /// OpenSim wrap objects, in the file's PathWrapSet order. When present, every element
  /// must be a FixedPoint and the path is evaluated by OpenSim's rules
  /// (opensim_wrap_path.hpp) instead of the obstacle-set method.
  std::vector<OsimPathWrap> opensim_wraps;
  /// MovingPathPoints and the joints whose coordinates they follow (empty for fixed paths).
  std::vector<MovingPoint> moving_points;
  std::vector<JointCoordinateInverse> coordinate_sources;
  /// Optional: one label per element (e.g. "element 3 (stub)" or a file line); when empty,
  /// messages say "element k (kind)", k 1-based in `elements`.
  std::vector<std::string> element_labels;
};

/// "fixed point", "sphere", "cylinder", "double cylinder", "stub".
std::string elementKindName(const PathElement& e);

/// Checks a definition against a model with `body_count` bodies; throws ModelError naming
/// the path and element: first/last must be fixed points, obstacles must be bounded by fixed
/// points, bodies must exist, numbers must be finite, diameters non-zero, and every R_BO a
/// rotation to within `rotation_tolerance` (max element error of R_BOᵀR_BO − I, det > 0).
void validatePath(const PathDefinition& path, int body_count, double rotation_tolerance = 1e-6);

/// An obstacle frame from printed axis rows: z normalised (it is the axis), x made
/// orthogonal to it (Gram–Schmidt), y = z × x. `deviation` (optional) receives the largest
/// element difference between the printed and the returned axes, so that a caller can
/// decide whether the printed triad was a typo (e.g. LTDt, BICs in Quental's Table 5) or
/// just rounding. Throws std::invalid_argument if z is zero or x is parallel to z.
Mat3 obstacleFrameFromAxes(const Vec3& x_axis, const Vec3& y_axis, const Vec3& z_axis, double* deviation = nullptr);

}  // namespace girdle
