#include "study/study_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include "io/result_files.hpp"
#include "study/process_pool.hpp"
#include "study/subject_result.hpp"
#include "study/text_table.hpp"

namespace girdle::study {

namespace fs = std::filesystem;

std::pair<int, int> shardRange(int n, int k, int shards) {
  const int base = n / shards, extra = n % shards;
  const int first = k * base + std::min(k, extra);
  return {first, first + base + (k < extra ? 1 : 0)};
}

std::vector<std::string> solveArguments(const std::vector<Setting>& settings) {
  std::vector<std::string> args;
  for (const auto& [key, value] : settings) {
    if (key.rfind("--", 0) == 0) {
      if (value == "false") continue;
      args.push_back(key);
      if (value != "true") args.push_back(value);
    } else {
      args.push_back("--set");
      args.push_back(key + "=" + value);
    }
  }
  return args;
}

namespace {

std::string duration(double s) {
  if (!std::isfinite(s)) return "?";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

struct StatusRow {
  std::string status, message;
  double seconds = 0.0;
  int exit_code = 0;
};

void writeStatus(const fs::path& path, const std::vector<Subject>& subjects, int first, int last,
                 const std::map<std::string, StatusRow>& rows) {
  TextTable t;
  t.header = {"subject", "status", "seconds", "exit_code", "message"};
  for (int i = first; i < last; ++i) {
    const auto it = rows.find(subjects[i].id);
    if (it == rows.end())
      t.rows.push_back({subjects[i].id, "pending", "", "", ""});
    else
      t.rows.push_back({subjects[i].id, it->second.status, formatValue(std::round(it->second.seconds * 1000) / 1000),
                        std::to_string(it->second.exit_code), it->second.message});
  }
  writeFileAtomically(path.string(), toCsv(t));
}

/// A killed run leaves the work folders of the subjects it was solving (ID.PID); they are this
/// shard's alone (a subject is in one shard), so the resume removes them.
void removeStaleWork(const fs::path& work, const std::vector<Subject>& subjects, int first, int last) {
  std::set<std::string> mine;
  for (int i = first; i < last; ++i) mine.insert(subjects[static_cast<std::size_t>(i)].id);
  std::vector<fs::path> stale;
  for (const auto& entry : fs::directory_iterator(work)) {
    const std::string name = entry.path().filename().string();
    const auto dot = name.rfind('.');
    if (dot != std::string::npos && mine.count(name.substr(0, dot))) stale.push_back(entry.path());
  }
  for (const fs::path& p : stale) fs::remove_all(p);
}

/// The elevation curves of the study's motions (motions.json), by motion; none without the file.
std::map<std::string, ElevationCurve> readElevationCurves(const fs::path& dir) {
  std::map<std::string, ElevationCurve> elevation;
  std::ifstream f(dir / "motions.json");
  if (f) {
    const nlohmann::json m = nlohmann::json::parse(f);
    for (const auto& [name, c] : m.items())
      elevation[name] = {c.at("time_s").get<std::vector<double>>(), c.at("elevation_deg").get<std::vector<double>>()};
  }
  return elevation;
}

bool solved(const std::string& status) { return status == "ok" || status == "acceptable" || status == "infeasible"; }

/// The status row of a subject solved by an earlier run, if its result is readable and solved
/// (an unreadable or failed result is solved again).
std::optional<StatusRow> earlierResult(const fs::path& result) {
  if (!fs::exists(result)) return std::nullopt;
  try {
    std::ifstream f(result);
    const nlohmann::json r = nlohmann::json::parse(f);
    const std::string st = r.at("status").get<std::string>();
    if (solved(st)) return StatusRow{st, r.value("message", ""), r.value("seconds", 0.0), r.value("exit_code", 0)};
  } catch (const std::exception&) {
    // An unreadable result is solved again.
  }
  return std::nullopt;
}

/// The result tables the reduction reads (reduceSolveOutput): forces, and each curve's table.
std::string tablesToWrite(const std::vector<std::string>& curves) {
  std::vector<std::string> tables = {result_files::kForces};
  for (const std::string& c : curves) {
    const std::string t = c.substr(0, c.find('.'));
    if (std::find(tables.begin(), tables.end(), t) == tables.end()) tables.push_back(t);
  }
  std::string list;
  for (const std::string& t : tables) list += (list.empty() ? "" : ",") + t;
  return list;
}

/// The `girdle solve` of one subject, in a fresh folder per attempt (this process's pid in its
/// name): nothing left over from an earlier, interrupted attempt can mix into it. It writes only
/// what the reduction reads (the folder is removed after it), without the base model's paths.
ProcessJob solveJob(const Subject& s, const RunOptions& o, const std::string& model, const fs::path& work,
                    double timeout, const std::string& tables) {
  const fs::path out = work / (s.id + "." + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  ProcessJob job;
  job.id = s.id;
  job.argv = {o.girdle_exe,         "solve",    "--model",    model,
              "--motion",           s.motion,   "--out",      (out / "solve").string(),
              "--no-report",        "--quiet",  "--progress", "none",
              "--no-variant-paths", "--tables", tables};
  for (auto& a : solveArguments(s.settings)) job.argv.push_back(std::move(a));
  job.log_path = (out / "log.txt").string();
  job.timeout_s = timeout;
  return job;
}

/// The outcome of a finished solve, reduced to the subject's result file (the work folder
/// removed; a failed subject keeps its log for a look).
SubjectOutcome recordResult(const ProcessJob& job, const ProcessEnd& end, const Subject& s, double timeout,
                            const fs::path& results, const std::vector<std::string>& curves,
                            const std::map<std::string, ElevationCurve>& elevation, const std::vector<double>& at_deg) {
  const fs::path out = fs::path(job.log_path).parent_path();
  SubjectOutcome outcome = classifySolve(end.exit_code, end.timed_out, timeout, out / "solve", job.log_path);
  outcome.seconds = end.seconds;
  nlohmann::json r;
  if (solved(outcome.status)) {
    try {
      const auto e = elevation.find(s.motion);
      r = reduceSolveOutput(out / "solve", curves, e == elevation.end() ? nullptr : &e->second, at_deg);
    } catch (const std::exception& ex) {
      outcome.status = "failed";
      outcome.message = std::string("the solve's output could not be read: ") + ex.what();
      r = nlohmann::json::object();
    }
  }
  r["subject"] = s.id;
  r["status"] = outcome.status;
  r["message"] = outcome.message;
  r["exit_code"] = outcome.exit_code;
  r["seconds"] = outcome.seconds;
  writeFileAtomically((results / (s.id + ".json")).string(), r.dump() + "\n");
  if (outcome.status == "failed" || outcome.status == "timeout") {
    fs::copy_file(job.log_path, results / (s.id + ".log"), fs::copy_options::overwrite_existing);
  } else {
    std::error_code ec;
    fs::remove(results / (s.id + ".log"), ec);
  }
  fs::remove_all(out);
  return outcome;
}

void count(RunCounts& counts, const std::string& status) {
  (status == "ok"           ? counts.ok
   : status == "acceptable" ? counts.acceptable
   : status == "infeasible" ? counts.infeasible
   : status == "timeout"    ? counts.timeout
                            : counts.failed)++;
}

/// The progress line: rewritten in place on a terminal, else a line every 5 s at most.
class ProgressLine {
 public:
  ProgressLine(std::ostream& log, const std::string& progress)
      : log_(log), terminal_(progress == "auto" && isatty(2)), quiet_(progress == "none") {}

  bool quiet() const { return quiet_; }

  void print(const RunCounts& counts, int done, std::size_t jobs, bool final) {
    const auto now = std::chrono::steady_clock::now();
    if (quiet_ || (!final && !terminal_ && now - last_line_ < std::chrono::seconds(5))) return;
    last_line_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const int left = static_cast<int>(jobs) - done;
    const double eta = done > 0 ? elapsed / done * left : NAN;
    char head[96];
    std::snprintf(head, sizeof head, "study: %d/%zu solved", done, jobs);
    log_ << (terminal_ ? "\r" : "") << head << " (ok " << counts.ok << ", acceptable " << counts.acceptable
         << ", infeasible " << counts.infeasible << ", failed " << counts.failed << ", timeout " << counts.timeout
         << "; " << counts.skipped << " done before), elapsed " << duration(elapsed);
    if (left > 0) log_ << ", about " << duration(eta) << " left";
    log_ << (terminal_ && !final ? "   " : "\n") << std::flush;
  }

 private:
  std::ostream& log_;
  bool terminal_, quiet_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_line_ = start_ - std::chrono::hours(1);
};

}  // namespace

RunCounts runStudy(const std::string& run_dir, const RunOptions& o, std::ostream& log) {
  const nlohmann::json manifest = readManifest(run_dir);
  const std::vector<Subject> subjects = readSubjects(run_dir);
  if (o.shards < 1 || o.shard < 0 || o.shard >= o.shards)
    throw StudyError("--shard must be in 0.." + std::to_string(o.shards - 1));
  const auto shard = shardRange(static_cast<int>(subjects.size()), o.shard, o.shards);
  const int first = shard.first, last = shard.second;  // captured below: no structured binding (clang < 16)
  const fs::path dir(run_dir), results = dir / "results", work = dir / "work";
  fs::create_directories(results);
  fs::create_directories(work);
  removeStaleWork(work, subjects, first, last);
  const double timeout = o.timeout_s > 0.0 ? o.timeout_s : manifest.value("timeout_s", 600.0);
  const std::vector<std::string> curves = manifest.at("curves").get<std::vector<std::string>>();
  const std::string tables = tablesToWrite(curves);
  const std::vector<double> at_deg = manifest.at("at_elevation_deg").get<std::vector<double>>();
  const std::map<std::string, ElevationCurve> elevation = readElevationCurves(dir);
  const std::string model = manifest.at("model").get<std::string>();
  const fs::path status_path = dir / (o.shards > 1 ? "status-shard-" + std::to_string(o.shard) + ".csv" : "status.csv");

  RunCounts counts;
  counts.subjects = last - first;
  std::map<std::string, StatusRow> rows;
  std::vector<ProcessJob> jobs;
  std::map<std::string, int> index;
  for (int i = first; i < last; ++i) {
    const Subject& s = subjects[i];
    index[s.id] = i;
    if (const auto earlier = earlierResult(results / (s.id + ".json"))) {
      rows[s.id] = *earlier;
      ++counts.skipped;
      continue;
    }
    jobs.push_back(solveJob(s, o, model, work, timeout, tables));
  }

  ProgressLine progress(log, o.progress);
  if (!progress.quiet())
    log << "study: " << counts.subjects << " subjects" << (o.shards > 1 ? " in shard " + std::to_string(o.shard) : "")
        << ", " << counts.skipped << " already done, " << jobs.size() << " to solve on " << o.workers << " worker"
        << (o.workers == 1 ? "" : "s") << "\n";
  auto last_status = std::chrono::steady_clock::now();
  int done = 0;
  runProcesses(jobs, o.workers, [&](const ProcessJob& job, const ProcessEnd& end) {
    const Subject& s = subjects[index[job.id]];
    const SubjectOutcome outcome = recordResult(job, end, s, timeout, results, curves, elevation, at_deg);
    rows[s.id] = {outcome.status, outcome.message, outcome.seconds, outcome.exit_code};
    ++done;
    count(counts, outcome.status);
    if (std::chrono::steady_clock::now() - last_status > std::chrono::seconds(2)) {
      writeStatus(status_path, subjects, first, last, rows);
      last_status = std::chrono::steady_clock::now();
    }
    progress.print(counts, done, jobs.size(), false);
  });
  writeStatus(status_path, subjects, first, last, rows);
  progress.print(counts, done, jobs.size(), true);
  return counts;
}

}  // namespace girdle::study
