#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"

#include <gtest/gtest.h>

#include <string>

using namespace sp;
using fitting::SegmentType;

namespace {
fitting::FittedPath fitText(const std::string& text, fitting::FitOptions o = {})
{
    auto program = gcode::readProgram(text, {});
    EXPECT_TRUE(program.ok());
    auto path = fitting::fitProgram(*program, machine::MachineProfile{}, o);
    EXPECT_TRUE(path.ok());
    return *path;
}

// Points along a gentle arc, as G1 lines at F600.
std::string arcMoves(int from, int to, double z = 0.0)
{
    std::string s;
    for (int i = from; i <= to; ++i) {
        const double a = 0.02 * i;
        s += "G1 X" + std::to_string(20.0 * std::sin(a)) + " Y" + std::to_string(20.0 - 20.0 * std::cos(a)) +
             " Z" + std::to_string(z) + "\n";
    }
    return s;
}
} // namespace

// The runs of a program (§3.1's groups): G1 moves in a row at one feed, ended by any other
// block (a comment line, a modal line), a feed change or another motion; rapids and the rest
// are carried over as they are, and the segments chain end to start in program order.
TEST(FitProgram, RunsEndAtOtherBlocksAndFeedChanges)
{
    const std::string one = "G21 G90\nG0 X1 Y1 Z5\nF600\n" + arcMoves(1, 40) + "M2\n";
    const fitting::FittedPath a = fitText(one);
    EXPECT_EQ(a.stats.runs, 1u);
    const std::string comment = "G21 G90\nG0 X1 Y1 Z5\nF600\n" + arcMoves(1, 20) + "(half way)\n" + arcMoves(21, 40) + "M2\n";
    EXPECT_EQ(fitText(comment).stats.runs, 2u);
    const std::string feed = "G21 G90\nG0 X1 Y1 Z5\nF600\n" + arcMoves(1, 20) + "F300\n" + arcMoves(21, 40) + "M2\n";
    EXPECT_EQ(fitText(feed).stats.runs, 2u);
    // The rapid is a segment of its own, before the fitted ones; the segments chain.
    ASSERT_GE(a.segments.size(), 2u);
    EXPECT_TRUE(a.segments.front().rapid);
    for (std::size_t i = 1; i < a.segments.size(); ++i)
        EXPECT_NEAR((a.segments[i].start - a.segments[i - 1].end).norm(), 0.0, 1e-9) << i;
    EXPECT_EQ(a.segments.back().lastMotion + 1, 41u); // every motion covered: the rapid and 40 G1
    EXPECT_EQ(a.stats.points, 41u);
}

// A G1 with other words (here an A axis) and a program's own arc are not fitted: each is a
// segment of its own, as written.
TEST(FitProgram, MotionsThatAreNotPlainG1AreCarriedOver)
{
    const std::string text = "G21 G90\nG0 X1 Y1 Z5\nF600\nG1 X5 Y0 Z0 A10\nG2 X15 Y0 I5 J0\n" + arcMoves(1, 5) + "M2\n";
    const fitting::FittedPath p = fitText(text);
    ASSERT_GE(p.segments.size(), 3u);
    EXPECT_EQ(p.segments[1].type, SegmentType::Line);
    EXPECT_EQ(p.segments[1].run, -1);
    EXPECT_EQ(p.segments[2].type, SegmentType::Arc);
    EXPECT_EQ(p.stats.unfittedG01, 1u);
}
