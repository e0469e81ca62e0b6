#include "tests/core/fitting/fitting_test.h"

TEST(DiscreteCurvature, CirclesOfKnownRadius)
{
    for (double r : {0.5, 2.0, 10.0, 100.0}) {
        for (int n : {36, 360, 3000}) {
            const auto p = circle(r, n, 0.5);
            const auto s = cumulativeLength(p);
            const auto k = discreteCurvature(p, s, 0.1);
            for (std::size_t i = 1; i + 1 < p.size(); ++i)
                ASSERT_NEAR(k[i], 1.0 / r, 1e-9 / r) << "r=" << r << " n=" << n << " i=" << i;
        }
    }
}

TEST(DiscreteCurvature, CornerIsFarAboveKappaMax)
{
    std::vector<Vec3> p;
    for (int i = 0; i <= 10; ++i)
        p.emplace_back(i * 0.5, 0, 0);
    for (int i = 1; i <= 10; ++i)
        p.emplace_back(5, i * 0.5, 0);
    const auto k = discreteCurvature(p, cumulativeLength(p), 0.1);
    EXPECT_GT(k[10], kappaMax(kMachine));
    EXPECT_NEAR(k[5], 0.0, 1e-12);
}

TEST(DiscreteCurvature, WindowSuppressesRoundingNoise)
{
    // A straight line in micrometre steps, rounded to 0.0001 inch (2.54 µm), as V-carve output.
    std::vector<Vec3> p;
    for (int i = 0; i < 2000; ++i) {
        const double x = i * 0.0013, y = 0.37 * x;
        p.emplace_back(std::round(x / 0.00254) * 0.00254, std::round(y / 0.00254) * 0.00254, 0);
    }
    std::vector<Vec3> q{p.front()};
    for (const auto& v : p)
        if ((v - q.back()).norm() > 1e-9)
            q.push_back(v);
    const auto s = cumulativeLength(q);
    const auto raw = discreteCurvature(q, s, 0.0);
    const auto windowed = discreteCurvature(q, s, 0.1);
    const double rawMax = *std::max_element(raw.begin(), raw.end());
    const double winMax = *std::max_element(windowed.begin(), windowed.end());
    EXPECT_GT(rawMax, kappaMax(kMachine)) << "the noise this window exists for";
    EXPECT_LT(winMax, kappaMax(kMachine));
}

TEST(CurvatureExtrema, FindsProminentPeaksOnly)
{
    std::vector<double> k(101, 1.0);
    k[30] = 5.0;
    k[29] = k[31] = 3.0;
    k[70] = 1.2; // not prominent
    const auto peaks = curvatureExtrema(k, 0, 100, 0.1);
    ASSERT_EQ(peaks.size(), 1u);
    EXPECT_EQ(peaks[0], 30u);
}
