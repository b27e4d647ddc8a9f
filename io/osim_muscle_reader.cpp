#include "io/osim_muscle_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <pugixml.hpp>
#include <set>

#include "geometry/moving_points.hpp"
#include "io/osim_xml.hpp"
#include "io/text.hpp"
#include "muscles/millard2012_muscle.hpp"

namespace girdle {

namespace {

/// The muscle reader's view of osim::Source: numbers named by the force that owns them.
class Reader {
 public:
  explicit Reader(const osim::Source& src) : src_(src) {}
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& element, const std::string& field,
                         const std::string& problem) const {
    src_.fail(n, element, field, problem);
  }
  /// `count` numbers, or none when the field is absent and not `required`.
  std::vector<double> numbers(const pugi::xml_node& owner, const std::string& element, const char* field,
                              std::size_t count, bool required) const {
    static const std::vector<double> none;
    return osim::numbersOf(src_, owner, element, field, count, required ? nullptr : &none);
  }
  double number(const pugi::xml_node& owner, const std::string& element, const char* field, double fallback,
                bool required = false) const {
    const std::vector<double> v = numbers(owner, element, field, 1, required);
    return v.empty() ? fallback : v[0];
  }

 private:
  const osim::Source& src_;
};

bool isTrue(const pugi::xml_node& n) { return trim(n.text().get()) == "true"; }

// A boolean property: "true" or "false", the default when absent.
bool flag(const Reader& r, const pugi::xml_node& owner, const std::string& element, const char* field, bool fallback) {
  const pugi::xml_node n = owner.child(field);
  if (!n) return fallback;
  const std::string v = trim(n.text().get());
  if (v != "true" && v != "false") r.fail(n, element, field, "'" + v + "' is not true or false");
  return v == "true";
}

// The number properties of one curve object, by name, over the values `target` holds.
template <class Curve>
void readCurveObject(const Reader& r, const pugi::xml_node& f, const std::string& element, const char* object,
                     Curve& target, std::initializer_list<std::pair<const char*, double Curve::*>> fields) {
  for (const auto& [field, member] : fields)
    target.*member = r.number(f.child(object), element + " " + object, field, target.*member);
}

// The curve objects of a Millard2012EquilibriumMuscle: every property the file writes
// overrides OpenSim's default (muscles/millard2012_curves.hpp).
Millard2012CurveParameters readMillardCurves(const Reader& r, const pugi::xml_node& f, const std::string& element) {
  using A = Millard2012CurveParameters::ActiveForceLength;
  using V = Millard2012CurveParameters::ForceVelocity;
  using P = Millard2012CurveParameters::FiberForceLength;
  Millard2012CurveParameters c;
  readCurveObject<A>(r, f, element, "ActiveForceLengthCurve", c.active_force_length,
                     {{"min_norm_active_fiber_length", &A::min_norm_active_fiber_length},
                      {"transition_norm_fiber_length", &A::transition_norm_fiber_length},
                      {"max_norm_active_fiber_length", &A::max_norm_active_fiber_length},
                      {"shallow_ascending_slope", &A::shallow_ascending_slope},
                      {"minimum_value", &A::minimum_value}});
  readCurveObject<V>(r, f, element, "ForceVelocityCurve", c.force_velocity,
                     {{"concentric_slope_at_vmax", &V::concentric_slope_at_vmax},
                      {"concentric_slope_near_vmax", &V::concentric_slope_near_vmax},
                      {"isometric_slope", &V::isometric_slope},
                      {"eccentric_slope_at_vmax", &V::eccentric_slope_at_vmax},
                      {"eccentric_slope_near_vmax", &V::eccentric_slope_near_vmax},
                      {"max_eccentric_velocity_force_multiplier", &V::max_eccentric_velocity_force_multiplier},
                      {"concentric_curviness", &V::concentric_curviness},
                      {"eccentric_curviness", &V::eccentric_curviness}});
  readCurveObject<P>(
      r, f, element, "FiberForceLengthCurve", c.fiber_force_length,
      {{"strain_at_zero_force", &P::strain_at_zero_force}, {"strain_at_one_norm_force", &P::strain_at_one_norm_force}});
  // The three optional properties stay unset when absent (OpenSim then fits all three).
  const pugi::xml_node passive = f.child("FiberForceLengthCurve");
  for (const auto& [field, member] : {std::pair{"stiffness_at_low_force", &P::stiffness_at_low_force},
                                      std::pair{"stiffness_at_one_norm_force", &P::stiffness_at_one_norm_force},
                                      std::pair{"curviness", &P::curviness}})
    if (passive.child(field))
      c.fiber_force_length.*member = r.number(passive, element + " FiberForceLengthCurve", field, 0.0);
  return c;
}

// The curves and activation bound of a Millard2012EquilibriumMuscle as OpenSim uses them
// (muscles/millard2012_muscle.hpp); OpenSim's changes to the file's values are returned in
// `changes`. An error names the muscle and the line of the element at fault.
Millard2012Curves millardCurvesInUse(const Reader& r, const pugi::xml_node& f, const std::string& element,
                                     MuscleParameters& p, std::vector<std::string>& changes) {
  Millard2012MuscleProperties props;
  props.fiber_damping = r.number(f, element, "fiber_damping", props.fiber_damping);
  props.ignore_tendon_compliance = flag(r, f, element, "ignore_tendon_compliance", false);
  props.minimum_activation = r.number(f, element, "minimum_activation", props.minimum_activation);
  props.min_control = p.min_activation;
  props.curves = readMillardCurves(r, f, element);
  try {
    const Millard2012MuscleInUse in_use = millard2012MuscleInUse(props);
    changes = in_use.changes;
    return Millard2012Curves(in_use.curves);
  } catch (const ModelError& e) {
    const std::string object = e.field().substr(0, e.field().find('.'));
    const pugi::xml_node at = f.child(object.c_str()) ? f.child(object.c_str()) : f;
    r.fail(at, element, e.field(), e.problem());
  }
}

/// A wrap object of a body's WrapObjectSet, as read (or why it cannot be).
struct WrapEntry {
  OsimWrapObject object;
  bool active = true;
  std::string unsupported;  // non-empty: the element type girdle does not import
  pugi::xml_node node;
};

// Every wrap object of the model by name: on bodies (3.x and 4.x) and on the 4.x Ground.
std::map<std::string, WrapEntry> readWrapObjects(const Reader& r, const pugi::xml_node& model, const OsimModel& osim) {
  std::map<std::string, WrapEntry> out;
  auto readSet = [&](const pugi::xml_node& owner, const std::string& body_name) {
    int body = kGround;
    if (body_name != "ground") {
      const auto found = osim.model.findBody(body_name);
      if (!found) return;  // a body the skeleton reader rejected or skipped; it reports it
      body = *found;
    }
    const Vec3 shift = body == kGround ? Vec3::Zero() : osim.mass_center.at(static_cast<std::size_t>(body));
    for (const pugi::xml_node& w : owner.child("WrapObjectSet").child("objects").children()) {
      if (w.type() != pugi::node_element) continue;
      WrapEntry e;
      e.node = w;
      const std::string type = w.name(), name = w.attribute("name").value();
      const std::string element = type + " " + name;
      e.object.name = name;
      e.object.body = body;
      if (type == "WrapCylinder")
        e.object.shape = OsimWrapShape::kCylinder;
      else if (type == "WrapSphere")
        e.object.shape = OsimWrapShape::kSphere;
      else if (type == "WrapEllipsoid")
        e.object.shape = OsimWrapShape::kEllipsoid;
      else {
        e.unsupported = type;
        out[name] = e;
        continue;
      }
      if (w.child("active")) e.active = isTrue(w.child("active"));
      const std::vector<double> rot = r.numbers(w, element, "xyz_body_rotation", 3, false);
      const std::vector<double> tr = r.numbers(w, element, "translation", 3, false);
      if (!rot.empty()) e.object.R_BO = osimBodyFixedXYZ(Vec3(rot[0], rot[1], rot[2]));
      e.object.p_BO_B = (tr.empty() ? Vec3::Zero() : Vec3(tr[0], tr[1], tr[2])) - shift;
      const std::string quadrant = w.child("quadrant") ? trim(w.child("quadrant").text().get()) : "all";
      if (!parseOsimQuadrant(quadrant, e.object.quadrant_axis, e.object.quadrant_sign))
        r.fail(w, element, "quadrant", "'" + quadrant + "' is not all, x, +x, -x, y, +y, -y, z, +z or -z");
      if (e.object.shape == OsimWrapShape::kEllipsoid) {
        const std::vector<double> d = r.numbers(w, element, "dimensions", 3, true);
        e.object.radii = Vec3(d[0], d[1], d[2]);
        if (!(e.object.radii.array() > 0.0).all()) r.fail(w, element, "dimensions", "must be positive");
      } else {
        e.object.radius = r.number(w, element, "radius", 0.0, true);
        if (!(e.object.radius > 0.0)) r.fail(w, element, "radius", "must be positive");
        if (e.object.shape == OsimWrapShape::kCylinder) {
          e.object.length = r.number(w, element, "length", 1.0);  // OpenSim's default length is 1 m
          if (!(e.object.length > 0.0)) r.fail(w, element, "length", "must be positive");
        }
      }
      out[name] = e;
    }
  };
  for (const pugi::xml_node& b : model.child("BodySet").child("objects").children("Body"))
    readSet(b, b.attribute("name").value());
  if (const pugi::xml_node g = model.child("Ground")) readSet(g, "ground");
  return out;
}

/// OpenSim joint types by joint name (4.x JointSet, or the joints inside 3.x bodies).
std::map<std::string, std::string> jointTypes(const pugi::xml_node& model) {
  std::map<std::string, std::string> out;
  auto add = [&](const pugi::xml_node& j) {
    if (j.type() == pugi::node_element) out[j.attribute("name").value()] = j.name();
  };
  for (const pugi::xml_node& j : model.child("JointSet").child("objects").children()) add(j);
  for (const pugi::xml_node& b : model.child("BodySet").child("objects").children("Body"))
    for (const pugi::xml_node& j : b.child("Joint").children()) add(j);
  return out;
}

/// A number that may be written Inf or -Inf (OpenSim's control bounds).
double boundOf(const Reader& r, const pugi::xml_node& owner, const std::string& element, const char* field,
               double fallback) {
  const pugi::xml_node n = owner.child(field);
  if (!n) return fallback;
  const std::string t = trim(n.text().get());
  if (t == "Inf" || t == "inf" || t == "+Inf" || t == "Infinity") return std::numeric_limits<double>::infinity();
  if (t == "-Inf" || t == "-inf" || t == "-Infinity") return -std::numeric_limits<double>::infinity();
  return r.number(owner, element, field, fallback);
}

/// The coordinate an actuator or moving point names, and whether girdle can apply OpenSim's
/// generalised speed of it (the rate, or a ScapulothoracicJoint's ellipsoid angular velocity).
struct NamedCoordinate {
  int coordinate = -1;
  int joint = -1;
  std::string problem;  // non-empty: why girdle does not import it
};
NamedCoordinate namedCoordinate(const OsimModel& osim, const std::map<std::string, std::string>& types,
                                const std::string& name) {
  NamedCoordinate out;
  const auto c = osim.joints.findCoordinate(name);
  if (!c) {
    out.problem = "names coordinate '" + name + "', which the model does not have";
    return out;
  }
  out.coordinate = *c;
  out.joint = osim.joints.coordinates[static_cast<std::size_t>(*c)].joint;
  const std::string& joint = osim.joints.joints[static_cast<std::size_t>(out.joint)].name;
  const auto t = types.find(joint);
  const std::string type = t == types.end() ? "" : t->second;
  static const std::set<std::string> rate_speeds = {"CustomJoint",    "PinJoint",    "SliderJoint",
                                                    "UniversalJoint", "GimbalJoint", "ScapulothoracicJoint"};
  if (!rate_speeds.count(type))
    out.problem = "its coordinate " + name + " belongs to " + (type.empty() ? "joint" : type) + " " + joint +
                  ", whose OpenSim speeds girdle does not map (CustomJoint, PinJoint, SliderJoint, UniversalJoint, "
                  "GimbalJoint and ScapulothoracicJoint coordinates only)";
  return out;
}

/// An OpenSim function of one coordinate (Constant, LinearFunction, SimmSpline,
/// MultiplierFunction of these); std::nullopt after noting it as unsupported.
std::optional<CoordinateFunction> coordinateFunction(const Reader& r, const osim::Source& src, const pugi::xml_node& f,
                                                     const std::string& element, const std::string& field) {
  const std::string type = f.name();
  if (type == "Constant") return CoordinateFunction::constant(r.number(f, element, "value", 0.0));
  if (type == "LinearFunction") {
    const std::vector<double> c = r.numbers(f, element, "coefficients", 2, true);
    return CoordinateFunction::linear(c[0], c[1]);
  }
  if (type == "SimmSpline") {
    std::vector<double> x, y;
    for (const char* which : {"x", "y"}) {
      NumberList list = readNumberList(f.child(which).text().get());
      if (list.bad_word)
        r.fail(f, element, field + " SimmSpline " + which, "'" + *list.bad_word + "' is not a finite number");
      (which[0] == 'x' ? x : y) = std::move(list.values);
    }
    try {
      return CoordinateFunction::spline(SimmSpline(std::move(x), std::move(y)));
    } catch (const std::invalid_argument& e) {
      r.fail(f, element, field + " SimmSpline", e.what());
    }
  }
  if (type == "MultiplierFunction") {
    const pugi::xml_node inner =
        f.child("function").find_child([](const pugi::xml_node& n) { return n.type() == pugi::node_element; });
    if (!inner) r.fail(f, element, field + " MultiplierFunction", "holds no function");
    const std::optional<CoordinateFunction> g = coordinateFunction(r, src, inner, element, field);
    if (!g) return std::nullopt;
    return g->scaled(r.number(f, element, "scale", 1.0));
  }
  src.unsupported(f, element, field,
                  "is a " + type + "; girdle reads Constant, LinearFunction, SimmSpline and MultiplierFunction here");
  return std::nullopt;
}

/// A MovingPathPoint (3.x MovingMusclePoint) of a path; false after noting it as unsupported.
bool readMovingPoint(const Reader& r, const osim::Source& src, const pugi::xml_node& pt, const std::string& element,
                     const OsimModel& osim, const std::map<std::string, std::string>& types, int body,
                     PathDefinition& def) {
  const std::string name = std::string(pt.name()) + " " + pt.attribute("name").value();
  MovingPoint mp;
  mp.element = static_cast<int>(def.elements.size());
  mp.shift = body == kGround ? Vec3::Zero() : Vec3(-osim.mass_center.at(static_cast<std::size_t>(body)));
  std::string coordinate;
  bool ok = true;
  const char* axes[3][4] = {{"x_location", "XAttachment", "socket_x_coordinate", "x_coordinate"},
                            {"y_location", "YAttachment", "socket_y_coordinate", "y_coordinate"},
                            {"z_location", "ZAttachment", "socket_z_coordinate", "z_coordinate"}};
  for (int a = 0; a < 3; ++a) {
    pugi::xml_node loc = pt.child(axes[a][0]);
    if (!loc) loc = pt.child(axes[a][1]);
    const pugi::xml_node fn = loc.find_child([](const pugi::xml_node& n) { return n.type() == pugi::node_element; });
    if (!fn) r.fail(pt, element, name + " " + axes[a][0], "is missing or holds no function");
    const std::optional<CoordinateFunction> f = coordinateFunction(r, src, fn, element, name + " " + axes[a][0]);
    if (!f)
      ok = false;
    else
      mp.location[static_cast<std::size_t>(a)] = *f;
    std::string c = trim(pt.child(axes[a][2]).text().get());
    if (c.empty()) c = trim(pt.child(axes[a][3]).text().get());
    c = osim::lastComponent(c);
    mp.follows[static_cast<std::size_t>(a)] = !c.empty();
    if (c.empty()) continue;
    if (!coordinate.empty() && c != coordinate) {
      src.unsupported(pt, element, name,
                      "follows two coordinates (" + coordinate + ", " + c +
                          "); OpenSim 4 requires one coordinate for all three axes");
      return false;
    }
    coordinate = c;
  }
  if (!ok) return false;
  Vec3 at_reference = mp.shift;
  for (int a = 0; a < 3; ++a) at_reference[a] += mp.location[static_cast<std::size_t>(a)].value(0.0);
  if (!coordinate.empty()) {
    const NamedCoordinate nc = namedCoordinate(osim, types, coordinate);
    if (nc.coordinate < 0) r.fail(pt, element, name, nc.problem);
    if (!nc.problem.empty()) {
      src.unsupported(pt, element, name, nc.problem);
      return false;
    }
    const JointCoordinate& jc = osim.joints.coordinates[static_cast<std::size_t>(nc.coordinate)];
    mp.coordinate = nc.coordinate;
    mp.range_min = jc.range_min;
    mp.range_max = jc.range_max;
    const auto known = std::find_if(
        def.coordinate_sources.begin(), def.coordinate_sources.end(), [&](const JointCoordinateInverse& s) {
          return s.joint.name == osim.joints.joints[static_cast<std::size_t>(nc.joint)].name;
        });
    mp.source = static_cast<int>(known - def.coordinate_sources.begin());
    if (known == def.coordinate_sources.end())
      def.coordinate_sources.push_back(jointCoordinateInverse(osim.joints, nc.joint));
    at_reference = movingPointLocation(mp, jc.default_value);
  }
  def.elements.push_back(FixedPoint{body, at_reference});
  def.element_labels.push_back(name);
  def.moving_points.push_back(std::move(mp));
  return true;
}

/// A CoordinateActuator; std::nullopt after noting it as unsupported.
std::optional<CoordinateActuator> readCoordinateActuator(const Reader& r, const osim::Source& src,
                                                         const pugi::xml_node& f, const std::string& element,
                                                         const OsimModel& osim,
                                                         const std::map<std::string, std::string>& types) {
  CoordinateActuator a;
  a.name = f.attribute("name").value();
  a.coordinate_name = trim(f.child("coordinate").text().get());
  if (a.coordinate_name.empty()) r.fail(f, element, "coordinate", "is missing");
  const NamedCoordinate nc = namedCoordinate(osim, types, a.coordinate_name);
  if (nc.coordinate < 0) r.fail(f.child("coordinate"), element, "coordinate", nc.problem);
  if (!nc.problem.empty()) {
    src.unsupported(f, element, "coordinate", nc.problem);
    return std::nullopt;
  }
  a.coordinate = nc.coordinate;
  a.joint = jointCoordinateInverse(osim.joints, nc.joint);
  a.optimal_force = r.number(f, element, "optimal_force", 1.0);  // OpenSim's default
  if (!(a.optimal_force > 0.0)) r.fail(f.child("optimal_force"), element, "optimal_force", "must be positive");
  a.min_control = boundOf(r, f, element, "min_control", a.min_control);
  a.max_control = boundOf(r, f, element, "max_control", a.max_control);
  if (!(a.min_control <= a.max_control)) r.fail(f, element, "min_control", "exceeds max_control");
  return a;
}

/// A Thelen or Millard muscle's parameters and curves; the changes OpenSim makes to a Millard
/// muscle's curves are listed per change in `millard_changes`.
MuscleParameters readMuscleParameters(const Reader& r, const pugi::xml_node& f, const std::string& element,
                                      const std::string& name, bool millard,
                                      std::map<std::string, std::vector<std::string>>& millard_changes) {
  MuscleParameters p;
  p.name = name;
  p.max_isometric_force = r.number(f, element, "max_isometric_force", 0.0, true);
  p.optimal_fibre_length = r.number(f, element, "optimal_fiber_length", 0.0, true);
  p.tendon_slack_length = r.number(f, element, "tendon_slack_length", 0.0, true);
  p.pennation_at_optimal = r.number(f, element, "pennation_angle_at_optimal", 0.0);
  p.max_contraction_velocity = r.number(f, element, "max_contraction_velocity", 10.0);
  p.activation_time_constant = r.number(f, element, "activation_time_constant", p.activation_time_constant);
  p.deactivation_time_constant = r.number(f, element, "deactivation_time_constant", p.deactivation_time_constant);
  // Millard's constructor sets min_control from its default minimum_activation (0.01).
  p.min_activation = r.number(f, element, "min_control", millard ? kMillardDefaultMinControl : 0.0);
  p.max_activation = r.number(f, element, "max_control", 1.0);
  if (millard) {
    std::vector<std::string> changes;
    p.curves = MuscleCurves::millard2012(millardCurvesInUse(r, f, element, p, changes));
    for (const std::string& c : changes) millard_changes[c].push_back(name);
  } else {
    Thelen2003Curves c = Thelen2003Curves::openSim4();
    c.active_shape = r.number(f, element, "KshapeActive", c.active_shape);
    c.passive_shape = r.number(f, element, "KshapePassive", c.passive_shape);
    c.passive_strain_at_one = r.number(f, element, "FmaxMuscleStrain", c.passive_strain_at_one);
    c.af = r.number(f, element, "Af", c.af);
    c.flen = r.number(f, element, "Flen", c.flen);
    p.curves = MuscleCurves::thelen2003(c);
  }
  const PcsaAndVolume pv = pcsaAndVolumeFromSpecificTension(p.max_isometric_force, p.optimal_fibre_length);
  p.pcsa = pv.pcsa;
  p.volume = pv.volume;
  return p;
}

/// The path points of a muscle into `def`; false if one is of a kind girdle does not import
/// (listed in `src`).
bool readPathPoints(const Reader& r, const osim::Source& src, const pugi::xml_node& path, const std::string& element,
                    const OsimModel& osim, const std::map<std::string, std::string>& joint_types, PathDefinition& def) {
  bool path_ok = true;
  for (const pugi::xml_node& pt : path.child("PathPointSet").child("objects").children()) {
    if (pt.type() != pugi::node_element) continue;
    const std::string pt_type = pt.name();
    const bool moving = pt_type == "MovingPathPoint" || pt_type == "MovingMusclePoint";
    if (pt_type != "PathPoint" && pt_type != "MusclePoint" && !moving) {
      src.unsupported(pt, element, pt_type + " " + pt.attribute("name").value(),
                      "girdle imports PathPoints and MovingPathPoints (a conditional point, which leaves the path "
                      "over a coordinate range, is not read): replace it by a PathPoint");
      path_ok = false;
      continue;
    }
    std::string body = trim(pt.child("body").text().get());
    if (body.empty()) body = trim(pt.child("socket_parent_frame").text().get());  // 4.x
    body = body.substr(body.find_last_of('/') == std::string::npos ? 0 : body.find_last_of('/') + 1);
    int b = kGround;
    if (body != "ground") {
      const auto found = osim.model.findBody(body);
      if (!found)
        r.fail(pt, element, "PathPoint " + std::string(pt.attribute("name").value()),
               "names '" + body + "', which is not a body");
      b = *found;
    }
    if (moving) {
      path_ok = readMovingPoint(r, src, pt, element, osim, joint_types, b, def) && path_ok;
      continue;
    }
    const std::vector<double> loc = r.numbers(pt, element, "location", 3, true);
    const Vec3 shift = b == kGround ? Vec3::Zero() : osim.mass_center.at(static_cast<std::size_t>(b));
    def.elements.push_back(FixedPoint{b, Vec3(loc[0], loc[1], loc[2]) - shift});
    def.element_labels.push_back("PathPoint " + std::string(pt.attribute("name").value()));
  }
  return path_ok;
}

/// The wrap objects a muscle path uses, into `def` (its points read); ellipsoids placed by the
/// midpoint rule are noted once per wrap object in `approximated`.
void readPathWraps(const Reader& r, const pugi::xml_node& path, const std::string& element,
                   const std::map<std::string, WrapEntry>& wraps, const OsimMuscleOptions& options,
                   std::set<std::string>& approximated, std::vector<std::string>& warnings, PathDefinition& def) {
  const int n_points = static_cast<int>(def.elements.size());
  for (const pugi::xml_node& w : path.child("PathWrapSet").child("objects").children()) {
    if (w.type() != pugi::node_element) continue;
    const std::string wrap = trim(w.child("wrap_object").text().get());
    if (options.drop_wrap_objects) {
      warnings.push_back(element + ": wrap object " + wrap + " dropped");
      continue;
    }
    const auto found = wraps.find(wrap);
    if (found == wraps.end())
      r.fail(w, element, "PathWrap",
             "names wrap object '" + wrap + "', which no body's WrapObjectSet holds: fix the name");
    const WrapEntry& e = found->second;
    if (!e.unsupported.empty())
      r.fail(e.node, e.unsupported + " " + wrap, "type",
             "is not supported (used by " + element +
                 "); girdle imports WrapCylinder, WrapSphere and WrapEllipsoid: "
                 "replace it by one of those, or read with drop_wrap_objects to inspect the path without it");
    if (!e.active) {
      warnings.push_back(element + ": wrap object " + wrap + " is not active and was not applied");
      continue;
    }
    const std::string method = w.child("method") ? trim(w.child("method").text().get()) : "hybrid";
    if (method != "hybrid" && method != "midpoint" && method != "axial")
      r.fail(w, element, "PathWrap " + wrap + " method", "'" + method + "' is not hybrid, midpoint or axial");
    if (e.object.shape == OsimWrapShape::kEllipsoid && method != "midpoint" && approximated.insert(wrap).second)
      warnings.push_back(element + ": WrapEllipsoid " + wrap + " uses the '" + method +
                         "' method; girdle places the wrapping plane by the midpoint rule (docs/osim-import.md)");
    OsimPathWrap pw;
    pw.object = e.object;
    const std::vector<double> range = r.numbers(w, element, "range", 2, false);
    if (!range.empty()) {
      // 1-based path points; below 1 means the first (last) point.
      auto index = [&](double v) { return v < 1.0 ? -1 : static_cast<int>(std::lround(v)) - 1; };
      pw.range_first = index(range[0]);
      pw.range_last = index(range[1]);
      const int first = pw.range_first < 0 ? 0 : pw.range_first,
                last = pw.range_last < 0 ? n_points - 1 : pw.range_last;
      if (first >= n_points || last >= n_points || first >= last)
        r.fail(w, element, "PathWrap " + wrap + " range",
               "must name two points of the path's " + std::to_string(n_points) + ", the first before the last");
    }
    def.opensim_wraps.push_back(pw);
  }
}

}  // namespace

