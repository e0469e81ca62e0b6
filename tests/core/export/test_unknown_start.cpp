// Where the program has not set the tool's position (Motion::known): the reader says which axes
// are known, the fit leaves the moves from an unknown position as they are, no export writes an
// axis the program has not set, and --verify's check fails an export that does.
#include "core/export/gcode_writer.h"
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"
#include "core/pipeline/verify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace sp;
using exporting::GcodeDialect;
using gcode::kKnownAll;
using gcode::kKnownX;
using gcode::kKnownY;
using gcode::kKnownZ;

namespace {

gcode::Program read(const std::string& text)
{
    auto p = gcode::readProgram(text, {});
    EXPECT_TRUE(p.ok()) << text;
    return p.ok() ? std::move(p).value() : gcode::Program{};
}

std::string exported(const gcode::Program& program, GcodeDialect dialect, bool arcs = false)
{
    fitting::FitOptions fo;
    fo.tolerance = 0.0099;
    fo.arcs = arcs;
    const fitting::FittedPath path = std::move(fitting::fitProgram(program, machine::MachineProfile{}, fo).value());
    exporting::GcodeWriteOptions go;
    go.dialect = dialect;
    return exporting::writeGcode(program, path, go).text;
}

// A half circle of radius 20 about the origin in G1 blocks, from (20, 0), with `z` on each line
// (empty: none).
std::string halfCircle(const char* z = "")
{
    std::string t;
    for (int k = 1; k <= 120; ++k) {
        char buf[96];
        const double a = k * 3.14159265358979 / 120.0;
        std::snprintf(buf, sizeof buf, "G1 X%.4f Y%.4f%s\n", 20.0 * std::cos(a), 20.0 * std::sin(a), z);
        t += buf;
    }
    return t;
}

const GcodeDialect kDialects[] = {GcodeDialect::Fanuc, GcodeDialect::LinuxCnc, GcodeDialect::G01};

} // namespace

TEST(UnknownStart, TheReaderKnowsAnAxisOnceTheProgramSetsIt)
{
    const gcode::Program p = read("G21 G90\nG1 F600\nG0 Z10\nG0 X5 Y5\nG91\nG1 X1\nG90\nG28\nG1 Z2 F100\n"
                                  "G0 X1 Y1\nG53 G0 Z0\nG0 Z3\nG92.1\n");
    // G28 makes two rapids, as LinuxCNC does: to the point of its axis words (here none: where
    // the tool is) and home.
    ASSERT_EQ(p.motions.size(), 10u);
    const std::uint8_t want[] = {0,         kKnownZ, kKnownAll, kKnownAll,         kKnownAll,
                                 0,         kKnownZ, kKnownAll, kKnownX | kKnownY, kKnownAll};
    for (std::size_t i = 0; i < 10; ++i)
        EXPECT_EQ(p.motions[i].known, want[i]) << "motion " << i << " at line " << p.motionLine(i);
    EXPECT_EQ(p.motions[1].knownBefore, 0) << "G0 Z10 starts where nothing is known";
    EXPECT_TRUE(p.onKnownAxes(3)) << "G91 X1 from a known position";
    EXPECT_FALSE(p.onKnownAxes(1));
    EXPECT_FALSE(p.onKnownAxes(6)) << "G1 Z2 after G28";
    EXPECT_TRUE(p.onKnownAxes(0)) << "G1 F600 moves nothing";
    // Incremental moves from an unknown position stay unknown; G92 makes an axis known, G92.1
    // unknown again where the G92 was all that made it known.
    const gcode::Program q = read("G21 G91\nG1 X1 Y1 Z1 F100\nG92 X0 Y0\nG1 X2\nG92.1\nG1 X3\n");
    EXPECT_EQ(q.motions[0].known, 0);
    EXPECT_EQ(q.motions[1].known, kKnownX | kKnownY);
    EXPECT_TRUE(q.onKnownAxes(1));
    EXPECT_EQ(q.motions[2].known, 0);
    // Feed moves from an unknown position are counted and named once.
    EXPECT_EQ(q.unknownStartMoves, 2u) << "G1 X1 Y1 Z1 and G1 X3; G1 X2 runs where X and Y are set";
    ASSERT_FALSE(q.warnings.empty());
    EXPECT_EQ(q.warnings.front().line, 2u);
    EXPECT_NE(q.warnings.front().message.find("X, Y, Z not known"), std::string::npos) << q.warnings.front().message;
}

// pcb2gcode's first block sets the feed alone: every format writes it as it is, and nothing
// moves to X0 Y0 Z0 before the program's own retract.
TEST(UnknownStart, ABlockWithoutAxisWordsStaysAsWritten)
{
    const gcode::Program p = read("G21 G90\nG01 F600.00000 ( Feedrate. )\nG0 Z10\nG0 X5 Y5\nG1 Z-1\nG1 X10\nM2\n");
    for (GcodeDialect d : kDialects) {
        const std::string out = exported(p, d);
        EXPECT_NE(out.find("\nG01 F600.00000 ( Feedrate. )\nG0 Z10\nG0 X5 Y5\n"), std::string::npos) << out;
        EXPECT_EQ(out.find("X0."), std::string::npos) << out;
    }
}

