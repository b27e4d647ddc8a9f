#include "motion/measured_rows.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/text.hpp"

namespace girdle::motion {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class Token { kOk, kEmpty, kNan, kInfinite, kNotANumber };

Token parseToken(const std::string& raw, double& x) {
  const std::string tok = unquote(raw);
  if (tok.empty()) return Token::kEmpty;
  const auto number = parseNumber(tok);
  if (!number) {
    // parseNumber reads "nan"/"inf"; other spellings (e.g. "-nan(ind)", "NaN%") are NaN as
    // well if they hold nan.
    if (lower(tok).find("nan") != std::string::npos) return Token::kNan;
    return Token::kNotANumber;
  }
  x = *number;
  if (std::isnan(x)) return Token::kNan;
  if (std::isinf(x)) return Token::kInfinite;
  return Token::kOk;
}

const char* describe(Token t) {
  switch (t) {
    case Token::kEmpty: return "is empty";
    case Token::kNan: return "is NaN";
    case Token::kInfinite: return "is infinite";
    case Token::kNotANumber: return "is not a number";
    case Token::kOk: break;
  }
  return "";
}

}  // namespace

StorageHeader readStorageHeader(const std::vector<std::string>& lines, const std::string& source,
                                const std::string& kind) {
  int end = -1;
  for (int i = 0; i < static_cast<int>(lines.size()); ++i)
    if (lower(unquote(lines[i])) == "endheader") {
      end = i;
      break;
    }
  if (end < 0) throw MotionError(source + ": no 'endheader' line (not " + kind + ")");
  StorageHeader out;
  out.label_line = end + 1;
  while (out.label_line < static_cast<int>(lines.size()) && trim(lines[out.label_line]).empty()) ++out.label_line;
  if (out.label_line >= static_cast<int>(lines.size()))
    throw MotionError(source + ": no column labels after 'endheader'");
  std::string header;
  for (int i = 0; i <= out.label_line; ++i) header += lines[i] + "\n";
  out.table = readStorageString(header, source);  // header and labels only
  std::vector<std::string>& w = out.table.warnings;
  if (std::any_of(w.begin(), w.end(),
                  [](const std::string& x) { return x.find("no time column") != std::string::npos; }))
    throw MotionError(source + " line " + std::to_string(out.label_line + 1) +
                      ": the first column must be 'time' (got '" + out.table.labels[1] + "')");
  w.erase(std::remove_if(w.begin(), w.end(),
                         [](const std::string& x) { return x.find(" rows, the file has ") != std::string::npos; }),
          w.end());
  return out;
}

void MeasuredRows::storageRows(const std::vector<std::string>& lines, int first_line, std::size_t fields) {
  for (int i = first_line; i < static_cast<int>(lines.size()); ++i) {
    const auto tok = splitWhitespace(lines[i]);
    if (tok.empty()) continue;
    std::string problem;
    if (tok.size() != fields)
      problem = "the row has " + std::to_string(tok.size()) + " values for " + std::to_string(fields) + " columns";
    row(i + 1, tok[0], std::vector<std::string>(tok.begin() + 1, tok.end()), problem);
  }
}

MeasuredRows::MeasuredRows(std::string source, std::vector<std::string> columns, double limit, std::string unit)
    : source_(std::move(source)), columns_(std::move(columns)), limit_(limit), unit_(std::move(unit)) {}

