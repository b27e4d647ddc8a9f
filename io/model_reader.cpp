#include "io/model_reader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "geometry/overloaded.hpp"
#include "geometry/path_definition.hpp"
#include "io/obstacle_schema.hpp"
#include "io/text.hpp"
#include "io/text_file.hpp"
#include "muscles/muscle_curves.hpp"

namespace girdle {

namespace {

constexpr int kFormatVersion = 1;
// The criterion of ModelBuilder::addBody (max |RᵀR − I| <= 1e-5, det > 0), checked here
// axis by axis so that the error can point at the line of the faulty axis.
constexpr double kAxesTolerance = 1e-5;

const std::vector<std::string_view> kTopKeys = {"format_version", "name",   "gravity",  "joint_tolerance_m",
                                                "bodies",         "joints", "contacts", "muscles"};
const std::vector<std::string_view> kBodyKeys = {"name", "mass_kg", "inertia", "position_m", "axes", "landmarks"};
const std::vector<std::string_view> kInertiaKeys = {"principal", "matrix"};
const std::vector<std::string_view> kAxesKeys = {"x", "y", "z"};
const std::vector<std::string_view> kJointCommonKeys = {"name", "type", "parent", "child"};
// A joint's `type`: its name, and the keys it adds to the common ones. Every JointType has a
// row and a case in Reader::readJoint's switch (-Werror=switch: CMakeLists.txt).
enum class JointType { kSpherical, kRevolute, kWeld, kLigament };
struct JointTypeRow {
  JointType type;
  std::string_view name;
  std::vector<std::string_view> keys;
};
const std::vector<JointTypeRow> kJointTypes = {
    {JointType::kSpherical, "spherical", {"parent_point", "child_point"}},
    {JointType::kRevolute,
     "revolute",
     {"parent_point", "child_point", "parent_axis", "child_axis", "parent_axis_point", "child_axis_point"}},
    {JointType::kWeld, "weld", {}},
    {JointType::kLigament, "ligament", {"parent_point", "child_point", "length"}}};
const std::vector<std::string_view> kContactKeys = {"name",      "type",       "ellipsoid_body",
                                                    "ellipsoid", "point_body", "point"};
const std::vector<std::string_view> kEllipsoidKeys = {"centre_m", "semi_axes_m", "axes"};
const std::vector<std::string_view> kMuscleKeys = {"name",
                                                   "muscle",
                                                   "curves",
                                                   "max_isometric_force_N",
                                                   "optimal_fibre_length_m",
                                                   "tendon_slack_length_m",
                                                   "pennation_deg",
                                                   "max_contraction_velocity_L0_per_s",
                                                   "pcsa_m2",
                                                   "volume_m3",
                                                   "activation_time_constant_s",
                                                   "deactivation_time_constant_s",
                                                   "min_activation",
                                                   "max_activation",
                                                   "path"};
std::string fmt(double x) { return formatNumber(x, significantDigits(6)); }

std::string join(const std::vector<std::string_view>& words) {
  std::string s;
  for (const auto& w : words) {
    if (!s.empty()) s += ", ";
    s += w;
  }
  return s;
}

std::string join(const std::vector<std::string>& words) {
  return join(std::vector<std::string_view>(words.begin(), words.end()));
}

/// Edit distance, for "did you mean" hints.
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// " (did you mean 'x'?)" when one candidate is close to `word`, else "".
std::string suggestion(std::string_view word, const std::vector<std::string_view>& candidates) {
  std::string_view best;
  std::size_t best_distance = 3;  // suggest only within two edits
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best.empty() ? std::string() : "; did you mean '" + std::string(best) + "'?";
}

std::string kindOf(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Scalar: {
      const std::string& s = node.Scalar();
      return "'" + (s.size() <= 60 ? s : s.substr(0, 57) + "...") + "'";
    }
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "nothing";
  }
}

int lineOf(const YAML::Node& node, int fallback) {
  if (!node.IsDefined()) return fallback;
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? fallback : mark.line + 1;
}

bool isIdentifier(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

/// A value of the file and the line to blame for it: the line of its key for a map entry,
/// its own line for a list entry.
struct Item {
  YAML::Node node;
  int line = 0;
};

/// One element being read ("body Scapula"): the name used in its error messages.
struct Element {
  std::string name;
};

/// How a ModelBuilder field maps onto the file: the key to name and the line to blame.
struct FieldLocation {
  std::string_view builder_field;
  std::string file_field;
  int line;
};

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  Model read(const YAML::Node& root);
  /// The `muscles:` list of the root read by read(), against the built skeleton.
  std::vector<MuscleSegment> readMuscles(const Model& model) const;
  /// The musculoskeletal model; a ModelError of its constructor gets the segment's line.
  MusculoskeletalModel assemble(Model model, std::vector<MuscleSegment> segments) const;

  [[noreturn]] void fail(const Element& e, const std::string& field, int line, const std::string& problem) const {
    throw ModelError(e.name, field, problem).at(source_, line);
  }

 private:
  class MapView;

  // Scalars and vectors.
  double number(const Element& e, const std::string& field, const Item& item) const;
  double numberAt(const Element& e, const std::string& field, const YAML::Node& node, int line,
                  const std::string& what) const;
  Vec3 vec3(const Element& e, const std::string& field, const Item& item) const;
  std::string text(const Element& e, const std::string& field, const Item& item) const;
  std::string identifier(const Element& e, const std::string& field, const Item& item) const;

  // Model pieces.
  void readBody(ModelBuilder& builder, const Item& item, int index);
  /// The inertia matrix and the key it was given by ("inertia.principal" or "inertia.matrix").
  std::pair<Mat3, std::string> readInertia(const Element& e, const Item& item) const;
  Mat3 readAxes(const Element& e, const std::string& field, const Item& item) const;
  void readJoint(ModelBuilder& builder, const Item& item, int index);
  void readContact(ModelBuilder& builder, const Item& item, int index);
  std::string bodyReference(const Element& e, const std::string& field, const Item& item, bool allow_ground);
  Vec3 point(const ModelBuilder& builder, const Element& e, const std::string& field, const Item& item,
             const std::string& body) const;
  void claimConstraintName(const Element& e, const std::string& name, int line);
  std::vector<Item> listEntries(const Element& e, const std::string& field, const Item& item) const;

  // Muscles.
  MuscleSegment readSegment(const Model& model, const Item& item, int index,
                            std::map<std::string, int>& segment_lines) const;
  PathElement readPathElement(const Model& model, const Element& e, const Item& item, std::size_t index,
                              std::size_t count, std::string& label) const;
  FixedPoint readFixedPoint(const Model& model, const Element& e, const MapView& m) const;
  int pathBody(const Model& model, const Element& e, const std::string& field, const Item& item) const;
  CylinderObstacle readCylinder(const Model& model, const Element& e, const std::string& prefix, const Item& item,
                                const std::vector<std::string_view>& keys) const;
  double diameter(const Element& e, const std::string& field, const Item& item, bool signed_allowed) const;

  /// Runs a ModelBuilder call; a ModelError it throws gets the file's key name and line.
  template <class F>
  void located(F&& call, std::initializer_list<FieldLocation> where, int default_line) const {
    try {
      call();
    } catch (const ModelError& error) {
      for (const auto& w : where)
        if (error.field() == w.builder_field)
          throw ModelError(error.element(), w.file_field, error.problem()).at(source_, w.line);
      throw error.at(source_, default_line);
    }
  }

  std::string source_;
  std::map<std::string, int> body_lines_;                      // body name -> line of its entry
  std::vector<std::string> body_order_;                        // as declared
  std::map<std::string, std::vector<std::string>> landmarks_;  // body -> its landmark names
  std::map<std::string, std::string> constraint_names_;        // name -> "joint at line N"
  std::set<std::string> connected_;                            // bodies used by a joint or contact
  std::optional<Item> muscles_item_;                           // the `muscles:` list, if any
  mutable std::map<std::string, int> segment_lines_;           // segment name -> line of its entry
};

/// A YAML map checked for duplicate and unknown keys, with its entries in file order.
class Reader::MapView {
 public:
  MapView(const Reader& reader, const Element& e, const std::string& field, const Item& item)
      : reader_(reader), line_(item.line), prefix_(field.empty() ? std::string() : field + ".") {
    if (!item.node.IsMap()) reader.fail(e, field, item.line, "expected a map of keys, got " + kindOf(item.node));
    for (auto it = item.node.begin(); it != item.node.end(); ++it) {
      const int key_line = lineOf(it->first, item.line);
      if (!it->first.IsScalar() || it->first.Scalar().empty())
        reader.fail(e, field, key_line, "keys must be plain names, got " + kindOf(it->first));
      entries_.push_back({it->first.Scalar(), Entry{it->second, key_line}});
    }
  }

