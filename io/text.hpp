// The small text helpers of every reader and writer (model, motion, storage, OpenSim XML, EMG,
// CSV, variant and study files), in one place so that a field is trimmed, a name folded, a
// number read and a number written the same way everywhere.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace girdle {

/// `s` without leading and trailing spaces, tabs, carriage returns, newlines, form feeds and
/// vertical tabs.
std::string trim(const std::string& s);

/// `s` in lower case (ASCII), for names matched without regard to case.
std::string lower(std::string s);

/// `s` trimmed, without one pair of enclosing double quotes (spreadsheets quote fields and
/// header lines), and trimmed again.
std::string unquote(const std::string& s);

/// `s` as an error message shows a value from a file: whole up to 60 characters, else its
/// first 40 and its length (a 10 MB token must not make a 10 MB error line).
std::string clipForMessage(const std::string& s);

/// The lines of a text (the CR of a CRLF line end removed).
std::vector<std::string> splitLines(const std::string& text);
/// The whitespace-separated words of a line.
std::vector<std::string> splitWhitespace(const std::string& s);
/// The fields of a line separated by `separator`, each trimmed; empty fields kept ("a,,b,"
/// has four). A CSV text with quoting is read by io/csv.hpp instead.
std::vector<std::string> splitFields(const std::string& s, char separator);

/// The whole of `text` as a number: decimal or exponent notation with an optional leading '+',
/// "nan" and "inf" as such; a value beyond the range of double is strtod's (±HUGE_VAL, or a
/// denormal or zero). nullopt for anything else (hexadecimal, spaces, trailing characters).
std::optional<double> parseNumber(std::string_view text);

/// The whitespace-separated words of a text as finite numbers (parseNumber), as OpenSim XML
/// writes vectors ("0 -9.80665 0"); `bad_word` is the first word that is not one (reading
/// stops there).
struct NumberList {
  std::vector<double> values;
  std::optional<std::string> bad_word;
};
NumberList readNumberList(const std::string& text);

/// How formatNumber writes a double: the shortest text that reads back as the same double
/// (std::to_chars), `digits` significant digits (printf's %.*g, what an ostream with
/// setprecision writes) or `digits` decimals (printf's %.*f). NaN and infinities are written
/// "nan", "-nan", "inf" and "-inf" in all three.
struct NumberFormat {
  enum class Style { kShortest, kSignificant, kDecimals };
  Style style = Style::kShortest;
  int digits = 0;
};
constexpr NumberFormat kShortestNumber{};
constexpr NumberFormat significantDigits(int digits) { return {NumberFormat::Style::kSignificant, digits}; }
constexpr NumberFormat fixedDecimals(int digits) { return {NumberFormat::Style::kDecimals, digits}; }

/// `x` as text in `format` (the one number formatter of every file girdle writes).
std::string formatNumber(double x, NumberFormat format = kShortestNumber);

}  // namespace girdle
