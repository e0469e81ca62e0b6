#include "core/geometry/douglas_peucker.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sp::geometry {

namespace {

// Points per block of the pruned search, and the fewest points in an interval for which the
// blocks are used.
constexpr std::size_t kBlock = 64;
constexpr std::size_t kPrunedFrom = 4 * kBlock;

// A ball around the points of one block: every point of it is within `radius` of `center`.
struct Ball {
    Vec3 center;
    double radius;
};

// The farthest point from a chord, by squared distance (the order of the distance without a
// square root per point), first index on a tie: what Douglas–Peucker splits at.
class Farthest {
public:
    Farthest(const std::vector<Vec3>& points, std::size_t a, std::size_t b)
        : m_points(points), m_pa(points[a]), m_ab(points[b] - points[a]), m_worst(a)
    {
        const double len2 = m_ab.squaredNorm();
        m_inv = len2 > 0.0 ? 1.0 / len2 : 0.0;
    }
    double distance2(const Vec3& p) const
    {
        const Vec3 ap = p - m_pa;
        const double t = std::clamp(ap.dot(m_ab) * m_inv, 0.0, 1.0);
        return (ap - t * m_ab).squaredNorm();
    }
    void scan(std::size_t from, std::size_t to) // points [from, to)
    {
        for (std::size_t k = from; k < to; ++k) {
            const double d2 = distance2(m_points[k]);
            if (d2 > m_max2 || (d2 == m_max2 && d2 > 0.0 && k < m_worst)) {
                m_max2 = d2;
                m_worst = k;
            }
        }
    }
    double max2() const { return m_max2; }
    std::size_t worst() const { return m_worst; }

private:
    const std::vector<Vec3>& m_points;
    Vec3 m_pa, m_ab;
    double m_inv = 0.0;
    double m_max2 = 0.0;
    std::size_t m_worst;
};

} // namespace

std::vector<std::size_t> douglasPeucker(const std::vector<Vec3>& points, double tolerance)
{
    const std::size_t n = points.size();
    if (n <= 2) {
        std::vector<std::size_t> all(n);
        for (std::size_t i = 0; i < n; ++i)
            all[i] = i;
        return all;
    }
    // On a long polyline the scan for the farthest point is the time, and it can split off a
    // little at a time (a zig-zag raster: about one row per split, so every row is scanned
    // again for every row before it). The blocks' balls bound each block's distance from the
    // chord (distance to a segment is 1-Lipschitz): a block whose bound is below the farthest
    // point found so far is not scanned. The result is the plain scan's, tie included.
    std::vector<Ball> balls;
    if (n >= kPrunedFrom) {
        balls.resize(n / kBlock);
        for (std::size_t k = 0; k < balls.size(); ++k) {
            Vec3 lo = points[k * kBlock], hi = lo;
            for (std::size_t i = k * kBlock; i < (k + 1) * kBlock; ++i) {
                lo = lo.cwiseMin(points[i]);
                hi = hi.cwiseMax(points[i]);
            }
            const Vec3 c = 0.5 * (lo + hi);
            double r2 = 0.0;
            for (std::size_t i = k * kBlock; i < (k + 1) * kBlock; ++i)
                r2 = std::max(r2, (points[i] - c).squaredNorm());
            balls[k] = {c, std::sqrt(r2)};
        }
    }
    std::vector<double> bound; // per block of the current interval
    std::vector<char> keep(n, 0);
    keep[0] = keep[n - 1] = 1;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        Farthest f(points, a, b);
        if (b - a < kPrunedFrom) {
            f.scan(a + 1, b);
        } else {
            // Whole blocks inside (a, b), the points before and after them scanned directly.
            const std::size_t fb = (a + 1 + kBlock - 1) / kBlock, lb = std::min(b / kBlock, balls.size());
            f.scan(a + 1, fb * kBlock);
            f.scan(lb * kBlock, b);
            bound.assign(lb - fb, 0.0);
            std::size_t best = 0;
            for (std::size_t k = fb; k < lb; ++k) {
                // Rounding margin: the bound only decides what is skipped, never the result.
                const double d = std::sqrt(f.distance2(balls[k].center)) + balls[k].radius;
                bound[k - fb] = d * (1.0 + 1e-12) + 1e-9;
                if (bound[k - fb] > bound[best])
                    best = k - fb;
            }
            f.scan((fb + best) * kBlock, (fb + best + 1) * kBlock);
            for (std::size_t k = fb; k < lb; ++k)
                if (k - fb != best && bound[k - fb] * bound[k - fb] >= f.max2())
                    f.scan(k * kBlock, (k + 1) * kBlock);
        }
        if (std::sqrt(f.max2()) > tolerance) {
            const std::size_t worst = f.worst();
            keep[worst] = 1;
            stack.push_back({a, worst});
            stack.push_back({worst, b});
        }
    }
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < n; ++i)
        if (keep[i])
            out.push_back(i);
    return out;
}

} // namespace sp::geometry
