#include "tests/core/fitting/fitting_test.h"

namespace {

void expectTwoSided(const std::vector<Vec3>& pts, const FitOptions& o, const char* what,
                    const sp::machine::MachineProfile& m = kMachine)
{
    FittedPath path;
    const auto elems = fitPolyline(pts, m, o, path);
    ASSERT_TRUE(sp::testing::chains(pts, elems)) << what;
    const double independent =
        sp::testing::twoSidedDistance(pts, sp::testing::curveOf(pts, elems, path));
    EXPECT_LE(independent, o.tolerance * (1 + 1e-6)) << what;
    EXPECT_LE(path.stats.maxDeviation, o.tolerance) << what;
    for (const auto& s : path.splines)
        EXPECT_TRUE(s.valid()) << what;
}

} // namespace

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
    fitPolyline(p, kMachine, options(0.01), path);
    EXPECT_LT(path.stats.pieces * 10, p.size()) << "a finely sampled circle needs few spans";
}

// §3.1 breaks where κ > κmax. A circle of radius 2 mm sampled every 0.3 mm, fitted for F10000
// at A = 2000, 2000, 1000 (κmax = 4·3000/166.7² = 0.43/mm < 1/2 mm): every vertex is above κmax,
// but each turns by 8.6°, which a smooth curve absorbs within the tolerance. Breaking there made
// a line and a corner blend per vertex, more elements than the program had segments.
TEST(Fitting, ATightSmoothCurveIsOneChainNotACornerPerVertex)
{
    FitOptions o = options(0.01);
    sp::machine::MachineProfile m;
    m.acceleration = Vec3(2000, 2000, 1000);
    m.maxFeed = 10000.0 / 60.0;
    const double r = 2.0;
    const int n = static_cast<int>(std::ceil(2.0 * M_PI * r / 0.3));
    std::vector<Vec3> p;
    for (int i = 0; i <= n / 2; ++i) // half a turn, open
        p.emplace_back(r * std::cos(i * 2.0 * M_PI / n), r * std::sin(i * 2.0 * M_PI / n), 0);
    ASSERT_GT(1.0 / r, kappaMax(m));
    FittedPath path;
    fitPolyline(p, m, o, path);
    EXPECT_EQ(path.stats.curvatureBreaks, 0u);
    EXPECT_LT(path.stats.pieces, (p.size() - 1) / 2) << "fewer spans than half the segments";
    expectTwoSided(p, o, "tight circle", m);

    // A corner stays a corner at the same sampling: a 90° turn between two 0.3 mm-sampled legs.
    std::vector<Vec3> l;
    for (int i = 0; i <= 10; ++i)
        l.emplace_back(i * 0.3, 0, 0);
    for (int i = 1; i <= 10; ++i)
        l.emplace_back(3.0, i * 0.3, 0);
    FittedPath corner;
    fitPolyline(l, m, o, corner);
    EXPECT_EQ(corner.stats.curvatureBreaks, 1u);
    expectTwoSided(l, o, "right angle", m);
}

TEST(Fitting, DegenerateInputs)
{
    FitOptions o = options();
    {
        FittedPath path; // a single segment
        const std::vector<Vec3> p{{0, 0, 0}, {1, 1, 0}};
        const auto e = fitPolyline(p, kMachine, o, path);
        ASSERT_EQ(e.size(), 1u);
        EXPECT_FALSE(e[0].spline);
    }
    {
        FittedPath path; // a collinear run becomes one line
        std::vector<Vec3> p;
        for (int i = 0; i < 50; ++i)
            p.emplace_back(i * 0.1, i * 0.05, -i * 0.01);
        const auto e = fitPolyline(p, kMachine, o, path);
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
        fitPolyline(p, kMachine, o, path);
        EXPECT_GE(path.stats.curvatureBreaks, 1u);
    }
    {
        FittedPath path; // nothing to fit
        EXPECT_TRUE(fitPolyline({}, kMachine, o, path).empty());
        EXPECT_TRUE(fitPolyline({Vec3::Zero()}, kMachine, o, path).empty());
    }
}

TEST(Fitting, ProgramWithRepeatedPointsAndNoMotion)
{
    auto none = sp::gcode::readProgram("%\n(no motion)\nM30\n%\n", {});
    ASSERT_TRUE(none.ok());
    auto fitNone = fitProgram(*none, kMachine, options());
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
    auto fit = fitProgram(*prog, kMachine, options());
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
    auto fit = fitProgram(*prog, kMachine, options());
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
    auto r = fitProgram(*prog, kMachine, o);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, sp::util::ErrorCode::InvalidOptions);
    EXPECT_NE(r.error().message.find("tolerance"), std::string::npos);
}
