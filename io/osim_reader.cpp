#include "io/osim_reader.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <pugixml.hpp>
#include <sstream>

#include "io/osim_joint_reader.hpp"
#include "io/osim_xml.hpp"
#include "io/text.hpp"
#include "io/text_file.hpp"
#include "multibody/coordinate_assembly.hpp"
#include "multibody/spherical_joint.hpp"

namespace girdle {

BodyFrame OsimModel::opensimBodyFrame(const BodyFrame& f, int body) const {
  return BodyFrame{f.pointToGlobal(-mass_center.at(body)), f.p_GB, f.R_GB};
}

namespace {

using osim::boolOf;
using osim::elementName;
using osim::lastComponent;
using osim::numberOf;
using osim::numbersOf;
using osim::RawJoint;
using osim::Source;
using osim::vec3Of;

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

/// A loop-closing constraint of the ConstraintSet (PointConstraint), in OpenSim body frames.
struct RawPointConstraint {
  pugi::xml_node node;
  std::string name, body_1, body_2;
  Vec3 location_1 = Vec3::Zero(), location_2 = Vec3::Zero();
};

std::vector<RawPointConstraint> readConstraintSet(const Source& src, const pugi::xml_node& model) {
  std::vector<RawPointConstraint> out;
  for (const pugi::xml_node& c : model.child("ConstraintSet").child("objects").children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string element = elementName(c);
    const bool off = (c.child("isEnforced") && !boolOf(src, c, "isEnforced")) || boolOf(src, c, "isDisabled");
    if (off) continue;  // not enforced: no part of the mechanism
    if (std::string(c.name()) != "PointConstraint") {
      src.unsupported(
          c, element, "ConstraintSet",
          "girdle imports PointConstraint only (a " + std::string(c.name()) + " would move the model differently)");
      continue;
    }
    RawPointConstraint p;
    p.node = c;
    p.name = c.attribute("name").value();
    // 4.x names the bodies by socket, 3.x by body_1/body_2.
    p.body_1 = lastComponent((c.child("socket_body_1") ? c.child("socket_body_1") : c.child("body_1")).text().get());
    p.body_2 = lastComponent((c.child("socket_body_2") ? c.child("socket_body_2") : c.child("body_2")).text().get());
    if (p.body_1.empty()) src.fail(c, element, "socket_body_1", "is missing");
    if (p.body_2.empty()) src.fail(c, element, "socket_body_2", "is missing");
    p.location_1 = vec3Of(src, c, "location_body_1", true);
    p.location_2 = vec3Of(src, c, "location_body_2", true);
    out.push_back(p);
  }
  return out;
}

/// A marker of the MarkerSet: its body and location (OpenSim body frame).
struct RawMarker {
  pugi::xml_node node;
  std::string name, body;
  Vec3 location = Vec3::Zero();
};

std::vector<RawMarker> readMarkerSet(const Source& src, const pugi::xml_node& model) {
  std::vector<RawMarker> out;
  for (const pugi::xml_node& k : model.child("MarkerSet").child("objects").children("Marker")) {
    RawMarker r{k, k.attribute("name").value(), {}, vec3Of(src, k, "location")};
    // 4.x: socket_parent_frame (a body path); 3.x: body.
    r.body =
        lastComponent((k.child("socket_parent_frame") ? k.child("socket_parent_frame") : k.child("body")).text().get());
    if (r.name.empty()) src.fail(k, "Marker", "name", "a marker needs a name");
    if (r.body.empty()) src.fail(k, "Marker " + r.name, "socket_parent_frame", "is missing");
    out.push_back(r);
  }
  return out;
}

/// Tree order: each joint after its parent's joint.
std::vector<int> treeOrder(const Source& src, const pugi::xml_node& m, const std::vector<RawBody>& bodies,
                           const std::vector<RawJoint>& raw_joints, const std::map<std::string, int>& body_index,
                           const std::string& ground) {
  const std::string model_name = m.attribute("name").value();
  std::vector<int> joint_of_body(bodies.size(), -1);
  for (std::size_t k = 0; k < raw_joints.size(); ++k) {
    const RawJoint& j = raw_joints[k];
    const std::string element = j.type + " " + j.name;
    if (!body_index.count(j.child)) src.fail(j.node, element, "child", "names '" + j.child + "', which is not a body");
    if (j.parent != ground && !body_index.count(j.parent))
      src.fail(j.node, element, "parent", "names '" + j.parent + "', which is not a body");
    int& slot = joint_of_body[static_cast<std::size_t>(body_index.at(j.child))];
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
      const int c = body_index.at(raw_joints[k].child);
      if (placed[static_cast<std::size_t>(c)]) continue;
      const std::string& p = raw_joints[k].parent;
      if (p == ground || placed[static_cast<std::size_t>(body_index.at(p))]) {
        placed[static_cast<std::size_t>(c)] = true;
        order.push_back(static_cast<int>(k));
        progress = true;
      }
    }
  }
  if (order.size() < raw_joints.size())
    src.fail(m, "Model " + model_name, "joints", "the joints form a loop or do not reach ground; girdle imports trees");
  return order;
}

/// Body poses (origin at the centre of mass, OpenSim axes) at coordinate values x, down the tree.
void treePoses(const JointCoordinates& joints, const Eigen::VectorXd& x, std::vector<Vec3>& r, std::vector<Mat3>& R) {
  for (const TreeJoint& t : joints.joints) {
    const Mat3 R_P = t.parent == kGround ? Mat3::Identity() : R[static_cast<std::size_t>(t.parent)];
    const Vec3 r_P = t.parent == kGround ? Vec3::Zero() : r[static_cast<std::size_t>(t.parent)];
    const auto c = static_cast<std::size_t>(t.child);
    const RelativeMotion X = jointPose(t, x);
    R[c] = R_P * t.R_PF * X.R * t.R_CM.transpose();
    r[c] = r_P + R_P * t.s_PF + R_P * t.R_PF * X.p - R[c] * t.s_CM;
  }
}

/// The Model element of an OpenSim document (ModelError naming the line of an XML error).
pugi::xml_node modelElement(const pugi::xml_document& doc, const pugi::xml_parse_result& parsed, const Source& src,
                            const std::string& xml, const std::string& source_name) {
  if (!parsed) {
    throw ModelError(
        "OpenSimDocument", "XML", parsed.description(), source_name,
        1 + static_cast<int>(std::count(
                xml.begin(),
                xml.begin() + std::min<std::ptrdiff_t>(parsed.offset, static_cast<std::ptrdiff_t>(xml.size())), '\n')));
  }
  const pugi::xml_node document = doc.child("OpenSimDocument");
  if (!document) throw ModelError("OpenSimDocument", "root", "the file is not an OpenSim document", source_name, 1);
  const pugi::xml_node m = document.child("Model");
  if (!m) src.fail(document, "OpenSimDocument", "Model", "is missing");
  return m;
}

/// What the Model element holds, read before anything is built: bodies and joints (in either
/// layout), loop closures and markers, and the joints in tree order.
struct RawModel {
  pugi::xml_node node;
  std::string name;
  std::string ground = "ground";
  std::vector<RawBody> bodies;
  std::vector<RawJoint> joints;
  std::vector<RawPointConstraint> closures;
  std::vector<RawMarker> markers;
  std::map<std::string, int> body_index;
  std::vector<int> order;  ///< indices into `joints`, each after its parent's

