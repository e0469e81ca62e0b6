#include "core/export/path_json.h"
#include "core/fitting/fitter.h"
#include "core/util/error.h"
#include "core/gcode/reader.h"
#include "core/pipeline/inspection.h"
#include "core/pipeline/pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

using nlohmann::json;
using namespace sp::pipeline;

namespace {
std::string samplePath() { return std::string(SPLINEPOST_SOURCE_DIR) + "/resources/samples/vase.ngc"; }
} // namespace

TEST(Pipeline, SampleFitsWithinToleranceAndCompresses)
{
    PipelineOptions o;
    auto r = runPipeline(samplePath(), o);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const auto& fs = r->path.stats;
    EXPECT_GT(r->programStats.g01Segments, 8000u);
    EXPECT_LE(fs.maxDeviation, o.tolerance);
    EXPECT_GT(fs.splines, 0u);
    EXPECT_LT((fs.pieces + fs.lines) * 3, r->programStats.g01Segments)
        << "a smooth vase finish compresses at least 3:1";
    const json report = json::parse(makeReport(*r, o));
    EXPECT_EQ(report["input"]["g01_segments"], r->programStats.g01Segments);
    EXPECT_EQ(report["fit"]["splines"], fs.splines);
    EXPECT_LE(report["fit"]["max_deviation_mm"].get<double>(), 0.01);
    for (const char* key : {"tolerance_mm", "pieces", "lines", "breaking_points", "feature_points",
                            "compression_ratio", "piece_compression_ratio", "seconds"})
        EXPECT_TRUE(report["fit"].contains(key)) << key;
    for (const char* key : {"path", "lines", "motion_blocks", "g01_segments", "points"})
        EXPECT_TRUE(report["input"].contains(key)) << key;
    for (const char* key : {"cycle_time_s", "feed_time_s", "interpolation_points", "seconds", "machine"})
        EXPECT_TRUE(report["plan"].contains(key)) << key;
    // The stream is run only when asked for.
    EXPECT_FALSE(r->setpointCheck.has_value());
    EXPECT_FALSE(report["plan"].contains("setpoint_check"));
    EXPECT_GT(report["plan"]["cycle_time_s"].get<double>(), report["plan"]["feed_time_s"].get<double>() * 0.999);
    // Every setpoint is a period apart, so the count follows from the cycle time.
    EXPECT_NEAR(report["plan"]["interpolation_points"].get<double>(),
                std::ceil(report["plan"]["motion_time_s"].get<double>() / o.machine.period) + 1, 1.0);
    EXPECT_EQ(report["plan"]["machine"]["format"], "splinepost-machine");
    EXPECT_EQ(report["plan"]["passes"]["steps"], r->plan.passes.steps);
    EXPECT_GE(report["plan"]["passes"]["steps"].get<std::size_t>(), r->plan.pieces.size());
    EXPECT_EQ(report["plan"]["passes"]["forward_curves"], r->plan.passes.forwardCurves);
    EXPECT_EQ(report["plan"]["pieces"], r->plan.pieces.size());
    EXPECT_GE(report["plan"]["pieces"].get<std::size_t>(), fs.pieces + fs.lines);
}