  /// Rejects a key given twice and, unless `allowed` is empty, every key not in `allowed`
  /// (naming the closest allowed key). Call it once the element's name is known.
  void checkKeys(const Element& e, const std::vector<std::string_view>& allowed) const {
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      const auto& [key, entry] = entries_[i];
      for (std::size_t j = 0; j < i; ++j)
        if (entries_[j].first == key)
          reader_.fail(
              e, prefix_ + key, entry.key_line,
              "key '" + key + "' appears twice (first at line " + std::to_string(entries_[j].second.key_line) + ")");
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        reader_.fail(e, prefix_ + key, entry.key_line,
                     "unknown key '" + key + "'" + suggestion(key, allowed) + " (allowed here: " + join(allowed) + ")");
    }
  }

  std::optional<Item> find(std::string_view key) const {
    for (const auto& [k, entry] : entries_)
      if (k == key) return Item{entry.value, entry.key_line};
    return std::nullopt;
  }

  Item require(const Element& e, std::string_view key) const {
    if (auto item = find(key)) return *item;
    reader_.fail(e, field(key), line_, "missing required key '" + std::string(key) + "'");
  }

  std::string field(std::string_view key) const { return prefix_ + std::string(key); }
  int line() const { return line_; }
  const auto& entries() const { return entries_; }

 private:
  struct Entry {
    YAML::Node value;
    int key_line;
  };
  const Reader& reader_;
  int line_;
  std::string prefix_;
  std::vector<std::pair<std::string, Entry>> entries_;
};

// ---- scalars and vectors ------------------------------------------------------------------

constexpr double kLargestModelValue = 1e9;
constexpr std::size_t kLongestText = 1000;

double Reader::numberAt(const Element& e, const std::string& field, const YAML::Node& node, int line,
                        const std::string& what) const {
  const std::string prefix = what.empty() ? std::string() : what + ": ";
  if (node.IsNull()) fail(e, field, line, prefix + "has no value; expected a number");
  if (!node.IsScalar()) fail(e, field, line, prefix + "expected a number, got " + kindOf(node));
  const std::string& s = node.Scalar();
  const std::string& tag = node.Tag();
  if (tag == "!") fail(e, field, line, prefix + "expected a number, got the quoted string \"" + s + "\"");
  // "" is a scalar set in code (a variant's edited document), never one parsed from a file.
  if (tag != "?" && !tag.empty() && tag != "tag:yaml.org,2002:float" && tag != "tag:yaml.org,2002:int")
    fail(e, field, line, prefix + "expected a number, got a value tagged '" + tag + "'");
  // YAML's spellings of infinity and not-a-number.
  const std::string folded = lower(s);
  if (folded == ".nan" || folded == ".inf" || folded == "+.inf" || folded == "-.inf")
    fail(e, field, line, prefix + "must be a finite number, got " + clipForMessage(s));
  std::string_view digits = s;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || (ec != std::errc() && ec != std::errc::result_out_of_range) ||
      end != digits.data() + digits.size())
    fail(e, field, line, prefix + "expected a number, got '" + clipForMessage(s) + "'");
  if (ec == std::errc::result_out_of_range || !std::isfinite(value))
    fail(e, field, line, prefix + "must be a finite number, got " + clipForMessage(s));
  // No quantity of a musculoskeletal model in SI units comes near 1e9 (a typo or a damaged
  // file does, and would pass as a model that assembles and solves).
  if (std::abs(value) > kLargestModelValue)
    fail(e, field, line,
         prefix + "implausibly large: " + clipForMessage(s) + " (no model value in SI units exceeds 1e9)");
  return value;
}

double Reader::number(const Element& e, const std::string& field, const Item& item) const {
  return numberAt(e, field, item.node, item.line, "");
}

Vec3 Reader::vec3(const Element& e, const std::string& field, const Item& item) const {
  if (!item.node.IsSequence())
    fail(e, field, item.line, "expected a list of 3 numbers [x, y, z], got " + kindOf(item.node));
  if (item.node.size() != 3)
    fail(e, field, item.line, "expected a list of 3 numbers [x, y, z], got " + std::to_string(item.node.size()));
  Vec3 v;
  static constexpr std::array<const char*, 3> kNames = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    const YAML::Node component = item.node[i];
    v[static_cast<int>(i)] =
        numberAt(e, field, component, lineOf(component, item.line), std::string("component ") + kNames[i]);
  }
  return v;
}

