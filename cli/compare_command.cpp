// `girdle compare loads RESULT_DIR MEASURED_FILE`: a solve's joint force against a measured one
// (instrumented implant): alignment in time, error metrics, and the files of
// report/load_comparison_output.hpp in --out (default RESULT_DIR/compare_<joint>).
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "io/measured_load_reader.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"
#include "report/load_comparison.hpp"
#include "report/load_comparison_output.hpp"
#include "report/predicted_load.hpp"
#include "report/result_tables.hpp"

namespace girdle::cli {

namespace {

namespace fs = std::filesystem;

struct CompareLoadsOptions {
  std::string results, measured, joint = "GH", offset, out;
  bool json = false;
};

// "auto" or a finite number of seconds.
CLI::Validator offsetValue() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (text == "auto" || parseFiniteNumber(text, v)) return {};
        return "must be a number of seconds or 'auto', got '" + text + "'";
      },
      "S|auto", "TimeOffset");
}

report::LoadSeries series(const MeasuredLoad& m) { return {m.time_s, m.F_N, m.Fx_N, m.Fy_N, m.Fz_N}; }

std::string num(double x, int precision = 1) {
  if (!std::isfinite(x)) return "–";
  return formatNumber(x, fixedDecimals(precision));
}

void printSummary(const report::LoadComparison& c, const report::LoadComparisonInputs& in, const MeasuredLoad& m,
                  const fs::path& out) {
  std::cout << "joint            " << in.joint << "\n"
            << "predicted        " << in.result_dir << " (" << c.frames << " frames)\n"
            << "measured         " << in.measured_file << " (" << in.measured_format << ", " << m.time_s.size()
            << " samples, " << num(m.time_s.front(), 3) << "–" << num(m.time_s.back(), 3) << " s"
            << (in.measured_resultant_computed ? ", resultant computed from Fx, Fy, Fz" : "") << ")\n"
            << "time offset      " << num(c.offset_s, 4) << " s (t_measured = t_predicted + offset; ";
  if (in.offset_method == "auto")
    std::cout
        << "auto: largest correlation " << num(in.search->correlation, 3) << " over offsets "
        << num(in.search->range_lo_s, 3) << " to " << num(in.search->range_hi_s, 3) << " s, step "
        << num(in.search->fine_step_s, 4) << " s)\n"
        << (in.search->at_range_edge
                ? "                 (at an end of the range: the best match may need less overlap; check the plot)\n"
                : "");
  else
    std::cout << (in.offset_method == "given" ? "given by --time-offset)\n" : "default 0; --time-offset S|auto)\n");
  std::cout << "frames compared  " << c.compared << " of " << c.frames << " (excluded: " << c.not_solved
            << " not solved, " << c.non_finite << " non-finite, " << c.outside_measured
            << " outside the measured span, " << c.in_measured_gap << " in a measured gap)\n\n";
  std::cout << "resultant                 measured   predicted\n"
            << "  peak (N)              " << std::setw(10) << num(c.measured_peak.F_N) << std::setw(12)
            << num(c.predicted_peak.F_N) << "\n"
            << "  time of peak (s)      " << std::setw(10) << num(c.measured_peak.time_s, 3) << std::setw(12)
            << num(c.predicted_peak.time_s, 3) << "   (predicted time)\n";
  if (c.has_elevation)
    std::cout << "  elevation at peak (°) " << std::setw(10) << num(c.measured_peak.elevation_deg) << std::setw(12)
              << num(c.predicted_peak.elevation_deg) << "\n";
  std::cout << "  RMSE " << num(c.resultant.rmse_N) << " N (" << num(c.rmse_percent_of_measured_peak)
            << " % of the measured peak)"
            << ", bias " << num(c.resultant.bias_N) << " N, r " << num(c.resultant.correlation, 3) << "\n";
  if (c.has_components) {
    std::cout << "\ncomponents, " << in.components_source << "\n            RMSE (N)   bias (N)       r\n";
    const char* names[3] = {"Fx", "Fy", "Fz"};
    for (int k = 0; k < 3; ++k)
      std::cout << "  " << names[k] << std::setw(16) << num(c.components[k].rmse_N) << std::setw(11)
                << num(c.components[k].bias_N) << std::setw(8) << num(c.components[k].correlation, 3) << "\n";
  }
  if (!c.elevation_bands.empty()) {
    std::cout << "\nby humeral elevation (°)  frames  measured (N)  predicted (N)  RMSE (N)  bias (N)       r\n";
    for (const auto& b : c.elevation_bands) {
      std::ostringstream band;
      band << num(b.from_deg, 0) << "–" << num(b.to_deg, 0);
      std::cout << "  " << std::left << std::setw(24) << band.str() << std::right << std::setw(6) << b.metrics.n
                << std::setw(14) << num(b.mean_measured_N) << std::setw(15) << num(b.mean_predicted_N) << std::setw(10)
                << num(b.metrics.rmse_N) << std::setw(10) << num(b.metrics.bias_N) << std::setw(8)
                << num(b.metrics.correlation, 3) << "\n";
    }
  }
  std::cout << "\nwritten to       " << (out / "load_comparison.{json,csv,html}").string() << "\n";
}

