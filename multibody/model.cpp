#include "multibody/model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "multibody/ligament_constraint.hpp"
#include "multibody/revolute_joint.hpp"
#include "multibody/scapulothoracic_joint.hpp"
#include "multibody/spherical_joint.hpp"
#include "multibody/universal_joint.hpp"
#include "multibody/weld_joint.hpp"

namespace girdle {

namespace {
std::string mm(double metres) {
  std::ostringstream s;
  s.precision(4);
  s << metres * 1e3 << " mm";
  return s.str();
}
std::string number(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}
bool finite(const Eigen::MatrixXd& m) { return m.allFinite(); }
}  // namespace

std::optional<int> Model::findBody(const std::string& name) const {
  for (int i = 0; i < bodyCount(); ++i)
    if (bodies_[i].name == name) return i;
  return std::nullopt;
}

std::optional<int> Model::findLandmark(const std::string& body, const std::string& name) const {
  const auto b = findBody(body);
  if (!b) return std::nullopt;
  for (int i = 0; i < static_cast<int>(landmarks_.size()); ++i)
    if (landmarks_[i].body == *b && landmarks_[i].name == name) return i;
  return std::nullopt;
}

std::optional<int> Model::findConstraint(const std::string& name) const {
  for (int k = 0; k < static_cast<int>(constraints_.size()); ++k)
    if (constraints_[k]->name() == name) return k;
  return std::nullopt;
}

Eigen::VectorXd Model::referencePositions() const {
  Eigen::VectorXd q(positionCoordinateCount());
  for (int i = 0; i < bodyCount(); ++i) {
    q.segment<3>(7 * i) = bodies_[i].reference.r_GB_G;
    q.segment<4>(7 * i + 3) = bodies_[i].reference.p_GB;
  }
  return q;
}

double Model::totalMass() const {
  double m = 0.0;
  for (const auto& b : bodies_) m += b.mass_kg;
  return m;
}

ModelBuilder::ModelBuilder(std::string name) { model_.name_ = std::move(name); }

void ModelBuilder::setGravity(const Vec3& g_G) {
  if (!g_G.allFinite()) throw ModelError("model " + model_.name_, "gravity", "must be three finite numbers");
  model_.gravity_G_ = g_G;
}

bool ModelBuilder::hasBody(const std::string& name) const { return model_.findBody(name).has_value(); }

int ModelBuilder::addBody(const std::string& name, double mass_kg, const Mat3& inertia_B, const Vec3& r_G,
                          const Mat3& R_GB) {
  const std::string element = "body " + name;
  if (name.empty()) throw ModelError("body", "name", "must not be empty");
  if (name == "ground") throw ModelError(element, "name", "'ground' is reserved for the global frame");
  if (hasBody(name)) throw ModelError(element, "name", "duplicate body name");
  if (!std::isfinite(mass_kg) || mass_kg < 0.0)
    throw ModelError(element, "mass", "must be a finite number >= 0, got " + number(mass_kg));
  if (!finite(inertia_B)) throw ModelError(element, "inertia", "must be finite");
  if ((inertia_B - inertia_B.transpose()).cwiseAbs().maxCoeff() > 1e-12)
    throw ModelError(element, "inertia", "must be symmetric");
  const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Mat3>(inertia_B).eigenvalues();
  // Principal moments of a real mass distribution are >= 0 and satisfy the triangle inequality.
  std::string unreal;
  if (principal.minCoeff() < -1e-15)
    unreal = "must be positive semi-definite (smallest principal moment " + number(principal.minCoeff()) + " kg m²)";
  else if (principal[0] + principal[1] < principal[2] * (1 - 1e-9))
    unreal = "principal moments violate the triangle inequality (I1 + I2 = " +
             number((principal[0] + principal[1]) / principal[2]) + " I3)";
  if (!unreal.empty()) {
    if (strict_inertia_) throw ModelError(element, "inertia", unreal);
    addWarning(element + ": inertia " + unreal + ": no real mass distribution has it; used as given");
  }
  if (!r_G.allFinite()) throw ModelError(element, "position", "must be three finite numbers");
  if (!finite(R_GB) || !isRotationMatrix(R_GB, 1e-5)) {
    const double err = (R_GB.transpose() * R_GB - Mat3::Identity()).cwiseAbs().maxCoeff();
    throw ModelError(element, "axes",
                     "must be orthonormal and right-handed (max |RᵀR − I| = " + number(err) +
                         ", det = " + number(R_GB.determinant()) + ")");
  }
  if (mass_kg == 0.0) addWarning(element + ": massless");
  Body body;
  body.name = name;
  body.mass_kg = mass_kg;
  body.inertia_B = inertia_B;
  body.reference = BodyFrame::fromPose(r_G, eulerParametersFromMatrix(R_GB));
  model_.bodies_.push_back(body);
  return model_.bodyCount() - 1;
}

int ModelBuilder::bodyIndex(const std::string& element, const std::string& field, const std::string& body) const {
  if (body == "ground") return kGround;
  const auto i = model_.findBody(body);
  if (!i) throw ModelError(element, field, "unknown body '" + body + "'");
  return *i;
}

int ModelBuilder::addLandmark(const std::string& body, const std::string& name, const Vec3& p_B) {
  const std::string element = "landmark " + body + "/" + name;
  const int b = bodyIndex(element, "body", body);
  if (b == kGround) throw ModelError(element, "body", "landmarks belong to bodies, not to ground");
  if (name.empty()) throw ModelError(element, "name", "must not be empty");
  if (model_.findLandmark(body, name)) throw ModelError(element, "name", "duplicate landmark on this body");
  if (!p_B.allFinite()) throw ModelError(element, "position", "must be three finite numbers");
  model_.landmarks_.push_back({name, b, p_B});
  return static_cast<int>(model_.landmarks_.size()) - 1;
}

Vec3 ModelBuilder::landmark(const std::string& element, const std::string& body, const std::string& name) const {
  bodyIndex(element, "body", body);
  const auto i = model_.findLandmark(body, name);
  if (!i) throw ModelError(element, "landmark", "body '" + body + "' has no landmark '" + name + "'");
  return model_.landmarks_[*i].p_BL_B;
}

BodyFrame ModelBuilder::referenceFrame(int body) const {
  return body == kGround ? BodyFrame{} : model_.bodies_[body].reference;
}

void ModelBuilder::checkNewConstraintName(const std::string& kind, const std::string& name) const {
  if (name.empty()) throw ModelError(kind, "name", "must not be empty");
  if (model_.findConstraint(name))
    throw ModelError(kind + " " + name, "name", "duplicate name (joints and contacts share one namespace)");
}

void ModelBuilder::addConstraint(std::shared_ptr<const Constraint> c) {
  const int first = model_.row_offsets_.back();
  model_.row_offsets_.push_back(first + c->rows());
  model_.kinematic_row_mask_.conservativeResize(first + c->rows());
  model_.kinematic_row_mask_.tail(c->rows()).setConstant(c->constrainsMotion() ? 1.0 : 0.0);
  if (!c->constrainsMotion()) model_.force_element_rows_ += c->rows();
  model_.constraints_.push_back(std::move(c));
}

ModelBuilder::NewJoint ModelBuilder::newJoint(const std::string& name, const std::string& body_a,
                                              const std::string& body_b) const {
  checkNewConstraintName("joint", name);
  const std::string element = "joint " + name;
  const int a = bodyIndex(element, "parent", body_a);
  const int b = bodyIndex(element, "child", body_b);
  if (a == b) throw ModelError(element, "child", "joins body '" + body_a + "' to itself");
  return {element, a, b};
}

double ModelBuilder::referenceDistance(int a, const Vec3& s_A, int b, const Vec3& s_B) const {
  return (referenceFrame(a).pointToGlobal(s_A) - referenceFrame(b).pointToGlobal(s_B)).norm();
}

void ModelBuilder::addSphericalJoint(const std::string& name, const std::string& body_a, const Vec3& s_A,
                                     const std::string& body_b, const Vec3& s_B) {
  const auto [element, a, b] = newJoint(name, body_a, body_b);
  const double gap = referenceDistance(a, s_A, b, s_B);
  if (!(gap <= joint_tolerance_m_))
    throw ModelError(element, "child",
                     "the two joint points are " + mm(gap) + " apart at the reference pose (tolerance " +
                         mm(joint_tolerance_m_) + ")");
  addConstraint(std::make_shared<SphericalJoint>(name, a, s_A, b, s_B));
}

void ModelBuilder::addRevoluteJoint(const std::string& name, const std::string& body_a, const Vec3& s_A,
                                    const Vec3& h_A, const std::string& body_b, const Vec3& s_B, const Vec3& h_B) {
  const auto [element, a, b] = newJoint(name, body_a, body_b);
  if (!(h_A.norm() > 1e-9)) throw ModelError(element, "parent axis", "must be a non-zero vector");
  if (!(h_B.norm() > 1e-9)) throw ModelError(element, "child axis", "must be a non-zero vector");
  const BodyFrame fa = referenceFrame(a), fb = referenceFrame(b);
  const double gap = (fa.pointToGlobal(s_A) - fb.pointToGlobal(s_B)).norm();
  if (!(gap <= joint_tolerance_m_))
    throw ModelError(element, "child",
                     "the two joint centres are " + mm(gap) + " apart at the reference pose (tolerance " +
                         mm(joint_tolerance_m_) + ")");
  const double angle = std::acos(std::clamp((fa.R_GB * h_A.normalized()).dot(fb.R_GB * h_B.normalized()), -1.0, 1.0));
  // An axis misalignment of `angle` moves a point 0.1 m along the axis by 0.1·angle.
  if (!(0.1 * angle <= joint_tolerance_m_))
    throw ModelError(element, "child axis",
                     "the two hinge axes differ by " + number(angle * 180 / M_PI) + " deg at the reference pose");
  addConstraint(std::make_shared<RevoluteJoint>(name, a, s_A, h_A, b, s_B, h_B));
}

void ModelBuilder::addLigament(const std::string& name, const std::string& body_a, const Vec3& s_A,
                               const std::string& body_b, const Vec3& s_B, LigamentLength kind) {
  const auto [element, a, b] = newJoint(name, body_a, body_b);
  const double length = referenceDistance(a, s_A, b, s_B);
  if (!(length >= 1e-3))
    throw ModelError(element, "child_point",
                     "the ligament is " + mm(length) + " long at the reference pose (a ligament needs at least 1 mm)");
  addConstraint(std::make_shared<LigamentConstraint>(name, a, s_A, b, s_B, length, kind));
}

void ModelBuilder::checkReferenceResidual(const std::string& element, const Constraint& c) const {
  Eigen::VectorXd phi(c.rows());
  c.residual(referenceFrame(c.bodyA()), referenceFrame(c.bodyB()), phi.data());
  const double worst = phi.cwiseAbs().maxCoeff();
  if (!(worst <= joint_tolerance_m_))
    throw ModelError(element, "child",
                     "the joint is " + mm(worst) + " (largest row) from closed at the reference pose (tolerance " +
                         mm(joint_tolerance_m_) + ")");
}

void ModelBuilder::addUniversalJoint(const std::string& name, const std::string& body_a, const Vec3& s_A,
                                     const Vec3& u_A, const std::string& body_b, const Vec3& s_B, const Vec3& u_B) {
  const auto [element, a, b] = newJoint(name, body_a, body_b);
  if (!(u_A.norm() > 1e-9)) throw ModelError(element, "parent axis", "must be a non-zero vector");
  if (!(u_B.norm() > 1e-9)) throw ModelError(element, "child axis", "must be a non-zero vector");
  const double cos_angle = (referenceFrame(a).R_GB * u_A.normalized()).dot(referenceFrame(b).R_GB * u_B.normalized());
  const UniversalJoint c(name, a, s_A, u_A, b, s_B, u_B, cos_angle);
  checkReferenceResidual(element, c);
  addConstraint(std::make_shared<UniversalJoint>(c));
}

void ModelBuilder::addScapulothoracicJoint(const std::string& name, const std::string& thorax,
                                           const Ellipsoid& ellipsoid, const std::string& scapula, const Vec3& s_B,
                                           const Vec3& w_B) {
  const auto [element, a, b] = newJoint(name, thorax, scapula);
  if (!ellipsoid.semi_axes.allFinite() || ellipsoid.semi_axes.minCoeff() <= 0.0)
    throw ModelError(element, "thoracic_ellipsoid_radii_x_y_z", "must be three positive lengths");
  if (!(w_B.norm() > 1e-9)) throw ModelError(element, "scapula_winging_axis_direction", "must be a non-zero vector");
  const ScapulothoracicJoint c(name, a, ellipsoid, b, s_B, w_B);
  checkReferenceResidual(element, c);
  addConstraint(std::make_shared<ScapulothoracicJoint>(c));
}

void ModelBuilder::addWeldJoint(const std::string& name, const std::string& body_a, const std::string& body_b) {
  const auto [element, a, b] = newJoint(name, body_a, body_b);
  if (b == kGround) throw ModelError(element, "child", "the child of a weld must be a body");
  const BodyFrame fa = referenceFrame(a), fb = referenceFrame(b);
  // The child's origin, seen from the parent, and the child's orientation relative to the parent.
  const Vec3 s_A = fa.R_GB.transpose() * (fb.r_GB_G - fa.r_GB_G);
  const Vec4 c_AB = quatMultiply(quatConjugate(fa.p_GB), fb.p_GB);
  addConstraint(std::make_shared<WeldJoint>(name, a, s_A, b, Vec3::Zero(), c_AB));
}

void ModelBuilder::addPointOnEllipsoid(const std::string& name, const std::string& ellipsoid_body,
                                       const Ellipsoid& ellipsoid, const std::string& point_body, const Vec3& s_B) {
  checkNewConstraintName("contact", name);
  const std::string element = "contact " + name;
  const int a = bodyIndex(element, "ellipsoid body", ellipsoid_body);
  const int b = bodyIndex(element, "point body", point_body);
  if (a == b) throw ModelError(element, "point body", "the point and the ellipsoid are on the same body");
  if (!ellipsoid.semi_axes.allFinite() || ellipsoid.semi_axes.minCoeff() <= 0.0)
    throw ModelError(element, "semi_axes", "must be three positive lengths");
  if (!isRotationMatrix(ellipsoid.axes_A, 1e-5))
    throw ModelError(element, "axes", "must be orthonormal and right-handed");
  const PointOnEllipsoid c(name, a, ellipsoid, b, s_B);
  double phi = 0.0;
  c.residual(referenceFrame(a), referenceFrame(b), &phi);
  if (!(std::abs(phi) <= joint_tolerance_m_))
    throw ModelError(element, "point",
                     "the point is " + mm(std::abs(phi)) +
                         " (scaled residual) off the ellipsoid at the reference pose (tolerance " +
                         mm(joint_tolerance_m_) + ")");
  addConstraint(std::make_shared<PointOnEllipsoid>(c));
}

Model ModelBuilder::build() && {
  if (model_.bodies_.empty()) throw ModelError("model " + model_.name_, "bodies", "a model needs at least one body");
  return std::move(model_);
}

}  // namespace girdle
