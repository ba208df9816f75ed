#pragma once

#include <random>
#include <vector>

namespace contextslam::mapping {

// Normalised weights exp(gain·(l_i − max l)) / Σ from log weights 'log_weights'. 'gain' < 1
// flattens them (GMapping divides by obsSigmaGain × particle count), so that a filter does not
// lose its diversity on the over-confident beam-independence likelihood.
std::vector<double> NormalizeLogWeights(const std::vector<double>& log_weights, double gain);

// N_eff = 1 / Σ w_i² of normalised weights: the number of particles that effectively count.
double EffectiveSampleSize(const std::vector<double>& weights);

// Low-variance (systematic) resampling: the indices of the particles to copy, one per particle,
// in ascending order. A particle of weight w is copied ⌊N·w⌋ or ⌈N·w⌉ times.
std::vector<std::size_t> LowVarianceResample(const std::vector<double>& weights, std::mt19937_64& rng);

}  // namespace contextslam::mapping