std::string Reader::text(const Element& e, const std::string& field, const Item& item) const {
  if (item.node.IsNull()) fail(e, field, item.line, "has no value");
  if (!item.node.IsScalar()) fail(e, field, item.line, "expected a name, got " + kindOf(item.node));
  // Names and texts end up in every message, table header and file name.
  if (item.node.Scalar().size() > kLongestText)
    fail(e, field, item.line,
         "a text of " + std::to_string(item.node.Scalar().size()) + " characters (at most " +
             std::to_string(kLongestText) + ")");
  return item.node.Scalar();
}

std::string Reader::identifier(const Element& e, const std::string& field, const Item& item) const {
  const std::string s = text(e, field, item);
  if (!isIdentifier(s))
    fail(e, field, item.line,
         "'" + s + "' is not a valid name (a letter followed by letters, digits or '_'; no spaces)");
  return s;
}

std::vector<Item> Reader::listEntries(const Element& e, const std::string& field, const Item& item) const {
  if (!item.node.IsSequence())
    fail(e, field, item.line, "expected a list (entries starting with '- '), got " + kindOf(item.node));
  std::vector<Item> entries;
  for (std::size_t i = 0; i < item.node.size(); ++i) {
    const YAML::Node entry = item.node[i];
    entries.push_back({entry, lineOf(entry, item.line)});
  }
  return entries;
}

// ---- the model ------------------------------------------------------------------------------

Model Reader::read(const YAML::Node& root) {
  Element e{"model"};
  const Item root_item{root, lineOf(root, 1)};
  if (!root.IsMap())
    fail(e, "", root_item.line, "the file must be a map with the keys name, bodies, joints, …; got " + kindOf(root));
  const MapView top(*this, e, "", root_item);
  std::string name;
  const auto name_item = top.find("name");
  if (name_item) {
    name = text(e, "name", *name_item);
    if (name.empty() || std::any_of(name.begin(), name.end(), [](unsigned char c) { return std::iscntrl(c); }))
      fail(e, "name", name_item->line, "must be a non-empty single-line text");
    e.name = "model " + name;
  }
  top.checkKeys(e, kTopKeys);
  top.require(e, "name");
  if (const auto version = top.find("format_version")) {
    const double v = number(e, "format_version", *version);
    if (v != kFormatVersion)
      fail(e, "format_version", version->line,
           "this reader understands format_version " + std::to_string(kFormatVersion) + ", got " + fmt(v));
  }

  ModelBuilder builder(name);
  if (const auto gravity = top.find("gravity")) {
    const Vec3 g = vec3(e, "gravity", *gravity);
    located([&] { builder.setGravity(g); }, {{"gravity", "gravity", gravity->line}}, gravity->line);
  }
  if (const auto tolerance = top.find("joint_tolerance_m")) {
    const double t = number(e, "joint_tolerance_m", *tolerance);
    if (!(t > 0.0)) fail(e, "joint_tolerance_m", tolerance->line, "must be > 0, got " + fmt(t));
    builder.setJointTolerance(t);
  }

  const Item bodies = top.require(e, "bodies");
  const std::vector<Item> body_entries = listEntries(e, "bodies", bodies);
  if (body_entries.empty()) fail(e, "bodies", bodies.line, "a model needs at least one body");
  for (std::size_t i = 0; i < body_entries.size(); ++i) readBody(builder, body_entries[i], static_cast<int>(i));

  const Item joints = top.require(e, "joints");
  const std::vector<Item> joint_entries = listEntries(e, "joints", joints);
  for (std::size_t i = 0; i < joint_entries.size(); ++i) readJoint(builder, joint_entries[i], static_cast<int>(i));

  muscles_item_ = top.find("muscles");
  if (const auto contacts = top.find("contacts")) {
    const std::vector<Item> contact_entries = listEntries(e, "contacts", *contacts);
    for (std::size_t i = 0; i < contact_entries.size(); ++i)
      readContact(builder, contact_entries[i], static_cast<int>(i));
  }

  for (const auto& body : body_order_)
    if (!connected_.count(body))
      builder.addWarning("body " + body + " (" + source_ + " line " + std::to_string(body_lines_[body]) +
                         ") is in no joint or contact: it moves freely");

  std::optional<Model> model;
  located([&] { model.emplace(std::move(builder).build()); }, {}, root_item.line);
  return std::move(*model);
}

void Reader::readBody(ModelBuilder& builder, const Item& item, int index) {
  Element e{"body #" + std::to_string(index + 1)};
  const MapView m(*this, e, "", item);
  std::string name;
  if (const auto name_item = m.find("name")) {
    name = identifier(e, "name", *name_item);
    e.name = "body " + name;
    if (name == "ground") fail(e, "name", name_item->line, "'ground' is reserved for the global frame");
    if (const auto previous = body_lines_.find(name); previous != body_lines_.end())
      fail(e, "name", name_item->line,
           "duplicate body name (already used by the body at line " + std::to_string(previous->second) + ")");
  }
  m.checkKeys(e, kBodyKeys);
  const Item name_item = m.require(e, "name");

  const Item mass_item = m.require(e, "mass_kg");
  const double mass = number(e, "mass_kg", mass_item);
  if (mass < 0.0) fail(e, "mass_kg", mass_item.line, "must be >= 0, got " + fmt(mass));
  const Item inertia_item = m.require(e, "inertia");
  // Not a structured binding: lambdas below capture these (clang before 16 cannot capture one).
  const std::pair<Mat3, std::string> inertia_read = readInertia(e, inertia_item);
  const Mat3& inertia = inertia_read.first;
  const std::string& inertia_field = inertia_read.second;
  const Item position_item = m.require(e, "position_m");
  const Vec3 position = vec3(e, "position_m", position_item);
  const Item axes_item = m.require(e, "axes");
  const Mat3 axes = readAxes(e, "axes", axes_item);

  located([&] { builder.addBody(name, mass, inertia, position, axes); },
          {{"name", "name", name_item.line},
           {"mass", "mass_kg", mass_item.line},
           {"inertia", inertia_field, inertia_item.line},
           {"position", "position_m", position_item.line},
           {"axes", "axes", axes_item.line}},
          item.line);
  body_lines_[name] = item.line;
  body_order_.push_back(name);
  auto& names = landmarks_[name];

  if (const auto landmarks = m.find("landmarks")) {
    const MapView lm(*this, e, "landmarks", *landmarks);
    lm.checkKeys(e, {});
    for (const auto& key_entry : lm.entries()) {
      const std::string& key = key_entry.first;
      const auto& entry = key_entry.second;
      const std::string field = lm.field(key);
      if (!isIdentifier(key))
        fail(e, field, entry.key_line,
             "'" + key + "' is not a valid landmark name (a letter followed by letters, digits or '_'; no spaces)");
      const Vec3 p = vec3(e, field, Item{entry.value, entry.key_line});
      located([&] { builder.addLandmark(name, key, p); }, {}, entry.key_line);
      names.push_back(key);
    }
  }
}

