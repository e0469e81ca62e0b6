// NURBS curves of any order, their conversion to quadratic B-splines, and reading them from
// G06.2 and G5.2/G5.3 programs (and writing them again).
#include "core/export/gcode_writer.h"
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"
#include "core/geometry/nurbs.h"
#include "core/pipeline/verify.h"
#include "core/util/tolerances.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

using namespace sp;
using geometry::NurbsCurve;
using geometry::Vec3;

namespace {

constexpr double kTol = util::kSplineReadApproxMm;

// The largest distance between the curve at u and the approximation at its own parameter for
// u (the knots are u shifted and scaled), over `samples` random parameters — other points than
// the conversion checked.
double parametricError(const NurbsCurve& c, const geometry::QuadraticBSpline& q, int samples)
{
    const double u0 = c.knots.front(), u1 = c.knots.back();
    const double scale = (q.knots.back() - q.knots.front()) / (u1 - u0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(u0, u1);
    double worst = 0.0;
    for (int i = 0; i < samples; ++i) {
        const double u = i == 0 ? u0 : i == 1 ? u1 : U(rng);
        worst = std::max(worst, (c.point(u) - q.point((u - u0) * scale)).norm());
    }
    return worst;
}

// The largest turn between neighbouring spans of a quadratic B-spline [rad].
double largestJoinTurn(const geometry::QuadraticBSpline& q)
{
    const auto spans = q.toBezier();
    double worst = 0.0;
    for (std::size_t i = 1; i < spans.size(); ++i) {
        const Vec3 a = spans[i - 1].p2 - spans[i - 1].p1;
        const Vec3 b = spans[i].p1 - spans[i].p0;
        worst = std::max(worst, std::atan2(a.cross(b).norm(), a.dot(b)));
    }
    return worst;
}

std::size_t doubleKnots(const geometry::QuadraticBSpline& q)
{
    std::size_t n = 0;
    for (std::size_t i = 3; i + 3 < q.knots.size(); ++i)
        n += q.knots[i] == q.knots[i + 1];
    return n;
}

NurbsCurve randomCurve(int order, std::size_t cps, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> P(-20.0, 20.0);
    NurbsCurve c;
    c.order = order;
    for (std::size_t i = 0; i < cps; ++i)
        c.controlPoints.emplace_back(P(rng), P(rng), 0.2 * P(rng));
    c.knots.assign(static_cast<std::size_t>(order), 0.0);
    double k = 0.0;
    std::uniform_real_distribution<double> step(0.3, 3.0);
    for (std::size_t i = static_cast<std::size_t>(order); i < cps; ++i)
        c.knots.push_back(k += step(rng));
    k += step(rng);
    for (int i = 0; i < order; ++i)
        c.knots.push_back(k);
    return c;
}

} // namespace

TEST(Nurbs, NonRationalQuadraticIsCarriedOverExactly)
{
    const NurbsCurve c = randomCurve(3, 9, 1);
    ASSERT_EQ(c.problem(), "");
    const auto q = geometry::toQuadratic(c, kTol);
    EXPECT_TRUE(q.exact);
    EXPECT_TRUE(q.spline.valid());
    EXPECT_EQ(q.spline.controlPoints, c.controlPoints);
    EXPECT_LT(parametricError(c, q.spline, 2000), 1e-9);
    // The parameter is in mm of path length (within the 32-chord estimate per span).
    double length = 0.0;
    Vec3 prev = c.point(c.knots.front());
    for (int i = 1; i <= 20000; ++i) {
        const Vec3 p = c.point(c.knots.front() + (c.knots.back() - c.knots.front()) * i / 20000.0);
        length += (p - prev).norm();
        prev = p;
    }
    EXPECT_NEAR(q.spline.knots.back() - q.spline.knots.front(), length, 1e-3 * length);
}

TEST(Nurbs, HigherOrdersAreWithinTheBoundAndTangentContinuous)
{
    // Cubic to quintic random curves: the quadratic is within the bound at parameters the
    // conversion did not check, tangent continuous at every join (the curves are C1: single
    // interior knots), and its ends are the curve's.
    for (int order = 4; order <= 6; ++order) {
        for (unsigned seed = 1; seed <= 5; ++seed) {
            const NurbsCurve c = randomCurve(order, 12, seed * 10 + static_cast<unsigned>(order));
            ASSERT_EQ(c.problem(), "");
            const auto q = geometry::toQuadratic(c, kTol);
            ASSERT_TRUE(q.spline.valid()) << order << " " << seed;
            EXPECT_FALSE(q.exact);
            EXPECT_LE(q.maxError, kTol);
            EXPECT_LE(parametricError(c, q.spline, 5000), 1.05 * kTol) << order << " " << seed;
            EXPECT_LT(largestJoinTurn(q.spline), 1e-7) << order << " " << seed;
            EXPECT_EQ(doubleKnots(q.spline), 0u);
            EXPECT_LT((q.spline.controlPoints.front() - c.controlPoints.front()).norm(), 1e-12);
            EXPECT_LT((q.spline.controlPoints.back() - c.controlPoints.back()).norm(), 1e-12);
        }
    }
}

TEST(Nurbs, RationalCircleStaysOnTheCircle)
{
    // The full circle of radius 10 as nine weighted control points (four quarter arcs joined
    // by double knots: C0 in the parameter, tangent in space).
    NurbsCurve c;
    c.order = 3;
    const double h = std::sqrt(0.5);
    const double pts[9][2] = {{10, 0}, {10, 10}, {0, 10}, {-10, 10}, {-10, 0},
                              {-10, -10}, {0, -10}, {10, -10}, {10, 0}};
    for (int i = 0; i < 9; ++i) {
        c.controlPoints.emplace_back(pts[i][0], pts[i][1], 0.0);
        c.weights.push_back(i % 2 ? h : 1.0);
    }
    c.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    ASSERT_EQ(c.problem(), "");
    ASSERT_TRUE(c.rational());
    const auto q = geometry::toQuadratic(c, kTol);
    ASSERT_TRUE(q.spline.valid());
    double worst = 0.0;
    for (int i = 0; i <= 20000; ++i) {
        const Vec3 p = q.spline.point(q.spline.knots.back() * i / 20000.0);
        worst = std::max(worst, std::abs(std::hypot(p.x(), p.y()) - 10.0));
    }
    EXPECT_LE(worst, 1.05 * kTol);
    EXPECT_LE(parametricError(c, q.spline, 5000), 1.05 * kTol);
    // The corners of the parameter are double knots, but the curve turns smoothly there.
    EXPECT_EQ(doubleKnots(q.spline), 3u);
    EXPECT_LT(largestJoinTurn(q.spline), 1e-9);
    EXPECT_NEAR(q.spline.knots.back(), 2.0 * M_PI * 10.0, 1e-3);
}

TEST(Nurbs, OrderTwoIsThePolylineWithItsCorners)
{
    NurbsCurve c;
    c.order = 2;
    c.controlPoints = {{0, 0, 0}, {10, 0, 0}, {10, 5, 1}, {0, 5, 1}};
    c.knots = {0, 0, 1, 2, 3, 3};
    ASSERT_EQ(c.problem(), "");
    const auto q = geometry::toQuadratic(c, kTol);
    ASSERT_TRUE(q.spline.valid());
    EXPECT_LT(q.maxError, 1e-12);
    EXPECT_EQ(doubleKnots(q.spline), 2u);
    // Every span lies on its segment: straight (p1 on the chord) and through the corners.
    for (const auto& s : q.spline.toBezier())
        EXPECT_LT(((s.p1 - s.p0).cross(s.p2 - s.p0)).norm(), 1e-9);
    EXPECT_NEAR(largestJoinTurn(q.spline), M_PI / 2, 1e-9);
    EXPECT_LT(parametricError(c, q.spline, 2000), 1e-9);
}

TEST(Nurbs, ProblemsAreNamed)
{
    auto base = [] { return randomCurve(3, 5, 3); };
    struct Case {
        const char* what;
        NurbsCurve c;
    };
    std::vector<Case> cases;
    { auto c = base(); c.order = 1; cases.push_back({"order must be", c}); }
    { auto c = base(); c.controlPoints.resize(2); c.knots.resize(5); cases.push_back({"at least 3 control points", c}); }
    { auto c = base(); c.knots.pop_back(); cases.push_back({"more knots than control points", c}); }
    { auto c = base(); c.knots[1] = -1.0; cases.push_back({"must not decrease", c}); }
    { auto c = base(); c.knots[2] = 0.1; c.knots[3] = std::max(c.knots[3], 0.1); cases.push_back({"not clamped", c}); }
    { auto c = base(); c.weights.assign(5, 1.0); c.weights[2] = 0.0; cases.push_back({"weights must be positive", c}); }
    { auto c = base(); c.weights.assign(4, 1.0); cases.push_back({"one weight per control point", c}); }
    { auto c = base(); c.knots[3] = c.knots[4] = c.knots.back(); cases.push_back({"no knot may repeat", c}); }
    for (const auto& k : cases)
        EXPECT_NE(k.c.problem().find(k.what), std::string::npos) << k.what << " -> '" << k.c.problem() << "'";
    EXPECT_EQ(base().problem(), "");
}

TEST(Nurbs, UniformClampedKnotsAreLinuxCncs)
{
    EXPECT_EQ(geometry::uniformClampedKnots(5, 3), (std::vector<double>{0, 0, 0, 1, 2, 3, 3, 3}));
    EXPECT_EQ(geometry::uniformClampedKnots(4, 4), (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 1}));
    EXPECT_EQ(geometry::uniformClampedKnots(3, 2), (std::vector<double>{0, 0, 1, 2, 2}));
}

