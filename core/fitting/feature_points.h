#pragma once
/// @file Algorithm 1 of the paper (§3.2): adaptive selection of feature points with quadratic
/// Bézier triplets.

#include "core/geometry/vec3.h"

#include <vector>

namespace sp::fitting {

/// Adds feature points to `features` (indices into `points`, ascending, first and last
/// included, at least three) until, for every triplet (Q1, Q2, Q3) of consecutive features, the
/// quadratic Bézier through them (Q2 at its chord-length parameter, from `s`) is within
/// `tolerance` of every original point between Q1 and Q3.
///
/// The paper's steps 3–5 are garbled in print; we read them as: slide the triplet along the
/// sequence; while some point between Q1 and Q3 is farther than the tolerance, insert the
/// farthest, Pk (before Q2 the triplet becomes Q1, Pk, Q2; after it Q1, Q2, Pk) and refit; then
/// advance by one feature point. An insertion before Q2 also changes the previous triplet,
/// which the paper's single sweep would leave unchecked; we step back and check it again, so
/// the postcondition holds for every triplet of the result.
/// @post features ascending, a superset of the input; every triplet fits as stated.
void selectFeaturePoints(const std::vector<geometry::Vec3>& points, const std::vector<double>& s,
                         std::vector<std::size_t>& features, double tolerance);

} // namespace sp::fitting
