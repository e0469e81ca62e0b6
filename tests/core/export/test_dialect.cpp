// The registry of controllers (dialect.h) the CLI and the window list, and what every dialect's
// export shares: no curve under compensation or inverse time, the counting pass, arcs in the
// plane of each raster pass.
#include "tests/core/export/export_test.h"
#include "tests/core/extrusion_check.h"

#include <gtest/gtest.h>

using namespace sp;
using namespace sp::test;

TEST(Dialect, EachHasOneNameAndSuffixAndIsAFormat)
{
    std::set<std::string> names, suffixes;
    for (const exporting::Dialect& d : exporting::dialects()) {
        EXPECT_TRUE(names.insert(d.name).second) << d.name;
        EXPECT_TRUE(suffixes.insert(d.suffix).second) << d.suffix;
        EXPECT_EQ(exporting::findDialect(d.name), &exporting::dialect(d.id));
        OutputFormat f = OutputFormat::Json;
        ASSERT_TRUE(pipeline::parseOutputFormat(d.name, f)) << d.name;
        EXPECT_EQ(pipeline::dialectOf(f), d.id);
        EXPECT_STREQ(pipeline::outputFormatName(f), d.name);
        EXPECT_STREQ(pipeline::outputSuffix(f), d.suffix);
        EXPECT_NE(pipeline::outputFormatList().find(std::string(d.name) + " ("), std::string::npos);
    }
    EXPECT_EQ(exporting::findDialect("heidenhain"), nullptr);
}

TEST(Dialect, NoCurveUnderCompensationOrInverseTime)
{
    for (const char* pre : {"G41 D1\n", "G93\n"}) {
        std::string program = circleProgram(20.0, 2.5, 120, 0.0, false, pre);
        if (std::string(pre) == "G93\n") {
            // Each G93 move needs its own F.
            std::string withF;
            for (std::size_t at = 0; at < program.size();) {
                const std::size_t eol = program.find('\n', at);
                std::string l = program.substr(at, eol - at);
                if (l.rfind("G1 X", 0) == 0)
                    l += " F600";
                withF += l + "\n";
                at = eol + 1;
            }
            program = withF;
        }
        for (OutputFormat f : {OutputFormat::Fanuc, OutputFormat::LinuxCnc, pipeline::formatOf(GcodeDialect::Siemens)}) {
            SCOPED_TRACE(std::string(pre) + pipeline::outputFormatName(f));
            const Export e = exportAs(program, f);
            EXPECT_EQ(count(e.out.text, "G06.2") + count(e.out.text, "G5.1") + count(e.out.text, "POLY"), 0u) << e.out.text;
            EXPECT_EQ(e.out.blocks, e.result.programStats.motionBlocks) << "the program's blocks, as written";
        }
    }
}

TEST(Dialect, TheCountingPassCountsWhatIsWritten)
{
    const std::string text = circleProgram(20.0, 2.5, 120, 0.01);
    auto program = gcode::readProgram(text, {});
    ASSERT_TRUE(program.ok());
    auto path = fitting::fitProgram(*program, machine::MachineProfile{}, {});
    ASSERT_TRUE(path.ok());
    for (const exporting::Dialect& d : exporting::dialects()) {
        exporting::GcodeWriteOptions go;
        go.dialect = d.id;
        const auto full = exporting::writeGcode(*program, *path, go);
        go.countOnly = true;
        const auto counted = exporting::writeGcode(*program, *path, go);
        EXPECT_TRUE(counted.text.empty()) << d.name;
        EXPECT_EQ(counted.motionBlocks, full.motionBlocks) << d.name;
        EXPECT_EQ(counted.blocksOfRun, full.blocksOfRun) << d.name;
    }
}

namespace {

// A raster finishing program whose passes lie in the plane normal to `normal` (1: ZX at
// constant Y, 0: YZ at constant X): each pass follows a circular profile of radius 30 mm
// sampled every 0.5 mm, and a step-over along the normal links it to the next, run back.
std::string rasterProgram(int normal)
{
    std::string t = "G21 G90 G17\nG0 X0 Y0 Z5\nG1 Z0 F1500\n";
    for (int pass = 0; pass < 4; ++pass) {
        for (int k = 0; k <= 80; ++k) {
            const int kk = pass % 2 == 0 ? k : 80 - k;
            const double u = 0.5 * kk, w = std::sqrt(30.0 * 30.0 - (u - 20.0) * (u - 20.0)) - 30.0;
            const double along = std::round(u * 1e3) / 1e3, depth = std::round(w * 1e3) / 1e3, across = 2.0 * pass;
            char line[96];
            if (normal == 1)
                std::snprintf(line, sizeof line, "G1 X%.3f Y%.3f Z%.3f\n", along, across, depth);
            else
                std::snprintf(line, sizeof line, "G1 X%.3f Y%.3f Z%.3f\n", across, along, depth);
            t += line;
        }
    }
    return t + "G0 Z5\nM2\n";
}

} // namespace

TEST(Dialect, RasterPassesBecomeArcsInTheirPlane)
{
    for (int normal : {1, 0}) {
        const std::string program = rasterProgram(normal);
        const char* plane = normal == 1 ? "G18" : "G19";
        const char* words = normal == 1 ? " I" : " J";
        const char* second = " K";
        for (GcodeDialect d : {GcodeDialect::Fanuc, GcodeDialect::Grbl, GcodeDialect::Siemens, GcodeDialect::Marlin,
                               GcodeDialect::LinuxCnc}) {
            SCOPED_TRACE(std::string(plane) + " " + exporting::dialect(d).name);
            const Export e = exportAs(program, pipeline::formatOf(d),
                                      [](pipeline::PipelineOptions& o) { o.arcStopBudget = 1e9; });
            const std::string& t = e.out.text;
            const bool planes = exporting::dialect(d).arcPlanes & (normal == 1 ? 2 : 4);
            if (!planes) {
                EXPECT_EQ(e.out.blocksBy.arc, 0u) << "arcs in G17 only\n" << t;
                readsBackWithin(e);
                continue;
            }
            EXPECT_GE(e.out.blocksBy.arc, 4u) << t;
            EXPECT_LT(e.out.blocks, 30u) << "about one arc per pass, where the program has 324 lines\n" << t;
            EXPECT_NE(t.find(std::string("\n") + plane + "\nG"), std::string::npos) << t;
            // Each arc names the centre by the plane's two axes.
            for (std::size_t at = t.find("\nG2 "); at != std::string::npos; at = t.find("\nG2 ", at + 1)) {
                const std::string line = t.substr(at + 1, t.find('\n', at + 1) - at - 1);
                EXPECT_NE(line.find(words), std::string::npos) << line;
                EXPECT_NE(line.find(second), std::string::npos) << line;
            }
            readsBackWithin(e);
        }
        // With the default budget arcs are kept only where their stops (the plan blends no arc
        // corner) cost at most 5% of the machining time: never a plan much slower than theirs.
        const Export kept = exportAs(program, OutputFormat::Fanuc);
        const Export arcs = exportAs(program, OutputFormat::Fanuc, [](pipeline::PipelineOptions& o) { o.arcStopBudget = 1e9; });
        EXPECT_LE(kept.result.plan.time, 1.01 * arcs.result.plan.time);
    }
}