void MeasuredRows::row(int line, const std::string& time_token, const std::vector<std::string>& values,
                       const std::string& count_problem) {
  const int data_row = ++rows_seen_;
  double t = 0.0;
  const Token tt = parseToken(time_token, t);
  const std::string at = source_ + " line " + std::to_string(line) + " (data row " + std::to_string(data_row);
  if (tt != Token::kOk) {
    issues_.push_back({-1, data_row, kNaN, "time",
                       at + "), column 'time': '" + unquote(time_token) + "' " + describe(tt) +
                           ": the row cannot be placed in time and is not used as a frame"});
    return;
  }
  if (!time_.empty() && !(t > time_.back())) {
    issues_.push_back({-1, data_row, t, "time",
                       at + "), column 'time': time " + formatNumber(t) + " s is not after " +
                           formatNumber(time_.back()) + " s of data row " + std::to_string(data_rows_.back()) +
                           " (time must increase): the row is not used as a frame"});
    return;
  }
  const int frame = static_cast<int>(time_.size());
  const std::string where = at + ", frame " + std::to_string(frame) + ", t = " + formatNumber(t) + " s)";
  std::vector<double> v(columns_.size(), kNaN);
  if (!count_problem.empty()) {
    issues_.push_back(
        {frame, data_row, t, "", where + ": " + count_problem + ": all its values are treated as missing"});
  } else {
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const Token k = c < values.size() ? parseToken(values[c], v[c]) : Token::kEmpty;
      if (k == Token::kOk && std::abs(v[c]) > limit_) {
        issues_.push_back({frame, data_row, t, columns_[c],
                           where + ", column '" + columns_[c] + "': " + formatNumber(v[c]) +
                               " is not plausible (beyond ±" + formatNumber(limit_) + " " + unit_ +
                               "): treated as missing"});
        v[c] = kNaN;
        continue;
      }
      if (k != Token::kOk) {
        v[c] = kNaN;
        const std::string shown = c < values.size() ? clipForMessage(unquote(values[c])) : std::string();
        issues_.push_back({frame, data_row, t, columns_[c],
                           where + ", column '" + columns_[c] + "': " +
                               (shown.empty() || k == Token::kEmpty ? std::string("value ") + describe(k)
                                                                    : "'" + shown + "' " + describe(k)) +
                               ": treated as missing"});
      }
    }
  }
  time_.push_back(t);
  rows_.push_back(std::move(v));
  data_rows_.push_back(data_row);
  lines_.push_back(line);
}

void MeasuredRows::finish(Eigen::VectorXd& time, Eigen::MatrixXd& values, std::vector<int>& data_rows,
                          std::vector<int>& lines, std::vector<FrameIssue>& issues) {
  const int n = static_cast<int>(time_.size());
  time = Eigen::Map<const Eigen::VectorXd>(time_.data(), n);
  values.resize(n, static_cast<Eigen::Index>(columns_.size()));
  for (int r = 0; r < n; ++r)
    for (std::size_t c = 0; c < columns_.size(); ++c) values(r, static_cast<Eigen::Index>(c)) = rows_[r][c];
  data_rows = data_rows_;
  lines = lines_;
  issues.insert(issues.end(), issues_.begin(), issues_.end());
}

double markerUnitScale(const std::string& units, const std::string& where) {
  const std::string u = lower(trim(units));
  if (u == "mm" || u == "millimeters" || u == "millimetres") return 1e-3;
  if (u == "cm") return 1e-2;
  if (u == "m" || u == "meters" || u == "metres") return 1.0;
  throw MotionError(where + ": unknown units '" + units + "' (mm, cm or m)");
}

void finishMarkerTable(MarkerTable& out, MeasuredRows& rows, double scale) {
  Eigen::MatrixXd v;
  rows.finish(out.time, v, out.data_rows, out.lines, out.issues);
  out.xyz = v * scale;
  // Labs declare more markers than they fill: a marker without a value in any frame gets one
  // issue instead of one per value.
  for (std::size_t i = 0; i < out.markers.size(); ++i) {
    if (out.hasValues(static_cast<int>(i))) continue;
    const std::string& m = out.markers[i];
    const auto first = rows.columns().begin() + static_cast<std::ptrdiff_t>(3 * i);
    out.issues.erase(
        std::remove_if(out.issues.begin(), out.issues.end(),
                       [&](const FrameIssue& f) { return std::find(first, first + 3, f.column) != first + 3; }),
        out.issues.end());
    out.issues.push_back(
        {-1, -1, 0.0, m, out.source + ", marker '" + m + "': declared but has no value in any frame, ignored"});
  }
}

}  // namespace girdle::motion
