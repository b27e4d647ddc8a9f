#include "io/osim_joint_reader.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "io/osim_reader.hpp"
#include "io/text.hpp"

namespace girdle::osim {

namespace {

RawCoordinate readCoordinate(const Source& src, const pugi::xml_node& joint, const pugi::xml_node& c) {
  RawCoordinate rc;
  rc.node = c;
  rc.name = c.attribute("name").value();
  if (rc.name.empty()) src.fail(c, elementName(joint), "Coordinate", "a coordinate needs a name");
  rc.declared_motion_type = trim(c.child("motion_type").text().get());  // 3.x only; 4.x derives it
  const std::string& type = rc.declared_motion_type;
  if (!type.empty() && type != "rotational" && type != "translational")
    src.unsupported(c, "Coordinate " + rc.name, "motion_type",
                    "is '" + type + "'; girdle imports rotational and translational coordinates (no coupled ones)");
  if (boolOf(src, c, "prescribed"))
    src.unsupported(c, "Coordinate " + rc.name, "prescribed",
                    "is true; girdle prescribes coordinates from the motion, not in the model: set it to false");
  rc.default_value = numberOf(src, c, "default_value", 0.0);
  if (c.child("range")) {
    const std::vector<double> r = numbersOf(src, c, "range", 2, nullptr);
    rc.range_min = r[0];
    rc.range_max = r[1];
  }
  rc.locked = boolOf(src, c, "locked");
  return rc;
}

std::vector<RawCoordinate> readCoordinates(const Source& src, const pugi::xml_node& joint) {
  std::vector<RawCoordinate> out;
  // 3.x: CoordinateSet/objects/Coordinate; 4.x: coordinates/Coordinate.
  for (const pugi::xml_node& c : joint.child("CoordinateSet").child("objects").children("Coordinate"))
    out.push_back(readCoordinate(src, joint, c));
  for (const pugi::xml_node& c : joint.child("coordinates").children("Coordinate"))
    out.push_back(readCoordinate(src, joint, c));
  return out;
}

/// A TransformAxis's function as slope·q + value: Constant, LinearFunction, or a
/// MultiplierFunction (scale × one of these). False when it is another function (noted).
struct AxisFunction {
  bool linear = false;
  double slope = 0.0, value = 0.0;
};

pugi::xml_node functionElement(const pugi::xml_node& owner) {
  if (const pugi::xml_node f = owner.child("function").first_child()) return f;  // 3.x: <function><Type/></function>
  for (const pugi::xml_node& c : owner.children())  // 4.x: the element itself is named "function"
    if (c.type() == pugi::node_element && std::string(c.attribute("name").value()) == "function") return c;
  return {};
}

bool readFunction(const Source& src, const std::string& element, const std::string& field, const pugi::xml_node& f,
                  AxisFunction& out) {
  const std::string type = f.name();
  if (type == "Constant") {
    out = {false, 0.0, numberOf(src, f, "value", 0.0)};
    return true;
  }
  if (type == "LinearFunction") {
    const std::vector<double> c = numbersOf(src, f, "coefficients", 2, nullptr);
    out = {true, c[0], c[1]};
    return true;
  }
  if (type == "MultiplierFunction") {
    const pugi::xml_node inner = functionElement(f);
    if (!inner) src.fail(f, element, field, "a MultiplierFunction needs the function it scales");
    if (!readFunction(src, element, field, inner, out)) return false;
    const double scale = numberOf(src, f, "scale", 1.0);
    out.slope *= scale;
    out.value *= scale;
    return true;
  }
  src.unsupported(f, element, field,
                  "has a " + type +
                      " function; girdle imports Constant, LinearFunction and MultiplierFunction of "
                      "these on joint axes (a spline would couple the joint's motion to a coordinate nonlinearly)");
  return false;
}

Mat3 rotationAbout(const Vec3& axis, double angle) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); }

