#include "pipeline/solve_request.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "io/builtin_models.hpp"
#include "io/osim_reader.hpp"
#include "io/storage.hpp"
#include "motion/motion_file.hpp"
#include "motion/opensim_motion.hpp"
#include "pipeline/builtin_motions.hpp"
#include "pipeline/named_inputs.hpp"
#include "pipeline/nearest_name.hpp"

namespace girdle::pipeline {

namespace {

void applySetupFile(SolveRequest& r) {
  if (r.opensim_setup.empty()) return;
  const OpenSimSetup setup = readOpenSimSetup(r.opensim_setup);
  if (r.model.empty() && !setup.model_file.empty()) r.model = setup.model_file;
  if (r.motion.empty() && !setup.coordinates_file.empty()) r.motion = setup.coordinates_file;
  if (!isOsimFile(r.model))
    throw std::invalid_argument("--opensim-setup needs an OpenSim model (.osim); the model is " +
                                (r.model.empty() ? std::string("quental2012") : r.model));
}

void checkMotionName(const SolveRequest& r, bool osim) {
  if (osim || r.loaded_motion) return;
  const std::vector<std::string> solvable = solvableBuiltinMotions();
  if (isBuiltinMotion(r.motion) && std::find(solvable.begin(), solvable.end(), r.motion) == solvable.end())
    throw std::invalid_argument("--motion: '" + r.motion +
                                "' is a motion of `girdle paths` only (it has no accelerations); "
                                "solve's built-in motions: " +
                                joinNames(solvable));
  requireKnownMotion(r.motion, solvable);
}

/// An .osim model's motion: the OpenSim coordinates file prepared as OpenSim's tools do.
motion::Motion openSimMotion(const PreparedSolve& p) {
  const SolveRequest& r = p.request;
  if (r.motion == "abduction")
    throw std::invalid_argument(
        "--motion: an OpenSim model needs an OpenSim coordinates file (.mot or .sto), e.g. "
        "the inverse-kinematics result");
  motion::OpenSimMotionOptions mo;
  if (p.setup) {
    mo.lowpass_hz = p.setup->lowpass_hz;
    mo.initial_time = p.setup->initial_time;
    mo.final_time = p.setup->final_time;
  }
  if (r.lowpass_hz) mo.lowpass_hz = *r.lowpass_hz;
  if (r.time_range) {
    mo.initial_time = (*r.time_range)[0];
    mo.final_time = (*r.time_range)[1];
  }
  return motion::openSimCoordinateMotion(readOsimFile(r.model), readStorage(r.motion), mo, r.motion);
}

/// Keeps the frames inside the time range that can be solved: a frame whose pose could not be
/// assembled (status unassembled) is left out, named with its cause, and the rest is solved.
/// MotionError if nothing is left.
std::vector<DroppedFrame> keepSolvableFrames(motion::Motion& mot, const std::optional<std::array<double, 2>>& range,
                                             const std::string& source) {
  std::vector<DroppedFrame> dropped;
  std::vector<int> keep;
  for (int k = 0; k < mot.frames(); ++k) {
    const double t = mot.time[k];
    if (range && (t < (*range)[0] || t > (*range)[1])) {
      dropped.push_back({k, t, true, ""});
      continue;
    }
    if (!motion::isConsistent(mot.status[static_cast<std::size_t>(k)])) {
      std::string cause = "its pose could not be assembled";
      for (const motion::FrameIssue& i : mot.issues)
        if (i.frame == k) cause = i.message;
      std::ostringstream m;
      m << source << " frame " << k << " (t = " << t << " s) left out: " << cause;
      dropped.push_back({k, t, false, m.str()});
      continue;
    }
    keep.push_back(k);
  }
  if (keep.empty())
    throw motion::MotionError(source + ": no frame to solve (" + std::to_string(dropped.size()) + " frames " +
                              (range ? "outside --time-range or unassembled" : "unassembled") + ")");
  if (!dropped.empty()) mot = mot.selectFrames(keep);
  return dropped;
}

variants::VariantModel variantModel(const SolveRequest& r, bool osim, const variants::VariantSpec& spec) {
  if (osim && !spec.empty())
    throw std::invalid_argument("--set and --variant edit girdle models; " + r.model + " is an OpenSim model");
  if (r.loaded_model) {
    if (!spec.empty())
      throw std::invalid_argument("a variant edits the model's file: give the model as a built-in name or a file");
    return {*r.loaded_model, spec, r.analysis.body_mass_kg, std::nullopt, {}};
  }
  return variants::applyVariant(r.model, spec, r.analysis.body_mass_kg);
}

void checkDisabledSegments(const MusculoskeletalModel& model, const std::vector<std::string>& disabled) {
  for (const std::string& name : disabled)
    if (!model.findSegment(name))
      throw SharingProblemError("--disable: model " + model.name() + ": no muscle segment named '" + name +
                                "' to disable");
}

/// A motion object must be of the model's skeleton (a Python Motion of another model).
void checkLoadedMotion(const SolveRequest& r, const Model& skeleton) {
  if (r.loaded_motion && r.loaded_motion->q.rows() != skeleton.positionCoordinateCount())
    throw std::invalid_argument("the motion has " + std::to_string(r.loaded_motion->q.rows() / 7) + " bodies, model " +
                                skeleton.name() + " has " + std::to_string(skeleton.bodyCount()));
}

motion::Motion solvedMotion(const PreparedSolve& p) {
  checkLoadedMotion(p.request, p.variant.model.skeleton());
  if (p.osim) return p.request.loaded_motion ? *p.request.loaded_motion : openSimMotion(p);
  motion::Motion mot = requestedMotion(p, p.variant.model.skeleton());
  if (p.request.motion != "abduction") variants::applyToMotion(p.variant, mot);
  return mot;
}

/// The analysis options: the request's, a static-optimisation setup's objective, the OpenSim
/// policy for an .osim model, and the variant's removed segments, mass and stability cone.
AnalysisOptions analysisOptions(PreparedSolve& p) {
  AnalysisOptions o = p.request.analysis;
  if (p.setup && p.setup->static_optimization && !p.request.objective_given) {
    o.objective = ObjectiveKind::kActivationPower;
    o.objective_exponent = p.setup->activation_exponent;
  }
  if (p.osim) {
    // OpenSim's static optimisation: frames independent, no stability rows (there is no GH
    // joint), no girdle reserves (the model's force set only: its CoordinateActuators take
    // part as OpenSim's do), the passive fibre force left out.
    o.coupling = o.stability = o.reserves = o.passive = false;
    const int actuators = p.variant.model.actuatorCount();
    p.notes.push_back(
        "OpenSim model: static optimisation as OpenSim's (no coupling, stability rows, girdle reserves or "
        "passive force" +
        (actuators == 0 ? std::string()
                        : "; its " + std::to_string(actuators) +
                              " CoordinateActuators are solved for as OpenSim's are, in reserves") +
        ")");
  }
  variants::applyToAnalysis(p.variant, o);
  return o;
}

}  // namespace

SolveRequest resolveRequest(const SolveRequest& given) {
  SolveRequest r = given;
  applySetupFile(r);
  if (r.model.empty()) r.model = r.loaded_model ? r.loaded_model->name() : "quental2012";
  if (r.motion.empty()) r.motion = r.loaded_motion ? std::string("(a Motion object)") : "abduction";
  const bool osim = isOsimFile(r.model);
  if (!osim && r.lowpass_hz)
    throw std::invalid_argument("--lowpass-hz applies to an OpenSim model's coordinates file only");
  if (r.time_range && !((*r.time_range)[0] <= (*r.time_range)[1]))
    throw std::invalid_argument("--time-range: the first time must not exceed the second");
  // Everything that can be checked is checked before the motion is made and the NLP solved.
  if (!r.loaded_model) requireKnownModel(r.model);
  checkMotionName(r, osim);
  return r;
}

variants::VariantSpec variantSpec(const SolveRequest& r) {
  variants::VariantSpec spec;
  if (!r.variant_file.empty()) variants::readVariantFile(spec, r.variant_file);
  for (const std::string& kv : r.variant_assignments) variants::setVariantAssignment(spec, kv);
  return spec;
}

nlohmann::json runRecord(const SolveRequest& r, const variants::VariantSpec& spec) {
  return {{"model", r.model}, {"motion", r.motion}, {"variant", spec.describe()}};
}

PreparedSolve prepareSolve(const SolveRequest& resolved) {
  const auto started = std::chrono::steady_clock::now();
  std::optional<OpenSimSetup> setup;
  if (!resolved.opensim_setup.empty()) setup = readOpenSimSetup(resolved.opensim_setup);
  const bool osim = isOsimFile(resolved.model);
  const variants::VariantSpec spec = variantSpec(resolved);
  PreparedSolve p{.request = resolved,
                  .setup = setup,
                  .osim = osim,
                  .spec = spec,
                  .variant = variantModel(resolved, osim, spec),
                  .started = started};
  const SolveRequest& r = p.request;
  checkDisabledSegments(p.variant.model, r.analysis.disabled_segments);
  p.abduction.rhythm = motion::parseShoulderRhythm(r.rhythm.empty() ? "ludewig2009" : r.rhythm);
  if (!r.rhythm.empty() && (p.osim || r.motion != "abduction" || r.loaded_motion))
    throw std::invalid_argument("--rhythm: applies to the built-in abduction only (--motion abduction), not to " +
                                r.motion);
  variants::applyToAbduction(p.spec, p.abduction);
  p.motion = solvedMotion(p);
  p.dropped = keepSolvableFrames(p.motion, p.osim ? std::nullopt : r.time_range, r.motion);
  for (const DroppedFrame& d : p.dropped)
    if (!d.outside_time_range) p.notes.push_back(d.message);
  p.options = analysisOptions(p);
  p.body_mass_known = !p.osim || r.body_mass_given;
  return p;
}

motion::Motion requestedMotion(const PreparedSolve& p, const Model& skeleton) {
  const SolveRequest& r = p.request;
  if (r.loaded_motion) return *r.loaded_motion;
  if (r.motion == "abduction") return motion::generateAbduction(skeleton, p.abduction);
  if (isBuiltinMotion(r.motion)) return pathMotion(skeleton, r.motion);
  return motion::readMotion(r.motion, skeleton);
}

SolveRun solvePrepared(PreparedSolve prepared) {
  SolveRun run{std::move(prepared), {}};
  run.analysis = analyseSharing(run.prepared.variant.model, run.prepared.motion, run.prepared.options);
  return run;
}

SolveRun solve(const SolveRequest& request) { return solvePrepared(prepareSolve(resolveRequest(request))); }

nlohmann::json runSummary(const SolveRun& run) {
  const PreparedSolve& p = run.prepared;
  nlohmann::json j = analysisSummary(run.analysis);
  if (!p.body_mass_known) {
    j["body_mass_kg"] = j["body_weight_N"] = nullptr;
    j.erase("peak_reaction_BW");
  }
  if (!p.spec.empty()) j["variant"] = variants::variantSummary(p.variant);
  for (const DroppedFrame& d : p.dropped)
    if (!d.outside_time_range)
      j["frames_left_out"].push_back({{"frame", d.frame}, {"time", d.time}, {"reason", d.message}});
  if (p.request.time_range && !p.osim) j["time_range"] = *p.request.time_range;
  j["run"] = runRecord(p.request, p.spec);
  // The total includes loading the model and making the motion.
  j["total_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - p.started).count();
  return j;
}

}  // namespace girdle::pipeline
