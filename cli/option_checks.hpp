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

/// A finite number (an angle, a coordinate).
inline CLI::Validator finiteNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (!parseFiniteNumber(text, v)) return "must be a finite number, got '" + text + "'";
        return {};
      },
      "NUMBER", "FiniteNumber");
}

/// The options --elbow-deg and --forearm-deg of the landmark commands: the elbow flexion and
/// forearm rotation held when a landmark file has no forearm landmark (motion/forearm_hold.hpp);
/// NaN (not given): the model's reference pose.
inline void addForearmHoldOptions(CLI::App* app, double& elbow_deg, double& forearm_deg) {
  app->add_option("--elbow-deg", elbow_deg,
                  "elbow flexion to hold when the file has no forearm landmark (US, RS) (deg; default the model's "
                  "reference pose)")
      ->check(finiteNumber());
  app->add_option("--forearm-deg", forearm_deg,
                  "forearm rotation to hold when the file has no forearm landmark (deg; default the model's reference "
                  "pose)")
      ->check(finiteNumber());
}

}  // namespace girdle::cli
