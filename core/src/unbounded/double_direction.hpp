// A direction of a cell's recession cone whose coordinates are doubles: plans and velocities are
// written in doubles and must be exactly what was verified, while the exact direction of the
// unboundedness test may have huge integer coordinates (cells from relaxed obstacles).
#pragma once

#include <optional>

#include "unbounded/exact_cell.hpp"

namespace tsep::detail {

// A non-zero vector d of doubles (as exact rationals) with a.d >= 0 for every >= row and a.d = 0
// for every = row of the cell (right-hand sides ignored: the recession cone). Tried in order: the
// hint itself scaled and rounded; then the most interior direction by LP (the smallest slack over
// the >= rows maximised), with the equalities x_a = x_b and x_a = 0 substituted first so that they
// hold exactly after rounding. Every candidate is checked exactly; nullopt when none passes.
std::optional<QVector> double_direction(const ExactCell& cell, const QVector& hint);

// The same for a point of the cell itself (right-hand sides respected): the hint, else the most
// interior point by LP within a box around the hint, each rounded to the coarsest grid of
// multiples of 2^-g (g = 0, 8, ..., 40) that keeps it in the cell (so that differences of such
// points are exact doubles too), checked exactly.
std::optional<QVector> double_point(const ExactCell& cell, const QVector& hint);

// A point of the cell with coordinates multiples of 2^-g for some g <= max_g (coarser grids
// first), found exactly also in lower-dimensional cells: the rows tight at every point (the
// implicit equalities) are detected from the exact witness by an LP per tight row (a row is loose
// once an exact LP witness has positive slack on it); the grid points exactly on the affine set
// of those equalities form a lattice (integer column echelon form by extended gcd); the lattice
// points nearest the most interior point of the cell within that set (float LP, only a guide) are
// checked exactly against every row. `witness` is an exact point of the cell. nullopt when no
// such point is found (e.g. the cell is a single non-dyadic point). lp_solves counts the LPs.
std::optional<QVector> grid_point(const ExactCell& cell, const QVector& witness, int max_g,
                                  long* lp_solves = nullptr);

// x rounded to the nearest multiples of 2^-g (exact).
QVector snap_to_grid(const QVector& x, int g);

// Whether x lies in the cell (every row with its right-hand side, exactly).
bool in_cell(const ExactCell& cell, const QVector& x);

}  // namespace tsep::detail
