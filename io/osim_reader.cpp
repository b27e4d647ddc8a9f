#include "io/osim_reader.hpp"

#include <Eigen/Geometry>
#include <pugixml.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "io/text_trim.hpp"
#include "io/text_file.hpp"

namespace girdle {

BodyFrame OsimModel::opensimBodyFrame(const BodyFrame& f, int body) const {
  return BodyFrame{f.pointToGlobal(-mass_center.at(body)), f.p_GB, f.R_GB};
}

namespace {

/// Where an XML node is, for messages.
class Source {
 public:
  Source(std::string name, const std::string& text) : name_(std::move(name)) {
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') newlines_.push_back(static_cast<std::ptrdiff_t>(i));
  }
  int line(const pugi::xml_node& n) const {
    const std::ptrdiff_t off = n.offset_debug();
    if (off < 0) return 0;
    return 1 + static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), off) - newlines_.begin());
  }
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& element, const std::string& field,
                         const std::string& problem) const {
    throw ModelError(element, field, problem, name_, line(n));
  }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::vector<std::ptrdiff_t> newlines_;
};

std::string elementName(const pugi::xml_node& n) {
  return std::string(n.name()) + " " + (n.attribute("name") ? std::string(n.attribute("name").value()) : "(unnamed)");
}

std::vector<double> numbers(const Source& src, const pugi::xml_node& owner, const pugi::xml_node& n,
                            const std::string& field) {
  std::istringstream in(n.text().get());
  std::vector<double> out;
  std::string word;
  while (in >> word) {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0' || !std::isfinite(v))
      src.fail(n, elementName(owner), field, "'" + word + "' is not a finite number");
    out.push_back(v);
  }
  return out;
}

/// The numbers of child `field` of `owner`; `count` of them, or `fallback` when absent.
std::vector<double> numbersOf(const Source& src, const pugi::xml_node& owner, const char* field, std::size_t count,
                              const std::vector<double>* fallback) {
  const pugi::xml_node n = owner.child(field);
  if (!n) {
    if (fallback) return *fallback;
    src.fail(owner, elementName(owner), field, "is missing");
  }
  std::vector<double> v = numbers(src, owner, n, field);
  if (v.size() != count)
    src.fail(n, elementName(owner), field, "needs " + std::to_string(count) + " numbers, has " + std::to_string(v.size()));
  return v;
}

Vec3 vec3Of(const Source& src, const pugi::xml_node& owner, const char* field, bool required = false) {
  static const std::vector<double> zero{0.0, 0.0, 0.0};
  const std::vector<double> v = numbersOf(src, owner, field, 3, required ? nullptr : &zero);
  return {v[0], v[1], v[2]};
}

double numberOf(const Source& src, const pugi::xml_node& owner, const char* field, double fallback) {
  const std::vector<double> f{fallback};
  return numbersOf(src, owner, field, 1, &f)[0];
}

bool boolOf(const Source& src, const pugi::xml_node& owner, const char* field) {
  const pugi::xml_node n = owner.child(field);
  if (!n) return false;
  const std::string t = trim(n.text().get());
  if (t == "true") return true;
  if (t == "false" || t.empty()) return false;
  src.fail(n, elementName(owner), field, "must be true or false, is '" + t + "'");
}

Mat3 bodyFixedXYZ(const Vec3& a) { return osimBodyFixedXYZ(a); }

/// The last component of an OpenSim path or socket ("/bodyset/r_humerus" → "r_humerus").
std::string lastComponent(const std::string& path) {
  const std::string t = trim(path);
  const auto slash = t.find_last_of('/');
  return slash == std::string::npos ? t : t.substr(slash + 1);
}

struct RawCoordinate {
  std::string name;
  pugi::xml_node node;
  double default_value = 0.0;
  double range_min = -1e300, range_max = 1e300;
  bool locked = false;
};

/// A joint as the file gives it, in OpenSim body frames.
struct RawJoint {
  pugi::xml_node node;
  std::string type, name, parent, child;
  Vec3 p_parent = Vec3::Zero(), p_child = Vec3::Zero();  // joint frame origins (OpenSim body frames)
  Mat3 R_parent = Mat3::Identity(), R_child = Mat3::Identity();
  std::vector<RawCoordinate> coordinates;
};

