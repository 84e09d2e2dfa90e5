#pragma once
// The reference orbit as the perturbation renderer reads it (not installed):
// shared by perturbation.cpp, which computes and iterates against it, and
// reference_orbit.cpp, which serialises it for reuse across frames and ranks.

#include <cstddef>
#include <vector>

#include <glint/escape/extended_float.h>

#include "double_double.h"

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

struct Reference {
  std::vector<Complex<double>> z;                // Z_0 .. Z_N
  std::vector<Complex<FloatExp>> z_ext;          // the same, for extended views
  std::vector<Complex<DoubleDoubleExp>> z_wide;  // the same, for wide precision
  std::size_t length = 0;                        // N: the last stored index
};

}  // namespace glint::escape::detail
