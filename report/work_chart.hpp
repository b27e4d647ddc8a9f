// Positive and negative work per muscle segment as a diverging bar chart: one row per segment,
// concentric (positive) work to the right of zero, eccentric (negative) work to the left, the
// net value written at the end of the row. One shared scale, so segments compare directly.
#pragma once

#include <string>
#include <vector>

namespace girdle::report {

struct WorkRow {
  std::string segment;
  double positive_J = 0.0;  ///< ≥ 0
  double negative_J = 0.0;  ///< ≤ 0
  double net_J = 0.0;
};

/// One <svg> for all rows (in the given order). Non-finite values are drawn as zero.
std::string workChart(const std::vector<WorkRow>& rows, int width = 900);

}  // namespace girdle::report
