// Progress of a long solve on stderr: a self-overwriting line on a terminal ("auto", quiet
// in logs and pipes), one JSON object per report ("jsonl", for scripts), or nothing.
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

 private:
  void report(const SolveProgress& p);
  bool jsonl_ = false, terminal_ = false, drew_ = false;
  double last_drawn_s_ = -1.0;
};

}  // namespace girdle::cli
