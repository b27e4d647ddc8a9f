// `girdle model reference-lengths MODEL --out CSV [--motion abduction+elbow|sweep|FILE|...]`
//
// Stage 2 of the Quental model's regeneration (models/quental2012/README.md §6): for every
// muscle segment, the path length at the model's reference pose (wrap included, the C++ path
// engine), its straight-line length (origin → via points → insertion, for the generator's
// staleness check), the obstacle statuses there, and the range of the path length over
// motions (default: the default abduction and the elbow and forearm ranges, pipeline/builtin_motions.hpp:
// the elbow muscles must work over the elbow's range, not only at the reference angle). The generator
// scripts/make_quental2012_model.py reads the CSV to set L0 and LTs (rule 3 of reference/muscle-parameters.md,
// "Decided"). The parameters of the model do not enter this file, only its skeleton and paths; the output has no time
// stamp, so rerunning on an unchanged model reproduces it byte for byte.
#include <algorithm>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "cli/commands.hpp"
#include "cli/obstacle_status.hpp"
#include "cli/option_checks.hpp"
#include "geometry/path_evaluation.hpp"
#include "io/builtin_models.hpp"
#include "io/csv.hpp"
#include "motion/elbow_range.hpp"
#include "multibody/assembly.hpp"
#include "multibody/kinematic_analysis.hpp"
#include "muscles/musculoskeletal_model.hpp"
#include "muscles/path_length_range.hpp"
#include "pipeline/builtin_motions.hpp"
#include "pipeline/named_inputs.hpp"

namespace girdle::cli {

namespace {

struct ReferenceLengthsOptions {
  std::string model = "quental2012";
  std::string out;
  std::string motion = "abduction+elbow";
};

double straightLength(const PathDefinition& path, const std::vector<BodyFrame>& frames) {
  double length = 0.0;
  bool have_previous = false;
  Vec3 previous = Vec3::Zero();
  for (const PathElement& e : path.elements) {
    const auto* p = std::get_if<FixedPoint>(&e);
    if (!p) continue;
    const Vec3 p_G =
        p->body == kGround ? p->p_BP_B : frames[static_cast<std::size_t>(p->body)].pointToGlobal(p->p_BP_B);
    if (have_previous) length += (p_G - previous).norm();
    previous = p_G;
    have_previous = true;
  }
  return length;
}

int runReferenceLengths(const ReferenceLengthsOptions& o) {
  pipeline::requireKnownModel(o.model);
  const MusculoskeletalModel mm = loadMusculoskeletalModel(o.model);
  const Model& model = mm.skeleton();
  if (mm.segmentCount() == 0) throw std::runtime_error("model " + model.name() + " has no muscles");

  // The reference pose as the model file gives it (the paper's pose; Table 5 is given there).
  Workspace ws(model);
  setPositions(model, ws, model.referencePositions());
  const std::vector<BodyFrame> reference_frames = ws.frames;
  std::vector<PathState> reference;
  evaluateMusclePaths(mm, reference_frames, reference);

  // The range is taken over every motion of the '+'-joined list.
  const int n = mm.segmentCount();
  PathLengthRange range(mm);
  int frames = 0;
  std::string description;
  std::stringstream specs(o.motion);
  std::string spec;
  Eigen::VectorXd previous_first_pose;
  while (std::getline(specs, spec, '+')) {
    // The elbow range after another motion keeps that motion's shoulder (its first pose).
    const motion::Motion m = spec == "elbow" && previous_first_pose.size()
                                 ? motion::elbowRangeMotion(model, previous_first_pose)
                                 : pipeline::pathMotion(model, spec);
    if (m.frames() > 0) previous_first_pose = m.q.col(0);
    description += (description.empty() ? "" : "; plus ") + m.description;
    frames += m.frames();
    for (int k = 0; k < m.frames(); ++k)
      if (motion::isConsistent(m.status[static_cast<std::size_t>(k)])) range.add(m.q.col(k));
  }
  const int used = range.poses();
  if (used == 0) throw std::runtime_error("the motion has no assembled frame");

  std::ostringstream out;
  out << "# girdle model reference-lengths: muscle path lengths of model " << model.name()
      << " (C++ path engine, geometry/path_evaluation.hpp)\n"
      << "# reference = the model's reference pose; motion = " << description << "; " << used << " of " << frames
      << " frames assembled and used\n";
  CsvWriter csv(fixedDecimals(9));
  csv.record({"segment", "muscle", "straight_length_m", "reference_length_m", "reference_statuses",
              "motion_min_length_m", "motion_max_length_m", "motion_frames"});
  for (int i = 0; i < n; ++i) {
    const MuscleSegment& s = mm.segment(i);
    const std::size_t u = static_cast<std::size_t>(i);
    csv.field(s.name).field(s.muscle).field(straightLength(s.path, reference_frames)).field(reference[u].length);
    csv.field(obstacleStatusText(reference[u])).field(range.min(i)).field(range.max(i)).field(std::to_string(used));
    csv.endRecord();
  }
  out << csv.text();
  if (o.out.empty()) {
    std::cout << out.str();
  } else {
    writeFileAtomically(o.out, out.str());
    std::cout << "wrote " << o.out << ": " << n << " segments, " << used << " frames\n";
  }
  return 0;
}

}  // namespace

void addReferenceLengthsCommand(CLI::App& app) {
  CLI::App* model = app.get_subcommand("model");
  auto o = std::make_shared<ReferenceLengthsOptions>();
  CLI::App* cmd = model->add_subcommand(
      "reference-lengths", "muscle path lengths at the reference pose and their range over a motion (CSV)");
  cmd->add_option("MODEL", o->model, "model file, or a built-in model name (default quental2012)");
  cmd->add_option("--out", o->out, "write the CSV here (default: standard output)")->check(writableFile());
  cmd->add_option("--motion", o->motion,
                  "abduction, sweep, elbow or a motion file, several joined by '+' (default abduction+elbow)");
  registerAction(cmd, [o] { return runReferenceLengths(*o); });
}

}  // namespace girdle::cli
