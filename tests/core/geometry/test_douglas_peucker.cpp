#include "core/fitting/bspline_interpolation.h"
#include "core/fitting/curvature.h"
#include "core/fitting/deviation.h"
#include "core/geometry/douglas_peucker.h"
#include "core/fitting/feature_points.h"
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"

#include "tests/core/fit_checker.h"
#include "tests/core/fitting/sample_paths.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sp::fitting;
using sp::geometry::QuadraticBezier;
using sp::geometry::Vec3;
using sp::geometry::douglasPeucker;
using namespace sp::testing;

TEST(DouglasPeucker, KeepsEndsAndCorners)
{
    const std::vector<Vec3> p{{0, 0, 0}, {1, 0.001, 0}, {2, 0, 0}, {2, 1, 0}, {2, 2, 0}};
    const auto keep = douglasPeucker(p, 0.01);
    EXPECT_EQ(keep, (std::vector<std::size_t>{0, 2, 4}));
}

namespace {
// Douglas–Peucker as the plain recursion writes it: every point of every interval scanned.
std::vector<std::size_t> plainDouglasPeucker(const std::vector<Vec3>& p, double tol)
{
    std::vector<char> keep(p.size(), 0);
    keep.front() = keep.back() = 1;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{0, p.size() - 1}};
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        const Vec3 ab = p[b] - p[a];
        const double len2 = ab.squaredNorm(), inv = len2 > 0.0 ? 1.0 / len2 : 0.0;
        double dmax2 = 0.0;
        std::size_t worst = a;
        for (std::size_t k = a + 1; k < b; ++k) {
            const Vec3 ap = p[k] - p[a];
            const double t = std::clamp(ap.dot(ab) * inv, 0.0, 1.0);
            const double d2 = (ap - t * ab).squaredNorm();
            if (d2 > dmax2) {
                dmax2 = d2;
                worst = k;
            }
        }
        if (std::sqrt(dmax2) > tol) {
            keep[worst] = 1;
            stack.push_back({a, worst});
            stack.push_back({worst, b});
        }
    }
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (keep[i])
            out.push_back(i);
    return out;
}
} // namespace

TEST(DouglasPeucker, SkippingFarBlocksKeepsWhatThePlainScanKeeps)
{
    // Long polylines take the pruned search: a zig-zag raster (the case it is for), a random
    // walk, and a circle rounded to 0.01 mm, whose distances tie at the tolerance.
    std::vector<std::vector<Vec3>> cases(3);
    for (int row = 0; row < 40; ++row)
        for (int i = 0; i <= 150; ++i) {
            const double x = row % 2 ? 150 - i : i;
            cases[0].emplace_back(0.5 * x, 0.5 * row, 3.0 * std::sin(0.05 * x) * std::cos(0.09 * row));
        }
    std::mt19937 rng(7);
    std::normal_distribution<double> step(0.0, 0.05);
    Vec3 w(0, 0, 0);
    for (int i = 0; i < 6000; ++i) {
        w += Vec3(0.05 + step(rng), step(rng), 0.2 * step(rng));
        cases[1].push_back(w);
    }
    for (int i = 0; i < 3000; ++i) {
        const double th = 2.0 * 3.14159265358979 * i / 3000.0;
        cases[2].emplace_back(std::round(4000.0 * std::cos(th)) / 100.0, std::round(4000.0 * std::sin(th)) / 100.0, 0.0);
    }
    for (std::size_t c = 0; c < cases.size(); ++c)
        for (double tol : {0.001, 0.01, 0.1}) {
            const auto fast = douglasPeucker(cases[c], tol);
            EXPECT_EQ(fast, plainDouglasPeucker(cases[c], tol)) << "case " << c << " tolerance " << tol;
            EXPECT_GT(fast.size(), 2u) << "case " << c;
        }
}
