// Differential testing against LinuxCNC's own interpreter: `rs274` (Debian linuxcnc-uspace) reads
// every program LinuxCNC ships as an example (`.../ncfiles/*.ngc`) and every G-code program of the
// shared corpus, and prints its canonical motion; SplinePost's reading of the same program must
// give the same moves, one for one: STRAIGHT_TRAVERSE, STRAIGHT_FEED and ARC_FEED (end, centre,
// turns, plane, axis end) to the printed precision, the feed of every feed move, and a spline
// (NURBS_FEED) where a G5.1/G5.2 is. A program rs274 reads that SplinePost refuses or reads
// differently fails the test unless it is on the list below, with its reason. The tally is
// printed. Skipped with a message where rs274 or the folders are absent.
#include "core/gcode/reader.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/render_output.h"

#include "tests/core/conformance.h"
#include "tests/tools/program_generator.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

namespace fs = std::filesystem;
using sp::testing::CanonMove;

namespace {

// Programs SplinePost cannot model, by name, with why: each is refused with one sentence naming
// the word (the reader's "not supported" errors), never read wrong.
const std::map<std::string, std::string> kExpectedRefusals = {
    {"gridprobe.ngc", "G38.2 probing: the motion depends on where the probe trips"},
    {"smartprobe.ngc", "G38.5 probing: the motion depends on where the probe trips"},
    {"x-trim.ngc", "G38.2 probing (in the subroutine touchoff.ngc it calls)"},
    {"lathe_g70_71_demo.ngc", "G71.1 lathe roughing cycle"},
    {"lathe_g7x_face_boring.ngc", "G72 lathe facing cycle"},
    {"lathe_g7x_quadrants.ngc", "G70 lathe finishing cycle"},
};

fs::path ncFilesDir()
{
    for (const char* d : {"/usr/share/linuxcnc/ncfiles", "/usr/share/doc/linuxcnc/examples/nc_files"})
        if (fs::is_directory(d))
            return d;
    return {};
}

fs::path corpusDir()
{
    if (const char* env = std::getenv("SPLINEPOST_TESTDATA"))
        return env;
    return SPLINEPOST_TESTDATA_DIR;
}

} // namespace

TEST(Conformance, ReadsWhatLinuxCncsInterpreterReads)
{
    if (!sp::testing::rs274Available())
        GTEST_SKIP() << "rs274 not found (Debian package linuxcnc-uspace)";
    std::vector<fs::path> programs;
    const fs::path nc = ncFilesDir();
    if (!nc.empty())
        for (const auto& e : fs::directory_iterator(nc))
            if (e.path().extension() == ".ngc")
                programs.push_back(e.path());
    std::error_code ec;
    if (fs::is_directory(corpusDir(), ec))
        for (const auto& caseDir : fs::directory_iterator(corpusDir()))
            if (caseDir.is_directory() && caseDir.path().filename().string().rfind("gcode_", 0) == 0)
                for (const auto& f : fs::directory_iterator(caseDir.path()))
                    if (f.path().extension() == ".ngc" || f.path().extension() == ".nc" ||
                        f.path().extension() == ".gcode")
                        programs.push_back(f.path());
    if (programs.empty())
        GTEST_SKIP() << "no programs: neither LinuxCNC's ncfiles nor the corpus at " << corpusDir();
    std::sort(programs.begin(), programs.end());
    const std::string toolTable = sp::testing::writeToolTable(sp::testing::processTempPath("conformance_tools.tbl").string());

    std::size_t accepted = 0, identical = 0, refusedAsListed = 0;
    std::vector<std::string> failures;
    for (const auto& path : programs) {
        const std::string name = path.filename().string();
        const sp::testing::Rs274Result canon = sp::testing::runRs274(path.string(), toolTable);
        if (!canon.ok) {
            std::printf("%-44s rs274 refuses it: %s\n", name.c_str(), canon.error.c_str());
            continue;
        }
        ++accepted;
        auto ours = sp::gcode::readProgramFile(path.string());
        const auto listed = kExpectedRefusals.find(name);
        if (!ours.ok()) {
            const std::string why = ours.error().diagnostics.empty() ? ours.error().message
                                                                      : ours.error().diagnostics.front().format();
            if (listed != kExpectedRefusals.end() && why.find("not supported") != std::string::npos) {
                ++refusedAsListed;
                std::printf("%-44s refused as listed (%s): %s\n", name.c_str(), listed->second.c_str(), why.c_str());
            } else {
                failures.push_back(name + ": refused: " + why);
                std::printf("%-44s REFUSED: %s\n", name.c_str(), why.c_str());
            }
            continue;
        }
        const std::vector<CanonMove> mine = sp::testing::canonicalMoves(*ours);
        const std::string diff = sp::testing::compareMoves(canon.moves, mine);
        if (diff.empty() && listed != kExpectedRefusals.end()) {
            failures.push_back(name + ": read identically, so it comes off the list of refusals");
        } else if (diff.empty()) {
            ++identical;
            std::printf("%-44s identical: %zu moves\n", name.c_str(), mine.size());
        } else {
            failures.push_back(name + ": " + diff);
            std::printf("%-44s DIFFERS: %s\n", name.c_str(), diff.c_str());
        }
    }
    std::printf("[ TALLY    ] %zu programs, rs274 reads %zu: %zu read identically, %zu refused as listed, %zu not\n",
                programs.size(), accepted, identical, refusedAsListed, failures.size());
    for (const std::string& f : failures)
        ADD_FAILURE() << f;
    EXPECT_LE(kExpectedRefusals.size(), 8u) << "the list stays short";
    fs::remove(toolTable, ec);
}

