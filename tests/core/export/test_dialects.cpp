// Each controller's entry (dialect.h) and what its export writes: the registry the CLI and the
// window list, Fanuc's mode words and increment, grbl's and the printers' arcs, Siemens' POLY
// blocks read back by the reader.
#include "core/export/dialect.h"
#include "core/export/gcode_writer.h"
#include "core/gcode/reader.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/render_output.h"
#include "core/pipeline/verify.h"
#include "tests/core/extrusion_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <vector>
#include <string>

using namespace sp;
using exporting::GcodeDialect;
using pipeline::OutputFormat;
using sp::test::extrusionByLayer;

namespace {

// A program of G1 points along a circle of radius r about (cx, 0) from angle 0 to `sweep`
// [rad], with Z falling by `dz` per point (a helix), optionally in G91.
std::string circleProgram(double r, double sweep, int n, double dz = 0.0, bool incremental = false,
                          const char* preamble = "")
{
    std::string t = std::string("G21 G90 G17\nG0 X") + std::to_string(r) + " Y0 Z0\n" + preamble + "G1 F1200\n";
    if (incremental)
        t += "G91\n";
    double px = r, py = 0.0, pz = 0.0;
    for (int k = 1; k <= n; ++k) {
        const double a = sweep * k / n;
        const double x = std::round(r * std::cos(a) * 1e4) / 1e4, y = std::round(r * std::sin(a) * 1e4) / 1e4,
                     z = std::round(-dz * k * 1e4) / 1e4;
        char line[128];
        std::snprintf(line, sizeof line, "G1 X%.4f Y%.4f Z%.4f\n", incremental ? x - px : x, incremental ? y - py : y,
                      incremental ? z - pz : z);
        t += line;
        px = x, py = y, pz = z;
    }
    return t + (incremental ? "G90\n" : "") + "M2\n";
}

struct Export {
    pipeline::PipelineResult result;
    pipeline::RenderedOutput out;
    pipeline::PipelineOptions options;
};

Export exportAs(const std::string& text, OutputFormat f, void (*adjust)(pipeline::PipelineOptions&) = nullptr)
{
    pipeline::PipelineOptions base;
    if (adjust)
        adjust(base);
    Export e;
    e.options = pipeline::optionsForExport(base, f, -1);
    auto program = gcode::readProgram(text, {});
    EXPECT_TRUE(program.ok()) << text;
    auto r = pipeline::runPipelineOnProgram(std::move(program).value(), e.options, nullptr, nullptr);
    EXPECT_TRUE(r.ok());
    e.result = std::move(r).value();
    e.out = pipeline::renderOutput(e.result, e.options, f, -1);
    return e;
}

// Reads the export back and measures it against the program.
bool readsBackWithin(const Export& e)
{
    auto back = gcode::readProgram(e.out.text, {});
    if (!back.ok()) {
        ADD_FAILURE() << back.error().diagnostics.front().format() << "\n" << e.out.text;
        return false;
    }
    const auto v = pipeline::comparePaths(e.result.program, *back, e.options.tolerance);
    EXPECT_TRUE(v.within(e.options.tolerance)) << v.maxDistance() << " " << v.axisProblem << "\n" << e.out.text;
    return v.within(e.options.tolerance);
}

std::size_t count(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

} // namespace

TEST(Dialects, EachHasOneNameAndSuffixAndIsAFormat)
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

TEST(Dialects, FanucWritesItsModeWordsAroundTheCurves)
{
    const std::string program = circleProgram(20.0, 2.5, 120, 0.01);
    for (const char* mode : {"hpcc", "aicc", "none"}) {
        static std::string current;
        current = mode;
        const Export e = exportAs(program, OutputFormat::Fanuc, [](pipeline::PipelineOptions& o) { o.machine.fanucMode = current; });
        const std::string& t = e.out.text;
        ASSERT_GT(count(t, "G06.2"), 0u) << t;
        const std::size_t firstCurve = t.find("G06.2"), lastKnots = t.rfind("\nK");
        const char* on = current == "hpcc" ? "G05 P10000\n" : "G05.1 Q1\n";
        const char* off = current == "hpcc" ? "G05 P0\n" : "G05.1 Q0\n";
        if (current == "none") {
            EXPECT_EQ(count(t, "G05"), 0u) << t;
            continue;
        }
        EXPECT_EQ(count(t, on), 1u) << t;
        EXPECT_EQ(count(t, off), 1u) << t;
        EXPECT_LT(t.find(on), firstCurve) << t;
        EXPECT_GT(t.find(off), lastKnots) << t;
        readsBackWithin(e);
    }
}

TEST(Dialects, FanucWritesAtItsIncrement)
{
    const std::string program = circleProgram(20.0, 2.5, 120, 0.01);
    for (const char* inc : {"IS-B", "IS-C"}) {
        static std::string current;
        current = inc;
        const Export e = exportAs(program, OutputFormat::Fanuc, [](pipeline::PipelineOptions& o) { o.machine.increment = current; });
        // The longest run of decimals after a point in any word.
        int most = 0;
        const std::string& t = e.out.text;
        for (std::size_t i = t.find("\nG06.2"); i < t.size(); ++i)
            if (t[i] == '.') {
                int d = 0;
                while (i + 1 < t.size() && std::isdigit(static_cast<unsigned char>(t[i + 1])))
                    ++d, ++i;
                most = std::max(most, d);
            }
        EXPECT_EQ(most, current == "IS-B" ? 3 : 4) << t;
        readsBackWithin(e);
    }
}

TEST(Dialects, NoCurveUnderCompensationOrInverseTime)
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

TEST(Dialects, GrblAndRepRapFirmwareWriteArcsAndNoSplines)
{
    for (OutputFormat f : {pipeline::formatOf(GcodeDialect::Grbl), pipeline::formatOf(GcodeDialect::RepRapFirmware)}) {
        const Export e = exportAs(circleProgram(8.0, 3.0, 150), f);
        const std::string& t = e.out.text;
        EXPECT_GT(count(t, "\nG2 ") + count(t, "\nG3 "), 0u) << t;
        for (const char* code : {"G06.2", "G5", "POLY", "G64"})
            EXPECT_EQ(count(t, code), 0u) << code << "\n" << t;
        EXPECT_EQ(e.out.blocksBy.spline, 0u);
        EXPECT_LT(e.out.blocks, 20u) << t;
        readsBackWithin(e);
    }
}

TEST(Dialects, PrintersWriteSemicolonCommentsAndKeepArcsWithinTheirChords)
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

TEST(Dialects, SiemensWritesPolySpansThatReadBack)
{
    const Export e = exportAs(circleProgram(20.0, 2.5, 120, 0.02), pipeline::formatOf(GcodeDialect::Siemens));
    const std::string& t = e.out.text;
    EXPECT_GT(count(t, "\nPOLY PO[X]=("), 0u) << t;
    EXPECT_GT(count(t, "PO[Z]=("), 0u) << "a helix moves Z in its spans\n" << t;
    EXPECT_EQ(count(t, "\nG642\n"), 1u) << t;
    EXPECT_LT(t.find("\nG642\n"), t.find("\nG1")) << "before the first motion";
    EXPECT_EQ(e.out.blocksBy.spline, count(t, "\nPOLY"));
    EXPECT_LT(e.out.blocks, 30u) << t;
    readsBackWithin(e);
}

TEST(Dialects, ThePolyBlockReadsAsTheQuadraticItWrites)
{
    // x(p) = a0 + a1 p + a2 p², end given: the control point is (p0 + p2 − a2 PL²) / 2.
    auto p = gcode::readProgram("G21 G90\nG0 X0 Y0 Z0\nPOLY PO[X]=(10,-2) PO[Y]=(5,3) F600 ; c\n"
                                "POLY PO[X]=(20,0) PO[Y]=(0,1) PO[Z]=(-1,0.5) PL=2\nG1 X30\nM30\n",
                                {});
    ASSERT_TRUE(p.ok()) << p.error().diagnostics.front().format();
    ASSERT_EQ(p->splines.size(), 2u);
    const auto& a = p->splines[0].controlPoints;
    EXPECT_NEAR((a[1] - geometry::Vec3(6, 1, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((a[2] - geometry::Vec3(10, 5, 0)).norm(), 0.0, 1e-12);
    const auto& b = p->splines[1].controlPoints;
    EXPECT_NEAR((b[1] - geometry::Vec3(15, 0.5, -1.5)).norm(), 0.0, 1e-12);
    EXPECT_TRUE(p->blocks[2].flags & gcode::kHasComment) << "the ; comment, not the coefficients";
    EXPECT_FALSE(p->blocks[3].flags & gcode::kHasComment);
    auto bad = gcode::readProgram("G21 G90\nG0 X0 Y0\nPOLY PO[X]=(10,1,2) F600\n", {});
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().diagnostics.front().format().find("cubic"), std::string::npos);
    auto noFeed = gcode::readProgram("G21 G90\nG0 X0 Y0\nPOLY PO[X]=(10,1)\n", {});
    EXPECT_FALSE(noFeed.ok());
}

TEST(Dialects, TheCountingPassCountsWhatIsWritten)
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

TEST(Dialects, RasterPassesBecomeArcsInTheirPlane)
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

TEST(Dialects, PrintsAreFittedWithTheirExtrusion)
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
