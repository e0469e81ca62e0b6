#include "tests/core/fitting/fitting_test.h"

TEST(BSplineInterpolation, BandedSolveEqualsDenseSolve)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-10, 10), H(0.05, 3.0);
    for (int m : {2, 3, 4, 7, 40}) {
        std::vector<Vec3> pts;
        std::vector<double> t{0.0};
        for (int i = 0; i <= m; ++i) {
            pts.emplace_back(U(rng), U(rng), U(rng));
            if (i > 0)
                t.push_back(t.back() + H(rng));
        }
        const auto spline = interpolateQuadratic(pts, t);
        ASSERT_TRUE(spline.valid());
        ASSERT_EQ(spline.controlPoints.size(), pts.size());
        // Dense system from the same basis rows.
        const int n = m + 1;
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
        Eigen::MatrixXd b(n, 3);
        A(0, 0) = 1;
        A(m, m) = 1;
        for (int k = 1; k < m; ++k) {
            double w[3];
            interpolationRow(spline.knots, static_cast<std::size_t>(k), t[static_cast<std::size_t>(k)], w);
            A(k, k - 1) = w[0];
            A(k, k) = w[1];
            A(k, k + 1) = w[2];
        }
        for (int k = 0; k <= m; ++k)
            b.row(k) = pts[static_cast<std::size_t>(k)].transpose();
        const Eigen::MatrixXd x = A.fullPivLu().solve(b);
        for (int k = 0; k <= m; ++k)
            EXPECT_LT((x.row(k).transpose() - spline.controlPoints[static_cast<std::size_t>(k)]).norm(), 1e-8)
                << "m=" << m << " k=" << k;
        for (int k = 0; k <= m; ++k)
            EXPECT_LT((spline.point(t[static_cast<std::size_t>(k)]) - pts[static_cast<std::size_t>(k)]).norm(), 1e-9)
                << "interpolates point " << k << " of " << m;
    }
}