namespace {

// A program read by rs274 and by SplinePost: why one of them refuses it ("" where both read
// it), else how their moves differ ("" where they do not), and rs274's moves.
struct Rs274Comparison {
    std::string refused, diff;
    std::size_t moves = 0;
    bool bothRefuse = false; ///< rs274 and the reader refuse it with the same message
    std::vector<CanonMove> canon; ///< rs274's moves
};

Rs274Comparison compareWithRs274(const fs::path& path, const std::string& toolTable,
                                 const sp::gcode::ReadOptions& options = {})
{
    Rs274Comparison c;
    const sp::testing::Rs274Result canon = sp::testing::runRs274(path.string(), toolTable);
    auto ours = sp::gcode::readProgramFile(path.string(), options);
    if (!canon.ok) {
        c.refused = "rs274 refuses it: " + canon.error;
        if (!ours.ok() && !ours.error().diagnostics.empty())
            c.bothRefuse = ours.error().diagnostics.front().message == canon.error;
        return c;
    }
    if (!ours.ok()) {
        c.refused = "the reader refuses it: " + (ours.error().diagnostics.empty() ? ours.error().message
                                                                                : ours.error().diagnostics.front().format());
        return c;
    }
    c.diff = sp::testing::compareMoves(canon.moves, sp::testing::canonicalMoves(*ours));
    c.moves = canon.moves.size();
    c.canon = canon.moves;
    return c;
}

// Each of `count` programs written to a folder of its own (`what`), read by rs274 and by the reader.
std::vector<Rs274Comparison> compareForms(const char* what, const char* const* programs, std::size_t count)
{
    const fs::path dir = sp::testing::processTempPath(what);
    fs::create_directories(dir);
    const std::string toolTable = sp::testing::writeToolTable((dir / "tools.tbl").string());
    std::vector<Rs274Comparison> out;
    for (std::size_t k = 0; k < count; ++k) {
        const fs::path path = dir / ("form" + std::to_string(k) + ".ngc");
        std::ofstream(path) << programs[k];
        out.push_back(compareWithRs274(path, toolTable));
    }
    fs::remove_all(dir);
    return out;
}

// Writes `count` programs of `generate` from seeds 1…, reads each with rs274 and SplinePost and
// compares them move by move; the tally is printed under `what`.
void readGeneratedAsRs274(const char* what, std::string (*generate)(unsigned), unsigned count)
{
    const fs::path dir = sp::testing::processTempPath(std::string("generated_") + what);
    fs::create_directories(dir);
    const std::string toolTable = sp::testing::writeToolTable((dir / "tools.tbl").string());
    std::size_t identical = 0, moves = 0;
    for (unsigned seed = 1; seed <= count; ++seed) {
        const fs::path path = dir / ("gen" + std::to_string(seed) + ".ngc");
        std::ofstream(path) << generate(seed);
        const Rs274Comparison c = compareWithRs274(path, toolTable);
        ASSERT_EQ(c.refused, "") << "seed " << seed;
        EXPECT_EQ(c.diff, "") << "seed " << seed;
        identical += c.diff.empty();
        moves += c.moves;
    }
    std::printf("[ TALLY    ] %u generated %s programs (%zu moves): %zu read identically\n", count, what, moves,
                identical);
    if (!::testing::Test::HasFailure())
        fs::remove_all(dir); // kept where a program failed, to be read
}

} // namespace

