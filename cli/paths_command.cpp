// `girdle paths [--model MODEL] --motion MOTION --out FILE [--format both|sto|csv]`
//
// For every muscle segment at every frame of MOTION (abduction, sweep or a motion file; see
// pipeline/builtin_motions.hpp): the musculotendon (path) length l_MT (m), its lengthening velocity
// (m/s, from the frame's velocities), the normalised fibre length l̃ (muscles/muscle_state.hpp,
// rigid tendon) and the wrap status, written as an OpenSim .sto table (io/storage.hpp) and as
// CSV. FILE's extension is replaced: FILE.sto and FILE.csv (--format both, the default).
//
// Columns (per segment S): S_length_m, S_velocity_m_per_s, S_norm_fibre_length, S_status.
// S_status is the most severe status over the segment's obstacles (obstacle_status.hpp), as a
// code in the .sto (0 no contact or no obstacle, 1 wrapped, 2 end point inside, 3 wrong side,
// 4 no solution; the header lists them) and as a word in the CSV, which also has S_obstacles,
// the status of each obstacle ("wrapped;no_contact", a double cylinder's parts joined by '+').
// The CSV's second column is the frame status of the motion (ok, interpolated, …, unassembled).
// The summary on standard output gives each segment's length and l̃ range and every change of
// status between consecutive frames.
//
// --moment-arms: also FILE_moment_arm_<coordinate>.sto/.csv, one table per coordinate (columns
// time and one per segment, m), as OpenSim's MuscleAnalysis writes them: r = −dL/dx about the
// model's coordinates (motion/model_coordinates.hpp; muscles/moment_arms.hpp). An .osim model
// takes an OpenSim coordinates file as its motion (motion/opensim_motion.hpp, no filtering).
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/obstacle_status.hpp"
#include "cli/option_checks.hpp"
#include "geometry/path_evaluation.hpp"
#include "io/builtin_models.hpp"
#include "io/csv.hpp"
#include "io/osim_reader.hpp"
#include "io/storage.hpp"
#include "io/table_files.hpp"
#include "motion/model_coordinates.hpp"
#include "motion/opensim_motion.hpp"
#include "multibody/assembly.hpp"
#include "muscles/moment_arms.hpp"
#include "muscles/muscle_state.hpp"
#include "muscles/musculoskeletal_model.hpp"
#include "pipeline/builtin_motions.hpp"
#include "pipeline/named_inputs.hpp"

