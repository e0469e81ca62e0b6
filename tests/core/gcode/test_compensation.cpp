// Cutter radius compensation (core/gcode/reader_compensation.cpp, reader_compensated_blocks.cpp):
// the compensated path on shapes worked out by hand, LinuxCNC's refusals, the export of the
// compensated path without G41/G42, and the program left to the controller. The differential
// test against rs274 on generated contours is in test_conformance.cpp.
#include "core/gcode/reader.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/render_output.h"
#include "core/pipeline/verify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using sp::gcode::MotionType;
using sp::gcode::Program;
using sp::gcode::ReadOptions;

ReadOptions withTools()
{
    ReadOptions o;
    o.tools.diameters[1] = 2.0;
    o.tools.diameters[2] = 30.0;
    return o;
}

Program read(const std::string& text, const ReadOptions& options = withTools())
{
    auto p = sp::gcode::readProgram(text, options);
    EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.error().diagnostics.front().format());
    return p.ok() ? std::move(p).value() : Program{};
}

void expectAt(const Program& p, std::size_t i, MotionType type, double x, double y)
{
    ASSERT_LT(i, p.motions.size());
    EXPECT_EQ(p.motions[i].type, type) << "motion " << i;
    EXPECT_NEAR(p.motions[i].end.x(), x, 1e-9) << "motion " << i;
    EXPECT_NEAR(p.motions[i].end.y(), y, 1e-9) << "motion " << i;
}

const char* kCorner = "G21 G90 F100\nG0 X-10 Y0 Z0\n%s G1 X0 Y0\nG1 X10 Y0\nG1 X10 Y10\nG40 G1 X20 Y10\nM2\n";

std::string corner(const char* comp)
{
    char buf[256];
    std::snprintf(buf, sizeof buf, kCorner, comp);
    return buf;
}

} // namespace

// Tool on the right of a left turn: outside the corner, which gets an arc about the programmed
// corner; the entry move ends one radius beside its end, the exit runs from the tool's place.
TEST(CutterCompensation, AnOutsideCornerGetsAnArcAboutTheProgrammedCorner)
{
    const Program p = read(corner("G42 D1"));
    ASSERT_EQ(p.motions.size(), 6u);
    expectAt(p, 1, MotionType::Linear, 0.0, -1.0);
    expectAt(p, 2, MotionType::Linear, 10.0, -1.0);
    expectAt(p, 3, MotionType::ArcCCW, 11.0, 0.0);
    EXPECT_NEAR(p.arcs[static_cast<std::size_t>(p.motions[3].arc)].center.x(), 10.0, 1e-12);
    EXPECT_NEAR(p.arcs[static_cast<std::size_t>(p.motions[3].arc)].center.y(), 0.0, 1e-12);
    EXPECT_EQ(p.motions[3].block, p.motions[4].block) << "the corner's arc belongs to the move after it";
    expectAt(p, 4, MotionType::Linear, 11.0, 10.0);
    expectAt(p, 5, MotionType::Linear, 20.0, 10.0);
    EXPECT_EQ(p.compensatedMoves, 4u);
}

// Tool on the left of the same turn: inside the corner, the first line ends where the two
// offset lines meet (its end moved back once the next move is known).
TEST(CutterCompensation, AnInsideCornerEndsWhereTheOffsetLinesMeet)
{
    const Program p = read(corner("G41.1 D2"));
    ASSERT_EQ(p.motions.size(), 5u);
    expectAt(p, 1, MotionType::Linear, 0.0, 1.0);
    expectAt(p, 2, MotionType::Linear, 9.0, 1.0);
    expectAt(p, 3, MotionType::Linear, 9.0, 10.0);
    expectAt(p, 4, MotionType::Linear, 20.0, 10.0);
}

// An arc with the tool outside it: the same centre, the radius one tool radius larger. The line
// before it turns into it towards the tool (an inside corner): the line ends where it meets the
// arc's offset circle, x = 5 − √(6² − 1²) on y = 1 (rs274 prints −0.9161).
TEST(CutterCompensation, AnArcKeepsItsCentreAndGrowsByTheRadiusOutside)
{
    const Program p = read("G21 G90 F100\nG0 X-10 Y0\nG41 D1 G1 X0 Y0\nG2 X10 Y0 I5 J0\nG40 G1 X20 Y-5\nM2\n");
    ASSERT_EQ(p.motions.size(), 4u);
    expectAt(p, 1, MotionType::Linear, 5.0 - std::sqrt(35.0), 1.0);
    // Left of a clockwise arc is outside it: the end one radius out from the centre (5, 0).
    expectAt(p, 2, MotionType::ArcCW, 11.0, 0.0);
    EXPECT_NEAR(p.arcs[static_cast<std::size_t>(p.motions[2].arc)].center.x(), 5.0, 1e-12);
}

