#include "core/gcode/reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sp::gcode;

namespace {

Program readOk(const std::string& text)
{
    ReadOptions o;
    o.fileName = "t.ngc";
    auto r = readProgram(text, o);
    if (!r.ok()) {
        std::string all;
        for (const auto& d : r.error().diagnostics)
            all += d.format() + "\n";
        ADD_FAILURE() << "unexpected read error for:\n" << text << "\n" << all;
        return Program{};
    }
    return std::move(r).value();
}

void expectNear(const Vec3& a, const Vec3& b, double tol = 1e-9)
{
    EXPECT_NEAR(a.x(), b.x(), tol);
    EXPECT_NEAR(a.y(), b.y(), tol);
    EXPECT_NEAR(a.z(), b.z(), tol);
}

} // namespace

TEST(GcodeReader, WordsWithAndWithoutSpacesLowerCaseAndG01)
{
    const Program p = readOk("N40G90\ng01 x1 y2 z3 f600\nG1X23.68Z-17.336\nG1 X  0.0238 Y  0.0918\n");
    ASSERT_EQ(p.motions.size(), 3u);
    expectNear(p.motions[0].end, Vec3(1, 2, 3));
    expectNear(p.motions[1].end, Vec3(23.68, 2, -17.336));
    expectNear(p.motions[2].end, Vec3(0.0238, 0.0918, -17.336));
    EXPECT_NEAR(p.motions[0].feed, 10.0, 1e-12); // 600 mm/min = 10 mm/s
    EXPECT_EQ(p.motions[1].type, MotionType::Linear);
    EXPECT_EQ(p.blocks[0].kind, BlockKind::Other);
    EXPECT_EQ(p.blocks[1].motion, 0);
    EXPECT_EQ(p.motionLine(2), 4u);
    EXPECT_EQ(p.blockText(2), "G1X23.68Z-17.336");
}

TEST(GcodeReader, ModalMotionWithoutGWord)
{
    const Program p = readOk("G1 X1 F100\nY2\nX3 Z-1\nG0 Z5\nX0\n");
    ASSERT_EQ(p.motions.size(), 5u);
    EXPECT_EQ(p.motions[1].type, MotionType::Linear);
    EXPECT_EQ(p.motions[2].type, MotionType::Linear);
    EXPECT_EQ(p.motions[4].type, MotionType::Rapid);
    expectNear(p.motions[2].end, Vec3(3, 2, -1));
    expectNear(p.motions[4].end, Vec3(0, 2, 5));
}

TEST(GcodeReader, CommentsPercentProgramNumberBlockDelete)
{
    const Program p = readOk("%\nO1000 (NAME)\n(header comment)\n; semicolon comment\n"
                             "G1 X1 F100 (inline) ; trailing\n/G1 X2\n\n%\n");
    ASSERT_EQ(p.blocks.size(), 8u);
    EXPECT_EQ(p.blocks[0].kind, BlockKind::Other);
    EXPECT_EQ(p.blocks[1].kind, BlockKind::Other);
    EXPECT_EQ(p.blocks[2].kind, BlockKind::Comment);
    EXPECT_EQ(p.blocks[3].kind, BlockKind::Comment);
    EXPECT_EQ(p.blocks[4].kind, BlockKind::Motion);
    EXPECT_TRUE(p.blocks[4].flags & kHasComment);
    EXPECT_EQ(p.blocks[5].kind, BlockKind::Motion);
    EXPECT_TRUE(p.blocks[5].flags & kBlockDelete);
    EXPECT_TRUE(p.blocks[5].flags & kExtraWords) << "a block-delete block is never fitted";
    EXPECT_EQ(p.blocks[6].kind, BlockKind::Empty);
    EXPECT_EQ(p.blocks[7].kind, BlockKind::Other);
}

TEST(GcodeReader, InchProgramsAreConvertedOnce)
{
    const Program p = readOk("G20 F6\nG1 X1 Y0.5 Z-0.01\n");
    ASSERT_EQ(p.motions.size(), 1u);
    expectNear(p.motions[0].end, Vec3(25.4, 12.7, -0.254));
    EXPECT_NEAR(p.motions[0].feed, 6.0 * 25.4 / 60.0, 1e-12);
    EXPECT_EQ(p.units, Units::Inch);
}

