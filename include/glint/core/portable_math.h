#pragma once
// Elementary functions computed with +, -, *, / and sqrt only, so that they
// give the same bits on every machine. glibc picks different code for sin,
// cos, exp, log and pow at run time (FMA or not), and other C libraries round
// differently, so seeded generators that must reproduce their output exactly
// (curves, profiles, terrain) use these instead of <cmath>'s. Accuracy is a
// few units in the last place, which is all a fractal generator needs.

#include <utility>

namespace glint {

// Natural logarithm; x must be positive and finite.
double portable_log(double x);

// e^x; overflows to +infinity above about 709.78 and underflows to 0.
double portable_exp(double x);

// x^y for x > 0, as exp(y log x).
double portable_pow(double x, double y);

// (cos 2πt, sin 2πt) for an angle given in turns. Taking turns makes the
// reduction to one octant exact, so quarter and eighth turns come out exact.
std::pair<double, double> portable_cos_sin_turns(double turns);

}  // namespace glint