std::pair<Mat3, std::string> Reader::readInertia(const Element& e, const Item& item) const {
  const MapView m(*this, e, "inertia", item);
  m.checkKeys(e, kInertiaKeys);
  const auto principal = m.find("principal");
  const auto matrix = m.find("matrix");
  if (principal && matrix) fail(e, "inertia.matrix", matrix->line, "give either 'principal' or 'matrix', not both");
  if (principal) {
    const Vec3 moments = vec3(e, "inertia.principal", *principal);
    for (int i = 0; i < 3; ++i)
      if (moments[i] < 0.0)
        fail(e, "inertia.principal", principal->line, "principal moments must be >= 0, got " + fmt(moments[i]));
    return {moments.asDiagonal(), "inertia.principal"};
  }
  if (matrix) {
    const std::vector<Item> rows = listEntries(e, "inertia.matrix", *matrix);
    if (rows.size() != 3)
      fail(e, "inertia.matrix", matrix->line,
           "expected 3 rows of 3 numbers, got " + std::to_string(rows.size()) + " rows");
    Mat3 I;
    for (int r = 0; r < 3; ++r) I.row(r) = vec3(e, "inertia.matrix", rows[static_cast<std::size_t>(r)]).transpose();
    return {I, "inertia.matrix"};
  }
  fail(e, "inertia", item.line, "give either 'principal: [Ixx, Iyy, Izz]' or a 3x3 'matrix' (kg m²)");
}

Mat3 Reader::readAxes(const Element& e, const std::string& field, const Item& item) const {
  const MapView m(*this, e, field, item);
  m.checkKeys(e, kAxesKeys);
  Mat3 R;
  std::array<int, 3> lines{};
  for (int i = 0; i < 3; ++i) {
    const std::string_view axis = kAxesKeys[static_cast<std::size_t>(i)];
    const Item a = m.require(e, axis);
    R.col(i) = vec3(e, m.field(axis), a);
    lines[static_cast<std::size_t>(i)] = a.line;
    const double norm = R.col(i).norm();
    if (std::abs(R.col(i).squaredNorm() - 1.0) > kAxesTolerance)
      fail(e, m.field(axis), a.line, "must be a unit vector, its length is " + fmt(norm));
  }
  for (int j = 1; j < 3; ++j)
    for (int i = 0; i < j; ++i) {
      const double dot = R.col(i).dot(R.col(j));
      if (std::abs(dot) > kAxesTolerance) {
        const double angle_deg =
            std::acos(std::clamp(dot / (R.col(i).norm() * R.col(j).norm()), -1.0, 1.0)) * 180.0 / std::numbers::pi;
        fail(e, m.field(kAxesKeys[static_cast<std::size_t>(j)]), lines[static_cast<std::size_t>(j)],
             "must be perpendicular to " + m.field(kAxesKeys[static_cast<std::size_t>(i)]) + " (dot product " +
                 fmt(dot) + ", angle " + fmt(angle_deg) + " deg)");
      }
    }
  if (R.determinant() < 0.0) fail(e, field, item.line, "x, y, z are left-handed; z must be x × y");
  return R;
}

std::string Reader::bodyReference(const Element& e, const std::string& field, const Item& item, bool allow_ground) {
  const std::string name = text(e, field, item);
  if (name == "ground") {
    if (!allow_ground) fail(e, field, item.line, "must be a body, not ground");
    return name;
  }
  if (!body_lines_.count(name)) {
    std::vector<std::string_view> candidates(body_order_.begin(), body_order_.end());
    if (allow_ground) candidates.push_back("ground");
    fail(e, field, item.line,
         "unknown body '" + name + "'" + suggestion(name, candidates) + " (bodies: " + join(body_order_) +
             (allow_ground ? "; or ground" : "") + ")");
  }
  connected_.insert(name);
  return name;
}

Vec3 Reader::point(const ModelBuilder& builder, const Element& e, const std::string& field, const Item& item,
                   const std::string& body) const {
  if (item.node.IsSequence()) return vec3(e, field, item);
  if (!item.node.IsScalar())
    fail(e, field, item.line,
         "expected a landmark name of body " + body + " or a point [x, y, z], got " + kindOf(item.node));
  const std::string name = item.node.Scalar();
  if (body == "ground")
    fail(e, field, item.line,
         "ground has no landmarks; give the point as [x, y, z] in the global frame, got '" + name + "'");
  const auto& names = landmarks_.at(body);
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    const std::vector<std::string_view> candidates(names.begin(), names.end());
    fail(e, field, item.line,
         "body " + body + " has no landmark '" + name + "'" + suggestion(name, candidates) +
             " (its landmarks: " + (names.empty() ? std::string("none") : join(names)) + ")");
  }
  Vec3 p;
  located([&] { p = builder.landmark(e.name, body, name); }, {{"landmark", field, item.line}}, item.line);
  return p;
}

void Reader::claimConstraintName(const Element& e, const std::string& name, int line) {
  const auto [it, inserted] =
      constraint_names_.emplace(name, e.name.substr(0, e.name.find(' ')) + " at line " + std::to_string(line));
  if (!inserted) fail(e, "name", line, "duplicate name (already used by the " + it->second + ")");
}

