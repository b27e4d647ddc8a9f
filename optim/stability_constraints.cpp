#include "optim/stability_constraints.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace girdle {

int addGlenohumeralStability(SharingFrame& frame, int muscle_count, const GlenohumeralStabilitySpec& spec) {
  const int k = static_cast<int>(frame.constraint_jacobian.rows());
  if (spec.multiplier_offset < 0 || spec.multiplier_offset + 3 > k)
    throw SharingProblemError("glenohumeral stability '" + spec.name + "': multiplier offset " +
                              std::to_string(spec.multiplier_offset) +
                              " leaves no room for 3 multipliers (k = " + std::to_string(k) + ")");
  if (spec.reaction_sign != 1.0 && spec.reaction_sign != -1.0)
    throw SharingProblemError("glenohumeral stability '" + spec.name + "': reaction_sign must be +1 or -1");
  if (!(spec.min_compression_N >= 0.0 && std::isfinite(spec.min_compression_N)))
    throw SharingProblemError("glenohumeral stability '" + spec.name + "': min_compression_N must be finite and >= 0");
  GlenoidFrame g;
  try {
    g = spec.glenoid.orthonormalised();
  } catch (const std::invalid_argument& e) {
    throw SharingProblemError("glenohumeral stability '" + spec.name + "': " + e.what());
  }
  const Vec3 e90 = g.ninetyDirection_G();
  const double sigma = spec.reaction_sign;
  const int c0 = muscle_count + spec.multiplier_offset;
  const std::array<int, 3> cols = {c0, c0 + 1, c0 + 2};
  int first = -1;
  for (int d = 0; d < 8; ++d) {
    const Eigen::Vector2d& t2 = spec.polygon.edgeNormal(d);
    const Vec3 tau = t2.x() * g.zero_direction_G + t2.y() * e90;
    const Vec3 row = -sigma * (tau + spec.polygon.edgeDistance(d) * g.normal_G);
    const std::array<double, 3> vals = {row.x(), row.y(), row.z()};
    const int idx = frame.inequalities.addRow(
        cols, vals, 0.0, InequalityKind::kGlenohumeralStability,
        spec.name + " stability edge " + std::to_string(45 * d) + "-" + std::to_string(45 * (d + 1)) + " deg");
    if (first < 0) first = idx;
  }
  const Vec3 row = -sigma * g.normal_G;
  const std::array<double, 3> vals = {row.x(), row.y(), row.z()};
  frame.inequalities.addRow(cols, vals, -spec.min_compression_N, InequalityKind::kGlenohumeralCompression,
                            spec.name + " compression");
  GlenohumeralStabilitySpec stored = spec;
  stored.glenoid = g;
  frame.glenohumeral.push_back(stored);
  return first;
}

namespace {
/// Gives the frame both multiplier bound vectors (free where nothing bounds them yet).
void ensureMultiplierBounds(SharingFrame& frame) {
  const Eigen::Index k = frame.constraint_jacobian.rows();
  if (frame.multiplier_upper.size() != k) frame.multiplier_upper = Eigen::VectorXd::Constant(k, kUnbounded);
  if (frame.multiplier_lower.size() != k) frame.multiplier_lower = Eigen::VectorXd::Constant(k, -kUnbounded);
}
}  // namespace

void addScapulothoracicCompression(SharingFrame& frame, const ScapulothoracicContactSpec& spec) {
  const int k = static_cast<int>(frame.constraint_jacobian.rows());
  if (spec.multiplier_row < 0 || spec.multiplier_row >= k)
    throw SharingProblemError("scapulothoracic compression '" + spec.name + "': multiplier row " +
                              std::to_string(spec.multiplier_row) + " out of range (k = " + std::to_string(k) + ")");
  if (!(spec.force_per_unit_multiplier > 0.0 && std::isfinite(spec.force_per_unit_multiplier)))
    throw SharingProblemError("scapulothoracic compression '" + spec.name + "': force_per_unit_multiplier must be > 0");
  if (!(spec.min_compression_N >= 0.0 && std::isfinite(spec.min_compression_N)))
    throw SharingProblemError("scapulothoracic compression '" + spec.name +
                              "': min_compression_N must be finite and >= 0");
  ensureMultiplierBounds(frame);
  const double bound = -spec.min_compression_N / spec.force_per_unit_multiplier;
  double& up = frame.multiplier_upper[spec.multiplier_row];
  up = std::min(up, bound);
  frame.scapulothoracic.push_back(spec);
}

void addLigamentTension(SharingFrame& frame, int multiplier_row) {
  const int k = static_cast<int>(frame.constraint_jacobian.rows());
  if (multiplier_row < 0 || multiplier_row >= k)
    throw SharingProblemError("ligament tension: multiplier row " + std::to_string(multiplier_row) +
                              " out of range (k = " + std::to_string(k) + ")");
  ensureMultiplierBounds(frame);
  double& lo = frame.multiplier_lower[multiplier_row];
  lo = std::max(lo, 0.0);
}

}  // namespace girdle
