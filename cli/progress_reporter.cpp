#include "cli/progress_reporter.hpp"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace girdle::cli {

ProgressReporter::ProgressReporter(const std::string& style) {
  if (style == "jsonl") jsonl_ = true;
  else if (style == "auto") terminal_ = isatty(STDERR_FILENO) != 0;
  else if (style != "none") throw std::invalid_argument("--progress must be auto, jsonl or none, got '" + style + "'");
}

ProgressReporter::~ProgressReporter() {
  if (drew_) std::fputs("\n", stderr);
}

std::function<void(const SolveProgress&)> ProgressReporter::callback() {
  if (!jsonl_ && !terminal_) return {};
  return [this](const SolveProgress& p) { report(p); };
}

void ProgressReporter::report(const SolveProgress& p) {
  const bool per_frame = p.mode == SharingMode::PerFrame;
  if (jsonl_) {
    std::fprintf(stderr, "{\"mode\": \"%s\", \"frames_done\": %d, \"frames\": %d, \"iteration\": %d, \"elapsed_s\": %.3f}\n",
                 per_frame ? "per-frame" : "global", p.frames_done, p.frames, p.iteration, p.elapsed_s);
    return;
  }
  // A terminal: redraw at most ten times a second, and always for the last frame.
  if (p.elapsed_s - last_drawn_s_ < 0.1 && !(per_frame && p.frames_done == p.frames)) return;
  last_drawn_s_ = p.elapsed_s;
  drew_ = true;
  if (per_frame) {
    const double left = p.frames_done > 0 ? p.elapsed_s / p.frames_done * (p.frames - p.frames_done) : 0.0;
    std::fprintf(stderr, "\r  frame %d/%d, %.1f s, about %.1f s left   ", p.frames_done, p.frames, p.elapsed_s, left);
  } else {
    // An interior-point solve has no known length; the convex QPs here take 20-40 iterations.
    std::fprintf(stderr, "\r  %d frames, Ipopt iteration %d, %.1f s   ", p.frames, p.iteration, p.elapsed_s);
  }
  std::fflush(stderr);
}

}  // namespace girdle::cli
