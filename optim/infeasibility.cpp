#include "optim/infeasibility.hpp"

namespace girdle {

const char* toString(InfeasibilityCause c) {
  switch (c) {
    case InfeasibilityCause::kGlenohumeralStability: return "gh_stability";
    case InfeasibilityCause::kScapulothoracicCompression: return "st_compression";
    case InfeasibilityCause::kStabilityAndCompression: return "gh_stability_and_st_compression";
    case InfeasibilityCause::kUnbalanced: return "unbalanced";
  }
  return "unknown";
}

const char* explanation(InfeasibilityCause c) {
  switch (c) {
    case InfeasibilityCause::kGlenohumeralStability:
      return "no muscle forces within their bounds keep the GH force inside the glenoid's stability region "
             "(the frames solve without that constraint; reserve moments cannot redirect a joint force)";
    case InfeasibilityCause::kScapulothoracicCompression:
      return "no muscle forces within their bounds keep the scapula pressed on the rib cage (the frames solve "
             "without that constraint)";
    case InfeasibilityCause::kStabilityAndCompression:
      return "the GH stability and the ST compression cannot hold together (the frames solve only without both)";
    case InfeasibilityCause::kUnbalanced:
      return "the muscles and reserves cannot balance the equations of motion even without the stability and "
             "compression constraints";
  }
  return "";
}

namespace {

/// Frame t alone, without coupling, and with the GH rows and/or the ST bounds left out.
SharingProblem relaxedFrame(const SharingProblem& p, int t, bool keep_gh, bool keep_st) {
  SharingProblem one = p;
  one.frames.assign(1, p.frames[t]);
  one.coupling.activation_dynamics = false;
  one.coupling.smoothness_weight = 0.0;
  SharingFrame& f = one.frames[0];
  if (!keep_gh) {
    FrameInequalities kept;
    const FrameInequalities& all = p.frames[t].inequalities;
    for (int q = 0; q < all.rows(); ++q)
      if (all.kind(q) == InequalityKind::kUser)
        kept.addRow(all.columns(q), all.values(q), all.upper(q), all.kind(q), all.label(q));
    f.inequalities = std::move(kept);
    f.glenohumeral.clear();
  }
  if (!keep_st) {
    // The contacts' own multipliers only (a tension-only ligament keeps its bound).
    for (const ScapulothoracicContactSpec& c : f.scapulothoracic) {
      if (f.multiplier_lower.size() > c.multiplier_row) f.multiplier_lower[c.multiplier_row] = -kUnbounded;
      if (f.multiplier_upper.size() > c.multiplier_row) f.multiplier_upper[c.multiplier_row] = kUnbounded;
    }
    f.scapulothoracic.clear();
  }
  return one;
}

}  // namespace

std::map<InfeasibilityCause, std::vector<int>> framesByCause(const std::vector<FrameInfeasibility>& diagnosed) {
  std::map<InfeasibilityCause, std::vector<int>> by_cause;
  for (const FrameInfeasibility& d : diagnosed) by_cause[d.cause].push_back(d.frame);
  return by_cause;
}

std::vector<FrameInfeasibility> diagnoseInfeasibleFrames(const SharingProblem& p, const SharingSolution& s,
                                                         const SolverOptions& options) {
  SolverOptions o = options;
  o.mode = SharingMode::kPerFrame;
  o.progress = nullptr;
  o.per_frame_fallback = false;
  o.refine_reserves = false;
  const struct {
    bool keep_gh, keep_st;
    InfeasibilityCause cause;
  } relaxations[] = {{false, true, InfeasibilityCause::kGlenohumeralStability},
                     {true, false, InfeasibilityCause::kScapulothoracicCompression},
                     {false, false, InfeasibilityCause::kStabilityAndCompression}};
  std::vector<FrameInfeasibility> out;
  for (int t = 0; t < static_cast<int>(s.frames.size()); ++t) {
    if (s.frames[t].status != SolveStatus::kInfeasible) continue;
    FrameInfeasibility d{t, InfeasibilityCause::kUnbalanced};
    for (const auto& r : relaxations) {
      const SharingSolution relaxed = solveSharing(relaxedFrame(p, t, r.keep_gh, r.keep_st), o);
      if (relaxed.status == SolveStatus::kOptimal || relaxed.status == SolveStatus::kAcceptable) {
        d.cause = r.cause;
        break;
      }
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace girdle
