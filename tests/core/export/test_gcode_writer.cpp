// The G-code writer (gcode_writer.cpp) as every dialect uses it: blocks kept in order, modal
// G1 restored, inch programs, the program's decimals, comments, the reader's round trip.
#include "tests/core/export/export_test.h"
#include "tests/tools/program_generator.h"

#include <gtest/gtest.h>

using namespace sp;
using namespace sp::test;

TEST(GcodeWriter, EveryOtherBlockIsKeptInOrder)
{
    for (GcodeDialect d : {GcodeDialect::Fanuc, GcodeDialect::LinuxCnc, GcodeDialect::G01}) {
        const Exported e = exportProgram(arcProgram(false), d);
        std::size_t at = 0;
        for (std::size_t b = 0; b < e.program.blocks.size(); ++b) {
            const auto& blk = e.program.blocks[b];
            if (blk.kind != gcode::BlockKind::Other && blk.kind != gcode::BlockKind::Comment)
                continue;
            const std::string text(e.program.blockText(b));
            while (at < e.lines.size() && e.lines[at] != text)
                ++at;
            ASSERT_LT(at, e.lines.size()) << "missing or out of order: " << text;
        }
        EXPECT_NE(e.out.text.find("(test header)"), std::string::npos);
        EXPECT_EQ(e.lines[0], "%") << "the header comment goes after % and the O number";
        EXPECT_EQ(e.lines[1], "O0042 (TEST)");
        EXPECT_EQ(e.lines[2], "(test header)");
    }
}

TEST(GcodeWriter, ModalG1IsRestoredAfterASpline)
{
    const Exported e = exportProgram(arcProgram(false), GcodeDialect::Fanuc);
    // "X0 Y0" after the comment relies on modal G1: a G1 line must precede it.
    std::size_t finish = 0;
    while (finish < e.lines.size() && e.lines[finish] != "(finish)")
        ++finish;
    ASSERT_LT(finish + 1, e.lines.size());
    EXPECT_EQ(e.lines[finish + 1], "G1");
    EXPECT_EQ(e.lines[finish + 2], "X0 Y0");
}

TEST(GcodeWriter, InchProgramsAreWrittenInInch)
{
    const Exported mm = exportProgram(arcProgram(false), GcodeDialect::G01);
    const Exported in = exportProgram(arcProgram(true), GcodeDialect::G01);
    double maxX = 0.0;
    for (const auto& l : in.lines)
        if (l.rfind("G1 X", 0) == 0)
            maxX = std::max(maxX, wordsOf(l).at('X'));
    EXPECT_NEAR(maxX, 0.8, 1e-4) << "0.8 inch, not 20.32 mm";
    // 5 decimals in inch, 4 in mm (the defaults).
    const Exported in5 = exportProgram("G20 G90\nG0 X0 Y0 Z0\nG1 X0.12345 Y0.5 F10\nX0.2 Y0.6\n", GcodeDialect::G01);
    EXPECT_NE(in5.out.text.find("X0.12345 "), std::string::npos) << in5.out.text;
    // A coordinate with more than six decimals of its own is rounded to the default four.
    const Exported mm4 = exportProgram("G21 G90\nG0 X0 Y0 Z0\nG1 X0.1234567 Y0.5 F10\nX0.2 Y0.6\n", GcodeDialect::G01);
    EXPECT_NE(mm4.out.text.find("X0.1235 "), std::string::npos) << mm4.out.text;
    EXPECT_NE(mm4.out.text.find(" F10\n"), std::string::npos) << "feed in the program's units per minute";
    (void)mm;
}

