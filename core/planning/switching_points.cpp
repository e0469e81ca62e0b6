#include "core/planning/switching_points.h"

#include "core/geometry/polynomial.h"
#include "core/planning/first_change.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>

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

// What the closed forms read of a cut [c0, c1] of a quadratic span (between consecutive zeros
// of the P_i' and crossings of the pair bounds): K = |P' × P''| (constant on a span), the pair
// bound of eq. (7) that is the VLC there, x = α + βu (one of them throughout: the least at the
// cut's middle), and the least σ² on the cut, s2min (σ² is a parabola in u).
struct Cut {
    double c0 = 0.0, c1 = 0.0, K = 0.0, alpha = 0.0, beta = 0.0, s2min = 0.0;
};

// False where the cut is empty or straight, or no pair bound is finite on it.
bool cutOf(const Vec3& qa, const Vec3& qb, const Vec3& A, double c0, double c1, Cut& cut)
{
    cut.c0 = c0;
    cut.c1 = c1;
    cut.K = qb.cross(2.0 * qa).norm();
    if (!(cut.K > 0.0) || !(c1 > c0))
        return false;
    const double mid = 0.5 * (c0 + c1);
    double best = std::numeric_limits<double>::infinity();
    for (const PairBound& pb : pairBounds(qa, qb, A, mid))
        if (pb.ok && pb.alpha + pb.beta * mid < best) {
            best = pb.alpha + pb.beta * mid;
            cut.alpha = pb.alpha;
            cut.beta = pb.beta;
        }
    const double aa = qa.squaredNorm();
    const double um = std::clamp(aa > 0.0 ? -qb.dot(qa) / (2.0 * aa) : c0, c0, c1);
    cut.s2min = (qb + 2.0 * um * qa).squaredNorm();
    return std::isfinite(best);
}

// Where following the VLC's pair bound x = α + βu is admissible on [c0, c1]: it needs ü = β/2,
// and each axis acceleration P_m''x + P_m'ü is then linear in u, so it is followable (as
// capFollowable() decides, within kVlcFollowSlack) on one interval [lo, hi], empty where
// lo > hi.
void vlcFollowInterval(const Vec3& qa, const Vec3& qb, const Vec3& A, double alpha, double beta, double c0,
                       double c1, double& lo, double& hi)
{
    const Vec3 d2 = 2.0 * qa;
    const double w = 0.5 * beta;
    lo = c0;
    hi = c1;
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
}

// Whether the chord-error cap lies above x = xAbove on all of a cut: it is least where σ is
// (4(2ρδ − δ²)/(T²σ²) with ρ = σ³/K grows with σ). True where the cap is off.
bool chordCapAbove(const SpeedBounds& b, const Cut& cut, double xAbove)
{
    if (!(b.chordError > 0.0))
        return true;
    const double rho = cut.s2min * std::sqrt(cut.s2min) / cut.K;
    return xAbove * b.period * b.period * cut.s2min < chordErrorBoundT2(rho, b.chordError);
}

// Where following the cap starts or stops being admissible on [c0, c1] of a quadratic span, in
// closed form where the VLC lies below the velocity caps on all of it; false (nothing found)
// where that is not shown. [c0, c1] lies between two consecutive zeros of the P_i' or crossings
// of the pair bounds, so one pair bound of eq. (7), x = α + βu, is the VLC there
// (Cut), and the cap is followable on one interval (vlcFollowInterval()), whose ends are
// nodes: `found`, where `anywhere` says it is not empty. The velocity caps are least where σ is
// largest (the feed, F²/σ²), where |P_i'| is (axis velocity), and where σ is least (chord
// error, chordCapAbove()), so the test is an inequality at the ends and at the least σ.
bool vlcFollowChanges(const PathPiece& p, const SpeedBounds& b, const Vec3& qa, const Vec3& qb, const Cut& cut,
                      std::array<double, 2>& found, bool& anywhere)
{
    const Vec3& A = b.acceleration;
    const double c0 = cut.c0, c1 = cut.c1, alpha = cut.alpha, beta = cut.beta;
    const double xMax = std::max(alpha + beta * c0, alpha + beta * c1) * kBoundSlack;
    const Vec3 e0 = qb + 2.0 * c0 * qa, e1 = qb + 2.0 * c1 * qa;
    if (!(xMax * std::max(e0.squaredNorm(), e1.squaredNorm()) < p.feedCap * p.feedCap))
        return false;
    for (int i = 0; i < 3; ++i)
        if (!(xMax * std::max(e0[i] * e0[i], e1[i] * e1[i]) < b.velocity[i] * b.velocity[i]))
            return false;
    if (!chordCapAbove(b, cut, xMax))
        return false;
    double lo = 0.0, hi = 0.0;
    vlcFollowInterval(qa, qb, A, alpha, beta, c0, c1, lo, hi);
    anywhere = lo <= hi;
    found = {lo, hi};
    return true;
}

