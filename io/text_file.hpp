// Reading a whole input file as text, for every reader of the project: one place that tells a
// missing file, a folder given as a file and a read error apart, so that each reader's error
// names the real cause (a folder used to be read as an empty file).
#pragma once

#include <optional>
#include <string>

namespace girdle {

/// The file's bytes, or the reason it cannot be read ("cannot open the file", "is a folder,
/// not a file", "read error") in `problem`.
std::optional<std::string> readTextFile(const std::string& path, std::string& problem);

}  // namespace girdle
