#include "core/geometry/nurbs.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace sp::geometry {

namespace {

constexpr int kMaxOrder = 10;
// Checks per Hermite pair, and how often a piece may be halved.
constexpr int kChecks = 32;
constexpr int kMaxDepth = 30;
// A curve that needs more quadratic spans than this many per control point is refused (a
// bound on time and memory for any input; a real curve needs a few per control point).
constexpr std::size_t kMaxPiecesPerControlPoint = 128;
// Below this fraction of the curve's size, double precision cannot tell points apart: the
// conversion's tolerance is at least that.
constexpr double kRelativeFloor = 1e-9;
// Where a knot repeated `order` times lets the curve jump, the two sides must meet [mm].
constexpr double kJumpMm = 1e-6;

using V4 = Eigen::Vector4d;

V4 homogeneous(const NurbsCurve& c, std::size_t i)
{
    const double w = c.weights.empty() ? 1.0 : c.weights[i];
    const Vec3& p = c.controlPoints[i];
    return V4(w * p.x(), w * p.y(), w * p.z(), w);
}

// The B-spline basis functions of degree p that are non-zero on knot span s (U[s] ≤ u ≤
// U[s+1]), evaluated with that span's polynomials: N[r] belongs to control point s − p + r.
// (The recurrence of Cox and de Boor in the triangular form.)
void basis(const std::vector<double>& U, std::size_t s, int p, double u, double* N)
{
    double left[kMaxOrder + 1], right[kMaxOrder + 1];
    N[0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = u - U[s + 1 - static_cast<std::size_t>(j)];
        right[j] = U[s + static_cast<std::size_t>(j)] - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            const double den = right[r + 1] + left[j - r];
            const double t = den != 0.0 ? N[r] / den : 0.0;
            N[r] = saved + right[r + 1] * t;
            saved = left[j - r] * t;
        }
        N[j] = saved;
    }
}

struct PointAndTangent {
    Vec3 p;
    Vec3 d; ///< dC/du
};

// The curve and its derivative at u with the polynomials of span s, so that at a span's end
// the one-sided value of that span comes out (what a corner between spans needs).
PointAndTangent evalInSpan(const NurbsCurve& c, std::size_t s, double u)
{
    const int p = c.order - 1;
    const auto& U = c.knots;
    double N[kMaxOrder + 1];
    basis(U, s, p, u, N);
    V4 a = V4::Zero();
    for (int r = 0; r <= p; ++r)
        a += N[r] * homogeneous(c, s - static_cast<std::size_t>(p) + static_cast<std::size_t>(r));
    V4 da = V4::Zero();
    if (p >= 1) {
        // The derivative is a spline of degree p − 1 with control points
        // p (Pw_j − Pw_{j−1}) / (U_{j+p} − U_j) on the same knots.
        basis(U, s, p - 1, u, N);
        for (int r = 0; r < p; ++r) {
            const std::size_t j = s - static_cast<std::size_t>(p) + 1 + static_cast<std::size_t>(r);
            const double den = U[j + static_cast<std::size_t>(p)] - U[j];
            if (den > 0.0)
                da += N[r] * (p / den) * (homogeneous(c, j) - homogeneous(c, j - 1));
        }
    }
    const double w = a[3];
    const Vec3 pt = a.head<3>() / w;
    const Vec3 d = (da.head<3>() - da[3] * pt) / w;
    return {pt, d};
}

// The curve alone at u with the polynomials of span s (the checks need no derivative).
Vec3 pointInSpan(const NurbsCurve& c, std::size_t s, double u)
{
    const int p = c.order - 1;
    double N[kMaxOrder + 1];
    basis(c.knots, s, p, u, N);
    V4 a = V4::Zero();
    for (int r = 0; r <= p; ++r)
        a += N[r] * homogeneous(c, s - static_cast<std::size_t>(p) + static_cast<std::size_t>(r));
    return a.head<3>() / a[3];
}

// The non-empty span holding u (the last one at the end).
std::size_t spanOf(const NurbsCurve& c, double u)
{
    const std::size_t p = static_cast<std::size_t>(c.order - 1);
    const std::size_t n = c.controlPoints.size();
    std::size_t s = p;
    for (std::size_t i = p; i < n; ++i)
        if (c.knots[i + 1] > c.knots[i] && u >= c.knots[i])
            s = i;
    return s;
}

// A quadratic Hermite pair: two quadratic spans through a and b with the curve's tangents
// there, joined C1 at the middle of the parameter (knots 0, 0, 0, ½, 1, 1, 1 on the piece).
struct HermitePair {
    Vec3 p0, q1, q3, p4;
    Vec3 at(double t) const
    {
        const Vec3 m = 0.5 * (q1 + q3);
        if (t <= 0.5) {
            const double s = 2.0 * t;
            return (1 - s) * (1 - s) * p0 + 2 * s * (1 - s) * q1 + s * s * m;
        }
        const double s = 2.0 * t - 1.0;
        return (1 - s) * (1 - s) * m + 2 * s * (1 - s) * q3 + s * s * p4;
    }
};

