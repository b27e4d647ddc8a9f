// The study file (YAML, written by hand): which model and motion(s), which subjects — a list
// of variants or inputs sampled from distributions — and which outputs. docs/studies.md has
// the format; `girdle study plan` turns it into a subject table.
//
// A subject is a set of KEY=VALUE settings. A key that starts with "--" is an option of
// `girdle solve` (`--body-mass-kg: 70`, `--disable: SUPR,INFR`, `--no-stability: true`); any
// other key is a model or motion variant, passed as `--set KEY=VALUE` (height_m,
// rhythm_scale, head_radius_mm, ...), so new variant keys need no change here.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>
#include "multibody/error.hpp"

namespace girdle::study {

/// A problem with a study file or run folder, naming the file, line and key where known.
class StudyError : public Error {
 public:
  explicit StudyError(const std::string& message) : Error(message, "study error", ExitCode::kBadFile) {}
};

using Setting = std::pair<std::string, std::string>;  // key, value as text

struct Distribution {
  enum class Kind { kUniform, kNormal, kTruncatedNormal };
  Kind kind = Kind::kUniform;
  double min = 0.0, max = 1.0;  ///< uniform: the interval; truncated normal: the truncation
  double mean = 0.0, sd = 1.0;  ///< normal and truncated normal
};

struct SampledInput {
  std::string key;
  Distribution distribution;
  int line = 0;  ///< in the study file, for messages
};

enum class SamplingMethod { kMonteCarlo, kLatinHypercube };
const char* toString(SamplingMethod m);

/// One subject of the list form.
struct Variant {
  std::string id;  ///< may be empty: the plan numbers it
  std::vector<Setting> settings;
};

struct StudySpec {
  std::string source;  ///< the study file's path
  std::string name;
  std::string model = "quental2012";              ///< built-in name or path (resolved against the study file)
  std::vector<std::string> motions{"abduction"};  ///< "abduction" or motion files (resolved)
  std::vector<Setting> settings;                  ///< of every subject
  std::vector<Variant> variants;                  ///< the list form (or empty)
  // The sampled form.
  SamplingMethod method = SamplingMethod::kLatinHypercube;
  int count = 0;
  std::uint64_t seed = 0;
  std::vector<SampledInput> inputs;
  // Outputs.
  /// Curves kept per subject, as TABLE.COLUMN of `girdle solve`'s CSV tables, e.g.
  /// reactions_N.GH_f, forces.DLTa, gh_stability.margin; TABLE.* keeps a whole table.
  std::vector<std::string> curves{"reactions_N.GH_f"};
  /// Humeral elevations at which each curve is also reported as a number (seed 002: 30, 50, 70, 90).
  std::vector<double> at_elevation_deg;
  double timeout_s = 600.0;  ///< per subject
};

/// Reads and checks a study file; throws StudyError "FILE line N: key 'K': problem".
StudySpec readStudyFile(const std::string& path);
/// The same from text (source names it in messages; relative paths resolve against base_dir).
StudySpec parseStudy(const std::string& text, const std::string& source, const std::string& base_dir);

}  // namespace girdle::study