// --- reading -----------------------------------------------------------------------------

namespace {

gcode::Program read(const std::string& text)
{
    auto r = gcode::readProgram(text, {});
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().diagnostics.front().format()) << "\n" << text;
    return r.ok() ? std::move(r).value() : gcode::Program{};
}

const geometry::QuadraticBSpline* onlySpline(const gcode::Program& p)
{
    for (const auto& m : p.motions)
        if (m.type == gcode::MotionType::Nurbs)
            return &p.splines[static_cast<std::size_t>(m.arc)];
    return nullptr;
}

} // namespace

TEST(SplineReading, FanucCubicIsReadAsTheSameCurve)
{
    const std::string text = "G21 G90 G17\nG0 X0 Y0 Z0\nG1 X0 F600\n"
                             "G06.2 P4 K0 X0 Y0 Z0\nK0 X10 Y0 Z0\nK0 X10 Y10 Z0\nK0 X20 Y10 Z2\n"
                             "K5 X30 Y0 Z2\nK10\nK10\nK10\nK10\nG1 X40\nM2\n";
    const gcode::Program p = read(text);
    const auto* q = onlySpline(p);
    ASSERT_NE(q, nullptr);
    NurbsCurve c;
    c.order = 4;
    c.controlPoints = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {20, 10, 2}, {30, 0, 2}};
    c.knots = {0, 0, 0, 0, 5, 10, 10, 10, 10};
    EXPECT_LE(parametricError(c, *q, 5000), 1.05 * kTol);
    ASSERT_EQ(p.warningCount, 1u);
    EXPECT_NE(p.warnings.front().message.find("quadratic B-splines within 0.00002 mm"), std::string::npos);
    EXPECT_EQ(p.warnings.front().line, 12u) << "the closing block";
    // Every block of the curve counts, as a controller reads them; the G1 after it too.
    const auto stats = gcode::computeStats(p);
    EXPECT_EQ(stats.splineBlocks, 9u);
    EXPECT_EQ(stats.motionBlocks, 10u);
    EXPECT_LT((p.motions.back().end - Vec3(40, 0, 2)).norm(), 1e-12) << "G1 continues from the end";
}

