#include "core/pipeline/verify.h"

#include "core/geometry/quadratic_bezier.h"
#include "core/geometry/quadratic_bspline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sp::pipeline {

using geometry::QuadraticBezier;
using geometry::Vec3;

namespace {

// One element of a tool path: a line or a quadratic span (exact), arcs as short chords.
struct Element {
    QuadraticBezier bz; // a line is the straight span (p1 at the midpoint)
    bool straight = false;
    std::uint32_t line = 0; // of the motion it is part of
    double distanceTo(const Vec3& p) const
    {
        return straight ? geometry::distanceToSegment(p, bz.p0, bz.p2) : bz.distanceTo(p);
    }
};

// The elements of every motion of `p`, in order; arcs become chords with an error below `chord`.
std::vector<Element> elementsOf(const gcode::Program& p, double chord)
{
    std::vector<Element> out;
    std::uint32_t source = 0;
    auto line = [&](const Vec3& a, const Vec3& b) {
        if ((b - a).norm() > 0.0)
            out.push_back({{a, 0.5 * (a + b), b}, true, source});
    };
    for (std::size_t i = 0; i < p.motions.size(); ++i) {
        const auto& m = p.motions[i];
        source = p.motionLine(i);
        const Vec3 s = p.motionStart(i);
        switch (m.type) {
        case gcode::MotionType::Rapid:
        case gcode::MotionType::Linear:
            line(s, m.end);
            break;
        case gcode::MotionType::ArcCW:
        case gcode::MotionType::ArcCCW: {
            const auto& arc = p.arcs[static_cast<std::size_t>(m.arc)];
            const gcode::ArcGeometry g = gcode::arcGeometry(arc, s, m.end, m.type == gcode::MotionType::ArcCW);
            const double r = std::max(std::min(g.r0, g.r1), 1e-9);
            // Sagitta of a chord spanning angle φ: r(1 − cos(φ/2)) ≤ chord.
            const double step = 2.0 * std::acos(std::max(-1.0, 1.0 - chord / r));
            const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(std::abs(g.sweep) / step)));
            Vec3 prev = s;
            for (std::size_t k = 1; k <= n; ++k) {
                const double t = static_cast<double>(k) / static_cast<double>(n);
                const Vec3 q = k == n ? m.end : gcode::arcPoint(arc, g, s, m.end, t);
                line(prev, q);
                prev = q;
            }
            break;
        }
        case gcode::MotionType::Quadratic:
        case gcode::MotionType::Nurbs: {
            for (const auto& bz : p.splines[static_cast<std::size_t>(m.arc)].toBezier())
                out.push_back({bz, false, source});
            break;
        }
        }
    }
    return out;
}

// Elements in a uniform grid, for nearest-distance queries within a radius.
class ElementGrid {
public:
    ElementGrid(const std::vector<Element>& elems, double radius) : m_radius(radius), m_cell(kCellsPerRadius * radius)
    {
        // Long elements are cut into pieces no longer than a cell, so that each one covers a
        // few cells rather than its whole bounding box.
        for (const Element& e : elems) {
            const double len = (e.bz.p1 - e.bz.p0).norm() + (e.bz.p2 - e.bz.p1).norm();
            const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / m_cell)));
            for (std::size_t k = 0; k < n; ++k) {
                const double s0 = static_cast<double>(k) / n, s1 = static_cast<double>(k + 1) / n;
                const Vec3 mid = (1 - s0) * (1 - s1) * e.bz.p0 + ((1 - s0) * s1 + s0 * (1 - s1)) * e.bz.p1 +
                                 s0 * s1 * e.bz.p2;
                m_elems.push_back({{e.bz.point(s0), mid, e.bz.point(s1)}, e.straight, e.line});
            }
        }
        // Cells as one sorted array of (cell key, element): a long program has millions of
        // entries, and a map of vectors spent most of the check's time allocating them.
        for (std::uint32_t id = 0; id < m_elems.size(); ++id) {
            const auto& b = m_elems[id].bz;
            const Vec3 lo = b.p0.cwiseMin(b.p1).cwiseMin(b.p2) - Vec3::Constant(radius);
            const Vec3 hi = b.p0.cwiseMax(b.p1).cwiseMax(b.p2) + Vec3::Constant(radius);
            const auto c0 = cellOf(lo), c1 = cellOf(hi);
            for (long x = c0[0]; x <= c1[0]; ++x)
                for (long y = c0[1]; y <= c1[1]; ++y)
                    for (long z = c0[2]; z <= c1[2]; ++z)
                        m_cells.push_back({key(x, y, z), id});
        }
        std::sort(m_cells.begin(), m_cells.end());
    }

    /// Distance to the nearest element, or the radius when none is within it.
    double distance(const Vec3& p) const
    {
        const auto c = cellOf(p);
        const std::int64_t k = key(c[0], c[1], c[2]);
        double best = m_radius;
        auto it = std::lower_bound(m_cells.begin(), m_cells.end(), std::pair<std::int64_t, std::uint32_t>{k, 0});
        for (; it != m_cells.end() && it->first == k; ++it)
            best = std::min(best, m_elems[it->second].distanceTo(p));
        return best;
    }