TEST(Pipeline, PathJsonChainsAndCoversTheProgram)
{
    PipelineOptions o;
    auto r = runPipeline(samplePath(), o);
    ASSERT_TRUE(r.ok());
    const json doc = json::parse(sp::exporting::pathToJson(r->program, r->path, o.tolerance, &r->plan));
    EXPECT_EQ(doc["format"], "splinepost-path");
    EXPECT_EQ(doc["version"], 1);
    EXPECT_EQ(doc["units"], "mm");
    const auto& segs = doc["segments"];
    ASSERT_FALSE(segs.empty());
    std::vector<double> prevEnd;
    int lastLine = 0;
    for (const auto& s : segs) {
        std::vector<double> start, end;
        if (s["type"] == "bspline") {
            EXPECT_EQ(s["degree"], 2);
            EXPECT_EQ(s["knots"].size(), s["control_points"].size() + 3);
            start = s["control_points"].front().get<std::vector<double>>();
            end = s["control_points"].back().get<std::vector<double>>();
        } else {
            start = s["start"].get<std::vector<double>>();
            end = s["end"].get<std::vector<double>>();
        }
        if (!prevEnd.empty()) {
            for (int a = 0; a < 3; ++a)
                EXPECT_NEAR(start[static_cast<std::size_t>(a)], prevEnd[static_cast<std::size_t>(a)], 1e-12);
        }
        prevEnd = end;
        const auto lines = s["source_lines"].get<std::vector<int>>();
        EXPECT_LE(lines[0], lines[1]);
        EXPECT_GT(lines[0], lastLine - 1) << "segments in program order";
        lastLine = lines[1];
        EXPECT_TRUE(s.contains("feed"));
        // The planned motion: its time span and speeds at the ends of its stretches.
        ASSERT_TRUE(s.contains("plan"));
        const auto t = s["plan"]["t"].get<std::vector<double>>();
        ASSERT_EQ(t.size(), 2u);
        EXPECT_LE(t[0], t[1]);
        EXPECT_GE(s["plan"]["v"].size(), 2u);
        for (const auto& tv : s["plan"]["v"]) {
            EXPECT_GE(tv[0].get<double>(), t[0] - 1e-12);
            EXPECT_LE(tv[0].get<double>(), t[1] + 1e-12);
            EXPECT_GE(tv[1].get<double>(), 0.0);
        }
    }
    EXPECT_TRUE(segs.front().value("rapid", false)) << "the sample starts with a rapid";
}

TEST(Pipeline, MissingInputAndBadOptions)
{
    PipelineOptions o;
    auto missing = runPipeline("/nonexistent/program.ngc", o);
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().code, sp::util::ErrorCode::InputMissing);
    o.tolerance = 0;
    auto bad = runPipeline(samplePath(), o);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().code, sp::util::ErrorCode::InvalidOptions);
}

TEST(Pipeline, CancelStopsTheRun)
{
    sp::util::CancelToken cancel;
    cancel.cancel();
    PipelineOptions o;
    auto r = runPipeline(samplePath(), o, nullptr, &cancel);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, sp::util::ErrorCode::Cancelled);
}

TEST(Pipeline, DwellsCountInTheCycleTime)
{
    const std::string moves = "G21 G90\nG0 X0 Y0 Z0\nG1 X10 F600\n";
    auto without = runPipelineOnProgram(*sp::gcode::readProgram(moves + "G1 X20\n", {}), PipelineOptions{});
    auto with = runPipelineOnProgram(*sp::gcode::readProgram(moves + "G4 P2.5\nG1 X20\n", {}), PipelineOptions{});
    ASSERT_TRUE(without.ok() && with.ok());
    EXPECT_NEAR(cycleTime(*with) - cycleTime(*without), 2.5, 1e-9);
    const json report = json::parse(makeReport(*with, PipelineOptions{}));
    EXPECT_DOUBLE_EQ(report["plan"]["dwell_s"].get<double>(), 2.5);
    EXPECT_NEAR(report["plan"]["cycle_time_s"].get<double>(),
                report["plan"]["motion_time_s"].get<double>() + 2.5, 1e-12);
}

