// The multibody model: an immutable description of bodies, landmarks and constraints.
//
// A Model is built once by a ModelBuilder (which validates every element and throws
// ModelError naming it) and never changes afterwards; every mutable buffer of an algorithm
// lives in that algorithm's workspace, so frames can be evaluated in parallel.
//
// Coordinates. n bodies give the position vector q (7n: r, p per body, in body order) and the
// velocity vector v (6n: ṙ global, ω' body frame per body). Euler-parameter normalisation
// |p_i| = 1 is one constraint per body in the position count (the paper's convention), but
// it has no velocity-space row: the velocity parametrisation keeps |p| constant.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "multibody/body_frame.hpp"
#include "multibody/constraint.hpp"
#include "multibody/ligament_constraint.hpp"
#include "multibody/model_error.hpp"
#include "multibody/point_on_ellipsoid.hpp"

namespace girdle {

struct Body {
  std::string name;
  double mass_kg = 0.0;
  Mat3 inertia_B = Mat3::Zero();  // about the body origin (the centre of mass), body frame (kg m²)
  BodyFrame reference;            // pose in the model's reference configuration
};

struct Landmark {
  std::string name;
  int body = kGround;
  Vec3 p_BL_B = Vec3::Zero();  // position in the body frame (m)
};

class Model {
 public:
  const std::string& name() const { return name_; }
  int bodyCount() const { return static_cast<int>(bodies_.size()); }
  const std::vector<Body>& bodies() const { return bodies_; }
  const Body& body(int i) const { return bodies_.at(i); }
  std::optional<int> findBody(const std::string& name) const;

  const std::vector<Landmark>& landmarks() const { return landmarks_; }
  /// Landmark by body and name (names repeat across bodies: Scapula/GH and Humerus/GH).
  std::optional<int> findLandmark(const std::string& body, const std::string& name) const;

  const std::vector<std::shared_ptr<const Constraint>>& constraints() const { return constraints_; }
  const Constraint& constraint(int k) const { return *constraints_.at(k); }
  std::optional<int> findConstraint(const std::string& name) const;
  /// First velocity-space row of constraint k; rowOffset(size) is the total row count.
  int rowOffset(int k) const { return row_offsets_.at(k); }

  int positionCoordinateCount() const { return kPositionCoordinatesPerBody * bodyCount(); }
  int velocityCoordinateCount() const { return kVelocityCoordinatesPerBody * bodyCount(); }
  /// Rows of Φ_v (normalisation excluded).
  int velocityConstraintCount() const { return row_offsets_.back(); }
  /// Constraints in the position count (normalisation included), as Quental et al. count them.
  int positionConstraintCount() const { return velocityConstraintCount() + bodyCount(); }
  /// Per row of Φ_v: 1 if it constrains the motion, 0 for a force element's row
  /// (Constraint::constrainsMotion): kinematic analysis multiplies residuals and Jacobian rows
  /// by it; the dynamics use every row.
  const Eigen::VectorXd& kinematicRowMask() const { return kinematic_row_mask_; }
  /// Rows of Φ_v that constrain the motion.
  int kinematicConstraintCount() const { return velocityConstraintCount() - forceElementRowCount(); }
  int forceElementRowCount() const { return force_element_rows_; }
  /// Degrees of freedom = coordinates − independent constraints, assuming the kinematic rows
  /// of Φ_v have full row rank (check with constraintJacobianRank).
  int nominalDegreesOfFreedom() const { return velocityCoordinateCount() - kinematicConstraintCount(); }

  const Vec3& gravity_G() const { return gravity_G_; }
  /// q (7n) of the reference configuration.
  Eigen::VectorXd referencePositions() const;
  double totalMass() const;
  /// Things a user should know that are not errors (e.g. a massless body).
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  friend class ModelBuilder;
  std::string name_;
  std::vector<Body> bodies_;
  std::vector<Landmark> landmarks_;
  std::vector<std::shared_ptr<const Constraint>> constraints_;
  std::vector<int> row_offsets_{0};
  Eigen::VectorXd kinematic_row_mask_;
  int force_element_rows_ = 0;
  Vec3 gravity_G_{0.0, -9.80665, 0.0};
  std::vector<std::string> warnings_;
};

/// Builds a Model element by element; each add* validates its input and throws ModelError.
class ModelBuilder {
 public:
  explicit ModelBuilder(std::string name);

