#include "core/gcode/reader.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/representation.h"
#include "core/pipeline/verify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace sp::pipeline;
using sp::exporting::linuxCncMergedPolyline;
using sp::geometry::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Distance from p to the segment a–b [mm].
double toSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 m = b - a;
    const double t = std::clamp((p - a).dot(m) / m.squaredNorm(), 0.0, 1.0);
    return (p - (a + t * m)).norm();
}

// Points every `step` mm (in XY) along a circle of radius r, `turns` times round, descending
// `pitch` per turn.
std::vector<Vec3> circle(double r, double step, double turns, double pitch = 0.0)
{
    std::vector<Vec3> pts;
    const int n = static_cast<int>(std::round(2.0 * kPi * r * turns / step));
    for (int i = 0; i <= n; ++i) {
        const double a = 2.0 * kPi * turns * i / n;
        pts.emplace_back(r * std::cos(a), r * std::sin(a), -pitch * turns * i / n);
    }
    return pts;
}

} // namespace

TEST(LinuxCncMerge, EndsAChainAtItsHundredAndFirstPoint)
{
    // 300 collinear moves: LinuxCNC's chain holds at most 101 points, so three lines.
    std::vector<Vec3> pts;
    for (int i = 0; i <= 300; ++i)
        pts.emplace_back(0.1 * i, 0.0, 0.0);
    EXPECT_EQ(linuxCncMergedPolyline(pts, 0.01), (std::vector<std::size_t>{0, 101, 202, 300}));
}

TEST(LinuxCncMerge, IsGreedyWithinTheToleranceAndKeepsFewerThanDouglasPeucker)
{
    const double tol = 0.01;
    const std::vector<Vec3> pts = circle(40.0, 0.5, 1.0);
    const std::vector<std::size_t> keep = linuxCncMergedPolyline(pts, tol);
    ASSERT_GE(keep.size(), 2u);
    EXPECT_EQ(keep.front(), 0u);
    EXPECT_EQ(keep.back(), pts.size() - 1);
    for (std::size_t k = 0; k + 1 < keep.size(); ++k) {
        const Vec3 &a = pts[keep[k]], &b = pts[keep[k + 1]];
        for (std::size_t i = keep[k] + 1; i < keep[k + 1]; ++i)
            EXPECT_LE(toSegment(pts[i], a, b), tol) << "line " << k << ", point " << i;
        // Greedy: one point further, some point of the chain leaves the tolerance.
        if (keep[k + 1] + 1 < pts.size()) {
            double worst = 0.0;
            for (std::size_t i = keep[k] + 1; i <= keep[k + 1]; ++i)
                worst = std::max(worst, toSegment(pts[i], a, pts[keep[k + 1] + 1]));
            EXPECT_GT(worst, tol) << "line " << k << " could have gone one point further";
        }
    }
    // A 0.5 mm chord of a 40 mm circle deviates 0.78 µm, three of them 7 µm and four 12.5 µm:
    // the merge takes three moves per line; Douglas–Peucker's splits leave pieces of two.
    const std::size_t dp = runPolyline(pts, tol).size() - 1;
    EXPECT_LT(keep.size() - 1, dp);
    EXPECT_LE(keep.size() - 1, (pts.size() - 1) / 3 + 1);
}

TEST(LinuxCncMerge, IsWrittenWhereItPlansFasterOrHasFewerLines)
{
    // An evenly sampled helix (a ramp), which LinuxCNC cannot be given as G5.1 (XY only): the
    // export is a polyline. Of the two, the merge has evener lines, and its blended corners
    // plan faster.
    std::string text = "G21 G90 G17\nG0 X40 Y0 Z1\nG1 Z0 F10000\n";
    const std::vector<Vec3> pts = circle(40.0, 0.5, 2.0, 0.5);
    char line[96];
    for (std::size_t i = 1; i < pts.size(); ++i) {
        std::snprintf(line, sizeof line, "G1 X%.4f Y%.4f Z%.4f\n", pts[i].x(), pts[i].y(), pts[i].z());
        text += line;
    }
    text += "G0 Z1\nM2\n";
    auto program = sp::gcode::readProgram(text, {});
    ASSERT_TRUE(program.ok());
    auto run = [&](Optimize optimize) {
        PipelineOptions o;
        o.machine.acceleration = {2000, 2000, 1000};
        o.machine.maxFeed = 10000.0 / 60.0;
        o.representFor = sp::exporting::GcodeDialect::LinuxCnc;
        o.exportDefaultDecimals = true;
        o.optimize = optimize;
        auto r = runPipelineOnProgram(*program, o, nullptr, nullptr);
        EXPECT_TRUE(r.ok());
        return r.ok() && r->representation ? *r->representation : RepresentationStats{};
    };
    const RepresentationStats time = run(Optimize::Time);
    EXPECT_EQ(time.runsAsPolyline, 1u);
    EXPECT_EQ(time.runsAsLinuxCncMerge, 1u);
    EXPECT_LT(time.chosenBlocks, time.polylineBlocks) << "the merge keeps fewer lines than Douglas–Peucker here";
    // Blocks: the polyline with fewer lines, the same merge here.
    const RepresentationStats blocks = run(Optimize::Blocks);
    EXPECT_EQ(blocks.runsAsLinuxCncMerge, 1u);
    EXPECT_EQ(blocks.chosenBlocks, time.chosenBlocks);
    EXPECT_LT(blocks.chosenBlocks, blocks.fitBlocks);
}