// Programs no CAM system wrote: nested subroutines, loops, branches, cycles and arcs in every
// plane, from fixed seeds (tests/tools/control_flow_generator.cpp), each read by rs274 and by
// SplinePost and compared move by move.
TEST(Conformance, GeneratedProgramsReadAsLinuxCncsInterpreterReadsThem)
{
    if (!sp::testing::rs274Available())
        GTEST_SKIP() << "rs274 not found (Debian package linuxcnc-uspace)";
    readGeneratedAsRs274("control-flow", sp::testgen::makeControlFlowProgram, 500);
}

// Programs that move through coordinate systems (tests/tools/offset_generator.cpp): work
// offsets set and selected, local offsets, machine coordinates and homes, read as rs274 reads
// them, in the program's coordinates of each move.
TEST(Conformance, GeneratedOffsetProgramsReadAsLinuxCncsInterpreterReadsThem)
{
    if (!sp::testing::rs274Available())
        GTEST_SKIP() << "rs274 not found (Debian package linuxcnc-uspace)";
    readGeneratedAsRs274("offset", sp::testgen::makeOffsetProgram, 200);
}

// Fanuc-style subprograms (tests/tools/subprogram_generator.cpp): M98 calls with L repeats from
// the main program and from subprograms, M99 returns, read as rs274 runs them.
TEST(Conformance, GeneratedSubprogramProgramsReadAsLinuxCncsInterpreterReadsThem)
{
    if (!sp::testing::rs274Available())
        GTEST_SKIP() << "rs274 not found (Debian package linuxcnc-uspace)";
    readGeneratedAsRs274("subprogram", sp::testgen::makeSubprogramProgram, 200);
}

// Forms the reader read otherwise than rs274 until they were measured one by one, each read
// as rs274 reads it: an O-word call whose number is an expression, a named parameter read on
// the line that assigns it (its old value, or 0), M2 inside a subroutine, M98 L0 inside a
// subprogram (its call left open), G28 X0 homing X only.
TEST(Conformance, FormsOnceReadOtherwiseReadAsRs274)
{
    if (!sp::testing::rs274Available())
        GTEST_SKIP() << "rs274 not found (Debian package linuxcnc-uspace)";
    const char* programs[] = {
        "G21 F100\n#1 = 100\no[#1] call\nM2\no100 sub\nG1 X2\no100 endsub\n",
        "G21 F100\n#<a> = 2 G1 X#<a> Y1\n#<a> = 5 G1 X#<a>\n#1 = 3 G1 X#1\nG1 X#1 Y#<a>\nM2\n",
        "G21 F100\no100 sub\nG1 X1\nM2\no100 endsub\no100 call\nG1 X5\nM2\n",
        "G21 G90\nG0 X0 Y0 Z5\nF800\nM98 P100\nG1 X1\nM30\nO100\nM98 P101 L0\nG0 X-6 Y1\nM99\nO101\nG1 X3\nM99\n",
        "G21 G90 F100\nG0 X3 Y4 Z5\nG28 X0\nG1 Y1\nG30\nG1 X1 Y1 Z1\nM2\n",
    };
    const std::vector<Rs274Comparison> compared = compareForms("forms", programs, std::size(programs));
    for (std::size_t k = 0; k < compared.size(); ++k) {
        EXPECT_EQ(compared[k].refused, "") << programs[k];
        EXPECT_EQ(compared[k].diff, "") << programs[k];
    }
}