// LinuxCNC runs nothing after M2 or M30, nor after the % that closes a program opened with %:
// those lines are kept as blocks, unread, and named in a warning.
// Signs bind to the value after them, so each nests a call: 50,000 of them are an error at
// the sign past the bound, not a stack overflow; a few are read as arithmetic.
TEST(GcodeReader, ManySignsAreAnErrorNotACrash)
{
    const Program p = readOk("G0 X0 Y0 Z1\nG1 X--1 Y+-+-2 Z-+-.5 F100\n");
    expectNear(p.motions[1].end, Vec3(1, 2, 0.5));
    ReadOptions o;
    o.fileName = "signs.ngc";
    auto r = readProgram("G0 X0 Y0 Z1\nG1 X" + std::string(50000, '-') + "1 F100\n", o);
    ASSERT_FALSE(r.ok());
    const auto& d = r.error().diagnostics.front();
    EXPECT_EQ(d.line, 2u);
    EXPECT_NE(d.message.find("signs nested too deeply"), std::string::npos) << d.format();
}

// A UTF-8 byte order mark before the first line is not part of the program; columns are
// counted without it.
TEST(GcodeReader, AByteOrderMarkIsSkipped)
{
    const Program p = readOk("\xEF\xBB\xBFG21 G90\nG0 X1 Y2 Z3\n");
    expectNear(p.motions[0].end, Vec3(1, 2, 3));
    EXPECT_EQ(p.blockText(0), "G21 G90");
    auto r = readProgram("\xEF\xBB\xBFG21 !\n", {});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().diagnostics.front().column, 5u);
}

TEST(GcodeReader, NothingIsReadAfterTheProgramEnds)
{
    const Program p = readOk("%\nG0 X0 Y0 Z1\nG1 X10 F100\n%\nG1 X100 Y100\n(after)\n");
    ASSERT_EQ(p.motions.size(), 2u);
    ASSERT_EQ(p.blocks.size(), 6u);
    EXPECT_EQ(p.blocks[4].kind, BlockKind::Other);
    EXPECT_EQ(p.blockText(4), "G1 X100 Y100");
    EXPECT_EQ(p.blocks[4].motion, -1);
    ASSERT_EQ(p.warnings.size(), 1u);
    EXPECT_EQ(p.warnings[0].line, 5u);
    EXPECT_NE(p.warnings[0].message.find("1 line after the program's end at line 4"), std::string::npos)
        << p.warnings[0].message << ": the comment after it is kept, not counted";
    EXPECT_EQ(p.blocks[5].kind, BlockKind::Comment);
    const Program q = readOk("G0 X0 Y0 Z1\nG1 X10 F100\nM30\nG1 X100 Y100\n");
    EXPECT_EQ(q.motions.size(), 2u);
    EXPECT_EQ(q.blocks.size(), 4u);
    const Program r = readOk("G0 X0 Y0 Z1\n%\nG1 X10 F100\n");
    EXPECT_EQ(r.motions.size(), 2u) << "a % that opens nothing ends nothing";
}

TEST(GcodeReader, IncrementalAndG92)
{
    const Program p = readOk("G1 X1 Y1 F100\nG91\nX1\nX1 Y-1\nG90\nG92 X0 Y0\nG1 X1\n");
    ASSERT_EQ(p.motions.size(), 4u);
    expectNear(p.motions[1].end, Vec3(2, 1, 0));
    expectNear(p.motions[2].end, Vec3(3, 0, 0));
    // After G92 X0 Y0 at (3, 0), program X1 is position 4.
    expectNear(p.motions[3].end, Vec3(4, 0, 0));
    ASSERT_EQ(p.offsetChanges.size(), 1u);
    expectNear(p.offsetChanges[0].offset, Vec3(3, 0, 0));
}

