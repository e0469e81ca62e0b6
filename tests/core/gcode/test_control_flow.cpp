// O-word control flow, canned cycles and spindle-synchronised motion as LinuxCNC's interpreter
// runs them. The conformance test compares whole programs with rs274; these cases pin down one
// rule each, with the numbers worked out by hand.
#include "core/export/gcode_writer.h"
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"
#include "tests/core/temp_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace sp;
using gcode::MotionType;
using gcode::Program;
using gcode::ReadOptions;

namespace {

Program readOk(const std::string& text, ReadOptions o = {})
{
    auto r = gcode::readProgram(text, o);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().diagnostics.empty() ? r.error().message
                                                                          : r.error().diagnostics.front().format());
    return r.ok() ? std::move(r).value() : Program{};
}

/// The first diagnostic of a program that must not read.
util::Diagnostic readError(const std::string& text, ReadOptions o = {})
{
    o.fileName = "p.ngc";
    auto r = gcode::readProgram(text, o);
    EXPECT_FALSE(r.ok()) << text;
    if (r.ok() || r.error().diagnostics.empty())
        return {};
    return r.error().diagnostics.front();
}

/// The source line (1-based) of motion `i`.
std::uint32_t lineOf(const Program& p, std::size_t i) { return p.blocks[p.motions[i].block].line; }

} // namespace

TEST(ControlFlow, SubroutinesTakeArgumentsAndEachMoveKeepsItsSourceLine)
{
    const Program p = readOk("o<sq> sub\n"           // 1
                             "G1 X#1 Y0 F100\n"      // 2
                             "G1 X#1 Y#1\n"          // 3
                             "o<sq> endsub\n"        // 4
                             "G0 X0 Y0\n"            // 5
                             "o<sq> call [2]\n"      // 6
                             "o<SQ> call [3]\n"      // 7: names are not case sensitive
                             "M2\n");
    ASSERT_EQ(p.motions.size(), 5u);
    const double x[] = {0, 2, 2, 3, 3}, y[] = {0, 0, 2, 0, 3};
    const std::uint32_t line[] = {5, 2, 3, 2, 3};
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_DOUBLE_EQ(p.motions[i].end.x(), x[i]) << i;
        EXPECT_DOUBLE_EQ(p.motions[i].end.y(), y[i]) << i;
        EXPECT_EQ(lineOf(p, i), line[i]) << "the move points at the line in the subroutine body";
    }
    EXPECT_TRUE(p.flattened);
}

TEST(ControlFlow, ParametersAreLocalToTheCallAndReturnValuesReachTheCaller)
{
    const Program p = readOk("#1 = 7\n"
                             "#<_global> = 1\n"
                             "o<f> sub\n"
                             "#<local> = [#1 * 2]\n"
                             "#<_global> = [#<_global> + 1]\n"
                             "o<f> return [#<local>]\n"
                             "o<f> endsub\n"
                             "o<f> call [3]\n"
                             "G1 X#<_value> Y#1 Z#<_global> F100\n"
                             "M2\n");
    ASSERT_EQ(p.motions.size(), 1u);
    EXPECT_DOUBLE_EQ(p.motions[0].end.x(), 6.0) << "return [#<local>] sets #<_value>";
    EXPECT_DOUBLE_EQ(p.motions[0].end.y(), 7.0) << "#1 is the caller's again after the call";
    EXPECT_DOUBLE_EQ(p.motions[0].end.z(), 2.0) << "a global (#<_name>) keeps what the call wrote";
    // A local named parameter of the subroutine is gone after it.
    const auto d = readError("o<f> sub\n#<local> = 1\no<f> endsub\no<f> call\nG1 X#<local> F100\n");
    EXPECT_EQ(d.line, 5u);
    EXPECT_NE(d.message.find("#<LOCAL> is not defined"), std::string::npos) << d.format();
}

