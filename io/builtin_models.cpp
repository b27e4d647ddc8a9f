#include "io/builtin_models.hpp"

#include <filesystem>

#include "io/builtin_models_data.hpp"
#include "io/model_reader.hpp"
#include "io/osim_muscle_reader.hpp"
#include "io/osim_reader.hpp"

namespace girdle {

bool isOsimFile(const std::string& path) { return std::filesystem::path(path).extension() == ".osim"; }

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
    if (const auto text = builtinModelText(path_or_name))
      return readModelString(*text, "built-in model " + path_or_name);
  if (isOsimFile(path_or_name)) return readOsimFile(path_or_name).model;
  return readModelFile(path_or_name);
}

MusculoskeletalModel loadMusculoskeletalModel(const std::string& path_or_name) {
  if (!std::filesystem::exists(path_or_name))
    if (const auto text = builtinModelText(path_or_name))
      return readMusculoskeletalModelString(*text, "built-in model " + path_or_name);
  if (isOsimFile(path_or_name)) {
    OsimModel osim = readOsimFile(path_or_name);
    std::vector<std::string> warnings;
    OsimForceSet forces = readOsimForceSetFile(path_or_name, osim, {}, warnings);
    return MusculoskeletalModel(std::move(osim.model), std::move(forces.muscles), std::move(forces.actuators));
  }
  return readMusculoskeletalModelFile(path_or_name);
}

}  // namespace girdle
