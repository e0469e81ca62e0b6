#pragma once
/// @file The search both chains (span_chain, arc_chain) make for the longest element from a
/// point: galloping from a guess, then bisection.

#include <algorithm>
#include <cstddef>

namespace sp::fitting {

/// The longest end e in (a, b] for which `fit(a, e)` is ok, found by galloping up from
/// `guess` points (neighbouring elements are alike) or down from it where it fails, then
/// bisection. Feasibility is not monotone in the end point, so this finds a long end, not
/// always the longest: with `probes` > 0, after the bisection up to that many ends past the
/// failing one are tried, and from one that fits the galloping goes on (a failure is often
/// local: one point a little off).
/// `fit(a, e)` returns a result with a bool `ok`; the result is the last one that was ok, or a
/// default one (ok == false) when none was on halving down from the guess.
template <class Fit>
auto longestFeasible(std::size_t a, std::size_t b, std::size_t guess, std::size_t probes, Fit fit)
    -> decltype(fit(a, b))
{
    using Result = decltype(fit(a, b));
    Result best{};
    std::size_t good = a, bad = b + 1;
    std::size_t e = std::min(a + std::max<std::size_t>(guess, 1), b);
    Result r = fit(a, e);
    // Galloping up from `good` (an ok end) until a failure or b.
    auto gallop = [&](std::size_t step) {
        for (; good < b; step *= 2) {
            e = std::min(good + step, b);
            r = fit(a, e);
            if (!r.ok) {
                bad = e;
                return;
            }
            good = e;
            best = r;
        }
    };
    if (r.ok) {
        good = e;
        best = r;
        gallop(std::max<std::size_t>(guess / 4, 1));
    } else {
        bad = e;
        for (std::size_t len = (e - a) / 2; len >= 1; len /= 2) {
            r = fit(a, a + len);
            if (r.ok) {
                good = a + len;
                best = r;
                break;
            }
            bad = a + len;
        }
        if (good == a)
            return best;
    }
    for (;;) {
        while (bad - good > 1 && bad <= b) {
            const std::size_t mid = good + (bad - good) / 2;
            r = fit(a, mid);
            if (r.ok) {
                good = mid;
                best = r;
            } else {
                bad = mid;
            }
        }
        bool more = false;
        for (std::size_t e2 = bad + 1; e2 <= std::min(b, bad + probes) && !more; ++e2) {
            r = fit(a, e2);
            if (r.ok) {
                good = e2;
                best = r;
                bad = b + 1;
                gallop(1);
                more = bad <= b;
            }
        }
        if (!more)
            return best;
    }
}

} // namespace sp::fitting