// Where no precision is asked for, the program's own points keep the decimals the program
// writes (up to six), so a line through them is the program's own line; a point the fit made
// is rounded to the default decimals whatever digits it happens to have.
TEST(GcodeWriter, ProgramPointsKeepTheirOwnDecimals)
{
    auto read = [](const std::string& text) {
        auto p = gcode::readProgram(text, {});
        EXPECT_TRUE(p.ok());
        return std::move(p).value();
    };
    EXPECT_EQ(exporting::ownDecimals(read("G21 G90\nG1 X1.5 Y2.25 F100\nX3 Y1\n")), 2);
    EXPECT_EQ(exporting::ownDecimals(read("G21 G90\nG1 X1.123456 Y2 F100\nX3 Y1.5\n")), 6);
    EXPECT_EQ(exporting::ownDecimals(read("G20 G90\nG1 X0.12345 Y2 F10\n")), 5) << "in the program's units";
    EXPECT_EQ(exporting::ownDecimals(read("G21 G90\nG1 X1.12 F100\nG92 X0.5\nG1 X2.125\n")), 3)
        << "less the G92 offset, as written";
    EXPECT_EQ(exporting::ownDecimals(read("G21 G90\nG1 X1.12345678 Y1 F100\n")), 0) << "past six: none kept";

    const Exported six = exportProgram("G21 G90\nG0 X0 Y0 Z0\nG1 X0.123456 Y0.5 F10\nX0.2 Y0.654321\n", GcodeDialect::G01);
    EXPECT_NE(six.out.text.find("X0.123456 Y0.5 "), std::string::npos) << six.out.text;
    EXPECT_NE(six.out.text.find("X0.2 Y0.654321 "), std::string::npos) << six.out.text;
    const gcode::Program sixProgram = read("G21 G90\nG1 X0.123456 Y0.5 F10\n");
    const geometry::Vec3 p(0.123456, 0.5, 0.0), q(0.1234567, 0.5, 0.0);
    EXPECT_EQ(exporting::asWritten(sixProgram, 1, p, -1, 6).x(), 0.123456);
    EXPECT_NEAR(exporting::asWritten(sixProgram, 1, p, 4, 6).x(), 0.1235, 1e-12) << "a precision asked for is kept";
    EXPECT_NEAR(exporting::asWritten(sixProgram, 1, q, -1, 6).x(), 0.1235, 1e-12);

    // A 3-decimal sampled arc: the spline's control points (midpoints and the like, exact at
    // five or six decimals at times) are written with four.
    std::string t = "G21 G90 G17\nG0 X10 Y0 Z1\nG1 Z0 F300\n";
    for (int i = 1; i <= 90; ++i) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "G1 X%.3f Y%.3f\n", 10.0 * std::cos(i * 0.0349), 10.0 * std::sin(i * 0.0349));
        t += buf;
    }
    const Exported fanuc = exportProgram(t, GcodeDialect::Fanuc);
    std::size_t numbers = 0;
    for (const std::string& l : fanuc.lines) {
        if (l.empty() || l[0] == '(')
            continue;
        for (std::size_t i = 0; i < l.size(); ++i)
            if (l[i] == '.') {
                std::size_t d = 0;
                while (i + 1 + d < l.size() && std::isdigit(static_cast<unsigned char>(l[i + 1 + d])))
                    ++d;
                EXPECT_LE(d, 4u) << l;
                ++numbers;
            }
    }
    EXPECT_GT(fanuc.out.blocksBy.spline, 0u);
    EXPECT_GT(numbers, 10u);
}

TEST(GcodeWriter, RoundTripThroughTheReaderKeepsTheGeometry)
{
    // Fit, export, read back: the splines come back as G06.2 curves / G5.1 spans within the
    // written precision, and the whole path stays within the tolerance of the original.
    std::string flat = arcProgram(false);
    for (std::size_t p = flat.find(" Z-"); p != std::string::npos; p = flat.find(" Z-"))
        flat.erase(p, flat.find('\n', p) - p);
    for (GcodeDialect d : {GcodeDialect::Fanuc, GcodeDialect::LinuxCnc}) {
        for (int variant = 0; variant < 2; ++variant) {
            const std::string text = variant == 0 ? arcProgram(false) : flat;
            const Exported e = exportProgram(text, d);
            auto back = gcode::readProgram(e.out.text, {});
            ASSERT_TRUE(back.ok()) << (back.ok() ? "" : back.error().diagnostics.front().format()) << "\n"
                                   << e.out.text;
            std::size_t splineMotions = 0;
            for (const auto& m : back->motions)
                splineMotions += m.type == gcode::MotionType::Nurbs || m.type == gcode::MotionType::Quadratic;
            if (d == GcodeDialect::Fanuc || variant == 1) {
                EXPECT_GT(splineMotions, 0u);
            }
            // The fit left room for the 4-decimal rounding; the tolerance holds two-sided.
            const auto v = pipeline::comparePaths(e.program, *back, 0.01 + 1e-9);
            EXPECT_LE(v.maxDistance(), 0.01 + 1e-9);
            // The end of the motion is the same point.
            EXPECT_LT((back->motions.back().end - e.program.motions.back().end).norm(), 1e-4);
        }
    }
}

