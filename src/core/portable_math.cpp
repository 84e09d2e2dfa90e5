#include <glint/core/portable_math.h>

#include <cmath>
#include <limits>

namespace glint {
namespace {

// ln 2 split so that k * ln2_high is exact for |k| < 2^11 (Cody and Waite).
constexpr double ln2_high = 6.93147180369123816490e-01;
constexpr double ln2_low = 1.90821492927058770002e-10;
constexpr double inverse_ln2 = 1.44269504088896338700e+00;
constexpr double quarter_pi = 0.78539816339744830962;

// sin and cos on [0, π/4] by their Taylor series, written as Horner sums.
double sin_small(double x) {
  const double x2 = x * x;
  double sum = 1.0 / 355687428096000.0;    // 1/17!
  sum = 1.0 / 1307674368000.0 - x2 * sum;  // 1/15!
  sum = 1.0 / 6227020800.0 - x2 * sum;
  sum = 1.0 / 39916800.0 - x2 * sum;
  sum = 1.0 / 362880.0 - x2 * sum;
  sum = 1.0 / 5040.0 - x2 * sum;
  sum = 1.0 / 120.0 - x2 * sum;
  sum = 1.0 / 6.0 - x2 * sum;
  return x - x * x2 * sum;
}

double cos_small(double x) {
  const double x2 = x * x;
  double sum = 1.0 / 6402373705728000.0;    // 1/18!
  sum = 1.0 / 20922789888000.0 - x2 * sum;  // 1/16!
  sum = 1.0 / 87178291200.0 - x2 * sum;
  sum = 1.0 / 479001600.0 - x2 * sum;
  sum = 1.0 / 3628800.0 - x2 * sum;
  sum = 1.0 / 40320.0 - x2 * sum;
  sum = 1.0 / 720.0 - x2 * sum;
  sum = 1.0 / 24.0 - x2 * sum;
  sum = 0.5 - x2 * sum;
  return 1.0 - x2 * sum;
}

}  // namespace

double portable_log(double x) {
  if (!(x > 0)) return x == 0 ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
  if (std::isinf(x)) return x;
  int exponent = 0;
  double mantissa = std::frexp(x, &exponent);  // exact: x = mantissa * 2^exponent, mantissa in [0.5, 1)
  if (mantissa < 0.70710678118654752440) {
    mantissa *= 2;
    --exponent;
  }
  // log m = 2 atanh z with z = (m - 1) / (m + 1), |z| <= 0.1716: eleven odd terms.
  const double z = (mantissa - 1) / (mantissa + 1);
  const double z2 = z * z;
  double sum = 2.0 / 23.0;
  for (int k = 10; k >= 0; --k) sum = 2.0 / (2 * k + 1) + z2 * sum;
  const double e = exponent;
  return e * ln2_high + (z * sum + e * ln2_low);
}

double portable_exp(double x) {
  if (std::isnan(x)) return x;
  if (x > 709.782712893384) return std::numeric_limits<double>::infinity();
  if (x < -745.2) return 0.0;
  const double k = std::floor(x * inverse_ln2 + 0.5);
  const double r = (x - k * ln2_high) - k * ln2_low;  // |r| <= 0.35
  // e^r = 1 + r(1 + r/2(1 + r/3(...))), thirteen terms (the next is below 1e-17).
  double sum = 1.0;
  for (int n = 13; n >= 1; --n) sum = 1.0 + r * sum / n;
  return std::ldexp(sum, static_cast<int>(k));
}

double portable_pow(double x, double y) { return portable_exp(y * portable_log(x)); }

std::pair<double, double> portable_cos_sin_turns(double turns) {
  const double fraction = turns - std::floor(turns);  // [0, 1), exact
  const double eighths = fraction * 8;                // exact
  const double octant_floor = std::floor(eighths);
  const int octant = static_cast<int>(octant_floor) & 7;
  const double within = eighths - octant_floor;  // [0, 1) of an eighth turn
  // Angle inside the quadrant, as sin and cos of an angle in [0, π/4].
  double sin_q = 0;
  double cos_q = 0;
  if (octant % 2 == 0) {
    const double x = within * quarter_pi;
    sin_q = sin_small(x);
    cos_q = cos_small(x);
  } else {
    const double x = (1 - within) * quarter_pi;  // the angle measured back from the quarter turn
    sin_q = cos_small(x);
    cos_q = sin_small(x);
  }
  switch (octant / 2) {
    case 0: return {cos_q, sin_q};
    case 1: return {-sin_q, cos_q};
    case 2: return {-cos_q, -sin_q};
    default: return {sin_q, -cos_q};
  }
}

}  // namespace glint
