// LinuxCNC's export (linuxcnc.cpp): G5.1 only where LinuxCNC runs it as fitted, the path
// control it asks for.
#include "tests/core/export/export_test.h"
#include "tests/core/extrusion_check.h"

#include <gtest/gtest.h>

using namespace sp;
using namespace sp::test;

TEST(LinuxCnc, KeepsG1WhereASplineMovesInZ)
{
    const Exported e = exportProgram(arcProgram(false), GcodeDialect::LinuxCnc);
    EXPECT_EQ(e.out.zFallbackSplines, e.path.stats.splines) << "the test arc descends in Z";
    for (const auto& l : e.lines)
        EXPECT_EQ(l.find("G5.1"), std::string::npos);
    // A flat arc becomes G5.1 spans.
    std::string flat = arcProgram(false);
    for (std::size_t p = flat.find(" Z-"); p != std::string::npos; p = flat.find(" Z-"))
        flat.erase(p, flat.find('\n', p) - p);
    const Exported f = exportProgram(flat, GcodeDialect::LinuxCnc);
    std::size_t g51 = 0;
    for (const auto& l : f.lines)
        if (l.rfind("G5.1 ", 0) == 0) {
            ++g51;
            const auto w = wordsOf(l.substr(4));
            EXPECT_TRUE(w.count('X') && w.count('Y') && w.count('I') && w.count('J')) << l;
        }
    EXPECT_EQ(g51, f.path.stats.pieces);
    EXPECT_EQ(f.out.zFallbackSplines, 0u);
}

#include "core/pipeline/verify.h"

TEST(LinuxCnc, KeepsASpanThatTurnsBackAlongALine)
{
    std::string t = "G21 G90 G17\nG0 X20 Y0 Z0\nG1 X25 F500\nG1 X20\n";
    for (int k = 1; k <= 120; ++k) {
        char buf[64];
        const double a = k * 3.14159265358979 / 120.0;
        std::snprintf(buf, sizeof buf, "G1 X%.4f Y%.4f\n", 20.0 * std::cos(a), 20.0 * std::sin(a));
        t += buf;
    }
    const Exported e = exportProgram(t + "M2\n", GcodeDialect::LinuxCnc);
    auto back = gcode::readProgram(e.out.text, {});
    ASSERT_TRUE(back.ok());
    double farthest = 0.0;
    for (const auto& m : back->motions)
        farthest = std::max(farthest, m.end.x());
    EXPECT_NEAR(farthest, 25.0, 0.01) << e.out.text;
    EXPECT_LE(pipeline::comparePaths(e.program, *back, 0.01).maxDistance(), 0.01) << e.out.text;
}

TEST(LinuxCnc, WritesNoG51WithParallelTangents)
{
    // A zig-zag of long, densely sampled straight passes: the fit joins them through blends
    // into splines with straight spans between the blends.
    std::string t = "G21 G90 G17\nG0 X54.0163 Y63.9325 Z0\nG1 F10000\n";
    for (int pass = 0; pass < 6; ++pass) {
        const double y = 63.9325 + 2.0 * pass;
        for (int i = 1; i <= 40; ++i) {
            const double x = pass % 2 == 0 ? 54.0163 + 0.5 * i : 74.0163 - 0.5 * i;
            char buf[64];
            std::snprintf(buf, sizeof buf, "X%.4f Y%.4f\n", x, y + (i == 40 ? 1.0 : 0.0) - 0.0282 * i / 40.0);
            t += buf;
        }
    }
    t += "M2\n";
    const Exported e = exportProgram(t, GcodeDialect::LinuxCnc);
    std::size_t g51 = 0;
    double x0 = 0, y0 = 0;
    for (const auto& l : e.lines) {
        if (l.rfind("G0 ", 0) != 0 && l.rfind("G1 ", 0) != 0 && l.rfind("G5.1 ", 0) != 0)
            continue;
        auto w = wordsOf(l.substr(l.find(' ')));
        if (l.rfind("G5.1 ", 0) == 0) {
            ++g51;
            const double t0x = w['I'], t0y = w['J'];
            const double t1x = w['X'] - x0 - w['I'], t1y = w['Y'] - y0 - w['J'];
            const double turn = std::abs(t0x * t1y - t0y * t1x) / (std::hypot(t0x, t0y) * std::hypot(t1x, t1y));
            EXPECT_GE(turn, 1e-4) << l << " from X" << x0 << " Y" << y0;
        }
        if (w.count('X'))
            x0 = w['X'];
        if (w.count('Y'))
            y0 = w['Y'];
    }
    EXPECT_GT(g51, 0u) << "the blends stay curves";
    EXPECT_GT(e.out.g51AsLines, 0u) << "the straight spans became lines";
    auto back = gcode::readProgram(e.out.text, {});
    ASSERT_TRUE(back.ok());
    EXPECT_LE(pipeline::comparePaths(e.program, *back, 0.01).maxDistance(), 0.01);
}

// LinuxCNC output asks for the blending the plan assumed: G64 P<corner tolerance> Q0 before the
// first motion, in the program's units; the program's own G61/G64 words go (a G61 would make
// LinuxCNC stop where the plan does not). Without blends it asks for G61.
TEST(LinuxCnc, AsksForThePlannedPathControl)
{
    for (bool inch : {false, true}) {
        std::string t = inch ? "G20 G90 G17\n" : "G21 G90 G17\n";
        t += "G61 (exact path mode)\nG0 X0 Y0 Z0\nG64 P0.05 Q0.02 M3 S1000\nG1 X1 F100\nG61.1\nG1 X2 Y1\nM2\n";
        auto p = gcode::readProgram(t, {});
        ASSERT_TRUE(p.ok());
        fitting::FitOptions fo;
        auto path = fitting::fitProgram(*p, machine::MachineProfile{}, fo);
        ASSERT_TRUE(path.ok());
        exporting::GcodeWriteOptions go;
        go.dialect = GcodeDialect::LinuxCnc;
        go.cornerTolerance = 0.01;
        const std::string out = exporting::writeGcode(*p, *path, go).text;
        const std::string want = inch ? "G64 P0.000394 Q0\nG0 X0 Y0 Z0\n" : "G64 P0.01 Q0\nG0 X0 Y0 Z0\n";
        EXPECT_NE(out.find(want), std::string::npos) << out;
        EXPECT_NE(out.find("(exact path mode)"), std::string::npos) << "comments stay";
        EXPECT_NE(out.find("\nM3 S1000\n"), std::string::npos) << "other words stay: " << out;
        EXPECT_EQ(out.find("G61"), std::string::npos) << out;
        EXPECT_EQ(out.find("P0.05"), std::string::npos) << out;
        EXPECT_EQ(out.find("Q0.02"), std::string::npos) << out;
        go.cornerTolerance = 0.0;
        go.exactStop = true;
        const std::string stop = exporting::writeGcode(*p, *path, go).text;
        EXPECT_NE(stop.find("G61\nG0 X0 Y0 Z0\n"), std::string::npos) << stop;
        go.dialect = GcodeDialect::Fanuc;
        go.exactStop = false;
        go.cornerTolerance = 0.01;
        const std::string fanuc = exporting::writeGcode(*p, *path, go).text;
        EXPECT_NE(fanuc.find("G61 (exact path mode)"), std::string::npos) << "Fanuc keeps the program's words";
        // What LinuxCNC reads back is the same path.
        auto back = gcode::readProgram(out, {});
        ASSERT_TRUE(back.ok()) << back.error().message;
        EXPECT_LE(pipeline::comparePaths(*p, *back, 0.01).maxDistance(), 0.01);
    }
}