private:
    std::array<long, 3> cellOf(const Vec3& p) const
    {
        return {static_cast<long>(std::floor(p.x() / m_cell)), static_cast<long>(std::floor(p.y() / m_cell)),
                static_cast<long>(std::floor(p.z() / m_cell))};
    }
    static std::int64_t key(long x, long y, long z)
    {
        return (static_cast<std::int64_t>(x) * 73856093) ^ (static_cast<std::int64_t>(y) * 19349663) ^
               (static_cast<std::int64_t>(z) * 83492791);
    }
    std::vector<Element> m_elems;
    // Cells (and pieces) a few radii wide: fewer entries to sort for a long program, a few more
    // candidates per query.
    static constexpr double kCellsPerRadius = 4.0;
    double m_radius;
    double m_cell;
    std::vector<std::pair<std::int64_t, std::uint32_t>> m_cells; ///< sorted by cell key
};

// The largest distance from the elements of `from` to those of `to`. Along each element the
// distance to a fixed set is 1-Lipschitz, so between samples a, b an arc of length ℓ is within
// (d_a + d_b + ℓ)/2; intervals are bisected until that bound is within the tolerance, or ℓ is
// below tolerance/1000; the sampled maximum is returned.
double oneSide(const std::vector<Element>& from, const ElementGrid& to, double tol, bool& capped,
               std::size_t& samples, VerifyResult::Farthest& farthest)
{
    double worst = 0.0;
    struct Iv {
        double u0, u1, d0, d1;
    };
    std::vector<Iv> stack;
    for (const Element& e : from) {
        auto dist = [&](double u) {
            ++samples;
            const Vec3 q = e.bz.point(u);
            const double d = to.distance(q);
            if (d >= 8.0 * tol)
                capped = true;
            if (d > worst) {
                worst = d;
                farthest = {e.line, q};
            }
            return d;
        };
        stack.clear();
        stack.push_back({0.0, 1.0, dist(0.0), dist(1.0)});
        while (!stack.empty()) {
            const Iv iv = stack.back();
            stack.pop_back();
            const double len = e.bz.arcLengthBound(iv.u0, iv.u1);
            if (0.5 * (iv.d0 + iv.d1 + len) <= tol || len < 1e-3 * tol)
                continue;
            const double um = 0.5 * (iv.u0 + iv.u1);
            const double dm = dist(um);
            if (dm > tol && len < 1e-1 * tol)
                continue; // already out of tolerance here; no need to resolve it further
            stack.push_back({um, iv.u1, dm, iv.d1});
            stack.push_back({iv.u0, um, iv.d0, dm});
        }
    }
    return worst;
}

// Where a program first sets an axis (Motion::known): the line, the value, and the path
// length [mm] the tool has run before (straight from each motion's start to its end).
struct FirstSetting {
    bool set = false;
    std::uint32_t line = 0;
    double value = 0.0, before = 0.0;
};

std::array<FirstSetting, 3> firstSettings(const gcode::Program& p)
{
    std::array<FirstSetting, 3> out;
    double length = 0.0;
    for (std::size_t i = 0; i < p.motions.size(); ++i) {
        const auto& m = p.motions[i];
        for (int a = 0; a < 3; ++a)
            if (!out[a].set && (m.known & (1u << a)))
                out[a] = {true, p.motionLine(i), m.end[a], length};
        length += (m.end - p.motionStart(i)).norm();
    }
    return out;
}

// The first place where `b` sets an axis otherwise than `a` does, said in words; empty: none.
std::string axisProblem(const gcode::Program& a, const gcode::Program& b, double tolerance)
{
    const auto sa = firstSettings(a), sb = firstSettings(b);
    char text[512];
    for (int k = 0; k < 3; ++k) {
        const char axis = "XYZ"[k];
        if (!sb[k].set)
            continue;
        if (!sa[k].set) {
            std::snprintf(text, sizeof text, "the exported program sets %c at line %u; the original never sets it",
                          axis, sb[k].line);
            return text;
        }
        if (std::abs(sa[k].value - sb[k].value) > tolerance || sb[k].before < sa[k].before - tolerance) {
            std::snprintf(text, sizeof text,
                          "the exported program first sets %c to %.5f mm at line %u after %.5f mm of motion; "
                          "the original first sets it to %.5f mm at line %u after %.5f mm",
                          axis, sb[k].value, sb[k].line, sb[k].before, sa[k].value, sa[k].line, sa[k].before);
            return text;
        }
    }
    return {};
}

} // namespace

VerifyResult comparePaths(const gcode::Program& a, const gcode::Program& b, double tolerance)
{
    VerifyResult r;
    const double chord = tolerance / 1000.0;
    const std::vector<Element> ea = elementsOf(a, chord), eb = elementsOf(b, chord);
    const ElementGrid ga(ea, 8.0 * tolerance), gb(eb, 8.0 * tolerance);
    r.aToB = oneSide(ea, gb, tolerance, r.capped, r.samples, r.farthestAtoB);
    r.bToA = oneSide(eb, ga, tolerance, r.capped, r.samples, r.farthestBtoA);
    r.axisProblem = axisProblem(a, b, tolerance);
    return r;
}

} // namespace sp::pipeline