void customJointChain(const Source& src, RawJoint& j, JointChain& chain) {
  const std::string element = j.type + " " + j.name;
  const pugi::xml_node st = j.node.child("SpatialTransform");
  if (!st) src.fail(j.node, element, "SpatialTransform", "is missing");
  std::vector<int> uses(j.coordinates.size(), 0);
  std::vector<JointStep> translations, rotations;
  for (const pugi::xml_node& ax : st.children("TransformAxis")) {
    const std::string axis_name = ax.attribute("name").value();
    const std::string field = "SpatialTransform/" + axis_name;
    const bool translation = axis_name.rfind("translation", 0) == 0;
    if (!translation && axis_name.rfind("rotation", 0) != 0)
      src.fail(ax, element, field, "is neither a rotation nor a translation axis");
    std::istringstream names(ax.child("coordinates").text().get());
    std::vector<std::string> coords;
    for (std::string w; names >> w;) coords.push_back(w);
    if (coords.size() > 1) {
      src.unsupported(ax, element, field,
                      "is a function of " + std::to_string(coords.size()) +
                          " coordinates; girdle imports axes of one coordinate at most");
      continue;
    }
    AxisFunction f;
    if (const pugi::xml_node fn = functionElement(ax); fn && !readFunction(src, element, field, fn, f)) continue;
    if (f.linear && coords.empty() && f.slope != 0.0)
      src.fail(ax, element, field, "has a LinearFunction but no coordinate: name the coordinate or use a Constant");
    const bool driven = f.linear && !coords.empty() && f.slope != 0.0;
    if (!driven && f.value == 0.0) continue;  // identically zero
    Vec3 axis = vec3Of(src, ax, "axis", true);
    if (axis.norm() < 1e-12) src.fail(ax, element, field + "/axis", "is zero");
    JointStep step{translation ? JointStep::Kind::kTranslation : JointStep::Kind::kRotation, axis.normalized(), -1, 1.0,
                   f.value};
    if (driven) {
      int index = -1;
      for (std::size_t i = 0; i < j.coordinates.size(); ++i)
        if (j.coordinates[i].name == coords[0]) index = static_cast<int>(i);
      if (index < 0)
        src.fail(ax, element, "coordinates", "names '" + coords[0] + "', which is not a coordinate of this joint");
      step.coordinate = index;
      step.slope = f.slope;
      ++uses[static_cast<std::size_t>(index)];
      if (translation) j.coordinates[static_cast<std::size_t>(index)].rotational = false;
    }
    (translation ? translations : rotations).push_back(step);
  }
  for (std::size_t i = 0; i < uses.size(); ++i)
    if (uses[i] != 1)
      src.unsupported(j.coordinates[i].node, element, "Coordinate " + j.coordinates[i].name,
                      "drives " + std::to_string(uses[i]) +
                          " transform axes; girdle imports coordinates that drive exactly one axis (no coupled ones)");
  // X_FM = (R, p): p along F's axes, so the translations come before the rotations.
  chain.steps = translations;
  chain.steps.insert(chain.steps.end(), rotations.begin(), rotations.end());
}

void scapulothoracicChain(const Source& src, RawJoint& j, JointChain& chain) {
  const std::string element = j.type + " " + j.name;
  if (j.coordinates.size() != 4)
    src.fail(j.node, element, "coordinates",
             "a ScapulothoracicJoint needs 4 coordinates, has " + std::to_string(j.coordinates.size()));
  const Vec3 radii = vec3Of(src, j.node, "thoracic_ellipsoid_radii_x_y_z", true);
  if (!(radii.minCoeff() > 0.0))
    src.fail(j.node, element, "thoracic_ellipsoid_radii_x_y_z", "must be three positive lengths");
  const std::vector<double> zero2{0.0, 0.0}, zero1{0.0};
  const std::vector<double> origin = numbersOf(src, j.node, "scapula_winging_axis_origin", 2, &zero2);
  const double delta = numbersOf(src, j.node, "scapula_winging_axis_direction", 1, &zero1)[0];
  if (origin[0] != 0.0 || origin[1] != 0.0)
    src.unsupported(j.node.child("scapula_winging_axis_origin"), element, "scapula_winging_axis_origin",
                    "is not (0, 0); girdle imports a winging axis through the glide point only");
  for (const RawCoordinate& c : j.coordinates)
    if (c.locked)
      src.unsupported(c.node, element, "Coordinate " + c.name,
                      "is locked; girdle does not lock scapulothoracic coordinates");
  const double quarter = M_PI / 2;
  chain.frame_turn = rotationAbout(Vec3::UnitZ(), quarter);
  using K = JointStep::Kind;
  chain.steps = {
      {K::kRotation, Vec3::UnitX(), 0, 1.0, 0.0},
      {K::kRotation, Vec3::UnitY(), 1, 1.0, 0.0},
      {K::kRotation, Vec3::UnitZ(), 2, 1.0, 0.0},
      {K::kEllipsoidOrigin, Vec3(radii.y(), radii.x(), radii.z()), -1, 1.0, 0.0},
      {K::kRotation, Vec3::UnitZ(), -1, 1.0, -quarter},
      {K::kRotation, Vec3(-std::sin(delta), std::cos(delta), 0.0), 3, 1.0, 0.0},
  };
}

}  // namespace

