#include "optim/sharing_problem.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace girdle {

namespace {

[[noreturn]] void fail(int frame, const std::string& field, const std::string& problem) {
  std::ostringstream os;
  if (frame >= 0)
    os << "sharing problem, frame " << frame << ", field '" << field << "': " << problem;
  else
    os << "sharing problem, field '" << field << "': " << problem;
  throw SharingProblemError(os.str());
}

std::string sizeText(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + " x " + std::to_string(cols);
}

/// The generalised force of reserve j at frame t for unit u: S_j d_j (n_v).
Eigen::VectorXd reserveGeneralisedForce(const SharingProblem& p, int t, int j) {
  const ReserveActuator& ra = p.reserves.at(j);
  const int nv = p.coordinateCount();
  Eigen::VectorXd d = Eigen::VectorXd::Zero(nv);
  if (ra.coordinate >= 0)
    d[ra.coordinate] = 1.0;
  else
    d = p.frames.at(t).reserve_directions.col(j);
  return ra.strength * d;
}

}  // namespace

SharingMuscle sharingMuscle(const MuscleParameters& p) {
  SharingMuscle m;
  m.name = p.name;
  m.min_activation = p.min_activation;
  m.max_activation = p.max_activation;
  m.pcsa = p.pcsa;
  m.volume = p.volume;
  m.activation_time_constant = p.activation_time_constant;
  m.deactivation_time_constant = p.deactivation_time_constant;
  return m;
}

int FrameInequalities::addRow(std::span<const int> columns, std::span<const double> values, double upper,
                              InequalityKind kind, std::string label) {
  if (columns.size() != values.size())
    throw SharingProblemError("inequality row '" + label + "': " + std::to_string(columns.size()) + " columns but " +
                              std::to_string(values.size()) + " values");
  if (std::isnan(upper)) throw SharingProblemError("inequality row '" + label + "': upper bound is NaN");
  std::vector<std::pair<int, double>> entries;
  entries.reserve(columns.size());
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (columns[j] < 0) throw SharingProblemError("inequality row '" + label + "': negative column");
    if (!std::isfinite(values[j])) throw SharingProblemError("inequality row '" + label + "': non-finite coefficient");
    entries.emplace_back(columns[j], values[j]);
  }
  std::sort(entries.begin(), entries.end());
  for (std::size_t j = 0; j < entries.size(); ++j) {
    if (!cols_.empty() && static_cast<int>(cols_.size()) > start_.back() && cols_.back() == entries[j].first) {
      vals_.back() += entries[j].second;
    } else {
      cols_.push_back(entries[j].first);
      vals_.push_back(entries[j].second);
    }
  }
  start_.push_back(static_cast<int>(cols_.size()));
  upper_.push_back(upper);
  kinds_.push_back(kind);
  labels_.push_back(std::move(label));
  return rows() - 1;
}

std::span<const int> FrameInequalities::columns(int row) const {
  return {cols_.data() + start_.at(row), static_cast<std::size_t>(start_.at(row + 1) - start_.at(row))};
}

std::span<const double> FrameInequalities::values(int row) const {
  return {vals_.data() + start_.at(row), static_cast<std::size_t>(start_.at(row + 1) - start_.at(row))};
}

std::string coordinateLabel(const SharingProblem& p, int c) {
  if (c >= 0 && c < static_cast<int>(p.coordinate_labels.size())) return p.coordinate_labels[c];
  std::string label(1, 'q');
  label.append(std::to_string(c));
  return label;
}

int SharingProblem::coordinateCount() const {
  return frames.empty() ? 0 : static_cast<int>(frames.front().constraint_jacobian.cols());
}

int SharingProblem::multiplierCount() const {
  return frames.empty() ? 0 : static_cast<int>(frames.front().constraint_jacobian.rows());
}

