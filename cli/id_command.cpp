// `girdle id`: inverse dynamics as OpenSim's InverseDynamicsTool — the generalised force of
// every coordinate along a motion (motion/inverse_dynamics_run.hpp), written as
// OUT/NAME.sto and OUT/NAME.csv (NAME: the setup's output file name, else inverse_dynamics).
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "io/output_file.hpp"
#include "io/table_files.hpp"
#include "motion/inverse_dynamics_run.hpp"

namespace girdle::cli {

namespace {

struct IdOptions {
  motion::InverseDynamicsRequest request;
  std::string out;
  std::string format = "both";
  double lowpass_hz = -1.0;
  bool lowpass_given = false;
};

int runId(IdOptions o) {
  if (o.lowpass_given) o.request.lowpass_hz = o.lowpass_hz;
  if (o.out.empty() && o.request.setup.empty())
    throw std::invalid_argument("--out DIR is required (or --setup with a results_directory)");
  if (!o.out.empty()) requireWritableFolder(o.out);
  const motion::InverseDynamicsRun run = motion::runInverseDynamics(o.request);
  const std::filesystem::path dir =
      !o.out.empty() ? std::filesystem::path(o.out) : std::filesystem::path(run.results_directory);
  if (dir.empty()) throw std::invalid_argument("--out DIR is required: the setup has no results_directory");
  if (o.out.empty()) requireWritableFolder(dir);  // the setup's folder, known only now
  const std::string name = run.output_name.empty() ? "inverse_dynamics" : run.output_name;
  Table t = run.forces;
  t.header["model"] = run.model_name;
  writeTableFiles(dir / name, t, "Inverse Dynamics Generalized Forces", o.format != "csv", o.format != "sto");

  std::cout << "model   " << run.model_name << "\nmotion  " << run.motion_description << "\nframes  " << t.rows()
            << " (t = " << t.data(0, 0) << " to " << t.data(t.rows() - 1, 0) << " s)\n";
  for (const std::string& n : run.notes) std::cout << "note    " << n << "\n";
  std::cout << "peak |generalised force| (N m or N):\n" << std::fixed << std::setprecision(3);
  for (int c = 1; c < t.columns(); ++c)
    std::cout << "  " << std::left << std::setw(32) << t.labels[static_cast<std::size_t>(c)] << std::right
              << std::setw(10) << t.data.col(c).cwiseAbs().maxCoeff() << "\n";
  std::cout << "written " << (dir / name).string() << (o.format == "both" ? ".sto, .csv" : "." + o.format) << "\n";
  return 0;
}

}  // namespace

void addInverseDynamicsCommand(CLI::App& app) {
  auto o = std::make_shared<IdOptions>();
  CLI::App* cmd = app.add_subcommand(
      "id", "inverse dynamics: the generalised force of every coordinate along a motion (as OpenSim's ID tool)");
  cmd->add_option("--model", o->request.model,
                  "model file, built-in model (default quental2012: the arm's GH, elbow and forearm coordinates) or "
                  ".osim (its coordinates)");
  cmd->add_option("--motion", o->request.motion,
                  "'abduction' (built-in, default) or a girdle motion file; with an .osim model an OpenSim "
                  "coordinates file (.mot/.sto)");
  cmd->add_option("--setup", o->request.setup,
                  "an OpenSim InverseDynamicsTool setup, or an AnalyzeTool with an InverseDynamics analysis: model, "
                  "coordinates, time range and cut-off, paths relative to the setup file (explicit options win)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "output folder (default: the setup's results_directory)");
  cmd->add_option("--format", o->format, "both (default), sto or csv")->check(CLI::IsMember({"both", "sto", "csv"}));
  cmd->add_option("--lowpass-hz", o->lowpass_hz, ".osim models: OpenSim's low-pass of the coordinates (Hz; <= 0 none)")
      ->each([o](const std::string&) { o->lowpass_given = true; });
  cmd->add_option("--time-range", o->request.time_range,
                  "first and last time (s) of the frames (.osim: OpenSim's frame rule)")
      ->expected(2);
  registerAction(cmd, [o] { return runId(*o); });
}

}  // namespace girdle::cli
