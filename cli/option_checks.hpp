// CLI11 checks shared by the commands, so that a wrong argument is one clear line before any
// work starts: output files whose folder must exist and accept files, and positive numbers.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

#include "io/output_file.hpp"

namespace girdle::cli {

inline CLI::Validator writableFile() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        try {
          requireWritableFile(path);
          return {};
        } catch (const OutputError& e) {
          return e.what();
        }
      },
      "FILE (writable)", "WritableFile");
}

/// True if all of `text` is a finite number (then in `v`).
inline bool parseFiniteNumber(const std::string& text, double& v) {
  std::size_t used = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size() && std::isfinite(v);
}

/// A finite number > 0 (CLI11's PositiveNumber prints its whole double range in the message).
inline CLI::Validator positiveNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (!parseFiniteNumber(text, v) || !(v > 0.0)) return "must be a positive number, got '" + text + "'";
        return {};
      },
      "POSITIVE", "PositiveNumber");
}

}  // namespace girdle::cli
