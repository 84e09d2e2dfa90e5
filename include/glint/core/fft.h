#pragma once
// A radix-2 fast Fourier transform. glint writes its own rather than using
// FFTW so that spectral synthesis gives the same bits on every machine: FFTW
// chooses its algorithm (and so its rounding) by the CPU it runs on. Twiddle
// factors come from portable_cos_sin_turns.

#include <complex>
#include <span>

#include <glint/core/result.h>

namespace glint {

inline constexpr std::size_t max_fft_size = std::size_t{1} << 24;

// In-place transform X[k] = sum_j x[j] e^(-2πi jk/n) (forward) or with +2πi
// (inverse, unnormalised: divide by n to invert the forward transform).
// n must be a power of two no larger than max_fft_size.
Status fft(std::span<std::complex<double>> data, bool inverse);

}  // namespace glint