TEST(ControlFlow, StateParametersTellWhereTheToolIsAndAreReadOnly)
{
    // #<_x> and #5420-#5422 are the position in program coordinates and units; the modes too.
    const Program p = readOk("G20 G90 G0 X1 Y2 Z3\nG1 X[#<_x> + 1] Y#5421 Z[#<_z> * #<_imperial>] F10\n"
                             "G21 G1 X[#<_x>] Y[#<_metric> + #<_absolute> + #<_feed>]\n");
    ASSERT_EQ(p.motions.size(), 3u);
    EXPECT_NEAR(p.motions[1].end.x(), 2 * 25.4, 1e-9);
    EXPECT_NEAR(p.motions[1].end.y(), 2 * 25.4, 1e-9);
    EXPECT_NEAR(p.motions[1].end.z(), 3 * 25.4, 1e-9);
    // The line's expressions are read before its G21 acts (rs274 agrees): #<_x> is still 2 (in),
    // #<_metric> still 0, and the 2 is then in mm.
    EXPECT_NEAR(p.motions[2].end.x(), 2.0, 1e-9);
    EXPECT_NEAR(p.motions[2].end.y(), 0 + 1 + 10, 1e-9);
    const auto d = readError("G0 X1\n#<_x> = 5\n");
    EXPECT_EQ(d.line, 2u);
    EXPECT_NE(d.message.find("read-only"), std::string::npos) << d.format();
}

TEST(ControlFlow, BranchesAndLoops)
{
    // if / elseif / else picks one branch; while with break and continue; do-while runs its body
    // once even when the condition is false; repeat; numbered labels compare as numbers.
    const Program p = readOk("#1 = 2\n"
                             "o10 if [#1 EQ 1]\n"
                             "G1 X1 F100\n"
                             "o10 elseif [#1 EQ 2]\n"
                             "G1 X2 F100\n"
                             "o10 else\n"
                             "G1 X3 F100\n"
                             "o010 endif\n"
                             "#2 = 0\n"
                             "o20 while [#2 LT 10]\n"
                             "#2 = [#2 + 1]\n"
                             "o30 if [#2 EQ 2]\n"
                             "o20 continue\n"
                             "o30 endif\n"
                             "o40 if [#2 EQ 4]\n"
                             "o20 break\n"
                             "o40 endif\n"
                             "G1 Y#2\n"
                             "o20 endwhile\n"
                             "o50 do\n"
                             "G1 Z-1\n"
                             "o50 while [0]\n"
                             "o60 repeat [3]\n"
                             "G91 G1 X1\n"
                             "o60 endrepeat\n"
                             "M2\n");
    std::vector<double> ys;
    for (const auto& m : p.motions)
        ys.push_back(m.end.y());
    ASSERT_EQ(p.motions.size(), 1u + 2u + 1u + 3u);
    EXPECT_DOUBLE_EQ(p.motions[0].end.x(), 2.0);
    EXPECT_DOUBLE_EQ(p.motions[1].end.y(), 1.0);
    EXPECT_DOUBLE_EQ(p.motions[2].end.y(), 3.0) << "2 was skipped by continue, 4 ended the loop";
    EXPECT_DOUBLE_EQ(p.motions[3].end.z(), -1.0);
    EXPECT_DOUBLE_EQ(p.motions.back().end.x(), 5.0) << "three incremental steps of 1 from X2";
}

