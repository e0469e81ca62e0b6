#pragma once
// Path pieces and speed bounds that the planning and interpolation tests build on.

#include "core/planning/planner.h"

#include <vector>

namespace sp::testing {

/// A quadratic piece a → c with middle control point b, capped at `feed` [mm/s].
inline planning::PathPiece quadratic(const geometry::Vec3& a, const geometry::Vec3& b, const geometry::Vec3& c,
                                     double feed = 1e6)
{
    planning::PathPiece p;
    p.bz = {a, b, c};
    p.feedCap = feed;
    return p;
}

/// Speed bounds with axis accelerations A and no chord-error bound.
inline planning::SpeedBounds bounds(const geometry::Vec3& A = {3000, 3000, 1000})
{
    planning::SpeedBounds b;
    b.acceleration = A;
    b.chordError = 0.0;
    return b;
}

/// Splits a span at its parameter midpoint (de Casteljau), `levels` times: the halves join C1.
inline std::vector<planning::PathPiece> splitSpan(const planning::PathPiece& p, int levels)
{
    std::vector<planning::PathPiece> out{p};
    for (int l = 0; l < levels; ++l) {
        std::vector<planning::PathPiece> next;
        for (const planning::PathPiece& q : out) {
            const geometry::Vec3 a = 0.5 * (q.bz.p0 + q.bz.p1), c = 0.5 * (q.bz.p1 + q.bz.p2), m = 0.5 * (a + c);
            planning::PathPiece left = q, right = q;
            left.bz = {q.bz.p0, a, m};
            right.bz = {m, c, q.bz.p2};
            next.push_back(left);
            next.push_back(right);
        }
        out.swap(next);
    }
    return out;
}

} // namespace sp::testing