HermitePair hermite(const PointAndTangent& a, const PointAndTangent& b, double du)
{
    // With the piece's parameter running over du, the pair's end derivatives are
    // 4 (q1 − p0) / du and 4 (p4 − q3) / du: equal to the curve's.
    return {a.p, a.p + a.d * (0.25 * du), b.p - b.d * (0.25 * du), b.p};
}

struct Piece {
    double a = 0.0, b = 0.0;
    HermitePair h;
    bool cornerAfter = false;
};

} // namespace

bool NurbsCurve::rational() const
{
    for (double w : weights)
        if (w != weights.front())
            return true;
    return false;
}

std::string NurbsCurve::problem() const
{
    const std::size_t n = controlPoints.size();
    if (order < 2 || order > kMaxOrder)
        return "order must be from 2 to " + std::to_string(kMaxOrder);
    const std::size_t k = static_cast<std::size_t>(order);
    if (n < k)
        return "a curve of order " + std::to_string(order) + " needs at least " +
               std::to_string(order) + " control points";
    if (knots.size() != n + k)
        return "a curve of order " + std::to_string(order) + " needs " + std::to_string(order) +
               " more knots than control points";
    for (std::size_t i = 0; i < knots.size(); ++i) {
        if (!std::isfinite(knots[i]))
            return "knots must be finite";
        if (i > 0 && knots[i] < knots[i - 1])
            return "knots must not decrease";
    }
    if (knots[k - 1] != knots[0] || knots[knots.size() - k] != knots.back())
        return "the curve is not clamped (first and last " + std::to_string(order) +
               " knots must be equal)";
    if (!(knots.back() > knots.front()))
        return "the knots span no parameter";
    if (!weights.empty()) {
        if (weights.size() != n)
            return "one weight per control point";
        for (double w : weights)
            if (!(w > 0.0) || !std::isfinite(w))
                return "weights must be positive";
    }
    // Interior knots: none equal to an end (the end would repeat more than `order` times),
    // none repeated more than `order` times, and where one is repeated `order` times (the
    // curve may jump there) both sides must meet.
    const std::size_t last = knots.size() - k; // first knot of the closing run
    for (std::size_t i = k; i < last;) {
        if (knots[i] == knots.front() || knots[i] == knots.back())
            return "no knot may repeat more than " + std::to_string(order) + " times";
        std::size_t m = 1;
        while (i + m < last && knots[i + m] == knots[i])
            ++m;
        if (m > k)
            return "no knot may repeat more than " + std::to_string(order) + " times";
        if (m == k) {
            const PointAndTangent l = evalInSpan(*this, i - 1, knots[i]);
            const PointAndTangent r = evalInSpan(*this, i + m - 1, knots[i]);
            if ((l.p - r.p).norm() > kJumpMm)
                return "the curve jumps at a knot repeated " + std::to_string(order) + " times";
        }
        i += m;
    }
    return {};
}

Vec3 NurbsCurve::point(double u) const
{
    u = std::clamp(u, knots.front(), knots.back());
    return pointInSpan(*this, spanOf(*this, u), u);
}

std::vector<double> uniformClampedKnots(std::size_t controlPoints, int order)
{
    const std::size_t k = static_cast<std::size_t>(order);
    std::vector<double> out;
    out.reserve(controlPoints + k);
    for (std::size_t i = 0; i < controlPoints + k; ++i)
        out.push_back(static_cast<double>(i < k ? 0 : std::min(i - k + 1, controlPoints - k + 1)));
    return out;
}

