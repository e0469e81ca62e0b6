#include "core/geometry/douglas_peucker.h"

#include <algorithm>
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
        double dmax = 0.0;
        std::size_t worst = a;
        for (std::size_t k = a + 1; k < b; ++k) {
            const double d = geometry::distanceToSegment(points[k], points[a], points[b]);
            if (d > dmax) {
                dmax = d;
                worst = k;
            }
        }
        if (dmax > tolerance) {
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
