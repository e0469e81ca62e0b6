// Differential testing against LinuxCNC's own interpreter: `rs274` (Debian linuxcnc-uspace) reads
// every program LinuxCNC ships as an example (`.../ncfiles/*.ngc`) and every G-code program of the
// shared corpus, and prints its canonical motion; SplinePost's reading of the same program must
// give the same moves, one for one: STRAIGHT_TRAVERSE, STRAIGHT_FEED and ARC_FEED (end, centre,
// turns, plane, axis end) to the printed precision, the feed of every feed move, and a spline
// (NURBS_FEED) where a G5.1/G5.2 is. A program rs274 reads that SplinePost refuses or reads
// differently fails the test unless it is on the list below, with its reason. The tally is
// printed. Skipped with a message where rs274 or the folders are absent.
#include "core/gcode/reader.h"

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
        const sp::testing::Rs274Result canon = sp::testing::runRs274(path.string(), toolTable);
        ASSERT_TRUE(canon.ok) << "the generator wrote a program rs274 refuses (seed " << seed << "): " << canon.error;
        auto ours = sp::gcode::readProgramFile(path.string());
        ASSERT_TRUE(ours.ok()) << "seed " << seed << ": "
                               << (ours.error().diagnostics.empty() ? ours.error().message
                                                                    : ours.error().diagnostics.front().format());
        const std::string diff = sp::testing::compareMoves(canon.moves, sp::testing::canonicalMoves(*ours));
        EXPECT_TRUE(diff.empty()) << "seed " << seed << ": " << diff;
        identical += diff.empty();
        moves += canon.moves.size();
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