// A place where following the cap stops or starts being admissible, and whether it was before.
struct FollowChange {
    double u = 0.0;
    bool before = false;
};
using FollowChanges = std::array<FollowChange, 32>;

// Small polynomials in u, coefficients from the constant term up.
struct Poly {
    std::array<double, 5> c{};
    int degree = 0;
};

Poly product(const Poly& f, const Poly& g)
{
    Poly h;
    h.degree = f.degree + g.degree;
    for (int i = 0; i <= f.degree; ++i)
        for (int j = 0; j <= g.degree; ++j)
            h.c[static_cast<std::size_t>(i + j)] += f.c[static_cast<std::size_t>(i)] * g.c[static_cast<std::size_t>(j)];
    return h;
}

Poly difference(const Poly& f, const Poly& g)
{
    Poly h;
    h.degree = std::max(f.degree, g.degree);
    for (std::size_t k = 0; k < h.c.size(); ++k)
        h.c[k] = f.c[k] - g.c[k];
    return h;
}

// A velocity cap x = num/den on a span; axis is that of an axis velocity bound, else −1.
struct Cap {
    Poly num, den;
    int axis = -1;
};

double capXOf(const Cap& c, double u)
{
    double num = 0.0, den = 0.0;
    for (int k = c.num.degree; k >= 0; --k)
        num = num * u + c.num.c[static_cast<std::size_t>(k)];
    for (int k = c.den.degree; k >= 0; --k)
        den = den * u + c.den.c[static_cast<std::size_t>(k)];
    return den > 0.0 ? num / den : kInf;
}

// Places in u found on a cut, with how many there are.
constexpr std::size_t kMaxPlaces = 40;
using Places = std::array<double, kMaxPlaces>;

// Adds the sign changes of f on [lo, hi] to `at` (na of them so far); false where they cannot
// be told or do not fit.
bool addChangesOf(const Poly& f, double lo, double hi, Places& at, std::size_t& na)
{
    std::array<geometry::SignChange, 4> ch{};
    const int k = geometry::signChangesOn(f.c, f.degree, lo, hi, kSearchResolution, ch);
    if (k < 0 || na + static_cast<std::size_t>(k) > at.size())
        return false;
    for (int i = 0; i < k; ++i)
        at[na++] = 0.5 * (ch[static_cast<std::size_t>(i)].kept + ch[static_cast<std::size_t>(i)].changed);
    return true;
}

// The caps of a cut of a quadratic span (0 the VLC, 1 the feed, then the axis velocity bounds
// that can bind) and the test of following each, as velocityCapFollowChanges() reads them.
struct CapSet {
    Vec3 A, qa, qb, d2, velocity;
    double F2 = 0.0, aa = 0.0;
    Poly sigma2;
    std::array<Cap, 5> caps{};
    std::size_t nc = 0;
    double vlo = 0.0, vhi = 0.0; ///< where the VLC is followable (vlcFollowInterval())