namespace {

void validateMuscles(const SharingProblem& p) {
  const int m = p.muscleCount();
  for (int i = 0; i < m; ++i) {
    const SharingMuscle& mu = p.muscles[i];
    const std::string f = "muscles[" + std::to_string(i) + "] (" + mu.name + ")";
    if (!(std::isfinite(mu.min_activation) && std::isfinite(mu.max_activation) && mu.min_activation >= 0.0 &&
          mu.min_activation <= mu.max_activation))
      fail(-1, f,
           "activation bounds must satisfy 0 <= a_min <= a_max (got [" + std::to_string(mu.min_activation) + ", " +
               std::to_string(mu.max_activation) + "])");
    if (!(mu.activation_time_constant > 0.0 && mu.deactivation_time_constant > 0.0 &&
          std::isfinite(mu.activation_time_constant) && std::isfinite(mu.deactivation_time_constant)))
      fail(-1, f, "activation and deactivation time constants must be positive and finite");
    const ObjectiveKind kind = p.objective.kind;
    if ((kind == ObjectiveKind::kEnergy || kind == ObjectiveKind::kStressPower) &&
        !(mu.pcsa > 0.0 && std::isfinite(mu.pcsa)))
      fail(-1, f, "the objective needs a positive PCSA (got " + std::to_string(mu.pcsa) + " m^2)");
    if (kind == ObjectiveKind::kEnergy && !(mu.volume > 0.0 && std::isfinite(mu.volume)))
      fail(-1, f, "the energy objective needs a positive volume (got " + std::to_string(mu.volume) + " m^3)");
  }
}

void validateReserves(const SharingProblem& p) {
  const int r = p.reserveCount(), nv = p.coordinateCount();
  for (int j = 0; j < r; ++j) {
    const ReserveActuator& ra = p.reserves[j];
    const std::string f = "reserves[" + std::to_string(j) + "] (" + ra.name + ")";
    if (ra.coordinate < -1 || ra.coordinate >= nv) fail(-1, f, "coordinate out of range");
    if (!(ra.strength > 0.0 && std::isfinite(ra.strength))) fail(-1, f, "strength must be positive and finite");
    if (!(ra.weight > 0.0 && std::isfinite(ra.weight))) fail(-1, f, "weight must be positive and finite");
    if (!(ra.max_magnitude > 0.0)) fail(-1, f, "max_magnitude must be positive");
    if (std::isnan(ra.min_value) || std::isnan(ra.max_value) || !(ra.lower() <= ra.upper()))
      fail(-1, f, "min_value and max_value must leave an interval within |u| <= max_magnitude");
  }
}

void validateObjectiveAndLabels(const SharingProblem& p) {
  const int nv = p.coordinateCount(), k = p.multiplierCount();
  const SharingObjective& o = p.objective;
  if ((o.kind == ObjectiveKind::kActivationPower || o.kind == ObjectiveKind::kStressPower) &&
      !(o.exponent >= 1.0 && std::isfinite(o.exponent)))
    fail(-1, "objective.exponent", "p must be >= 1 for a convex objective (got " + std::to_string(o.exponent) + ")");
  if (o.kind == ObjectiveKind::kMinMaxActivation && !(o.minmax_regularisation >= 0.0))
    fail(-1, "objective.minmax_regularisation", "must be >= 0");
  if (!(o.multiplier_regularisation >= 0.0)) fail(-1, "objective.multiplier_regularisation", "must be >= 0");
  if (o.kind == ObjectiveKind::kStressPower && !(o.stress_reference_Pa > 0.0 && std::isfinite(o.stress_reference_Pa)))
    fail(-1, "objective.stress_reference_Pa", "must be positive and finite");
  if (o.energy_weights && !(o.energy_weights->c1 >= 0.0 && o.energy_weights->c2 >= 0.0 && o.energy_weights->c3 >= 0.0))
    fail(-1, "objective.energy_weights", "c1, c2, c3 must be >= 0");
  if (!(p.coupling.smoothness_weight >= 0.0)) fail(-1, "coupling.smoothness_weight", "must be >= 0");
  if (!p.coordinate_labels.empty() && static_cast<int>(p.coordinate_labels.size()) != nv)
    fail(-1, "coordinate_labels",
         "has " + std::to_string(p.coordinate_labels.size()) + " labels for " + std::to_string(nv) + " coordinates");
  if (!p.multiplier_labels.empty() && static_cast<int>(p.multiplier_labels.size()) != k)
    fail(-1, "multiplier_labels",
         "has " + std::to_string(p.multiplier_labels.size()) + " labels for " + std::to_string(k) + " multipliers");
}

/// Frame t's time and sizes against frame 0's and the problem's counts.
void validateFrameSizes(const SharingProblem& p, int t) {
  const int m = p.muscleCount(), nv = p.coordinateCount(), k = p.multiplierCount();
  const SharingFrame& f = p.frames[t];
  if (!std::isfinite(f.time_s)) fail(t, "time_s", "is not finite");
  if (t > 0 && !(f.time_s > p.frames[t - 1].time_s))
    fail(t, "time_s",
         "times must increase strictly (" + std::to_string(p.frames[t - 1].time_s) + " then " +
             std::to_string(f.time_s) + " s)");
  if (f.constraint_jacobian.rows() != k || f.constraint_jacobian.cols() != nv)
    fail(t, "constraint_jacobian",
         "is " + sizeText(f.constraint_jacobian.rows(), f.constraint_jacobian.cols()) + ", expected " +
             sizeText(k, nv) + " (as frame 0)");
  if (f.inertial_force.size() != nv)
    fail(t, "inertial_force", "size " + std::to_string(f.inertial_force.size()) + ", expected " + std::to_string(nv));
  if (f.applied_force.size() != nv)
    fail(t, "applied_force", "size " + std::to_string(f.applied_force.size()) + ", expected " + std::to_string(nv));
  if (f.unit_tension_force.rows() != nv || f.unit_tension_force.cols() != m)
    fail(t, "unit_tension_force",
         "is " + sizeText(f.unit_tension_force.rows(), f.unit_tension_force.cols()) + ", expected " + sizeText(nv, m));
  if (f.active_tendon_coefficient.size() != m)
    fail(t, "active_tendon_coefficient", "size must be the muscle count " + std::to_string(m));
  if (f.passive_tendon_force.size() != m)
    fail(t, "passive_tendon_force", "size must be the muscle count " + std::to_string(m));
  if (f.active_fibre_coefficient.size() != 0 && f.active_fibre_coefficient.size() != m)
    fail(t, "active_fibre_coefficient", "size must be 0 or the muscle count " + std::to_string(m));
}

/// Frame t's values (finite, signs, bounds, inequality columns) and the sizes of its
/// optional parts (reserve directions, multiplier bounds); its other sizes being right.
void validateFrameValues(const SharingProblem& p, int t) {
  const int m = p.muscleCount(), r = p.reserveCount(), nv = p.coordinateCount(), k = p.multiplierCount();
  const SharingFrame& f = p.frames[t];
  for (int i = 0; i < m; ++i) {
    if (!(f.active_tendon_coefficient[i] >= 0.0 && std::isfinite(f.active_tendon_coefficient[i])))
      fail(t, "active_tendon_coefficient[" + std::to_string(i) + "] (" + p.muscles[i].name + ")",
           "must be finite and >= 0 (a muscle cannot push)");
    if (f.active_fibre_coefficient.size() == m &&
        !(f.active_fibre_coefficient[i] >= 0.0 && std::isfinite(f.active_fibre_coefficient[i])))
      fail(t, "active_fibre_coefficient[" + std::to_string(i) + "] (" + p.muscles[i].name + ")",
           "must be finite and >= 0");
    if (!std::isfinite(f.passive_tendon_force[i]))
      fail(t, "passive_tendon_force[" + std::to_string(i) + "] (" + p.muscles[i].name + ")", "must be finite");
  }
  if (!f.inertial_force.allFinite()) fail(t, "inertial_force", "contains a non-finite value");
  if (!f.applied_force.allFinite()) fail(t, "applied_force", "contains a non-finite value");
  for (int c = 0; c < f.constraint_jacobian.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(f.constraint_jacobian, c); it; ++it)
      if (!std::isfinite(it.value())) fail(t, "constraint_jacobian", "contains a non-finite value");
  for (int c = 0; c < f.unit_tension_force.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(f.unit_tension_force, c); it; ++it)
      if (!std::isfinite(it.value()))
        fail(t, "unit_tension_force", "contains a non-finite value (muscle " + p.muscles[c].name + ")");
  const bool needs_directions =
      std::any_of(p.reserves.begin(), p.reserves.end(), [](const ReserveActuator& a) { return a.coordinate < 0; });
  if (needs_directions && (f.reserve_directions.rows() != nv || f.reserve_directions.cols() != r))
    fail(t, "reserve_directions",
         "is " + sizeText(f.reserve_directions.rows(), f.reserve_directions.cols()) + ", expected " + sizeText(nv, r) +
             " (a reserve has coordinate -1)");
  for (const auto* bounds : {&f.multiplier_lower, &f.multiplier_upper})
    if (bounds->size() != 0 && bounds->size() != k)
      fail(t, bounds == &f.multiplier_lower ? "multiplier_lower" : "multiplier_upper",
           "size must be 0 or " + std::to_string(k));
  if (f.multiplier_lower.size() == k && f.multiplier_upper.size() == k)
    for (int j = 0; j < k; ++j)
      if (!(f.multiplier_lower[j] <= f.multiplier_upper[j]))
        fail(t, "multiplier bounds", "lower > upper for multiplier " + std::to_string(j));
  for (const auto* bounds : {&f.reserve_lower, &f.reserve_upper})
    if (bounds->size() != 0 && bounds->size() != r)
      fail(t, bounds == &f.reserve_lower ? "reserve_lower" : "reserve_upper", "size must be 0 or " + std::to_string(r));
  for (int j = 0; j < r; ++j)
    if (!(reserveLower(p, f, j) <= reserveUpper(p, f, j)))
      fail(t, "reserve bounds", "lower > upper for reserve " + p.reserves[j].name);
  for (int row = 0; row < f.inequalities.rows(); ++row)
    for (int c : f.inequalities.columns(row))
      if (c >= m + k)
        fail(t, "inequalities",
             "row " + std::to_string(row) + " ('" + f.inequalities.label(row) + "') has column " + std::to_string(c) +
                 " beyond [a; lambda] (" + std::to_string(m + k) + ")");
}

}  // namespace

