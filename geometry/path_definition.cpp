#include "geometry/path_definition.hpp"

#include <cmath>
#include <stdexcept>

#include "geometry/overloaded.hpp"
#include "multibody/model_error.hpp"

namespace girdle {

namespace {

std::string pathName(const PathDefinition& path) {
  return "path " + (path.name.empty() ? std::string("(unnamed)") : path.name);
}

std::string elementName(const PathDefinition& path, std::size_t k) {
  std::string s = pathName(path) + ", ";
  if (k < path.element_labels.size() && !path.element_labels[k].empty()) return s + path.element_labels[k];
  return s + "element " + std::to_string(k + 1) + " (" + elementKindName(path.elements[k]) + ")";
}

bool finite(const Vec3& v) { return v.allFinite(); }

/// The OpenSim wrap objects: body, frame, dimensions, quadrant and the range of points.
void validateOpenSimWraps(const PathDefinition& path, int body_count, double rotation_tolerance) {
  const int points = static_cast<int>(path.elements.size());
  for (const OsimPathWrap& w : path.opensim_wraps) {
    const OsimWrapObject& o = w.object;
    const std::string name = "muscle path " + path.name + ", " + osimWrapTypeName(o.shape) + " " + o.name;
    if (o.body < kGround || o.body >= body_count) throw ModelError(name, "body", "is not a body of the model");
    if (!o.p_BO_B.allFinite()) throw ModelError(name, "translation", "must be finite");
    const double err = (o.R_BO.transpose() * o.R_BO - Mat3::Identity()).cwiseAbs().maxCoeff();
    if (!(err <= rotation_tolerance) || o.R_BO.determinant() <= 0.0)
      throw ModelError(name, "xyz_body_rotation", "does not give a rotation");
    const bool sized = o.shape == OsimWrapShape::kEllipsoid ? (o.radii.array() > 0.0).all() && o.radii.allFinite()
                                                            : o.radius > 0.0 && std::isfinite(o.radius);
    if (!sized) throw ModelError(name, "dimensions", "must be positive and finite");
    if (o.shape == OsimWrapShape::kCylinder && !(o.length > 0.0 && std::isfinite(o.length)))
      throw ModelError(name, "length", "must be positive and finite");
    if (o.quadrant_axis < -1 || o.quadrant_axis > 2 || (o.quadrant_axis >= 0) != (o.quadrant_sign != 0))
      throw ModelError(name, "quadrant", "is not a valid quadrant");
    const int first = w.range_first < 0 ? 0 : w.range_first, last = w.range_last < 0 ? points - 1 : w.range_last;
    if (first >= points || last >= points || first >= last)
      throw ModelError(name, "range", "must name two different points of the path, first before last");
  }
}

/// The moving points: a fixed point of the path each, driven by a coordinate of a joint the
/// path's coordinate sources hold.
void validateMovingPoints(const PathDefinition& path, int body_count) {
  const std::string whole = pathName(path);
  const int points = static_cast<int>(path.elements.size());
  auto isFixed = [&](std::size_t k) { return std::holds_alternative<FixedPoint>(path.elements[k]); };
  for (const MovingPoint& mp : path.moving_points) {
    if (mp.element < 0 || mp.element >= points || !isFixed(static_cast<std::size_t>(mp.element)))
      throw ModelError(whole, "moving point",
                       "element " + std::to_string(mp.element) + " is not a fixed point of the path");
    const std::string name = elementName(path, static_cast<std::size_t>(mp.element));
    if (mp.source < 0 || mp.source >= static_cast<int>(path.coordinate_sources.size()))
      throw ModelError(name, "coordinate", "names no joint of the path's coordinate sources");
    const JointCoordinateInverse& src = path.coordinate_sources[static_cast<std::size_t>(mp.source)];
    if (mp.coordinate < 0 || mp.coordinate >= src.reference.size())
      throw ModelError(name, "coordinate", "is not a coordinate of the model");
    const TreeJoint& j = src.joint;
    if (j.child < 0 || j.child >= body_count || j.parent < kGround || j.parent >= body_count)
      throw ModelError(name, "coordinate", "its joint " + j.name + " names bodies the model does not have");
    if (!mp.shift.allFinite() || !(mp.range_min <= mp.range_max))
      throw ModelError(name, "location", "needs a finite shift and a range with min <= max");
  }
}

}  // namespace

std::string elementKindName(const PathElement& e) {
  return std::visit(Overloaded{[](const FixedPoint&) { return std::string("fixed point"); },
                               [](const SphereObstacle&) { return std::string("sphere"); },
                               [](const CylinderObstacle&) { return std::string("cylinder"); },
                               [](const DoubleCylinderObstacle&) { return std::string("double cylinder"); },
                               [](const StubObstacle&) { return std::string("stub"); }},
                    e);
}

void validatePath(const PathDefinition& path, int body_count, double rotation_tolerance) {
  const std::string whole = pathName(path);
  if (path.elements.size() < 2) throw ModelError(whole, "elements", "needs at least an origin and an insertion");
  if (!path.element_labels.empty() && path.element_labels.size() != path.elements.size())
    throw ModelError(whole, "element_labels", "must be empty or have one label per element");
  const std::size_t n = path.elements.size();
  auto isFixed = [&](std::size_t k) { return std::holds_alternative<FixedPoint>(path.elements[k]); };
  if (!isFixed(0)) throw ModelError(elementName(path, 0), "kind", "the first element (origin) must be a fixed point");
  if (!isFixed(n - 1))
    throw ModelError(elementName(path, n - 1), "kind", "the last element (insertion) must be a fixed point");

  for (std::size_t k = 0; k < n; ++k) {
    const std::string name = elementName(path, k);
    auto checkBody = [&](int body, const std::string& field) {
      if (body < kGround || body >= body_count)
        throw ModelError(name, field,
                         "body index " + std::to_string(body) + " does not exist (the model has " +
                             std::to_string(body_count) + " bodies; -1 is the ground)");
    };
    auto checkPoint = [&](const Vec3& p, const std::string& field) {
      if (!finite(p)) throw ModelError(name, field, "must be finite");
    };
    auto checkDiameter = [&](double d, const std::string& field) {
      if (!std::isfinite(d)) throw ModelError(name, field, "must be a finite number");
      if (d == 0.0) throw ModelError(name, field, "must be non-zero (radius = |diameter|/2)");
    };
    auto checkFrame = [&](const Mat3& R, const std::string& field) {
      if (!R.allFinite()) throw ModelError(name, field, "must be finite");
      const double err = (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
      if (err > rotation_tolerance || R.determinant() <= 0.0)
        throw ModelError(name, field,
                         "the obstacle axes must be orthonormal and right-handed (error " + std::to_string(err) +
                             ", det " + std::to_string(R.determinant()) +
                             "); see obstacleFrameFromAxes to build a frame from printed axes");
    };
    auto checkCylinder = [&](const CylinderObstacle& c, const std::string& prefix) {
      checkBody(c.body, prefix + "body");
      checkPoint(c.p_BO_B, prefix + "centre");
      checkFrame(c.R_BO, prefix + "axes");
      checkDiameter(c.diameter, prefix + "diameter");
    };
    std::visit(Overloaded{[&](const FixedPoint& p) {
                            checkBody(p.body, "body");
                            checkPoint(p.p_BP_B, "position");
                          },
                          [&](const SphereObstacle& s) {
                            checkBody(s.body, "body");
                            checkPoint(s.p_BO_B, "centre");
                            checkDiameter(s.diameter, "diameter");
                          },
                          [&](const CylinderObstacle& c) { checkCylinder(c, ""); },
                          [&](const DoubleCylinderObstacle& c) {
                            checkCylinder(c.first, "first cylinder ");
                            checkCylinder(c.second, "second cylinder ");
                          },
                          [&](const StubObstacle& s) {
                            checkBody(s.body, "body");
                            checkPoint(s.p_BO_B, "centre");
                            checkFrame(s.R_BO, "axes");
                            checkDiameter(s.diameter, "diameter");
                          }},
               path.elements[k]);
    if (!path.opensim_wraps.empty() && !isFixed(k))
      throw ModelError(name, "kind", "a path with OpenSim wrap objects can hold fixed points only");
    if (!isFixed(k) && (!isFixed(k - 1) || !isFixed(k + 1)))
      throw ModelError(name, "position in path",
                       "an obstacle must have a fixed point (origin, via point or insertion) just before and just "
                       "after it");
  }
  validateOpenSimWraps(path, body_count, rotation_tolerance);
  validateMovingPoints(path, body_count);
}

Mat3 obstacleFrameFromAxes(const Vec3& x_axis, const Vec3& y_axis, const Vec3& z_axis, double* deviation) {
  const double nz = z_axis.norm();
  if (!(nz > 0.0)) throw std::invalid_argument("obstacleFrameFromAxes: the z axis is zero");
  const Vec3 z = z_axis / nz;
  const Vec3 x_perp = x_axis - x_axis.dot(z) * z;
  if (!(x_perp.norm() > 1e-6 * x_axis.norm()) || !(x_axis.norm() > 0.0))
    throw std::invalid_argument("obstacleFrameFromAxes: the x axis is zero or parallel to the z axis");
  const Vec3 x = x_perp.normalized();
  const Vec3 y = z.cross(x);
  Mat3 R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  if (deviation) {
    Mat3 printed;
    printed.col(0) = x_axis;
    printed.col(1) = y_axis;
    printed.col(2) = z_axis;
    *deviation = (printed - R).cwiseAbs().maxCoeff();
  }
  return R;
}

}  // namespace girdle
