#include "study/sampling.hpp"

#include <cmath>
#include <numeric>
#include <random>

namespace girdle::study {

namespace {

/// u in the open interval (0, 1) from 53 random bits.
double unitOpen(std::mt19937_64& engine) { return (static_cast<double>(engine() >> 11) + 0.5) * 0x1.0p-53; }

/// Fisher–Yates; the modulo's bias is below n / 2^64.
std::vector<int> permutation(int n, std::mt19937_64& engine) {
  std::vector<int> p(n);
  std::iota(p.begin(), p.end(), 0);
  for (int i = n - 1; i > 0; --i) {
    const auto j = static_cast<int>(engine() % static_cast<std::uint64_t>(i + 1));
    std::swap(p[i], p[j]);
  }
  return p;
}

}  // namespace

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double normalQuantile(double p) {
  if (!(p > 0.0 && p < 1.0)) return p == 0.0 ? -INFINITY : (p == 1.0 ? INFINITY : NAN);
  // Bisection on Φ: Φ is monotone and erfc accurate in both tails, so this converges to the
  // nearest double without the care a rational approximation needs near p = 0 or 1.
  double lo = -40.0, hi = 40.0;
  for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (normalCdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double quantile(const Distribution& d, double u) {
  switch (d.kind) {
    case Distribution::Kind::kUniform: return d.min + u * (d.max - d.min);
    case Distribution::Kind::kNormal: return d.mean + d.sd * normalQuantile(u);
    case Distribution::Kind::kTruncatedNormal: {
      const double a = normalCdf((d.min - d.mean) / d.sd), b = normalCdf((d.max - d.mean) / d.sd);
      const double x = d.mean + d.sd * normalQuantile(a + u * (b - a));
      return std::min(d.max, std::max(d.min, x));  // rounding at the ends
    }
  }
  return NAN;
}

std::vector<std::vector<double>> sampleInputs(const std::vector<SampledInput>& inputs, SamplingMethod method, int count,
                                              std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  const int k = static_cast<int>(inputs.size());
  std::vector<std::vector<double>> u(count, std::vector<double>(k));
  if (method == SamplingMethod::kMonteCarlo) {
    for (int i = 0; i < count; ++i)
      for (int j = 0; j < k; ++j) u[i][j] = unitOpen(engine);
  } else {
    for (int j = 0; j < k; ++j) {
      const std::vector<int> stratum = permutation(count, engine);
      for (int i = 0; i < count; ++i) u[i][j] = (stratum[i] + unitOpen(engine)) / count;
    }
  }
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < k; ++j) u[i][j] = quantile(inputs[j].distribution, u[i][j]);
  return u;
}

}  // namespace girdle::study
