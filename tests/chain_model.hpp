// A small model that uses every constraint type, for tests that need a whole model
// without reading a file: ground —weld— base —spherical— arm —revolute— forearm, and a
// point of the arm on an ellipsoid carried by the base (like the scapula on the rib cage).
#pragma once

#include "multibody/model.hpp"

namespace girdle::test {

inline Model makeChainModel() {
  ModelBuilder b("chain");
  const Mat3 I = Vec3(0.02, 0.03, 0.025).asDiagonal();
  b.addBody("base", 2.0, I, Vec3(0, 0, 0), Mat3::Identity());
  // Arm: tilted, its COM 0.15 m below the shoulder point (0, 0.1, 0.1).
  const Mat3 R_arm = Eigen::AngleAxisd(0.3, Vec3(1, 0.2, 0).normalized()).toRotationMatrix();
  const Vec3 shoulder(0.0, 0.1, 0.1);
  const Vec3 arm_com = shoulder + R_arm * Vec3(0, -0.15, 0);
  b.addBody("arm", 1.5, Mat3(Vec3(0.012, 0.002, 0.011).asDiagonal()), arm_com, R_arm);
  const Vec3 elbow = shoulder + R_arm * Vec3(0, -0.3, 0);
  const Mat3 R_fore = R_arm * Eigen::AngleAxisd(0.8, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 fore_com = elbow + R_fore * Vec3(0, -0.12, 0);
  b.addBody("forearm", 1.0, Mat3(Vec3(0.006, 0.001, 0.006).asDiagonal()), fore_com, R_fore);

  b.addWeldJoint("fix", "ground", "base");
  b.addSphericalJoint("shoulder", "base", shoulder, "arm", Vec3(0, 0.15, 0));
  b.addRevoluteJoint("elbow", "arm", Vec3(0, -0.15, 0), Vec3::UnitZ(), "forearm",
                     R_fore.transpose() * (elbow - fore_com), R_fore.transpose() * R_arm * Vec3::UnitZ());
  // An ellipsoid on the base passing through an arm point: semi-axes chosen, centre solved.
  Ellipsoid e;
  e.semi_axes = Vec3(0.1, 0.15, 0.2);
  const Vec3 contact_on_arm(0.02, -0.05, 0.0);
  const Vec3 contact_G = arm_com + R_arm * contact_on_arm;
  e.centre_A = contact_G - Vec3(0.1, 0, 0);  // the point lies at the end of the first semi-axis
  b.addPointOnEllipsoid("contact", "base", e, "arm", contact_on_arm);
  return std::move(b).build();
}

}  // namespace girdle::test
