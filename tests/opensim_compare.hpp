// OpenSim's comparison of a result with a standard (Storage::compareColumnRMS): per column,
// RMS = sqrt(Σ (ours − std)² / (N − 1)), the standard row taken at each of our times.
// Shared by the OpenSim peer tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "io/storage.hpp"

namespace girdle {

/// A std row is "at" one of our times when the times differ by less than this (s).
inline constexpr double kTimeMatch = 1e-9;

struct ColumnRms {
  std::string label;
  double rms = 0.0;
};

/// Per-column RMS of `ours` − `standard` over ours' first `frames` rows (all if negative;
/// OpenSim's N − 1 form), for every column of the standard; the standard row is the one
/// nearest in time.
inline std::vector<ColumnRms> compareWithStandard(const Table& ours, const Table& standard, int frames = -1) {
  const int n = frames < 0 ? ours.rows() : std::min(frames, ours.rows());
  std::vector<int> std_row(n);
  for (int f = 0; f < n; ++f) {
    std_row[f] = standard.nearestRow(ours.data(f, 0));
    EXPECT_LT(std::abs(standard.data(std_row[f], 0) - ours.data(f, 0)), kTimeMatch)
        << "no standard row at t = " << ours.data(f, 0);
  }
  std::vector<ColumnRms> out;
  for (int c = 1; c < standard.columns(); ++c) {
    const std::string& label = standard.labels[c];
    const auto ours_col = ours.findColumn(label);
    EXPECT_TRUE(ours_col.has_value()) << "girdle has no column " << label;
    if (!ours_col) continue;
    double sum = 0.0;
    for (int f = 0; f < n; ++f) {
      const double d = ours.data(f, *ours_col) - standard.data(std_row[f], c);
      sum += d * d;
    }
    out.push_back({label, std::sqrt(sum / std::max(1, n - 1))});
  }
  return out;
}

/// Prints every column's RMS and the worst, asserts each below `tolerance`, and returns
/// the worst.
inline double reportAndCheck(const std::string& what, const std::vector<ColumnRms>& rms, double tolerance) {
  std::ostringstream s;
  s << std::scientific << std::setprecision(2);
  s << "[ girdle vs " << what << " ] per-column RMS (" << rms.size() << " columns, tolerance " << tolerance << "):\n";
  const ColumnRms* worst = nullptr;
  for (const ColumnRms& c : rms) {
    s << "    " << std::left << std::setw(40) << c.label << " " << c.rms << "\n";
    if (!worst || c.rms > worst->rms) worst = &c;
    EXPECT_LT(c.rms, tolerance) << what << " column " << c.label;
  }
  if (worst) s << "  worst: " << worst->label << " RMS " << worst->rms << "\n";
  std::cout << s.str();
  EXPECT_FALSE(rms.empty());
  return worst ? worst->rms : 0.0;
}

/// The named columns of a table (times `scale`), one matrix column each.
inline Eigen::MatrixXd columns(const Table& t, const std::vector<std::string>& labels, double scale = 1.0) {
  Eigen::MatrixXd m(t.rows(), static_cast<Eigen::Index>(labels.size()));
  for (std::size_t j = 0; j < labels.size(); ++j)
    m.col(static_cast<Eigen::Index>(j)) = scale * t.data.col(t.column(labels[j]));
  return m;
}

}  // namespace girdle