TEST(GcodeReader, ArcsInAllPlanesWithIjkAndR)
{
    const Program p = readOk("G17 G1 X10 Y0 F100\nG3 X0 Y10 I-10 J0\n"
                             "G18 G2 X10 Z-10 I10 K0\n"
                             "G19 G0 Y0 Z0\nG2 Y10 Z0 R5\n"
                             "G17 G3 X0 Y10 Z-3 I-5 J0 P2\n");
    ASSERT_EQ(p.arcs.size(), 4u);
    expectNear(p.arcs[0].center, Vec3(0, 0, 0));
    EXPECT_EQ(p.motions[1].type, MotionType::ArcCCW);
    EXPECT_EQ(p.arcs[1].plane, Plane::ZX);
    expectNear(p.arcs[1].center, Vec3(10, 10, 0)); // start (0,10,0) + I10 K0
    EXPECT_EQ(p.arcs[2].plane, Plane::YZ);
    // R5 between (y,z) = (0,0) and (10,0): a half circle, center at y = 5.
    expectNear(p.arcs[2].center, Vec3(10, 5, 0), 1e-9);
    EXPECT_EQ(p.arcs[3].extraTurns, 1u);
    expectNear(p.motions.back().end, Vec3(0, 10, -3)); // helical
    expectNear(p.arcs[3].center, Vec3(5, 10, 0));
}

TEST(GcodeReader, AbsoluteArcCentersG901)
{
    const Program p = readOk("G90.1 G1 X10 Y0 F100\nG3 X0 Y10 I0 J0\n");
    ASSERT_EQ(p.arcs.size(), 1u);
    expectNear(p.arcs[0].center, Vec3(0, 0, 0));
}

TEST(GcodeReader, ParametersAndExpressions)
{
    const Program p = readOk("#<xscale> = 2.0\n#1 = 3\n#<_g> = [#1 * 2]\n"
                             "G1 X[#<xscale>*53.] Y[#1 + 1] Z-[#<_g>/4] F[100*2]\n"
                             "#2=[ATAN[1]/[1]]\nG1 X#2\n#1=5 X#1\n");
    ASSERT_EQ(p.motions.size(), 3u);
    expectNear(p.motions[0].end, Vec3(106, 4, -1.5));
    EXPECT_NEAR(p.motions[0].feed, 200.0 / 60.0, 1e-12);
    EXPECT_NEAR(p.motions[1].end.x(), 45.0, 1e-12);
    // Assignments take effect after the line: X#1 still reads 3 on the line that sets #1=5.
    EXPECT_NEAR(p.motions[2].end.x(), 3.0, 1e-12);
}

TEST(GcodeReader, PassthroughBlocksAreKeptInOrder)
{
    const std::string text = "T1 M6\nG43 H1\nS15000 M3\nG54\nG64 P0.01\nG4 P1.5\nG28\n"
                             "G1 X1 E0.5 F100\nM201 X500 Y500 Z100 E5000\nM84 X Y E\nM30\n";
    const Program p = readOk(text);
    ASSERT_EQ(p.blocks.size(), 11u);
    for (int i : {0, 1, 2, 3, 4, 5, 8, 9, 10})
        EXPECT_EQ(p.blocks[static_cast<std::size_t>(i)].kind, BlockKind::Other) << "line " << i + 1;
    EXPECT_EQ(p.blocks[7].kind, BlockKind::Motion);
    EXPECT_TRUE(p.blocks[7].flags & kExtraWords) << "E makes the block one we keep as it is";
    EXPECT_EQ(p.blockText(1), "G43 H1");
    EXPECT_EQ(p.motions.back().end.x(), 1.0);
}

TEST(GcodeReader, ZeroLengthAndNoMotion)
{
    const Program empty = readOk("");
    EXPECT_TRUE(empty.motions.empty());
    const Program comments = readOk("(nothing)\n%\n");
    EXPECT_TRUE(comments.motions.empty());
    const Program p = readOk("G1 X1 F100\nX1\nX1\n");
    const ProgramStats s = computeStats(p);
    EXPECT_EQ(s.g01Segments, 1u);
    EXPECT_EQ(s.zeroLengthG01, 2u);
    EXPECT_EQ(s.motionBlocks, 1u);
}

TEST(GcodeReader, CrlfLineEndings)
{
    const Program p = readOk("G1 X1 F100\r\nY2\r\n");
    ASSERT_EQ(p.motions.size(), 2u);
    EXPECT_EQ(p.blockText(0), "G1 X1 F100");
}

struct ErrorCase {
    const char* text;
    std::uint32_t line;
    std::uint32_t column;
    const char* message;
};

// Shown in test names and failure messages instead of the struct's bytes.
void PrintTo(const ErrorCase& c, std::ostream* os) { *os << '"' << c.message << '"'; }

class GcodeReaderErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(GcodeReaderErrors, ReportsLineColumnAndReason)
{
    const ErrorCase& c = GetParam();
    ReadOptions o;
    o.fileName = "bad.ngc";
    auto r = readProgram(c.text, o);
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_EQ(r.error().code, sp::util::ErrorCode::BadInput);
    ASSERT_FALSE(r.error().diagnostics.empty());
    const auto& d = r.error().diagnostics.front();
    EXPECT_EQ(d.file, "bad.ngc");
    EXPECT_EQ(d.line, c.line) << d.format();
    EXPECT_EQ(d.column, c.column) << d.format();
    EXPECT_NE(d.message.find(c.message), std::string::npos) << d.format();
}

INSTANTIATE_TEST_SUITE_P(
    Cases, GcodeReaderErrors,
    ::testing::Values(
        ErrorCase{"G1 X1 F100\nG1 X\n", 2, 4, "missing value after 'X'"},
        // A feed move without a feed rate, or at F0, as LinuxCNC's interpreter refuses it.
        ErrorCase{"G0 X0 Y0 Z1\nG1 X10\n", 2, 4, "Cannot do g1 with zero feed rate"},
        ErrorCase{"G0 X0 Y0 Z1\nG1 X10 F0\n", 2, 8, "Cannot do g1 with zero feed rate"},
        ErrorCase{"G1 X1 F100\nG1 F0\n", 2, 4, "Cannot do g1 with zero feed rate"},
        ErrorCase{"G0 X0 Y0\nG2 X10 I5 J0\n", 2, 4, "Cannot make arc with zero feed rate"},
        ErrorCase{"G0 X0 Y0 Z1\nG81 X1 Y1 Z-1 R0.5\n", 2, 1, "Cannot feed with zero feed rate"},
        ErrorCase{"G1 X1 ! F100\n", 1, 7, "unexpected character '!'"},
        ErrorCase{"G1 X1 @2 ^30 F100\n", 1, 7, "polar coordinates and X or Y"},
        ErrorCase{"G1 X1 X2 F100\n", 1, 7, "appears twice"},
        ErrorCase{"X1\n", 1, 1, "without a motion mode"},
        ErrorCase{"G0 G1 X1\n", 1, 4, "two motion codes"},
        ErrorCase{"G17 G18 G0 X1\n", 1, 5, "modal group 2 on one line (G17 and G18)"},
        ErrorCase{"G4 P1 G92 X0\n", 1, 7, "modal group 0"},
        ErrorCase{"G0 X1\nG61 G64 X2\n", 2, 5, "modal group 13"},
        ErrorCase{"G0 X1 M3 M5\n", 1, 10, "two M codes of one modal group on one line (M3 and M5)"},
        ErrorCase{"G1 X1 (open comment\n", 1, 7, "not closed"},
        ErrorCase{"G1 X[1+2 F100\n", 1, 10, "expected ']'"},
        ErrorCase{"G1 X[1/0] F100\n", 1, 7, "division by zero"},
        ErrorCase{"G1 X#<nope> F100\n", 1, 5, "#<NOPE> is not defined"},
        ErrorCase{"G1 X1.2.3\n", 1, 8, "two decimal points"},
        ErrorCase{"G88 X1 Y1 Z-1 R1 P1\n", 1, 1, "G88"},
        ErrorCase{"G7.5 X1\n", 1, 1, "unknown G code G7.5"},
        ErrorCase{"G1 X0 Y0 F100\nG2 X10 Y0 I3 J0\n", 2, 11, "radius to end of arc"},
        ErrorCase{"G1 X0 Y0 F100\nG2 X10 Y0 R2\n", 2, 11, "too small to reach the end point"},
        ErrorCase{"G1 X0 Y0 F100\nG2 X20 Y2 I10 J0\n", 2, 11, "radius to end of arc"},
        ErrorCase{"G1 X0 Y0 F100\nG2 X20003 Y0 I10000 J0\n", 2, 14, "radius to end of arc"},
        ErrorCase{"G1 X0 Y0 F100\nG2 R5\n", 2, 1, "arc without end point"},
        ErrorCase{"G1 X0 Y0 F100\nG2 X0 Y0 R5\n", 2, 10, "end point equal to start point"},
        ErrorCase{"O100 sub\n", 1, 1, "o100 is not closed"},
        ErrorCase{"G1 X1 F100\nO100 endsub\n", 2, 1, "closes nothing open"},
        ErrorCase{"G1 X1 F100\no<nope> call\n", 2, 1, "subroutine o<nope> is not defined"},
        ErrorCase{"G1 X1 F100\nG38.2 Z-1\n", 2, 1, "probing"},
        ErrorCase{"G1 X1 F100\nG7\n", 2, 1, "lathe diameter"},
        ErrorCase{"G1 X1 F-5\n", 1, 7, "negative feed"},
        ErrorCase{"G1 X1 F100\nG93 X2\n", 2, 1, "inverse-time"},
        ErrorCase{"G1 X SQRT[-1] F1\n", 1, 6, "SQRT of a negative"},
        // Numbers out of any machine's range, where they are written (they overflowed lengths).
        ErrorCase{"G1 X1e300 F100\nG1 X0\n", 1, 6, "exponent"},
        ErrorCase{"G21\nG1 X[10**300] F100\n", 2, 4, "beyond any machine's range"},
        ErrorCase{"G1 X1 Y2000000 F100\n", 1, 7, "Y2e+06 is beyond"},
        ErrorCase{"G1 X1 F1e9\n", 1, 9, "exponent"},
        ErrorCase{"G1 X1 F100000000\n", 1, 7, "F1e+08 is beyond"},
        ErrorCase{"G2 X1 Y0 I0 J0 R1e7\n", 1, 18, "exponent"}),
    [](const ::testing::TestParamInfo<ErrorCase>& info) { return "Case" + std::to_string(info.index); });

