#include "tests/support/reachability.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sp::planning {

namespace {

// a·x + b·w ≤ c
struct Halfplane {
    double a, b, c;
};

constexpr double kFeasEps = 1e-9; // relative slack when testing LP vertices

bool satisfies(const std::vector<Halfplane>& hs, double x, double w)
{
    for (const auto& h : hs) {
        const double scale = std::abs(h.a * x) + std::abs(h.b * w) + std::abs(h.c) + 1e-300;
        if (h.a * x + h.b * w - h.c > kFeasEps * scale)
            return false;
    }
    return true;
}

// Min and max of x over {(x, w) : hs} by vertex enumeration (the sets here are small, closed,
// and bounded in x). Returns false when empty.
bool rangeOfX(const std::vector<Halfplane>& hs, double& lo, double& hi)
{
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    const std::size_t n = hs.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            const double det = hs[i].a * hs[j].b - hs[j].a * hs[i].b;
            if (std::abs(det) < 1e-300)
                continue;
            const double x = (hs[i].c * hs[j].b - hs[j].c * hs[i].b) / det;
            const double w = (hs[i].a * hs[j].c - hs[j].a * hs[i].c) / det;
            if (std::isfinite(x) && std::isfinite(w) && satisfies(hs, x, w)) {
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
        }
    return lo <= hi;
}

} // namespace

namespace {

// The problem on its grid: the parameters, the derivatives from either side at each, the
// velocity caps, and the constraints of each step on (x_i, w).
class ReachabilityGrid {
public:
    explicit ReachabilityGrid(const ReachabilityProblem& p) : m_p(p)
    {
        // Uniform between breaks, steps shared in proportion to the intervals' lengths.
        std::vector<double> cuts{p.u0};
        for (double b : p.breaks)
            if (b > cuts.back() && b < p.u1)
                cuts.push_back(b);
        cuts.push_back(p.u1);
        u.push_back(p.u0);
        for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
            const double share = (cuts[c + 1] - cuts[c]) / (p.u1 - p.u0);
            const std::size_t k =
                std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(share * static_cast<double>(p.steps))));
            for (std::size_t j = 1; j <= k; ++j)
                u.push_back(cuts[c] + (cuts[c + 1] - cuts[c]) * static_cast<double>(j) / static_cast<double>(k));
        }
        n = u.size() - 1;
        // Derivatives at each grid point from the right (for the step starting there) and from
        // the left (for the step ending there).
        d1.resize(n + 1);
        d2.resize(n + 1);
        d1L.resize(n + 1);
        d2L.resize(n + 1);
        xcap.resize(n + 1);
        for (std::size_t i = 0; i <= n; ++i) {
            eval(u[i], +1, d1[i], d2[i]);
            eval(u[i], -1, d1L[i], d2L[i]);
            xcap[i] = capAt(i);
        }
    }

    // Constraints of step i on (x_i, w): accelerations at both ends, x within its cap.
    void stepConstraints(std::size_t i, std::vector<Halfplane>& hs) const
    {
        const double du = u[i + 1] - u[i];
        hs.clear();
        for (int a = 0; a < 3; ++a) {
            const double A = m_p.acceleration[a];
            // at u_i: d2 x + d1 w
            hs.push_back({d2[i][a], d1[i][a], A});
            hs.push_back({-d2[i][a], -d1[i][a], A});
            // at u_{i+1}, from the left: d2' (x + 2 w du) + d1' w
            const double bw = 2.0 * du * d2L[i + 1][a] + d1L[i + 1][a];
            hs.push_back({d2L[i + 1][a], bw, A});
            hs.push_back({-d2L[i + 1][a], -bw, A});
        }
        hs.push_back({-1.0, 0.0, 0.0});
        hs.push_back({1.0, 0.0, xcap[i]});
    }

    std::vector<double> u;
    std::size_t n = 0;
    std::vector<Vec3> d1, d2, d1L, d2L;
    std::vector<double> xcap;

private:
    void eval(double at, int side, Vec3& a, Vec3& b) const
    {
        if (m_p.sidedDerivatives)
            m_p.sidedDerivatives(at, side, a, b);
        else
            m_p.derivatives(at, a, b);
    }
    // x = u̇² allowed at grid point i by the feed and the axis velocities, from either side.
    double capAt(std::size_t i) const
    {
        double cap = std::numeric_limits<double>::infinity();
        for (const auto* side : {&d1[i], &d1L[i]}) {
            const double s2 = side->squaredNorm();
            if (s2 > 0.0)
                cap = std::min(cap, m_p.feed * m_p.feed / s2);
            for (int a = 0; a < 3; ++a)
                if ((*side)[a] != 0.0)
                    cap = std::min(cap, m_p.velocity[a] * m_p.velocity[a] / ((*side)[a] * (*side)[a]));
        }
        return cap;
    }

    const ReachabilityProblem& m_p;
};