void Reader::readJoint(ModelBuilder& builder, const Item& item, int index) {
  Element e{"joint #" + std::to_string(index + 1)};
  const MapView m(*this, e, "", item);
  std::string name;
  const auto name_item = m.find("name");
  if (name_item) {
    name = identifier(e, "name", *name_item);
    e.name = "joint " + name;
  }
  const auto type_item = m.find("type");
  const JointTypeRow* row = nullptr;
  std::vector<std::string_view> allowed = kJointCommonKeys;
  if (type_item) {
    const std::string type = text(e, "type", *type_item);
    for (const JointTypeRow& r : kJointTypes)
      if (r.name == type) row = &r;
    if (!row) {
      std::vector<std::string_view> names;
      std::string expected;
      for (std::size_t k = 0; k < kJointTypes.size(); ++k) {
        names.push_back(kJointTypes[k].name);
        expected += std::string(k == 0                        ? ""
                                : k + 1 == kJointTypes.size() ? " or "
                                                              : ", ") +
                    std::string(kJointTypes[k].name);
      }
      fail(e, "type", type_item->line,
           "unknown joint type '" + type + "'" + suggestion(type, names) + " (expected " + expected +
               "; contacts go in the 'contacts' list)");
    }
    allowed.insert(allowed.end(), row->keys.begin(), row->keys.end());
  }
  m.checkKeys(e, allowed);
  m.require(e, "name");
  claimConstraintName(e, name, name_item->line);
  m.require(e, "type");
  const JointType type = row->type;

  const Item parent_item = m.require(e, "parent");
  const Item child_item = m.require(e, "child");
  const std::string parent = bodyReference(e, "parent", parent_item, true);
  const std::string child = bodyReference(e, "child", child_item, type != JointType::kWeld);
  if (parent == child) fail(e, "child", child_item.line, "joins body '" + parent + "' to itself");

  // The two joint points, which every type but the weld has.
  struct Points {
    Item parent_item, child_item;
    Vec3 s_A, s_B;
  };
  const auto points = [&] {
    const Item parent_point_item = m.require(e, "parent_point");
    const Item child_point_item = m.require(e, "child_point");
    return Points{parent_point_item, child_point_item, point(builder, e, "parent_point", parent_point_item, parent),
                  point(builder, e, "child_point", child_point_item, child)};
  };

  switch (type) {
    case JointType::kWeld:
      located([&] { builder.addWeldJoint(name, parent, child); },
              {{"parent", "parent", parent_item.line}, {"child", "child", child_item.line}}, item.line);
      return;
    case JointType::kSpherical: {
      const Points p = points();
      // The two sides have been checked above; "child" is now only the gap at the reference pose.
      located([&] { builder.addSphericalJoint(name, parent, p.s_A, child, p.s_B); },
              {{"parent", "parent", parent_item.line}, {"child", "child_point", p.child_item.line}}, item.line);
      return;
    }
    case JointType::kLigament: {
      const Points p = points();
      LigamentLength kind = LigamentLength::kConstant;
      if (const auto length_item = m.find("length")) {
        const std::string value = text(e, "length", *length_item);
        if (value == "free")
          kind = LigamentLength::kFree;
        else if (value != "constant")
          fail(e, "length", length_item->line,
               "must be 'constant' (a rigid link of the reference length) or 'free' (a tension-only force element "
               "that follows the motion), got '" +
                   value + "'");
      }
      located([&] { builder.addLigament(name, parent, p.s_A, child, p.s_B, kind); },
              {{"parent", "parent", parent_item.line},
               {"child", "child", child_item.line},
               {"child_point", "child_point", p.child_item.line}},
              item.line);
      return;
    }
    case JointType::kRevolute: {
      const Points p = points();
      // Each axis either as a vector or as a second landmark (axis = landmark − point).
      struct Axis {
        Vec3 h;
        std::string field;
        int line;
      };
      const auto axis = [&](const std::string& side, const std::string& body, const Vec3& s) {
        const auto vector = m.find(side + "_axis");
        const auto second = m.find(side + "_axis_point");
        if (vector && second)
          fail(e, side + "_axis_point", second->line,
               "give either " + side + "_axis or " + side + "_axis_point, not both");
        if (vector) return Axis{vec3(e, side + "_axis", *vector), side + "_axis", vector->line};
        if (second)
          return Axis{point(builder, e, side + "_axis_point", *second, body) - s, side + "_axis_point", second->line};
        fail(e, side + "_axis", m.line(),
             "missing required key '" + side + "_axis' (a vector) or '" + side +
                 "_axis_point' (a second point on the axis)");
      };
      const Axis h_A = axis("parent", parent, p.s_A);
      const Axis h_B = axis("child", child, p.s_B);
      located([&] { builder.addRevoluteJoint(name, parent, p.s_A, h_A.h, child, p.s_B, h_B.h); },
              {{"parent", "parent", parent_item.line},
               {"child", "child_point", p.child_item.line},
               {"parent axis", h_A.field, h_A.line},
               {"child axis", h_B.field, h_B.line}},
              item.line);
      return;
    }
  }
}

void Reader::readContact(ModelBuilder& builder, const Item& item, int index) {
  Element e{"contact #" + std::to_string(index + 1)};
  const MapView m(*this, e, "", item);
  std::string name;
  const auto name_item = m.find("name");
  if (name_item) {
    name = identifier(e, "name", *name_item);
    e.name = "contact " + name;
  }
  m.checkKeys(e, kContactKeys);
  m.require(e, "name");
  claimConstraintName(e, name, name_item->line);
  const Item type_item = m.require(e, "type");
  const std::string type = text(e, "type", type_item);
  if (type != "point_on_ellipsoid")
    fail(e, "type", type_item.line, "unknown contact type '" + type + "' (expected point_on_ellipsoid)");

  const Item ellipsoid_body_item = m.require(e, "ellipsoid_body");
  const std::string ellipsoid_body = bodyReference(e, "ellipsoid_body", ellipsoid_body_item, true);

  const Item ellipsoid_item = m.require(e, "ellipsoid");
  const MapView em(*this, e, "ellipsoid", ellipsoid_item);
  em.checkKeys(e, kEllipsoidKeys);
  Ellipsoid ellipsoid;
  ellipsoid.centre_A = vec3(e, "ellipsoid.centre_m", em.require(e, "centre_m"));
  const Item semi_axes_item = em.require(e, "semi_axes_m");
  ellipsoid.semi_axes = vec3(e, "ellipsoid.semi_axes_m", semi_axes_item);
  if (ellipsoid.semi_axes.minCoeff() <= 0.0)
    fail(e, "ellipsoid.semi_axes_m", semi_axes_item.line,
         "must be three positive lengths, got a minimum of " + fmt(ellipsoid.semi_axes.minCoeff()));
  const auto axes_item = em.find("axes");
  if (axes_item) ellipsoid.axes_A = readAxes(e, "ellipsoid.axes", *axes_item);

  const Item point_body_item = m.require(e, "point_body");
  const std::string point_body = bodyReference(e, "point_body", point_body_item, true);
  if (point_body == ellipsoid_body)
    fail(e, "point_body", point_body_item.line, "the point and the ellipsoid are on the same body");
  const Item point_item = m.require(e, "point");
  const Vec3 s_B = point(builder, e, "point", point_item, point_body);

  located([&] { builder.addPointOnEllipsoid(name, ellipsoid_body, ellipsoid, point_body, s_B); },
          {{"ellipsoid body", "ellipsoid_body", ellipsoid_body_item.line},
           {"point body", "point_body", point_body_item.line},
           {"semi_axes", "ellipsoid.semi_axes_m", semi_axes_item.line},
           {"axes", "ellipsoid.axes", axes_item ? axes_item->line : ellipsoid_item.line},
           {"point", "point", point_item.line}},
          item.line);
}