TEST(GcodeReader, SplineBlocksAndTheirErrors)
{
    auto ok = gcode::readProgram("G1 X0 Y0 F100\nG5.1 X2 Y0 I1 J1\nG0 Z1\n", {});
    ASSERT_TRUE(ok.ok());
    ASSERT_EQ(ok->motions[1].type, gcode::MotionType::Quadratic);
    EXPECT_NEAR(ok->splines[0].controlPoints[1].y(), 1.0, 1e-12);
    struct Case {
        const char* text;
        const char* message;
    } cases[] = {
        {"G1 X0 F100\nG5.1 X2 Y0 I1\n", "both I and J"},
        {"G1 X0 F100\nG5.1 X2 Y0 Z1 I1 J1\n", "no Z"},
        {"G1 X0 F100\nG06.2 P1 K0 X0 Y0 Z0\n", "order P must be an integer from 2 to 10"},
        {"G1 X0 F100\nG06.2 P11 K0 X0 Y0 Z0\n", "order P must be an integer from 2 to 10"},
        {"G1 X0 F100\nG06.2 P3 K0 X0 Y0 Z0 R0\n", "weight R must be positive"},
        {"G1 X0 F100\nG06.2 P3 K0 X0 Y0 Z0\nK0 X1 Y1 Z0\nK1\nK1\nK1\n", "needs at least 3 control points"},
        {"G1 X0 F100\nG06.2 P3 K0 X0 Y0 Z0\nK0 X1 Y1 Z0\nK1 X2 Y0 Z0\nK1\nK1\nK1\n", "not clamped"},
        {"G1 X0 F100\nG06.2 P2 K0 X0 Y0 Z0\nK0 X1 Y1 Z0\nK1 X1 Y1 Z0\nK1 X1 Y1 Z0\nK1 X2 Y0 Z0\nK2\nK2\n",
         "no knot may repeat more than 2 times"},
        {"G1 X0 F100\nG06.2 P2 K0 X0 Y0 Z0\nK0 X1 Y1 Z0\nK1 X3 Y1 Z0\nK1 X4 Y0 Z0\nK2\nK2\n", "jumps"},
        {"G1 X0 F100\nG06.2 P3 K0 X0 Y0 Z0\nK0 X1 Y1 Z0\nG1 X5\nK0 X2 Y0 Z0\nK1\nK1\nK1\n", "inside an unfinished G06.2"},
        {"G1 X0 F100\nG06.2 P3 K0 X5 Y0 Z0\n", "current position"},
        {"G1 X0 F100\nG06.2 P3 K0 X0 Y0 Z0\nK0 X1 Y1 Z0\nK0 X2 Y0 Z0\nK2\nK2\n", "ends inside"},
        {"G1 X0 F100\nG06.2 P3 K1 X0 Y0 Z0\nK0 X1 Y1 Z0\n", "must not decrease"},
    };
    for (const auto& c : cases) {
        auto r = gcode::readProgram(c.text, {});
        ASSERT_FALSE(r.ok()) << c.text;
        EXPECT_NE(r.error().diagnostics.front().message.find(c.message), std::string::npos)
            << c.text << " -> " << r.error().diagnostics.front().format();
    }
}

#include "core/pipeline/verify.h"

// LinuxCNC runs a G5.1 as a biarc between the end tangents the words give; where they are
// parallel (a straight span: lines joined to a spline by corner blends) the biarc is 0/0 and
// LinuxCNC's motion controller drops the move or stops with a limit error. Such spans are lines.
// A span that runs out along a line and back (the fit makes one where a G1 reverses) is
// straight, but not its chord: LinuxCNC gets a G1 to where it turns back and one to its end.
// Comments on the G1 lines of a fitted run are kept in every format, in order, on lines of
// their own before the element that replaces them (g01: on the line written for theirs); a
// comment LinuxCNC acts on, (MSG,…), ends the run: its block is written as it is.
// The header comment neither ends the block (`;` on Fanuc, a comment on printers) nor itself.
TEST(GcodeWriter, TheHeaderCommentHasNoSemicolonOrParenthesis)
{
    gcode::Program p = std::move(gcode::readProgram("G21 G90\nG0 X0 Y0 Z0\nG1 X1 F100\n", {}).value());
    const fitting::FittedPath path = std::move(fitting::fitProgram(p, machine::MachineProfile{}, {}).value());
    exporting::GcodeWriteOptions go;
    go.headerComment = "a; b (c) d";
    const std::string text = exporting::writeGcode(p, path, go).text;
    EXPECT_EQ(text.rfind("(a, b [c] d)\n", 0), 0u) << text;
}