// Backward pass: [lo_i, hi_i] from which the end state xe is reachable. False when none is.
bool reachableSets(const ReachabilityGrid& g, double xe, std::vector<double>& lo, std::vector<double>& hi)
{
    const std::size_t n = g.n;
    lo.assign(n + 1, 0.0);
    hi.assign(n + 1, 0.0);
    lo[n] = hi[n] = xe;
    std::vector<Halfplane> hs;
    for (std::size_t i = n; i-- > 0;) {
        g.stepConstraints(i, hs);
        const double du = g.u[i + 1] - g.u[i];
        hs.push_back({1.0, 2.0 * du, hi[i + 1]});   // x + 2 w du ≤ hi_{i+1}
        hs.push_back({-1.0, -2.0 * du, -lo[i + 1]}); // x + 2 w du ≥ lo_{i+1}
        if (!rangeOfX(hs, lo[i], hi[i]))
            return false;
        lo[i] = std::max(lo[i], 0.0);
    }
    return true;
}

// Forward pass: from x0, the greatest w keeping x_{i+1} in [lo, hi] and the step's constraints.
std::vector<double> fastestStates(const ReachabilityGrid& g, double x0, const std::vector<double>& lo,
                                  const std::vector<double>& hi)
{
    std::vector<double> x(g.n + 1);
    std::vector<Halfplane> hs;
    x[0] = std::clamp(x0, lo[0], hi[0]);
    for (std::size_t i = 0; i < g.n; ++i) {
        const double du = g.u[i + 1] - g.u[i];
        g.stepConstraints(i, hs);
        double wlo = -std::numeric_limits<double>::infinity(), whi = -wlo;
        auto bound = [&](double b, double rhs) { // b w ≤ rhs
            if (b > 0.0)
                whi = std::min(whi, rhs / b);
            else if (b < 0.0)
                wlo = std::max(wlo, rhs / b);
        };
        for (const auto& h : hs)
            bound(h.b, h.c - h.a * x[i]);
        bound(2.0 * du, hi[i + 1] - x[i]);
        bound(-2.0 * du, x[i] - lo[i + 1]);
        const double w = whi >= wlo ? whi : 0.5 * (wlo + whi); // rounding: stay in the middle
        x[i + 1] = std::clamp(x[i] + 2.0 * w * du, lo[i + 1], hi[i + 1]);
    }
    return x;
}

} // namespace

util::Expected<ReachabilityProfile> planByReachability(const ReachabilityProblem& p)
{
    if (!p.derivatives || !(p.u1 > p.u0) || p.steps < 1)
        return util::makeError(util::ErrorCode::InvalidOptions, "bad reachability problem");
    const ReachabilityGrid g(p);
    const std::size_t n = g.n;
    const double x0 = p.v0 * p.v0 / g.d1[0].squaredNorm(), xe = p.ve * p.ve / g.d1L[n].squaredNorm();
    if (xe > g.xcap[n] * (1 + 1e-9))
        return util::makeError(util::ErrorCode::BadInput, "end speed above the velocity limit");
    std::vector<double> lo, hi;
    if (!reachableSets(g, xe, lo, hi))
        return util::makeError(util::ErrorCode::BadInput, "no admissible motion to the end speed");
    if (x0 > hi[0] * (1 + 1e-9) + 1e-15 || x0 < lo[0] * (1 - 1e-9) - 1e-15)
        return util::makeError(util::ErrorCode::BadInput, "start speed not admissible");
    const std::vector<double> x = fastestStates(g, x0, lo, hi);
    ReachabilityProfile prof;
    prof.u = g.u;
    prof.speed.resize(n + 1);
    for (std::size_t i = 0; i <= n; ++i)
        prof.speed[i] = std::sqrt(std::max(0.0, x[i])) * (i == n ? g.d1L[i] : g.d1[i]).norm();
    double t = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double du = g.u[i + 1] - g.u[i];
        const double r = std::sqrt(std::max(0.0, x[i])) + std::sqrt(std::max(0.0, x[i + 1]));
        if (r <= 0.0)
            return util::makeError(util::ErrorCode::BadInput, "the motion stops inside the path");
        t += 2.0 * du / r;
    }
    prof.time = t;
    return prof;
}

} // namespace sp::planning
