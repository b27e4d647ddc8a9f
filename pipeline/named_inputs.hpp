// Models and motions are given either as a file or by a built-in name. A word that is neither
// (no such file, no extension or folder, not a built-in) is most likely a misspelt name:
// instead of "cannot open the file", the error lists the built-in names and suggests the
// nearest one. Something that looks like a path ("x.yaml", "data/x") still goes to the
// file reader, whose message names the file.
#pragma once

#include <string>
#include <vector>

namespace girdle::pipeline {

/// True if `spec` looks like a name rather than a path: no folder and no extension.
bool looksLikeName(const std::string& spec);

/// Throws ModelError for a model name that is neither a file nor a built-in model.
void requireKnownModel(const std::string& spec);

/// Throws MotionError for a motion name that is neither a file nor one of `builtin`
/// (the built-in motions the command accepts, pipeline/builtin_motions.hpp).
void requireKnownMotion(const std::string& spec, const std::vector<std::string>& builtin);

}  // namespace girdle::pipeline
