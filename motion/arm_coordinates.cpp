#include "motion/arm_coordinates.hpp"

#include <Eigen/Geometry>

#include "motion/euler_angles.hpp"
#include "multibody/euler_parameters.hpp"

namespace girdle::motion {

namespace {

Mat3 rotationOf(const Eigen::VectorXd& q, int body) { return rotationMatrix(q.segment<4>(7 * body + 3).normalized()); }
Vec3 originOf(const Eigen::VectorXd& q, int body) { return q.segment<3>(7 * body); }

Vec3 landmark(const Model& model, const std::string& body, const std::string& name) {
  const auto i = model.findLandmark(body, name);
  if (!i)
    throw MotionError("model '" + model.name() + "' has no landmark " + body + "/" + name +
                      " for the arm's coordinates");
  return model.landmarks()[static_cast<std::size_t>(*i)].p_BL_B;
}

}  // namespace

ArmCoordinates::ArmCoordinates(const Model& model)
    : model_(&model),
      shoulder_(model),
      isb_(shoulder_),
      scapula_(shoulder_.bodies().scapula),
      humerus_(shoulder_.bodies().humerus),
      ulna_(shoulder_.bodies().ulna),
      radius_(shoulder_.bodies().radius),
      gh_S_(landmark(model, "Scapula", "GH")),
      huc_H_(landmark(model, "Humerus", "HUC")),
      ruc_U_(landmark(model, "Ulna", "RUC")) {}

const std::vector<std::string>& ArmCoordinates::names() const {
  static const std::vector<std::string> n = {"gh_plane_of_elevation", "gh_elevation", "gh_axial_rotation",
                                             "elbow_flexion", "forearm_rotation"};
  return n;
}

Eigen::VectorXd ArmCoordinates::values(const Eigen::VectorXd& q) const {
  const Vec3 gh = isb_.angles(q).gh;
  const AngleVector joint = shoulder_.angles(q);
  Eigen::VectorXd x(5);
  // Qualified: the class's own Index has names of the same spelling.
  x << gh[0], -gh[1], gh[2], joint[motion::kElbowFlexion], joint[motion::kForearmRotation];
  return x;
}

ArmCoordinates::Turn ArmCoordinates::turnOf(const Eigen::VectorXd& q, int c) const {
  Turn t;
  if (c <= kGhAxialRotation) {
    // Axes of R_y(a) R_x(b) R_y(c) in the scapula's ISB frame: y, R_y(a) x, R_y(a) R_x(b) y.
    const Mat3 R_GS = isb_.frame(q, IsbBone::kScapula);
    const Vec3 abc = isb_.angles(q).gh;
    const Mat3 Ra = Eigen::AngleAxisd(abc[0], Vec3::UnitY()).toRotationMatrix();
    const Mat3 Rb = Eigen::AngleAxisd(abc[1], Vec3::UnitX()).toRotationMatrix();
    const Vec3 axis_S = c == kGhPlane       ? Vec3::UnitY()
                        : c == kGhElevation ? Vec3(-(Ra * Vec3::UnitX()))
                                            : Vec3(Ra * Rb * Vec3::UnitY());
    t.axis_G = R_GS * axis_S;
    t.centre_G = originOf(q, scapula_) + rotationOf(q, scapula_) * gh_S_;
    t.bodies = {humerus_, ulna_, radius_};
  } else if (c == kElbowFlexion) {
    t.axis_G = rotationOf(q, humerus_) * shoulder_.elbowAxis_H();
    t.centre_G = originOf(q, humerus_) + rotationOf(q, humerus_) * huc_H_;
    t.bodies = {ulna_, radius_};
  } else {
    t.axis_G = rotationOf(q, ulna_) * shoulder_.forearmAxis_U();
    t.centre_G = originOf(q, ulna_) + rotationOf(q, ulna_) * ruc_U_;
    t.bodies = {radius_};
  }
  return t;
}

Eigen::MatrixXd ArmCoordinates::tangents(const Eigen::VectorXd& q) const {
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(model_->velocityCoordinateCount(), count());
  for (int c = 0; c < count(); ++c) {
    const Turn t = turnOf(q, c);
    for (int b : t.bodies) {
      T.col(c).segment<3>(6 * b) = t.axis_G.cross(originOf(q, b) - t.centre_G);
      T.col(c).segment<3>(6 * b + 3) = rotationOf(q, b).transpose() * t.axis_G;
    }
  }
  return T;
}

Eigen::VectorXd ArmCoordinates::displaced(const Eigen::VectorXd& q, int c, double delta) const {
  Mat3 dR;
  Turn t = turnOf(q, c);
  if (c <= kGhAxialRotation) {
    // The exact new GH rotation from the changed angle, so that the pose's ISB angles are
    // the old ones with one changed (a GH Euler axis moves when an earlier angle does not).
    const Mat3 R_GS = isb_.frame(q, IsbBone::kScapula);
    Vec3 abc = isb_.angles(q).gh;
    const Mat3 R_old = rotationYXY(abc);
    abc[c] += c == kGhElevation ? -delta : delta;
    dR = R_GS * rotationYXY(abc) * R_old.transpose() * R_GS.transpose();
  } else {
    dR = Eigen::AngleAxisd(delta, t.axis_G).toRotationMatrix();
  }
  Eigen::VectorXd out = q;
  for (int b : t.bodies) {
    out.segment<3>(7 * b) = t.centre_G + dR * (originOf(q, b) - t.centre_G);
    out.segment<4>(7 * b + 3) = eulerParametersFromMatrix(dR * rotationOf(q, b));
  }
  return out;
}

}  // namespace girdle::motion