RawJoint nestedJoint(const Source& src, const pugi::xml_node& joint, const std::string& child) {
  RawJoint j;
  j.node = joint;
  j.type = joint.name();
  j.name = joint.attribute("name").value();
  j.child = child;
  j.parent = trim(joint.child("parent_body").text().get());
  if (j.parent.empty()) src.fail(joint, j.type + " " + j.name, "parent_body", "is missing");
  j.p_parent = vec3Of(src, joint, "location_in_parent");
  j.R_parent = osimBodyFixedXYZ(vec3Of(src, joint, "orientation_in_parent"));
  j.p_child = vec3Of(src, joint, "location");
  j.R_child = osimBodyFixedXYZ(vec3Of(src, joint, "orientation"));
  j.coordinates = readCoordinates(src, joint);
  return j;
}

RawJoint jointSetJoint(const Source& src, const pugi::xml_node& joint) {
  RawJoint j;
  j.node = joint;
  j.type = joint.name();
  j.name = joint.attribute("name").value();
  const std::string element = j.type + " " + j.name;
  const auto side = [&](const char* socket, std::string& body, Vec3& p, Mat3& R) {
    const std::string frame = lastComponent(joint.child(socket).text().get());
    if (frame.empty()) src.fail(joint, element, socket, "is missing");
    for (const pugi::xml_node& f : joint.child("frames").children()) {
      if (frame != f.attribute("name").value()) continue;
      if (std::string(f.name()) != "PhysicalOffsetFrame")
        src.fail(f, element, socket, "names a " + std::string(f.name()) + "; girdle reads PhysicalOffsetFrames");
      body = lastComponent(f.child("socket_parent").text().get());
      p = vec3Of(src, f, "translation");
      R = osimBodyFixedXYZ(vec3Of(src, f, "orientation"));
      return;
    }
    body = frame;  // the body itself
  };
  side("socket_parent_frame", j.parent, j.p_parent, j.R_parent);
  side("socket_child_frame", j.child, j.p_child, j.R_child);
  j.coordinates = readCoordinates(src, joint);
  return j;
}

JointChain readJointChain(const Source& src, RawJoint& j) {
  const std::string element = j.type + " " + j.name;
  const auto needCoordinates = [&](std::size_t n) {
    if (j.coordinates.size() != n)
      src.fail(j.node, element, "coordinates",
               "a " + j.type + " needs " + std::to_string(n) + " coordinate(s), has " +
                   std::to_string(j.coordinates.size()));
  };
  JointChain chain;
  using K = JointStep::Kind;
  if (j.type == "WeldJoint") {
    needCoordinates(0);
  } else if (j.type == "PinJoint") {
    needCoordinates(1);
    chain.steps.push_back({K::kRotation, Vec3::UnitZ(), 0, 1.0, 0.0});
  } else if (j.type == "BallJoint") {
    needCoordinates(3);  // body-fixed X-Y-Z rotations, one coordinate each
    for (int i = 0; i < 3; ++i) chain.steps.push_back({K::kRotation, Vec3::Unit(i), i, 1.0, 0.0});
  } else if (j.type == "CustomJoint") {
    customJointChain(src, j, chain);
  } else if (j.type == "ScapulothoracicJoint") {
    scapulothoracicChain(src, j, chain);
  } else {
    src.unsupported(j.node, element, "type",
                    "is not supported; girdle imports WeldJoint, PinJoint, BallJoint, CustomJoint and "
                    "ScapulothoracicJoint");
  }
  if (boolOf(src, j.node, "reverse"))
    src.unsupported(j.node, element, "reverse",
                    "is true; girdle imports joints in the parent-to-child sense only: set it to false");
  for (const RawCoordinate& c : j.coordinates) {
    const std::string derived = c.rotational ? "rotational" : "translational";
    if (!c.declared_motion_type.empty() && c.declared_motion_type != derived &&
        (c.declared_motion_type == "rotational" || c.declared_motion_type == "translational"))
      src.unsupported(c.node, "Coordinate " + c.name, "motion_type",
                      "is '" + c.declared_motion_type + "' but the coordinate drives a " +
                          (c.rotational ? "rotation" : "translation") + " of " + element);
  }
  return chain;
}

