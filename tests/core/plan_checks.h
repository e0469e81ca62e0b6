#pragma once
// Checks on a pipeline result that several tests make.

#include "core/pipeline/pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace sp::testing {

/// The planned stops between two pieces of the same fitted run (the fit's corners: what
/// FitStats::c0Joins() should count).
inline std::size_t stopsInsideRuns(const pipeline::PipelineResult& r)
{
    std::size_t n = 0;
    const auto& P = r.plan.pieces;
    for (std::size_t i = 1; i < P.size(); ++i) {
        const auto& a = r.path.segments[P[i - 1].segment];
        const auto& b = r.path.segments[P[i].segment];
        if (P[i].stopBefore && a.run >= 0 && a.run == b.run)
            ++n;
    }
    return n;
}

/// How far a plan is from one continuous motion: its arcs must follow each other on the path
/// (the next starts where the one before ends, on the same piece or at the start of the next)
/// and the speed must not jump where they meet.
struct PlanContinuity {
    double maxGap = 0.0;      ///< largest parameter gap between consecutive arcs (1 across pieces)
    double maxSpeedJump = 0.0; ///< largest |v_after − v_before| / max(1 mm/s, v) where arcs meet
    std::size_t worstArc = 0; ///< where the larger of the two is
};

inline double planSpeed(const planning::Plan& plan, const planning::ProfileArc& a, double u)
{
    geometry::Vec3 d1, d2;
    plan.pieces[a.piece].derivatives(u, d1, d2);
    return d1.norm() * std::sqrt(std::max(0.0, planning::arcX(plan, a, u)));
}

inline PlanContinuity planContinuity(const planning::Plan& plan)
{
    PlanContinuity c;
    for (std::size_t i = 1; i < plan.arcs.size(); ++i) {
        const planning::ProfileArc& a = plan.arcs[i - 1];
        const planning::ProfileArc& b = plan.arcs[i];
        double gap = 0.0;
        if (a.piece == b.piece)
            gap = std::abs(b.u0 - a.u1);
        else if (!(b.piece == a.piece + 1 && a.u1 >= 1.0 - 1e-12 && b.u0 <= 1e-12))
            gap = 1.0;
        const double va = planSpeed(plan, a, a.u1), vb = planSpeed(plan, b, b.u0);
        const double jump = std::abs(va - vb) / std::max({1.0, va, vb});
        if (gap > c.maxGap || jump > c.maxSpeedJump)
            c.worstArc = i;
        c.maxGap = std::max(c.maxGap, gap);
        c.maxSpeedJump = std::max(c.maxSpeedJump, jump);
    }
    return c;
}

} // namespace sp::testing
