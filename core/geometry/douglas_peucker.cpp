#include "core/geometry/douglas_peucker.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sp::geometry {

std::vector<std::size_t> douglasPeucker(const std::vector<Vec3>& points, double tolerance)
{
    const std::size_t n = points.size();
    if (n <= 2) {
        std::vector<std::size_t> all(n);
        for (std::size_t i = 0; i < n; ++i)
            all[i] = i;
        return all;
    }
    std::vector<char> keep(n, 0);
    keep[0] = keep[n - 1] = 1;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        // The farthest point from the chord a–b, by squared distance (the same order as the
        // distance, without a square root per point); on a long polyline this loop is the time.
        const Vec3 pa = points[a], ab = points[b] - pa;
        const double len2 = ab.squaredNorm();
        const double inv = len2 > 0.0 ? 1.0 / len2 : 0.0;
        double dmax2 = 0.0;
        std::size_t worst = a;
        for (std::size_t k = a + 1; k < b; ++k) {
            const Vec3 ap = points[k] - pa;
            const double t = std::clamp(ap.dot(ab) * inv, 0.0, 1.0);
            const double d2 = (ap - t * ab).squaredNorm();
            if (d2 > dmax2) {
                dmax2 = d2;
                worst = k;
            }
        }
        if (std::sqrt(dmax2) > tolerance) {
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