TEST(LinuxCncMerge, MergesAPointAtTheToleranceExactlyAndVerifyAgrees)
{
    // Two decimals, as CAM systems write them: the middle point is 0.01 mm off the chord.
    const std::vector<Vec3> pts{{0.0, 0.0, -1.5}, {10.0, 0.01, -1.5}, {20.0, 0.0, -1.5}};
    const std::vector<double> unrounded(3, 0.0), rounded(3, 1e-4);
    EXPECT_EQ(linuxCncMergedPolyline(pts, 0.01, &unrounded), (std::vector<std::size_t>{0, 2}));
    EXPECT_EQ(linuxCncMergedPolyline(pts, 0.0099, &unrounded), (std::vector<std::size_t>{0, 1, 2}));
    // Ends the export would move by 1e-4 mm leave the line 1e-4 mm less room.
    EXPECT_EQ(linuxCncMergedPolyline(pts, 0.01, &rounded), (std::vector<std::size_t>{0, 1, 2}));
    auto original = sp::gcode::readProgram("G21 G90\nG0 X0 Y0 Z-1.5\nG1 X10 Y0.01 F1000\nG1 X20 Y0\nM2\n", {});
    auto merged = sp::gcode::readProgram("G21 G90\nG0 X0 Y0 Z-1.5\nG1 X20 Y0 F1000\nM2\n", {});
    ASSERT_TRUE(original.ok() && merged.ok());
    const VerifyResult v = comparePaths(*original, *merged, 0.01);
    EXPECT_NEAR(v.maxDistance(), 0.01, 1e-12);
    EXPECT_TRUE(v.within(0.01));
    EXPECT_FALSE(v.within(0.0099));
}

#include "core/pipeline/render_output.h"

namespace {

// Generated programs of the kinds CAM systems write, as G1 moves with `decimals` decimals,
// in absolute words or, `incremental`, in G91 (each move's increment as written).
std::string g1Program(const std::vector<Vec3>& pts, int decimals, bool inch, double feed, bool incremental = false)
{
    std::string t = inch ? "G20 G90 G17\n" : "G21 G90 G17\n";
    char line[128];
    std::snprintf(line, sizeof line, "G0 X%.*f Y%.*f Z1\nG1 Z%.*f F%.0f\n", decimals, pts[0].x(), decimals, pts[0].y(),
                  decimals, pts[0].z(), feed);
    t += line;
    if (incremental)
        t += "G91\n";
    for (std::size_t i = 1; i < pts.size(); ++i) {
        const Vec3 w = incremental ? Vec3(pts[i] - pts[i - 1]) : pts[i];
        std::snprintf(line, sizeof line, "G1 X%.*f Y%.*f Z%.*f\n", decimals, w.x(), decimals, w.y(), decimals, w.z());
        t += line;
    }
    return t + (incremental ? "G90\n" : "") + "G0 Z1\nM2\n";
}

// A relief finishing raster: passes 0.5 mm apart in Y, points every 0.2 mm, a smooth bump with
// a wall (a step of 1 mm over 0.4 mm) across it.
std::vector<Vec3> relief()
{
    std::vector<Vec3> pts;
    for (int pass = 0; pass < 8; ++pass) {
        const double y = 0.5 * pass;
        for (int i = 0; i <= 150; ++i) {
            const int k = pass % 2 ? 150 - i : i;
            const double x = 0.2 * k;
            const double wall = std::clamp((x - 15.0) / 0.4, 0.0, 1.0);
            pts.emplace_back(x, y, -2.0 + std::sin(0.2 * x) * std::cos(0.3 * y) + wall);
        }
    }
    return pts;
}

// A flat engraving: a wavy outline of 0.3 mm chords with tight turns, then a zigzag of 2 mm
// legs at right angles, then a circle.
std::vector<Vec3> engraving()
{
    std::vector<Vec3> pts;
    for (int i = 0; i <= 300; ++i) {
        const double x = 0.3 * i;
        pts.emplace_back(x, 3.0 * std::sin(0.15 * x) + 0.4 * std::sin(1.3 * x), -0.5);
    }
    const Vec3 end = pts.back();
    for (int i = 1; i <= 20; ++i)
        pts.emplace_back(end.x() + 2.0 * ((i + 1) / 2), end.y() + 2.0 * (i / 2 % 2 ? 0 : 1) - 2.0 * ((i / 2) % 2), -0.5);
    const Vec3 c = pts.back() + Vec3(10.0, 0.0, 0.0);
    for (int i = 0; i <= 200; ++i) {
        const double a = kPi + 2.0 * kPi * i / 200.0;
        pts.emplace_back(c.x() + 10.0 * std::cos(a), c.y() + 10.0 * std::sin(a), -0.5);
    }
    return pts;
}

// Points along a straight line, each up to 4 µm beside it (a noisy CAM output).
std::vector<Vec3> noisyLine()
{
    std::vector<Vec3> pts;
    for (int i = 0; i <= 400; ++i)
        pts.emplace_back(0.25 * i, 0.004 * std::sin(7.7 * i), -1.0 + 0.001 * std::cos(3.1 * i));
    return pts;
}

} // namespace

