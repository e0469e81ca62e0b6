// The two-sided distance between two programs' tool paths (verify.cpp), the measure of
// `--verify` and of every export test: both directions, where each is largest, the cap.
#include "core/gcode/reader.h"
#include "core/pipeline/verify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace sp;

namespace {

gcode::Program read(const std::string& text)
{
    auto p = gcode::readProgram(text, {});
    EXPECT_TRUE(p.ok()) << text;
    return std::move(p).value();
}

} // namespace

TEST(Verify, APathIsAtNoDistanceFromItself)
{
    const gcode::Program p = read("G0 X0 Y0 Z1\nG1 Z0 F300\nX10\nG2 X20 Y0 I5 J0\nG0 Z1\n");
    const pipeline::VerifyResult v = pipeline::comparePaths(p, p, 0.01);
    EXPECT_EQ(v.maxDistance(), 0.0);
    EXPECT_GT(v.samples, 0u);
    EXPECT_TRUE(v.within(0.01));
}

// A detour of 0.05 mm in B: B is 0.05 from A there, A everywhere within the small distance
// of its points to B's detour; each direction says the line it is largest on.
TEST(Verify, EachDirectionIsMeasuredAndLocated)
{
    const gcode::Program a = read("G0 X0 Y0 Z0\nG1 X10 F300\nX20\n");
    const gcode::Program b = read("G0 X0 Y0 Z0\nG1 X10 Y0.05 F300\nX20 Y0\n");
    const pipeline::VerifyResult v = pipeline::comparePaths(a, b, 0.01);
    EXPECT_NEAR(v.bToA, 0.05, 1e-9);
    EXPECT_LT(v.aToB, v.bToA);
    EXPECT_FALSE(v.capped);
    EXPECT_FALSE(v.within(0.01));
    EXPECT_TRUE(v.within(0.05));
    EXPECT_EQ(v.farthestBtoA.line, 2u);
    EXPECT_NEAR((v.farthestBtoA.point - geometry::Vec3(10, 0.05, 0)).norm(), 0.0, 1e-6);
}

// An arc and the polyline through it 0.002 mm inside measure that far apart, from either side.
TEST(Verify, AnArcAgainstItsChordsWithinAThousandthOfTheTolerance)
{
    std::string chords = "G0 X10 Y0 Z0\nG1 F300\n";
    const int n = 90;
    const double r = 10.0, half = std::acos(1.0 - 0.002 / r); // sagitta 0.002 mm
    for (int k = 1; k * 2 * half <= M_PI / 2 + 1e-12 && k <= n; ++k) {
        char line[96];
        std::snprintf(line, sizeof line, "X%.9f Y%.9f\n", r * std::cos(2 * half * k), r * std::sin(2 * half * k));
        chords += line;
    }
    const gcode::Program poly = read(chords);
    const geometry::Vec3 end = poly.motions.back().end;
    char arc[128];
    std::snprintf(arc, sizeof arc, "G0 X10 Y0 Z0\nG3 X%.9f Y%.9f I-10 J0 F300\n", end.x(), end.y());
    const pipeline::VerifyResult v = pipeline::comparePaths(read(arc), poly, 0.01);
    EXPECT_NEAR(v.aToB, 0.002, 0.01 / 1000);
    EXPECT_LE(v.bToA, 0.002 + 0.01 / 1000);
}

// Beyond 8 × the tolerance the search stops: the figure is that radius, marked capped.
TEST(Verify, FarPathsAreCappedAtEightTolerances)
{
    const pipeline::VerifyResult v =
        pipeline::comparePaths(read("G0 X0 Y0 Z0\nG1 X10 F300\n"), read("G0 X0 Y5 Z0\nG1 X10 F300\n"), 0.01);
    EXPECT_TRUE(v.capped);
    EXPECT_NEAR(v.maxDistance(), 0.08, 1e-12);
    EXPECT_FALSE(v.within(0.01));
}
