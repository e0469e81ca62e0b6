#pragma once
// Checks on a pipeline result that several tests make.

#include "core/pipeline/pipeline.h"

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

} // namespace sp::testing