// ---- muscles ------------------------------------------------------------------------------

MusculoskeletalModel Reader::assemble(Model model, std::vector<MuscleSegment> segments) const {
  try {
    return MusculoskeletalModel(std::move(model), std::move(segments));
  } catch (const ModelError& error) {
    // The reader checks everything first; this is the safety net of the model's own checks.
    int line = muscles_item_ ? muscles_item_->line : 0;
    const std::string& where = error.element();
    for (const auto& [name, entry_line] : segment_lines_)
      if (where == "muscle " + name || where.rfind("muscle " + name + ",", 0) == 0) line = entry_line;
    throw error.at(source_, line);
  }
}

std::vector<MuscleSegment> Reader::readMuscles(const Model& model) const {
  std::vector<MuscleSegment> segments;
  segment_lines_.clear();
  if (!muscles_item_) return segments;
  const Element e{"model " + model.name()};
  const std::vector<Item> entries = listEntries(e, "muscles", *muscles_item_);
  for (std::size_t i = 0; i < entries.size(); ++i)
    segments.push_back(readSegment(model, entries[i], static_cast<int>(i), segment_lines_));
  return segments;
}

MuscleSegment Reader::readSegment(const Model& model, const Item& item, int index,
                                  std::map<std::string, int>& segment_lines) const {
  Element e{"muscle #" + std::to_string(index + 1)};
  const MapView m(*this, e, "", item);
  std::string name;
  const auto name_item = m.find("name");
  if (name_item) {
    name = identifier(e, "name", *name_item);
    e.name = "muscle " + name;
    if (const auto previous = segment_lines.find(name); previous != segment_lines.end())
      fail(e, "name", name_item->line,
           "duplicate muscle segment name (already used by the segment at line " + std::to_string(previous->second) +
               ")");
  }
  m.checkKeys(e, kMuscleKeys);
  m.require(e, "name");
  segment_lines[name] = item.line;

  MuscleSegment segment;
  segment.name = name;
  segment.muscle = identifier(e, "muscle", m.require(e, "muscle"));
  MuscleParameters& p = segment.parameters;
  p.name = name;
  if (const auto curves = m.find("curves")) {
    const std::string family = text(e, "curves", *curves);
    const auto parsed = curveFamilyFromName(family);
    if (!parsed)
      fail(e, "curves", curves->line,
           "unknown curve family '" + family + "'" + suggestion(family, {"degroote2016", "thelen2003"}) +
               " (expected degroote2016 or thelen2003)");
    p.curves = *parsed == CurveFamily::kThelen2003 ? MuscleCurves::thelen2003() : MuscleCurves::deGroote2016();
  }

  // Numbers: the key, and the line to blame when validate() rejects the value.
  std::map<std::string, std::pair<std::string, int>> located_fields;
  const auto requiredNumber = [&](const char* key, const char* parameter) {
    const Item value = m.require(e, key);
    located_fields[parameter] = {key, value.line};
    return number(e, key, value);
  };
  const auto optionalNumber = [&](const char* key, const char* parameter, double default_value) {
    const auto value = m.find(key);
    located_fields[parameter] = {key, value ? value->line : item.line};
    return value ? number(e, key, *value) : default_value;
  };
  p.max_isometric_force = requiredNumber("max_isometric_force_N", "max_isometric_force");
  p.optimal_fibre_length = requiredNumber("optimal_fibre_length_m", "optimal_fibre_length");
  p.tendon_slack_length = requiredNumber("tendon_slack_length_m", "tendon_slack_length");
  p.pennation_at_optimal = requiredNumber("pennation_deg", "pennation_at_optimal") * std::numbers::pi / 180.0;
  p.max_contraction_velocity =
      optionalNumber("max_contraction_velocity_L0_per_s", "max_contraction_velocity", p.max_contraction_velocity);
  p.pcsa = requiredNumber("pcsa_m2", "pcsa");
  p.volume = requiredNumber("volume_m3", "volume");
  p.activation_time_constant =
      optionalNumber("activation_time_constant_s", "activation_time_constant", p.activation_time_constant);
  p.deactivation_time_constant =
      optionalNumber("deactivation_time_constant_s", "deactivation_time_constant", p.deactivation_time_constant);
  p.min_activation = optionalNumber("min_activation", "min_activation", p.min_activation);
  p.max_activation = optionalNumber("max_activation", "max_activation", p.max_activation);
  try {
    validate(p);
  } catch (const ModelError& error) {
    const auto it = located_fields.find(error.field());
    if (it == located_fields.end()) fail(e, error.field(), item.line, error.problem());
    std::string problem = error.problem();
    if (error.field() == "pennation_at_optimal")
      problem = "must lie in [0, 90) degrees, got " + fmt(p.pennation_at_optimal * 180.0 / std::numbers::pi);
    fail(e, it->second.first, it->second.second, problem);
  }

  // The path: origin, then via points and obstacles, then insertion; an obstacle always
  // between two fixed points (the straight segment it acts on).
  const Item path_item = m.require(e, "path");
  const std::vector<Item> entries = listEntries(e, "path", path_item);
  if (entries.size() < 2)
    fail(e, "path", path_item.line,
         "a path needs at least an origin and an insertion, got " + std::to_string(entries.size()) + " element" +
             (entries.size() == 1 ? "" : "s"));
  segment.path.name = name;
  std::vector<bool> fixed;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    std::string label;
    segment.path.elements.push_back(readPathElement(model, e, entries[k], k, entries.size(), label));
    segment.path.element_labels.push_back(label);
    fixed.push_back(std::holds_alternative<FixedPoint>(segment.path.elements.back()));
  }
  for (std::size_t k = 1; k + 1 < entries.size(); ++k)
    if (!fixed[k] && (!fixed[k - 1] || !fixed[k + 1])) {
      const Element where{e.name + ", " + segment.path.element_labels[k]};
      fail(where, "type", entries[k].line,
           "an obstacle needs a fixed point (origin, via or insertion) just before and just after it; element " +
               std::to_string(fixed[k - 1] ? k + 2 : k) + " is an obstacle too (add a via point between them)");
    }
  return segment;
}

