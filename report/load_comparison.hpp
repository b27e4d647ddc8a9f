// A predicted joint load against a measured one (instrumented implants, e.g. OrthoLoad).
//
// Time alignment: the predicted frame at t_pred is compared with the measurement at
//   t_meas = t_pred + offset_s,
// the measured series linearly interpolated there. `offset_s` is given, or found by
// `findTimeOffset`: the offset that maximises the Pearson correlation of the two resultants
// over their overlap, on a coarse grid over every offset that leaves at least
// `min_overlap_fraction` of the predicted duration inside the measured span, then refined on a
// grid of the measured sample spacing around the best coarse point.
//
// Frames compared: the predicted frames that were solved (`kept`), whose predicted resultant is
// finite, whose t_meas lies within the measured span, and not inside a gap of the measurement
// (bracketing samples further apart than `gap_factor` × the median sample spacing, as when rows
// were skipped). Every other frame is excluded and counted by reason.
//
// Metrics over the compared frames (d = predicted − measured, N):
//   rmse_N = sqrt(mean d²), bias_N = mean d, correlation = Pearson r (NaN below 2 frames or
//   with a constant series), rmse_percent = 100 rmse_N / measured peak, where the measured peak
//   is the largest measured resultant within the overlap (samples inside it and the values
//   interpolated at the compared frames). Peaks carry their time in both time bases and the
//   humeral elevation there (interpolated in the predicted frames). Components (when both sides
//   have them, in the same frame and sign convention: compared as given) get rmse, bias, r each.
// Against humeral elevation: the same metrics over the compared frames in elevation bands of
// `elevation_band_deg` (0–30°, 30–60°, ...), rising and lowering phases pooled.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace girdle::report {

/// A load over time: resultant, and optionally three components (all the same length).
struct LoadSeries {
  std::vector<double> time_s;
  std::vector<double> F_N;
  std::vector<double> Fx_N, Fy_N, Fz_N;  ///< empty when there are no components

  bool hasComponents() const { return !Fx_N.empty(); }
};

/// The prediction of a solve at its frames.
struct PredictedLoad {
  LoadSeries load;
  std::vector<double> elevation_deg;  ///< humeral elevation per frame; empty when unknown
  std::vector<bool> kept;             ///< frame solved (ok or within tolerance); empty: all
};

struct AlignmentOptions {
  double min_overlap_fraction = 0.5;  ///< of the predicted duration
  int coarse_steps = 500;             ///< coarse grid points over the search range (at most)
  double gap_factor = 5.0;            ///< see the header comment
};

struct TimeOffsetSearch {
  double offset_s = 0.0;
  double correlation = 0.0;                   ///< of the resultants at offset_s
  double range_lo_s = 0.0, range_hi_s = 0.0;  ///< offsets searched
  double coarse_step_s = 0.0, fine_step_s = 0.0;
  int evaluated = 0;  ///< offsets tried
  /// The best offset is an end of the range: the true optimum may lie outside it (too little
  /// overlap there), so look at the plot before trusting it.
  bool at_range_edge = false;
};

/// Throws std::invalid_argument when no offset leaves the required overlap (or it never has 3
/// comparable frames with a non-constant resultant).
TimeOffsetSearch findTimeOffset(const PredictedLoad& predicted, const LoadSeries& measured,
                                const AlignmentOptions& options = {});

enum class FrameStatus { kCompared, kNotSolved, kNonFinite, kOutsideMeasured, kInMeasuredGap };
/// "compared", "not_solved", "non_finite", "outside_measured", "measured_gap".
const char* frameStatusName(FrameStatus status);

struct ErrorMetrics {
  int n = 0;
  double rmse_N = 0.0, bias_N = 0.0, correlation = 0.0;
};

struct LoadPeak {
  double F_N = 0.0;
  double time_s = 0.0;           ///< predicted time base
  double measured_time_s = 0.0;  ///< measured time base (time_s + offset)
  double elevation_deg = 0.0;    ///< NaN when unknown
};

struct ElevationBand {
  double from_deg = 0.0, to_deg = 0.0;
  ErrorMetrics metrics;
  double mean_measured_N = 0.0, mean_predicted_N = 0.0;
};

struct LoadComparison {
  double offset_s = 0.0;
  // Per predicted frame (same order as the input):
  std::vector<FrameStatus> status;
  std::vector<double> measured_time_s;                       ///< t_pred + offset
  std::vector<double> measured_F_N;                          ///< interpolated; NaN outside/in a gap
  std::vector<std::array<double, 3>> measured_components_N;  ///< empty without components
  // Counts:
  int frames = 0, compared = 0, not_solved = 0, non_finite = 0, outside_measured = 0, in_measured_gap = 0;
  double measured_sample_spacing_s = 0.0;  ///< median
  // Resultant:
  ErrorMetrics resultant;
  double rmse_percent_of_measured_peak = 0.0;
  LoadPeak measured_peak, predicted_peak;
  // Components (both sides have them): x, y, z.
  bool has_components = false;
  std::array<ErrorMetrics, 3> components{};
  // Against humeral elevation (when the prediction has it).
  bool has_elevation = false;
  double elevation_band_deg = 30.0;
  std::vector<ElevationBand> elevation_bands;  ///< bands with at least one compared frame
};

/// Compares at the given offset. Throws std::invalid_argument when the series have unequal
/// lengths, the measured time does not increase, or no frame can be compared.
LoadComparison compareLoads(const PredictedLoad& predicted, const LoadSeries& measured, double offset_s,
                            const AlignmentOptions& options = {}, double elevation_band_deg = 30.0);

/// rmse, bias and Pearson r of predicted − measured over equal-length vectors.
ErrorMetrics errorMetrics(const std::vector<double>& predicted, const std::vector<double>& measured);

}  // namespace girdle::report