TEST(SplineReading, FanucWeightsMakeAnExactQuarterCircle)
{
    const gcode::Program p = read("G21 G90\nG0 X10 Y0 Z0\nG1 X10 F600\n"
                                  "G06.2 P3 K0 X10 Y0 Z0 R1\nK0 X10 Y10 Z0 R0.7071067812\n"
                                  "K0 X0 Y10 Z0 R1\nK1\nK1\nK1\nM2\n");
    const auto* q = onlySpline(p);
    ASSERT_NE(q, nullptr);
    double worst = 0.0;
    for (int i = 0; i <= 5000; ++i) {
        const Vec3 pt = q->point(q->knots.back() * i / 5000.0);
        worst = std::max(worst, std::abs(std::hypot(pt.x(), pt.y()) - 10.0));
    }
    EXPECT_LE(worst, 1.05 * kTol);
    EXPECT_NEAR(q->knots.back(), M_PI * 5.0, 1e-3) << "a quarter of the circumference";
}

TEST(SplineReading, LinuxCncG52IsTheInterpretersCurve)
{
    // The current position is the first control point; knots uniform and clamped; L at or
    // below 3 leaves the order at 3 (LinuxCNC 2.9's interpreter); a G5.2 line without axes
    // gives its P to the current position.
    const gcode::Program p = read("G21 G17 G90\nG0 X1 Y2 Z-1\nF100\nG5.2 P2 L2\nX3 Y4 P1\n"
                                  "(inside)\nX5 Y1 P0.5\nX8 Y3 P1\nG5.3\nG1 X9\nM2\n");
    const auto* q = onlySpline(p);
    ASSERT_NE(q, nullptr);
    NurbsCurve c;
    c.order = 3;
    c.controlPoints = {{1, 2, -1}, {3, 4, -1}, {5, 1, -1}, {8, 3, -1}};
    c.weights = {2, 1, 0.5, 1};
    c.knots = geometry::uniformClampedKnots(4, 3);
    EXPECT_LE(parametricError(c, *q, 5000), 1.05 * kTol);
    const auto& m = p.motions[1];
    EXPECT_EQ(m.type, gcode::MotionType::Nurbs);
    EXPECT_NEAR(m.feed, 100.0 / 60.0, 1e-12);
    EXPECT_EQ(p.blocks[m.block].line, 9u) << "the motion is recorded at G5.3";
    EXPECT_EQ(gcode::computeStats(p).splineBlocks, 5u) << "G5.2, three control lines, G5.3";

    // L above 3 is the order; G91 control points are offsets from where the curve starts.
    const gcode::Program inc = read("G21 G17\nG0 X10 Y10\nF100\nG91\nG5.2 X1 Y1 P1 L4\nX2 Y0 P1\n"
                                    "X3 Y1 P1\nG5.3\nG90\nM2\n");
    const auto* qi = onlySpline(inc);
    ASSERT_NE(qi, nullptr);
    c.order = 4;
    c.controlPoints = {{10, 10, 0}, {11, 11, 0}, {12, 10, 0}, {13, 11, 0}};
    c.weights.clear();
    c.knots = geometry::uniformClampedKnots(4, 4);
    EXPECT_LE(parametricError(c, *qi, 5000), 1.05 * kTol);
}

