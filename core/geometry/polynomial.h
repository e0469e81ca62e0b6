#pragma once
/// @file Real roots of low-degree polynomials, robust to vanishing leading coefficients.

#include <array>

namespace sp::geometry {

/// Real roots of a·x³ + b·x² + c·x + d = 0. Returns the number of roots written to `roots`
/// (0 to 3, unsorted). Degrades to the quadratic or linear case when leading coefficients are
/// negligible relative to the others.
int solveCubic(double a, double b, double c, double d, std::array<double, 3>& roots);

/// True where a·x³ + b·x² + c·x + d certainly has no root on [lo, hi]: its Bernstein
/// coefficients on the interval are all of one sign, each clear of zero by more than the
/// rounding of their computation (the polynomial is then a convex combination of them there).
/// False says nothing: there may be a root. Costs a few multiplications, where solveCubic()
/// takes a cube root or three cosines.
bool cubicRootFreeOn(double a, double b, double c, double d, double lo, double hi);

/// Real roots of a·x² + b·x + c = 0 (0 to 2 written to `roots`).
int solveQuadratic(double a, double b, double c, std::array<double, 3>& roots);

} // namespace sp::geometry
