#pragma once
/// @file Time-optimal feedrate planning under per-axis acceleration bounds (paper §4,
/// Algorithm 3), over the whole program with junction look-ahead.

#include "core/planning/path_piece.h"
#include "core/planning/profile_arc.h"
#include "core/planning/vlc.h"
#include "core/util/cancel.h"
#include "core/util/expected.h"

#include <deque>
#include <vector>

namespace sp::planning {

/// What the passes did, over every chain and every window planned again: how much of the work
/// of §4 went into curves the profile is made of (the report's `plan.passes`).
struct PassCounts {
    std::size_t steps = 0;          ///< steps between consecutive nodes, each planned once per pass
    std::size_t backwardCurves = 0; ///< steps on which backward extremal curves were integrated
    std::size_t forwardCurves = 0;  ///< steps on which forward extremal curves were integrated
    std::size_t stepsOnForward = 0; ///< steps whose planned profile is a forward curve on some of it
    std::size_t stepsOnBackward = 0; ///< ... a backward curve on some of it
    std::size_t stepsOnCap = 0;     ///< ... the speed cap on some of it
    std::size_t windowsReplanned = 0; ///< windows of a chain planned again with more nodes

    PassCounts& operator+=(const PassCounts& o)
    {
        steps += o.steps;
        backwardCurves += o.backwardCurves;
        forwardCurves += o.forwardCurves;
        stepsOnForward += o.stepsOnForward;
        stepsOnBackward += o.stepsOnBackward;
        stepsOnCap += o.stepsOnCap;
        windowsReplanned += o.windowsReplanned;
        return *this;
    }
};

struct Plan {
    std::vector<PathPiece> pieces;
    SpeedBounds bounds;           ///< what the plan was made for (feed per piece)
    /// In time order, contiguous. A deque: a million-line program has millions of arcs, and a
    /// deque grows without the copy (and twice the memory) a vector's reallocation needs.
    std::deque<ProfileArc> arcs;
    double time = 0.0;            ///< whole motion [s]
    double feedTime = 0.0;        ///< cutting moves (not rapids) [s]
    std::size_t stops = 0;        ///< points inside the motion where the speed is zero
    PassCounts passes;
};

/// When arc `i` of the plan ends [s]: the next arc's start, or the end of the motion.
inline double arcEndTime(const Plan& plan, std::size_t i)
{
    return i + 1 < plan.arcs.size() ? plan.arcs[i + 1].t0 : plan.time;
}

/// x = u̇² of an arc at parameter u (on its piece). The speed cap, capX(), is in vlc.h.
double arcX(const Plan& plan, const ProfileArc& arc, double u);

/// Time from arc.u0 to u along an arc [s] (closed form for integration curves).
double arcTimeTo(const Plan& plan, const ProfileArc& arc, double u);

/// Plans the motion along the fitted path on `machine` (its bounds and feeds): the time-optimal
/// speed for the bounds, stopping only at corners (tangent discontinuities), at rapid/feed
/// changes and at the ends.
util::Expected<Plan> planPath(const fitting::FittedPath& path, const machine::MachineProfile& machine,
                              const PlanOptions& options,
                              const util::ProgressSink* progress = nullptr,
                              const util::CancelToken* cancel = nullptr);

/// Plans an explicit list of pieces, their feed caps set, under `bounds` (for tests and callers
/// that build paths themselves).
util::Expected<Plan> planPieces(std::vector<PathPiece> pieces, const SpeedBounds& bounds,
                                const util::ProgressSink* progress = nullptr,
                                const util::CancelToken* cancel = nullptr);

} // namespace sp::planning
