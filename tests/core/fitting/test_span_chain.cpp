#include "core/fitting/span_chain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using sp::geometry::QuadraticBezier;
using sp::geometry::Vec3;
using namespace sp;

TEST(TangentChain, LongChainsKeepTheirSpansAndSaneKnots)
{
    // Spans whose legs alternate in length by a factor of 50: simple knots alone would drift
    // by 50 per join.
    std::vector<QuadraticBezier> spans;
    Vec3 start = Vec3::Zero(), dir(1, 0, 0);
    for (int i = 0; i < 200; ++i) {
        const double l0 = i % 2 ? 0.02 : 1.0, l1 = i % 2 ? 1.0 : 0.02;
        const Vec3 m = start + l0 * dir;
        const Vec3 ndir = Eigen::AngleAxisd(0.3 * (i % 3 - 1), Vec3::UnitZ()) * dir;
        const Vec3 end = m + l1 * ndir;
        spans.push_back({start, m, end});
        start = end;
        dir = ndir;
    }
    const auto sp = fitting::splineFromTangentChain(spans);
    ASSERT_TRUE(sp.valid());
    const auto back = sp.toBezier();
    ASSERT_EQ(back.size(), spans.size());
    for (std::size_t i = 0; i < spans.size(); ++i) {
        EXPECT_LE((back[i].p0 - spans[i].p0).norm(), 1e-9);
        EXPECT_LE((back[i].p1 - spans[i].p1).norm(), 1e-9);
        EXPECT_LE((back[i].p2 - spans[i].p2).norm(), 1e-9);
    }
    // Every knot interval within a factor of 4·4 of its span's length scale.
    for (std::size_t i = 0; i < spans.size(); ++i) {
        const double h = sp.spanEnd(i) - sp.spanStart(i);
        const double len = (spans[i].p1 - spans[i].p0).norm() + (spans[i].p2 - spans[i].p1).norm();
        EXPECT_GT(h, len / 16) << i;
        EXPECT_LT(h, len * 16) << i;
    }
}

