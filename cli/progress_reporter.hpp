// Progress of a long solve on stderr: a self-overwriting line on a terminal ("auto", quiet
// in logs and pipes), one JSON object per line ("jsonl", for scripts), or nothing.
//
// In jsonl mode every line the solve writes to stderr is JSON, so that a script can parse
// each one: {"event": "start", ...} first, {"event": "progress", ...} per Ipopt iteration
// (global mode: "iteration" counts up; per-frame mode: "frames_done"), {"event": "note",
// "message": ...} for what would otherwise be a plain-text remark, and {"event": "end",
// "status": ...} last.
#pragma once

#include <functional>
#include <string>

#include "optim/sharing_solver.hpp"

namespace girdle::cli {

class ProgressReporter {
 public:
  /// style: "auto", "jsonl" or "none"; throws std::invalid_argument otherwise.
  explicit ProgressReporter(const std::string& style);
  ~ProgressReporter();  // ends the terminal line
  /// The callback for SolverOptions::progress (empty for "none" or auto off a terminal).
  std::function<void(const SolveProgress&)> callback();
  bool jsonl() const { return jsonl_; }
  /// A remark for the user: "girdle solve: TEXT" on stderr, or a note record in jsonl mode.
  /// `quiet` silences the plain-text form only.
  void note(const std::string& text, bool quiet);
  /// The first record (jsonl only): what is about to be solved.
  void start(int frames, const std::string& mode);
  /// Ends the terminal line before results are printed (idempotent).
  void endLine();
  /// The last record (jsonl only): the solve's status and frame counts.
  void finish(const std::string& status, int frames, int failed_frames, int acceptable_frames, double seconds,
              int exit_code);

 private:
  void report(const SolveProgress& p);
  bool jsonl_ = false, terminal_ = false, drew_ = false;
  double last_drawn_s_ = -1.0;
};

}  // namespace girdle::cli