TEST(ControlFlow, BreakAndContinueOutliveTheirLoopAsInLinuxCnc)
{
    // LinuxCNC's interpreter keeps a flag for break that only the end of a do-while clears: after
    // a break out of a while, the next do-while runs its body once, whatever its condition (rs274
    // prints X1, then Y1, then Z5 for this program). The controller runs it so; so does the reading.
    const Program p = readOk("G21 G90 G0 X0 Y0 Z0\nF100\n#1 = 0\n"
                             "o1 while [#1 LT 3]\n#1 = [#1 + 1]\no2 if [#1 EQ 2]\no1 break\no2 endif\nG1 X#1\n"
                             "o1 endwhile\n"
                             "#2 = 0\no3 do\n#2 = [#2 + 1]\nG1 Y#2\no3 while [#2 LT 3]\nG1 Z5\nM2\n");
    ASSERT_EQ(p.motions.size(), 4u);
    EXPECT_DOUBLE_EQ(p.motions[1].end.x(), 1.0);
    EXPECT_DOUBLE_EQ(p.motions[2].end.y(), 1.0) << "the do-while ran once";
    EXPECT_DOUBLE_EQ(p.motions[3].end.z(), 5.0);
    // Without the break, the do-while runs three times.
    const Program q = readOk("G21 G90 G0 X0 Y0 Z0\nF100\n#2 = 0\no3 do\n#2 = [#2 + 1]\nG1 Y#2\n"
                             "o3 while [#2 LT 3]\nM2\n");
    EXPECT_EQ(q.motions.size(), 4u);
    // A break or continue names a while or do loop; LinuxCNC refuses one for a repeat.
    EXPECT_NE(readError("o1 repeat [2]\no1 break\no1 endrepeat\n").message.find("while or do"), std::string::npos);
}

TEST(ControlFlow, AnEndlessLoopIsAnErrorAtItsLineNotAHang)
{
    ReadOptions o;
    o.maxExecutedLines = 10000;
    const auto d = readError("G1 X0 F100\no1 while [1]\nG1 X1\nG1 X0\no1 endwhile\n", o);
    EXPECT_GE(d.line, 2u);
    EXPECT_LE(d.line, 5u);
    EXPECT_NE(d.message.find("10000"), std::string::npos) << d.format();
    // Unbounded recursion stops at the call depth LinuxCNC allows.
    const auto r = readError("o<r> sub\no<r> call\no<r> endsub\no<r> call\n");
    EXPECT_EQ(r.line, 2u) << r.format();
}

TEST(ControlFlow, AnErrorInALoopBodyNamesTheBodyLine)
{
    const auto d = readError("#1 = 0\n"
                             "o1 while [#1 LT 5]\n"
                             "G1 X[1/[#1-2]] F100\n"
                             "#1 = [#1+1]\n"
                             "o1 endwhile\n");
    EXPECT_EQ(d.line, 3u);
    EXPECT_NE(d.message.find("division by zero"), std::string::npos) << d.format();
}

TEST(ControlFlow, ProgramEndInsideALoopStopsTheProgram)
{
    const Program p = readOk("o1 repeat [5]\nG91 G1 X1 F100\nM2\no1 endrepeat\nG90 G1 X100\n");
    ASSERT_EQ(p.motions.size(), 1u);
    EXPECT_DOUBLE_EQ(p.motions[0].end.x(), 1.0);
}

TEST(ControlFlow, SubroutineFilesAreFoundNextToTheProgram)
{
    const fs::path dir = sp::testing::processTempPath("subfiles");
    fs::create_directories(dir);
    std::ofstream(dir / "corner.ngc") << "o<corner> sub\nG1 X#1 Y#2 F100\no<corner> endsub\n";
    std::ofstream(dir / "main.ngc") << "G0 X0 Y0\no<corner> call [4] [5]\nM2\n";
    auto p = gcode::readProgramFile((dir / "main.ngc").string());
    ASSERT_TRUE(p.ok()) << p.error().message;
    ASSERT_EQ(p->motions.size(), 2u);
    EXPECT_DOUBLE_EQ(p->motions[1].end.x(), 4.0);
    EXPECT_DOUBLE_EQ(p->motions[1].end.y(), 5.0);
    // Without the file the call is an error naming the subroutine.
    fs::remove(dir / "corner.ngc");
    auto missing = gcode::readProgramFile((dir / "main.ngc").string());
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().diagnostics.front().message.find("o<corner>"), std::string::npos);
    fs::remove_all(dir);
}