    CapSet(const PathPiece& p, const SpeedBounds& b, const Vec3& qa_, const Vec3& qb_, const Cut& cut)
        : A(b.acceleration), qa(qa_), qb(qb_), d2(2.0 * qa_), velocity(b.velocity), F2(p.feedCap * p.feedCap),
          aa(qa_.squaredNorm()), sigma2{{qb_.squaredNorm(), 4.0 * qa_.dot(qb_), 4.0 * aa}, 2}
    {
        const double F = p.feedCap;
        caps[nc++] = {{{cut.alpha, cut.beta}, 1}, {{1.0}, 0}, -1};
        caps[nc++] = {{{F2}, 0}, sigma2, -1};
        const Vec3 e0 = qb + 2.0 * cut.c0 * qa, e1 = qb + 2.0 * cut.c1 * qa;
        for (int i = 0; i < 3; ++i) {
            const Vec3 one = Vec3::Unit(i);
            if (axisVelocitiesWithinFeed(one.cwiseProduct(e0), one.cwiseProduct(e1), cut.s2min, F, b.velocity))
                continue;
            const double V2 = b.velocity[i] * b.velocity[i];
            caps[nc++] = {{{V2}, 0}, {{qb[i] * qb[i], 4.0 * qa[i] * qb[i], 4.0 * qa[i] * qa[i]}, 2}, i};
        }
        vlcFollowInterval(qa, qb, A, cut.alpha, cut.beta, cut.c0, cut.c1, vlo, vhi);
    }

    bool feedFollowable(double u) const
    {
        const Vec3 d1 = qb + 2.0 * u * qa;
        const double sq = d1.squaredNorm(), dd = d1.dot(d2);
        for (int m = 0; m < 3; ++m)
            if (std::abs(F2 * (d2[m] * sq - d1[m] * dd)) > A[m] * kBoundSlack * sq * sq)
                return false;
        return true;
    }

    bool axisFollowable(int i, double u) const
    {
        const double hp = std::abs(qb[i] + 2.0 * u * qa[i]);
        const double V2 = velocity[i] * velocity[i];
        for (int m = 0; m < 3; ++m)
            if (V2 * std::abs(d2[m] * qb[i] - d2[i] * qb[m]) > A[m] * kBoundSlack * hp * hp * hp)
                return false;
        return true;
    }

    bool followable(std::size_t cap, double u) const
    {
        if (cap == 0)
            return u >= vlo && u <= vhi;
        return cap == 1 ? feedFollowable(u) : axisFollowable(caps[cap].axis, u);
    }

    // The cap at u: the least of them.
    std::size_t capAt(double u) const
    {
        std::size_t cap = 0;
        double least = kInf;
        for (std::size_t c = 0; c < nc; ++c)
            if (const double x = capXOf(caps[c], u); x < least) {
                least = x;
                cap = c;
            }
        return cap;
    }

    // Where one cap may give way to another on [c0, c1]: c0, the roots of num_c·den_d −
    // num_d·den_c in increasing u, c1.
    bool capChangePlaces(double c0, double c1, Places& at, std::size_t& na) const
    {
        at[0] = c0;
        na = 1;
        for (std::size_t c = 0; c < nc; ++c)
            for (std::size_t d = c + 1; d < nc; ++d)
                if (!addChangesOf(difference(product(caps[c].num, caps[d].den), product(caps[d].num, caps[c].den)),
                                  c0, c1, at, na))
                    return false;
        sortFew(at.data() + 1, na - 1);
        at[na++] = c1;
        return true;
    }

    // Where the test of following `cap` may change on [sa, sb] (mid inside): its quartics (the
    // feed) or cubics (an axis bound) or the VLC's interval ends, added to `at`.
    bool testChangePlaces(std::size_t cap, double sa, double sb, double mid, Places& at, std::size_t& na) const
    {
        if (cap == 0) {
            for (double v : {vlo, vhi})
                if (v > sa && v < sb)
                    at[na++] = v;
            return true;
        }
        if (cap == 1) {
            const Poly sigma4 = product(sigma2, sigma2);
            for (int m = 0; m < 3; ++m) {
                const double n0 = d2[m] * sigma2.c[0] - qb[m] * qb.dot(d2);
                const double n1 = 4.0 * qa[m] * qa.dot(qb) - 4.0 * qb[m] * aa;
                const double Am = A[m] * kBoundSlack;
                for (double sign : {1.0, -1.0}) {
                    Poly q = sigma4;
                    for (double& v : q.c)
                        v *= Am;
                    q.c[0] -= sign * F2 * n0;
                    q.c[1] -= sign * F2 * n1;
                    if (!addChangesOf(q, sa, sb, at, na))
                        return false;
                }
            }
            return true;
        }
        const int i = caps[cap].axis;
        const double V2 = velocity[i] * velocity[i];
        const double si = qb[i] + 2.0 * mid * qa[i] >= 0.0 ? 1.0 : -1.0;
        const double h0 = qb[i], h1 = 2.0 * qa[i]; // P_i' = h0 + h1·u
        for (int m = 0; m < 3; ++m) {
            if (m == i)
                continue;
            const double Am = A[m] * kBoundSlack * si;
            const Poly q{{Am * h0 * h0 * h0 - V2 * std::abs(d2[m] * qb[i] - d2[i] * qb[m]), Am * 3.0 * h0 * h0 * h1,
                          Am * 3.0 * h0 * h1 * h1, Am * h1 * h1 * h1},
                         3};
            if (!addChangesOf(q, sa, sb, at, na))
                return false;
        }
        return true;
    }
};

