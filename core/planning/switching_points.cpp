#include "core/planning/switching_points.h"

#include "core/planning/first_change.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace sp::planning {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Insertion sort of the few values of a fixed array (no NaN among them).
void sortFew(double* v, std::size_t n)
{
    for (std::size_t i = 1; i < n; ++i)
        for (std::size_t j = i; j > 0 && v[j] < v[j - 1]; --j)
            std::swap(v[j], v[j - 1]);
}

// The pair bounds of eq. (7) on a quadratic span P' = qb + 2qa·u, P'' = 2qa, as linear functions
// x = α + βu: A_i|P_j'| + A_j|P_i'| = A_i s_j (2a_j u + b_j) + A_j s_i (2a_i u + b_i), with the
// signs s of the P_i' at `mid` (so valid up to the next zero of a P_i'), over the constant
// |P_i''P_j' − P_j''P_i'|. In the order (0, 1), (0, 2), (1, 2); not ok where that vanishes.
struct PairBound {
    double alpha = 0.0, beta = 0.0;
    bool ok = false;
};

std::array<PairBound, 3> pairBounds(const Vec3& qa, const Vec3& qb, const Vec3& A, double mid)
{
    std::array<PairBound, 3> pb{};
    int idx = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j, ++idx) {
            const double D = std::abs(2.0 * qa[i] * (2.0 * qa[j] * mid + qb[j]) -
                                      2.0 * qa[j] * (2.0 * qa[i] * mid + qb[i]));
            if (!(D > 0.0))
                continue;
            const double si = (2.0 * qa[i] * mid + qb[i]) >= 0 ? 1.0 : -1.0;
            const double sj = (2.0 * qa[j] * mid + qb[j]) >= 0 ? 1.0 : -1.0;
            pb[idx] = {(A[i] * sj * qb[j] + A[j] * si * qb[i]) / D, (A[i] * sj * 2.0 * qa[j] + A[j] * si * 2.0 * qa[i]) / D,
                       true};
        }
    return pb;
}

// Where following the cap starts or stops being admissible on [c0, c1] of a quadratic span, in
// closed form where the VLC lies below the velocity caps on all of it; false (nothing found)
// where that is not shown. [c0, c1] lies between two consecutive zeros of the P_i' or crossings
// of the pair bounds, so one pair bound of eq. (7), x = α + βu, is the VLC there. Following it
// needs ü = β/2, and each axis acceleration P_m''x + P_m'ü is then linear in u: the cap is
// followable (capFollowable(), within kVlcFollowSlack) on one interval, whose ends are nodes:
// `found`, where `anywhere` says it is not empty. The velocity caps are least where σ is largest (the feed, F²/σ²), where |P_i'| is (axis
// velocity), and where σ is least (chord error: 4(2ρδ − δ²)/(T²σ²) with ρ = σ³/|P' × P''|
// grows with σ, |P' × P''| being constant on a span), so the test is an inequality at the ends
// and at the least σ.
bool vlcFollowChanges(const PathPiece& p, const SpeedBounds& b, const Vec3& qa, const Vec3& qb, double c0,
                      double c1, std::array<double, 2>& found, bool& anywhere)
{
    const Vec3& A = b.acceleration;
    const Vec3 d2 = 2.0 * qa;
    const double K = qb.cross(d2).norm();
    if (!(K > 0.0) || !(c1 > c0))
        return false;
    // The pair bound that is the VLC on the cut: the least at its middle.
    const double mid = 0.5 * (c0 + c1);
    double best = std::numeric_limits<double>::infinity(), alpha = 0.0, beta = 0.0;
    for (const PairBound& pb : pairBounds(qa, qb, A, mid))
        if (pb.ok && pb.alpha + pb.beta * mid < best) {
            best = pb.alpha + pb.beta * mid;
            alpha = pb.alpha;
            beta = pb.beta;
        }
    if (!std::isfinite(best))
        return false;
    const double xMax = std::max(alpha + beta * c0, alpha + beta * c1) * (1.0 + 1e-9);
    const Vec3 e0 = qb + 2.0 * c0 * qa, e1 = qb + 2.0 * c1 * qa;
    if (!(xMax * std::max(e0.squaredNorm(), e1.squaredNorm()) < p.feedCap * p.feedCap))
        return false;
    for (int i = 0; i < 3; ++i)
        if (!(xMax * std::max(e0[i] * e0[i], e1[i] * e1[i]) < b.velocity[i] * b.velocity[i]))
            return false;
    if (b.chordError > 0.0) {
        const double aa = qa.squaredNorm();
        const double um = std::clamp(aa > 0.0 ? -qb.dot(qa) / (2.0 * aa) : c0, c0, c1);
        const double s2 = (qb + 2.0 * um * qa).squaredNorm();
        const double rho = s2 * std::sqrt(s2) / K;
        if (!(xMax * b.period * b.period * s2 < chordErrorBoundT2(rho, b.chordError)))
            return false;
    }
    // Followable where |P_m''(α + βu) + P_m'(u)·β/2| ≤ A_m(1 + slack) for every axis.
    const double w = 0.5 * beta;
    double lo = c0, hi = c1;
    for (int m = 0; m < 3 && lo <= hi; ++m) {
        const double c = d2[m] * alpha + qb[m] * w; // the acceleration is c + g·u
        const double g = d2[m] * beta + 2.0 * qa[m] * w;
        const double B = A[m] * (1.0 + kVlcFollowSlack);
        if (g == 0.0) {
            if (std::abs(c) > B)
                hi = lo - 1.0; // nowhere
            continue;
        }
        const double r0 = (-B - c) / g, r1 = (B - c) / g;
        lo = std::max(lo, std::min(r0, r1));
        hi = std::min(hi, std::max(r0, r1));
    }
    anywhere = lo <= hi;
    found = {lo, hi};
    return true;
}
} // namespace