TEST(ControlFlow, TheExportWritesTheLinesThatRanWithoutStatements)
{
    // A loop of three moves: the G-code written runs the same moves with no O-words left, and
    // each evaluated parameter is written as the number it had on that pass.
    const std::string text = "G21 G90\nG0 X0 Y0 Z0\n#1 = 0\no1 while [#1 LT 3]\n#1 = [#1 + 1]\n"
                             "G1 X[#1 * 10] Y[#1 * #1] F600\no1 endwhile\nM2\n";
    const Program p = readOk(text);
    ASSERT_EQ(p.motions.size(), 4u);
    fitting::FitOptions fo;
    fo.tolerance = 0.01;
    auto path = fitting::fitProgram(p, machine::MachineProfile{}, fo);
    ASSERT_TRUE(path.ok());
    exporting::GcodeWriteOptions go;
    go.dialect = exporting::GcodeDialect::LinuxCnc;
    const auto out = exporting::writeGcode(p, *path, go);
    EXPECT_EQ(out.text.find("o1"), std::string::npos) << out.text;
    EXPECT_EQ(out.text.find("O1"), std::string::npos) << out.text;
    EXPECT_EQ(out.text.find('#'), std::string::npos) << out.text;
    const Program back = readOk(out.text);
    ASSERT_EQ(back.motions.size(), p.motions.size()) << out.text;
    for (std::size_t i = 0; i < p.motions.size(); ++i)
        EXPECT_LT((back.motions[i].end - p.motions[i].end).norm(), 1e-4) << i;
}

TEST(CannedCycles, DrillingExpandsIntoItsMovesWithG98AndG99)
{
    // G81 from Z5: across at 5, down to R1, feed to Z-2, back to R (G99) or to 5 (G98).
    const Program p = readOk("G21 G90 G0 X0 Y0 Z5\nG99 G81 X10 Y0 R1 Z-2 F100\nX20\nG98 X30\nG80\n");
    std::vector<std::array<double, 3>> want = {{0, 0, 5},  {10, 0, 5}, {10, 0, 1}, {10, 0, -2}, {10, 0, 1},
                                               {20, 0, 1}, {20, 0, -2}, {20, 0, 1},
                                               {30, 0, 5}, {30, 0, 1}, {30, 0, -2}, {30, 0, 5}};
    ASSERT_EQ(p.motions.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i)
        for (int a = 0; a < 3; ++a)
            EXPECT_NEAR(p.motions[i].end[a], want[i][static_cast<std::size_t>(a)], 1e-12) << i << " axis " << a;
    EXPECT_EQ(p.motions[3].type, MotionType::Linear);
    EXPECT_EQ(p.motions[4].type, MotionType::Rapid);
    EXPECT_TRUE(p.blocks[p.motions[1].block].flags & gcode::kExtraWords) << "a cycle block is kept as written";
}

TEST(CannedCycles, IncrementalRepeatsAndPecks)
{
    // G91 L3: R is from the start level (5 − 4 = 1), Z from R (1 − 3 = −2); X steps 10 each time.
    const Program p = readOk("G21 G90 G0 X0 Y0 Z5\nG91 G99 G81 X10 R-4 Z-3 L3 F100\n");
    ASSERT_EQ(p.motions.size(), 1u + 3u * 3u + 1u);
    EXPECT_DOUBLE_EQ(p.motions.back().end.x(), 30.0);
    EXPECT_DOUBLE_EQ(p.motions.back().end.z(), 1.0);
    // G83 (after the G0): across, then pecks by Q, back to R after each and down again to
    // just above the depth reached (0.254 mm), the last to Z, back to R.
    const Program q = readOk("G21 G90 G0 X0 Y0 Z1\nG83 R1 Z-2.5 Q1 F100\n");
    std::vector<double> z;
    for (const auto& m : q.motions)
        z.push_back(m.end.z());
    const std::vector<double> want = {1, 1, 0, 1, 0.254, -1, 1, -0.746, -2, 1, -1.746, -2.5, 1};
    ASSERT_EQ(z.size(), want.size());
    for (std::size_t i = 0; i < z.size(); ++i)
        EXPECT_NEAR(z[i], want[i], 1e-12) << i;
    EXPECT_NE(readError("G0 Z5\nG81 X1 R1 Z-1 L0 F100\n").message.find("from 1"), std::string::npos);
}

