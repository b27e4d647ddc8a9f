// The working-range rule of the Quental model's muscle parameters (models/quental2012/README.md
// §6, rule 3 and its window step): over the motions a muscle must serve, its normalised fibre
// length l̃ (rigid tendon, constant-width pennation, muscles/muscle_state.hpp) stays within
// [0.65, 1.1]. Given L0, LTs, the pennation α0 and the path's length range [Lmin, Lmax]:
//   1. inside the window: nothing changes;
//   2. else the tendon takes up or gives back the length that puts the violated end on its
//      bound (L0 unchanged), if then both ends are inside and LTs ≥ 0;
//   3. else (the range is wider than the window) L0 grows by 2 % and LTs shrinks by as much
//      along the tendon (× cos α0, so that l̃ at the reference length is kept; LTs ≥ 0), and
//      the rule starts again at 1, at most 60 times;
//   4. if 60 steps do not fit the range (a path whose length changes by more than the window's
//      ratio 1.1/0.65 over the motions), the rule is undone and only the upper bound is
//      enforced: the tendon shift that puts l̃ = 1.1 at the longest length (then L0 steps with
//      LTs at zero if needed). The muscle then acts over most of the range with no passive
//      force at its long end, instead of being lengthened into a muscle that cannot act.
// This is the same rule scripts/make_quental2012_model.py applies to the built-in model; a
// personalised model applies it over the subject's own motion.
#pragma once

#include <string>

#include "muscles/muscle_parameters.hpp"

namespace girdle {

struct WorkingRange {
  double low = 0.65, high = 1.1;
};

/// l̃ of a path of length L (0 if the tendon is slack).
double rigidTendonFibreLength(double L, double L0, double LTs, double pennation_rad);

struct WorkingRangeChange {
  bool changed = false;
  int steps = 0;  // 2 % steps of rule 3
  double lo_before = 0.0, hi_before = 0.0, lo_after = 0.0, hi_after = 0.0;
  bool reached = true;      // false: still outside after 60 steps
  bool upper_only = false;  // then: only the upper bound enforced (below)
};

/// Applies the rule to `p` (L0, LTs and volume = PCSA·L0 change).
WorkingRangeChange applyWorkingRange(MuscleParameters& p, double L_min, double L_max, const WorkingRange& window = {});

}  // namespace girdle