TEST(SplineReading, G52ErrorsNameTheLineAndWord)
{
    struct Case {
        const char* text;
        const char* message;
        std::uint32_t line;
    } cases[] = {
        {"G0 X0 Y0\nF100\nG5.3\n", "G5.3 without a G5.2", 3},
        {"G0 X0 Y0\nF100\nG5.2 X1 Y1 P1\nX2 Y0 Z1 P1\nX3 Y1 P1\nG5.3\n", "no Z", 4},
        {"G0 X0 Y0\nF100\nG5.2 X1 Y1 P1\nX2 Y0\nX3 Y1 P1\nG5.3\n", "needs its weight P", 4},
        {"G0 X0 Y0\nF100\nG5.2 X1 Y1 P1\nX2 P1\nG5.3\n", "both X and Y", 4},
        {"G0 X0 Y0\nF100\nG5.2 X1 Y1 P1\nX2 Y0 P-1\nG5.3\n", "weight P must be positive", 4},
        {"G0 X0 Y0\nF100\nG5.2 X1 Y1 P1\nG1 X2 Y0\nG5.3\n", "motion inside a G5.2 curve", 4},
        {"G0 X0 Y0\nF100\nG5.2 X1 Y1 P1\nX2 Y0 P1\n", "ends inside this G5.2 curve", 3},
        {"G0 X0 Y0\nF100\nG18\nG5.2 X1 Y1 P1\nX2 Y0 P1\nG5.3\n", "XY plane", 4},
        {"G0 X0 Y0\nF100\nG5.2 X1 Y1 P1 L4\nX2 Y0 P1\nG5.3\n", "at least 4 control points", 5},
        {"G0 X0 Y0\nF100\nG5.2 X1 Y1 P1 L2.5\n", "order L", 3},
        {"G0 X0 Y0\nF100\nG5.2 X1 Y1 P1\nX2 Y0 P1\nG5.3 X4\n", "no axis words", 5},
    };
    for (const auto& c : cases) {
        auto r = gcode::readProgram(c.text, {});
        ASSERT_FALSE(r.ok()) << c.text;
        const auto& d = r.error().diagnostics.front();
        EXPECT_NE(d.message.find(c.message), std::string::npos) << c.text << " -> " << d.format();
        EXPECT_EQ(d.line, c.line) << c.text << " -> " << d.format();
    }
}

