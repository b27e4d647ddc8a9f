#include "variants/variant_compare.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "io/csv.hpp"
#include "io/output_file.hpp"
#include "motion/motion_file.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"
#include "variants/anthropometric_scaling.hpp"

namespace girdle::variants {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::MatrixXd lengthsAlong(const MusculoskeletalModel& model, const motion::Motion& mot) {
  Workspace ws(model.skeleton());
  std::vector<PathState> states;
  Eigen::MatrixXd L(model.segmentCount(), mot.frames());
  for (int k = 0; k < mot.frames(); ++k) {
    setPositions(model.skeleton(), ws, mot.q.col(k));
    evaluateMusclePaths(model, ws.frames, states);
    for (int i = 0; i < model.segmentCount(); ++i) L(i, k) = states[i].length;
  }
  return L;
}

Eigen::VectorXd elevationOf(const motion::Motion& m) {
  if (m.angles.rows() <= motion::kHumerusElevation || m.angles.cols() != m.frames()) return {};
  return m.angles.row(motion::kHumerusElevation).transpose();
}

int nearestFrame(const Eigen::VectorXd& elevation_deg, double target) {
  if (elevation_deg.size() == 0 || target < elevation_deg.minCoeff() - 1.0 || target > elevation_deg.maxCoeff() + 1.0)
    return -1;
  Eigen::Index k = 0;
  (elevation_deg.array() - target).abs().minCoeff(&k);
  return static_cast<int>(k);
}

double mean(const Eigen::MatrixXd& m, int row) {
  double s = 0.0;
  int n = 0;
  for (Eigen::Index k = 0; k < m.cols(); ++k)
    if (std::isfinite(m(row, k))) s += m(row, k), ++n;
  return n ? s / n : kNaN;
}

}  // namespace

Eigen::MatrixXd elevationMomentArms(const Eigen::MatrixXd& L, const Eigen::VectorXd& th) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Constant(L.rows(), L.cols(), kNaN);
  const Eigen::Index n = L.cols();
  if (th.size() != n || n < 2) return r;
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index a = k == 0 ? 0 : k - 1, b = k == n - 1 ? n - 1 : k + 1;
    const double d = th[b] - th[a];
    if (std::abs(d) < 1e-9) continue;  // no elevation between the frames: undefined
    r.col(k) = -(L.col(b) - L.col(a)) / d;
  }
  return r;
}

PathComparison comparePaths(const MusculoskeletalModel& base, const MusculoskeletalModel& variant,
                            const std::string& motion_name, const motion::AbductionOptions& abduction,
                            const motion::Motion& variant_motion) {
  return comparePaths(base, variant,
                      motion_name == "abduction" ? motion::generateAbduction(base.skeleton(), abduction)
                                                 : motion::readMotion(motion_name, base.skeleton()),
                      variant_motion);
}

