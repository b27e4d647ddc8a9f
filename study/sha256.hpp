// SHA-256 (FIPS 180-4) of bytes, as lowercase hex: the manifest of a study run records the
// hashes of its study file, model and subject table, so a result can be traced to its inputs.
#pragma once

#include <string>
#include <string_view>

namespace girdle::study {

/// 64 lowercase hex digits.
std::string sha256Hex(std::string_view bytes);
/// sha256Hex of a file's bytes; throws std::runtime_error naming the file if it cannot be read.
std::string sha256OfFile(const std::string& path);

}  // namespace girdle::study
