// Directed rounding of exact values to doubles, decided exactly: the neighbours of a double
// approximation are compared in Q. Shared by the contact tolerance of 2D and 3D pairs, which
// relaxes a.x <= c to c - tol * |a|_up with |a|_up the smallest double >= |a| (so that the relaxed
// model is rational and never relaxes less than tol * |a|), and by the overlap depths reported
// with it.
#pragma once

#include <cmath>
#include <limits>
#include <stdexcept>

#include "exact/rational.hpp"

namespace tsep::detail {

// The smallest double >= q. std::overflow_error beyond the double range.
inline double to_double_up(const Q& q) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double d = q.get_d();  // truncated: within an ulp
  if (!std::isfinite(d)) throw std::overflow_error("to_double_up: beyond the double range");
  while (Q(d) < q) {
    d = std::nextafter(d, kInf);
    if (!std::isfinite(d)) throw std::overflow_error("to_double_up: beyond the double range");
  }
  while (Q(std::nextafter(d, -kInf)) >= q) d = std::nextafter(d, -kInf);
  return d;
}

// The largest double <= q.
inline double to_double_down(const Q& q) { return -to_double_up(-q); }

// sqrt(square) rounded up: the smallest double s >= 0 with s^2 >= square (square >= 0). `guess`
// is any finite double near the root (hypot of the approximate coordinates for a norm, within
// an ulp or so); the answer is stepped from it with std::nextafter.
inline double sqrt_up(const Q& square, double guess) {
  if (sgn(square) < 0) throw std::invalid_argument("sqrt_up: negative square");
  if (!std::isfinite(guess)) throw std::overflow_error("sqrt_up: root exceeds the double range");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto covers = [&square](double v) {
    const Q r(v);
    return r * r >= square;
  };
  double s = guess > 0.0 ? guess : 0.0;
  while (!covers(s)) {
    s = std::nextafter(s, kInf);
    if (!std::isfinite(s)) throw std::overflow_error("sqrt_up: root exceeds the double range");
  }
  while (s > 0.0 && covers(std::nextafter(s, 0.0))) s = std::nextafter(s, 0.0);
  return s;
}

// sqrt(square) rounded down: the largest double s >= 0 with s^2 <= square.
inline double sqrt_down(const Q& square, double guess) {
  const double up = sqrt_up(square, guess);
  const Q r(up);
  // up is the smallest double whose square covers: the root itself when exact, else its
  // predecessor's square falls short.
  return r * r == square ? up : std::nextafter(up, 0.0);
}

}  // namespace tsep::detail
