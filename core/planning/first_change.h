#pragma once
/// @file Where a condition first changes between two parameters of a piece, to one resolution.
///
/// The planner locates by search what it cannot solve in closed form: where a curve leaves the
/// axis bounds, where the lowest of the envelope's curves changes, where a speed cap stops being
/// followable, the events of an arc. Every such search ends at the same resolution in u.

#include "core/planning/planner_tolerances.h"

#include <cmath>
#include <utility>

namespace sp::planning {

/// The resolution of every searched event [parameter]: the planner's resolution of events,
/// kParamEps. u runs over [0, 1] on a piece of at most a few hundred millimetres, so this is
/// below 1e-10 mm along the path: no setpoint at any sampling period can tell two such places
/// apart.
inline constexpr double kSearchResolution = kParamEps;

/// A bracket of the change: `kept` is the last parameter found on the side where the search
/// began, `changed` the first found past the change; |changed − kept| ≤ kSearchResolution.
struct Change {
    double kept, changed;
};

/// The change of a predicate between `from` (where it is `atFrom`) and `to` (where it is not),
/// by bisection. `from` may lie above `to` (a backward search). Where the predicate changes
/// several times in between, this finds one of the changes, not necessarily the first: callers
/// sample finely enough that an interval holds at most one.
template <typename Pred>
Change firstChange(Pred pred, double from, double to, bool atFrom)
{
    double kept = from, changed = to;
    while (std::abs(changed - kept) > kSearchResolution) {
        const double mid = 0.5 * (kept + changed);
        if (mid == kept || mid == changed)
            break;
        (pred(mid) == atFrom ? kept : changed) = mid;
    }
    return {kept, changed};
}

/// The crossing of zero by a measure f between `from` (f ≤ 0 there, value fFrom) and `to`
/// (f > 0 there, value fTo): the same bracket as firstChange() on the predicate f ≤ 0, found by
/// false position with the Illinois correction, which converges superlinearly where f is smooth
/// (about eight evaluations from a bracket of the whole piece).
/// Where f is not (a kink, a jump, an infinite value), three steps in a row that do not halve
/// the bracket are followed by a bisection step, so the search never takes more than about
/// four times bisection's steps.
template <typename F>
Change firstCrossing(F f, double from, double fFrom, double to, double fTo)
{
    double kept = from, changed = to, fk = fFrom, fc = fTo;
    int side = 0;      // which end the last step moved: −1 kept, +1 changed
    int slow = 0;      // steps in a row that did not halve the bracket
    while (std::abs(changed - kept) > kSearchResolution) {
        const double width = std::abs(changed - kept);
        double mid = 0.5 * (kept + changed);
        if (slow < 3 && std::isfinite(fk) && std::isfinite(fc) && fc > fk) {
            double m = kept + fk / (fk - fc) * (changed - kept); // fk ≤ 0 < fc
            // An estimate within half the resolution of an end (at it where f is 0 there) is
            // taken half the resolution inside: past a root found to within the resolution,
            // that closes the bracket in one step, where the estimate itself would only move
            // the end it lies at, and bisection would take the rest.
            const double inward = changed > kept ? 0.5 * kSearchResolution : -0.5 * kSearchResolution;
            if ((m - (kept + inward)) * inward < 0.0)
                m = kept + inward;
            if (((changed - inward) - m) * inward < 0.0)
                m = changed - inward;
            if (std::isfinite(m) && m != kept && m != changed)
                mid = m;
        }
        if (mid == kept || mid == changed)
            break;
        const double fm = f(mid);
        if (fm <= 0.0) {
            kept = mid;
            fk = fm;
            if (side == -1)
                fc *= 0.5; // Illinois: the other end has stayed twice, halve its weight
            side = -1;
        } else {
            changed = mid;
            fc = fm;
            if (side == 1)
                fk *= 0.5;
            side = 1;
        }
        slow = std::abs(changed - kept) > 0.5 * width ? slow + 1 : 0;
        if (slow > 3)
            slow = 0; // that was the bisection step
    }
    return {kept, changed};
}

} // namespace sp::planning
