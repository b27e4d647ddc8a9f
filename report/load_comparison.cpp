#include "report/load_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "io/text.hpp"

namespace girdle::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string brief(double x) { return formatNumber(x, significantDigits(6)); }

void checkSeries(const LoadSeries& s, const char* what) {
  const std::size_t n = s.time_s.size();
  if (s.F_N.size() != n) throw std::invalid_argument(std::string(what) + ": time and resultant differ in length");
  if (s.hasComponents() && (s.Fx_N.size() != n || s.Fy_N.size() != n || s.Fz_N.size() != n))
    throw std::invalid_argument(std::string(what) + ": components differ in length from time");
}

void checkInputs(const PredictedLoad& p, const LoadSeries& m) {
  checkSeries(p.load, "predicted load");
  checkSeries(m, "measured load");
  const std::size_t n = p.load.time_s.size();
  if (!p.elevation_deg.empty() && p.elevation_deg.size() != n)
    throw std::invalid_argument("predicted load: elevation differs in length from time");
  if (!p.kept.empty() && p.kept.size() != n)
    throw std::invalid_argument("predicted load: kept differs in length from time");
  if (n < 1) throw std::invalid_argument("predicted load: no frames");
  if (m.time_s.size() < 2) throw std::invalid_argument("measured load: fewer than 2 samples");
  for (std::size_t i = 1; i < m.time_s.size(); ++i)
    if (!(m.time_s[i] > m.time_s[i - 1])) throw std::invalid_argument("measured load: time does not increase");
}

double medianSpacing(const std::vector<double>& t) {
  std::vector<double> d(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i) d[i - 1] = t[i] - t[i - 1];
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

// The measured series at one time: linear between the bracketing samples.
struct Interpolated {
  FrameStatus status = FrameStatus::kCompared;
  double F_N = kNaN;
  std::array<double, 3> c_N{kNaN, kNaN, kNaN};
};

Interpolated interpolate(const LoadSeries& m, double t, double gap_limit_s) {
  Interpolated out;
  const auto& ts = m.time_s;
  if (!(t >= ts.front() && t <= ts.back())) {
    out.status = FrameStatus::kOutsideMeasured;
    return out;
  }
  std::size_t hi = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
  if (hi == ts.size()) hi = ts.size() - 1;  // t == the last sample
  const std::size_t lo = hi - 1;
  if (ts[hi] - ts[lo] > gap_limit_s) {
    out.status = FrameStatus::kInMeasuredGap;
    return out;
  }
  const double w = (t - ts[lo]) / (ts[hi] - ts[lo]);
  const auto lerp = [&](const std::vector<double>& v) { return (1.0 - w) * v[lo] + w * v[hi]; };
  out.F_N = lerp(m.F_N);
  if (m.hasComponents()) out.c_N = {lerp(m.Fx_N), lerp(m.Fy_N), lerp(m.Fz_N)};
  return out;
}

FrameStatus predictedStatus(const PredictedLoad& p, std::size_t i) {
  if (!p.kept.empty() && !p.kept[i]) return FrameStatus::kNotSolved;
  if (!std::isfinite(p.load.F_N[i])) return FrameStatus::kNonFinite;
  return FrameStatus::kCompared;
}

// Pearson r of the resultants over the frames comparable at `offset_s` (NaN below 3 frames).
double correlationAt(const PredictedLoad& p, const LoadSeries& m, double offset_s, double gap_limit_s) {
  std::vector<double> a, b;
  for (std::size_t i = 0; i < p.load.time_s.size(); ++i) {
    if (predictedStatus(p, i) != FrameStatus::kCompared) continue;
    const Interpolated s = interpolate(m, p.load.time_s[i] + offset_s, gap_limit_s);
    if (s.status != FrameStatus::kCompared) continue;
    a.push_back(p.load.F_N[i]);
    b.push_back(s.F_N);
  }
  if (a.size() < 3) return kNaN;
  return errorMetrics(a, b).correlation;
}

// Elevation at predicted time t, linear in the frames (NaN without elevation or outside).
double elevationAt(const PredictedLoad& p, double t) {
  if (p.elevation_deg.empty()) return kNaN;
  const auto& ts = p.load.time_s;
  if (ts.size() == 1) return t == ts[0] ? p.elevation_deg[0] : kNaN;
  if (!(t >= ts.front() && t <= ts.back())) return kNaN;
  std::size_t hi = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
  if (hi == ts.size()) hi = ts.size() - 1;
  const std::size_t lo = hi - 1;
  const double w = ts[hi] > ts[lo] ? (t - ts[lo]) / (ts[hi] - ts[lo]) : 0.0;
  return (1.0 - w) * p.elevation_deg[lo] + w * p.elevation_deg[hi];
}

}  // namespace

