// Whitespace trimming shared by the text readers (model, motion, storage, OpenSim XML, EMG,
// variant and study files).
#pragma once

#include <string>

namespace girdle {

/// `s` without leading and trailing spaces, tabs, carriage returns, newlines, form feeds and
/// vertical tabs.
inline std::string trim(const std::string& s) {
  constexpr const char* kWhitespace = " \t\r\n\f\v";
  const auto b = s.find_first_not_of(kWhitespace);
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(kWhitespace) - b + 1);
}

}  // namespace girdle