  Vec3 massCenter(const std::string& body) const {
    return body == ground ? Vec3::Zero().eval() : bodies[static_cast<std::size_t>(body_index.at(body))].mass_center;
  }
  int bodyOf(const std::string& body) const { return body == ground ? kGround : body_index.at(body); }
  std::string nameOf(int body) const {
    return body == kGround ? std::string("ground") : bodies[static_cast<std::size_t>(body)].name;
  }
};

RawModel readRawModel(const Source& src, const pugi::xml_node& m, std::vector<std::string>& warnings) {
  RawModel raw;
  raw.node = m;
  raw.name = m.attribute("name").value();
  const bool joint_set = hasObjects(m.child("JointSet"));
  if (const pugi::xml_node g = m.child("Ground")) raw.ground = g.attribute("name").value();
  for (const pugi::xml_node& b : m.child("BodySet").child("objects").children("Body")) {
    const pugi::xml_node jn =
        b.child("Joint").find_child([](const pugi::xml_node& n) { return n.type() == pugi::node_element; });
    const std::string name = b.attribute("name").value();
    if (!joint_set && !jn && !m.child("Ground") && name == "ground") continue;  // the old ground body
    raw.bodies.push_back(readBody(src, b));
    if (jn) raw.joints.push_back(osim::nestedJoint(src, jn, name));
  }
  if (joint_set)
    for (const pugi::xml_node& jn : m.child("JointSet").child("objects").children())
      if (jn.type() == pugi::node_element) raw.joints.push_back(osim::jointSetJoint(src, jn));
  raw.closures = readConstraintSet(src, m);
  raw.markers = readMarkerSet(src, m);
  if (hasObjects(m.child("ForceSet")))
    warnings.push_back("the ForceSet (muscles, actuators) is not part of the imported skeleton");
  for (std::size_t i = 0; i < raw.bodies.size(); ++i) raw.body_index[raw.bodies[i].name] = static_cast<int>(i);
  raw.order = treeOrder(src, m, raw.bodies, raw.joints, raw.body_index, raw.ground);
  return raw;
}

/// The joint tree in girdle frames (origins at the centres of mass), with its coordinates.
JointCoordinates jointTree(const Source& src, RawModel& raw) {
  JointCoordinates tree;
  for (int k : raw.order) {
    RawJoint& j = raw.joints[static_cast<std::size_t>(k)];
    const osim::JointChain chain = osim::readJointChain(src, j);
    TreeJoint t;
    t.name = j.name;
    t.parent = raw.bodyOf(j.parent);
    t.child = raw.body_index.at(j.child);
    t.s_PF = j.p_parent - raw.massCenter(j.parent);
    t.R_PF = j.R_parent * chain.frame_turn;
    t.s_CM = j.p_child - raw.massCenter(j.child);
    t.R_CM = j.R_child;
    t.steps = chain.steps;
    const int first = static_cast<int>(tree.coordinates.size());
    for (JointStep& step : t.steps)
      if (step.coordinate >= 0) step.coordinate += first;
    for (const osim::RawCoordinate& c : j.coordinates) {
      if (tree.findCoordinate(c.name))
        src.fail(c.node, "Coordinate " + c.name, "name", "is used twice; coordinate names must be unique");
      tree.coordinates.push_back({c.name, static_cast<int>(tree.joints.size()), c.default_value, c.range_min,
                                  c.range_max, c.locked, c.rotational});
    }
    tree.joints.push_back(t);
  }
  return tree;
}

/// Every closure and marker names a body of the model.
void checkBodyNames(const Source& src, const RawModel& raw) {
  for (const RawPointConstraint& p : raw.closures)
    for (const std::string* b : {&p.body_1, &p.body_2})
      if (*b != raw.ground && !raw.body_index.count(*b))
        src.fail(p.node, "PointConstraint " + p.name, "socket_body", "names '" + *b + "', which is not a body");
  for (const RawMarker& k : raw.markers)
    if (k.body != raw.ground && !raw.body_index.count(k.body))
      src.fail(k.node, "Marker " + k.name, "socket_parent_frame", "names '" + k.body + "', which is not a body");
}

/// The loop closures in girdle frames.
std::vector<std::shared_ptr<const Constraint>> closureRows(const RawModel& raw) {
  std::vector<std::shared_ptr<const Constraint>> rows;
  for (const RawPointConstraint& p : raw.closures)
    rows.push_back(std::make_shared<SphericalJoint>(p.name, raw.bodyOf(p.body_1),
                                                    p.location_1 - raw.massCenter(p.body_1), raw.bodyOf(p.body_2),
                                                    p.location_2 - raw.massCenter(p.body_2)));
  return rows;
}

/// The default coordinate values assembled onto the loop closures (the tree holds its own
/// joints at any values; a closure holds only where the coordinates agree), written back as
/// the coordinates' defaults.
void assembleDefaults(const Source& src, const RawModel& raw,
                      const std::vector<std::shared_ptr<const Constraint>>& closures, OsimModel& out) {
  if (closures.empty()) return;
  const Eigen::VectorXd x0 = out.joints.defaultValues();
  std::vector<Mat3> R(raw.bodies.size(), Mat3::Identity());
  std::vector<Vec3> r(raw.bodies.size(), Vec3::Zero());
  treePoses(out.joints, x0, r, R);
  ModelBuilder skeleton("tree");
  skeleton.setStrictInertia(false);
  for (std::size_t i = 0; i < raw.bodies.size(); ++i)
    skeleton.addBody(raw.bodies[i].name, raw.bodies[i].mass, raw.bodies[i].inertia, r[i], R[i]);
  const Model tree = std::move(skeleton).build();
  const CoordinateAssembly assembled = assembleCoordinates(tree, out.joints, closures, x0);
  if (!(assembled.residual <= 1e-9))
    src.fail(raw.node.child("ConstraintSet"), "Model " + raw.name, "ConstraintSet",
             "the constraints cannot be met near the default coordinate values (largest gap " +
                 std::to_string(assembled.residual) + " m after assembly)");
  const Eigen::VectorXd& x_ref = assembled.values;
  const double moved = (x_ref - x0).cwiseAbs().maxCoeff();
  if (moved > 1e-9)
    out.warnings.push_back(
        "the default coordinate values were assembled onto the model's constraints (largest change " +
        std::to_string(moved) + ")");
  for (std::size_t c = 0; c < out.joints.coordinates.size(); ++c)
    out.joints.coordinates[c].default_value = x_ref[static_cast<Eigen::Index>(c)];
}

/// The bodies at their poses for the default coordinate values, and the markers as landmarks
/// (a marker fixed in ground is no part of the model's motion).
void addBodiesAndLandmarks(const Source& src, const RawModel& raw, ModelBuilder& builder, OsimModel& out) {
  std::vector<Mat3> R(raw.bodies.size(), Mat3::Identity());
  std::vector<Vec3> r(raw.bodies.size(), Vec3::Zero());
  treePoses(out.joints, out.joints.defaultValues(), r, R);
  for (std::size_t i = 0; i < raw.bodies.size(); ++i) {
    const RawBody& b = raw.bodies[i];
    try {
      builder.addBody(b.name, b.mass, b.inertia, r[i], R[i]);
    } catch (const ModelError& e) {
      throw e.at(src.name(), src.line(b.node));
    }
    out.mass_center.push_back(b.mass_center);
  }
  for (const RawMarker& k : raw.markers) {
    if (k.body == raw.ground) {
      out.warnings.push_back("marker " + k.name + " is fixed in ground and not imported");
      continue;
    }
    try {
      builder.addLandmark(k.body, k.name, k.location - raw.massCenter(k.body));
    } catch (const ModelError& e) {
      throw e.at(src.name(), src.line(k.node));
    }
  }
}

/// Each tree joint as the constraint of its kind.
void addJoints(const Source& src, const RawModel& raw, const std::vector<osim::JointConstraintSpec>& specs,
               ModelBuilder& builder, OsimModel& out) {
  for (std::size_t k = 0; k < out.joints.joints.size(); ++k) {
    TreeJoint& t = out.joints.joints[k];
    const osim::JointConstraintSpec& spec = specs[k];
    t.kind = spec.kind;
    const std::string parent = raw.nameOf(t.parent), child = raw.nameOf(t.child);
    try {
      if (spec.kind == "free") continue;
      if (spec.kind == "weld")
        builder.addWeldJoint(t.name, parent, child);
      else if (spec.kind == "spherical")
        builder.addSphericalJoint(t.name, parent, spec.s_P, child, spec.s_C);
      else if (spec.kind == "revolute")
        builder.addRevoluteJoint(t.name, parent, spec.s_P, spec.axis_P, child, spec.s_C, spec.axis_C);
      else if (spec.kind == "universal")
        builder.addUniversalJoint(t.name, parent, spec.s_P, spec.axis_P, child, spec.s_C, spec.axis_C);
      else if (spec.kind == "scapulothoracic")
        builder.addScapulothoracicJoint(t.name, parent, spec.ellipsoid, child, spec.s_C, spec.winging_C);
      else
        throw ModelError("joint " + t.name, "kind", "girdle has no constraint of kind '" + spec.kind + "'");
    } catch (const ModelError& e) {
      throw e.at(src.name(), src.line(raw.joints[static_cast<std::size_t>(raw.order[k])].node));
    }
  }
}

/// Each loop closure as a spherical joint.
void addClosures(const Source& src, const RawModel& raw, const std::vector<std::shared_ptr<const Constraint>>& closures,
                 ModelBuilder& builder) {
  for (std::size_t k = 0; k < raw.closures.size(); ++k) {
    const RawPointConstraint& p = raw.closures[k];
    const auto& c = static_cast<const SphericalJoint&>(*closures[k]);
    try {
      builder.addSphericalJoint(p.name, p.body_1, c.pointOnA(), p.body_2, c.pointOnB());
    } catch (const ModelError& e) {
      throw e.at(src.name(), src.line(p.node));
    }
  }
}

}  // namespace