void validate(const SharingProblem& p) {
  if (p.frames.empty()) fail(-1, "frames", "there are no frames");
  if (p.coordinateCount() <= 0) fail(0, "constraint_jacobian", "has no columns (velocity coordinates)");
  validateMuscles(p);
  validateReserves(p);
  validateObjectiveAndLabels(p);
  for (int t = 0; t < p.frameCount(); ++t) {
    validateFrameSizes(p, t);
    validateFrameValues(p, t);
  }
}

EnergyCostWeights effectiveEnergyWeights(const SharingProblem& p) {
  if (p.objective.energy_weights) return *p.objective.energy_weights;
  double vbar = 0.0;
  for (const SharingMuscle& m : p.muscles) vbar += m.volume;
  if (!p.muscles.empty()) vbar /= static_cast<double>(p.muscles.size());
  return decidedEnergyCostWeights(vbar);
}

double reserveLower(const SharingProblem& p, const SharingFrame& f, int j) {
  const double own = p.reserves[j].lower();
  return f.reserve_lower.size() == p.reserveCount() ? std::max(own, f.reserve_lower[j]) : own;
}

double reserveUpper(const SharingProblem& p, const SharingFrame& f, int j) {
  const double own = p.reserves[j].upper();
  return f.reserve_upper.size() == p.reserveCount() ? std::min(own, f.reserve_upper[j]) : own;
}

