// `girdle view INPUT [--model M] [--results DIR] --out view.html`: the 3-D view of a motion as
// one self-contained page (report/view_page.hpp).
//   INPUT a result folder of `girdle solve` (it holds view.json: the solve's motion, activations,
//         forces and GH force, drawn as in its report; --model and --results do not apply);
//   INPUT a motion: abduction, sweep, elbow or a motion file (pipeline/builtin_motions.hpp) of --model,
//         muscles in one colour, or coloured by the tables of a result folder given with
//         --results (activations.csv, forces.csv, reactions_N.csv; matched to the motion's
//         frames by time), for a folder without view.json.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "io/builtin_models.hpp"
#include "io/output_file.hpp"
#include "io/result_files.hpp"
#include "pipeline/builtin_motions.hpp"
#include "report/result_tables.hpp"
#include "report/view_geometry.hpp"
#include "report/view_page.hpp"

namespace girdle::cli {

namespace {

namespace fs = std::filesystem;

struct ViewOptions {
  std::string input;
  std::string model = "quental2012";
  std::string results;
  std::string out;
  bool model_given = false;
  bool quiet = false;
};

// The table's columns in the model's segment order, rows = the motion frames kept.
Eigen::MatrixXd segmentColumns(const report::ResultTable& t, const MusculoskeletalModel& model,
                               const std::vector<int>& rows) {
  Eigen::MatrixXd m(model.segmentCount(), static_cast<Eigen::Index>(rows.size()));
  for (int s = 0; s < model.segmentCount(); ++s) {
    const auto c = t.find(model.segment(s).name);
    if (!c)
      throw std::runtime_error(t.path + ": no column for segment " + model.segment(s).name + " of model " +
                               model.name());
    for (std::size_t k = 0; k < rows.size(); ++k) m(s, static_cast<Eigen::Index>(k)) = t.columns[*c][rows[k]];
  }
  return m;
}

int runView(const ViewOptions& o) {
  nlohmann::json geometry;
  const fs::path in(o.input);
  if (fs::is_directory(in)) {
    if (o.model_given || !o.results.empty())
      throw std::invalid_argument("--model and --results apply to a motion; " + o.input + " is a result folder");
    const fs::path p = in / result_files::kView;
    if (!fs::exists(p))
      throw std::runtime_error(o.input +
                               ": no view.json (a solve with --no-report or of an older girdle); give the "
                               "motion instead: girdle view MOTION --model M --results " +
                               o.input + " --out FILE");
    std::ifstream f(p);
    geometry = nlohmann::json::parse(f);
  } else {
    const MusculoskeletalModel model = loadMusculoskeletalModel(o.model);
    motion::Motion mot = pipeline::pathMotion(model.skeleton(), o.input);
    report::ViewValues values;
    values.title = "model " + model.name() + ", motion " + o.input;
    if (!o.results.empty()) {
      const fs::path dir(o.results);
      const report::ResultTable act =
          report::readResultTable((dir / result_files::csv(result_files::kActivations)).string());
      // The solve may have left frames out (--time-range, unassembled frames): keep the motion
      // frames it solved, each matched to its row by time.
      std::vector<int> frames, rows;
      for (std::size_t r = 0; r < act.time.size(); ++r) {
        int found = -1;
        for (int k = 0; k < mot.frames() && found < 0; ++k)
          if (std::abs(mot.time[k] - act.time[r]) <= 1e-6) found = k;
        if (found < 0)
          throw std::runtime_error(act.path + ": time " + std::to_string(act.time[r]) + " s is not a frame of motion " +
                                   o.input + " (was the solve of another motion?)");
        frames.push_back(found);
        rows.push_back(static_cast<int>(r));
      }
      mot = mot.selectFrames(frames);
      values.activations = segmentColumns(act, model, rows);
      if (fs::exists(dir / result_files::csv(result_files::kForces)))
        values.forces_N = segmentColumns(
            report::readResultTable((dir / result_files::csv(result_files::kForces)).string()), model, rows);
      if (fs::exists(dir / "reactions_N.csv")) {
        const report::ResultTable r = report::readResultTable((dir / "reactions_N.csv").string());
        const auto fx = r.find("GH_fx"), fy = r.find("GH_fy"), fz = r.find("GH_fz");
        if (fx && fy && fz) {
          Eigen::MatrixXd f(3, static_cast<Eigen::Index>(rows.size()));
          for (std::size_t k = 0; k < rows.size(); ++k)
            f.col(static_cast<Eigen::Index>(k)) << r.columns[*fx][rows[k]], r.columns[*fy][rows[k]],
                r.columns[*fz][rows[k]];
          values.gh_on_glenoid_N = report::ghLoadOnGlenoid(model.skeleton(), f);
        }
      }
      values.title += ", results " + o.results;
    }
    geometry = report::viewGeometry(model, mot, values);
  }
  const std::string page = report::viewPage(geometry);
  writeFileAtomically(o.out, page);
  if (!o.quiet)
    std::cout << "written to  " << o.out << " (" << geometry["time"].size() << " frames, " << (page.size() + 512) / 1024
              << " KiB)\n";
  return 0;
}

}  // namespace

void addViewCommand(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* view =
      app.add_subcommand("view", "a self-contained HTML page with a 3-D view of a motion or of a solve's results");
  view->add_option("input", o->input,
                   "a result folder of `girdle solve`, or a motion: abduction, sweep, elbow or a motion file")
      ->required();
  view->add_option("--model", o->model, "built-in model name or model file (for a motion; default quental2012)")
      ->each([o](const std::string&) { o->model_given = true; });
  view->add_option("--results", o->results,
                   "colour a motion by this result folder's activations.csv, forces.csv and reactions_N.csv")
      ->check(CLI::ExistingDirectory);
  view->add_option("--out", o->out, "the page to write (HTML)")->required()->check(writableFile());
  view->add_flag("--quiet", o->quiet, "print nothing but errors");
  registerAction(view, [o] { return runView(*o); });
}

}  // namespace girdle::cli