OsimModel readOsimString(const std::string& xml, const std::string& source_name) {
  const Source src(source_name, xml);
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size());
  const pugi::xml_node m = modelElement(doc, parsed, src, xml, source_name);
  OsimModel out{Model{}, {}, {}, doc.child("OpenSimDocument").attribute("Version").as_int(0), {}};
  RawModel raw = readRawModel(src, m, out.warnings);
  out.joints = jointTree(src, raw);
  const Eigen::VectorXd x0 = out.joints.defaultValues();
  std::vector<osim::JointConstraintSpec> specs;
  for (std::size_t k = 0; k < out.joints.joints.size(); ++k)
    specs.push_back(osim::jointConstraint(src, raw.joints[static_cast<std::size_t>(raw.order[k])], out.joints.joints[k],
                                          out.joints.coordinates, x0));
  checkBodyNames(src, raw);
  src.throwIfUnsupported();
  const std::vector<std::shared_ptr<const Constraint>> closures = closureRows(raw);
  assembleDefaults(src, raw, closures, out);

  ModelBuilder builder(raw.name.empty() ? "osim" : raw.name);
  builder.setGravity(vec3Of(src, m, "gravity", true));
  builder.setStrictInertia(false);  // OpenSim accepts such inertias (the thoracoscapular clavicle has one)
  addBodiesAndLandmarks(src, raw, builder, out);
  addJoints(src, raw, specs, builder, out);
  addClosures(src, raw, closures, builder);
  for (const JointCoordinate& c : out.joints.coordinates)
    if (c.default_value < c.range_min || c.default_value > c.range_max)
      out.warnings.push_back("coordinate " + c.name + ": default value outside its range");
  for (const std::string& w : out.warnings) builder.addWarning(w);
  try {
    out.model = std::move(builder).build();
  } catch (const ModelError& e) {
    throw e.file().empty() ? e.at(source_name, src.line(m)) : e;
  }
  for (TreeJoint& t : out.joints.joints)
    if (t.kind != "free") t.constraint = *out.model.findConstraint(t.name);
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