namespace girdle::cli {

namespace {

struct PathsOptions {
  std::string model = "quental2012";
  std::string motion = "abduction";
  std::string out;
  std::string format = "both";
  int max_changes = 40;
  bool moment_arms = false;
};

int runPaths(const PathsOptions& o) {
  if (o.out.empty()) throw std::runtime_error("--out FILE is required");
  if (o.format != "both" && o.format != "sto" && o.format != "csv")
    throw std::runtime_error("--format must be both, sto or csv, got '" + o.format + "'");
  pipeline::requireKnownModel(o.model);
  pipeline::requireKnownMotion(o.motion, pipeline::builtinMotionNames());
  const MusculoskeletalModel mm = loadMusculoskeletalModel(o.model);
  const Model& model = mm.skeleton();
  const int n = mm.segmentCount();
  if (n == 0) throw std::runtime_error("model " + model.name() + " has no muscles");
  const bool osim = isOsimFile(o.model);
  if (osim && (o.motion == "abduction" || o.motion == "sweep" || o.motion == "elbow"))
    throw std::invalid_argument("--motion: an OpenSim model needs an OpenSim coordinates file (.mot or .sto)");
  const motion::Motion m =
      osim ? motion::openSimCoordinateMotion(readOsimFile(o.model), readStorage(o.motion), {}, o.motion)
           : pipeline::pathMotion(model, o.motion);
  std::unique_ptr<GeneralisedCoordinates> coordinates;
  if (o.moment_arms) {
    std::string why;
    coordinates = motion::modelCoordinates(o.model, model, &why);
    if (!coordinates)
      throw std::invalid_argument("--moment-arms: model " + model.name() +
                                  " has no coordinates to take them about: " + why);
  }
  const int frames = m.frames();

  Table table;
  table.labels.push_back("time");
  for (const MuscleSegment& s : mm.segments())
    for (const char* suffix : {"_length_m", "_velocity_m_per_s", "_norm_fibre_length", "_status"})
      table.labels.push_back(s.name + suffix);
  table.data.resize(frames, static_cast<Eigen::Index>(table.labels.size()));
  table.header["model"] = model.name();
  table.header["motion"] = m.description;
  table.header["status_codes"] = "0=no_contact(or no obstacle),1=wrapped,2=end_point_inside,3=wrong_side,4=no_solution";
  std::vector<std::vector<std::string>> detail(static_cast<std::size_t>(frames));

  Workspace ws(model);
  std::vector<PathState> states;
  std::vector<double> l_lo(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity()),
      l_hi(l_lo.size(), -l_lo[0]);
  std::vector<double> f_lo = l_lo, f_hi = l_hi;
  std::vector<std::string> previous(static_cast<std::size_t>(n));
  std::vector<std::string> changes;
  int irregular_frames = 0;
  for (int k = 0; k < frames; ++k) {
    setPositions(model, ws, m.q.col(k));
    setVelocities(model, ws, m.v.col(k));
    evaluateMusclePaths(mm, ws.frames, states);
    table.data(k, 0) = m.time[k];
    bool irregular = false;
    for (int i = 0; i < n; ++i) {
      const std::size_t u = static_cast<std::size_t>(i);
      const PathState& s = states[u];
      const double velocity = lengtheningVelocity(s, ws.twists);
      const MuscleState ms = muscleState(mm.segment(i).parameters, s.length, velocity);
      const ObstacleStatus worst = s.worstStatus();
      const Eigen::Index c = 1 + 4 * i;
      table.data(k, c) = s.length;
      table.data(k, c + 1) = velocity;
      table.data(k, c + 2) = ms.norm_fibre_length;
      table.data(k, c + 3) = severity(worst);
      const std::string st = obstacleStatusText(s);
      detail[static_cast<std::size_t>(k)].push_back(st);
      if (k > 0 && st != previous[u]) {
        std::ostringstream line;
        line << mm.segment(i).name << " frame " << k << " (t = " << m.time[k] << " s): " << previous[u] << " -> " << st;
        changes.push_back(line.str());
      }
      previous[u] = st;
      irregular = irregular || !s.regular();
      if (motion::isConsistent(m.status[static_cast<std::size_t>(k)])) {
        l_lo[u] = std::min(l_lo[u], s.length);
        l_hi[u] = std::max(l_hi[u], s.length);
        f_lo[u] = std::min(f_lo[u], ms.norm_fibre_length);
        f_hi[u] = std::max(f_hi[u], ms.norm_fibre_length);
      }
    }
    irregular_frames += irregular ? 1 : 0;
  }

  const std::filesystem::path base = std::filesystem::path(o.out).replace_extension();
  std::vector<std::string> written;
  if (o.format != "csv") {
    const std::string sto = base.string() + ".sto";
    writeStorage(sto, table, "girdle paths");
    written.push_back(sto);
  }
  if (o.format != "sto") {
    const std::string csv = base.string() + ".csv";
    CsvWriter f(significantDigits(12));
    f.field("time").field("frame_status");
    for (const MuscleSegment& s : mm.segments())
      for (const char* quantity : {"_length_m", "_velocity_m_per_s", "_norm_fibre_length", "_status", "_obstacles"})
        f.field(s.name + quantity);
    f.endRecord();
    for (int k = 0; k < frames; ++k) {
      f.field(m.time[k]).field(motion::toString(m.status[static_cast<std::size_t>(k)]));
      for (int i = 0; i < n; ++i) {
        const Eigen::Index c = 1 + 4 * i;
        const auto code = static_cast<int>(table.data(k, c + 3));
        static constexpr const char* kWords[] = {"no_contact", "wrapped", "end_point_inside", "wrong_side",
                                                 "no_solution"};
        f.field(table.data(k, c)).field(table.data(k, c + 1)).field(table.data(k, c + 2));
        f.field(kWords[std::clamp(code, 0, 4)]).field(detail[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)]);
      }
      f.endRecord();
    }
    writeFileAtomically(csv, f.text());
    written.push_back(csv);
  }