const char* frameStatusName(FrameStatus status) {
  switch (status) {
    case FrameStatus::kCompared: return "compared";
    case FrameStatus::kNotSolved: return "not_solved";
    case FrameStatus::kNonFinite: return "non_finite";
    case FrameStatus::kOutsideMeasured: return "outside_measured";
    case FrameStatus::kInMeasuredGap: return "measured_gap";
  }
  return "?";
}

ErrorMetrics errorMetrics(const std::vector<double>& predicted, const std::vector<double>& measured) {
  ErrorMetrics e;
  e.n = static_cast<int>(predicted.size());
  if (e.n == 0) return {0, kNaN, kNaN, kNaN};
  double sum_d = 0.0, sum_d2 = 0.0, mean_p = 0.0, mean_m = 0.0;
  for (int i = 0; i < e.n; ++i) {
    const double d = predicted[i] - measured[i];
    sum_d += d;
    sum_d2 += d * d;
    mean_p += predicted[i];
    mean_m += measured[i];
  }
  e.bias_N = sum_d / e.n;
  e.rmse_N = std::sqrt(sum_d2 / e.n);
  mean_p /= e.n;
  mean_m /= e.n;
  double spp = 0.0, smm = 0.0, spm = 0.0;
  for (int i = 0; i < e.n; ++i) {
    const double dp = predicted[i] - mean_p, dm = measured[i] - mean_m;
    spp += dp * dp;
    smm += dm * dm;
    spm += dp * dm;
  }
  // Clamped: rounding can put a perfect match a hair above 1.
  e.correlation = (e.n >= 2 && spp > 0.0 && smm > 0.0) ? std::clamp(spm / std::sqrt(spp * smm), -1.0, 1.0) : kNaN;
  return e;
}

TimeOffsetSearch findTimeOffset(const PredictedLoad& p, const LoadSeries& m, const AlignmentOptions& options) {
  checkInputs(p, m);
  const double tp0 = p.load.time_s.front(), tp1 = p.load.time_s.back();
  const double tm0 = m.time_s.front(), tm1 = m.time_s.back();
  const double need_s = options.min_overlap_fraction * (tp1 - tp0);
  TimeOffsetSearch s;
  // Offsets whose overlap [tp0 + o, tp1 + o] ∩ [tm0, tm1] is at least need_s long.
  s.range_lo_s = tm0 - tp1 + need_s;
  s.range_hi_s = tm1 - tp0 - need_s;
  // (which needs the measurement itself to be at least need_s long).
  if (tm1 - tm0 < need_s || s.range_lo_s > s.range_hi_s)
    throw std::invalid_argument("the measurement (" + brief(tm1 - tm0) + " s) is shorter than " +
                                brief(100.0 * options.min_overlap_fraction) + " % of the predicted duration (" +
                                brief(tp1 - tp0) + " s): no offset overlaps enough");
  const double dt = medianSpacing(m.time_s);
  const double gap_limit_s = options.gap_factor * dt;
  s.fine_step_s = dt;
  s.coarse_step_s = std::max(dt, (s.range_hi_s - s.range_lo_s) / std::max(1, options.coarse_steps));
  double best_r = -std::numeric_limits<double>::infinity(), best_o = kNaN;
  const auto tryOffset = [&](double o) {
    o = std::clamp(o, s.range_lo_s, s.range_hi_s);
    ++s.evaluated;
    const double r = correlationAt(p, m, o, gap_limit_s);
    if (std::isfinite(r) && r > best_r) best_r = r, best_o = o;
  };
  // Integer multiples of the step (no accumulated rounding), and the range's far end.
  const int coarse_n = static_cast<int>(std::floor((s.range_hi_s - s.range_lo_s) / s.coarse_step_s + 1e-9));
  for (int k = 0; k <= coarse_n; ++k) tryOffset(s.range_lo_s + k * s.coarse_step_s);
  tryOffset(s.range_hi_s);
  if (!std::isfinite(best_o))
    throw std::invalid_argument("no offset gives 3 comparable frames with a varying resultant");
  const double centre = best_o;
  const int fine_n = static_cast<int>(std::ceil(s.coarse_step_s / dt));
  for (int k = -fine_n; k <= fine_n; ++k) tryOffset(centre + k * dt);
  s.offset_s = best_o;
  s.correlation = best_r;
  s.at_range_edge = best_o - s.range_lo_s < 0.5 * dt || s.range_hi_s - best_o < 0.5 * dt;
  return s;
}