JointConstraintSpec jointConstraint(const Source& src, const RawJoint& raw, const TreeJoint& t,
                                    const std::vector<JointCoordinate>& coordinates, const Eigen::VectorXd& x0) {
  JointConstraintSpec spec;
  spec.s_P = t.s_PF;
  spec.s_C = t.s_CM;
  if (raw.type == "ScapulothoracicJoint") {
    spec.kind = "scapulothoracic";
    spec.ellipsoid.centre_A = t.s_PF;
    spec.ellipsoid.axes_A = t.R_PF;
    spec.ellipsoid.semi_axes = t.steps.at(3).axis;
    spec.winging_C = t.R_CM * t.steps.back().axis;
    return spec;
  }
  // Free steps: driven by an unlocked coordinate. Everything else is fixed at x0.
  const auto isFree = [&](const JointStep& s) {
    return s.driven() && !coordinates.at(static_cast<std::size_t>(s.coordinate)).locked;
  };
  std::vector<std::size_t> free_rotations;
  int free_translations = 0;
  for (std::size_t i = 0; i < t.steps.size(); ++i) {
    if (!isFree(t.steps[i])) continue;
    switch (t.steps[i].kind) {
      case JointStep::Kind::kTranslation: ++free_translations; break;
      case JointStep::Kind::kRotation: free_rotations.push_back(i); break;
      case JointStep::Kind::kEllipsoidOrigin:
        throw std::logic_error(raw.type + " " + raw.name +
                               ": only a ScapulothoracicJoint has an ellipsoid-origin step");
    }
  }
  const std::string element = raw.type + " " + raw.name;
  if (free_translations == 3 && free_rotations.size() == 3) {
    spec.kind = "free";
    return spec;
  }
  if (free_translations != 0) {
    src.unsupported(raw.node, element, "SpatialTransform",
                    std::to_string(free_translations) + " free translation(s) with " +
                        std::to_string(free_rotations.size()) +
                        " free rotation(s); girdle imports joints that translate freely in all three directions and "
                        "rotate freely about three axes, or do not translate");
    spec.kind = "weld";
    return spec;
  }
  // Rotations of the chain before and after step i, at x0.
  const auto chainRotation = [&](std::size_t from, std::size_t to) {
    Mat3 R = Mat3::Identity();
    for (std::size_t k = from; k < to; ++k) {
      const JointStep& s = t.steps[k];
      if (s.kind != JointStep::Kind::kRotation) continue;
      R = R * rotationAbout(s.axis, s.coordinate < 0 ? s.offset : s.slope * x0[s.coordinate] + s.offset);
    }
    return R;
  };
  const auto axisInF = [&](std::size_t i) { return Vec3(chainRotation(0, i) * t.steps[i].axis); };
  const auto axisInM = [&](std::size_t i) {
    return Vec3(chainRotation(i + 1, t.steps.size()).transpose() * t.steps[i].axis);
  };
  spec.s_P = t.s_PF + t.R_PF * jointPose(t, x0).p;  // fixed translations move the centre in F
  static const char* kinds[] = {"weld", "revolute", "universal", "spherical"};
  spec.kind = kinds[free_rotations.size()];
  if (free_rotations.size() == 1) {
    spec.axis_P = t.R_PF * axisInF(free_rotations[0]);
    spec.axis_C = t.R_CM * axisInM(free_rotations[0]);
  } else if (free_rotations.size() == 2) {
    spec.axis_P = t.R_PF * axisInF(free_rotations[0]);
    spec.axis_C = t.R_CM * axisInM(free_rotations[1]);
  }
  return spec;
}

}  // namespace girdle::osim
