#pragma once
// glint's seeded random numbers, identical on every machine, compiler and
// standard library (std::mt19937 is portable, but std::uniform_real_distribution
// and std::normal_distribution are not, so glint does not use them).
//
// Algorithm: xoshiro256** (Blackman and Vigna, 2018), its 256-bit state filled
// from the seed by SplitMix64 as its authors recommend. Doubles in [0, 1) take
// the top 53 bits; Gaussians come from Marsaglia's polar method with
// glint's portable logarithm. A (seed, stream) pair names an independent
// sequence, so parallel or tiled work can give every row or tile its own
// stream and stay identical for any thread count.

#include <array>
#include <cstdint>

namespace glint {

// One SplitMix64 step: advances `state` by the golden-ratio increment and
// returns the mixed value (Steele, Lea and Flood, 2014).
std::uint64_t splitmix64(std::uint64_t& state);

// SplitMix64's finaliser alone: a stateless 64-bit hash with full avalanche,
// for deriving seeds (of a stream, a tile or a lattice point) from integers.
std::uint64_t mix64(std::uint64_t value);

class Random {
 public:
  explicit Random(std::uint64_t seed, std::uint64_t stream = 0);

  // The next 64 raw bits (xoshiro256**).
  std::uint64_t next_u64();

  // Uniform in [0, 1), a multiple of 2^-53.
  double uniform();
  // Uniform in [low, high).
  double uniform(double low, double high);
  // Uniform integer in [0, count), without modulo bias; count > 0.
  std::uint64_t below(std::uint64_t count);
  // Standard normal (mean 0, variance 1).
  double gaussian();

 private:
  std::array<std::uint64_t, 4> state_{};
  double spare_gaussian_ = 0;
  bool has_spare_gaussian_ = false;
};

}  // namespace glint