TEST(CannedCycles, APeckTooSmallForTheHoleIsAnErrorAtItsColumnNotAHang)
{
    // Found by fuzz_gcode: 3 mm in pecks of 1e-18 mm would be 3e18 moves. Bounded at 1e6 pecks,
    // counted over the repeats L as well; a cycle just inside the bound still reads.
    const util::Diagnostic e = readError("G0 Z5\nG91 G73 X5 R-1 Z-3 Q0.000000000000000001 F100\n");
    EXPECT_NE(e.message.find("1000000 pecks"), std::string::npos) << e.message;
    EXPECT_EQ(e.line, 2u);
    EXPECT_EQ(e.column, 20u) << "at the Q word";
    EXPECT_NE(readError("G0 Z5\nG91 G83 X1 R-1 Z-1 Q0.001 L1001 F100\n").message.find("pecks"), std::string::npos);
    const Program p = readOk("G0 Z5\nG90 G73 X1 R1 Z0 Q0.0001 F100\n");
    EXPECT_GT(p.motions.size(), 10000u);
}

TEST(CannedCycles, BackBoringGoesInBesideTheHoleAndCutsUpToK)
{
    // G87 at X10 from Z5 with R2, Z-4, I1 J0 K-2 (G98): across at 5, down to R, over by I J,
    // down to the bottom beside the hole, under the hole, feed up to K and back down, out by I J,
    // up to the start level, and back over the hole.
    const Program p = readOk("G21 G90 G0 X0 Y0 Z5\nS500 M3\nG98 G87 X10 Y0 R2 Z-4 I1 J0 K-2 F100\nG80\n");
    const std::vector<std::array<double, 3>> want = {
        {0, 0, 5}, {10, 0, 5}, {10, 0, 2}, {11, 0, 2}, {11, 0, -4}, {10, 0, -4}, {10, 0, -2},
        {10, 0, -4}, {11, 0, -4}, {11, 0, 5}, {10, 0, 5}};
    ASSERT_EQ(p.motions.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i)
        for (int a = 0; a < 3; ++a)
            EXPECT_NEAR(p.motions[i].end[a], want[i][static_cast<std::size_t>(a)], 1e-12) << i << " axis " << a;
    EXPECT_EQ(p.motions[6].type, MotionType::Linear) << "the cut up to K is at the feed";
    EXPECT_NE(readError("G21 G0 Z5\nG87 X1 R2 Z-4 I1 J0 K-2 F100\n").message.find("spindle not turning"),
              std::string::npos);
    EXPECT_NE(readError("G21 G0 Z5\nS500 M3\nG87 X1 R2 Z-4 F100\n").message.find("I, J and K"),
              std::string::npos);
}

TEST(SynchronisedMotion, FeedIsThePitchPerSpindleRevolution)
{
    // G33 K0.5 at S600: 300 mm/min. G33.1 taps down and comes back out at the same rate.
    const Program p = readOk("G21 G90 G0 X0 Y0 Z2\nS600 M3\nG33 Z-10 K0.5\nG0 Z2\nG33.1 Z-8 K1.25\n");
    ASSERT_EQ(p.motions.size(), 5u);
    EXPECT_NEAR(p.motions[1].feed * 60.0, 300.0, 1e-9);
    EXPECT_NEAR(p.motions[3].end.z(), -8.0, 1e-12);
    EXPECT_NEAR(p.motions[4].end.z(), 2.0, 1e-12) << "the tap comes back to where it began";
    EXPECT_NEAR(p.motions[4].feed * 60.0, 750.0, 1e-9);
    EXPECT_NE(readError("G21 S600\nG33 Z-1 K1\n").message.find("spindle not turning"), std::string::npos);
}

