#include "variants/model_document.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/builtin_models.hpp"
#include "io/model_reader.hpp"
#include "io/obstacle_schema.hpp"

namespace girdle::variants {

Vec3 readVec3(const YAML::Node& n) {
  if (!n || !n.IsSequence() || n.size() != 3) throw std::runtime_error("expected a 3-vector");
  return Vec3(n[0].as<double>(), n[1].as<double>(), n[2].as<double>());
}

void writeVec3(YAML::Node n, const Vec3& v) {
  YAML::Node seq(YAML::NodeType::Sequence);
  for (int i = 0; i < 3; ++i) seq.push_back(v[i]);
  seq.SetStyle(YAML::EmitterStyle::Flow);
  n = seq;
}

ModelDocument ModelDocument::load(const std::string& path_or_name) {
  // A file of that name first, then a built-in model, as loadMusculoskeletalModel.
  if (!std::filesystem::exists(path_or_name))
    if (const auto text = builtinModelText(path_or_name)) return ModelDocument(YAML::Load(*text), path_or_name);
  std::ifstream f(path_or_name);
  if (!f) throw std::runtime_error("cannot open the model file " + path_or_name);
  std::stringstream s;
  s << f.rdbuf();
  return ModelDocument(YAML::Load(s.str()), path_or_name);
}

ModelDocument::ModelDocument(YAML::Node root, std::string source_name)
    : root_(std::move(root)), source_(std::move(source_name)) {}

YAML::Node ModelDocument::body(const std::string& name) const {
  for (YAML::Node b : root_["bodies"])
    if (b["name"].as<std::string>() == name) return b;
  throw std::runtime_error("model " + source_ + " has no body '" + name + "'");
}

bool ModelDocument::hasLandmark(const std::string& b, const std::string& name) const {
  for (YAML::Node x : root_["bodies"])
    if (x["name"].as<std::string>() == b) return x["landmarks"] && x["landmarks"][name];
  return false;
}

Vec3 ModelDocument::landmark(const std::string& b, const std::string& name) const {
  const YAML::Node n = body(b)["landmarks"];
  if (!n || !n[name]) throw std::runtime_error("model " + source_ + " has no landmark " + b + "/" + name);
  return readVec3(n[name]);
}

void ModelDocument::setLandmark(const std::string& b, const std::string& name, const Vec3& p) {
  writeVec3(body(b)["landmarks"][name], p);
}

Vec3 ModelDocument::position(const std::string& b) const { return readVec3(body(b)["position_m"]); }
void ModelDocument::setPosition(const std::string& b, const Vec3& r) { writeVec3(body(b)["position_m"], r); }

Mat3 ModelDocument::rotation(const std::string& b) const {
  const YAML::Node axes = body(b)["axes"];
  Mat3 R;
  R.col(0) = readVec3(axes["x"]);
  R.col(1) = readVec3(axes["y"]);
  R.col(2) = readVec3(axes["z"]);
  return R;
}

std::vector<BodyFrame> ModelDocument::bodyFrames(const Model& skeleton) const {
  std::vector<BodyFrame> frames;
  for (int i = 0; i < skeleton.bodyCount(); ++i) {
    const std::string& name = skeleton.body(i).name;
    frames.push_back({position(name), Vec4(1.0, 0.0, 0.0, 0.0), rotation(name)});
  }
  return frames;
}

Vec3 ModelDocument::jointPoint(const YAML::Node& joint, const std::string& key) const {
  const YAML::Node p = joint[key];
  const std::string side = key.rfind("parent", 0) == 0 ? "parent" : "child";
  if (p.IsScalar()) return landmark(joint[side].as<std::string>(), p.as<std::string>());
  return readVec3(p);
}

namespace {
bool isNumericPoint(const YAML::Node& n) { return n && n.IsSequence(); }
}  // namespace

void ModelDocument::forEachPoint(const std::function<void(const std::string&, Vec3&)>& fn) {
  auto visit = [&](const std::string& body, YAML::Node n) {
    if (!isNumericPoint(n)) return;
    Vec3 p = readVec3(n);
    fn(body, p);
    writeVec3(n, p);
  };
  for (YAML::Node b : root_["bodies"]) {
    const std::string name = b["name"].as<std::string>();
    if (b["landmarks"])
      for (auto it : b["landmarks"]) visit(name, b["landmarks"][it.first.as<std::string>()]);
  }
  for (YAML::Node j : root_["joints"])
    for (const char* side : {"parent", "child"})
      for (const std::string& key : {std::string(side) + "_point", std::string(side) + "_axis_point"})
        if (j[key] && j[side].as<std::string>() != "ground") visit(j[side].as<std::string>(), j[key]);
  if (root_["contacts"])
    for (YAML::Node c : root_["contacts"]) {
      if (c["ellipsoid"]) visit(c["ellipsoid_body"].as<std::string>(), c["ellipsoid"]["centre_m"]);
      if (c["point"]) visit(c["point_body"].as<std::string>(), c["point"]);
    }
  if (root_["muscles"])
    for (YAML::Node m : root_["muscles"])
      for (YAML::Node e : m["path"]) {
        if (e[schema::kPoint]) visit(e[schema::kBody].as<std::string>(), e[schema::kPoint]);
        if (e[schema::kCentre]) visit(e[schema::kBody].as<std::string>(), e[schema::kCentre]);
        for (const char* part : schema::kCylinderParts)
          if (e[part]) visit(e[part][schema::kBody].as<std::string>(), e[part][schema::kCentre]);
      }
}

void ModelDocument::forEachObstacle(
    const std::function<void(const std::string&, const std::string&, Vec3&, double&)>& fn) {
  if (!root_["muscles"]) return;
  auto visit = [&](const std::string& seg, YAML::Node o) {
    if (!o[schema::kCentre] || !o[schema::kDiameter] || !isNumericPoint(o[schema::kCentre])) return;
    Vec3 c = readVec3(o[schema::kCentre]);
    const double d = o[schema::kDiameter].as<double>();
    double r = std::abs(d) / 2.0;
    fn(seg, o[schema::kBody].as<std::string>(), c, r);
    writeVec3(o[schema::kCentre], c);
    o[schema::kDiameter] = (d < 0.0 ? -2.0 : 2.0) * r;
  };
  for (YAML::Node m : root_["muscles"]) {
    const std::string seg = m["name"].as<std::string>();
    for (YAML::Node e : m["path"]) {
      if (e[schema::kCentre]) visit(seg, e);
      for (const char* part : schema::kCylinderParts)
        if (e[part]) visit(seg, e[part]);
    }
  }
}

void ModelDocument::replaceBodies(const ModelDocument& before,
                                  const std::function<double(const std::string&)>& weld_scale) {
  std::set<std::string> placed = {"ground"};
  // Each child moves by its parent's displacement plus the change of the joint's two points
  // (global): a joint whose points and parent did not change leaves its child exactly where it
  // was (the base model's joints meet to rounding of its tables, not exactly). Joints in file
  // order, repeated until nothing changes, so that any order of the list works.
  for (bool progress = true; progress;) {
    progress = false;
    for (YAML::Node j : root_["joints"]) {
      const std::string parent = j["parent"].as<std::string>(), child = j["child"].as<std::string>();
      if (!placed.count(parent) || placed.count(child)) continue;
      const bool ground = parent == "ground";
      const Vec3 rp = ground ? Vec3::Zero() : position(parent), rp0 = ground ? Vec3::Zero() : before.position(parent);
      const Mat3 Rp = ground ? Mat3::Identity() : rotation(parent);
      const Vec3 rc0 = before.position(child);
      const std::string type = j["type"].as<std::string>();
      Vec3 rc;
      if (type == "weld") {
        rc = rc0 + (rp - rp0) + (weld_scale(child) - 1.0) * (rc0 - rp0);
      } else {
        auto point = [&](const ModelDocument& d, const char* key) {
          return ground && std::string(key) == "parent_point" ? readVec3(j[key]) : d.jointPoint(j, key);
        };
        rc = rc0 + (rp - rp0) + Rp * (point(*this, "parent_point") - point(before, "parent_point")) -
             rotation(child) * (point(*this, "child_point") - point(before, "child_point"));
      }
      setPosition(child, rc);
      placed.insert(child);
      progress = true;
    }
  }
}

std::string ModelDocument::emit() const {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root_;
  return out.c_str();
}

MusculoskeletalModel ModelDocument::build() const {
  return readMusculoskeletalModelNode(root_, source_ + " (variant)");
}

MusculoskeletalModel ModelDocument::buildUnedited() const { return readMusculoskeletalModelNode(root_, source_); }

ModelDocument ModelDocument::cloneSkeleton() const {
  YAML::Node skeleton(YAML::NodeType::Map);
  for (const char* key : {"bodies", "joints"})
    if (root_[key]) skeleton[key] = YAML::Clone(root_[key]);
  return ModelDocument(skeleton, source_);
}

}  // namespace girdle::variants