TEST(TangentChain, TheBuilderMakesTheSameSplineAsTheWholeChain)
{
    std::vector<QuadraticBezier> spans;
    Vec3 start = Vec3::Zero(), dir(1, 0, 0);
    for (int i = 0; i < 30; ++i) {
        const Vec3 m = start + (0.5 + 0.1 * (i % 4)) * dir;
        const Vec3 ndir = Eigen::AngleAxisd(0.2, Vec3::UnitZ()) * dir;
        const Vec3 end = m + (0.3 + 0.2 * (i % 3)) * ndir;
        spans.push_back({start, m, end});
        EXPECT_TRUE(i == 0 || fitting::joinsTangentially(spans[spans.size() - 2], spans.back())) << i;
        start = end;
        dir = ndir;
    }
    const auto whole = fitting::splineFromTangentChain(spans);
    fitting::TangentChainBuilder builder(spans.front());
    for (std::size_t i = 1; i < spans.size(); ++i)
        builder.add(spans[i]);
    EXPECT_EQ(builder.spans(), spans.size());
    const auto built = builder.finish();
    ASSERT_EQ(built.knots.size(), whole.knots.size());
    ASSERT_EQ(built.controlPoints.size(), whole.controlPoints.size());
    for (std::size_t i = 0; i < whole.knots.size(); ++i)
        EXPECT_NEAR(built.knots[i], whole.knots[i], 1e-9) << i;
    for (std::size_t i = 0; i < whole.controlPoints.size(); ++i)
        EXPECT_LE((built.controlPoints[i] - whole.controlPoints[i]).norm(), 1e-9) << i;
    // A corner is not a tangent join.
    const QuadraticBezier a{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, b{{2, 0, 0}, {2, 1, 0}, {2, 2, 0}};
    EXPECT_FALSE(fitting::joinsTangentially(a, b));
}

TEST(SpanChain, ChainsFromFirstToLastPointWithinTheToleranceBothWays)
{
    // A wavy polyline: the chain covers points a..b in order, span after span, each span
    // within the tolerance of the points it covers and they within it of the span.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> noise(-0.002, 0.002);
    std::vector<Vec3> p;
    std::vector<double> s;
    for (int i = 0; i <= 400; ++i) {
        const double x = 0.1 * i;
        p.emplace_back(x, 3.0 * std::sin(0.4 * x) + noise(rng), 0.5 * std::cos(0.3 * x));
        s.push_back(i == 0 ? 0.0 : s.back() + (p[static_cast<std::size_t>(i)] - p[static_cast<std::size_t>(i - 1)]).norm());
    }
    const double tol = 0.01;
    const std::size_t a = 20, b = 380;
    const fitting::ChainResult r = fitting::fitSpanChain(p, s, a, b, tol);
    ASSERT_FALSE(r.spans.empty());
    EXPECT_LT(r.spans.size(), (b - a) / 4) << "the chain is much shorter than the polyline";
    EXPECT_EQ(r.spans.front().first, a);
    EXPECT_EQ(r.spans.back().last, b);
    EXPECT_LE(r.maxDeviation, tol);
    for (std::size_t k = 0; k < r.spans.size(); ++k) {
        const fitting::ChainSpan& cs = r.spans[k];
        EXPECT_LE((cs.bezier.p0 - p[cs.first]).norm(), 1e-9) << k;
        EXPECT_LE((cs.bezier.p2 - p[cs.last]).norm(), 1e-9) << k;
        if (k > 0) {
            EXPECT_EQ(cs.first, r.spans[k - 1].last) << k;
        }
        // The points it covers lie within the tolerance of the span: the nearest of 1000
        // samples, refined by a ternary search on the samples beside it.
        for (std::size_t i = cs.first; i <= cs.last; ++i) {
            auto d = [&](double u) { return (cs.bezier.point(u) - p[i]).norm(); };
            int best = 0;
            for (int j = 1; j <= 1000; ++j)
                if (d(j / 1000.0) < d(best / 1000.0))
                    best = j;
            double lo = std::max(0, best - 1) / 1000.0, hi = std::min(1000, best + 1) / 1000.0;
            for (int it = 0; it < 60; ++it) {
                const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
                if (d(m1) < d(m2))
                    hi = m2;
                else
                    lo = m1;
            }
            EXPECT_LE(d(0.5 * (lo + hi)), tol * (1.0 + 1e-9)) << "span " << k << " point " << i;
        }
    }
}

// A caller that only wants a chain of at most N spans (the fitter, weighing splines against
// arcs) gets it whole where it is that short, and a stop, not a longer chain, where it is not.
TEST(SpanChain, StopsOnceItNeedsMoreSpansThanAllowed)
{
    std::vector<Vec3> p;
    std::vector<double> s;
    for (int i = 0; i <= 400; ++i) {
        const double x = 0.1 * i;
        p.emplace_back(x, 3.0 * std::sin(0.4 * x), 0.0);
        s.push_back(i == 0 ? 0.0 : s.back() + (p[static_cast<std::size_t>(i)] - p[static_cast<std::size_t>(i - 1)]).norm());
    }
    const fitting::ChainResult whole = fitting::fitSpanChain(p, s, 0, 400, 0.01);
    ASSERT_GT(whole.spans.size(), 3u);
    EXPECT_FALSE(whole.stopped);
    const fitting::ChainResult exact = fitting::fitSpanChain(p, s, 0, 400, 0.01, whole.spans.size());
    EXPECT_FALSE(exact.stopped);
    ASSERT_EQ(exact.spans.size(), whole.spans.size());
    for (std::size_t k = 0; k < whole.spans.size(); ++k)
        EXPECT_EQ(exact.spans[k].last, whole.spans[k].last);
    const fitting::ChainResult shorter = fitting::fitSpanChain(p, s, 0, 400, 0.01, whole.spans.size() - 1);
    EXPECT_TRUE(shorter.stopped);
    EXPECT_EQ(shorter.spans.size(), whole.spans.size());
    const fitting::ChainResult half = fitting::fitSpanChain(p, s, 0, 400, 0.01, whole.spans.size() / 2);
    EXPECT_TRUE(half.stopped);
    EXPECT_EQ(half.spans.size(), whole.spans.size() / 2 + 1);
    EXPECT_LT(half.spans.back().last, 400u);
}
