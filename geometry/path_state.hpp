// Everything a muscle path is at one pose: its length, its ordered points, the status of
// each obstacle, and the length's derivative in velocity space as a list of point loads.
//
// The derivative. girdle's velocity coordinates are 6 per body, v_i = (ṙ_i global, ω'_i
// body frame). A point P fixed to body i moves as δp_G = δr_i + R_GB (δω'_i × p_B). The
// length's variation is stored as a sum of terms over points fixed to bodies,
//     δL = Σ_k g_k · δp_k,
// (for the obstacle set: ±unit tangents of the straight segments at their end points, with
// the tangent points fixed to the obstacle's body; see surface_wrap.hpp). Term k adds
// (g_G, p_B × g_B) (g_B = R_GBᵀ g_G) to ∂L/∂v_i, so that the generalised force of a tension
// F is −F (∂L/∂v)ᵀ: the 6-vector (force, global frame; moment about the body origin, body
// frame) of the force F·(−g) applied at P. Terms on the ground (body −1) are dropped.
//
// Units: m; g is dimensionless (a unit force gives newtons per newton of tension).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "geometry/obstacle_status.hpp"
#include "multibody/body_frame.hpp"

namespace girdle {

enum class PathPointKind {
  kFixed,         // origin, via point, insertion
  kContactFirst,  // first contact point of an obstacle (tangent point, or projected end)
  kSeam,          // stub: where the path passes from the cylinder to the cap
  kContactLast,   // last contact point of an obstacle
};

struct PathPoint {
  PathPointKind kind = PathPointKind::kFixed;
  int element = 0;     // index in PathDefinition::elements
  int part = 0;        // double cylinder: 0 = first (U), 1 = second (V)
  int body = kGround;  // the body the point is fixed to (for contact points: the obstacle's body)
  Vec3 p_BP_B = Vec3::Zero();
  Vec3 p_GP_G = Vec3::Zero();
};

/// The obstacle-set kinds, then OpenSim's wrap objects (opensim_wrap_path.hpp). For an
/// OpenSim wrap, ObstacleState::element and PathPoint::element index the definition's
/// opensim_wraps; the status is kNoContact (no wrap), kWrapped, or kEndPointInside (an end
/// point of every candidate segment lies inside the object: OpenSim leaves the path
/// straight, and so does girdle).
enum class ObstacleKind { kSphere, kCylinder, kDoubleCylinder, kStub, kWrapCylinder, kWrapSphere, kWrapEllipsoid };

struct ObstacleState {
  int element = 0;
  ObstacleKind kind = ObstacleKind::kCylinder;
  /// The obstacle's status; for a double cylinder the more severe of its two parts
  /// (no solution > wrong side > end point inside > wrapped > no contact).
  ObstacleStatus status = ObstacleStatus::kNoContact;
  /// Per part: [0] the obstacle (or cylinder U), [1] cylinder V (double cylinder only).
  std::array<ObstacleStatus, 2> part_status{ObstacleStatus::kNoContact, ObstacleStatus::kNoContact};
  StubContact stub_contact = StubContact::kNone;  // stub only
  double length = 0.0;                            // between the two bounding fixed points (m)
  double surface_length = 0.0;                    // the part on the surface(s) (m)
  std::array<double, 2> wrap_angle{0.0, 0.0};     // rad: about the axis (cylinders), arc angle (sphere)
  int iterations = 0;                             // stub seam search / double-cylinder Newton iterations
};

struct LengthGradientTerm {
  int body = kGround;
  Vec3 p_BP_B = Vec3::Zero();  // where (body frame)
  Vec3 g_G = Vec3::Zero();     // δL = g_G · δp_G
  Vec3 g_B = Vec3::Zero();     // the same vector in the body frame
};

/// A length term along one generalised speed u = S v of a joint (a MovingPathPoint that
/// follows a coordinate of it; geometry/moving_points.hpp). S is nonzero on the velocity
/// blocks of the joint's child and parent only.
struct CoordinateLengthTerm {
  int child = 0;
  int parent = kGround;
  Eigen::Matrix<double, 1, 12> speed_row = Eigen::Matrix<double, 1, 12>::Zero();  ///< child 0–5, parent 6–11
  /// ∂L/∂u as OpenSim's generalised force of a tension counts it: the points' own motion on the
  /// straight segments between two different bodies (GeometryPath::addInEquivalentForces).
  double force_derivative = 0.0;
  /// ∂L/∂u through the points' own motion on every segment (OpenSim's lengthening speed).
  double length_derivative = 0.0;
};

struct PathState {
  double length = 0.0;                       // m
  std::vector<PathPoint> points;             // origin ... insertion, contact points included
  std::vector<ObstacleState> obstacles;      // in path order
  std::vector<LengthGradientTerm> gradient;  // δL = Σ g·δp
  /// Moving points: their own motion along joint speeds (empty for fixed paths). The unit-
  /// tension force and moment arms use force_derivative, the lengthening velocity
  /// length_derivative (path_evaluation.hpp).
  std::vector<CoordinateLengthTerm> coordinate_terms;

  /// True when every obstacle is kNoContact or kWrapped.
  bool regular() const;
  /// The worst status over the obstacles (kNoContact if there are none).
  ObstacleStatus worstStatus() const;
};

/// Severity order used by worstStatus: no contact < wrapped < end point inside < wrong side
/// < no solution.
int severity(ObstacleStatus s);

}  // namespace girdle