OsimForceSet readOsimForceSet(const std::string& xml, const std::string& source_name, const OsimModel& osim,
                              const OsimMuscleOptions& options, std::vector<std::string>& warnings) {
  const osim::Source src(source_name, xml);
  const Reader r(src);
  pugi::xml_document doc;
  if (!doc.load_buffer(xml.data(), xml.size()))
    throw ModelError("OpenSimDocument", "XML", "cannot be parsed", source_name, 0);
  const pugi::xml_node model = doc.child("OpenSimDocument").child("Model");
  const pugi::xml_node forces = model.child("ForceSet").child("objects");
  const std::map<std::string, WrapEntry> wraps = readWrapObjects(r, model, osim);
  const std::map<std::string, std::string> joint_types = jointTypes(model);
  std::set<std::string> approximated;
  std::map<std::string, std::vector<std::string>> millard_changes;  // OpenSim's change -> muscles
  OsimForceSet force_set;
  std::vector<MuscleSegment>& out = force_set.muscles;
  for (const pugi::xml_node& f : forces.children()) {
    if (f.type() != pugi::node_element) continue;
    const std::string type = f.name(), name = f.attribute("name").value();
    const std::string element = type + " " + name;
    if ((f.child("isDisabled") && isTrue(f.child("isDisabled"))) ||
        (f.child("appliesForce") && trim(f.child("appliesForce").text().get()) == "false")) {
      warnings.push_back(element + " is disabled and was not imported");
      continue;
    }
    if (type == "CoordinateActuator") {
      if (std::optional<CoordinateActuator> a = readCoordinateActuator(r, src, f, element, osim, joint_types))
        force_set.actuators.push_back(std::move(*a));
      continue;
    }
    const bool millard = type == "Millard2012EquilibriumMuscle";
    if (type != "Thelen2003Muscle" && !millard) {
      src.unsupported(f, element, "type",
                      "is not supported; girdle imports Thelen2003Muscle, Millard2012EquilibriumMuscle and "
                      "CoordinateActuator forces: remove or convert it");
      continue;
    }
    MuscleParameters p = readMuscleParameters(r, f, element, name, millard, millard_changes);
    const pugi::xml_node path = f.child("GeometryPath");
    if (!path) r.fail(f, element, "GeometryPath", "is missing");
    PathDefinition def;
    def.name = name;
    if (!readPathPoints(r, src, path, element, osim, joint_types, def))
      continue;  // an unsupported point, listed: the rest of the file is still read
    readPathWraps(r, path, element, wraps, options, approximated, warnings, def);
    out.push_back({name, name, std::move(def), std::move(p)});
  }
  src.throwIfUnsupported();
  for (const auto& [change, muscles] : millard_changes) {
    std::string list;
    for (const std::string& m : muscles) list += (list.empty() ? "" : ", ") + m;
    warnings.push_back("Millard2012EquilibriumMuscle (" + list + "): " + change +
                       ", as OpenSim changes it for the muscle's model (damped or classic; docs/osim-import.md)");
  }
  return force_set;
}

