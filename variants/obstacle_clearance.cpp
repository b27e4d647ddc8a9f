#include "variants/obstacle_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "geometry/obstacle_solid.hpp"
#include "io/obstacle_schema.hpp"

namespace girdle::variants {

namespace {

constexpr double kMinClearance_m = 1e-3;

/// A path entry's fixed point in the global frame at the document's pose; nullopt for a point
/// given as a landmark name (not checked).
std::optional<Vec3> fixedPoint(const ModelDocument& doc, const YAML::Node& e) {
  if (!e[schema::kPoint] || !e[schema::kPoint].IsSequence()) return std::nullopt;
  const std::string body = e[schema::kBody].as<std::string>();
  return doc.position(body) + doc.rotation(body) * readVec3(e[schema::kPoint]);
}

}  // namespace

std::vector<std::string> keepObstaclesOffTheirPoints(ModelDocument& edited, const MusculoskeletalModel& edited_model,
                                                     const ModelDocument& base,
                                                     const MusculoskeletalModel& base_model) {
  std::vector<std::string> notes;
  if (!edited.root()["muscles"]) return notes;
  const BodyPoses poses1(edited.bodyFrames(edited_model.skeleton())), poses0(base.bodyFrames(base_model.skeleton()));
  for (std::size_t m = 0; m < edited.root()["muscles"].size(); ++m) {
    YAML::Node path1 = edited.root()["muscles"][m]["path"];
    const YAML::Node path0 = base.root()["muscles"][m]["path"];
    const std::string seg = edited.root()["muscles"][m]["name"].as<std::string>();
    // The reader keeps the file's order: muscle m is segment m.
    const PathDefinition& def1 = edited_model.segment(static_cast<int>(m)).path;
    const PathDefinition& def0 = base_model.segment(static_cast<int>(m)).path;
    for (std::size_t e = 1; e + 1 < path1.size(); ++e) {
      const std::vector<ObstacleSolid> solids1 = obstacleSolids(def1.elements[e], poses1);
      const std::vector<ObstacleSolid> solids0 = obstacleSolids(def0.elements[e], poses0);
      if (solids1.empty()) continue;  // a fixed point
      const auto a1 = fixedPoint(edited, path1[e - 1]), b1 = fixedPoint(edited, path1[e + 1]);
      const auto a0 = fixedPoint(base, path0[e - 1]), b0 = fixedPoint(base, path0[e + 1]);
      if (!a1 || !b1 || !a0 || !b0) continue;  // a point given as a landmark name: not checked
      const bool parts = solids1.size() > 1;   // a double cylinder: each part has its own map
      for (std::size_t k = 0; k < solids1.size(); ++k) {
        double cut = 0.0;
        for (const auto& [p0, p1] : {std::pair{*a0, *a1}, std::pair{*b0, *b1}}) {
          const double want = std::min(solids0[k].surfaceDistance(p0), kMinClearance_m);
          cut = std::max(cut, want - solids1[k].surfaceDistance(p1));
        }
        if (cut <= 1e-12) continue;
        const std::string kind = toString(solids1[k].shape);
        const char* part = schema::kCylinderParts.at(static_cast<std::size_t>(solids1[k].part));
        YAML::Node o1 = parts ? path1[e][part] : path1[e];
        const double d = o1[schema::kDiameter].as<double>();
        const double r = std::abs(d) / 2.0 - cut;
        if (!(r > 0.0))
          throw std::runtime_error("the " + kind + " of " + seg + " cannot keep its path's points outside");
        o1[schema::kDiameter] = (d < 0.0 ? -2.0 : 2.0) * r;
        std::ostringstream n;
        n << seg << " " << kind << (parts ? std::string(" (") + part + ")" : "") << " radius reduced by " << cut * 1e3
          << " mm to keep its path's fixed points outside";
        notes.push_back(n.str());
      }
    }
  }
  return notes;
}

}  // namespace girdle::variants
