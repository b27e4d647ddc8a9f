#include "cli/progress_reporter.hpp"

#include <unistd.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace girdle::cli {

namespace {
void printRecord(const nlohmann::json& j) {
  std::fputs((j.dump() + "\n").c_str(), stderr);
  std::fflush(stderr);
}
}  // namespace

ProgressReporter::ProgressReporter(const std::string& style) {
  if (style == "jsonl")
    jsonl_ = true;
  else if (style == "auto")
    terminal_ = isatty(STDERR_FILENO) != 0;
  else if (style != "none")
    throw std::invalid_argument("--progress must be auto, jsonl or none, got '" + style + "'");
}

ProgressReporter::~ProgressReporter() { endLine(); }

void ProgressReporter::endLine() {
  if (drew_) std::fputs("\n", stderr);
  drew_ = false;
}

std::function<void(const SolveProgress&)> ProgressReporter::callback() {
  if (!jsonl_ && !terminal_) return {};
  return [this](const SolveProgress& p) { report(p); };
}

void ProgressReporter::note(const std::string& text, bool quiet) {
  if (jsonl_) return printRecord({{"event", "note"}, {"message", text}});
  if (quiet) return;
  endLine();
  std::fprintf(stderr, "girdle solve: %s\n", text.c_str());
}

void ProgressReporter::start(int frames, const std::string& mode) {
  if (jsonl_) printRecord({{"event", "start"}, {"mode", mode}, {"frames", frames}});
}

void ProgressReporter::finish(const std::string& status, int frames, int failed_frames, int acceptable_frames,
                              double seconds, int exit_code) {
  if (!jsonl_) return;
  printRecord({{"event", "end"},
               {"status", status},
               {"frames", frames},
               {"failed_frames", failed_frames},
               {"acceptable_frames", acceptable_frames},
               {"total_seconds", seconds},
               {"exit_code", exit_code}});
}

void ProgressReporter::report(const SolveProgress& p) {
  const bool per_frame = p.mode == SharingMode::kPerFrame;
  if (jsonl_) {
    printRecord({{"event", "progress"},
                 {"mode", per_frame ? "per-frame" : "global"},
                 {"frames_done", p.frames_done},
                 {"frames", p.frames},
                 {"iteration", p.iteration},
                 {"elapsed_s", p.elapsed_s}});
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