std::vector<MuscleSegment> readOsimMuscles(const std::string& xml, const std::string& source_name,
                                           const OsimModel& osim, const OsimMuscleOptions& options,
                                           std::vector<std::string>& warnings) {
  OsimForceSet f = readOsimForceSet(xml, source_name, osim, options, warnings);
  if (!f.actuators.empty())
    warnings.push_back(std::to_string(f.actuators.size()) +
                       " CoordinateActuator(s) read but not returned with the muscles (readOsimForceSet returns them)");
  return std::move(f.muscles);
}

OsimForceSet readOsimForceSetFile(const std::string& path, const OsimModel& osim, const OsimMuscleOptions& options,
                                  std::vector<std::string>& warnings) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError("file", "path", "cannot open " + path, path, 0);
  std::ostringstream s;
  s << in.rdbuf();
  return readOsimForceSet(s.str(), path, osim, options, warnings);
}

std::vector<MuscleSegment> readOsimMusclesFile(const std::string& path, const OsimModel& osim,
                                               const OsimMuscleOptions& options, std::vector<std::string>& warnings) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError("file", "path", "cannot open " + path, path, 0);
  std::ostringstream s;
  s << in.rdbuf();
  return readOsimMuscles(s.str(), path, osim, options, warnings);
}

}  // namespace girdle
