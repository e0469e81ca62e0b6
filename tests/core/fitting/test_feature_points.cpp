#include "tests/core/fitting/fitting_test.h"

TEST(FeaturePoints, EveryTripletFitsItsPoints)
{
    std::mt19937 rng(99);
    for (int round = 0; round < 20; ++round) {
        const auto p = randomPath(rng, 300);
        const auto s = cumulativeLength(p);
        std::vector<std::size_t> f{0, p.size() / 2, p.size() - 1};
        const double tol = 0.01;
        selectFeaturePoints(p, s, f, tol);
        ASSERT_TRUE(std::is_sorted(f.begin(), f.end()));
        ASSERT_EQ(f.front(), 0u);
        ASSERT_EQ(f.back(), p.size() - 1);
        EXPECT_NE(std::find(f.begin(), f.end(), p.size() / 2), f.end()) << "input kept";
        for (std::size_t j = 0; j + 2 < f.size(); ++j) {
            const double u = (s[f[j + 1]] - s[f[j]]) / (s[f[j + 2]] - s[f[j]]);
            const auto bz = QuadraticBezier::through(p[f[j]], p[f[j + 1]], p[f[j + 2]], u);
            for (std::size_t k = f[j] + 1; k < f[j + 2]; ++k)
                ASSERT_LE(bz.distanceTo(p[k]), tol) << "round " << round << " triplet " << j;
        }
        EXPECT_LT(f.size(), p.size()) << "Algorithm 1 compresses a smooth path";
    }
}