// Block ratio against Douglas–Peucker on generated programs (the corpus has its own test): the
// Fanuc and LinuxCNC exports, as the CLI writes them, have no more motion blocks than
// Douglas–Peucker's polyline program at the same tolerance, and read back within it. Kinds: a
// 3D relief raster, a flat engraving (waves, right-angled zigzag, circle), a helical ramp, a
// noisy line; mm with 3 decimals, inch with 6 (the program's own digits kept), and mm in
// incremental code (G91: the lines, curves and polylines written with absolute words need G90
// around them); at the default machine and at A = 2000, 2000, 1000, F10000.
TEST(Representation, GeneratedExportsHaveNoMoreBlocksThanDouglasPeucker)
{
    struct Case {
        const char* name;
        std::vector<Vec3> pts;
    };
    const std::vector<Case> cases{{"relief", relief()},
                                  {"engraving", engraving()},
                                  {"helix", circle(8.0, 0.4, 3.0, 0.6)},
                                  {"noisy line", noisyLine()}};
    for (const Case& c : cases)
        for (int variant = 0; variant < 3; ++variant) {
            const bool inch = variant == 1, incremental = variant == 2;
            std::vector<Vec3> pts = c.pts;
            if (inch)
                for (Vec3& p : pts)
                    p /= 25.4;
            const std::string text = g1Program(pts, inch ? 6 : 3, inch, inch ? 40.0 : 1000.0, incremental);
            for (int machine = 0; machine < 2; ++machine)
                for (auto format : {OutputFormat::Fanuc, OutputFormat::LinuxCnc}) {
                    SCOPED_TRACE(std::string(c.name) + (inch ? " inch" : incremental ? " mm G91" : " mm") +
                                 (machine ? " F10000 " : " ") + outputFormatName(format));
                    PipelineOptions base;
                    if (machine) {
                        base.machine.acceleration = {2000, 2000, 1000};
                        base.machine.maxFeed = 10000.0 / 60.0;
                        base.ignoreProgramFeed = true;
                    }
                    const PipelineOptions o = optionsForExport(base, format, -1);
                    auto program = sp::gcode::readProgram(text, {});
                    ASSERT_TRUE(program.ok());
                    auto r = runPipelineOnProgram(std::move(program).value(), o, nullptr, nullptr);
                    ASSERT_TRUE(r.ok());
                    const RenderedOutput out = renderOutput(*r, o, format, -1);
                    const Compression cmp = compression(*r, out.blocks, out.text.size());
                    EXPECT_GT(cmp.douglasPeuckerBlocks, 0u);
                    EXPECT_LE(out.blocks, cmp.douglasPeuckerBlocks);
                    EXPECT_LE(out.blocks, r->programStats.motionBlocks);
                    auto back = sp::gcode::readProgram(out.text, {});
                    ASSERT_TRUE(back.ok()) << back.error().diagnostics.front().format();
                    const VerifyResult v = comparePaths(r->program, *back, o.tolerance);
                    EXPECT_TRUE(v.within(o.tolerance)) << v.maxDistance();
                    std::printf("%-10s %-6s %-6s %-8s blocks %4zu -> %4zu, DP %4zu, deviation %.5f mm\n", c.name,
                                inch ? "inch" : incremental ? "mm G91" : "mm", machine ? "F10000" : "own F",
                                outputFormatName(format),
                                r->programStats.motionBlocks, out.blocks, cmp.douglasPeuckerBlocks, v.maxDistance());
                }
        }
}
