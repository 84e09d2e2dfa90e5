#pragma once
// The reference orbit of z^2 + c in fixed point on AVX-512 IFMA
// (vpmadd52luq / vpmadd52huq: the low and high 52 bits of a 52 x 52-bit
// product added into 64-bit lanes), where the CPU has it: the same orbit
// as FixedOrbit's (fixed_orbit.h), with 52-bit limbs eight to a register.
//
// A value is a sign and a magnitude of L = 8 V limbs of 52 bits, least
// significant first: N = L - 1 fraction limbs and one integer limb, so
// |value| = M 2^-F with F = 52 N. A square keeps the columns of the
// product from N up (each column a sum of 52-bit halves of limb products,
// carried only after the step's sums), which drops less than 2 N units of
// 2^-F; limbs_for makes that below 2^-(p+10), as FixedOrbit's squarings
// are. Each column's lanes hold up to L halves below 2^52 and their
// doubling, well inside 64 bits; the carries are propagated once per value
// a step makes, by two vector passes, and only where a limb is left at -1
// or 2^52 (rare: its carry may ripple through a run of all-ones or zero
// limbs) by one pass limb by limb.

#include <cstddef>
#include <cstdint>
#include <memory>

#include <gmp.h>
#include <mpfr.h>

#include "fixed_orbit.h"

namespace glint::escape::detail {

class IfmaOrbit final : public FixedPointOrbit {
 public:
  static constexpr int limb_bits = 52;
  static constexpr int max_vectors = 16;  // L = 128 limbs: 6,604 fraction bits

  // Whether this CPU (and its OS) runs AVX-512F with IFMA.
  static bool available();
  // Registers of eight limbs for an orbit as fine as MPFR's at
  // precision_bits: the least V with 2 N 2^-F <= 2^-(p+10); 0 where that
  // is more than max_vectors.
  static int vectors_for(long precision_bits);

  // The orbit from Z = z, for c, each rounded toward zero to F bits; null
  // where a coordinate is 4 or more, the CPU lacks IFMA, or the precision
  // needs more than max_vectors registers.
  static std::unique_ptr<IfmaOrbit> start(mpfr_srcptr z_re, mpfr_srcptr z_im, mpfr_srcptr c_re, mpfr_srcptr c_im,
                                          long precision_bits);

  void step() override;
  [[nodiscard]] Complex<double> z() const override;
  [[nodiscard]] Complex<double> z_and_extended(Complex<FloatExp>& extended) const override;
  [[nodiscard]] Complex<DoubleDoubleExp> z_wide() override;
  // Z exactly, into re and im of at least fraction_bits() + 4 bits (for checks).
  void exact_z(mpfr_ptr re, mpfr_ptr im) const;
  [[nodiscard]] int vectors() const { return vectors_; }
  [[nodiscard]] long fraction_bits() const { return fraction_bits_; }

  // The orbit's state, in the kernels' layout: magnitudes of vectors_ x 8
  // limbs (the sum re + im the next step squares), c with its sign on
  // every limb.
  struct State {
    alignas(64) std::uint64_t re[8 * max_vectors];
    alignas(64) std::uint64_t im[8 * max_vectors];
    alignas(64) std::uint64_t sum[8 * max_vectors];
    alignas(64) std::int64_t c_re[8 * max_vectors];
    alignas(64) std::int64_t c_im[8 * max_vectors];
    bool re_negative = false, im_negative = false;
  };

 private:
  explicit IfmaOrbit(int vectors);
  // The 4-limb (64-bit) window of a magnitude's top that rounds as the
  // whole does: its leading limb and the three below, the rest as a sticky bit.
  [[nodiscard]] FixedMagnitude window(const std::uint64_t* magnitude, mp_limb_t (&limbs)[4]) const;

  int vectors_ = 0;
  long fraction_bits_ = 0;
  void (*step_)(State&) = nullptr;
  State state_{};
};

}  // namespace glint::escape::detail