// The changes of whether a test holds, from the stretches it was read on in increasing u:
// one where a stretch reads otherwise than the one before.
struct ChangeList {
    FollowChanges& out;
    std::size_t& n;
    bool havePrev = false, prevOk = false;

    bool stretch(double from, double to, bool ok)
    {
        if (!(to > from))
            return true;
        if (havePrev && ok != prevOk) {
            if (n == out.size())
                return false;
            out[n++] = {from, prevOk};
        }
        havePrev = true;
        prevOk = ok;
        return true;
    }
};

// Where following the cap starts or stops being admissible on [c0, c1] of a quadratic span on
// which the VLC's pair bound (Cut), the feed and the axis velocity bounds are the caps,
// in closed form: the chord-error cap lies above them (chordCapAbove()). False (nothing found)
// where that is not shown. The changes are written to `out` (n of them) in increasing u, to
// within the polynomials' rounding: callers locate each again on capFollowable() itself.
//
// Each cap is x = num/den with polynomials in u: the VLC α + βu over 1, the feed F² over σ²
// (σ² = |P'|² is quadratic), axis i's bound V_i² over P_i'² (only on axes that can be the cap:
// axisVelocitiesWithinFeed() for that axis alone). Which one is the cap changes only where two
// are equal, at a root of num_c·den_d − num_d·den_c (a cubic at most); between those places:
// - on the VLC, following it is vlcFollowInterval()'s linear test;
// - on the feed, x = F²/σ² and ü = x'/2 = −F²(P'·P'')/σ⁴, so axis m's acceleration
//   P_m''x + P_m'ü is F²N_m/σ⁴ with N = P''σ² − P'(P'·P'') = P' × (P'' × P'), linear in u
//   (P'' × P' is constant on a span): the test |F²N_m| ≤ A_m·kBoundSlack·σ⁴ (capFollowable()'s
//   slack where a velocity cap binds) is two quartics per axis;
// - on axis i's bound, x = V_i²/P_i'² and ü = −V_i²P_i''/P_i'³, so a_m = V_i²C_mi/P_i'³ with
//   C_mi = P_m''P_i' − P_m'P_i'' constant: the test V_i²|C_mi| ≤ A_m·kBoundSlack·|P_i'|³ is a cubic
//   per axis (P_i' keeps its sign on a cut).
// Between the sign changes of those polynomials the test holds or fails throughout.
bool velocityCapFollowChanges(const PathPiece& p, const SpeedBounds& b, const Vec3& qa, const Vec3& qb, const Cut& cut,
                              FollowChanges& out, std::size_t& n)
{
    const double F = p.feedCap;
    if (!(F > 0.0) || !std::isfinite(F))
        return false;
    const double xBelow = std::min(std::max(cut.alpha + cut.beta * cut.c0, cut.alpha + cut.beta * cut.c1),
                                   F * F / cut.s2min) *
                          kBoundSlack;
    if (!(cut.s2min > 0.0) || !chordCapAbove(b, cut, xBelow))
        return false;
    const CapSet caps(p, b, qa, qb, cut);
    Places bounds{};
    std::size_t nb = 0;
    if (!caps.capChangePlaces(cut.c0, cut.c1, bounds, nb))
        return false;
    // Each stretch between those places cut again where its cap's test may change, and the test
    // read between those places.
    n = 0;
    ChangeList changes{out, n};
    for (std::size_t s = 0; s + 1 < nb; ++s) {
        const double sa = bounds[s], sb = bounds[s + 1];
        if (!(sb > sa))
            continue;
        const double mid = 0.5 * (sa + sb);
        const std::size_t cap = caps.capAt(mid);
        Places at{sa};
        std::size_t na = 1;
        if (!caps.testChangePlaces(cap, sa, sb, mid, at, na))
            return false;
        sortFew(at.data() + 1, na - 1);
        if (na == at.size())
            return false;
        at[na++] = sb;
        for (std::size_t k = 0; k + 1 < na; ++k)
            if (!changes.stretch(at[k], at[k + 1], caps.followable(cap, 0.5 * (at[k] + at[k + 1]))))
                return false;
    }
    return true;
}

