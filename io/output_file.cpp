#include "io/output_file.hpp"

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <system_error>

namespace girdle {

namespace fs = std::filesystem;

namespace {

fs::path partialName(const fs::path& file) { return fs::path(file.string() + ".partial"); }

/// Creates and removes a probe file in `dir`: the only test that also holds for root, ACLs
/// and read-only mounts.
void probe(const fs::path& dir, const fs::path& shown) {
  const fs::path p = dir / ".girdle_write_test";
  bool ok = static_cast<bool>(std::ofstream(p));
  std::error_code ec;
  fs::remove(p, ec);
  if (!ok)
    throw OutputError("cannot write " + shown.string() + ": the folder " + dir.string() + " does not accept files");
}

/// Fault injection for the resume test (tests/study/run_study_tests.sh): with
/// GIRDLE_KILL_DURING_WRITE=N a process kills itself (SIGKILL, as an OOM killer or a power cut
/// would) halfway through its N-th atomic write, leaving a half-written partial file behind.
void killHalfwayIfAsked(std::ofstream& out, const std::string& text) {
  static const long nth = [] {
    const char* v = std::getenv("GIRDLE_KILL_DURING_WRITE");
    return v ? std::strtol(v, nullptr, 10) : 0L;
  }();
  static long writes = 0;
  if (nth <= 0 || ++writes != nth) return;
  out << text.substr(0, text.size() / 2);
  out.flush();
  std::raise(SIGKILL);
}

}  // namespace

void requireWritableFile(const fs::path& file) {
  if (file.empty()) throw OutputError("no output file given");
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw OutputError("cannot write " + file.string() + ": it is a folder");
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    throw OutputError("cannot write " + file.string() + ": no folder " + dir.string() +
                      (fs::exists(dir, ec) ? " (it is a file)" : ""));
  probe(dir, file);
}

void requireWritableFolder(const fs::path& dir) {
  if (dir.empty()) throw OutputError("no output folder given");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw OutputError("cannot write to the output folder " + dir.string() + (ec ? ": " + ec.message() : ""));
  probe(dir, dir);
}

void writeFileAtomically(const fs::path& file, const std::string& text) {
  const fs::path partial = partialName(file);
  std::error_code ec;
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError("cannot write " + file.string() + ": cannot create " + partial.string());
    killHalfwayIfAsked(out, text);
    out << text;
    out.close();
    if (!out) {
      fs::remove(partial, ec);
      throw OutputError("cannot write " + file.string() + ": write error (disk full?)");
    }
  }
  fs::rename(partial, file, ec);
  if (ec) {
    fs::remove(partial, ec);
    throw OutputError("cannot write " + file.string() + ": cannot rename " + partial.string() + ": " + ec.message());
  }
}

}  // namespace girdle
