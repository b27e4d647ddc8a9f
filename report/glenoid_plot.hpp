// The GH reaction's path on the glenoid: the Lippitt & Matsen stability polygon in the ratio
// plane (shear/compression along e90 horizontally, along e0 = superior vertically) with one
// point per frame, coloured from early (light) to late (dark) in time.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace girdle::report {

struct GlenoidPoint {
  double time_s = 0.0;
  double ratio_e0 = 0.0;   ///< shear/compression along e0 (0°, superior)
  double ratio_e90 = 0.0;  ///< along e90 (90°)
};

/// A square <svg> with the polygon of `ratios` (limits at 0°, 45°, …, 315°), the 8 direction
/// spokes labelled with their limits, and the points (non-finite ones are left out: frames
/// without compression have no ratio). `ninety_label` names the 90° side (e.g. "anterior").
/// `polygon_title` is the polygon's tooltip (escaped here).
std::string glenoidPlot(const std::array<double, 8>& ratios, const std::vector<GlenoidPoint>& points,
                        const std::string& ninety_label, const std::string& two_seventy_label, int size = 440,
                        const std::string& polygon_title = "stability limits (Lippitt & Matsen 1993)");

}  // namespace girdle::report