namespace {

// The g01 export of a program read with `options` (its tool table): the compensated path.
std::string compensatedExport(const fs::path& path, const sp::gcode::ReadOptions& read)
{
    sp::pipeline::PipelineOptions base;
    base.tools = read.tools;
    const auto options = sp::pipeline::optionsForExport(base, sp::pipeline::OutputFormat::G01, 6);
    auto program = sp::gcode::readProgramFile(path.string(), options.readOptions());
    if (!program.ok())
        return {};
    auto r = sp::pipeline::runPipelineOnProgram(std::move(program).value(), options, nullptr, nullptr);
    return r.ok() ? sp::pipeline::renderOutput(r.value(), options, sp::pipeline::OutputFormat::G01, 6).text : "";
}

} // namespace

// Contours cut under cutter radius compensation (tests/tools/compensation_generator.cpp): left
// and right, lines and arcs, inside and outside corners, entry arcs, plunges, incremental moves,
// G40 exits, in G17 and G18, mm and inch, with tools of three diameters. Each is read as rs274
// reads it (the compensated path, with the arcs LinuxCNC adds at outside corners), or refused
// by both with LinuxCNC's message (a gouge, a tool too large for an arc).
TEST(Conformance, GeneratedCompensationProgramsReadAsLinuxCncsInterpreterReadsThem)
{
    if (!sp::testing::rs274Available())
        GTEST_SKIP() << "rs274 not found (Debian package linuxcnc-uspace)";
    const fs::path dir = sp::testing::processTempPath("generated_compensation");
    fs::create_directories(dir);
    const std::string toolTable = sp::testing::writeCompensationToolTable((dir / "tools.tbl").string());
    sp::gcode::ReadOptions options;
    options.tools = sp::testing::compensationTools();
    constexpr unsigned kCount = 300;
    std::size_t identical = 0, refused = 0, moves = 0, exportsRun = 0;
    for (unsigned seed = 1; seed <= kCount; ++seed) {
        const fs::path path = dir / ("gen" + std::to_string(seed) + ".ngc");
        std::ofstream(path) << sp::testgen::makeCompensationProgram(seed);
        const Rs274Comparison c = compareWithRs274(path, toolTable, options);
        if (!c.refused.empty()) {
            EXPECT_TRUE(c.bothRefuse) << "seed " << seed << ": " << c.refused;
            refused += c.bothRefuse;
            continue;
        }
        EXPECT_EQ(c.diff, "") << "seed " << seed;
        identical += c.diff.empty();
        moves += c.moves;
        // What reaches the machine: the g01 export, without G41/G42, runs on LinuxCNC as the
        // program runs compensated (one in five, to keep the test short).
        if (seed % 5 == 0 && c.diff.empty()) {
            const fs::path out = dir / ("gen" + std::to_string(seed) + ".g01.ngc");
            std::ofstream(out) << compensatedExport(path, options);
            const sp::testing::Rs274Result back = sp::testing::runRs274(out.string(), toolTable);
            ASSERT_TRUE(back.ok) << back.error;
            // Printed at 4 decimals, a coordinate the export wrote at 6 may round the other way (one
            // unit of the last decimal); its F words have 3 decimals.
            EXPECT_EQ(sp::testing::compareMoves(c.canon, back.moves, 1e-3), "") << "seed " << seed << " export " << out;
            exportsRun += 1;
        }
    }
    std::printf("[ TALLY    ] %u generated compensation programs: %zu read identically (%zu moves), %zu refused "
                "by both with rs274's message; %zu g01 exports run by rs274 as the program compensated\n",
                kCount, identical, moves, refused, exportsRun);
    EXPECT_GE(identical, kCount / 2) << "most generated contours cut without gouging";
    if (!::testing::Test::HasFailure())
        fs::remove_all(dir);
}

