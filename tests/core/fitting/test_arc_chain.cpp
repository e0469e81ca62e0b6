// Arcs and lines for planar runs: the chain's own guarantee checked by brute force, the
// fitter's choice between arcs and splines, and G2/G3 in the exported program.
#include "core/export/gcode_writer.h"
#include "core/fitting/arc_chain.h"
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/verify.h"
#include "tests/core/fit_checker.h"
#include "tests/core/plan_checks.h"
#include "tests/core/temp_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

using namespace sp;
using fitting::ChainArc;
using geometry::Vec3;

namespace {

// Sweep of an element seen from its centre, signed by the direction of travel [rad].
double sweepOf(const ChainArc& e, const std::vector<Vec3>& p)
{
    const Vec3 a = p[e.first] - e.center, b = p[e.last] - e.center;
    double s = std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
    if (e.clockwise && s > 0)
        s -= 2 * M_PI;
    if (!e.clockwise && s < 0)
        s += 2 * M_PI;
    return s;
}

Vec3 pointOn(const ChainArc& e, const std::vector<Vec3>& p, double t)
{
    if (e.line)
        return (1 - t) * p[e.first] + t * p[e.last];
    const Vec3 a = p[e.first] - e.center;
    const double R = std::hypot(a.x(), a.y());
    const double th = std::atan2(a.y(), a.x()) + t * sweepOf(e, p);
    return e.center + Vec3(R * std::cos(th), R * std::sin(th), 0.0);
}

// Brute force, both ways: dense samples of every element against the whole polyline and of
// every polyline segment against every element (sampled finely too).
double twoSided(const std::vector<Vec3>& p, const std::vector<ChainArc>& elems)
{
    std::vector<Vec3> curve;
    for (const auto& e : elems)
        for (int k = 0; k <= 400; ++k)
            curve.push_back(pointOn(e, p, k / 400.0));
    double worst = 0.0;
    for (const Vec3& q : curve)
        worst = std::max(worst, sp::testing::distanceToPolyline(p, q));
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
        for (int k = 0; k <= 16; ++k) {
            const Vec3 q = (1 - k / 16.0) * p[i] + (k / 16.0) * p[i + 1];
            double best = 1e300;
            for (std::size_t j = 0; j + 1 < curve.size(); ++j)
                best = std::min(best, geometry::distanceToSegment(q, curve[j], curve[j + 1]));
            worst = std::max(worst, best);
        }
    return worst;
}

bool chains(const std::vector<Vec3>& p, const std::vector<ChainArc>& e)
{
    if (e.empty() || e.front().first != 0 || e.back().last != p.size() - 1)
        return false;
    for (std::size_t i = 1; i < e.size(); ++i)
        if (e[i].first != e[i - 1].last)
            return false;
    return true;
}

} // namespace

TEST(ArcChain, AFinelySampledCircleIsOneArc)
{
    // 250° of a circle of radius 10, counter-clockwise, at Z −1.
    std::vector<Vec3> p;
    for (int i = 0; i <= 250; ++i) {
        const double a = i * M_PI / 180.0;
        p.emplace_back(10 * std::cos(a) + 3, 10 * std::sin(a) - 2, -1.0);
    }
    ASSERT_TRUE(fitting::planarRun(p, 0, p.size() - 1));
    const auto r = fitting::fitArcChain(p, 0, p.size() - 1, 0.01);
    ASSERT_EQ(r.elements.size(), 1u);
    const auto& e = r.elements[0];
    EXPECT_FALSE(e.line);
    EXPECT_FALSE(e.clockwise);
    EXPECT_LT((e.center - Vec3(3, -2, -1)).norm(), 1e-3);
    EXPECT_NEAR(sweepOf(e, p), 250 * M_PI / 180, 1e-3);
    EXPECT_LE(twoSided(p, r.elements), 0.01);
}

TEST(ArcChain, ASlotIsItsLinesAndHalfCircles)
{
    // A slot 40 × 10 drawn clockwise: line, half circle, line, half circle, sampled at 0.2 mm
    // with 0.002 mm of noise.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> noise(-0.002, 0.002);
    std::vector<Vec3> p;
    auto add = [&](double x, double y) { p.emplace_back(x + noise(rng), y + noise(rng), 0.0); };
    for (double x = 0; x < 40; x += 0.2)
        add(x, 5);
    for (double a = 90; a > -90; a -= 2)
        add(40 + 5 * std::cos(a * M_PI / 180), 5 * std::sin(a * M_PI / 180));
    for (double x = 40; x > 0; x -= 0.2)
        add(x, -5);
    for (double a = 270; a > 90; a -= 2)
        add(5 * std::cos(a * M_PI / 180), 5 * std::sin(a * M_PI / 180));
    add(0, 5);
    const auto r = fitting::fitArcChain(p, 0, p.size() - 1, 0.01);
    ASSERT_TRUE(chains(p, r.elements));
    EXPECT_LE(r.elements.size(), 6u) << "two lines and two half circles, give or take a join";
    std::size_t arcs = 0;
    for (const auto& e : r.elements)
        if (!e.line) {
            ++arcs;
            EXPECT_TRUE(e.clockwise);
            EXPECT_NEAR(std::hypot((p[e.first] - e.center).x(), (p[e.first] - e.center).y()), 5.0, 0.01);
        }
    EXPECT_GE(arcs, 2u);
    EXPECT_LE(r.maxDeviation, 0.01);
    EXPECT_LE(twoSided(p, r.elements), 0.01 * (1 + 1e-9));
}

