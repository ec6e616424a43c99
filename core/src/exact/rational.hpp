// Exact rational linear algebra for certificate re-checks (GMP).
//
// Floating point is the fast path of every decision in tsep; the answer a user sees is backed by
// a certificate re-checked here in exact arithmetic. Doubles are exact binary rationals, so the
// conversion to Q loses nothing.
#pragma once

#include <gmpxx.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace tsep::detail {

using Q = mpq_class;
using Z = mpz_class;
using QVector = std::vector<Q>;
using QMatrix = std::vector<QVector>;  // row-major, every row of the same length

// The exact value of a finite double.
Q to_rational(double v);

// Nearest double of an exact value.
double to_double(const Q& q);

// Dot product a.x in exact arithmetic; a and x have the same length.
Q dot(std::span<const Q> a, std::span<const Q> x);

// Any solution x of M x = rhs (free variables are set to 0), or nullopt when the system is
// inconsistent. M is k x n (k may be 0), rhs has k entries. Fraction-free Gaussian elimination
// (Bareiss) on the rows scaled to integers, then exact back-substitution.
// Square systems of at least kDixonThreshold unknowns are first tried by Dixon's p-adic lifting.
std::optional<QVector> solve_any(const QMatrix& m, const QVector& rhs, int num_cols);
inline constexpr int kDixonThreshold = 24;

// A non-zero x with M x = 0, or nullopt when M has full column rank (num_cols columns).
std::optional<QVector> nullspace_vector(const QMatrix& m, int num_cols);

// Rank of M modulo the prime p (p < 2^62). It never exceeds the rank over Q, so a result equal
// to the number of columns proves full column rank exactly.
int rank_mod_p(const QMatrix& m, int num_cols, std::uint64_t p);

// A prime just below 2^61 used for the rank certificates (the Mersenne prime 2^61 - 1).
inline constexpr std::uint64_t kRankPrime = (std::uint64_t{1} << 61) - 1;

// Scales x by a positive rational so that it becomes a primitive integer vector (coprime
// entries); the zero vector is returned unchanged. Direction vectors are reported this way.
QVector primitive_integer_vector(const QVector& x);

// x = num / den with one positive common denominator: exact dot products with integer
// coefficients then need no gcd per term (the cost of plain mpq sums on long vectors).
struct ScaledVector {
  std::vector<Z> num;
  Z den = 1;
};
ScaledVector to_scaled(const QVector& x);

// Decimal text of an exact value: "p" or "p/q".
std::string to_string(const Q& q);

}  // namespace tsep::detail
