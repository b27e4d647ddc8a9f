// An output folder that a command creates before it computes (to check early that it can
// write there) must not stay behind, empty, when the command then fails: the guard removes
// the folders it saw missing, deepest first and only while empty, unless keep() was called.
#pragma once

#include <filesystem>
#include <system_error>
#include <vector>

namespace girdle::cli {

class NewFolderGuard {
 public:
  /// Notes which of `dir` and its parents do not exist yet (call before creating `dir`).
  explicit NewFolderGuard(const std::filesystem::path& dir) {
    for (std::filesystem::path p = dir; !p.empty() && !std::filesystem::exists(p); p = p.parent_path()) {
      missing_.push_back(p);
      if (p == p.parent_path()) break;
    }
  }
  NewFolderGuard(const NewFolderGuard&) = delete;
  NewFolderGuard& operator=(const NewFolderGuard&) = delete;
  ~NewFolderGuard() {
    if (kept_) return;
    std::error_code ec;  // a folder that is not empty (or not ours any more) stays
    for (const std::filesystem::path& p : missing_)
      if (std::filesystem::is_directory(p, ec) && std::filesystem::is_empty(p, ec)) std::filesystem::remove(p, ec);
  }
  /// The command wrote its results: the folders stay.
  void keep() { kept_ = true; }

 private:
  std::vector<std::filesystem::path> missing_;
  bool kept_ = false;
};

}  // namespace girdle::cli