TEST(GcodeReader, CollectsSeveralErrorsBeforeGivingUp)
{
    ReadOptions o;
    o.maxErrors = 3;
    auto r = readProgram("G1 X\nG1 Y\nG1 Z\nG1 X\nG1 Y\n", o);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().diagnostics.size(), 3u);
    EXPECT_EQ(r.error().diagnostics[2].line, 3u);
}

TEST(GcodeReader, GarbageNeverCrashes)
{
    std::mt19937 rng(12345);
    const std::string alphabet = "GXYZIJKRFNM0123456789.-+[]#<>()=;/ %\n\tEOSABC*";
    for (int round = 0; round < 3000; ++round) {
        std::string text;
        const int len = static_cast<int>(rng() % 80);
        for (int i = 0; i < len; ++i)
            text += alphabet[rng() % alphabet.size()];
        auto r = readProgram(text, {});
        if (!r.ok()) {
            for (const auto& d : r.error().diagnostics) {
                EXPECT_GE(d.line, 1u) << text;
                EXPECT_FALSE(d.message.empty()) << text;
            }
        } else {
            for (const auto& m : r->motions)
                EXPECT_TRUE(m.end.allFinite()) << text;
        }
    }
}

TEST(GcodeReader, BinaryFileIsRejected)
{
    std::string text = "G1 X1\n";
    text += '\0';
    auto r = readProgram(text, {});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().diagnostics.front().line, 2u);
}

TEST(GcodeReader, DeepNestingIsAnErrorNotAStackOverflow)
{
    std::string expr(5000, '[');
    expr = "G1 X" + expr + "1" + std::string(5000, ']') + " F1\n";
    auto r = readProgram(expr, {});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().diagnostics.front().message.find("nested too deeply"), std::string::npos);
}

TEST(GcodeReader, ExactDecimalParsing)
{
    // The fast path must round like strtod.
    const char* numbers[] = {"0.1", "123.456", "-17.336", "0.000001", "99999.9999", "1.", ".5",
                             "123456.78901234567890125", "0.000000000000000000001234567"};
    for (const char* n : numbers) {
        const Program p = readOk(std::string("G1 X") + n + " F1\n");
        ASSERT_EQ(p.motions.size(), 1u);
        EXPECT_EQ(p.motions[0].end.x(), std::strtod(n, nullptr)) << n;
    }
}

