// A synthetic sharing problem with the structure and size of the Quental 2012 shoulder
// (7 bodies → 42 velocity coordinates, 33 multipliers, 37 muscle segments), for tests and
// benchmarks that must not depend on the full model.
//
// Structure. Bodies 0 … 6 play thorax, rib cage, clavicle, scapula, humerus, ulna, radius.
// Constraint rows (k = 33, in this order): weld ground–thorax (6), weld thorax–rib cage (6),
// SC thorax–clavicle (3), AC clavicle–scapula (3), GH scapula–humerus (3, multiplier
// offset 18, humerus = body B so σ = +1), HU humerus–ulna (5), RU ulna–radius (5), and the
// two scapulothoracic points rib cage–scapula (1 each, rows 31, 32). The blocks have the
// shape of the real ones (±I on the translational columns of spherical joints, lever arms
// of a few cm on the rotational ones) with random, smoothly time-varying values. Each
// muscle pulls between two bodies along a random line (unit tension: ∓d and lever-arm
// moments). A reference solution (a*, λ*) — activations in [0, 0.3], λ*_GH inside the
// stability polygon, λ*_ST < 0 — fixes the applied forces g so that every frame is
// feasible with all the stability constraints on. The optimal solution differs from a*.
#pragma once

#include <Eigen/Core>

#include "optim/sharing_problem.hpp"

namespace girdle {

struct SyntheticSharingSpec {
  int frames = 141;
  double duration_s = 7.0;
  int muscles = 37;
  bool glenohumeral_stability = true;
  bool scapulothoracic_compression = true;
  bool reserves = false;            ///< one reserve per velocity coordinate
  double reserve_weight = 1e3;      ///< J per unit u² (strength 1 N or N·m)
  unsigned seed = 1;
};

struct SyntheticSharingProblem {
  SharingProblem problem;
  Eigen::MatrixXd reference_activations;  ///< a* (m × frames): feasible
  Eigen::MatrixXd reference_multipliers;  ///< λ* (k × frames)
  int gh_multiplier_offset = 18;
  int st_rows[2] = {31, 32};
};

SyntheticSharingProblem makeSyntheticSharingProblem(const SyntheticSharingSpec& spec = {});

}  // namespace girdle
