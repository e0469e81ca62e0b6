#include "core/fitting/feature_points.h"

#include "core/geometry/quadratic_bezier.h"

namespace sp::fitting {

void selectFeaturePoints(const std::vector<geometry::Vec3>& p, const std::vector<double>& s,
                         std::vector<std::size_t>& features, double tolerance)
{
    if (features.size() < 3)
        return;
    // `done` holds the accepted prefix (its last two entries are Q1, Q2); `todo` the rest,
    // reversed, so that Q3 = todo.back(). Every insertion is O(1).
    std::vector<std::size_t> done(features.begin(), features.begin() + 2);
    std::vector<std::size_t> todo(features.rbegin(), features.rend() - 2);
    while (!todo.empty()) {
        const std::size_t q1 = done[done.size() - 2], q2 = done.back(), q3 = todo.back();
        const double u = (s[q2] - s[q1]) / (s[q3] - s[q1]);
        const auto bz = geometry::QuadraticBezier::through(p[q1], p[q2], p[q3], u);
        double dmax = 0.0;
        std::size_t worst = q2;
        for (std::size_t k = q1 + 1; k < q3; ++k) {
            if (k == q2)
                continue;
            const double d = bz.distanceTo(p[k]);
            if (d > dmax) {
                dmax = d;
                worst = k;
            }
        }
        if (dmax > tolerance) {
            if (worst < q2) {
                done.back() = worst;
                todo.push_back(q2);
                // The triplet before this one ended at q2 and now ends at Pk: check it again
                // (the paper's one-pass sweep leaves it unchecked).
                if (done.size() >= 3) {
                    todo.push_back(done.back());
                    done.pop_back();
                }
            } else {
                todo.push_back(worst);
            }
            continue;
        }
        done.push_back(q3);
        todo.pop_back();
    }
    features.swap(done);
}

} // namespace sp::fitting