int runCompareLoads(const CompareLoadsOptions& o) {
  const report::PredictedJointLoad predicted = report::readPredictedJointLoad(o.results, o.joint);
  const MeasuredLoad measured = readMeasuredLoad(o.measured);
  if (!measured.skipped_lines.empty()) {
    std::cerr << "girdle: warning: " << measured.skipped_lines.size() << " row(s) of " << o.measured
              << " with an empty or nan value skipped as gaps (line";
    for (std::size_t k = 0; k < measured.skipped_lines.size() && k < 10; ++k)
      std::cerr << ' ' << measured.skipped_lines[k];
    std::cerr << (measured.skipped_lines.size() > 10 ? " ...)\n" : ")\n");
  }
  const fs::path out = o.out.empty() ? fs::path(o.results) / ("compare_" + o.joint) : fs::path(o.out);
  requireWritableFolder(out);

  const report::LoadSeries m = series(measured);
  report::LoadComparisonInputs in;
  in.joint = o.joint;
  in.result_dir = o.results;
  in.measured_file = o.measured;
  in.measured_format = measured.format;
  in.measured_resultant_computed = measured.resultant_computed;
  in.measured_skipped_lines = measured.skipped_lines;
  in.components_source = predicted.components_source;
  const report::AlignmentOptions align;
  in.min_overlap_fraction = align.min_overlap_fraction;
  double offset_s = 0.0;
  if (o.offset == "auto") {
    in.offset_method = "auto";
    in.search = report::findTimeOffset(predicted.predicted, m, align);
    offset_s = in.search->offset_s;
  } else if (!o.offset.empty()) {
    in.offset_method = "given";
    offset_s = std::stod(o.offset);
  } else {
    in.offset_method = "default";
  }
  const report::LoadComparison c = report::compareLoads(predicted.predicted, m, offset_s, align);
  const nlohmann::json j = report::loadComparisonJson(c, in, predicted.predicted, m);
  writeFileAtomically(out / "load_comparison.json", j.dump(2) + "\n");
  writeFileAtomically(out / "load_comparison.csv", report::loadComparisonCsv(c, predicted.predicted));
  writeFileAtomically(out / "load_comparison.html", report::loadComparisonHtml(c, in, predicted.predicted, m));
  if (o.json)
    std::cout << j.dump(2) << "\n";
  else
    printSummary(c, in, measured, out);
  return 0;
}

}  // namespace

void addCompareCommands(CLI::App& app) {
  auto o = std::make_shared<CompareLoadsOptions>();
  CLI::App* compare = app.add_subcommand("compare", "compare a solve's results with measurements");
  compare->require_subcommand(1);
  CLI::App* loads = compare->add_subcommand(
      "loads", "a solve's joint force against a measured one (OrthoLoad text or CSV time,Fx,Fy,Fz[,F])");
  loads->add_option("results", o->results, "folder written by girdle solve")->required();
  loads->add_option("measured", o->measured, "measured load: OrthoLoad text file or CSV")
      ->required()
      ->check(CLI::ExistingFile);
  loads->add_option("--joint", o->joint, "joint of reactions_N.csv (default GH)");
  loads
      ->add_option("--time-offset", o->offset,
                   "t_measured = t_predicted + S (s), or 'auto': the offset of the largest correlation (default 0)")
      ->check(offsetValue());
  loads->add_option("--out", o->out, "folder for load_comparison.{json,csv,html} (default RESULT_DIR/compare_<joint>)");
  loads->add_flag("--json", o->json, "print the JSON instead of the summary");
  registerAction(loads, [o] { return runCompareLoads(*o); });
}

}  // namespace girdle::cli