PathComparison comparePaths(const MusculoskeletalModel& base, const MusculoskeletalModel& variant,
                            motion::Motion base_motion, const motion::Motion& variant_motion) {
  if (base.segmentCount() != variant.segmentCount())
    throw std::invalid_argument("variant comparison: the models have different segment counts");
  // The solve may have left frames out (a time range, unassembled frames): the same times.
  if (base_motion.frames() != variant_motion.frames()) {
    std::vector<int> keep;
    for (int k = 0, j = 0; k < variant_motion.frames(); ++k) {
      while (j < base_motion.frames() && base_motion.time[j] < variant_motion.time[k] - 1e-12) ++j;
      if (j < base_motion.frames() && std::abs(base_motion.time[j] - variant_motion.time[k]) <= 1e-12)
        keep.push_back(j);
    }
    if (static_cast<int>(keep.size()) != variant_motion.frames())
      throw std::invalid_argument("variant comparison: the base motion lacks some of the variant motion's frame times");
    base_motion = base_motion.selectFrames(keep);
  }
  PathComparison c;
  for (const MuscleSegment& s : variant.segments()) c.segments.push_back(s.name), c.muscles.push_back(s.muscle);
  c.length_base = lengthsAlong(base, base_motion);
  c.length_variant = lengthsAlong(variant, variant_motion);
  const std::vector<double> rb = referencePathLengths(base), rv = referencePathLengths(variant);
  c.reference_length_base = Eigen::Map<const Eigen::VectorXd>(rb.data(), static_cast<Eigen::Index>(rb.size()));
  c.reference_length_variant = Eigen::Map<const Eigen::VectorXd>(rv.data(), static_cast<Eigen::Index>(rv.size()));
  const Eigen::VectorXd eb = elevationOf(base_motion), ev = elevationOf(variant_motion);
  c.has_moment_arms = eb.size() > 0 && ev.size() > 0;
  if (c.has_moment_arms) {
    c.elevation_deg = ev * 180.0 / std::numbers::pi;
    c.arm_base = elevationMomentArms(c.length_base, eb);
    c.arm_variant = elevationMomentArms(c.length_variant, ev);
  } else {
    c.elevation_deg = Eigen::VectorXd::Constant(variant_motion.frames(), kNaN);
    c.arm_base = c.arm_variant = Eigen::MatrixXd::Constant(c.length_base.rows(), c.length_base.cols(), kNaN);
  }
  return c;
}

void writePathComparison(const PathComparison& c, const std::filesystem::path& csv) {
  CsvWriter f(significantDigits(6));
  for (const char* label : {"segment", "muscle", "ref_length_base_mm", "ref_length_variant_mm", "ref_length_change_mm",
                            "mean_length_base_mm", "mean_length_variant_mm", "mean_length_change_mm",
                            "mean_arm_base_mm", "mean_arm_variant_mm", "mean_arm_change_mm"})
    f.field(label);
  const double at[] = {30.0, 60.0, 90.0};
  for (double e : at) {
    const std::string deg = formatNumber(e, significantDigits(6));
    f.field("arm_" + deg + "deg_base_mm").field("arm_" + deg + "deg_variant_mm");
  }
  f.endRecord();
  for (std::size_t i = 0; i < c.segments.size(); ++i) {
    const int r = static_cast<int>(i);
    const double lb = mean(c.length_base, r), lv = mean(c.length_variant, r);
    const double ab = mean(c.arm_base, r), av = mean(c.arm_variant, r);
    f.field(c.segments[i]).field(c.muscles[i]);
    for (double v : {c.reference_length_base[r], c.reference_length_variant[r],
                     c.reference_length_variant[r] - c.reference_length_base[r], lb, lv, lv - lb, ab, av, av - ab})
      f.field(1e3 * v);
    for (double e : at) {
      const int k = nearestFrame(c.elevation_deg, e);
      if (k < 0)
        f.field("nan").field("nan");
      else
        f.field(1e3 * c.arm_base(r, k)).field(1e3 * c.arm_variant(r, k));
    }
    f.endRecord();
  }
  writeFileAtomically(csv, f.text());
}

nlohmann::json pathComparisonSummary(const PathComparison& c) {
  nlohmann::json j;
  j["file"] = "variant_paths.csv";
  j["moment_arms"] =
      c.has_moment_arms ? "elevation moment arm -dL/d(elevation), mm" : "not available (no joint angles)";
  nlohmann::json seg = nlohmann::json::object();
  for (std::size_t i = 0; i < c.segments.size(); ++i) {
    const int r = static_cast<int>(i);
    const double ab = mean(c.arm_base, r), av = mean(c.arm_variant, r);
    seg[c.segments[i]] = {{"mean_length_change_mm", 1e3 * (mean(c.length_variant, r) - mean(c.length_base, r))},
                          {"mean_arm_base_mm", std::isfinite(ab) ? nlohmann::json(1e3 * ab) : nlohmann::json()},
                          {"mean_arm_variant_mm", std::isfinite(av) ? nlohmann::json(1e3 * av) : nlohmann::json()}};
  }
  j["segments"] = seg;
  return j;
}

}  // namespace girdle::variants