TEST(Pipeline, TheChoiceOfRepresentationUsesTheFitsPolylineAndChoosesAsWithout)
{
    // Two runs: a 3D zig-zag of straight legs, each written as five collinear moves, turning
    // 20° at every corner (its polyline, a segment per leg, is cheaper than legs and blends),
    // and a smooth arc of G1 moves (its fit is cheaper), split by a rapid.
    std::string text = "G21 G90 G17\nG0 X0 Y0 Z1\nG1 Z0 F600\n";
    double x = 0.0, y = 0.0, z = 0.0;
    for (int leg = 0; leg < 12; ++leg) {
        const double th = (leg % 2 ? 10.0 : -10.0) * 3.14159265358979 / 180.0;
        for (int k = 0; k < 5; ++k) {
            x += std::cos(th);
            y += std::sin(th);
            z -= 0.05;
            text += "G1 X" + std::to_string(x) + " Y" + std::to_string(y) + " Z" + std::to_string(z) + "\n";
        }
    }
    text += "G0 Z1\nG0 X50 Y0\nG1 Z0\n";
    for (int i = 1; i <= 90; ++i)
        text += "G1 X" + std::to_string(50.0 + 20.0 * std::sin(i * 0.02)) + " Y" +
                std::to_string(20.0 - 20.0 * std::cos(i * 0.02)) + "\n";
    text += "M2\n";
    auto program = sp::gcode::readProgram(text, {});
    ASSERT_TRUE(program.ok());
    PipelineOptions o;
    auto fitted = sp::fitting::fitProgram(*program, o.machine, o.fitOptions());
    ASSERT_TRUE(fitted.ok());
    const sp::fitting::FittedPath& path = *fitted;
    ASSERT_EQ(path.polylineStart.size(), path.stats.runs + 1);
    EXPECT_EQ(path.polylineKeep.size() - path.stats.runs, path.stats.douglasPeuckerSegments)
        << "each run's polyline has one vertex more than segments";
    RepresentationOptions ro;
    ro.tolerance = o.fitOptions().tolerance;
    sp::fitting::FittedPath withKept = path, without = path;
    without.polylineKeep.clear();
    without.polylineStart.clear();
    const RepresentationStats a = chooseRepresentation(*program, withKept, o.machine, ro);
    const RepresentationStats b = chooseRepresentation(*program, without, o.machine, ro);
    EXPECT_EQ(a.runs, 2u);
    EXPECT_EQ(a.runsAsPolyline, 1u) << "the jagged run as its polyline, the arc as fitted";
    EXPECT_EQ(a.runsAsPolyline, b.runsAsPolyline);
    EXPECT_EQ(a.polylineBlocks, b.polylineBlocks);
    EXPECT_EQ(a.chosenBlocks, b.chosenBlocks);
    ASSERT_EQ(withKept.segments.size(), without.segments.size());
    for (std::size_t i = 0; i < withKept.segments.size(); ++i) {
        EXPECT_EQ(withKept.segments[i].type, without.segments[i].type) << i;
        EXPECT_EQ(withKept.segments[i].start, without.segments[i].start) << i;
        EXPECT_EQ(withKept.segments[i].end, without.segments[i].end) << i;
    }
    // And it is the fit's polyline that is used: one kept for the zig-zag (its first run)
    // with a vertex fewer is what is written.
    sp::fitting::FittedPath altered = path;
    const std::size_t n0 = altered.polylineStart[1] - altered.polylineStart[0];
    ASSERT_GE(n0, 3u);
    altered.polylineKeep.erase(altered.polylineKeep.begin() + 1);
    for (std::size_t r = 1; r < altered.polylineStart.size(); ++r)
        --altered.polylineStart[r];
    const RepresentationStats c = chooseRepresentation(*program, altered, o.machine, ro);
    EXPECT_EQ(c.polylineBlocks + 1, a.polylineBlocks);
}