RawCoordinate readCoordinate(const Source& src, const pugi::xml_node& joint, const pugi::xml_node& c) {
  RawCoordinate rc;
  rc.node = c;
  rc.name = c.attribute("name").value();
  if (rc.name.empty()) src.fail(c, elementName(joint), "Coordinate", "a coordinate needs a name");
  const std::string type = trim(c.child("motion_type").text().get());
  if (!type.empty() && type != "rotational")
    src.fail(c, "Coordinate " + rc.name, "motion_type",
             "is '" + type + "'; girdle imports rotational coordinates only (no translational or coupled ones): "
             "remove the coordinate or make it rotational");
  if (boolOf(src, c, "prescribed"))
    src.fail(c, "Coordinate " + rc.name, "prescribed",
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
  for (const pugi::xml_node& c : joint.child("coordinates").children("Coordinate")) out.push_back(readCoordinate(src, joint, c));
  return out;
}

/// A TransformAxis's function: Constant(value) or LinearFunction(slope, intercept).
struct AxisFunction {
  bool linear = false;
  double slope = 0.0, value = 0.0;  // angle = slope q + value
};

AxisFunction readAxisFunction(const Source& src, const std::string& joint, const pugi::xml_node& axis) {
  pugi::xml_node f = axis.child("function").first_child();
  if (!f) {  // 4.x: the function is a direct child named "function"
    for (const pugi::xml_node& c : axis.children())
      if (c.type() == pugi::node_element && std::string(c.attribute("name").value()) == "function") f = c;
  }
  const std::string field = std::string("SpatialTransform/") + axis.attribute("name").value();
  if (!f) return {};  // no function: OpenSim's default, zero
  const std::string type = f.name();
  AxisFunction out;
  if (type == "Constant") {
    out.value = numberOf(src, f, "value", 0.0);
  } else if (type == "LinearFunction") {
    const std::vector<double> c = numbersOf(src, f, "coefficients", 2, nullptr);
    out.linear = true;
    out.slope = c[0];
    out.value = c[1];
  } else {
    src.fail(f, joint, field,
             "has a " + type + " function; girdle imports only Constant and LinearFunction transform axes "
             "(a coupled or spline joint would be a different mechanism): replace it by a linear function of one "
             "coordinate or a constant");
  }
  return out;
}

/// Reads the joint's type-specific part into rotations (axes in F), checking the subset.
std::vector<JointRotation> jointRotations(const Source& src, RawJoint& j, std::string& kind) {
  const std::string element = j.type + " " + j.name;
  const auto coordinateIndex = [&](const std::string& name, const pugi::xml_node& at) {
    for (std::size_t i = 0; i < j.coordinates.size(); ++i)
      if (j.coordinates[i].name == name) return static_cast<int>(i);
    src.fail(at, element, "coordinates", "names '" + name + "', which is not a coordinate of this joint");
  };
  const auto needCoordinates = [&](std::size_t n) {
    if (j.coordinates.size() != n)
      src.fail(j.node, element, "coordinates",
               "a " + j.type + " needs " + std::to_string(n) + " coordinate(s), has " + std::to_string(j.coordinates.size()));
  };
  std::vector<JointRotation> rot;
  if (j.type == "WeldJoint") {
    needCoordinates(0);
    kind = "weld";
  } else if (j.type == "PinJoint") {
    needCoordinates(1);
    rot.push_back({Vec3::UnitZ(), 0, 1.0, 0.0});
    kind = "revolute";
  } else if (j.type == "BallJoint") {
    // Body-fixed X-Y-Z rotations, one coordinate each (OpenSim's Euler angles of a ball).
    needCoordinates(3);
    for (int i = 0; i < 3; ++i) rot.push_back({Vec3::Unit(i), i, 1.0, 0.0});
    kind = "ball";
  } else if (j.type == "CustomJoint") {
    const pugi::xml_node st = j.node.child("SpatialTransform");
    if (!st) src.fail(j.node, element, "SpatialTransform", "is missing");
    std::vector<int> used(j.coordinates.size(), 0);
    for (const pugi::xml_node& ax : st.children("TransformAxis")) {
      const std::string axis_name = ax.attribute("name").value();
      const std::string field = "SpatialTransform/" + axis_name;
      std::istringstream names(ax.child("coordinates").text().get());
      std::vector<std::string> coords;
      for (std::string w; names >> w;) coords.push_back(w);
      if (coords.size() > 1)
        src.fail(ax, element, field, "is a function of " + std::to_string(coords.size()) +
                                         " coordinates; girdle imports axes of one coordinate at most");
      const AxisFunction f = readAxisFunction(src, element, ax);
      const bool zero = !(f.linear && !coords.empty() && f.slope != 0.0) && f.value == 0.0;
      if (f.linear && coords.empty())
        src.fail(ax, element, field, "has a LinearFunction but no coordinate: name the coordinate or use a Constant");
      if (axis_name.rfind("translation", 0) == 0) {
        if (!zero)
          src.fail(ax, element, field,
                   "is not identically zero; girdle imports CustomJoints without translation (it has no prismatic "
                   "joint): move a constant offset into the joint's frame locations");
        continue;
      }
      if (axis_name.rfind("rotation", 0) != 0)
        src.fail(ax, element, field, "is neither a rotation nor a translation axis");
      if (zero) continue;
      Vec3 axis = vec3Of(src, ax, "axis", true);
      if (axis.norm() < 1e-12) src.fail(ax, element, field + "/axis", "is zero");
      axis.normalize();
      JointRotation r{axis, -1, 1.0, f.value};
      if (f.linear && !coords.empty()) {
        r.coordinate = coordinateIndex(coords[0], ax);
        r.slope = f.slope;
        ++used[static_cast<std::size_t>(r.coordinate)];
      }
      rot.push_back(r);
    }
    if (rot.size() > 1)
      src.fail(st, element, "SpatialTransform",
               "has " + std::to_string(rot.size()) + " rotations that are not identically zero; girdle imports "
               "CustomJoints with one rotation (a pin) or none (a weld): use a BallJoint for three rotations");
    for (std::size_t i = 0; i < used.size(); ++i)
      if (used[i] != 1)
        src.fail(j.coordinates[i].node, element, "Coordinate " + j.coordinates[i].name,
                 "drives " + std::to_string(used[i]) + " transform axes; girdle needs each coordinate to drive exactly one rotation");
    kind = rot.empty() || rot[0].coordinate < 0 ? "weld" : "revolute";
  } else {
    src.fail(j.node, element, "type",
             "is not supported; girdle imports WeldJoint, PinJoint, BallJoint and CustomJoint (one rotation): "
             "rewrite the joint as one of these");
  }
  if (boolOf(src, j.node, "reverse"))
    src.fail(j.node, element, "reverse", "is true; girdle imports joints in the parent-to-child sense only: set it to false");
  return rot;
}

/// 3.x and earlier: the joint is inside its child body.
RawJoint nestedJoint(const Source& src, const pugi::xml_node& joint, const std::string& child) {
  RawJoint j;
  j.node = joint;
  j.type = joint.name();
  j.name = joint.attribute("name").value();
  j.child = child;
  j.parent = trim(joint.child("parent_body").text().get());
  if (j.parent.empty()) src.fail(joint, j.type + " " + j.name, "parent_body", "is missing");
  j.p_parent = vec3Of(src, joint, "location_in_parent");
  j.R_parent = bodyFixedXYZ(vec3Of(src, joint, "orientation_in_parent"));
  j.p_child = vec3Of(src, joint, "location");
  j.R_child = bodyFixedXYZ(vec3Of(src, joint, "orientation"));
  j.coordinates = readCoordinates(src, joint);
  return j;
}

/// 4.x: the joint sits in the JointSet and names its frames by socket.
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
      R = bodyFixedXYZ(vec3Of(src, f, "orientation"));
      return;
    }
    body = frame;  // the body itself
  };
  side("socket_parent_frame", j.parent, j.p_parent, j.R_parent);
  side("socket_child_frame", j.child, j.p_child, j.R_child);
  j.coordinates = readCoordinates(src, joint);
  return j;
}