  if (coordinates) {
    const std::vector<Eigen::MatrixXd> arms = momentArmsAlong(mm, *coordinates, m.q);
    std::vector<std::string> segment_names;
    for (const MuscleSegment& s : mm.segments()) segment_names.push_back(s.name);
    for (int c = 0; c < coordinates->count(); ++c) {
      const std::string& cn = coordinates->names()[static_cast<std::size_t>(c)];
      Table t = tableOfFrames(m.time, segment_names, arms[static_cast<std::size_t>(c)]);
      t.header["model"] = model.name();
      t.header["moment_arm"] = "r = -dL/d(" + cn + "), m";
      const std::string file = base.string() + "_moment_arm_" + cn;
      writeTableFiles(file, t, "moment arms about " + cn, o.format != "csv", o.format != "sto");
      written.push_back(file + (o.format == "both" ? ".sto, .csv" : "." + o.format));
    }
  }

  std::cout << "model " << model.name() << ": " << n << " segments of " << mm.muscleCount() << " muscles\n"
            << "motion: " << m.description << "\n"
            << "  frames " << frames << " (unassembled " << m.count(motion::FrameStatus::kUnassembled)
            << "), frames with an irregular status (end point inside, wrong side, no solution): " << irregular_frames
            << "\n"
            << "  segment      length (m)           l~ (normalised fibre length)\n"
            << std::fixed;
  for (int i = 0; i < n; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    std::cout << "  " << std::left << std::setw(8) << mm.segment(i).name << std::right << std::setprecision(4)
              << std::setw(9) << l_lo[u] << " - " << std::setw(6) << l_hi[u] << "      " << std::setprecision(3)
              << f_lo[u] << " - " << f_hi[u]
              << ((f_lo[u] < kWorkingRangeMin || f_hi[u] > kWorkingRangeMax) ? "  OUTSIDE 0.5-1.6" : "") << "\n";
  }
  std::cout << std::defaultfloat << "  status changes between frames: " << changes.size() << "\n";
  for (std::size_t c = 0; c < changes.size(); ++c) {
    if (static_cast<int>(c) == o.max_changes) {
      std::cout << "    ... " << changes.size() - c << " more\n";
      break;
    }
    std::cout << "    " << changes[c] << "\n";
  }
  for (const auto& w : written) std::cout << "  written " << w << "\n";
  return 0;
}

}  // namespace

void addPathsCommand(CLI::App& app) {
  auto o = std::make_shared<PathsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "paths", "muscle-tendon length, normalised fibre length and wrap status of every segment at every frame");
  cmd->add_option("--model", o->model, "model file or built-in model name (default quental2012)");
  cmd->add_option("--motion", o->motion, "abduction (default), sweep (built-in humeral elevation), or a motion file");
  cmd->add_option("--out", o->out, "output file; written as FILE.sto and FILE.csv (extension replaced)")
      ->required()
      ->check(writableFile());
  cmd->add_option("--format", o->format, "both (default), sto or csv")->check(CLI::IsMember({"both", "sto", "csv"}));
  cmd->add_flag("--moment-arms", o->moment_arms,
                "also write FILE_moment_arm_<coordinate>.sto/.csv: r = -dL/dq of every segment about the model's "
                "coordinates (Quental: GH plane, elevation, axial rotation, elbow flexion, forearm rotation)");
  cmd->add_option("--max-changes", o->max_changes, "print at most this many status changes (default 40)");
  registerAction(cmd, [o] { return runPaths(*o); });
}

}  // namespace girdle::cli
