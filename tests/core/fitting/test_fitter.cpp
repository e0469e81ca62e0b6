#include "core/fitting/bspline_interpolation.h"
#include "core/fitting/curvature.h"
#include "core/fitting/deviation.h"
#include "core/geometry/douglas_peucker.h"
#include "core/fitting/feature_points.h"
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"

#include "tests/core/fit_checker.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sp::fitting;
using sp::geometry::QuadraticBezier;
using sp::geometry::Vec3;
using sp::geometry::douglasPeucker;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Vec3> circle(double r, int n, double turns = 1.0)
{
    std::vector<Vec3> p;
    for (int i = 0; i <= n; ++i) {
        const double a = turns * 2 * kPi * i / n;
        p.emplace_back(r * std::cos(a), r * std::sin(a), 0);
    }
    return p;
}

std::vector<Vec3> helix(double r, double pitch, int n, double turns)
{
    std::vector<Vec3> p;
    for (int i = 0; i <= n; ++i) {
        const double a = turns * 2 * kPi * i / n;
        p.emplace_back(r * std::cos(a), r * std::sin(a), pitch * a / (2 * kPi));
    }
    return p;
}

std::vector<Vec3> sine(double amplitude, double wavelength, double length, double step)
{
    std::vector<Vec3> p;
    for (double x = 0; x <= length + 1e-9; x += step)
        p.emplace_back(x, amplitude * std::sin(2 * kPi * x / wavelength), 0.3 * std::cos(x / 7));
    return p;
}

// A smooth random walk with rounded coordinates, like CAM output written with 3 decimals.
std::vector<Vec3> randomPath(std::mt19937& rng, int n)
{
    std::normal_distribution<double> turn(0.0, 0.08);
    std::uniform_real_distribution<double> step(0.1, 0.6);
    std::vector<Vec3> p{Vec3::Zero()};
    double heading = 0, climb = 0;
    for (int i = 0; i < n; ++i) {
        heading += turn(rng);
        climb = 0.9 * climb + 0.5 * turn(rng);
        const double h = step(rng);
        Vec3 q = p.back() + h * Vec3(std::cos(heading), std::sin(heading), climb);
        for (int a = 0; a < 3; ++a)
            q[a] = std::round(q[a] * 1000.0) / 1000.0;
        if ((q - p.back()).norm() > 1e-9)
            p.push_back(q);
    }
    return p;
}

FitOptions options(double tol = 0.01)
{
    FitOptions o;
    o.tolerance = tol;
    return o;
}

void expectTwoSided(const std::vector<Vec3>& pts, const FitOptions& o, const char* what)
{
    FittedPath path;
    const auto elems = fitPolyline(pts, o, path);
    ASSERT_TRUE(sp::testing::chains(pts, elems)) << what;
    const double independent =
        sp::testing::twoSidedDistance(pts, sp::testing::curveOf(pts, elems, path));
    EXPECT_LE(independent, o.tolerance * (1 + 1e-6)) << what;
    EXPECT_LE(path.stats.maxDeviation, o.tolerance) << what;
    for (const auto& s : path.splines)
        EXPECT_TRUE(s.valid()) << what;
}

} // namespace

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
    const FitOptions o = options();
    EXPECT_GT(k[10], o.kappaMax());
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
    EXPECT_GT(rawMax, options().kappaMax()) << "the noise this window exists for";
    EXPECT_LT(winMax, options().kappaMax());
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