struct RawBody {
  std::string name;
  pugi::xml_node node;
  double mass = 0.0;
  Vec3 mass_center = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
};

RawBody readBody(const Source& src, const pugi::xml_node& b) {
  RawBody rb;
  rb.node = b;
  rb.name = b.attribute("name").value();
  rb.mass = numberOf(src, b, "mass", 0.0);
  rb.mass_center = vec3Of(src, b, "mass_center");
  if (b.child("inertia")) {  // 4.x: xx yy zz xy xz yz
    const std::vector<double> i = numbersOf(src, b, "inertia", 6, nullptr);
    rb.inertia << i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2];
  } else {
    const double xx = numberOf(src, b, "inertia_xx", 0.0), yy = numberOf(src, b, "inertia_yy", 0.0),
                 zz = numberOf(src, b, "inertia_zz", 0.0), xy = numberOf(src, b, "inertia_xy", 0.0),
                 xz = numberOf(src, b, "inertia_xz", 0.0), yz = numberOf(src, b, "inertia_yz", 0.0);
    rb.inertia << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  }
  return rb;
}

bool hasObjects(const pugi::xml_node& set) {
  for (const pugi::xml_node& c : set.child("objects").children())
    if (c.type() == pugi::node_element) return true;
  return false;
}

}  // namespace

