// Small sharing problems shared by the optim tests.
#pragma once

#include <string>
#include <vector>

#include "optim/sharing_problem.hpp"

namespace girdle::test {

/// One velocity coordinate (a joint angle), no multipliers, one frame per entry of e
/// (Δt apart), muscles with strengths C_i (N) and moment arms r_i (Q_i = r_i, N·m per N).
/// The equation −Σ a_i C_i r_i = e_t asks for the joint moment −e_t. Objective and coupling
/// are the problem's defaults.
inline SharingProblem oneDofProblem(const std::vector<double>& C, const std::vector<double>& r,
                                    const std::vector<double>& e, double dt) {
  SharingProblem p;
  const int m = static_cast<int>(C.size());
  for (int i = 0; i < m; ++i) {
    SharingMuscle mu;
    mu.name = "M" + std::to_string(i);
    mu.pcsa = C[i] / 0.33e6;
    mu.volume = mu.pcsa * 0.1;
    p.muscles.push_back(mu);
  }
  p.coordinate_labels = {"elbow"};
  for (std::size_t t = 0; t < e.size(); ++t) {
    SharingFrame f;
    f.time_s = dt * static_cast<double>(t);
    f.constraint_jacobian.resize(0, 1);
    f.inertial_force = Eigen::VectorXd::Zero(1);
    f.applied_force = Eigen::VectorXd::Constant(1, e[t]);
    f.unit_tension_force.resize(1, m);
    for (int i = 0; i < m; ++i) f.unit_tension_force.insert(0, i) = r[i];
    f.active_tendon_coefficient = Eigen::Map<const Eigen::VectorXd>(C.data(), m);
    f.passive_tendon_force = Eigen::VectorXd::Zero(m);
    p.frames.push_back(f);
  }
  return p;
}

}  // namespace girdle::test
