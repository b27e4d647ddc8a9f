#include "geometry/bone_primitives.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "multibody/point_on_ellipsoid.hpp"

namespace girdle {

BonePrimitive BonePrimitive::sphere(std::string name, int body, const Vec3& centre_B, double radius) {
  BonePrimitive p;
  p.name = std::move(name);
  p.body = body;
  p.shape = Shape::kSphere;
  p.p_BC_B = centre_B;
  p.radius = radius;
  return p;
}

BonePrimitive BonePrimitive::capsule(std::string name, int body, const Vec3& p0_B, const Vec3& p1_B, double radius) {
  BonePrimitive p;
  p.name = std::move(name);
  p.body = body;
  p.shape = Shape::kCapsule;
  p.p_BC_B = 0.5 * (p0_B + p1_B);
  const Vec3 d = p1_B - p0_B;
  p.length = d.norm();
  const Vec3 z = p.length > 0.0 ? Vec3(d / p.length) : Vec3::UnitZ();
  p.R_BC = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), z).toRotationMatrix();
  p.radius = radius;
  return p;
}

BonePrimitive BonePrimitive::ellipsoid(std::string name, int body, const Vec3& centre_B, const Mat3& axes_B,
                                       const Vec3& semi_axes) {
  BonePrimitive p;
  p.name = std::move(name);
  p.body = body;
  p.shape = Shape::kEllipsoid;
  p.p_BC_B = centre_B;
  p.R_BC = axes_B;
  p.semi_axes = semi_axes;
  return p;
}

bool BonePrimitive::contains(const BodyFrame& frame, const Vec3& p_G, double tolerance) const {
  const Mat3 R_GB = body == kGround ? Mat3::Identity() : Mat3(frame.R_GB / frame.p_GB.squaredNorm());
  const Vec3 r_GB = body == kGround ? Vec3::Zero() : frame.r_GB_G;
  const Vec3 u = R_BC.transpose() * (R_GB.transpose() * (p_G - r_GB) - p_BC_B);
  switch (shape) {
    case Shape::kSphere: return u.norm() < radius - tolerance;
    case Shape::kCapsule: {
      const double z = std::clamp(u.z(), -0.5 * length, 0.5 * length);
      return (u - Vec3(0, 0, z)).norm() < radius - tolerance;
    }
    case Shape::kEllipsoid: {
      const Vec3 s = u.cwiseQuotient(semi_axes);
      return s.norm() < 1.0 - tolerance / semi_axes.maxCoeff();
    }
  }
  return false;
}

std::vector<BonePrimitive> shoulderBonePrimitives(const Model& model, const ShoulderPrimitiveSizes& sizes) {
  std::vector<BonePrimitive> out;
  const auto humerus = model.findBody("Humerus");
  const auto gh = model.findLandmark("Humerus", "GH");
  if (humerus && gh) {
    const Vec3 c = model.landmarks()[*gh].p_BL_B;
    out.push_back(BonePrimitive::sphere("humeral head", *humerus, c, sizes.humeral_head_radius));
    const auto huc = model.findLandmark("Humerus", "HUC");
    if (huc) {
      const Vec3 e = model.landmarks()[*huc].p_BL_B;
      out.push_back(BonePrimitive::capsule("humeral shaft", *humerus, c + sizes.shaft_start * (e - c),
                                           c + sizes.shaft_end * (e - c), sizes.humeral_shaft_radius));
    }
  }
  for (const auto& constraint : model.constraints()) {
    const auto* poe = dynamic_cast<const PointOnEllipsoid*>(constraint.get());
    if (!poe) continue;
    const Ellipsoid& e = poe->ellipsoid();
    out.push_back(BonePrimitive::ellipsoid("rib cage", poe->bodyA(), e.centre_A, e.axes_A, e.semi_axes));
    break;
  }
  return out;
}

}  // namespace girdle
