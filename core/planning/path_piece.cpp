#include "core/planning/path_piece.h"

#include "core/util/huge_pages.h"

#include "core/fitting/corner_blend.h"
#include "core/geometry/quadrature.h"
#include "core/util/tolerances.h"

#include <algorithm>
#include <cmath>

namespace sp::planning {

Vec3 PathPiece::point(double u) const
{
    if (kind == Kind::Quadratic)
        return bz.point(u);
    const double th = theta0 + u * sweep;
    const double r = radius + u * radiusChange;
    Vec3 q = center;
    q[a0] += r * std::cos(th);
    q[a1] += r * std::sin(th);
    q[an] += u * rise;
    return q;
}

void PathPiece::arcDerivatives(double u, Vec3& d1, Vec3& d2) const
{
    const double th = theta0 + u * sweep;
    const double c = std::cos(th), s = std::sin(th);
    const double r = radius + u * radiusChange, dr = radiusChange;
    Vec3 radial = Vec3::Zero(), tangential = Vec3::Zero();
    radial[a0] = c;
    radial[a1] = s;
    tangential[a0] = -s;
    tangential[a1] = c;
    d1 = dr * radial + sweep * r * tangential;
    d1[an] += rise;
    d2 = 2.0 * dr * sweep * tangential - sweep * sweep * r * radial;
}

double PathPiece::arcCoordinateDelta(int axis, double ua, double ub) const
{
    const double du = ub - ua;
    const double ta = theta0 + ua * sweep, tb = theta0 + ub * sweep;
    const double sm = std::sin(0.5 * (tb - ta)), mid = 0.5 * (ta + tb);
    const double dc = -2.0 * std::sin(mid) * sm; // cos tb − cos ta
    const double ds = 2.0 * std::cos(mid) * sm;  // sin tb − sin ta
    const double rb = radius + ub * radiusChange;
    // r_b cos θb − r_a cos θa = r_b (cos θb − cos θa) + (r_b − r_a) cos θa, likewise for sin.
    const double e1 = axis == a0 ? 1.0 : 0.0, e2 = axis == a1 ? 1.0 : 0.0;
    return rb * (dc * e1 + ds * e2) + du * radiusChange * (std::cos(ta) * e1 + std::sin(ta) * e2) +
           (axis == an ? du * rise : 0.0);
}

double PathPiece::length() const
{
    if (kind == Kind::Arc && radiusChange == 0.0)
        return std::hypot(sweep * radius, rise);
    // |P'(u)| is smooth on a quadratic span and on an arc.
    return geometry::gaussLegendre8([this](double u) { return sigmaAt(*this, u); }, 0.0, 1.0);
}

namespace {

// The controller's blend of the corner where line `a` (the last piece so far) meets line `b`
// (`next`, about to be added): a quadratic span from a point ℓ before the corner to one ℓ after
// it, its control point at the corner. It deviates ℓ·sin(θ/2)/2 from the corner (θ the turn),
// so ℓ = 2P/sin(θ/2), at most 45% of either line so that neighbouring blends never meet (and
// the line between them keeps a length).
// Straight joins and reversals (where the tool stops anyway) are left as they are.
void blendLines(const fitting::PathSegment& a, const fitting::PathSegment& b, double tolerance,
                std::vector<PathPiece>& pieces, PathPiece& next)
{
    PathPiece& prev = pieces.back();
    if (a.type != fitting::SegmentType::Line || prev.kind != PathPiece::Kind::Quadratic || prev.rapid != next.rapid)
        return;
    const Vec3 corner = b.start;
    const Vec3 la = a.end - a.start, lb = b.end - b.start;
    const double na = la.norm(), nb = lb.norm();
    if (!(na > 0.0 && nb > 0.0) || (prev.bz.p2 - corner).norm() > util::kSamePointMm)
        return;
    const Vec3 d1 = la / na, d2 = lb / nb;
    // sin(θ/2) of the turn θ from the chord of the two unit directions, |d1 − d2| = 2 sin(θ/2)
    // (well conditioned at every angle, and no atan2 and sine per corner); θ's bounds compared
    // through it, sin(θ/2) rising on [0, π].
    static const double sinHalfCorner = std::sin(0.5 * kCornerAngle);
    static const double sinHalfMaxTurn = std::sin(0.5 * fitting::kMaxBlendTurn);
    const double sinHalf = 0.5 * (d1 - d2).norm();
    if (!(sinHalf > sinHalfCorner) || sinHalf > sinHalfMaxTurn)
        return;
    const double len = std::min({2.0 * tolerance / sinHalf, fitting::kMaxTrim * na, fitting::kMaxTrim * nb});
    const Vec3 p0 = corner - len * d1, p2 = corner + len * d2;
    prev.bz = {prev.bz.p0, 0.5 * (prev.bz.p0 + p0), p0};
    PathPiece blend = next;
    blend.bz = {p0, corner, p2};
    blend.feedCap = std::min(prev.feedCap, next.feedCap);
    pieces.push_back(blend);
    next.bz = {p2, 0.5 * (p2 + next.bz.p2), next.bz.p2};
}

} // namespace

std::vector<PathPiece> buildPieces(const fitting::FittedPath& path, const machine::MachineProfile& machine,
                                   const PlanOptions& options)
{
    std::vector<PathPiece> pieces;
    // Sized up front: a piece is ~230 bytes, and growing by doubling would hold two copies.
    std::size_t count = 0;
    for (const fitting::PathSegment& seg : path.segments)
        count += (seg.type == fitting::SegmentType::BSpline && seg.spline >= 0
                      ? path.splines[static_cast<std::size_t>(seg.spline)].spanCount()
                      : 1) +
                 (seg.blendIn ? 1 : 0);
    pieces.reserve(count);
    util::adviseHugePagesFor(pieces);
    for (std::size_t si = 0; si < path.segments.size(); ++si) {
        const fitting::PathSegment& seg = path.segments[si];
        double cap = seg.rapid ? machine.rapidFeed : machine.maxFeed;
        if (!seg.rapid && !options.ignoreProgramFeed && seg.feed > 0.0)
            cap = std::min(cap, seg.feed);
        PathPiece base;
        base.feedCap = cap;
        base.rapid = seg.rapid;
        base.segment = static_cast<std::uint32_t>(si);
        switch (seg.type) {
        case fitting::SegmentType::Line:
            base.bz = {seg.start, 0.5 * (seg.start + seg.end), seg.end};
            if (seg.blendIn && options.controllerBlend > 0.0 && si > 0 && !pieces.empty())
                blendLines(path.segments[si - 1], seg, options.controllerBlend, pieces, base);
            pieces.push_back(base);
            break;
        case fitting::SegmentType::BSpline:
            for (const auto& bz : path.splines[static_cast<std::size_t>(seg.spline)].toBezier()) {
                base.bz = bz;
                pieces.push_back(base);
            }
            break;
        case fitting::SegmentType::Arc: {
            const gcode::ArcData& arc = path.arcs[static_cast<std::size_t>(seg.arc)];
            const gcode::ArcGeometry g = gcode::arcGeometry(arc, seg.start, seg.end, seg.clockwise);
            const int an = g.an;
            base.kind = PathPiece::Kind::Arc;
            base.a0 = static_cast<std::int8_t>(g.a0);
            base.a1 = static_cast<std::int8_t>(g.a1);
            base.an = static_cast<std::int8_t>(an);
            base.center = arc.center;
            base.radius = g.r0;
            base.radiusChange = g.r1 - g.r0;
            base.theta0 = g.theta0;
            base.sweep = g.sweep;
            base.rise = seg.end[an] - seg.start[an];
            base.center[an] = seg.start[an];
            pieces.push_back(base);
            break;
        }
        }
    }
    // Stops: at the first piece, between rapid and feed moves, and where the tangent turns by
    // more than kCornerAngle (its cosine compared, not the angle: an acos per piece).
    const double cosCorner = std::cos(kCornerAngle);
    auto endPoint = [](const PathPiece& q, double u) {
        if (q.kind == PathPiece::Kind::Quadratic)
            return u == 0.0 ? q.bz.p0 : q.bz.p2; // what point() gives there, without evaluating it
        return q.point(u);
    };
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        if (i == 0 || pieces[i].rapid != pieces[i - 1].rapid) {
            pieces[i].stopBefore = true;
            continue;
        }
        Vec3 a1, a2, b1, b2;
        pieces[i - 1].derivatives(1.0, a1, a2);
        pieces[i].derivatives(0.0, b1, b2);
        const double na = a1.norm(), nb = b1.norm();
        const double c = na > 0 && nb > 0 ? a1.dot(b1) / (na * nb) : -1.0;
        const bool joined = (endPoint(pieces[i - 1], 1.0) - endPoint(pieces[i], 0.0)).norm() <= 1e-9;
        pieces[i].stopBefore = !joined || !(c >= cosCorner);
    }
    return pieces;
}

} // namespace sp::planning
