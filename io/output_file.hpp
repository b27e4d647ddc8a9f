// Result files as every command writes them: the destination is checked before the work
// starts (so a long computation never ends in "cannot write"), and the text goes to
// NAME.partial first and is renamed when complete, so a file that carries a result's name is
// always a finished one; an interrupted run leaves only *.partial files behind.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace girdle {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Throws OutputError ("cannot write PATH: reason") unless a new file can be created next to
/// `file` (its folder exists and accepts files; `file` is not a folder).
void requireWritableFile(const std::filesystem::path& file);

/// Creates `dir` (and its parents) if needed; throws OutputError unless it accepts files.
void requireWritableFolder(const std::filesystem::path& dir);

/// Writes `text` to `file`.partial and renames it to `file`; throws OutputError on failure
/// (and removes the partial file).
void writeFileAtomically(const std::filesystem::path& file, const std::string& text);

}  // namespace girdle