// The nodes of a piece as they are found; only those inside (0, 1) are kept.
struct NodeList {
    std::vector<double>& nodes;

    void add(double u)
    {
        if (u > 1e-9 && u < 1.0 - 1e-9 && std::isfinite(u))
            nodes.push_back(u);
    }
};

// A span's switching points as nodes: the zeros of the P_i', the crossings of the pair bounds
// between them, the curvature maximum (vertex of the parabola, where a chord-error cap is
// lowest). The places that cut the span into stretches of one pair bound (the ends, the zeros,
// the crossings: at most 3 + 3 · 4) go to `cuts`; returns how many.
std::size_t spanCuts(const Vec3& qa, const Vec3& qb, const Vec3& A, NodeList& nodes, std::array<double, 17>& cuts)
{
    std::array<double, 5> kinks{0.0, 1.0};
    std::size_t nKinks = 2;
    for (int i = 0; i < 3; ++i)
        if (qa[i] != 0.0) {
            const double r = -qb[i] / (2.0 * qa[i]);
            nodes.add(r);
            if (r > 0.0 && r < 1.0)
                kinks[nKinks++] = r;
        }
    sortFew(kinks.data(), nKinks);
    std::copy(kinks.begin(), kinks.begin() + nKinks, cuts.begin());
    std::size_t nCuts = nKinks;
    // Pair bounds as linear functions α + βu on each sub-interval between kinks.
    for (std::size_t k = 0; k + 1 < nKinks; ++k) {
        const std::array<PairBound, 3> pb = pairBounds(qa, qb, A, 0.5 * (kinks[k] + kinks[k + 1]));
        for (int m = 0; m < 3; ++m)
            for (int q = m + 1; q < 3; ++q)
                if (pb[m].ok && pb[q].ok && pb[m].beta != pb[q].beta) {
                    const double r = (pb[q].alpha - pb[m].alpha) / (pb[m].beta - pb[q].beta);
                    if (r > kinks[k] && r < kinks[k + 1]) {
                        nodes.add(r);
                        cuts[nCuts++] = r;
                    }
                }
    }
    const double aa = qa.squaredNorm();
    if (aa > 0.0)
        nodes.add(-qb.dot(qa) / (2.0 * aa));
    return nCuts;
}

// An arc's nodes: the zeros of each axis velocity component (θ at multiples of π/2 in the
// plane) and a node at least every π/8, where the VLC is evaluated exactly.
void arcNodes(const PathPiece& p, NodeList& nodes)
{
    const double sweep = std::abs(p.sweep);
    const int parts = std::max(2, static_cast<int>(std::ceil(sweep / (kPi / 8.0))));
    for (int k = 1; k < parts; ++k)
        nodes.add(static_cast<double>(k) / parts);
    const double lo = std::min(p.theta0, p.theta0 + p.sweep), hi = std::max(p.theta0, p.theta0 + p.sweep);
    for (double th = std::ceil(lo / (kPi / 2.0)) * (kPi / 2.0); th < hi; th += kPi / 2.0)
        nodes.add((th - p.theta0) / p.sweep);
}

