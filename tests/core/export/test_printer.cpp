// The printers' export (printer.cpp): semicolon comments, arcs within the firmware's chords,
// the extrusion fitted with the path.
#include "tests/core/export/export_test.h"
#include "tests/core/extrusion_check.h"

#include <gtest/gtest.h>

using namespace sp;
using namespace sp::test;

namespace {

// A print: walls of circles of radius 30 mm sampled every 0.4 mm at three layers, a travel
// and a retraction between them, E at 5 decimals, in M83 or M82 with G92 E0 per layer.
std::string printProgram(bool relative)
{
    std::string t = std::string("G21\nG90\n") + (relative ? "M83\n" : "M82\n") + "G1 Z0.3 F600\nG1 X50 Y20 F6000\n";
    double e = 0.0;
    for (int layer = 0; layer < 3; ++layer) {
        char line[128];
        std::snprintf(line, sizeof line, "G1 Z%.1f F600\n", 0.3 + 0.2 * layer);
        t += line;
        if (!relative)
            t += "G92 E0\n", e = 0.0;
        t += "G1 F1800\n";
        double px = 50.0, py = 20.0;
        for (int k = 1; k <= 471; ++k) {
            const double a = 2.0 * M_PI * k / 471.0;
            const double nx = std::round((20.0 + 30.0 * std::cos(a)) * 1e3) / 1e3, ny = std::round((20.0 + 30.0 * std::sin(a)) * 1e3) / 1e3;
            const double d = std::round(std::hypot(nx - px, ny - py) * 0.0334 * 1e5) / 1e5;
            e += d;
            std::snprintf(line, sizeof line, "G1 X%.3f Y%.3f E%.5f\n", nx, ny, relative ? d : e);
            t += line;
            px = nx, py = ny;
        }
        t += relative ? "G1 E-0.8 F2100\n" : "G1 E" + std::to_string(e - 0.8) + " F2100\n";
        if (!relative)
            e -= 0.8;
        t += "G1 X50 Y20 F6000\n";
        t += relative ? "G1 E0.8 F2100\n" : "G1 E" + std::to_string(e + 0.8) + " F2100\n";
        if (!relative)
            e += 0.8;
    }
    return t + "M84\n";
}

} // namespace

TEST(Printer, WritesSemicolonCommentsAndKeepsArcsWithinTheirChords)
{
    // Klipper and Marlin cut arcs into 1 mm chords: a radius of 5 mm leaves them by 0.025 mm,
    // more than the tolerance; at 60 mm by 0.002 mm.
    for (OutputFormat f : {pipeline::formatOf(GcodeDialect::Marlin), pipeline::formatOf(GcodeDialect::Klipper)}) {
        SCOPED_TRACE(pipeline::outputFormatName(f));
        const Export small = exportAs(circleProgram(5.0, 3.0, 150), f);
        EXPECT_EQ(small.out.text.rfind("; SplinePost", 0), 0u) << small.out.text;
        EXPECT_EQ(count(small.out.text, "(SplinePost"), 0u);
        EXPECT_EQ(small.out.blocksBy.arc, 0u) << small.out.text;
        readsBackWithin(small);
        const Export large = exportAs(circleProgram(60.0, 1.0, 150), f);
        EXPECT_GT(large.out.blocksBy.arc, 0u) << large.out.text;
        readsBackWithin(large);
    }
    // Klipper refuses G2/G3 in G91.
    const Export g91 = exportAs(circleProgram(60.0, 1.0, 150, 0.0, true), pipeline::formatOf(GcodeDialect::Klipper));
    EXPECT_EQ(g91.out.blocksBy.arc, 0u) << g91.out.text;
    const Export marlin = exportAs(circleProgram(60.0, 1.0, 150, 0.0, true), pipeline::formatOf(GcodeDialect::Marlin));
    EXPECT_GT(marlin.out.blocksBy.arc, 0u) << marlin.out.text;
}

TEST(Printer, PrintsAreFittedWithTheirExtrusion)
{
    for (bool relative : {true, false}) {
        const std::string program = printProgram(relative);
        const auto want = extrusionByLayer(program);
        for (GcodeDialect d : {GcodeDialect::Marlin, GcodeDialect::RepRapFirmware, GcodeDialect::Klipper}) {
            SCOPED_TRACE(std::string(relative ? "M83 " : "M82 ") + exporting::dialect(d).name);
            const Export e = exportAs(program, pipeline::formatOf(d));
            const std::string& t = e.out.text;
            EXPECT_GT(e.out.blocksBy.arc, 0u) << t;
            EXPECT_LT(e.out.blocks, 60u) << "the walls as arcs, not 1,413 lines\n" << t;
            std::vector<double> ratios;
            const auto got = extrusionByLayer(t, &ratios);
            ASSERT_EQ(got.size(), want.size()) << t;
            for (const auto& [layer, filament] : want)
                EXPECT_NEAR(got.at(layer), filament, 1e-9) << "layer at Z " << layer / 1000.0 << "\n" << t;
            for (double r : ratios)
                EXPECT_NEAR(r, 0.0334, 0.01 * 0.0334) << "filament per mm of every element within 1%\n" << t;
            if (!relative) {
                EXPECT_NE(t.find("\nG92 E0\n"), std::string::npos) << t;
            }
            readsBackWithin(e);
        }
        // Other dialects write no E of their own: the extruding moves stay as written.
        const Export fanuc = exportAs(program, OutputFormat::Fanuc);
        EXPECT_EQ(extrusionByLayer(fanuc.out.text), want);
        EXPECT_EQ(fanuc.out.blocksBy.arc, 0u) << fanuc.out.text;
    }
}