namespace {

// A non-rational quadratic: the same curve, only its parameter rescaled to mm of path length.
QuadraticApproximation rescaledQuadratic(const NurbsCurve& c)
{
    QuadraticApproximation out;
    const std::size_t n = c.controlPoints.size();
    const auto& U = c.knots;
    double length = 0.0;
    Vec3 prev = c.controlPoints.front();
    for (std::size_t s = 2; s < n; ++s) {
        if (!(U[s + 1] > U[s]))
            continue;
        for (int k = 1; k <= kChecks; ++k) {
            const double u = U[s] + (U[s + 1] - U[s]) * k / kChecks;
            const Vec3 q = pointInSpan(c, s, u);
            length += (q - prev).norm();
            prev = q;
        }
    }
    const double scale = length > 0.0 ? length / (U.back() - U.front()) : 1.0;
    out.spline.controlPoints = c.controlPoints;
    for (double k : U)
        out.spline.knots.push_back((k - U.front()) * scale);
    out.exact = true;
    return out;
}

// Knot span s of the curve as Hermite pairs within maxErrorMm, appended to `pieces` in order:
// [a, b] is halved until its pair is within. False when that takes more than maxPieces.
bool spanPieces(const NurbsCurve& c, std::size_t s, double maxErrorMm, std::size_t maxPieces,
                std::vector<Piece>& pieces, double& length, QuadraticApproximation& out)
{
    const auto& U = c.knots;
    struct Todo {
        double a, b;
        int depth;
    };
    std::vector<Todo> stack{{U[s], U[s + 1], 0}};
    while (!stack.empty()) {
        if (pieces.size() >= maxPieces)
            return false;
        const Todo t = stack.back();
        stack.pop_back();
        const PointAndTangent pa = evalInSpan(c, s, t.a);
        const PointAndTangent pb = evalInSpan(c, s, t.b);
        const HermitePair h = hermite(pa, pb, t.b - t.a);
        double err = 0.0, chord = 0.0;
        Vec3 prev = h.p0;
        for (int k = 1; k <= kChecks; ++k) {
            const double f = static_cast<double>(k) / kChecks;
            const Vec3 q = h.at(f);
            if (k < kChecks)
                err = std::max(err, (q - pointInSpan(c, s, t.a + (t.b - t.a) * f)).norm());
            chord += (q - prev).norm();
            prev = q;
        }
        if (err > maxErrorMm && t.depth < kMaxDepth) {
            const double m = 0.5 * (t.a + t.b);
            stack.push_back({m, t.b, t.depth + 1});
            stack.push_back({t.a, m, t.depth + 1});
            continue;
        }
        out.maxError = std::max(out.maxError, err);
        length += chord;
        pieces.push_back({t.a, t.b, h, false});
    }
    return true;
}

// The Hermite pairs as one quadratic B-spline, its parameter in mm of path length.
void splineFromPieces(const std::vector<Piece>& pieces, double u0, double scale, QuadraticBSpline& sp)
{
    auto knot = [&](double u) { return (u - u0) * scale; };
    sp.knots.assign(3, 0.0);
    sp.controlPoints.push_back(pieces.front().h.p0);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const Piece& pc = pieces[i];
        sp.controlPoints.push_back(pc.h.q1);
        sp.controlPoints.push_back(pc.h.q3);
        sp.knots.push_back(knot(0.5 * (pc.a + pc.b)));
        const bool last = i + 1 == pieces.size();
        // A single knot where the pair meets the next with the same tangent (the curve's
        // point there is then the average of q3 and the next q1, weighted by the knot
        // intervals: exactly p4); a double knot, through p4, at a corner.
        const int multiplicity = last ? 3 : pc.cornerAfter ? 2 : 1;
        for (int k = 0; k < multiplicity; ++k)
            sp.knots.push_back(knot(pc.b));
        if (multiplicity > 1)
            sp.controlPoints.push_back(pc.h.p4);
    }
}

} // namespace

QuadraticApproximation toQuadratic(const NurbsCurve& c, double maxErrorMm)
{
    if (c.order == 3 && !c.rational())
        return rescaledQuadratic(c);
    QuadraticApproximation out;
    const std::size_t n = c.controlPoints.size();
    const std::size_t p = static_cast<std::size_t>(c.order - 1);
    const auto& U = c.knots;
    // Positive weights keep the curve in the hull of its control points.
    Vec3 lo = c.controlPoints.front(), hi = lo;
    for (const Vec3& q : c.controlPoints) {
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
    }
    maxErrorMm = std::max(maxErrorMm, kRelativeFloor * (hi - lo).norm());
    const std::size_t maxPieces = kMaxPiecesPerControlPoint * n;
    std::vector<Piece> pieces;
    double length = 0.0;
    for (std::size_t s = p; s < n; ++s) {
        if (!(U[s + 1] > U[s]))
            continue;
        if (!spanPieces(c, s, maxErrorMm, maxPieces, pieces, length, out)) {
            out.complete = false;
            return out;
        }
        // A knot repeated order − 1 times or more is a corner of the curve (C0 at best).
        if (s + 1 < n) {
            std::size_t m = 1;
            while (s + 1 + m < U.size() && U[s + 1 + m] == U[s + 1])
                ++m;
            pieces.back().cornerAfter = m + 1 >= static_cast<std::size_t>(c.order);
        }
    }
    const double scale = length > 0.0 ? length / (U.back() - U.front()) : 1.0;
    splineFromPieces(pieces, U.front(), scale, out.spline);
    return out;
}

} // namespace sp::geometry
