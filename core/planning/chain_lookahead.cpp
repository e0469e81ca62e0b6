#include "core/planning/chain_lookahead.h"

#include "core/planning/passes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sp::planning {

namespace {
// v² of an arc at u.
double arcV2(const std::vector<PathPiece>& pieces, const SpeedBounds& bounds, const ProfileArc& arc, double u)
{
    return arcXOn(pieces, bounds, arc, u) * std::pow(sigmaAt(pieces[arc.piece], u), 2);
}
// A window of pieces [ws, we) planned again: its arcs, and when the first plan had it start
// and end and the new one ends.
struct Window {
    std::size_t ws, we;
    std::deque<ProfileArc> arcs;
    double oldStart, oldEnd, newEnd;
};

// Moves the arcs of `from` on pieces below `below` to `arcs`, `shift` later.
void append(std::deque<ProfileArc>& from, double shift, std::deque<ProfileArc>& arcs,
            std::size_t below = std::numeric_limits<std::size_t>::max())
{
    for (; !from.empty() && from.front().piece < below; from.pop_front()) {
        ProfileArc a = from.front();
        a.t0 += shift;
        arcs.push_back(a);
    }
}

// Splices the first plan's arcs outside the windows, shifted by the time the windows before
// them gained or lost, and the windows' arcs into `arcs`; returns when the chain now ends.
double splice(std::deque<ProfileArc>& chain, std::vector<Window>& windows, double chainEnd,
              std::deque<ProfileArc>& arcs)
{
    double shift = 0.0;
    for (Window& w : windows) {
        append(chain, shift, arcs, w.ws);
        while (!chain.empty() && chain.front().piece < w.we)
            chain.pop_front();
        append(w.arcs, shift, arcs);
        shift += w.newEnd - w.oldEnd;
    }
    append(chain, shift, arcs);
    return chainEnd + shift;
}

} // namespace

void planChain(const std::vector<PathPiece>& pieces, std::size_t first, std::size_t last,
               const SpeedBounds& bounds, std::deque<ProfileArc>& arcs, double& clock, PassCounts& counts)
{
    std::deque<ProfileArc> chain;
    // The first plan goes straight into the plan's arcs; only where it must be mended are its
    // arcs taken back out into `chain`, to be spliced with the windows' plans.
    const std::size_t start = arcs.size();
    ChainOutcome whole = planChainOnce({pieces, first, last, bounds, clock}, arcs);
    counts += whole.counts;
    clock = whole.endTime;
    if (whole.followable)
        return;
    ExtraNodes& extra = whole.extra;
    chain.assign(arcs.begin() + static_cast<std::ptrdiff_t>(start), arcs.end());
    arcs.erase(arcs.begin() + static_cast<std::ptrdiff_t>(start), arcs.end());
    const double chainEnd = clock;
    std::sort(extra.begin(), extra.end());
    // Arcs of piece p start at index firstArc(p) of `chain` (pieces in order).
    auto firstArc = [&](std::size_t piece) {
        return static_cast<std::size_t>(
            std::lower_bound(chain.begin(), chain.end(), piece,
                             [](const ProfileArc& a, std::size_t pc) { return a.piece < pc; }) -
            chain.begin());
    };
    std::vector<Window> windows;
    constexpr std::size_t kInitialWindow = 4;
    std::size_t e = 0;
    while (e < extra.size()) {
        std::size_t ws = extra[e].first, we = extra[e].first + 1;
        std::size_t half = kInitialWindow;
        for (;;) {
            ws = std::max(first, ws >= half ? ws - half : first);
            we = std::min(last, we + half);
            if (!windows.empty() && ws < windows.back().we) { // overlaps the one before: merge
                ws = windows.back().ws;
                windows.pop_back();
            }
            ChainRequest window{pieces, ws, we, bounds};
            ExtraNodes& local = window.nodes;
            std::size_t f = 0;
            while (f < extra.size() && extra[f].first < ws)
                ++f;
            std::size_t g = f;
            for (; g < extra.size() && extra[g].first < we; ++g)
                local.push_back(extra[g]);
            const std::size_t a0 = firstArc(ws), a1 = firstArc(we);
            const double v0sq = ws == first ? 0.0 : arcV2(pieces, bounds, chain[a0], chain[a0].u0);
            const double vesq = we == last ? 0.0 : arcV2(pieces, bounds, chain[a1], chain[a1].u0);
            const double oldStart = chain[a0].t0;
            const double oldEnd = a1 < chain.size() ? chain[a1].t0 : chainEnd;
            Window w{ws, we, {}, oldStart, oldEnd, oldStart};
            window.startTime = oldStart;
            window.v0sq = v0sq;
            window.vesq = vesq;
            const ChainOutcome planned = planChainOnce(window, w.arcs);
            w.newEnd = planned.endTime;
            counts += planned.counts;
            ++counts.windowsReplanned;
            // The window's plan meets the first plan's speeds at its ends (both are the
            // clipped speeds at nodes; a mismatch means the change reaches beyond).
            const double s0 = w.arcs.empty() ? v0sq : arcV2(pieces, bounds, w.arcs.front(), w.arcs.front().u0);
            const double kMatch = 1e-9;
            bool ok = std::abs(s0 - v0sq) <= kMatch * std::max(v0sq, 1.0);
            if (ok && we < last) {
                // The end: the last arc's end speed, as v².
                const ProfileArc& lastArc = w.arcs.back();
                const double se = arcV2(pieces, bounds, lastArc, lastArc.u1);
                ok = std::abs(se - vesq) <= kMatch * std::max(vesq, 1.0);
            }
            if (ok || (ws == first && we == last)) {
                windows.push_back(std::move(w));
                e = g;
                break;
            }
            half *= 4;
        }
    }
    clock = splice(chain, windows, chainEnd, arcs);
}

} // namespace sp::planning