// On a quadratic span P' is linear and P'' constant, so each pair bound of eq. (7) in
// x = u̇², (A_i|P_j'| + A_j|P_i'|)/|P_i''P_j' − P_j''P_i'|, is piecewise linear in u: its kinks
// are the zeros of the P_i', and the VLC's slope discontinuities are those kinks and the
// intersections of two pair bounds (eq. (9)). There are no tangency switching points: on a
// linear piece of the VLC with constraints i, j active, the only admissible ü is the constant
// w = (s_iA_iP_j'' − s_jA_jP_i'')/D, so an extremal trajectory on the VLC has slope x' = 2w
// while the VLC has slope −w; they never touch tangentially unless w = 0, where the VLC is
// flat and admissible to follow. The interior knots of a spline are piece ends. These, the
// curvature maximum and the places where a cap stops being followable are all the nodes a span
// needs (§4.1 places nodes at switching points only): fixed nodes at u = 1/3 and 2/3, kept
// from the first planner, changed no corpus cycle time by more than 2e-11 (relative) and cost
// a third of the bear's planning time.
bool pieceNodes(const PathPiece& p, const SpeedBounds& bounds, std::vector<double>& nodes)
{
    const Vec3& A = bounds.acceleration;
    nodes.assign({0.0, 1.0});
    bool closedForm = true;
    // On a span: the zeros of the P_i' (at most three) and the pair bounds' crossings (at most
    // three on each of the four intervals between them), with the ends.
    std::array<double, 17> cuts{};
    std::size_t nCuts = 0;
    Vec3 qa = Vec3::Zero(), qb = Vec3::Zero();
    auto add = [&](double u) {
        if (u > 1e-9 && u < 1.0 - 1e-9 && std::isfinite(u))
            nodes.push_back(u);
    };
    if (p.kind == PathPiece::Kind::Quadratic) {
        qa = p.bz.p0 - 2.0 * p.bz.p1 + p.bz.p2;
        qb = 2.0 * (p.bz.p1 - p.bz.p0);
        std::array<double, 5> kinks{0.0, 1.0};
        std::size_t nKinks = 2;
        for (int i = 0; i < 3; ++i)
            if (qa[i] != 0.0) {
                const double r = -qb[i] / (2.0 * qa[i]);
                add(r);
                if (r > 0.0 && r < 1.0)
                    kinks[nKinks++] = r;
            }
        sortFew(kinks.data(), nKinks);
        std::copy(kinks.begin(), kinks.begin() + nKinks, cuts.begin());
        nCuts = nKinks;
        // Pair bounds as linear functions α + βu on each sub-interval between kinks.
        for (std::size_t k = 0; k + 1 < nKinks; ++k) {
            const std::array<PairBound, 3> pb = pairBounds(qa, qb, A, 0.5 * (kinks[k] + kinks[k + 1]));
            for (int m = 0; m < 3; ++m)
                for (int q = m + 1; q < 3; ++q)
                    if (pb[m].ok && pb[q].ok && pb[m].beta != pb[q].beta) {
                        const double r = (pb[q].alpha - pb[m].alpha) / (pb[m].beta - pb[q].beta);
                        if (r > kinks[k] && r < kinks[k + 1]) {
                            add(r);
                            cuts[nCuts++] = r;
                        }
                    }
        }
        // Curvature maximum (vertex of the parabola), where a chord-error cap is lowest.
        const double aa = qa.squaredNorm();
        if (aa > 0.0)
            add(-qb.dot(qa) / (2.0 * aa));
    } else {
        // Arcs: the zeros of each axis velocity component (θ at multiples of π/2 in the plane)
        // and a node at least every π/8, where the VLC is evaluated exactly.
        const double sweep = std::abs(p.sweep);
        const int parts = std::max(2, static_cast<int>(std::ceil(sweep / (kPi / 8.0))));
        for (int k = 1; k < parts; ++k)
            add(static_cast<double>(k) / parts);
        const double lo = std::min(p.theta0, p.theta0 + p.sweep), hi = std::max(p.theta0, p.theta0 + p.sweep);
        for (double th = std::ceil(lo / (kPi / 2.0)) * (kPi / 2.0); th < hi; th += kPi / 2.0)
            add((th - p.theta0) / p.sweep);
    }
    // The velocity caps (feed, axis velocity, chord error) can be followed only where the ü
    // they need is admissible; where that changes, the profile must leave or join them, and
    // the passes need a node there (the velocity-limit analogue of the tangency points). Between
    // a span's cuts where the VLC is the cap this is found in closed form, elsewhere by a scan.
    constexpr int kScan = 32;
    // Scanned at the multiples of 1/kScan within [a, b] and at its ends, each change bisected.
    auto scan = [&](double a, double b) {
        closedForm = false;
        bool prevOk = capFollowable(p, a, bounds);
        double prevU = a;
        for (int k = static_cast<int>(std::floor(a * kScan)) + 1;; ++k) {
            const double u = std::min(b, static_cast<double>(k) / kScan);
            const bool ok = capFollowable(p, u, bounds);
            if (ok != prevOk) {
                const Change c = firstChange([&](double w) { return capFollowable(p, w, bounds); }, prevU, u, prevOk);
                add(c.kept);
                add(c.changed);
            }
            prevOk = ok;
            prevU = u;
            if (u >= b)
                break;
        }
    };
    if (p.kind == PathPiece::Kind::Quadratic) {
        sortFew(cuts.data(), nCuts);
        for (std::size_t k = 0; k + 1 < nCuts; ++k) {
            if (!(cuts[k + 1] > cuts[k]))
                continue;
            std::array<double, 2> found{};
            bool anywhere = false;
            if (!vlcFollowChanges(p, bounds, qa, qb, cuts[k], cuts[k + 1], found, anywhere))
                scan(cuts[k], cuts[k + 1]);
            else if (anywhere) {
                add(found[0]);
                add(found[1]);
            }
        }
    } else {
        scan(0.0, 1.0);
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end(),
                            [](double a, double b) { return std::abs(a - b) < 1e-12; }),
                nodes.end());
    return closedForm;
}

std::vector<double> pieceNodes(const PathPiece& p, const SpeedBounds& bounds)
{
    std::vector<double> nodes;
    pieceNodes(p, bounds, nodes);
    return nodes;
}

// On a span whose caps are one speed v_c on the whole of it (constantCapOn()), moving at v_c
// gives each axis an acceleration of at most v_c²κ_max.
double constantCapSpeed(const PathPiece& p, const SpeedBounds& b)
{
    double kappa = 0.0;
    const double v = constantCapOn(p, b, 0.0, 1.0, &kappa);
    return v * v * kappa > b.acceleration.minCoeff() ? 0.0 : v;
}

} // namespace sp::planning
