#include "variants/anthropometric_scaling.hpp"

#include <stdexcept>

#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"

namespace girdle::variants {

namespace {
// Seed 002, Table I (m, with H in m).
constexpr double kUpperArmSlope = 0.211, kUpperArmOffset = -0.0642;
constexpr double kLowerArmSlope = 0.1203, kLowerArmOffset = -0.0646;
double upperArm(double H) { return kUpperArmSlope * H + kUpperArmOffset; }
double lowerArm(double H) { return kLowerArmSlope * H + kLowerArmOffset; }
}  // namespace

double BodyScaleFactors::lengthFactor(const std::string& body) const {
  if (const auto it = per_body.find(body); it != per_body.end()) return it->second;
  if (body == "Humerus") return upper_arm;
  if (body == "Ulna" || body == "Radius") return lower_arm;
  return trunk;
}

double referenceHeight(const ModelDocument& doc) {
  if (!doc.hasLandmark("Humerus", "GH") || !doc.hasLandmark("Humerus", "HUC"))
    throw std::runtime_error("model " + doc.sourceName() +
                             " has no landmarks Humerus/GH and Humerus/HUC to measure the humerus length");
  const double L = (doc.landmark("Humerus", "GH") - doc.landmark("Humerus", "HUC")).norm();
  return (L - kUpperArmOffset) / kUpperArmSlope;
}

BodyScaleFactors scaleFactors(const ModelDocument& doc, double H, double k) {
  BodyScaleFactors f;
  f.reference_height_m = referenceHeight(doc);
  f.height_m = H;
  f.mass_factor = k;
  f.trunk = H / f.reference_height_m;
  f.upper_arm = upperArm(H) / upperArm(f.reference_height_m);
  f.lower_arm = lowerArm(H) / lowerArm(f.reference_height_m);
  return f;
}

void scaleDocument(ModelDocument& doc, const BodyScaleFactors& f) {
  for (YAML::Node b : doc.root()["bodies"]) {
    const std::string name = b["name"].as<std::string>();
    const double s = f.lengthFactor(name);
    b["mass_kg"] = b["mass_kg"].as<double>() * f.mass_factor;
    const double ki = f.mass_factor * s * s;
    YAML::Node in = b["inertia"];
    if (in["principal"]) {
      writeVec3(in["principal"], ki * readVec3(in["principal"]));
    } else if (in["matrix"]) {
      for (YAML::Node row : in["matrix"]) writeVec3(row, ki * readVec3(row));
    }
  }
  doc.forEachPoint([&](const std::string& body, Vec3& p) { p *= f.lengthFactor(body); });
  doc.forEachObstacle(
      [&](const std::string&, const std::string& body, Vec3&, double& r) { r *= f.lengthFactor(body); });
  if (doc.root()["contacts"])
    for (YAML::Node c : doc.root()["contacts"])
      if (c["ellipsoid"])
        writeVec3(c["ellipsoid"]["semi_axes_m"],
                  f.lengthFactor(c["ellipsoid_body"].as<std::string>()) * readVec3(c["ellipsoid"]["semi_axes_m"]));
}

std::vector<double> referencePathLengths(const MusculoskeletalModel& model) {
  Workspace ws(model.skeleton());
  setPositions(model.skeleton(), ws, model.skeleton().referencePositions());
  std::vector<PathState> states;
  evaluateMusclePaths(model, ws.frames, states);
  std::vector<double> L;
  for (const PathState& s : states) L.push_back(s.length);
  return L;
}

MusculoskeletalModel rescaleMuscleLengths(const MusculoskeletalModel& base, const MusculoskeletalModel& scaled) {
  const std::vector<double> L0 = referencePathLengths(base), L1 = referencePathLengths(scaled);
  std::vector<MuscleSegment> segs = scaled.segments();
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const double r = L1[i] / L0[i];
    MuscleParameters& p = segs[i].parameters;
    p.optimal_fibre_length *= r;
    p.tendon_slack_length *= r;
    p.volume *= r;
  }
  return MusculoskeletalModel(scaled.skeleton(), std::move(segs));
}

}  // namespace girdle::variants