OsimModel readOsimString(const std::string& xml, const std::string& source_name) {
  const Source src(source_name, xml);
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size());
  if (!parsed) {
    throw ModelError("OpenSimDocument", "XML", parsed.description(), source_name,
                     1 + static_cast<int>(std::count(xml.begin(), xml.begin() + std::min<std::ptrdiff_t>(parsed.offset, static_cast<std::ptrdiff_t>(xml.size())), '\n')));
  }
  const pugi::xml_node document = doc.child("OpenSimDocument");
  if (!document) throw ModelError("OpenSimDocument", "root", "the file is not an OpenSim document", source_name, 1);
  const pugi::xml_node m = document.child("Model");
  if (!m) src.fail(document, "OpenSimDocument", "Model", "is missing");

  OsimModel out{Model{}, {}, {}, document.attribute("Version").as_int(0), {}};
  const std::string model_name = m.attribute("name").value();

  // Bodies and joints, in either layout.
  std::vector<RawBody> bodies;
  std::vector<RawJoint> raw_joints;
  std::string ground = "ground";
  const bool joint_set = hasObjects(m.child("JointSet"));
  if (const pugi::xml_node g = m.child("Ground")) ground = g.attribute("name").value();
  for (const pugi::xml_node& b : m.child("BodySet").child("objects").children("Body")) {
    const pugi::xml_node jn = b.child("Joint").find_child([](const pugi::xml_node& n) { return n.type() == pugi::node_element; });
    const std::string name = b.attribute("name").value();
    if (!joint_set && !jn && !m.child("Ground") && name == "ground") continue;  // the old ground body
    bodies.push_back(readBody(src, b));
    if (jn) raw_joints.push_back(nestedJoint(src, jn, name));
  }
  if (joint_set)
    for (const pugi::xml_node& jn : m.child("JointSet").child("objects").children())
      if (jn.type() == pugi::node_element) raw_joints.push_back(jointSetJoint(src, jn));

  // What is not imported: constraints would change the mechanism, so they are an error;
  // forces (muscles) are read elsewhere, so they are only noted.
  if (hasObjects(m.child("ConstraintSet"))) {
    const pugi::xml_node c = m.child("ConstraintSet").child("objects").first_child();
    src.fail(c, elementName(c), "ConstraintSet",
             "girdle does not import OpenSim constraints (the model would move differently): remove them");
  }
  if (hasObjects(m.child("ForceSet")))
    out.warnings.push_back("the ForceSet (muscles, actuators) is not part of the imported skeleton");

  ModelBuilder builder(model_name.empty() ? "osim" : model_name);
  builder.setGravity(vec3Of(src, m, "gravity", true));

  // Tree order: each joint after its parent's joint.
  std::map<std::string, int> body_index;
  for (std::size_t i = 0; i < bodies.size(); ++i) body_index[bodies[i].name] = static_cast<int>(i);
  std::vector<int> joint_of_body(bodies.size(), -1);
  for (std::size_t k = 0; k < raw_joints.size(); ++k) {
    const RawJoint& j = raw_joints[k];
    const std::string element = j.type + " " + j.name;
    if (!body_index.count(j.child)) src.fail(j.node, element, "child", "names '" + j.child + "', which is not a body");
    if (j.parent != ground && !body_index.count(j.parent))
      src.fail(j.node, element, "parent", "names '" + j.parent + "', which is not a body");
    int& slot = joint_of_body[static_cast<std::size_t>(body_index[j.child])];
    if (slot >= 0) src.fail(j.node, element, "child", "body " + j.child + " already has a joint; girdle imports trees");
    slot = static_cast<int>(k);
  }
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (joint_of_body[i] < 0)
      src.fail(bodies[i].node, "Body " + bodies[i].name, "Joint",
               "the body has no joint; every body needs one (a free body is not imported: give it a joint)");
  std::vector<int> order;
  std::vector<bool> placed(bodies.size(), false);
  for (bool progress = true; progress && order.size() < raw_joints.size();) {
    progress = false;
    for (std::size_t k = 0; k < raw_joints.size(); ++k) {
      const int c = body_index[raw_joints[k].child];
      if (placed[static_cast<std::size_t>(c)]) continue;
      const std::string& p = raw_joints[k].parent;
      if (p == ground || placed[static_cast<std::size_t>(body_index[p])]) {
        placed[static_cast<std::size_t>(c)] = true;
        order.push_back(static_cast<int>(k));
        progress = true;
      }
    }
  }
  if (order.size() < raw_joints.size())
    src.fail(m, "Model " + model_name, "joints", "the joints form a loop or do not reach ground; girdle imports trees");

  // Joint tree (girdle frames) and the reference pose at the default coordinate values.
  std::vector<Mat3> R(bodies.size(), Mat3::Identity());
  std::vector<Vec3> r(bodies.size(), Vec3::Zero());
  std::vector<std::string> kinds;
  const auto massCenter = [&](const std::string& b) { return b == ground ? Vec3::Zero().eval() : bodies[body_index[b]].mass_center; };
  for (int k : order) {
    RawJoint& j = raw_joints[static_cast<std::size_t>(k)];
    TreeJoint t;
    t.name = j.name;
    t.parent = j.parent == ground ? kGround : body_index[j.parent];
    t.child = body_index[j.child];
    t.s_PF = j.p_parent - massCenter(j.parent);
    t.R_PF = j.R_parent;
    t.s_CM = j.p_child - massCenter(j.child);
    t.R_CM = j.R_child;
    const int first = static_cast<int>(out.joints.coordinates.size());
    t.rotations = jointRotations(src, j, t.kind);
    for (JointRotation& rot : t.rotations)
      if (rot.coordinate >= 0) rot.coordinate += first;
    for (const RawCoordinate& c : j.coordinates) {
      if (out.joints.findCoordinate(c.name))
        src.fail(c.node, "Coordinate " + c.name, "name", "is used twice; coordinate names must be unique");
      out.joints.coordinates.push_back({c.name, static_cast<int>(out.joints.joints.size()), c.default_value,
                                        c.range_min, c.range_max, c.locked});
    }
    out.joints.joints.push_back(t);
  }
  const Eigen::VectorXd q0 = out.joints.defaultValues();
  for (const TreeJoint& t : out.joints.joints) {
    const Mat3 R_P = t.parent == kGround ? Mat3::Identity() : R[static_cast<std::size_t>(t.parent)];
    const Vec3 r_P = t.parent == kGround ? Vec3::Zero() : r[static_cast<std::size_t>(t.parent)];
    const auto c = static_cast<std::size_t>(t.child);
    R[c] = R_P * t.R_PF * jointRotation(t, q0) * t.R_CM.transpose();
    r[c] = r_P + R_P * t.s_PF - R[c] * t.s_CM;
  }
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const RawBody& b = bodies[i];
    try {
      builder.addBody(b.name, b.mass, b.inertia, r[i], R[i]);
    } catch (const ModelError& e) {
      throw e.at(source_name, src.line(b.node));
    }
    out.mass_center.push_back(b.mass_center);
  }
  for (std::size_t k = 0; k < out.joints.joints.size(); ++k) {
    const TreeJoint& t = out.joints.joints[k];
    const std::string parent = t.parent == kGround ? "ground" : bodies[static_cast<std::size_t>(t.parent)].name;
    const std::string& child = bodies[static_cast<std::size_t>(t.child)].name;
    try {
      if (t.kind == "weld") {
        builder.addWeldJoint(t.name, parent, child);
      } else if (t.kind == "ball") {
        builder.addSphericalJoint(t.name, parent, t.s_PF, child, t.s_CM);
      } else {  // one rotation about its axis, the same in F and in M
        builder.addRevoluteJoint(t.name, parent, t.s_PF, t.R_PF * t.rotations[0].axis, child, t.s_CM,
                                 t.R_CM * t.rotations[0].axis);
      }
    } catch (const ModelError& e) {
      throw e.at(source_name, src.line(raw_joints[static_cast<std::size_t>(order[k])].node));
    }
  }
  for (const JointCoordinate& c : out.joints.coordinates)
    if (c.default_value < c.range_min || c.default_value > c.range_max)
      out.warnings.push_back("coordinate " + c.name + ": default value outside its range");
  for (const std::string& w : out.warnings) builder.addWarning(w);
  try {
    out.model = std::move(builder).build();
  } catch (const ModelError& e) {
    throw e.file().empty() ? e.at(source_name, src.line(m)) : e;
  }
  for (TreeJoint& t : out.joints.joints) t.constraint = *out.model.findConstraint(t.name);
  return out;
}

OsimModel readOsimFile(const std::string& path) {
  std::string problem;
  const auto text = readTextFile(path, problem);
  if (!text) throw ModelError("file", "path", path + ": " + problem, path, 0);
  return readOsimString(*text, path);
}

Mat3 osimBodyFixedXYZ(const Vec3& a) {
  return (Eigen::AngleAxisd(a[0], Vec3::UnitX()) * Eigen::AngleAxisd(a[1], Vec3::UnitY()) *
          Eigen::AngleAxisd(a[2], Vec3::UnitZ()))
      .toRotationMatrix();
}

}  // namespace girdle
