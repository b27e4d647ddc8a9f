#include "variants/obstacle_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace girdle::variants {

namespace {

constexpr double kMinClearance_m = 1e-3;

Vec3 globalPoint(const ModelDocument& doc, const std::string& body, const Vec3& p) {
  return doc.position(body) + doc.rotation(body) * p;
}

/// Distance of p_G from the obstacle's surface (> 0 outside) at the document's reference pose:
/// a sphere from its centre; a cylinder from its axis; a stub from its centre on the cap side
/// (z ≥ 0) and from its axis below.
double clearance(const ModelDocument& doc, const YAML::Node& o, const std::string& type, const Vec3& p_G) {
  const std::string body = o["body"].as<std::string>();
  const Vec3 c = globalPoint(doc, body, readVec3(o["centre_m"]));
  const double r = std::abs(o["diameter_m"].as<double>()) / 2.0;
  const Vec3 d = p_G - c;
  if (type == "sphere") return d.norm() - r;
  const Vec3 z = (doc.rotation(body) * readVec3(o["axes"]["z"])).normalized();
  const double along = d.dot(z);
  if (type == "stub" && along >= 0.0) return d.norm() - r;
  return (d - along * z).norm() - r;
}

std::optional<Vec3> fixedPoint(const ModelDocument& doc, const YAML::Node& e) {
  if (!e["point"] || !e["point"].IsSequence()) return std::nullopt;
  return globalPoint(doc, e["body"].as<std::string>(), readVec3(e["point"]));
}

}  // namespace

std::vector<std::string> keepObstaclesOffTheirPoints(ModelDocument& edited, const ModelDocument& base) {
  std::vector<std::string> notes;
  if (!edited.root()["muscles"]) return notes;
  for (std::size_t m = 0; m < edited.root()["muscles"].size(); ++m) {
    YAML::Node path1 = edited.root()["muscles"][m]["path"];
    const YAML::Node path0 = base.root()["muscles"][m]["path"];
    const std::string seg = edited.root()["muscles"][m]["name"].as<std::string>();
    for (std::size_t e = 1; e + 1 < path1.size(); ++e) {
      const std::string type = path1[e]["type"].as<std::string>();
      if (type == "origin" || type == "via" || type == "insertion") continue;
      const auto a1 = fixedPoint(edited, path1[e - 1]), b1 = fixedPoint(edited, path1[e + 1]);
      const auto a0 = fixedPoint(base, path0[e - 1]), b0 = fixedPoint(base, path0[e + 1]);
      if (!a1 || !b1 || !a0 || !b0) continue;  // a point given as a landmark name: not checked
      for (const char* part : {"", "first", "second"}) {
        if (type == "double_cylinder" && !*part) continue;
        if (type != "double_cylinder" && *part) continue;
        YAML::Node o1 = *part ? path1[e][part] : path1[e];
        const YAML::Node o0 = *part ? path0[e][part] : path0[e];
        const std::string kind = *part ? "cylinder" : type;
        double cut = 0.0;
        for (const auto& [p0, p1] : {std::pair{*a0, *a1}, std::pair{*b0, *b1}}) {
          const double want = std::min(clearance(base, o0, kind, p0), kMinClearance_m);
          cut = std::max(cut, want - clearance(edited, o1, kind, p1));
        }
        if (cut <= 1e-12) continue;
        const double d = o1["diameter_m"].as<double>();
        const double r = std::abs(d) / 2.0 - cut;
        if (!(r > 0.0)) throw std::runtime_error("the " + kind + " of " + seg + " cannot keep its path's points outside");
        o1["diameter_m"] = (d < 0.0 ? -2.0 : 2.0) * r;
        std::ostringstream n;
        n << seg << " " << kind << (*part ? std::string(" (") + part + ")" : "") << " radius reduced by " << cut * 1e3
          << " mm to keep its path's fixed points outside";
        notes.push_back(n.str());
      }
    }
  }
  return notes;
}

}  // namespace girdle::variants
