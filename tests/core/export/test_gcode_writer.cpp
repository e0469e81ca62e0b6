#include "core/export/gcode_writer.h"
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

using namespace sp;
using exporting::GcodeDialect;

namespace {

std::string arcProgram(bool inch)
{
    // A finely sampled arc, written as G01, between a header and a footer of other blocks.
    std::string t = "%\nO0042 (TEST)\n";
    t += inch ? "G20 G90 G17\n" : "G21 G90 G17\n";
    t += "T1 M6\nS10000 M3\nG0 X0 Y0 Z1\nG1 Z0 F300\n";
    const double r = inch ? 0.4 : 10.0;
    for (int i = 1; i <= 120; ++i) {
        const double a = i * 3.14159265358979 / 120.0;
        char buf[96];
        std::snprintf(buf, sizeof buf, "%sX%.4f Y%.4f Z%.4f\n", i == 1 ? "G1 " : "", r - r * std::cos(a),
                      r * std::sin(a), -0.001 * i * (inch ? 0.04 : 1.0));
        t += buf;
    }
    t += "(finish)\nX0 Y0\nG0 Z1\nM5\nM30\n%\n";
    return t;
}

struct Exported {
    gcode::Program program;
    fitting::FittedPath path;
    exporting::GcodeWriteResult out;
    std::vector<std::string> lines;
};

Exported exportProgram(const std::string& text, GcodeDialect dialect)
{
    Exported e;
    auto p = gcode::readProgram(text, {});
    EXPECT_TRUE(p.ok());
    e.program = std::move(p).value();
    fitting::FitOptions fo;
    fo.tolerance = 0.0099; // room for the 4-decimal rounding of the output, as the pipeline leaves
    fo.arcs = false;       // the spline writers' tests; arcs have theirs in test_arc_chain.cpp
    e.path = std::move(fitting::fitProgram(e.program, machine::MachineProfile{}, fo).value());
    exporting::GcodeWriteOptions go;
    go.dialect = dialect;
    go.headerComment = "test header";
    e.out = exporting::writeGcode(e.program, e.path, go);
    std::istringstream in(e.out.text);
    for (std::string l; std::getline(in, l);)
        e.lines.push_back(l);
    return e;
}

std::map<char, double> wordsOf(const std::string& line)
{
    std::map<char, double> w;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (c >= 'A' && c <= 'Z') {
            std::size_t used = 0;
            const double v = std::stod(line.substr(i + 1), &used);
            w[c] = v;
            i += used;
        }
    }
    return w;
}

} // namespace

TEST(GcodeWriter, FanucCurvesFollowTheG062Rules)
{
    const Exported e = exportProgram(arcProgram(false), GcodeDialect::Fanuc);
    ASSERT_GT(e.path.stats.splines, 0u);
    std::size_t curves = 0;
    for (std::size_t i = 0; i < e.lines.size(); ++i) {
        if (e.lines[i].rfind("G06.2", 0) != 0)
            continue;
        ++curves;
        EXPECT_NE(e.lines[i].find(" P3 "), std::string::npos) << "order 3 in the first block";
        const auto first = wordsOf(e.lines[i].substr(5));
        ASSERT_TRUE(first.count('X') && first.count('Y') && first.count('Z')) << "every axis first";
        // The first control point is the current position: the previous line's end point.
        std::size_t prev = i;
        while (prev > 0 && wordsOf(e.lines[prev - 1]).count('X') == 0)
            --prev;
        ASSERT_GT(prev, 0u);
        const auto before = wordsOf(e.lines[prev - 1]);
        if (before.count('Y')) {
            EXPECT_NEAR(first.at('X'), before.at('X'), 1e-9);
            EXPECT_NEAR(first.at('Y'), before.at('Y'), 1e-9);
        }
        std::vector<double> knots{first.at('K')};
        std::size_t controlPoints = 1;
        std::size_t j = i + 1;
        for (; j < e.lines.size() && e.lines[j][0] == 'K'; ++j) {
            const auto w = wordsOf(e.lines[j]);
            knots.push_back(w.at('K'));
            if (w.count('X'))
                ++controlPoints;
        }
        EXPECT_EQ(knots.size(), controlPoints + 3);
        EXPECT_EQ(knots[0], knots[1]);
        EXPECT_EQ(knots[1], knots[2]);
        const std::size_t n = knots.size();
        EXPECT_EQ(knots[n - 1], knots[n - 2]);
        EXPECT_EQ(knots[n - 2], knots[n - 3]);
        for (std::size_t k = 1; k < n; ++k)
            EXPECT_GE(knots[k], knots[k - 1]);
        std::map<double, int> count;
        for (double k : knots)
            EXPECT_LE(++count[k], 3) << "no knot value more than P times";
        // The three closing blocks carry a knot only.
        for (std::size_t k = j - 3; k < j; ++k)
            EXPECT_EQ(wordsOf(e.lines[k]).size(), 1u) << e.lines[k];
    }
    EXPECT_GE(curves, 1u);
    EXPECT_LE(curves, e.path.stats.splines) << "a run becomes one curve when that is shorter";
}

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

// The g01 format writes every plain G1 in absolute words; inside incremental code (G91) it
// asks for G90 before them and for the program's G91 again before the next block written as it
// was (an arc here), so that the export moves where the program moves.
TEST(GcodeWriter, G01InIncrementalCodeMovesWhereTheProgramMoves)
{
    const std::string text = "G21 G90 G17\nG0 X0 Y0 Z0\nG91\nG0 X2 Y1 Z1\nG1 X1 Y0 F100\n(between)\nG1 X1 Y1\nG2 X1 Y-1 I1 J0\n"
                             "G1 X-0.5 Y0.25\nG1 X0.25 Y0.125\nG90\nG1 X0 Y0\nG91\nG1 X0.5\nM2\n";
    const Exported e = exportProgram(text, GcodeDialect::G01);
    auto back = gcode::readProgram(e.out.text, {});
    ASSERT_TRUE(back.ok());
    ASSERT_EQ(back->motions.size(), e.program.motions.size()) << e.out.text;
    for (std::size_t i = 0; i < e.program.motions.size(); ++i)
        EXPECT_LT((back->motions[i].end - e.program.motions[i].end).norm(), 1e-9) << "motion " << i << "\n"
                                                                                    << e.out.text;
    // One G90 for the two absolute lines together, not one per line.
    EXPECT_NE(e.out.text.find("G91\nG2 X1 Y-1 I1 J0\nG90\nG1 X4.5 Y1.25 Z1.\nG1 X4.75 Y1.375 Z1.\nG90\n"), std::string::npos)
        << e.out.text;
}

TEST(GcodeWriter, LinuxCncKeepsG1WhereASplineMovesInZ)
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

TEST(GcodeWriter, LinuxCncKeepsASpanThatTurnsBackAlongALine)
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

TEST(GcodeWriter, LinuxCncWritesNoG51WithParallelTangents)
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
TEST(GcodeWriter, LinuxCncAsksForThePlannedPathControl)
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
