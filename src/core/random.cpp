#include <glint/core/random.h>

#include <cmath>

#include <glint/core/portable_math.h>

namespace glint {
namespace {

constexpr std::uint64_t golden_gamma = 0x9E3779B97F4A7C15ull;

std::uint64_t rotate_left(std::uint64_t value, int bits) { return (value << bits) | (value >> (64 - bits)); }

}  // namespace

std::uint64_t mix64(std::uint64_t value) {
  value = (value ^ (value >> 30)) * 0xBF58476D1CE4E5B9ull;
  value = (value ^ (value >> 27)) * 0x94D049BB133111EBull;
  return value ^ (value >> 31);
}

std::uint64_t splitmix64(std::uint64_t& state) {
  state += golden_gamma;
  return mix64(state);
}

Random::Random(std::uint64_t seed, std::uint64_t stream) {
  // Distinct streams start SplitMix64 from unrelated points; stream 0 is the seed itself.
  std::uint64_t seeder = stream == 0 ? seed : seed ^ mix64(stream * golden_gamma + 0x5851F42D4C957F2Dull);
  for (std::uint64_t& word : state_) word = splitmix64(seeder);
}

std::uint64_t Random::next_u64() {
  const std::uint64_t result = rotate_left(state_[1] * 5, 7) * 9;
  const std::uint64_t shifted = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= shifted;
  state_[3] = rotate_left(state_[3], 45);
  return result;
}

double Random::uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double Random::uniform(double low, double high) { return low + (high - low) * uniform(); }

std::uint64_t Random::below(std::uint64_t count) {
  // Reject the lowest (2^64 mod count) values so every residue is equally likely.
  const std::uint64_t threshold = (0 - count) % count;
  for (;;) {
    const std::uint64_t value = next_u64();
    if (value >= threshold) return value % count;
  }
}

double Random::gaussian() {
  if (has_spare_gaussian_) {
    has_spare_gaussian_ = false;
    return spare_gaussian_;
  }
  // Marsaglia's polar method: a uniform point in the unit disc, mapped to two normals.
  for (;;) {
    const double u = 2 * uniform() - 1;
    const double v = 2 * uniform() - 1;
    const double s = u * u + v * v;
    if (s >= 1 || s == 0) continue;
    const double factor = std::sqrt(-2 * portable_log(s) / s);
    spare_gaussian_ = v * factor;
    has_spare_gaussian_ = true;
    return u * factor;
  }
}

}  // namespace glint
