#include <glint/core/fft.h>

#include <utility>
#include <vector>

#include <glint/core/portable_math.h>

namespace glint {

Status fft(std::span<std::complex<double>> data, bool inverse) {
  const std::size_t n = data.size();
  if (n == 0 || (n & (n - 1)) != 0 || n > max_fft_size)
    return make_error("fft: the size must be a power of two up to " + std::to_string(max_fft_size) + "; got " +
                      std::to_string(n));
  // Bit-reversal permutation, then log2(n) passes of butterflies.
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; (j & bit) != 0; bit >>= 1) j ^= bit;
    j |= bit;
    if (i < j) std::swap(data[i], data[j]);
  }
  const double sign = inverse ? 1.0 : -1.0;
  std::vector<std::complex<double>> twiddles(n / 2);
  for (std::size_t k = 0; k < n / 2; ++k) {
    const auto [c, s] = portable_cos_sin_turns(double(k) / double(n));
    twiddles[k] = {c, sign * s};
  }
  for (std::size_t length = 2; length <= n; length <<= 1) {
    const std::size_t half = length / 2;
    const std::size_t twiddle_stride = n / length;
    for (std::size_t start = 0; start < n; start += length) {
      for (std::size_t k = 0; k < half; ++k) {
        const std::complex<double> w = twiddles[k * twiddle_stride];
        const std::complex<double> b = data[start + k + half];
        // The product written out, so no library routine for complex multiplication is involved.
        const std::complex<double> product{w.real() * b.real() - w.imag() * b.imag(),
                                           w.real() * b.imag() + w.imag() * b.real()};
        const std::complex<double> a = data[start + k];
        data[start + k] = a + product;
        data[start + k + half] = a - product;
      }
    }
  }
  return {};
}

}  // namespace glint