LoadComparison compareLoads(const PredictedLoad& p, const LoadSeries& m, double offset_s,
                            const AlignmentOptions& options, double elevation_band_deg) {
  checkInputs(p, m);
  LoadComparison c;
  c.offset_s = offset_s;
  c.measured_sample_spacing_s = medianSpacing(m.time_s);
  const double gap_limit_s = options.gap_factor * c.measured_sample_spacing_s;
  const std::size_t n = p.load.time_s.size();
  c.frames = static_cast<int>(n);
  c.has_components = p.load.hasComponents() && m.hasComponents();
  c.has_elevation = !p.elevation_deg.empty();
  c.elevation_band_deg = elevation_band_deg;
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < n; ++i) {
    const double tm = p.load.time_s[i] + offset_s;
    c.measured_time_s.push_back(tm);
    const Interpolated s = interpolate(m, tm, gap_limit_s);
    c.measured_F_N.push_back(s.F_N);
    if (m.hasComponents()) c.measured_components_N.push_back(s.c_N);
    FrameStatus st = predictedStatus(p, i);
    if (st == FrameStatus::kCompared) st = s.status;
    c.status.push_back(st);
    switch (st) {
      case FrameStatus::kCompared: ++c.compared, used.push_back(i); break;
      case FrameStatus::kNotSolved: ++c.not_solved; break;
      case FrameStatus::kNonFinite: ++c.non_finite; break;
      case FrameStatus::kOutsideMeasured: ++c.outside_measured; break;
      case FrameStatus::kInMeasuredGap: ++c.in_measured_gap; break;
    }
  }
  if (used.empty())
    throw std::invalid_argument("no predicted frame can be compared at offset " + brief(offset_s) + " s (" +
                                std::to_string(c.not_solved) + " not solved, " + std::to_string(c.outside_measured) +
                                " outside the measured time span)");
  const auto gather = [&](const std::vector<double>& v) {
    std::vector<double> out;
    for (std::size_t i : used) out.push_back(v[i]);
    return out;
  };
  const std::vector<double> pred_F = gather(p.load.F_N), meas_F = gather(c.measured_F_N);
  c.resultant = errorMetrics(pred_F, meas_F);

  // Peaks. Measured: samples within the overlap and the values at the compared frames.
  const std::size_t first = used.front(), last = used.back();
  c.predicted_peak.F_N = -std::numeric_limits<double>::infinity();
  c.measured_peak.F_N = -std::numeric_limits<double>::infinity();
  for (std::size_t i : used) {
    if (p.load.F_N[i] > c.predicted_peak.F_N)
      c.predicted_peak.F_N = p.load.F_N[i], c.predicted_peak.time_s = p.load.time_s[i];
    if (c.measured_F_N[i] > c.measured_peak.F_N)
      c.measured_peak.F_N = c.measured_F_N[i], c.measured_peak.time_s = p.load.time_s[i];
  }
  for (std::size_t j = 0; j < m.time_s.size(); ++j)
    if (m.time_s[j] >= c.measured_time_s[first] && m.time_s[j] <= c.measured_time_s[last] &&
        m.F_N[j] > c.measured_peak.F_N)
      c.measured_peak.F_N = m.F_N[j], c.measured_peak.time_s = m.time_s[j] - offset_s;
  for (LoadPeak* peak : {&c.predicted_peak, &c.measured_peak}) {
    peak->measured_time_s = peak->time_s + offset_s;
    peak->elevation_deg = elevationAt(p, peak->time_s);
  }
  c.rmse_percent_of_measured_peak = c.measured_peak.F_N > 0.0 ? 100.0 * c.resultant.rmse_N / c.measured_peak.F_N : kNaN;

  if (c.has_components) {
    const std::vector<double>* pc[3] = {&p.load.Fx_N, &p.load.Fy_N, &p.load.Fz_N};
    for (int k = 0; k < 3; ++k) {
      std::vector<double> a, b;
      for (std::size_t i : used)
        if (std::isfinite((*pc[k])[i])) a.push_back((*pc[k])[i]), b.push_back(c.measured_components_N[i][k]);
      c.components[k] = errorMetrics(a, b);
    }
  }

  if (c.has_elevation && elevation_band_deg > 0.0) {
    std::map<long, std::vector<std::size_t>> bands;
    for (std::size_t i : used)
      if (std::isfinite(p.elevation_deg[i]))
        bands[std::lround(std::floor(p.elevation_deg[i] / elevation_band_deg))].push_back(i);
    for (const auto& [k, frames] : bands) {
      ElevationBand b;
      b.from_deg = k * elevation_band_deg;
      b.to_deg = (k + 1) * elevation_band_deg;
      std::vector<double> a, mm;
      for (std::size_t i : frames) a.push_back(p.load.F_N[i]), mm.push_back(c.measured_F_N[i]);
      b.metrics = errorMetrics(a, mm);
      for (std::size_t i = 0; i < a.size(); ++i)
        b.mean_predicted_N += a[i] / a.size(), b.mean_measured_N += mm[i] / a.size();
      c.elevation_bands.push_back(b);
    }
  }
  return c;
}

}  // namespace girdle::report
