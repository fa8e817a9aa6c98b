// Distributions over a caller's std::mt19937_64 whose results are bit-identical across standard
// libraries (std::uniform_real_distribution and std::normal_distribution are implementation-defined).
#pragma once

#include <random>

namespace gaitforge::sim {

// Uniform in [lo, hi), from the top 53 bits of one draw.
double uniform_real(std::mt19937_64& rng, double lo, double hi);

// Standard normal by the Box-Muller transform (two draws per value; no cached spare).
double standard_normal(std::mt19937_64& rng);

}  // namespace gaitforge::sim