int Reader::pathBody(const Model& model, const Element& e, const std::string& field, const Item& item) const {
  const std::string body = text(e, field, item);
  if (body == "ground") return kGround;
  if (const auto index = model.findBody(body)) return *index;
  std::vector<std::string_view> candidates(body_order_.begin(), body_order_.end());
  candidates.push_back("ground");
  fail(
      e, field, item.line,
      "unknown body '" + body + "'" + suggestion(body, candidates) + " (bodies: " + join(body_order_) + "; or ground)");
}

double Reader::diameter(const Element& e, const std::string& field, const Item& item, bool signed_allowed) const {
  const double d = number(e, field, item);
  if (d == 0.0)
    fail(e, field, item.line,
         "diameter must be non-zero (radius = |diameter|/2" +
             std::string(signed_allowed ? "; its sign sets the wrapping sense about the obstacle's z axis)" : ")"));
  if (!signed_allowed && d < 0.0)
    fail(e, field, item.line, "a sphere has no wrapping sense: give a positive diameter, got " + fmt(d));
  return d;
}

CylinderObstacle Reader::readCylinder(const Model& model, const Element& e, const std::string& prefix, const Item& item,
                                      const std::vector<std::string_view>& keys) const {
  const MapView m(*this, e, prefix, item);
  m.checkKeys(e, keys);
  CylinderObstacle c;
  c.body = pathBody(model, e, m.field(schema::kBody), m.require(e, schema::kBody));
  c.p_BO_B = vec3(e, m.field(schema::kCentre), m.require(e, schema::kCentre));
  const Item axes_item = m.require(e, schema::kAxes);
  // The same rules as a body's axes (unit, perpendicular, right-handed to 1e-5), then made
  // exactly orthonormal with the z axis (the cylinder axis) kept.
  const Mat3 printed = readAxes(e, m.field(schema::kAxes), axes_item);
  c.R_BO = obstacleFrameFromAxes(printed.col(0), printed.col(1), printed.col(2));
  c.diameter = diameter(e, m.field(schema::kDiameter), m.require(e, schema::kDiameter), true);
  return c;
}

PathElement Reader::readPathElement(const Model& model, const Element& segment, const Item& item, std::size_t index,
                                    std::size_t count, std::string& label) const {
  label = "element " + std::to_string(index + 1);
  Element e{segment.name + ", " + label};
  const MapView m(*this, e, "", item);
  const Item type_item = m.require(e, schema::kType);
  const std::string type = text(e, schema::kType, type_item);
  std::optional<PathElement> element = schema::pathElementOfKind(type);
  if (!element) {
    const std::vector<std::string_view> kinds = schema::pathElementKinds();
    fail(e, schema::kType, type_item.line,
         "unknown path element type '" + type + "'" + suggestion(type, kinds) + " (expected " + join(kinds) + ")");
  }
  label += " (" + type + ")";
  e.name = segment.name + ", " + label;
  const bool first = index == 0, last = index + 1 == count;
  if (first && type != schema::kOrigin)
    fail(e, schema::kType, type_item.line, "the first element of a path must be the origin, got '" + type + "'");
  if (last && type != schema::kInsertion)
    fail(e, schema::kType, type_item.line, "the last element of a path must be the insertion, got '" + type + "'");
  if (!first && type == schema::kOrigin)
    fail(e, schema::kType, type_item.line,
         "only the first element can be the origin (use 'via' for a point on the way)");
  if (!last && type == schema::kInsertion)
    fail(e, schema::kType, type_item.line,
         "only the last element can be the insertion (use 'via' for a point on the way)");

  // One reader per alternative of PathElement: std::visit does not compile without each.
  std::visit(
      Overloaded{[&](FixedPoint& p) { p = readFixedPoint(model, e, m); },
                 [&](SphereObstacle& s) {
                   m.checkKeys(e, schema::PathElementSchema<SphereObstacle>::keys);
                   s.body = pathBody(model, e, schema::kBody, m.require(e, schema::kBody));
                   s.p_BO_B = vec3(e, schema::kCentre, m.require(e, schema::kCentre));
                   s.diameter = diameter(e, schema::kDiameter, m.require(e, schema::kDiameter), false);
                 },
                 [&](CylinderObstacle& c) {
                   c = readCylinder(model, e, "", item, schema::PathElementSchema<CylinderObstacle>::keys);
                 },
                 [&](DoubleCylinderObstacle& d) {
                   m.checkKeys(e, schema::PathElementSchema<DoubleCylinderObstacle>::keys);
                   const auto& [first_key, second_key] = schema::kCylinderParts;
                   d.first = readCylinder(model, e, first_key, m.require(e, first_key), schema::kCylinderPartKeys);
                   d.second = readCylinder(model, e, second_key, m.require(e, second_key), schema::kCylinderPartKeys);
                 },
                 [&](StubObstacle& s) {
                   const CylinderObstacle c =
                       readCylinder(model, e, "", item, schema::PathElementSchema<StubObstacle>::keys);
                   s = StubObstacle{c.body, c.p_BO_B, c.R_BO, c.diameter};
                 }},
      *element);
  return *element;
}

FixedPoint Reader::readFixedPoint(const Model& model, const Element& e, const MapView& m) const {
  m.checkKeys(e, schema::PathElementSchema<FixedPoint>::keys);
  const Item body_item = m.require(e, schema::kBody);
  FixedPoint p;
  p.body = pathBody(model, e, schema::kBody, body_item);
  const Item point_item = m.require(e, schema::kPoint);
  if (point_item.node.IsSequence()) {
    p.p_BP_B = vec3(e, schema::kPoint, point_item);
    return p;
  }
  if (!point_item.node.IsScalar())
    fail(e, schema::kPoint, point_item.line,
         "expected a landmark name or a point [x, y, z], got " + kindOf(point_item.node));
  const std::string landmark = point_item.node.Scalar();
  const std::string body = text(e, schema::kBody, body_item);
  if (p.body == kGround)
    fail(e, schema::kPoint, point_item.line,
         "ground has no landmarks; give the point as [x, y, z] in the global frame, got '" + landmark + "'");
  const auto found = model.findLandmark(body, landmark);
  if (!found) {
    const auto& names = landmarks_.at(body);
    const std::vector<std::string_view> candidates(names.begin(), names.end());
    fail(e, schema::kPoint, point_item.line,
         "body " + body + " has no landmark '" + landmark + "'" + suggestion(landmark, candidates) +
             " (its landmarks: " + (names.empty() ? std::string("none") : join(names)) + ")");
  }
  p.p_BP_B = model.landmarks().at(static_cast<std::size_t>(*found)).p_BL_B;
  return p;
}

}  // namespace

