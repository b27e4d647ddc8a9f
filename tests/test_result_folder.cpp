// pipeline/: one request through resolve, prepare, solve and the result folder, on a short
// abduction. Every file the writer puts in a folder is declared in io/result_files.hpp (a file
// added to the writer but not to the list fails here), every table comes as .sto and .csv,
// and the request's policy (variant, frames left out, options) is applied as documented.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "io/builtin_models.hpp"
#include "io/result_files.hpp"
#include "motion/abduction.hpp"
#include "pipeline/result_folder.hpp"
#include "pipeline/solve_request.hpp"
#include "quental_fixtures.hpp"

namespace girdle {
namespace {

namespace fs = std::filesystem;

motion::Motion shortAbduction(const MusculoskeletalModel& model) {
  return motion::generateAbduction(model.skeleton(), test::shortAbductionOptions());
}

fs::path freshFolder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("girdle_test_result_folder_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// The files of `dir` that resultFiles() does not declare.
std::vector<std::string> undeclaredFiles(const fs::path& dir) {
  std::set<std::string> declared;
  for (const auto& f : result_files::resultFiles()) {
    if (f.table) {
      declared.insert(f.name + ".sto");
      declared.insert(f.name + ".csv");
    } else {
      declared.insert(f.name);
    }
  }
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (!declared.count(e.path().filename().string())) out.push_back(e.path().filename().string());
  return out;
}

TEST(ResultFolder, EveryFileWrittenIsDeclaredAndTablesComeInPairs) {
  const MusculoskeletalModel model = loadMusculoskeletalModel("quental2012");
  pipeline::SolveRequest r;
  r.model = "quental2012";
  r.loaded_motion = shortAbduction(model);
  r.variant_assignments = {"rsa=grammont"};  // adds variant_paths.csv and impingement.csv
  const pipeline::SolveRun run = pipeline::solve(r);
  const fs::path dir = freshFolder("all");
  const pipeline::WrittenResults w = pipeline::writeResultFolder(dir, run);
  EXPECT_EQ(undeclaredFiles(dir), std::vector<std::string>{});
  for (const char* single : {result_files::kMuscleWork, result_files::kVariantPaths, result_files::kImpingement,
                             result_files::kSummary, result_files::kView, result_files::kReport})
    EXPECT_TRUE(fs::exists(dir / single)) << single;
  for (const auto& f : result_files::resultFiles())
    if (f.table && fs::exists(dir / (f.name + ".csv")) && f.name != result_files::kGhStability)
      EXPECT_TRUE(fs::exists(dir / (f.name + ".sto"))) << f.name;
  EXPECT_EQ(w.report_path, (dir / result_files::kReport).string());
  EXPECT_TRUE(w.summary.contains("variant") && w.summary["variant"].contains("paths") &&
              w.summary["variant"].contains("impingement"));
  EXPECT_EQ(w.summary["run"]["model"], "quental2012");
  fs::remove_all(dir);
}

TEST(ResultFolder, ARunRecordOfAnotherSolveIsRefusedUnlessForced) {
  const fs::path dir = freshFolder("record");
  const nlohmann::json a = {{"model", "quental2012"}, {"motion", "abduction"}, {"variant", ""}};
  const nlohmann::json b = {{"model", "quental2012"}, {"motion", "shrug"}, {"variant", ""}};
  std::ofstream(dir / result_files::kSummary) << nlohmann::json{{"run", a}}.dump();
  EXPECT_NO_THROW(pipeline::requireSameRunOrForce(dir, a, false));
  EXPECT_THROW(pipeline::requireSameRunOrForce(dir, b, false), std::invalid_argument);
  EXPECT_NO_THROW(pipeline::requireSameRunOrForce(dir, b, true));
  fs::remove_all(dir);
}

TEST(SolveRequest, PolicyOfARequest) {
  pipeline::SolveRequest given;
  const pipeline::SolveRequest r = pipeline::resolveRequest(given);
  EXPECT_EQ(r.model, "quental2012");
  EXPECT_EQ(r.motion, "abduction");
  given.motion = "sweep";  // a motion of `girdle paths` only: no accelerations
  EXPECT_THROW(pipeline::resolveRequest(given), std::invalid_argument);
  given.motion = "abduction";
  given.lowpass_hz = 6.0;  // an OpenSim option on a girdle model
  EXPECT_THROW(pipeline::resolveRequest(given), std::invalid_argument);
  given.lowpass_hz.reset();
  given.time_range = std::array<double, 2>{2.0, 1.0};
  EXPECT_THROW(pipeline::resolveRequest(given), std::invalid_argument);
  given.time_range = std::array<double, 2>{1.0, 1.5};
  given.analysis.disabled_segments = {"XYZ"};
  EXPECT_THROW(pipeline::prepareSolve(pipeline::resolveRequest(given)), SharingProblemError);
  given.analysis.disabled_segments = {"SUPR"};
  given.variant_assignments = {"hand_load_kg=2"};
  const pipeline::PreparedSolve p = pipeline::prepareSolve(pipeline::resolveRequest(given));
  // Frames outside the time range are left out (not reported as notes); the hand load is in
  // the built-in abduction's options, the disabled segment in the analysis options.
  for (int k = 0; k < p.motion.frames(); ++k) EXPECT_TRUE(p.motion.time[k] >= 1.0 && p.motion.time[k] <= 1.5);
  EXPECT_FALSE(p.dropped.empty());
  EXPECT_TRUE(p.notes.empty());
  EXPECT_EQ(p.abduction.load.mass_kg, 2.0);
  EXPECT_EQ(p.options.disabled_segments, std::vector<std::string>{"SUPR"});
  EXPECT_TRUE(p.body_mass_known);
}

}  // namespace
}  // namespace girdle