TEST(GcodeWriter, EveryCommentIsKeptInOrder)
{
    std::string t = "G21 G90\nG0 X20 Y0 Z0\nG1 Z-1 F500 (plunge)\n";
    const std::map<int, std::string> comments = {
        {10, "(ten)"}, {50, "; fifty"}, {60, "(MSG, halfway)"}, {90, "(ninety) (again)"}};
    for (int k = 1; k <= 120; ++k) {
        char buf[64];
        const double a = k * 3.14159265358979 / 120.0;
        std::snprintf(buf, sizeof buf, "G1 X%.4f Y%.4f", 20.0 * std::cos(a), 20.0 * std::sin(a));
        t += buf + (comments.count(k) ? " " + comments.at(k) : std::string()) + "\n";
    }
    t += "M2\n";
    for (GcodeDialect d : {GcodeDialect::Fanuc, GcodeDialect::LinuxCnc, GcodeDialect::G01}) {
        const Exported e = exportProgram(t, d);
        std::size_t at = 0;
        for (const char* c : {"(plunge)", "(ten)", "; fifty", "(MSG, halfway)", "(ninety) (again)"}) {
            const std::size_t p = e.out.text.find(c, at);
            ASSERT_NE(p, std::string::npos) << c << " after offset " << at << "\n" << e.out.text;
            at = p + 1;
        }
        // As written; in Fanuc IS-B at its 3 decimals, the most the control takes.
        const char* msg = d == GcodeDialect::Fanuc ? "\nG1 X0. Y20. (MSG, halfway)\n"
                                                   : "\nG1 X0.0000 Y20.0000 (MSG, halfway)\n";
        EXPECT_NE(e.out.text.find(msg), std::string::npos) << "the MSG block as written\n" << e.out.text;
        if (d != GcodeDialect::G01) {
            EXPECT_LT(e.out.motionBlocks, 40u) << "the run is still fitted on both sides of the MSG\n" << e.out.text;
        }
    }
}

// A program that moves through coordinate systems (G10, G54–G59.3, G52, G92, G53, G28) is
// written with its offset blocks as they were and every position in the system in force
// there: read back, it moves where the original moves, in every G-code format.
TEST(GcodeWriter, PositionsAreWrittenInTheCoordinateSystemInForce)
{
    for (unsigned seed = 1; seed <= 12; ++seed) {
        const std::string text = testgen::makeOffsetProgram(seed);
        for (OutputFormat f : {pipeline::formatOf(GcodeDialect::Fanuc), pipeline::formatOf(GcodeDialect::LinuxCnc),
                               pipeline::formatOf(GcodeDialect::G01), pipeline::formatOf(GcodeDialect::Siemens)}) {
            SCOPED_TRACE(std::to_string(seed) + " " + pipeline::outputFormatName(f));
            const Export e = exportAs(text, f);
            EXPECT_EQ(count(e.out.text, "G10 L"), count(text, "G10 L"));
            EXPECT_EQ(count(e.out.text, "G92"), count(text, "G92"));
            readsBackWithin(e);
        }
    }
}

// A program of M98 subprograms is written as it ran (the calls flattened, as O-word calls are):
// no M98 or M99 is left to call again, and read back it moves where the original moves.
TEST(GcodeWriter, SubprogramCallsAreWrittenAsTheyRan)
{
    for (unsigned seed = 1; seed <= 8; ++seed) {
        const std::string text = testgen::makeSubprogramProgram(seed);
        for (OutputFormat f : {pipeline::formatOf(GcodeDialect::Fanuc), pipeline::formatOf(GcodeDialect::LinuxCnc),
                               pipeline::formatOf(GcodeDialect::G01)}) {
            SCOPED_TRACE(std::to_string(seed) + " " + pipeline::outputFormatName(f));
            const Export e = exportAs(text, f);
            EXPECT_EQ(count(e.out.text, "M98"), 0u) << e.out.text;
            EXPECT_EQ(count(e.out.text, "M99"), 0u) << e.out.text;
            readsBackWithin(e);
        }
    }
}
