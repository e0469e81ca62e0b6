#pragma once
/// @file Discrete curvature of a polyline (paper §3.1) and its extrema (initial feature points).

#include "core/geometry/vec3.h"

#include <cstddef>
#include <vector>

namespace sp::fitting {

using geometry::Vec3;

/// Cumulative chord length: s[0] = 0, s[i] = s[i−1] + |P_i − P_{i−1}| [mm].
std::vector<double> cumulativeLength(const std::vector<Vec3>& points);

/// Menger curvature of three points: 1 / radius of the circle through them [1/mm]; 0 when two
/// coincide or they are collinear.
double mengerCurvature(const Vec3& a, const Vec3& b, const Vec3& c);

/// Discrete curvature κ_i at every point [1/mm].
///
/// The paper cites the estimator of Coeurjolly and Svensson (its ref. [22]) without details. We
/// use a documented robust equivalent: the Menger curvature of P_i and the nearest points at
/// arc length ≥ `window` before and after it (clamped to the ends). With immediate neighbours,
/// micrometre segments whose coordinates are rounded to the written precision show huge false
/// curvature; the window averages that noise away, while a true corner still gives
/// κ ≈ 2 sin(θ)/|chord|. Points within one window of an end take the value of the nearest
/// point with a full window (their own estimate would rest on a noise-sized chord). End points
/// get 0.
std::vector<double> discreteCurvature(const std::vector<Vec3>& points, const std::vector<double>& s,
                                      double window);

/// Indices of significant curvature maxima in (first, last), ascending: local maxima whose
/// value is at least twice the lowest curvature between them and the neighbouring maxima on
/// each side (a prominence test, so rounding noise on a constant-curvature stretch does not
/// make every other point a feature), and above `floor`.
std::vector<std::size_t> curvatureExtrema(const std::vector<double>& kappa, std::size_t first,
                                          std::size_t last, double floor);

} // namespace sp::fitting
