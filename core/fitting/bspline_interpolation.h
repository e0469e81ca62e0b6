#pragma once
/// @file Quadratic B-spline interpolation of feature points (paper §3.3, eq. (3)).

#include "core/geometry/quadratic_bspline.h"

#include <vector>

namespace sp::fitting {

using geometry::QuadraticBSpline;
using geometry::Vec3;

/// The quadratic B-spline through `points` at the strictly increasing parameters `params`.
///
/// The paper says only that the system is "triangular" and solved by chasing. Knots at the
/// data parameters (the obvious choice) give a bidiagonal system that needs an extra end
/// condition and propagates errors along the whole curve. We use the well-posed choice for
/// even degree: interior knots at the midpoints (t_k + t_{k+1})/2, k = 1 … m−2, clamped ends.
/// Then every interior data point lies inside a span and involves three control points: a
/// tridiagonal, diagonally dominant system (Schoenberg–Whitney holds), solved by the Thomas
/// ("chasing") algorithm in O(m). m+1 points give m+1 control points and m−1 spans; two
/// points give the straight span.
/// @pre points.size() == params.size() >= 2, params strictly increasing.
/// @post result.valid(); result.point(params[k]) == points[k] up to rounding.
QuadraticBSpline interpolateQuadratic(const std::vector<Vec3>& points,
                                      const std::vector<double>& params);

/// Basis weights (w0, w1, w2) of control points k−1, k, k+1 at data parameter k of
/// interpolateQuadratic()'s knot vector (exposed for the dense-solve test).
void interpolationRow(const std::vector<double>& knots, std::size_t k, double t, double w[3]);

} // namespace sp::fitting