TEST(SpanCheck, CertifiesAndRejects)
{
    const std::vector<Vec3> poly{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    const QuadraticBezier inside{{0, 0, 0}, {1, 0.015, 0}, {2, 0, 0}}; // peak 0.0075
    const QuadraticBezier outside{{0, 0, 0}, {1, 0.03, 0}, {2, 0, 0}}; // peak 0.015
    EXPECT_TRUE(checkSpanAgainstPolyline(inside, poly, 0, 2, 0.01).ok);
    const SpanCheck bad = checkSpanAgainstPolyline(outside, poly, 0, 2, 0.01);
    EXPECT_FALSE(bad.ok);
    EXPECT_GT(bad.measured, 0.01);
}

namespace sp::fitting {
// Shown in test names instead of the enum's bytes.
void PrintTo(FitMethod m, std::ostream* os) { *os << (m == FitMethod::Paper ? "paper" : "approximate"); }
} // namespace sp::fitting

class FittingMethods : public ::testing::TestWithParam<FitMethod> {
protected:
    FitOptions opts(double tol) const
    {
        FitOptions o = options(tol);
        o.method = GetParam();
        return o;
    }
};

TEST_P(FittingMethods, TwoSidedGuaranteeOnAnalyticPaths)
{
    for (double tol : {0.001, 0.01, 0.1}) {
        expectTwoSided(circle(10, 720), opts(tol), "circle r10");
        expectTwoSided(circle(1, 100), opts(tol), "circle r1");
        expectTwoSided(helix(5, 2, 900, 3), opts(tol), "helix");
        expectTwoSided(sine(2, 15, 60, 0.2), opts(tol), "sine");
    }
}

TEST_P(FittingMethods, TwoSidedGuaranteeOnRandomPaths)
{
    std::mt19937 rng(2024);
    for (int round = 0; round < 30; ++round) {
        const auto p = randomPath(rng, 400);
        expectTwoSided(p, opts(0.01), ("random round " + std::to_string(round)).c_str());
    }
}

TEST_P(FittingMethods, TwoSidedGuaranteeOnKinkyPaths)
{
    // Zig-zags, reversals, tiny and long segments mixed: what real programs do at corners.
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> U(-1, 1);
    std::uniform_int_distribution<int> kind(0, 9);
    for (int round = 0; round < 30; ++round) {
        std::vector<Vec3> p{Vec3::Zero()};
        for (int i = 0; i < 300; ++i) {
            Vec3 step(0.3, 0.05 * U(rng), 0.02 * U(rng));
            switch (kind(rng)) {
            case 0: step = -p.back() + p[p.size() > 1 ? p.size() - 2 : 0]; break; // reversal
            case 1: step *= 40.0; break;                                          // long segment
            case 2: step *= 0.001; break;                                         // micro segment
            case 3: step = Vec3(U(rng), U(rng), U(rng)); break;                   // sharp turn
            default: break;
            }
            const Vec3 q = p.back() + step;
            if ((q - p.back()).norm() > 1e-9)
                p.push_back(q);
        }
        expectTwoSided(p, opts(0.01), ("kinky round " + std::to_string(round)).c_str());
    }
}

INSTANTIATE_TEST_SUITE_P(Both, FittingMethods,
                         ::testing::Values(FitMethod::Approximate, FitMethod::Paper),
                         [](const auto& info) {
                             return info.param == FitMethod::Paper ? std::string("Paper")
                                                                   : std::string("Approximate");
                         });

TEST(Fitting, CompressesSmoothPaths)
{
    FittedPath path;
    const auto p = circle(20, 2000);
    fitPolyline(p, options(0.01), path);
    EXPECT_LT(path.stats.pieces * 10, p.size()) << "a finely sampled circle needs few spans";
}

TEST(Fitting, DegenerateInputs)
{
    FitOptions o = options();
    {
        FittedPath path; // a single segment
        const std::vector<Vec3> p{{0, 0, 0}, {1, 1, 0}};
        const auto e = fitPolyline(p, o, path);
        ASSERT_EQ(e.size(), 1u);
        EXPECT_FALSE(e[0].spline);
    }
    {
        FittedPath path; // a collinear run becomes one line
        std::vector<Vec3> p;
        for (int i = 0; i < 50; ++i)
            p.emplace_back(i * 0.1, i * 0.05, -i * 0.01);
        const auto e = fitPolyline(p, o, path);
        ASSERT_EQ(e.size(), 1u);
        EXPECT_FALSE(e[0].spline);
        EXPECT_EQ(e[0].last, p.size() - 1);
    }
    {
        FittedPath path; // a 180° reversal is a breaking point
        std::vector<Vec3> p;
        for (int i = 0; i <= 10; ++i)
            p.emplace_back(i * 0.3, 0.01 * std::sin(i), 0);
        for (int i = 9; i >= 0; --i)
            p.emplace_back(i * 0.3, 0.02, 0);
        expectTwoSided(p, o, "reversal");
        fitPolyline(p, o, path);
        EXPECT_GE(path.stats.curvatureBreaks, 1u);
    }
    {
        FittedPath path; // nothing to fit
        EXPECT_TRUE(fitPolyline({}, o, path).empty());
        EXPECT_TRUE(fitPolyline({Vec3::Zero()}, o, path).empty());
    }
}

TEST(Fitting, ProgramWithRepeatedPointsAndNoMotion)
{
    auto none = sp::gcode::readProgram("%\n(no motion)\nM30\n%\n", {});
    ASSERT_TRUE(none.ok());
    auto fitNone = fitProgram(*none, options());
    ASSERT_TRUE(fitNone.ok());
    EXPECT_TRUE(fitNone->segments.empty());

    std::string text = "G0 X0 Y0\nG1 X0 Y0 F600\n";
    for (int i = 1; i <= 200; ++i) {
        const double a = i * 0.01;
        char buf[80];
        std::snprintf(buf, sizeof buf, "X%.4f Y%.4f\n", 10 * std::sin(a), 10 - 10 * std::cos(a));
        text += buf;
        if (i % 7 == 0)
            text += buf; // repeated point: a zero-length G1
    }
    auto prog = sp::gcode::readProgram(text, {});
    ASSERT_TRUE(prog.ok());
    auto fit = fitProgram(*prog, options());
    ASSERT_TRUE(fit.ok());
    for (const auto& seg : fit->segments)
        EXPECT_TRUE(seg.start.allFinite() && seg.end.allFinite());
    // Chained and covering every motion in order.
    for (std::size_t i = 1; i < fit->segments.size(); ++i) {
        EXPECT_LT((fit->segments[i].start - fit->segments[i - 1].end).norm(), 1e-12);
        EXPECT_GT(fit->segments[i].firstMotion, fit->segments[i - 1].lastMotion - 1);
    }
    EXPECT_EQ(fit->segments.back().lastMotion, prog->motions.size() - 1);
    EXPECT_EQ(fit->stats.points, 201u) << "repeated points are not fitting points";
}

TEST(Fitting, RunsEndAtOtherBlocksAndFeedChanges)
{
    const char* text = "G1 X0 Y0 F600\nX1 Y0.1\nX2 Y0.3\nX3 Y0.6\n(comment)\nX4 Y1\nX5 Y1.5\n"
                       "X6 Y2.1 F300\nX7 Y2.8\nM8\nX8 Y3.6\n";
    auto prog = sp::gcode::readProgram(text, {});
    ASSERT_TRUE(prog.ok());
    auto fit = fitProgram(*prog, options());
    ASSERT_TRUE(fit.ok());
    // Runs: lines 1-4, 6-7, 8-9, 11 — the comment, the feed change and M8 end runs.
    EXPECT_EQ(fit->stats.runs, 4u);
    for (const auto& seg : fit->segments) {
        const bool crossesComment = seg.firstLine < 5 && seg.lastLine > 5;
        const bool crossesM8 = seg.firstLine < 10 && seg.lastLine > 10;
        EXPECT_FALSE(crossesComment || crossesM8) << seg.firstLine << "-" << seg.lastLine;
    }
}

TEST(Fitting, InvalidOptionsAreRejected)
{
    auto prog = sp::gcode::readProgram("G1 X1 F100\n", {});
    ASSERT_TRUE(prog.ok());
    FitOptions o = options();
    o.tolerance = -1;
    auto r = fitProgram(*prog, o);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, sp::util::ErrorCode::InvalidOptions);
    EXPECT_NE(r.error().message.find("tolerance"), std::string::npos);
}

TEST(DouglasPeucker, KeepsEndsAndCorners)
{
    const std::vector<Vec3> p{{0, 0, 0}, {1, 0.001, 0}, {2, 0, 0}, {2, 1, 0}, {2, 2, 0}};
    const auto keep = douglasPeucker(p, 0.01);
    EXPECT_EQ(keep, (std::vector<std::size_t>{0, 2, 4}));
}