Eigen::VectorXd equationRightHandSide(const SharingFrame& f) {
  Eigen::VectorXd e = f.applied_force - f.inertial_force;
  e += f.unit_tension_force * f.passive_tendon_force;
  return e;
}

Eigen::VectorXd equationResidual(const SharingProblem& p, int t, const Eigen::Ref<const Eigen::VectorXd>& a,
                                 const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                 const Eigen::Ref<const Eigen::VectorXd>& u) {
  const SharingFrame& f = p.frames.at(t);
  Eigen::VectorXd res = f.constraint_jacobian.transpose() * lambda;
  res -= f.unit_tension_force * a.cwiseProduct(f.active_tendon_coefficient);
  for (int j = 0; j < p.reserveCount(); ++j)
    if (u[j] != 0.0) res -= u[j] * reserveGeneralisedForce(p, t, j);
  res -= equationRightHandSide(f);
  return res;
}

ActivationStep activationStep(const SharingMuscle& mu, double dt, ActivationDiscretisation d) {
  ActivationStep s;
  if (d == ActivationDiscretisation::kForwardEuler) {
    s.activation = dt / mu.activation_time_constant;
    s.deactivation = dt / mu.deactivation_time_constant;
  } else {
    s.activation = -std::expm1(-dt / mu.activation_time_constant);
    s.deactivation = -std::expm1(-dt / mu.deactivation_time_constant);
  }
  return s;
}

void addCoordinateReserves(SharingProblem& p, double strength, double weight, const std::vector<int>& coordinates) {
  std::vector<int> rows = coordinates;
  if (rows.empty()) {
    rows.resize(p.coordinateCount());
    std::iota(rows.begin(), rows.end(), 0);
  }
  for (int c : rows) {
    ReserveActuator ra;
    ra.coordinate = c;
    ra.strength = strength;
    ra.weight = weight;
    ra.name = coordinateLabel(p, c);
    ra.name += "_reserve";
    p.reserves.push_back(ra);
  }
}

}  // namespace girdle