// On LinuxCNC its planner spends at least kLinuxCncG51Periods servo periods on every G5.1, so
// a run of short spans at a high feed runs faster as its polyline, and at a low feed (each
// span longer in time than that) as its fit; both --optimize modes write that. A flat wavy run
// of 0.3 mm segments, 10.5 mm waves.
TEST(Pipeline, TimeOnLinuxCncWritesShortSpansAtHighFeedAsThePolyline)
{
    std::string text = "G21 G90 G17\nG0 X0 Y0 Z1\nG1 Z0 F200\n";
    for (int i = 1; i <= 400; ++i) {
        const double x = 0.3 * i;
        text += "G1 X" + std::to_string(x) + " Y" + std::to_string(0.5 * std::sin(0.6 * x)) + "\n";
    }
    text += "G0 Z1\nM2\n";
    auto program = sp::gcode::readProgram(text, {});
    ASSERT_TRUE(program.ok());
    EXPECT_EQ(sp::exporting::linuxCncSeconds(0.3, true, 1000.0, 0.001), sp::exporting::kLinuxCncG51Periods * 0.001);
    EXPECT_EQ(sp::exporting::linuxCncSeconds(0.3, false, 1000.0, 0.001), sp::exporting::kLinuxCncMovePeriods * 0.001);
    EXPECT_EQ(sp::exporting::linuxCncSeconds(3.0, true, 10.0, 0.001), 0.3);
    auto run = [&](double feed, bool ignoreProgramFeed, Optimize optimize) {
        PipelineOptions o;
        o.machine.maxFeed = feed;
        o.ignoreProgramFeed = ignoreProgramFeed;
        o.representFor = sp::exporting::GcodeDialect::LinuxCnc;
        o.exportDefaultDecimals = true;
        o.optimize = optimize;
        o.arcs = false; // splines, not arcs (an arc, like a line, takes two periods at least)
        auto r = runPipelineOnProgram(*program, o, nullptr, nullptr);
        EXPECT_TRUE(r.ok());
        return r.ok() && r->representation ? *r->representation : RepresentationStats{};
    };
    // F10000: each span of the fit would take 24 ms where the polyline's segments take 2 ms
    // or their length at the feed.
    const RepresentationStats fast = run(10000.0 / 60.0, true, Optimize::Time);
    EXPECT_EQ(fast.runs, 1u);
    EXPECT_EQ(fast.runsAsPolyline, 1u);
    // The polyline: Douglas–Peucker's, or LinuxCNC's own merge where that plans faster.
    EXPECT_LE(fast.chosenBlocks, fast.polylineBlocks);
    EXPECT_EQ(fast.chosenBlocks < fast.polylineBlocks, fast.runsAsLinuxCncMerge == 1u);
    EXPECT_LT(fast.fitBlocks, fast.chosenBlocks) << "fewer blocks as fitted: blocks would keep the fit";
    // Blocks too writes the polyline where LinuxCNC would hold the fewer spans back (by more
    // than it resolves): its polyline with fewer lines.
    const RepresentationStats fewest = run(10000.0 / 60.0, true, Optimize::Blocks);
    EXPECT_EQ(fewest.runsAsPolyline, 1u);
    EXPECT_LE(fewest.chosenBlocks, fast.chosenBlocks);
    EXPECT_LE(fewest.chosenBlocks, fewest.polylineBlocks);
    // The program's F200 (3.3 mm/s): every span takes longer than 24 ms at the feed, and both
    // keep the fit.
    const RepresentationStats slow = run(10000.0 / 60.0, false, Optimize::Time);
    EXPECT_EQ(slow.runsAsPolyline, 0u);
    const RepresentationStats slowBlocks = run(10000.0 / 60.0, false, Optimize::Blocks);
    EXPECT_EQ(slowBlocks.runsAsPolyline, 0u);
    EXPECT_LT(slowBlocks.chosenBlocks, fewest.chosenBlocks);
}

// A programmed feed above the machine's maximum is planned at the maximum: the run says so once,
// at the first such move, with the cap and how many more there are.
TEST(Pipeline, FeedsAboveTheMachineAreNamedOnce)
{
    auto program = sp::gcode::readProgram("G21 G90\nG0 X0 Y0 Z0\nG1 X10 F500\nG1 X20 F12000\nG1 X30\nM2\n", {});
    ASSERT_TRUE(program.ok());
    PipelineOptions o;
    o.machine.maxFeed = 100.0; // 6000 mm/min
    auto r = runPipelineOnProgram(std::move(program).value(), o);
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r->program.warnings.size(), 1u);
    const auto& w = r->program.warnings.front();
    EXPECT_EQ(w.line, 4u);
    EXPECT_NE(w.message.find("F12000 mm/min is above the machine's maximum feed of 6000 mm/min: this and 1 more"),
              std::string::npos)
        << w.message;
    o.ignoreProgramFeed = true;
    auto quiet = runPipelineOnProgram(std::move(sp::gcode::readProgram("G0 X0 Y0 Z0\nG1 X1 F12000\n", {}).value()), o);
    ASSERT_TRUE(quiet.ok());
    EXPECT_TRUE(quiet->program.warnings.empty()) << "the machine's feed is asked for";
}
