// Models compiled into the library, so that the default job needs no file: the text of
// models/<name>.yaml at build time.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "multibody/model.hpp"
#include "muscles/musculoskeletal_model.hpp"

namespace girdle {

/// Names of the built-in models ("quental2012", ...).
std::vector<std::string> builtinModelNames();
/// The YAML text of a built-in model, if `name` is one.
std::optional<std::string> builtinModelText(const std::string& name);
/// True for an OpenSim model file, recognised by its extension (docs/osim-import.md).
bool isOsimFile(const std::string& path);
/// A model given either as a file path or as the name of a built-in model.
Model loadModel(const std::string& path_or_name);
/// The same with the model's muscles (an empty segment list if the file has none).
MusculoskeletalModel loadMusculoskeletalModel(const std::string& path_or_name);

}  // namespace girdle
