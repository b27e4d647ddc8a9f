#include "pipeline/named_inputs.hpp"

#include <algorithm>
#include <filesystem>

#include "io/builtin_models.hpp"
#include "motion/shoulder_kinematics.hpp"
#include "multibody/model_error.hpp"
#include "pipeline/nearest_name.hpp"

namespace girdle::pipeline {

namespace {
bool isOneOf(const std::string& s, const std::vector<std::string>& names) {
  return std::find(names.begin(), names.end(), s) != names.end();
}
}  // namespace

bool looksLikeName(const std::string& spec) {
  const std::filesystem::path p(spec);
  return !spec.empty() && !p.has_extension() && !p.has_parent_path();
}

void requireKnownModel(const std::string& spec) {
  const std::vector<std::string> names = builtinModelNames();
  if (std::filesystem::exists(spec) || isOneOf(spec, names) || !looksLikeName(spec)) return;
  throw ModelError(
      "model '" + spec + "'", "",
      "neither a model file nor a built-in model" + didYouMean(spec, names) + "; built-in models: " + joinNames(names));
}

void requireKnownMotion(const std::string& spec, const std::vector<std::string>& builtin) {
  if (std::filesystem::exists(spec) || isOneOf(spec, builtin) || !looksLikeName(spec)) return;
  throw motion::MotionError("--motion: no motion file or built-in motion named '" + spec + "'" +
                            didYouMean(spec, builtin) + "; built-in motions: " + joinNames(builtin));
}

}  // namespace girdle::pipeline