// --- writing read splines again ----------------------------------------------------------

namespace {

std::string exportText(const std::string& text, exporting::GcodeDialect dialect,
                       exporting::GcodeWriteResult* result = nullptr)
{
    const gcode::Program p = read(text);
    const auto path = fitting::fitProgram(p, machine::MachineProfile{}, fitting::FitOptions{});
    EXPECT_TRUE(path.ok());
    exporting::GcodeWriteOptions go;
    go.dialect = dialect;
    const auto out = exporting::writeGcode(p, *path, go);
    if (result != nullptr)
        *result = out;
    return out.text;
}

std::size_t count(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

} // namespace

TEST(SplineWriting, ReadCurvesAreWrittenOnceInTheDialectAskedFor)
{
    const std::string g52 = "G21 G17 G90\nG0 X0 Y0\nF100\nG5.2 X0 Y10 P1 L4\n(c1)\nX10 Y10 P1\n"
                            "X10 Y0 P1\nX20 Y0 P1\nG5.3\nG1 X30\nM2\n";
    const std::string g062 = "G21 G90\nG0 X0 Y0 Z0\nG1 X0 F600\nG06.2 P3 K0 X0 Y0 Z0\n(c2)\nK0 X10 Y0 Z0\n"
                             "K0 X10 Y10 Z0\nK10 X20 Y10 Z1\nK20\nK20\nK20\nG1 X30\nM2\n";
    using exporting::GcodeDialect;
    for (int which = 0; which < 2; ++which) {
        const std::string& in = which == 0 ? g52 : g062;
        for (GcodeDialect d : {GcodeDialect::Fanuc, GcodeDialect::LinuxCnc, GcodeDialect::G01}) {
            exporting::GcodeWriteResult res;
            const std::string out = exportText(in, d, &res);
            const std::string ctx = in + "\n--- out ---\n" + out;
            // Never the other dialect's code, the curve once, its comment kept.
            EXPECT_EQ(count(out, "G5.2"), 0u) << ctx;
            EXPECT_EQ(count(out, "G5.3"), 0u) << ctx;
            EXPECT_EQ(count(out, "G06.2"), d == GcodeDialect::Fanuc ? 1u : 0u) << ctx;
            EXPECT_EQ(count(out, "(c1)") + count(out, "(c2)"), 1u) << ctx;
            // What was written reads back as the same path (within the tolerance written for
            // lines, the conversion of the read curve, and the decimals: 4, 3 in Fanuc IS-B).
            const gcode::Program a = read(in);
            const gcode::Program b = read(out);
            ASSERT_FALSE(b.motions.empty()) << ctx;
            const double digits = d == GcodeDialect::Fanuc ? 1e-3 : 1e-4;
            EXPECT_LT((a.motions.back().end - b.motions.back().end).norm(), digits) << ctx;
            const bool flat = which == 0;
            const bool asLines = d == GcodeDialect::G01 || (d == GcodeDialect::LinuxCnc && !flat);
            EXPECT_LE(pipeline::comparePaths(a, b, 0.01).maxDistance(), (asLines ? 0.005 : 0.0) + digits)
                << ctx;
            if (d == GcodeDialect::LinuxCnc && flat) {
                EXPECT_GT(count(out, "G5.1"), 0u) << ctx;
            }
            EXPECT_EQ(res.splinesAsLines, asLines ? 1u : 0u) << ctx;
        }
    }
}
