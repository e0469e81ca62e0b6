#include "core/planning/planner.h"

#include "core/planning/chain_lookahead.h"
#include "core/planning/passes.h"

namespace sp::planning {

// The steps of paper §4, each in its own file: the velocity caps (vlc.h), the integration
// curves (integration_curve.h), the switching points (switching_points.h), the extremal curves
// over a step (extremal_curves.h), the passes and their envelope (passes.h) and the junction
// look-ahead over a chain (chain_lookahead.h). Here: the whole program, chain by chain.

double arcX(const Plan& plan, const ProfileArc& arc, double u)
{
    return arcXOn(plan.pieces, plan.bounds, arc, u);
}

double arcTimeTo(const Plan& plan, const ProfileArc& arc, double u)
{
    const PathPiece& p = plan.pieces[arc.piece];
    return arc.axis < 0 ? capTime(p, plan.bounds, arc.u0, u) : curveTime(p, curveOf(plan.bounds, arc), arc.u0, u);
}

util::Expected<Plan> planPieces(std::vector<PathPiece> pieces, const SpeedBounds& bounds,
                                const util::ProgressSink* progress, const util::CancelToken* cancel)
{
    Plan plan;
    plan.pieces = std::move(pieces);
    plan.bounds = bounds;
    util::ProgressThrottle throttle(progress, "plan");
    double clock = 0.0;
    std::size_t first = 0;
    const std::size_t n = plan.pieces.size();
    for (std::size_t i = 1; i <= n; ++i) {
        if (i < n && !plan.pieces[i].stopBefore)
            continue;
        if (cancel != nullptr && cancel->cancelled())
            return util::makeError(util::ErrorCode::Cancelled, "planning cancelled");
        const double t0 = clock;
        planChain(plan.pieces, first, i, bounds, plan.arcs, clock, plan.passes);
        if (!plan.pieces[first].rapid)
            plan.feedTime += clock - t0;
        if (i < n)
            ++plan.stops;
        first = i;
        throttle.report(static_cast<double>(i) / static_cast<double>(n));
    }
    plan.time = clock;
    return plan;
}

util::Expected<Plan> planPath(const fitting::FittedPath& path, const machine::MachineProfile& machine,
                              const PlanOptions& options, const util::ProgressSink* progress,
                              const util::CancelToken* cancel)
{
    return planPieces(buildPieces(path, machine, options), speedBounds(machine), progress, cancel);
}

} // namespace sp::planning