TEST(ArcChain, RandomPlanarCurvesStayWithinTheToleranceBothWays)
{
    // Smooth curves of varying curvature, coarse polygons and corners: whatever the chain
    // makes, the brute-force two-sided distance holds it to the tolerance.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (int trial = 0; trial < 12; ++trial) {
        std::vector<Vec3> p;
        const double a1 = 3 * U(rng), a2 = 2 * U(rng), f1 = 0.2 + 0.1 * U(rng), f2 = 0.5 + 0.3 * U(rng);
        const double step = trial % 3 == 0 ? 1.5 : trial % 3 == 1 ? 0.3 : 0.05;
        for (double s = 0; s < 40; s += step * (1 + 0.3 * U(rng))) {
            double y = a1 * std::sin(f1 * s) + a2 * std::sin(f2 * s);
            if (trial % 4 == 3 && s > 20)
                y += 2.0; // a step: a corner
            p.emplace_back(s, y + 0.003 * U(rng), 2.5);
        }
        const auto r = fitting::fitArcChain(p, 0, p.size() - 1, 0.01);
        ASSERT_TRUE(chains(p, r.elements)) << trial;
        EXPECT_LE(r.maxDeviation, 0.01) << trial;
        EXPECT_LE(twoSided(p, r.elements), 0.01 * (1 + 1e-9)) << "trial " << trial;
        for (const auto& e : r.elements)
            EXPECT_DOUBLE_EQ(e.center.z(), e.line ? 0.0 : 2.5);
    }
}

// The search skips circles where a bound on the vertices shows that none of the bracket fits:
// the chain must be the one the full search makes, element for element, on curves where most
// searches end near the boundary of what fits (smooth, noisy, coarse, with corners).
TEST(ArcChain, PruningTheCircleSearchChangesNoElement)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::size_t elements = 0;
    for (int trial = 0; trial < 18; ++trial) {
        std::vector<Vec3> p;
        const double a1 = 3 * U(rng), a2 = 2 * U(rng), f1 = 0.2 + 0.1 * U(rng), f2 = 0.5 + 0.3 * U(rng);
        const double step = trial % 3 == 0 ? 1.0 : trial % 3 == 1 ? 0.3 : 0.08;
        const double noise = trial % 2 == 0 ? 0.003 : 0.008;
        for (double s = 0; s < 20; s += step * (1 + 0.3 * U(rng))) {
            double y = a1 * std::sin(f1 * s) + a2 * std::sin(f2 * s);
            if (trial % 4 == 3 && s > 10)
                y += 1.0;
            p.emplace_back(s, y + noise * U(rng), 0.0);
        }
        for (double tol : {0.005, 0.01, 0.05}) {
            const auto fast = fitting::fitArcChain(p, 0, p.size() - 1, tol);
            const auto full = fitting::fitArcChain(p, 0, p.size() - 1, tol, false);
            ASSERT_EQ(fast.elements.size(), full.elements.size()) << trial << " " << tol;
            for (std::size_t k = 0; k < fast.elements.size(); ++k) {
                const ChainArc &x = fast.elements[k], &y = full.elements[k];
                EXPECT_EQ(x.first, y.first);
                EXPECT_EQ(x.last, y.last);
                EXPECT_EQ(x.line, y.line);
                EXPECT_EQ(x.clockwise, y.clockwise);
                EXPECT_EQ(x.center, y.center) << trial << " " << tol << " element " << k;
            }
            EXPECT_EQ(fast.maxDeviation, full.maxDeviation);
            elements += fast.elements.size();
        }
    }
    EXPECT_GT(elements, 500u);
}

namespace {

// A 2.5D contour program: plunge, a circle of radius 8 as 360 G1 segments at Z −0.5, retract.
std::string contourProgram(const char* header)
{
    std::string t = std::string(header) + "G0 X8 Y0 Z1\nG1 Z-0.5 F300\n";
    char buf[64];
    for (int i = 1; i <= 300; ++i) {
        const double a = i * M_PI / 180.0;
        std::snprintf(buf, sizeof buf, "X%.4f Y%.4f\n", 8 * std::cos(a), 8 * std::sin(a));
        t += buf;
    }
    t += "G0 Z1\nM2\n";
    return t;
}

} // namespace