TEST(SynchronisedMotion, G76CutsDeeperEachPassUntilTheFullDepth)
{
    // Outside thread (I < 0) from X10 Z1 to Z-20: crest 1 below the drive line, first cut 0.2,
    // full depth 0.6, constant depth per pass (R1): cuts at 1.2, 1.4, 1.6 (the last at full
    // depth), then one spring pass. Each pass: back, in, over (synchronised), out.
    const Program p = readOk("G21 G18 G90 G0 X10 Z1\nS500 M3\nG76 P1.5 Z-20 I-1 J0.2 K0.6 H1\n");
    std::vector<double> cutDepths;
    for (const auto& m : p.motions)
        if (m.type == MotionType::Linear) {
            cutDepths.push_back(10.0 - m.end.x());
            EXPECT_NEAR(m.end.z(), -20.0, 1e-12);
            EXPECT_NEAR(m.feed * 60.0, 750.0, 1e-9) << "1.5 mm per revolution at 500/min";
        }
    const std::vector<double> want = {1.2, 1.4, 1.6, 1.6};
    ASSERT_EQ(cutDepths.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i)
        EXPECT_NEAR(cutDepths[i], want[i], 1e-12) << i;
    EXPECT_NEAR(p.motions.back().end.x(), 10.0, 1e-12);
    EXPECT_NEAR(p.motions.back().end.z(), -20.0, 1e-12);
    EXPECT_NE(readError("G21 G17 G0 X10 Z1\nS500 M3\nG76 P1.5 Z-20 I-1 J0.2 K0.6\n").message.find("G18"),
              std::string::npos);
}

TEST(ReaderModes, FeedPerRevolutionIsFTimesTheSpindleSpeed)
{
    const Program p = readOk("G21 G90 G0 X0 Y0\nS1000 M3\nG95 G1 X10 F0.1\nG94 G1 X20 F500\n");
    ASSERT_EQ(p.motions.size(), 3u);
    EXPECT_NEAR(p.motions[1].feed * 60.0, 100.0, 1e-9) << "0.1 mm per revolution at 1000/min";
    EXPECT_NEAR(p.motions[2].feed * 60.0, 500.0, 1e-9);
    EXPECT_NE(readError("G21 G95 G1 X10 F0.1\n").message.find("spindle speed"), std::string::npos);
}

TEST(ReaderModes, MovesUnderCutterCompensationAreKeptAsWritten)
{
    // From the G41 line to the G40 line the controller offsets the path: those moves are kept as
    // they are (never fitted), at the programmed positions, and counted for the report.
    const Program p = readOk("G21 G90 G0 X0 Y0\nG41 D1 G1 X10 F100\nG1 X20 Y5\nG40 G1 X30\nG1 X40\n");
    ASSERT_EQ(p.motions.size(), 5u);
    EXPECT_EQ(p.compensatedMoves, 2u);
    EXPECT_EQ(gcode::computeStats(p).compensatedMoves, 2u);
    EXPECT_TRUE(p.blocks[p.motions[2].block].flags & gcode::kExtraWords);
    EXPECT_FALSE(p.blocks[p.motions[4].block].flags & gcode::kExtraWords);
    EXPECT_DOUBLE_EQ(p.motions[2].end.y(), 5.0);
}

TEST(ReaderModes, LatheRadiusModeIsHowXIsReadAndDiameterModeIsRefused)
{
    const Program p = readOk("G8 G21 G1 X2 F100\n");
    EXPECT_DOUBLE_EQ(p.motions[0].end.x(), 2.0);
    const auto d = readError("G7 G21 G1 X2 F100\n");
    EXPECT_EQ(d.column, 1u);
    EXPECT_NE(d.message.find("diameter"), std::string::npos) << d.format();
}

TEST(ReaderModes, G80BesideAMotionCodeGivesWayAndOtherGroupsMix)
{
    // As LinuxCNC: G80 on a line with another motion code is ignored, whichever comes first;
    // codes of different groups (and M codes of different groups) share a line.
    const Program p = readOk("G1 F100 X0\nG0 G80 X1\nG80 G1 X2\nG17 G90 G21 G40 G49 G54 G64 G94 G98 X3 M3 M8\n");
    ASSERT_EQ(p.motions.size(), 4u);
    EXPECT_EQ(p.motions[1].type, MotionType::Rapid);
    EXPECT_EQ(p.motions[2].type, MotionType::Linear);
    EXPECT_DOUBLE_EQ(p.motions[3].end.x(), 3.0);
}

