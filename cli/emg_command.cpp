// `girdle emg onoff` and `girdle emg compare`: EMG on/off detection, and the model's
// activations against it (emg/emg_onoff.hpp, emg/emg_compare.hpp).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "cli/commands.hpp"
#include "emg/emg_compare.hpp"
#include "emg/emg_onoff.hpp"
#include "emg/emg_table.hpp"
#include "io/output_file.hpp"
#include "io/result_files.hpp"
#include "io/storage.hpp"
#include "io/table_files.hpp"

namespace girdle::cli {

namespace {

struct EmgOptions {
  std::string file, out, results, map;
  std::vector<double> rest = {0.0, 0.5};
  emg::OnOffOptions onoff;
  emg::CompareOptions compare;
  bool json = false;
};

void addOnOffOptions(CLI::App* c, EmgOptions& o) {
  c->add_option("--window", o.onoff.rms_window_s, "moving-RMS window (s, default 0.1)");
  c->add_option("--rest", o.rest, "resting interval for the baseline: START END (s, default 0 0.5)")->expected(2);
  c->add_option("--k", o.onoff.k_sd, "threshold in baseline standard deviations (default 3)");
  c->add_option("--min-on", o.onoff.min_on_s, "shortest on-interval kept (s, default 0.05)");
  c->add_option("--min-off", o.onoff.min_off_s, "shortest off-gap kept (s, default 0.05)");
  c->add_flag("--envelope", o.onoff.envelope_input, "the file holds envelopes already (no rectification, no RMS)");
  c->add_flag("--json", o.json, "print the result as JSON");
}

std::vector<emg::ChannelOnOff> detectAll(const emg::EmgTable& t, EmgOptions& o) {
  o.onoff.rest_start_s = o.rest[0];
  o.onoff.rest_end_s = o.rest[1];
  std::vector<emg::ChannelOnOff> out;
  for (std::size_t c = 0; c < t.channels.size(); ++c)
    out.push_back(emg::detectOnOff(t.time, t.data.col(static_cast<Eigen::Index>(c)), o.onoff, t.channels[c]));
  return out;
}

nlohmann::json intervalsJson(const std::vector<emg::Interval>& v) {
  nlohmann::json j = nlohmann::json::array();
  for (const emg::Interval& i : v) j.push_back({i.on_s, i.off_s});
  return j;
}

/// A channel's column label in envelopes.sto: .sto labels are whitespace-separated, so a
/// channel named "Deltoid acromial" (as EMG systems and docs/emg.md name them) becomes
/// "Deltoid_acromial" there; onoff.json and envelopes.csv keep the name as given.
std::string storageLabel(const std::string& channel) {
  std::string label = channel;
  for (char& c : label)
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  return label;
}

nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

int runOnOff(EmgOptions& o) {
  if (!o.out.empty()) requireWritableFolder(o.out);
  const emg::EmgTable t = emg::readEmgTable(o.file);
  const std::vector<emg::ChannelOnOff> channels = detectAll(t, o);
  nlohmann::json j = nlohmann::json::object();
  for (const auto& c : channels) j[c.channel] = intervalsJson(c.intervals);
  if (!o.out.empty()) {
    const std::filesystem::path dir(o.out);
    Table env;
    env.labels.push_back("time");
    env.data.resize(t.time.size(), static_cast<Eigen::Index>(channels.size()) + 1);
    env.data.col(0) = t.time;
    nlohmann::json detail = nlohmann::json::object();
    std::vector<std::string> csv_labels = {"time"};  // the channel names as given (see storageLabel)
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const std::string label = storageLabel(channels[c].channel);
      if (std::find(env.labels.begin(), env.labels.end(), label) != env.labels.end())
        throw std::invalid_argument("emg onoff --out: channels '" + channels[c].channel +
                                    "' and another one both read '" + label + "' in envelopes.sto; rename one");
      env.labels.push_back(label);
      env.data.col(static_cast<Eigen::Index>(c) + 1) = channels[c].envelope;
      csv_labels.push_back(channels[c].channel);
      detail[channels[c].channel] = {{"intervals", intervalsJson(channels[c].intervals)},
                                     {"baseline_mean", channels[c].baseline_mean},
                                     {"baseline_sd", channels[c].baseline_sd},
                                     {"threshold", channels[c].threshold},
                                     {"envelopes_sto_column", label}};
    }
    writeStorage((dir / "envelopes.sto").string(), env, "envelopes");
    Table csv = env;
    csv.labels = csv_labels;
    writeFileAtomically(dir / "envelopes.csv", csvText(csv));
    writeFileAtomically(dir / "onoff.json", detail.dump(2) + "\n");
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    for (const auto& c : channels) {
      std::cout << std::left << std::setw(28) << c.channel << std::right;
      if (c.intervals.empty()) std::cout << " off throughout";
      for (const auto& i : c.intervals)
        std::cout << std::fixed << std::setprecision(3) << " [" << i.on_s << ", " << i.off_s << "]";
      std::cout << "\n";
    }
  }
  return 0;
}

int runCompare(EmgOptions& o) {
  const emg::EmgTable results =
      emg::readEmgTable((std::filesystem::path(o.results) / result_files::csv(result_files::kActivations)).string());
  const emg::EmgTable t = emg::readEmgTable(o.file);
  const std::vector<emg::ChannelOnOff> channels = detectAll(t, o);
  const auto map = emg::readChannelMap(o.map);
  const auto rows = emg::compareWithEmg(results.time, results.data, results.channels, map, t.time, channels, o.compare);
  nlohmann::json j = nlohmann::json::object();
  for (const auto& r : rows) {
    const auto& c =
        *std::find_if(channels.begin(), channels.end(), [&](const auto& x) { return x.channel == r.channel; });
    j[r.channel] = {{"segments", r.segments},
                    {"agreement", r.agreement},
                    {"onset_diff_s", number(r.onset_diff_s)},
                    {"offset_diff_s", number(r.offset_diff_s)},
                    {"mae", number(r.mae)},
                    {"emg_intervals", intervalsJson(c.intervals)},
                    {"model_intervals", intervalsJson(r.model_intervals)}};
  }
  writeFileAtomically(std::filesystem::path(o.results) / result_files::kEmgCompare, j.dump(2) + "\n");
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << std::left << std::setw(28) << "channel" << std::right << std::setw(10) << "agree" << std::setw(11)
              << "onset Δs" << std::setw(11) << "offset Δs" << std::setw(8) << "MAE"
              << "\n";
    for (const auto& r : rows)
      std::cout << std::left << std::setw(28) << r.channel << std::right << std::fixed << std::setprecision(2)
                << std::setw(9) << 100.0 * r.agreement << "%" << std::setw(11) << r.onset_diff_s << std::setw(11)
                << r.offset_diff_s << std::setw(8) << r.mae << "\n";
  }
  return 0;
}

}  // namespace

void addEmgCommands(CLI::App& app) {
  auto o = std::make_shared<EmgOptions>();
  CLI::App* emg = app.add_subcommand("emg", "EMG on/off detection and comparison with model activations");
  emg->require_subcommand(1);
  CLI::App* onoff = emg->add_subcommand("onoff", "on/off intervals of each channel of an EMG file (CSV or .sto)");
  onoff->add_option("file", o->file, "EMG file: a time column and one column per channel")->required();
  onoff->add_option("--out", o->out, "folder for envelopes.sto and onoff.json");
  addOnOffOptions(onoff, *o);
  registerAction(onoff, [o] { return runOnOff(*o); });
  CLI::App* compare = emg->add_subcommand("compare", "model activations (a solve's folder) against EMG on/off");
  compare->add_option("results", o->results, "folder written by girdle solve")->required();
  compare->add_option("file", o->file, "EMG file")->required();
  compare->add_option("--map", o->map, "channel map: lines 'channel: SEG1, SEG2'")->required();
  compare->add_option("--threshold", o->compare.activation_threshold, "model on above this activation (default 0.01)");
  addOnOffOptions(compare, *o);
  registerAction(compare, [o] { return runCompare(*o); });
}

}  // namespace girdle::cli
