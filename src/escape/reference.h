#pragma once
// The reference orbit as the perturbation renderer reads it (not installed):
// shared by perturbation.cpp, which computes and iterates against it, and
// reference_orbit.cpp, which serialises it for reuse across frames and ranks.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include <glint/escape/extended_float.h>

#include "double_double.h"
#include "large_table.h"

namespace glint::escape::detail {

template <class T>
struct Complex {
  T re{}, im{};
};

template <class T>
Complex<T> operator+(const Complex<T>& a, const Complex<T>& b) {
  return {a.re + b.re, a.im + b.im};
}
template <class T>
Complex<T> operator-(const Complex<T>& a, const Complex<T>& b) {
  return {a.re - b.re, a.im - b.im};
}
template <class T>
Complex<T> operator*(const Complex<T>& a, const Complex<T>& b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
template <class T>
T norm(const Complex<T>& a) {
  return a.re * a.re + a.im * a.im;
}

// The copies are LargeTables for their huge pages: an orbit's first touches
// of 4 KiB pages cost a quarter of its time (page faults, about 25 ms of
// 100 at 4e533 on the 2-core VM).
struct Reference {
  LargeTable<Complex<double>> z;                // Z_0 .. Z_N
  LargeTable<Complex<FloatExp>> z_ext;          // the same, for extended views
  LargeTable<Complex<DoubleDoubleExp>> z_wide;  // the same, for wide precision
  std::size_t length = 0;                        // N: the last stored index
};

// The BLA table last built against one orbit, kept beside it (in the
// ReferenceOrbit value) so that views of the same pixel spacing, the bands
// of a poster, build it once: the table depends on the orbit, the set (which
// the orbit fixes) and the largest start |dz| (half the whole image's
// diagonal in pixel spacings), never on the band. One table at a time: a
// view of another spacing builds its own and keeps it in place of this one
// (frames of a zoom sequence, each of its own spacing, so hold one table at
// a time as they did), and so is the table's scaled copy. Opaque here:
// perturbation.cpp builds and reads them.
struct BlaCache {
  std::mutex lock;  // held while a table is built: views waiting for it take it built
  bool extended = false;
  FloatExp dc_max;
  std::shared_ptr<const void> table;  // a BlaTable<FloatExp> when extended, else a BlaTable<double>
  // A preview's borrowed copy of another orbit's cache (nearby previews):
  // its table also serves a view of a smaller dc_max, whose radii would be
  // wider (a table built for a wider view is the more conservative), so a
  // zoom's preview reads the table the previous view built.
  bool serves_narrower = false;
  // With an extended table: its copy in doubles scaled by the pixel spacing
  // (which the vectorised kernel reads), made on first use.
  FloatExp scale;
  std::shared_ptr<const void> scaled;
};

// Whether two caches hold the same table, for the same spacing, entry for
// entry and bit for bit (the tests of tables built in another order).
bool same_bla_table(const BlaCache& a, const BlaCache& b);
// For tests: tables merged one entry at a time by merge<double> and
// merge<FloatExp>, the definitions that bla_merge.h's block merges follow
// bit for bit, or (false, the default) a block at a time.
void set_scalar_merges(bool scalar);
// A 64-bit FNV-1a hash of a cache's table (its layout and every entry's
// bytes; 0 without a table), for tests that pin a table's bits.
std::uint64_t bla_table_hash(const BlaCache& cache);

}  // namespace glint::escape::detail