TEST(ArcFitting, PlanarRunsBecomeArcsAndAreWrittenAsG2G3)
{
    const std::string text = contourProgram("G21 G90 G17\n");
    auto prog = gcode::readProgram(text, {});
    ASSERT_TRUE(prog.ok());
    fitting::FitOptions fo;
    fo.tolerance = 0.0099;
    auto path = fitting::fitProgram(*prog, machine::MachineProfile{}, fo);
    ASSERT_TRUE(path.ok());
    const auto& st = path->stats;
    EXPECT_EQ(st.arcRuns, 1u);
    EXPECT_GE(st.arcs, 1u);
    EXPECT_LE(st.arcs, 2u) << "300° of a circle: at most two arcs (one may turn 270°)";
    EXPECT_EQ(st.splines, 0u);
    EXPECT_EQ(st.c0Plunges, 1u) << "the plunge meets the contour";
    EXPECT_LE(st.maxDeviation, fo.tolerance);
    fitting::FitOptions off = fo;
    off.arcs = false;
    auto spl = fitting::fitProgram(*prog, machine::MachineProfile{}, off);
    ASSERT_TRUE(spl.ok());
    EXPECT_EQ(spl->stats.arcs, 0u);
    EXPECT_GT(spl->stats.pieces, st.arcs);

    for (auto d : {exporting::GcodeDialect::Fanuc, exporting::GcodeDialect::LinuxCnc}) {
        exporting::GcodeWriteOptions go;
        go.dialect = d;
        const auto out = exporting::writeGcode(*prog, *path, go);
        std::size_t g23 = 0;
        std::istringstream in(out.text);
        for (std::string l; std::getline(in, l);)
            g23 += l.rfind("G3 ", 0) == 0;
        EXPECT_EQ(g23, st.arcs) << out.text;
        EXPECT_LE(out.motionBlocks, 4u) << out.text;
        auto back = gcode::readProgram(out.text, {});
        ASSERT_TRUE(back.ok()) << back.error().diagnostics.front().format() << "\n" << out.text;
        EXPECT_LE(pipeline::comparePaths(*prog, *back, 0.01).maxDistance(), 0.01) << out.text;
    }
}

TEST(ArcFitting, ArcsAreWrittenInTheProgramsModes)
{
    // Absolute arc centres (G90.1, LinuxCNC): the arcs are written in G91.1 and the program's
    // mode restored after them.
    const std::string text = contourProgram("G21 G17 G90\nG90.1\n");
    auto prog = gcode::readProgram(text, {});
    ASSERT_TRUE(prog.ok());
    auto path = fitting::fitProgram(*prog, machine::MachineProfile{}, fitting::FitOptions{});
    ASSERT_TRUE(path.ok());
    ASSERT_GT(path->stats.arcs, 0u);
    exporting::GcodeWriteOptions go;
    go.dialect = exporting::GcodeDialect::LinuxCnc;
    const auto out = exporting::writeGcode(*prog, *path, go);
    const std::size_t g3 = out.text.find("\nG3 ");
    ASSERT_NE(g3, std::string::npos) << out.text;
    EXPECT_NE(out.text.rfind("G91.1\n", g3), std::string::npos) << out.text;
    EXPECT_NE(out.text.find("G90.1\n", g3), std::string::npos) << out.text;
    auto back = gcode::readProgram(out.text, {});
    ASSERT_TRUE(back.ok()) << back.error().diagnostics.front().format() << "\n" << out.text;
    EXPECT_LE(pipeline::comparePaths(*prog, *back, 0.01).maxDistance(), 0.01) << out.text;
}

TEST(ArcFitting, ArcRunsArePlannedWithinTheBounds)
{
    // Through the whole pipeline: stops only where the fit says it left corners, and the
    // setpoint stream within the axis bounds.
    const std::string file = sp::testing::processTempPath("arc_contour.ngc").string();
    {
        FILE* f = std::fopen(file.c_str(), "w");
        ASSERT_NE(f, nullptr);
        const std::string t = contourProgram("G21 G90 G17\n");
        std::fwrite(t.data(), 1, t.size(), f);
        std::fclose(f);
    }
    pipeline::PipelineOptions o;
    o.checkSetpoints = true;
    auto r = pipeline::runPipeline(file, o);
    std::remove(file.c_str());
    ASSERT_TRUE(r.ok() && r->setpointCheck);
    EXPECT_GT(r->path.stats.arcs, 0u);
    EXPECT_LE(r->setpointCheck->maxAxisAccRatio, 1.005);
    EXPECT_LE(r->setpointCheck->maxFeedRatio, 1.0 + 1e-6);
    EXPECT_EQ(sp::testing::stopsInsideRuns(*r), r->path.stats.c0Joins());
}