namespace {

/// Counts the documents of a YAML stream and remembers where the second one starts.
///
/// yaml-cpp 0.7's YAML::LoadAll loops forever, allocating, on some malformed streams (a
/// document that starts with ',': jbeder/yaml-cpp#1040, fixed upstream in 2024 by #1319),
/// so the reader loads the first document with YAML::Load and asks at most twice for a
/// next document here.
class DocumentCounter final : public YAML::EventHandler {
 public:
  int documents = 0;
  YAML::Mark second_start = YAML::Mark::null_mark();

  void OnDocumentStart(const YAML::Mark&) override { ++documents; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { note(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { note(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override { note(mark); }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    note(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    note(mark);
  }
  void OnMapEnd() override {}

 private:
  void note(const YAML::Mark& mark) {
    if (documents == 2 && second_start.is_null()) second_start = mark;
  }
};

/// 1-based line of the first line that is not blank, a comment, a directive or a document
/// marker; 0 if there is none.
int firstContentLine(const std::string& yaml) {
  std::istringstream in(yaml);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const std::string_view rest = std::string_view(line).substr(first);
    if (rest.front() == '#' || rest.front() == '%') continue;
    if (rest == "---" || rest == "..." || rest.starts_with("--- #")) continue;
    return n;
  }
  return 0;
}

/// False when no line starts with a document marker ("---", "...") or a directive ('%'): a
/// YAML stream without them holds at most one document, and counting the documents (a second
/// full parse) can be skipped. True is only a "maybe".
bool mayHoldSeveralDocuments(const std::string& yaml) {
  for (std::size_t start = 0; start < yaml.size();) {
    const std::string_view line = std::string_view(yaml).substr(start, 3);
    if (line.starts_with("---") || line.starts_with("...") || line.starts_with("%")) return true;
    const std::size_t end = yaml.find('\n', start);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

YAML::Node loadSingleDocument(const std::string& yaml, const std::string& source_name) {
  const Element file{"model file"};
  YAML::Node root;
  int documents = 0;
  YAML::Mark second_start = YAML::Mark::null_mark();
  try {
    root = YAML::Load(yaml);
    documents = 1;
    if (mayHoldSeveralDocuments(yaml)) {
      std::istringstream stream(yaml);
      YAML::Parser parser(stream);
      DocumentCounter counter;
      for (int i = 0; i < 2 && parser.HandleNextDocument(counter); ++i) {
      }
      documents = counter.documents;
      second_start = counter.second_start;
    }
  } catch (const YAML::ParserException& error) {
    const int line = error.mark.is_null() ? 1 : error.mark.line + 1;
    const std::string column =
        error.mark.is_null() ? std::string() : " (column " + std::to_string(error.mark.column + 1) + ")";
    throw ModelError(file.name, "", "YAML syntax error: " + error.msg + column).at(source_name, line);
  }
  if (root.IsNull()) {
    const int line = firstContentLine(yaml);
    if (line == 0)
      throw ModelError(file.name, "", "the file holds no model (it is empty or only comments)").at(source_name, 1);
    throw ModelError(file.name, "",
                     "the file holds no model: YAML reads an empty document, the content from this line on is not a "
                     "map of keys (a character out of place?)")
        .at(source_name, line);
  }
  // A root that is not a map is reported by the reader, at the root's line.
  if (root.IsMap() && documents > 1)
    throw ModelError(file.name, "",
                     "a second YAML document starts here, but a model file holds one (a stray '---', '...' or "
                     "'%' line above?)")
        .at(source_name, second_start.is_null() ? 1 : second_start.line + 1);
  return root;
}

}  // namespace

namespace {

/// Runs a reading step; anything it throws becomes a ModelError located in the source.
template <class F>
auto withReadErrors(const std::string& source_name, F&& step) -> decltype(step()) {
  try {
    return step();
  } catch (const ModelError& error) {
    if (error.file().empty()) throw error.at(source_name, 0);
    throw;
  } catch (const YAML::Exception& error) {
    const int line = error.mark.is_null() ? 0 : error.mark.line + 1;
    throw ModelError("model file", "", "YAML error: " + error.msg).at(source_name, line);
  } catch (const std::exception& error) {
    throw ModelError("model file", "",
                     std::string("internal error while reading the model (please report): ") + error.what())
        .at(source_name, 0);
  }
}

std::string readWholeFile(const std::string& path) {
  std::string problem;
  const auto text = readTextFile(path, problem);
  if (!text) throw ModelError("model file", "", problem).at(path, 0);
  return *text;
}

}  // namespace

MusculoskeletalModel readMusculoskeletalModelString(const std::string& yaml, const std::string& source_name) {
  const YAML::Node root = withReadErrors(source_name, [&] { return loadSingleDocument(yaml, source_name); });
  return readMusculoskeletalModelNode(root, source_name);
}

MusculoskeletalModel readMusculoskeletalModelNode(const YAML::Node& root, const std::string& source_name) {
  return withReadErrors(source_name, [&] {
    Reader reader(source_name);
    Model skeleton = reader.read(root);
    std::vector<MuscleSegment> segments = reader.readMuscles(skeleton);
    return reader.assemble(std::move(skeleton), std::move(segments));
  });
}

Model readModelString(const std::string& yaml, const std::string& source_name) {
  // The muscles are read and checked too (never silently ignored); the skeleton is returned.
  return readMusculoskeletalModelString(yaml, source_name).skeleton();
}

MusculoskeletalModel readMusculoskeletalModelFile(const std::string& path) {
  return readMusculoskeletalModelString(readWholeFile(path), path);
}

Model readModelFile(const std::string& path) { return readModelString(readWholeFile(path), path); }

}  // namespace girdle