// LinuxCNC's examples that use cutter radius compensation, read with a real radius (tools 1–20 of
// 1/16 inch) rather than the examples' usual table of zero diameters: the compensated path, as
// rs274 computes it.
TEST(Conformance, ExamplesWithCompensationReadAsRs274CompensatesThem)
{
    if (!sp::testing::rs274Available())
        GTEST_SKIP() << "rs274 not found (Debian package linuxcnc-uspace)";
    const fs::path nc = ncFilesDir();
    if (nc.empty())
        GTEST_SKIP() << "LinuxCNC's ncfiles not found";
    const fs::path dir = sp::testing::processTempPath("example_compensation");
    fs::create_directories(dir);
    const std::string toolTable = (dir / "tools.tbl").string();
    sp::gcode::ReadOptions options;
    {
        std::ofstream o(toolTable);
        for (int t = 1; t <= 20; ++t) {
            o << "T" << t << " P" << t << " D0.0625 Z0\n";
            options.tools.diameters[t] = 0.0625 * sp::util::kMmPerInch;
        }
    }
    std::size_t read = 0;
    for (const char* name : {"comp.ngc", "comp311.ngc", "comp311_2.ngc", "comp-g1.ngc", "lathecomp.ngc",
                             "gmoccapy_2_tools_with_cutter_radius_compensation.ngc", "mmount.ngc"}) {
        if (!fs::exists(nc / name))
            continue;
        fs::copy_file(nc / name, dir / name, fs::copy_options::overwrite_existing);
        const Rs274Comparison c = compareWithRs274(dir / name, toolTable, options);
        EXPECT_EQ(c.refused, "") << name;
        EXPECT_EQ(c.diff, "") << name;
        std::printf("%-56s %s: %zu moves\n", name, c.refused.empty() && c.diff.empty() ? "identical" : "DIFFERS", c.moves);
        read += c.refused.empty();
        // Its g01 export, without G41/G42, runs on rs274 as the program does compensated.
        const fs::path out = dir / (std::string(name) + ".g01.ngc");
        std::ofstream(out) << compensatedExport(dir / name, options);
        const sp::testing::Rs274Result back = sp::testing::runRs274(out.string(), toolTable);
        ASSERT_TRUE(back.ok) << back.error;
        EXPECT_EQ(sp::testing::compareMoves(c.canon, back.moves, 1e-4), "") << name << " export " << out;
    }
    EXPECT_GT(read, 0u) << "none of the examples found in " << nc;
    if (!::testing::Test::HasFailure())
        fs::remove_all(dir);
}

// Forms rs274 refuses that the reader once read: M98 without P, an o-word subroutine called with
// M98 (LinuxCNC will not mix the two styles), cutter compensation turned on twice. Both refuse
// them, with rs274's message.
TEST(Conformance, FormsRefusedAsRs274RefusesThem)
{
    if (!sp::testing::rs274Available())
        GTEST_SKIP() << "rs274 not found (Debian package linuxcnc-uspace)";
    const char* programs[] = {
        "G21 F100\nM98\nG1 X1\nM30\n",
        "G21 F100\no100 sub\nG1 X1\no100 endsub\nM98 P100\nM30\nO100\nG1 X2\nM99\n",
        "G21 F100\nM98 P100\nM30\no100 sub\nG1 X2\no100 endsub\n",
        "G21 F100\nG0 X-10\nG41 D1\nG1 X0\nG42 D1\nM2\n",
    };
    const std::vector<Rs274Comparison> compared = compareForms("refused_forms", programs, std::size(programs));
    for (std::size_t k = 0; k < compared.size(); ++k)
        EXPECT_TRUE(compared[k].bothRefuse) << programs[k] << compared[k].refused;
}