// What LinuxCNC refuses, with its message at the line: a tool too large for an inside corner
// (a gouge), an entry move shorter than the radius, a tool change and a canned cycle under
// compensation, an arc right after G40, compensation in G19, a tool not in the table.
TEST(CutterCompensation, RefusesWhatLinuxCncRefuses)
{
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"G21 F100\nG0 X-40 Y0\nG41 D2 G1 X0 Y0\nG1 X10 Y0\nG1 X10 Y5\nG1 X0 Y5\nM2\n",
         "Straight feed in concave corner cannot be reached by the tool without gouging"},
        {"G21 F100\nG0 X0 Y0\nG41 D1 G1 X0.5 Y0\nM2\n",
         "Length of cutter compensation entry move is not greater than the tool radius"},
        {"G21 F100\nG0 X-10 Y0\nG41 D1 G1 X0 Y0\nT1 M6\nM2\n", "Cannot change tools with cutter radius compensation on"},
        {"G21 F100\nG0 X-10 Y0\nG41 D1 G1 X0 Y0\nG81 X5 Y5 Z-1 R1\nM2\n",
         "Cannot use canned cycles with cutter compensation on"},
        {"G21 F100\nG0 X-10 Y0\nG41 D1 G1 X0 Y0\nG1 X5\nG40\nG2 X6 Y1 I0 J1\nM2\n",
         "The move just after exiting cutter compensation mode must be straight, not an arc"},
        {"G21 F100\nG19\nG41 D1\nM2\n", "Cutter radius compensation allowed only in XY, XZ planes"},
        {"G21 F100\nG41 D7\nM2\n", "Requested tool 7 not found in the tool table"},
    };
    for (const auto& [text, message] : cases) {
        auto p = sp::gcode::readProgram(text, withTools());
        ASSERT_FALSE(p.ok()) << text;
        EXPECT_EQ(p.error().diagnostics.front().message, message) << text;
    }
}

// G10 L1 P R gives a tool of the table its radius from there on (as rs274 reads it: the line
// one radius of 2 beside the programmed one); a tool the table does not hold is refused.
TEST(CutterCompensation, G10L1SetsTheRadiusOfATool)
{
    const Program p = read("G21 F100\nG0 X-10 Y0\nG10 L1 P1 R2\nG41 D1 G1 X0 Y0\nG1 X10 Y0\nG40 G1 X20 Y-5\nM2\n");
    ASSERT_EQ(p.motions.size(), 4u);
    expectAt(p, 1, MotionType::Linear, 0.0, 2.0);
    expectAt(p, 2, MotionType::Linear, 10.0, 2.0);
    auto bad = sp::gcode::readProgram("G21 F100\nG10 L1 P9 R1\nM2\n", withTools());
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().diagnostics.front().message, "Requested tool 9 not found in the tool table");
}

// Without a tool table (or with --keep-compensation) the controller compensates: the moves
// are read as programmed, and counted.
TEST(CutterCompensation, WithoutATableTheProgrammedPathIsKeptForTheController)
{
    for (const bool keep : {false, true}) {
        ReadOptions o = keep ? withTools() : ReadOptions{};
        o.keepCompensation = keep;
        const Program p = read(corner("G42 D1"), o);
        ASSERT_EQ(p.motions.size(), 5u);
        expectAt(p, 1, MotionType::Linear, 0.0, 0.0);
        expectAt(p, 3, MotionType::Linear, 10.0, 10.0);
        EXPECT_EQ(p.compensatedMoves, 3u);
        EXPECT_TRUE(p.evaluatedBlocks.empty());
    }
}

namespace {

std::string exportText(const std::string& program, sp::pipeline::OutputFormat f, bool keep)
{
    sp::pipeline::PipelineOptions base;
    base.tools = withTools().tools;
    base.keepCompensation = keep;
    const auto options = sp::pipeline::optionsForExport(base, f, -1);
    auto p = sp::gcode::readProgram(program, options.readOptions());
    EXPECT_TRUE(p.ok());
    auto r = sp::pipeline::runPipelineOnProgram(std::move(p).value(), options, nullptr, nullptr);
    EXPECT_TRUE(r.ok());
    return sp::pipeline::renderOutput(r.value(), options, f, -1).text;
}

} // namespace

// The export writes the compensated path, without G41/G42 and D (no controller runs a curve
// block under them), and reads back, with no tool table, to the same path; kept for the
// controller, it is written as read.
TEST(CutterCompensation, TheExportWritesTheCompensatedPathWithoutG41OrG42)
{
    const std::string program = corner("G42 D1") + std::string();
    for (const auto f : {sp::pipeline::OutputFormat::Fanuc, sp::pipeline::OutputFormat::LinuxCnc,
                         sp::pipeline::OutputFormat::G01}) {
        const std::string text = exportText(program, f, false);
        EXPECT_EQ(text.find("G42"), std::string::npos) << text;
        EXPECT_EQ(text.find("G40"), std::string::npos) << text;
        EXPECT_EQ(text.find(" D1"), std::string::npos) << text;
        // The corner's arc ends at X11 Y0, written with its point: a Fanuc control reads X11 as
        // 11 least increments.
        EXPECT_NE(text.find(" X11. Y0."), std::string::npos) << text;
        auto back = sp::gcode::readProgram(text, {});
        ASSERT_TRUE(back.ok()) << text;
        const Program compensated = read(program);
        const auto v = sp::pipeline::comparePaths(compensated, *back, 0.001);
        EXPECT_TRUE(v.within(0.001)) << text;
        EXPECT_EQ(back->compensatedMoves, 0u);
        const std::string kept = exportText(program, f, true);
        EXPECT_NE(kept.find("G42 D1"), std::string::npos) << kept;
    }
}
