#include "core/geometry/quadratic_bspline.h"

#include <algorithm>
#include <cassert>

namespace sp::geometry {

bool QuadraticBSpline::valid() const
{
    const std::size_t n = controlPoints.size();
    if (n < 3 || knots.size() != n + 3)
        return false;
    if (!std::is_sorted(knots.begin(), knots.end()))
        return false;
    if (knots[0] != knots[1] || knots[1] != knots[2])
        return false;
    const std::size_t m = knots.size();
    if (knots[m - 1] != knots[m - 2] || knots[m - 2] != knots[m - 3])
        return false;
    return knots.back() > knots.front();
}

namespace {
// Knot-vector index i of the i-th non-empty span: the span is [knots[i], knots[i+1]], using
// control points i−2, i−1, i.
std::size_t spanKnotIndex(const std::vector<double>& knots, std::size_t k)
{
    std::size_t seen = 0;
    const std::size_t n = knots.size() - 3; // control points
    for (std::size_t i = 2; i < n; ++i) {
        if (knots[i + 1] > knots[i]) {
            if (seen == k)
                return i;
            ++seen;
        }
    }
    assert(false && "span index out of range");
    return 2;
}

QuadraticBezier spanAtKnot(const QuadraticBSpline& s, std::size_t i)
{
    const auto& u = s.knots;
    const auto& Q = s.controlPoints;
    // b0 is the spline point at u_i, b2 at u_{i+1}, b1 the middle control point.
    const double d0 = u[i + 1] - u[i - 1];
    const double d2 = u[i + 2] - u[i];
    const double a = d0 > 0.0 ? (u[i + 1] - u[i]) / d0 : 0.0;
    const double b = d2 > 0.0 ? (u[i + 2] - u[i + 1]) / d2 : 0.0;
    return QuadraticBezier{a * Q[i - 2] + (1.0 - a) * Q[i - 1], Q[i - 1],
                           b * Q[i - 1] + (1.0 - b) * Q[i]};
}
} // namespace

QuadraticBezier QuadraticBSpline::knotSpan(std::size_t i) const { return spanAtKnot(*this, i); }

std::size_t QuadraticBSpline::spanCount() const
{
    std::size_t count = 0;
    for (std::size_t i = 2; i < controlPoints.size(); ++i)
        if (knots[i + 1] > knots[i])
            ++count;
    return count;
}

QuadraticBezier QuadraticBSpline::span(std::size_t k) const
{
    return spanAtKnot(*this, spanKnotIndex(knots, k));
}

double QuadraticBSpline::spanStart(std::size_t k) const { return knots[spanKnotIndex(knots, k)]; }
double QuadraticBSpline::spanEnd(std::size_t k) const { return knots[spanKnotIndex(knots, k) + 1]; }

std::vector<QuadraticBezier> QuadraticBSpline::toBezier() const
{
    std::vector<QuadraticBezier> out;
    const std::size_t n = controlPoints.size();
    for (std::size_t i = 2; i < n; ++i)
        if (knots[i + 1] > knots[i])
            out.push_back(spanAtKnot(*this, i));
    return out;
}

Vec3 QuadraticBSpline::point(double u) const
{
    const std::size_t n = controlPoints.size();
    u = std::clamp(u, knots.front(), knots.back());
    // Last span whose start is <= u.
    std::size_t i = 2;
    for (std::size_t j = 2; j < n; ++j)
        if (knots[j + 1] > knots[j] && knots[j] <= u)
            i = j;
    const QuadraticBezier bz = spanAtKnot(*this, i);
    const double len = knots[i + 1] - knots[i];
    return bz.point(len > 0.0 ? (u - knots[i]) / len : 0.0);
}

} // namespace sp::geometry
