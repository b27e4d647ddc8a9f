// Sampling of virtual populations: quantile functions, Latin hypercube strata, reproducibility.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "study/sampling.hpp"

using namespace girdle::study;

TEST(StudySampling, NormalQuantileInvertsTheCdf) {
  // Φ⁻¹(0.975) = 1.959963984540054 (tables); Φ⁻¹ is odd about 0.5.
  EXPECT_NEAR(normalQuantile(0.975), 1.959963984540054, 1e-12);
  EXPECT_NEAR(normalQuantile(0.5), 0.0, 1e-15);
  for (double p : {1e-12, 1e-6, 0.01, 0.3, 0.77, 0.999999})
    EXPECT_NEAR(normalCdf(normalQuantile(p)), p, 1e-14 + 1e-12 * p) << p;
  // Symmetry where 1 − p is exact in binary.
  for (double p : {0.0078125, 0.25, 0.3125}) EXPECT_NEAR(normalQuantile(p), -normalQuantile(1.0 - p), 1e-12) << p;
  EXPECT_NEAR(normalQuantile(1e-12), -7.034483825301131, 1e-9);  // tables: Φ⁻¹(10⁻¹²)
}

TEST(StudySampling, TruncatedNormalStaysInsideAndMatchesItsCdf) {
  Distribution d;
  d.kind = Distribution::Kind::kTruncatedNormal;
  d.mean = 10, d.sd = 5, d.min = 0, d.max = 25;
  const double a = normalCdf(-2.0), b = normalCdf(3.0);
  for (double u : {1e-9, 0.1, 0.5, 0.9, 1 - 1e-9}) {
    const double x = quantile(d, u);
    EXPECT_GE(x, 0.0);
    EXPECT_LE(x, 25.0);
    EXPECT_NEAR((normalCdf((x - 10) / 5) - a) / (b - a), u, 1e-9);
  }
}

TEST(StudySampling, LatinHypercubePutsOneSubjectInEachStratum) {
  std::vector<SampledInput> in(3);
  in[0].distribution = {Distribution::Kind::kUniform, 1.4, 2.0, 0, 1};
  in[1].distribution = {Distribution::Kind::kUniform, 0.0, 25.0, 0, 1};
  in[2].distribution = {Distribution::Kind::kNormal, 0, 0, 79.0, 10.0};
  const int n = 50;
  const auto x = sampleInputs(in, SamplingMethod::kLatinHypercube, n, 2);
  ASSERT_EQ(x.size(), static_cast<std::size_t>(n));
  for (int j = 0; j < 3; ++j) {
    std::set<int> strata;
    for (int i = 0; i < n; ++i) {
      double u = 0.0;
      if (j < 2)
        u = (x[i][j] - in[j].distribution.min) / (in[j].distribution.max - in[j].distribution.min);
      else
        u = normalCdf((x[i][j] - 79.0) / 10.0);
      strata.insert(static_cast<int>(std::floor(u * n)));
    }
    EXPECT_EQ(strata.size(), static_cast<std::size_t>(n)) << "input " << j;
  }
  // The inputs are paired at random, not in the same stratum order.
  std::vector<double> c0, c1;
  for (const auto& r : x) c0.push_back(r[0]), c1.push_back(r[1]);
  EXPECT_FALSE(std::is_sorted(c0.begin(), c0.end()));
  EXPECT_NE(std::distance(c0.begin(), std::max_element(c0.begin(), c0.end())),
            std::distance(c1.begin(), std::max_element(c1.begin(), c1.end())));
}

TEST(StudySampling, SameSeedSameSubjectsOtherSeedOthers) {
  std::vector<SampledInput> in(2);
  in[0].distribution = {Distribution::Kind::kUniform, 0.0, 1.0, 0, 1};
  in[1].distribution = {Distribution::Kind::kUniform, 20.0, 37.0, 0, 1};
  for (auto m : {SamplingMethod::kMonteCarlo, SamplingMethod::kLatinHypercube}) {
    const auto a = sampleInputs(in, m, 20, 11), b = sampleInputs(in, m, 20, 11), c = sampleInputs(in, m, 20, 12);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    for (const auto& r : a) {
      EXPECT_GT(r[0], 0.0);
      EXPECT_LT(r[0], 1.0);
      EXPECT_GT(r[1], 20.0);
      EXPECT_LT(r[1], 37.0);
    }
  }
  // Monte Carlo: the mean of many uniform draws is near the middle (4 standard errors).
  const auto many = sampleInputs(in, SamplingMethod::kMonteCarlo, 4000, 3);
  double mean = 0.0;
  for (const auto& r : many) mean += r[0] / 4000.0;
  EXPECT_NEAR(mean, 0.5, 4 * std::sqrt(1.0 / 12.0 / 4000.0));
}