// A curve whose first feed move comes from where only Z is known: that move stays as written,
// the curve starts at its end (not at an assumed X0 Y0).
TEST(UnknownStart, ACurveStartsAtTheProgramsFirstFullyKnownPoint)
{
    const gcode::Program p = read("G21 G90\nG0 Z5\nG1 X20 Y0 Z-1 F500\n" + halfCircle() + "G0 Z5\nM2\n");
    for (GcodeDialect d : kDialects) {
        const std::string out = exported(p, d);
        const std::size_t plunge = out.find("\nG0 Z5\nG1 X20 Y0 Z-1 F500\n");
        EXPECT_NE(plunge, std::string::npos) << out;
        EXPECT_EQ(out.find("X0. Y0."), std::string::npos) << out;
        const gcode::Program back = read(out);
        const pipeline::VerifyResult v = pipeline::comparePaths(p, back, 0.01);
        EXPECT_TRUE(v.within(0.01)) << v.axisProblem << " " << v.maxDistance() << "\n" << out;
    }
    const std::string fanuc = exported(p, GcodeDialect::Fanuc);
    EXPECT_NE(fanuc.find("G06.2 P3 K0. X20. Y0. Z-1."), std::string::npos) << fanuc;
}

// A program that never sets Z (a 2D contour): its fitted lines, arcs and curves name no Z.
TEST(UnknownStart, AnAxisTheProgramNeverSetsIsNeverWritten)
{
    const gcode::Program p =
        read("G21 G90\nG0 X20 Y0\nG1 X25 F500\nG1 X20\n" + halfCircle() + "G1 X-20 Y-5\nG1 X-20 Y-10\nM2\n");
    for (bool arcs : {false, true})
        for (GcodeDialect d : kDialects) {
            const std::string out = exported(p, d, arcs);
            EXPECT_EQ(out.find('Z'), std::string::npos) << out;
            EXPECT_TRUE(pipeline::comparePaths(p, read(out), 0.01).within(0.01)) << out;
        }
    EXPECT_NE(exported(p, GcodeDialect::Fanuc, true).find("G3 X-20. Y0. I"), std::string::npos) << "an arc";
    EXPECT_NE(exported(p, GcodeDialect::Fanuc).find("G06.2"), std::string::npos) << "the half circle is fitted";
}

// In incremental code from an unknown position there is no absolute position to write: the g01
// format keeps the program's own blocks.
TEST(UnknownStart, IncrementalCodeFromAnUnknownPositionIsWrittenAsItIs)
{
    const std::string text = "G21 G91\nG1 X1 Y0 F100\nG1 X1 Y1\nG1 X0.5 Y0.25\nM2\n";
    const std::string out = exported(read(text), GcodeDialect::G01);
    EXPECT_NE(out.find(text), std::string::npos) << out;
}

// --verify fails an export that moves to an assumed X0 Y0 Z0 first, or writes an axis the
// program never sets, though the paths are the same from X0 Y0 Z0.
TEST(UnknownStart, VerifyFailsAnExportThatSetsAnAxisBeforeTheProgram)
{
    const gcode::Program original = read("G21 G90\nG1 F600\nG0 Z10\nG0 X5 Y5\nG1 Z-1\nG1 X10\nM2\n");
    const gcode::Program early = read("G21 G90\nG1 X0. Y0. Z0. F600\nG0 Z10\nG0 X5 Y5\nG1 Z-1\nG1 X10\nM2\n");
    const pipeline::VerifyResult v = pipeline::comparePaths(original, early, 0.01);
    EXPECT_LT(v.maxDistance(), 1e-9) << "the same path from X0 Y0 Z0";
    EXPECT_FALSE(v.within(0.01));
    EXPECT_NE(v.axisProblem.find("first sets X to 0.00000 mm at line 2"), std::string::npos) << v.axisProblem;
    EXPECT_TRUE(pipeline::comparePaths(original, original, 0.01).within(0.01));

    const gcode::Program flat = read("G21 G90\nG0 X1 Y1\nG1 X5 F100\n");
    const gcode::Program withZ = read("G21 G90\nG0 X1 Y1\nG1 X5 Y1 Z0 F100\n");
    const pipeline::VerifyResult w = pipeline::comparePaths(flat, withZ, 0.01);
    EXPECT_FALSE(w.within(0.01));
    EXPECT_NE(w.axisProblem.find("sets Z at line 3; the original never sets it"), std::string::npos) << w.axisProblem;
}