TEST(Reader, ParameterNumbersBeyondIntAndHugeTurnCountsAreErrors)
{
    // Found by fuzzing: #100000000000000000000000600 was cast to int (undefined behaviour).
    for (const char* text : {"#100000000000000000000000600 = 1\n", "G1 X#100000000000000000000\n",
                             "G2 X1 Y0 I0.5 J0 P100000000000000000000\n",
                             "G06.2 P10000000000000000000000 K0 X0 Y0\n"}) {
        auto p = sp::gcode::readProgram(text, {});
        EXPECT_FALSE(p.ok()) << text;
    }
}

TEST(Reader, DwellsAreReadInSeconds)
{
    // P (RS274/NGC, LinuxCNC) and X (Fanuc's seconds form) and S (printer firmware): seconds.
    auto p = sp::gcode::readProgram("G21 G90\nG1 X10 F600\nG4 P1.5\nG04 X2\nG4 S0.25\nG1 X0\n", {});
    ASSERT_TRUE(p.ok()) << p.error().message;
    ASSERT_EQ(p->dwells.size(), 3u);
    EXPECT_EQ(p->dwells[0].block, 2u);
    EXPECT_DOUBLE_EQ(sp::gcode::computeStats(*p).dwellSeconds, 3.75);
    EXPECT_EQ(p->motions.size(), 2u) << "G04 X is a time, not a move";
    EXPECT_FALSE(sp::gcode::readProgram("G4 P-1\n", {}).ok());
}

// Arcs as LinuxCNC's interpreter reads them (interp_arc.cc): a centre-format arc whose end radius
// differs from its start radius is a spiral unless the difference exceeds 100 times the spiral
// tolerance (2·0.01·√2 mm, 2·0.001·√2 in by default), or both that tolerance and 0.1 % of the
// radius; without axis words it is a full circle, P turns.
TEST(GcodeReader, ArcsFollowLinuxCncsRules)
{
    struct Case {
        const char* text;
        double r0, r1; // [mm]
        double sweep;  // [rad]
    };
    constexpr double kPi = 3.14159265358979323846;
    const Case cases[] = {
        // A real inch program's arc, refused before: 0.002286 mm apart (0.00009 in).
        {"G20 G90 G18\nG1 X0 Z0 F10\nG3 X1 Z0.00009 I0.5 K0\n", 0.5 * 25.4, std::hypot(0.5, 0.00009) * 25.4, 0.0},
        // 0.05 mm on a 100 mm radius: more than the tolerance but 0.05 % of the radius.
        {"G21 G90 G17\nG1 X0 Y0 F100\nG2 X200.05 Y0 I100 J0\n", 100.0, 100.05, 0.0},
        {"G21 G90 G17\nG1 X0 Y0 F100\nG2 I5 J0\n", 5.0, 5.0, -2.0 * kPi},
        {"G21 G90 G17\nG1 X0 Y0 F100\nG3 I0 J-5 P3\n", 5.0, 5.0, 6.0 * kPi},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        auto r = readProgram(c.text, {});
        ASSERT_TRUE(r.ok()) << r.error().diagnostics.front().format();
        const auto& m = r->motions.back();
        ASSERT_TRUE(m.type == MotionType::ArcCW || m.type == MotionType::ArcCCW);
        const auto g = arcGeometry(r->arcs[static_cast<std::size_t>(m.arc)], r->motionStart(r->motions.size() - 1),
                                   m.end, m.type == MotionType::ArcCW);
        EXPECT_NEAR(g.r0, c.r0, 1e-9);
        EXPECT_NEAR(g.r1, c.r1, 1e-9);
        if (c.sweep != 0.0) {
            EXPECT_NEAR(g.sweep, c.sweep, 1e-12);
        }
        // The spiral ends exactly where it was programmed.
        const auto& arc = r->arcs[static_cast<std::size_t>(m.arc)];
        EXPECT_LT((arcPoint(arc, g, r->motionStart(r->motions.size() - 1), m.end, 1.0) - m.end).norm(), 1e-9);
    }
    // The tolerance comes from the machine (ReadOptions::machine): tighter, the 0.05 mm spiral is refused.
    ReadOptions tight;
    tight.machine.arcSpiralToleranceMm = 0.0004; // 100 times that is below 0.05 mm
    EXPECT_FALSE(readProgram("G21 G90 G17\nG1 X0 Y0 F100\nG2 X200.05 Y0 I100 J0\n", tight).ok());
}