  void setGravity(const Vec3& g_G);
  /// Pose in the reference configuration: origin r (m) and orientation R (columns: body
  /// axes in the global frame; must be a rotation to within 1e-5).
  int addBody(const std::string& name, double mass_kg, const Mat3& inertia_B, const Vec3& r_G, const Mat3& R_GB);
  int addLandmark(const std::string& body, const std::string& name, const Vec3& p_B);

  /// Joints name their two sides by body name ("ground" for the global frame) and landmark
  /// or explicit point. They check that both sides meet at the reference pose to `tolerance_m`.
  void addSphericalJoint(const std::string& name, const std::string& body_a, const Vec3& s_A, const std::string& body_b,
                         const Vec3& s_B);
  void addRevoluteJoint(const std::string& name, const std::string& body_a, const Vec3& s_A, const Vec3& h_A,
                        const std::string& body_b, const Vec3& s_B, const Vec3& h_B);
  /// A taut ligament (ligament_constraint.hpp) from s_A on body_a to s_B on body_b, at least
  /// 1 mm long at the reference pose: a rigid link of that length (constant) or a tension-only
  /// force element (free).
  void addLigament(const std::string& name, const std::string& body_a, const Vec3& s_A, const std::string& body_b,
                   const Vec3& s_B, LigamentLength kind = LigamentLength::kConstant);
  /// Points s_A and s_B meet, and axis u_A of A keeps the angle to axis u_B of B it has in
  /// the reference pose (universal_joint.hpp).
  void addUniversalJoint(const std::string& name, const std::string& body_a, const Vec3& s_A, const Vec3& u_A,
                         const std::string& body_b, const Vec3& s_B, const Vec3& u_B);
  /// OpenSim's scapulothoracic glide (scapulothoracic_joint.hpp): s_B on the ellipsoid fixed
  /// to `thorax`, winging axis w_B tangent to it.
  void addScapulothoracicJoint(const std::string& name, const std::string& thorax, const Ellipsoid& ellipsoid,
                               const std::string& scapula, const Vec3& s_B, const Vec3& w_B);
  /// Fixes body_b to body_a as in the reference pose (position and orientation).
  void addWeldJoint(const std::string& name, const std::string& body_a, const std::string& body_b);
  void addPointOnEllipsoid(const std::string& name, const std::string& ellipsoid_body, const Ellipsoid& ellipsoid,
                           const std::string& point_body, const Vec3& s_B);

  /// Largest allowed gap between the two sides of a joint at the reference pose (m).
  void setJointTolerance(double tolerance_m) { joint_tolerance_m_ = tolerance_m; }
  /// An inertia that no mass distribution has (principal moments breaking the triangle
  /// inequality) is an error unless this is false; then it is a warning (imported models,
  /// whose own tools accept such values, are taken as their authors wrote them).
  void setStrictInertia(bool strict) { strict_inertia_ = strict; }
  double jointTolerance() const { return joint_tolerance_m_; }
  /// Landmark position by body and name; throws ModelError naming `element` if unknown.
  Vec3 landmark(const std::string& element, const std::string& body, const std::string& name) const;
  bool hasBody(const std::string& name) const;
  void addWarning(std::string warning) { model_.warnings_.push_back(std::move(warning)); }

  Model build() &&;

 private:
  int bodyIndex(const std::string& element, const std::string& field, const std::string& body) const;
  /// The checks every joint starts with: a new name, known bodies, two different bodies.
  struct NewJoint {
    std::string element;
    int a, b;
  };
  NewJoint newJoint(const std::string& name, const std::string& body_a, const std::string& body_b) const;
  /// Distance between s_A on a and s_B on b in the reference pose (m).
  double referenceDistance(int a, const Vec3& s_A, int b, const Vec3& s_B) const;
  void checkNewConstraintName(const std::string& kind, const std::string& name) const;
  /// Throws unless every row of `c` is within the joint tolerance at the reference pose.
  void checkReferenceResidual(const std::string& element, const Constraint& c) const;
  void addConstraint(std::shared_ptr<const Constraint> c);
  BodyFrame referenceFrame(int body) const;

  Model model_;
  double joint_tolerance_m_ = 5e-5;
  bool strict_inertia_ = true;
};

}  // namespace girdle
