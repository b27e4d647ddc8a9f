#include "io/text.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <system_error>

namespace girdle {

std::string trim(const std::string& s) {
  constexpr const char* kWhitespace = " \t\r\n\f\v";
  const auto b = s.find_first_not_of(kWhitespace);
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(kWhitespace) - b + 1);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string unquote(const std::string& s) {
  const std::string t = trim(s);
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') return trim(t.substr(1, t.size() - 2));
  return t;
}

std::string clipForMessage(const std::string& s) {
  if (s.size() <= 60) return s;
  return s.substr(0, 40) + "... (" + std::to_string(s.size()) + " characters)";
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

std::vector<std::string> splitWhitespace(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::vector<std::string> splitFields(const std::string& s, char separator) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (true) {
    const std::size_t e = s.find(separator, i);
    out.push_back(trim(s.substr(i, e == std::string::npos ? std::string::npos : e - i)));
    if (e == std::string::npos) break;
    i = e + 1;
  }
  return out;
}

std::optional<double> parseNumber(std::string_view text) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;  // from_chars does not take a leading '+'
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) return std::strtod(std::string(text).c_str(), nullptr);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

NumberList readNumberList(const std::string& text) {
  NumberList out;
  std::istringstream in(text);
  for (std::string word; in >> word;) {
    const auto x = parseNumber(word);
    if (!x || !std::isfinite(*x)) {
      out.bad_word = word;
      break;
    }
    out.values.push_back(*x);
  }
  return out;
}

std::string formatNumber(double x, NumberFormat format) {
  char buf[400];  // %.*f of 1e308 has 309 digits before the point
  switch (format.style) {
    case NumberFormat::Style::kShortest: {
      const auto r = std::to_chars(buf, buf + sizeof buf, x);
      return std::string(buf, r.ptr);
    }
    case NumberFormat::Style::kSignificant: std::snprintf(buf, sizeof buf, "%.*g", format.digits, x); return buf;
    case NumberFormat::Style::kDecimals: std::snprintf(buf, sizeof buf, "%.*f", format.digits, x); return buf;
  }
  return {};
}

}  // namespace girdle
