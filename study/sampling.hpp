// Inputs of a virtual population drawn from their distributions: Monte Carlo (independent
// draws) or Latin hypercube (each input's range cut into `count` equally probable strata,
// one draw per stratum, strata paired at random). Both map a uniform u in (0, 1) through the
// distribution's quantile function, so a uniform, normal and truncated normal input mix freely.
//
// Reproducible: the draws depend only on the seed, the method, the count and the inputs'
// order — std::mt19937_64's output sequence is fixed by the C++ standard, and the conversion
// to u and the shuffle are written out here (std::uniform_real_distribution and std::shuffle
// are not the same on every standard library).
#pragma once

#include <cstdint>
#include <vector>

#include "study/study_file.hpp"

namespace girdle::study {

/// Standard normal CDF Φ(x).
double normalCdf(double x);
/// Φ⁻¹(p) for p in (0, 1), to about machine precision.
double normalQuantile(double p);
/// The value of distribution d at cumulative probability u in (0, 1).
double quantile(const Distribution& d, double u);

/// count × inputs.size() values: row i is subject i, column j input j.
std::vector<std::vector<double>> sampleInputs(const std::vector<SampledInput>& inputs, SamplingMethod method, int count,
                                              std::uint64_t seed);

}  // namespace girdle::study
