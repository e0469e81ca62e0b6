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

/// Where c[0] + c[1]·x + … + c[n]·x^n (n ≤ 4) changes between ≥ 0 and < 0 on (lo, hi): each
/// change as a bracket [kept, changed] (kept on the side of lo, |changed − kept| ≤ resolution),
/// in increasing order. Returns how many were written (at most four). The changes are isolated
/// by the signs of the polynomial's Bernstein coefficients on halves of the interval (all of one
/// sign: no change there; one change of sign along them: one change of the polynomial), each
/// then located by false position; changes closer together than the resolution, and a root of
/// even multiplicity, count as the change (or none) that the ends of their bracket show.
struct SignChange {
    double kept, changed;
};
int signChangesOn(const std::array<double, 5>& c, int n, double lo, double hi, double resolution,
                  std::array<SignChange, 4>& out);

/// Real roots of a·x² + b·x + c = 0 (0 to 2 written to `roots`).
int solveQuadratic(double a, double b, double c, std::array<double, 3>& roots);

} // namespace sp::geometry
