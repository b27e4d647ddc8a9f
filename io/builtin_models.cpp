#include "io/builtin_models.hpp"

#include <filesystem>

#include "io/builtin_models_data.hpp"
#include "io/model_reader.hpp"

namespace girdle {

std::vector<std::string> builtinModelNames() {
  std::vector<std::string> names;
  for (const auto& entry : kBuiltinModels) names.emplace_back(entry.name);
  return names;
}

std::optional<std::string> builtinModelText(const std::string& name) {
  for (const auto& entry : kBuiltinModels)
    if (name == entry.name) return std::string(entry.text);
  return std::nullopt;
}

Model loadModel(const std::string& path_or_name) {
  if (!std::filesystem::exists(path_or_name))
    if (const auto text = builtinModelText(path_or_name)) return readModelString(*text, "built-in model " + path_or_name);
  return readModelFile(path_or_name);
}

MusculoskeletalModel loadMusculoskeletalModel(const std::string& path_or_name) {
  if (!std::filesystem::exists(path_or_name))
    if (const auto text = builtinModelText(path_or_name))
      return readMusculoskeletalModelString(*text, "built-in model " + path_or_name);
  return readMusculoskeletalModelFile(path_or_name);
}

}  // namespace girdle
