// Whitespace trimming, case folding and value clipping shared by the text readers (model, motion, storage, OpenSim XML, EMG,
// variant and study files).
#pragma once

#include <cctype>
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

/// `s` in lower case (ASCII), for names matched without regard to case.
inline std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// `s` as an error message shows a value from a file: whole up to 60 characters, else its
/// first 40 and its length (a 10 MB token must not make a 10 MB error line).
inline std::string clipForMessage(const std::string& s) {
  if (s.size() <= 60) return s;
  return s.substr(0, 40) + "... (" + std::to_string(s.size()) + " characters)";
}

}  // namespace girdle
