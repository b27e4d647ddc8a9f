// Post-processing of a sharing solution: muscle forces, equation residuals, reserve use,
// the GH stability margin and the ST contact forces, per frame. Free functions on the
// problem and its solution; the reactions of every joint in its own frames need the model
// (multibody/reactions.hpp) and are computed by the model-level layer from the multipliers.
//
// Units: N, N·m; ratios dimensionless; angles in degrees where named _deg.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "optim/sharing_problem.hpp"
#include "optim/sharing_solver.hpp"

namespace girdle {

/// Tendon and fibre forces, m × frames (N).
struct MuscleForceSeries {
  Eigen::MatrixXd active_tendon;   ///< a C
  Eigen::MatrixXd passive_tendon;  ///< P
  Eigen::MatrixXd tendon;          ///< a C + P: the musculotendon tension
  Eigen::MatrixXd contractile;     ///< a K: the contractile-element (active fibre) force
};
MuscleForceSeries muscleForces(const SharingProblem& problem, const SharingSolution& solution);

/// Equation residuals, n_v × frames (N, N·m).
Eigen::MatrixXd equationResiduals(const SharingProblem& problem, const SharingSolution& solution);

/// Reserve generalised-force magnitudes S_j u_j, r × frames (N or N·m).
Eigen::MatrixXd reserveForces(const SharingProblem& problem, const SharingSolution& solution);

/// GH state of every recorded GH spec: [frame][spec].
std::vector<std::vector<GlenohumeralState>> glenohumeralStates(const SharingProblem& problem,
                                                               const SharingSolution& solution);

/// ST compression (N) of every recorded ST contact: [frame][contact].
std::vector<std::vector<double>> scapulothoracicCompressions(const SharingProblem& problem,
                                                             const SharingSolution& solution);

/// The objective of frame t at the solution (its own terms; the smoothness term of the
/// interval (t−1, t) is counted at t).
double frameObjective(const SharingProblem& problem, const SharingSolution& solution, int frame);

/// Summary numbers over all frames.
struct SharingSummary {
  double max_equation_residual = 0.0;           ///< N or N·m
  double min_gh_stability_margin = kUnbounded;  ///< ratio units (+∞ without GH specs)
  double max_gh_utilisation = 0.0;
  double min_st_compression_N = kUnbounded;  ///< (+∞ without ST specs)
  double max_reserve = 0.0;                  ///< max |u|
  Eigen::VectorXd peak_tendon_force_N;       ///< per muscle
};
SharingSummary summarise(const SharingProblem& problem, const SharingSolution& solution);

}  // namespace girdle
