#include "variants/humeral_head.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "io/obstacle_schema.hpp"

namespace girdle::variants {

namespace {
constexpr double kSphereCentreTolerance_m = 1e-3;
constexpr double kSurfaceBand_m = 0.010;  // head-surface points: within R0 + this of the centre

bool isHeadObstacle(const HumeralHead& h, const std::string& body, const Vec3& c) {
  if (body == "Humerus") return (c - h.centre_humerus_B).norm() <= h.radius_m;
  if (body == "Scapula") return (c - h.centre_scapula_B).norm() <= h.radius_m;
  return false;
}
}  // namespace

namespace {

YAML::Node obstacleNode(const ModelDocument& doc, const ObstacleRef& r) {
  YAML::Node e = doc.root()["muscles"][r.segment]["path"][r.element];
  return r.part < 0 ? e : e[schema::kCylinderParts.at(static_cast<std::size_t>(r.part))];
}

}  // namespace

HumeralHead findHumeralHead(ModelDocument& doc) {
  HumeralHead h;
  h.centre_humerus_B = doc.landmark("Humerus", "GH");
  h.centre_scapula_B = doc.landmark("Scapula", "GH");
  for (YAML::Node m : doc.root()["muscles"])
    for (YAML::Node e : m["path"])
      if (e[schema::kType].as<std::string>() == schema::kindName<SphereObstacle>() &&
          e[schema::kBody].as<std::string>() == "Humerus" &&
          (readVec3(e[schema::kCentre]) - h.centre_humerus_B).norm() <= kSphereCentreTolerance_m)
        h.radius_m = e[schema::kDiameter].as<double>() / 2.0;
  if (!(h.radius_m > 0.0))
    throw std::runtime_error("model " + doc.sourceName() +
                             ": no sphere obstacle centred at Humerus/GH stands for the humeral head");
  int si = 0;
  for (YAML::Node m : doc.root()["muscles"]) {
    int ei = 0;
    for (YAML::Node e : m["path"]) {
      for (int part : {-1, 0, 1}) {
        const YAML::Node o = part < 0 ? e : e[schema::kCylinderParts.at(static_cast<std::size_t>(part))];
        if (!o || !o[schema::kCentre] || !o[schema::kDiameter] || !o[schema::kCentre].IsSequence()) continue;
        const std::string body = o[schema::kBody].as<std::string>();
        if (isHeadObstacle(h, body, readVec3(o[schema::kCentre]))) {
          h.obstacles.push_back(m["name"].as<std::string>() + " (" + body + ")");
          h.refs.push_back({si, ei, part});
        }
      }
      ++ei;
    }
    ++si;
  }
  return h;
}

double acromiohumeralInterval(const ModelDocument& doc, double radius_m) {
  // Along the scapula's own y axis (superior in the scapular plane): (0, 1, 0) in its frame.
  return (doc.landmark("Scapula", "AC") - doc.landmark("Scapula", "GH")).y() - radius_m;
}

std::vector<std::string> changeHeadRadius(ModelDocument& doc, const HumeralHead& head, double dR) {
  std::vector<std::string> notes;
  for (const ObstacleRef& ref : head.refs) {
    YAML::Node o = obstacleNode(doc, ref);
    const double d = o[schema::kDiameter].as<double>();
    const double r = std::abs(d) / 2.0 + dR;
    if (!(r > 0.0))
      throw std::runtime_error("the head obstacle of " + doc.root()["muscles"][ref.segment]["name"].as<std::string>() +
                               " would have a radius <= 0");
    o[schema::kDiameter] = (d < 0.0 ? -2.0 : 2.0) * r;
  }
  int moved = 0;
  for (YAML::Node m : doc.root()["muscles"])
    for (YAML::Node e : m["path"]) {
      if (!e[schema::kPoint] || !e[schema::kPoint].IsSequence() || e[schema::kBody].as<std::string>() != "Humerus")
        continue;
      const Vec3 p = readVec3(e[schema::kPoint]);
      const Vec3 d = p - head.centre_humerus_B;
      if (d.norm() > head.radius_m + kSurfaceBand_m || d.norm() == 0.0) continue;
      writeVec3(e[schema::kPoint], p + dR * d.normalized());
      ++moved;
    }
  std::ostringstream o;
  o << "head radius " << head.radius_m * 1e3 << " -> " << (head.radius_m + dR) * 1e3 << " mm on "
    << head.obstacles.size() << " head obstacles; " << moved << " humeral head-surface points moved radially";
  notes.push_back(o.str());
  return notes;
}

void moveHeadOnHumerus(ModelDocument& doc, const HumeralHead& head, const Vec3& d_B) {
  for (const ObstacleRef& ref : head.refs) {
    YAML::Node o = obstacleNode(doc, ref);
    if (o[schema::kBody].as<std::string>() == "Humerus")
      writeVec3(o[schema::kCentre], readVec3(o[schema::kCentre]) + d_B);
  }
  for (YAML::Node m : doc.root()["muscles"])
    for (YAML::Node e : m["path"])
      if (e[schema::kPoint] && e[schema::kPoint].IsSequence() && e[schema::kBody].as<std::string>() == "Humerus") {
        const Vec3 p = readVec3(e[schema::kPoint]);
        if ((p - head.centre_humerus_B).norm() <= head.radius_m + kSurfaceBand_m) writeVec3(e[schema::kPoint], p + d_B);
      }
  doc.setLandmark("Humerus", "GH", doc.landmark("Humerus", "GH") + d_B);
}

void moveCentreOnScapula(ModelDocument& doc, const HumeralHead& head, const Vec3& d_S) {
  for (const ObstacleRef& ref : head.refs) {
    YAML::Node o = obstacleNode(doc, ref);
    if (o[schema::kBody].as<std::string>() == "Scapula")
      writeVec3(o[schema::kCentre], readVec3(o[schema::kCentre]) + d_S);
  }
  doc.setLandmark("Scapula", "GH", doc.landmark("Scapula", "GH") + d_S);
}

}  // namespace girdle::variants