// Where following the cap changes on [a, b], by a scan: capFollowable() read at the multiples
// of 1/kScan within [a, b] and at its ends, each change bisected (both sides are nodes).
void scanCapChanges(const PathPiece& p, const SpeedBounds& bounds, double a, double b, NodeList& nodes)
{
    constexpr int kScan = 32;
    bool prevOk = capFollowable(p, a, bounds);
    double prevU = a;
    for (int k = static_cast<int>(std::floor(a * kScan)) + 1;; ++k) {
        const double u = std::min(b, static_cast<double>(k) / kScan);
        const bool ok = capFollowable(p, u, bounds);
        if (ok != prevOk) {
            const Change c = firstChange([&](double w) { return capFollowable(p, w, bounds); }, prevU, u, prevOk);
            nodes.add(c.kept);
            nodes.add(c.changed);
        }
        prevOk = ok;
        prevU = u;
        if (u >= b)
            break;
    }
}

// Where the VLC, the feed and the axis velocity bounds are the caps, the changes are found in
// closed form (velocityCapFollowChanges()) and each is then located on capFollowable() itself,
// from a bracket a little wider than the polynomials' rounding: so the nodes are the scan's,
// kept on the side where following the cap is as before, and changed past it. False (no node
// added) where capFollowable() does not confirm a change there: the cut is then scanned.
bool locateCapChanges(const PathPiece& p, const SpeedBounds& bounds, const Vec3& qa, const Vec3& qb, const Cut& cut,
                      NodeList& nodes)
{
    const double a = cut.c0, b = cut.c1;
    FollowChanges changes{};
    std::size_t n = 0;
    if (!velocityCapFollowChanges(p, bounds, qa, qb, cut, changes, n))
        return false;
    std::array<double, 2 * std::tuple_size_v<FollowChanges>> located{};
    for (std::size_t i = 0; i < n; ++i) {
        const FollowChange& c = changes[i];
        bool confirmed = false;
        for (double h = 1e-11; h <= 1e-7 && !confirmed; h *= 100.0) {
            const double lo = std::max(a, c.u - h), hi = std::min(b, c.u + h);
            if (capFollowable(p, lo, bounds) != c.before || capFollowable(p, hi, bounds) == c.before)
                continue;
            const Change ch = firstChange([&](double w) { return capFollowable(p, w, bounds); }, lo, hi, c.before);
            located[2 * i] = ch.kept;
            located[2 * i + 1] = ch.changed;
            confirmed = true;
        }
        if (!confirmed)
            return false;
    }
    for (std::size_t i = 0; i < 2 * n; ++i)
        nodes.add(located[i]);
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
//
// The velocity caps (feed, axis velocity, chord error) can be followed only where the ü they
// need is admissible; where that changes, the profile must leave or join them, and the passes
// need a node there (the velocity-limit analogue of the tangency points). Between a span's cuts
// this is found in closed form where the VLC is the cap (vlcFollowChanges()) or where it, the
// feed and the axis velocity bounds are (locateCapChanges()); elsewhere (the chord-error cap,
// arcs) by a scan.
bool pieceNodes(const PathPiece& p, const SpeedBounds& bounds, std::vector<double>& nodes)
{
    nodes.assign({0.0, 1.0});
    NodeList list{nodes};
    bool closedForm = true;
    if (p.kind == PathPiece::Kind::Quadratic) {
        const Vec3 qa = p.bz.p0 - 2.0 * p.bz.p1 + p.bz.p2;
        const Vec3 qb = 2.0 * (p.bz.p1 - p.bz.p0);
        std::array<double, 17> cuts{};
        const std::size_t nCuts = spanCuts(qa, qb, bounds.acceleration, list, cuts);
        sortFew(cuts.data(), nCuts);
        for (std::size_t k = 0; k + 1 < nCuts; ++k) {
            if (!(cuts[k + 1] > cuts[k]))
                continue;
            std::array<double, 2> found{};
            bool anywhere = false;
            Cut cut;
            if (!cutOf(qa, qb, bounds.acceleration, cuts[k], cuts[k + 1], cut) ||
                (!vlcFollowChanges(p, bounds, qa, qb, cut, found, anywhere) &&
                 !locateCapChanges(p, bounds, qa, qb, cut, list))) {
                closedForm = false;
                scanCapChanges(p, bounds, cuts[k], cuts[k + 1], list);
            } else if (anywhere) {
                list.add(found[0]);
                list.add(found[1]);
            }
        }
    } else {
        arcNodes(p, list);
        closedForm = false;
        scanCapChanges(p, bounds, 0.0, 1.0, list);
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