// Fanuc-style subprograms as LinuxCNC 2.9 runs them: M98 P calls O… L times, M99 returns, the
// parameters are the caller's; each move keeps the line it was read from.
TEST(ControlFlow, M98CallsASubprogramLTimesAndM99Returns)
{
    const Program p = readOk("G21 G90 F100\n"    // 1
                             "#1 = 0\n"          // 2
                             "M98 P100 L3\n"     // 3
                             "G1 X0 Y0\n"        // 4
                             "M30\n"             // 5
                             "O0100 (counts)\n"  // 6
                             "#1 = [#1 + 1]\n"   // 7
                             "G1 X#1 Y[#1 * 2]\n" // 8
                             "M99\n");           // 9
    ASSERT_EQ(p.motions.size(), 4u);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(p.motions[static_cast<std::size_t>(k)].end, geometry::Vec3(k + 1.0, 2.0 * (k + 1), 0.0)) << k;
        EXPECT_EQ(lineOf(p, static_cast<std::size_t>(k)), 8u);
    }
    EXPECT_EQ(lineOf(p, 3), 4u);
}

// M99 outside a call ends the program (nothing after it runs), in a program with M98 calls and
// in one without; M2 inside a call ends it there.
TEST(ControlFlow, M99OutsideACallAndM2InsideOneEndTheProgram)
{
    EXPECT_EQ(readOk("G21 F100\nG1 X1\nM99\nG1 X2\n").motions.size(), 1u);
    EXPECT_EQ(readOk("G21 F100\nG1 X1\nM98 P7 L0\nM99\nG1 X2\nO7\nG1 X3\nM99\n").motions.size(), 1u)
        << "the L0 call's frame takes the M99 back to after the M98, to the M99 again, which ends it";
    EXPECT_EQ(readOk("G21 F100\no100 sub\nG1 X1\nM2\no100 endsub\no100 call\nG1 X5\nM2\n").motions.size(), 1u);
}

// What LinuxCNC refuses: M98 without P or to a subprogram the program has not, other words on
// the M98 line, an M99 inside an o-word subroutine and an endsub inside an M98 subprogram.
TEST(ControlFlow, M98AndM99ErrorsAreLinuxCncs)
{
    const util::Diagnostic noP = readError("G21\nM98\nM2\nO5\nM99\n");
    EXPECT_EQ(noP.line, 2u);
    EXPECT_NE(noP.message.find("no P-word"), std::string::npos) << noP.message;
    const util::Diagnostic missing = readError("G21\nM98 P5\nM2\n");
    EXPECT_EQ(missing.line, 2u);
    EXPECT_NE(missing.message.find("no O5"), std::string::npos) << missing.message;
    EXPECT_NE(readError("G21\nM98 P5 X1\nM2\nO5\nM99\n").message.find("no other words"), std::string::npos);
    EXPECT_NE(readError("G21\no1 sub\nM99\no1 endsub\no1 call\nM98 P5\nM2\nO5\nM99\n").message.find("M99 inside"),
              std::string::npos);
    EXPECT_NE(readError("G21\nM98 P5\nM2\nO5\no1 return\nM99\n").message.find("inside an M98 subprogram"),
              std::string::npos);
}

// LinuxCNC refuses a rotary axis word in a canned cycle (its moves are along X Y Z only).
TEST(ControlFlow, ARotaryWordInACannedCycleIsRefused)
{
    const util::Diagnostic d = readError("G21 F100\nG0 Z5\nG81 X1 Y1 Z-1 R1 A1\nM2\n");
    EXPECT_EQ(d.line, 3u);
    EXPECT_EQ(d.column, 18u);
    EXPECT_NE(d.message.find("Cannot put an a in canned cycle"), std::string::npos) << d.message;
}
