#include "core/export/path_json.h"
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

TEST(Inspection, SamplesFollowThePlanAndTheSetpointStream)
{
    PipelineOptions o;
    std::vector<std::size_t> live;
    o.liveFitStats = [&](const sp::fitting::FitStats& s) { live.push_back(s.splines); };
    o.checkSetpoints = true;
    auto r = runPipeline(samplePath(), o);
    ASSERT_TRUE(r.ok() && r->setpointCheck);
    // The report carries what the check measured.
    const json report = json::parse(makeReport(*r, o));
    EXPECT_EQ(report["plan"]["setpoint_check"]["points"], r->setpointCheck->points);
    EXPECT_EQ(report["plan"]["interpolation_points"], r->setpointCheck->points)
        << "the count from the plan alone is the stream's";
    EXPECT_LE(report["plan"]["setpoint_check"]["max_axis_acc_ratio"].get<double>(), 1.005);
    EXPECT_NEAR(r->setpointCheck->duration, r->plan.time, o.machine.period);
    // Live statistics arrive while fitting and only grow.
    ASSERT_GE(live.size(), 10u);
    EXPECT_TRUE(std::is_sorted(live.begin(), live.end()));
    EXPECT_LE(live.back(), r->path.stats.splines);
    // Every counted breaking and feature point has its position.
    EXPECT_EQ(r->path.breakingPoints.size(), r->path.stats.breakingPoints);
    EXPECT_EQ(r->path.featurePoints.size(), r->path.stats.featurePoints);

    const Inspection in = inspect(*r, o);
    // The original polyline: every motion ends at a vertex carrying its source line.
    ASSERT_GE(in.original.points.size(), r->program.motions.size());
    EXPECT_EQ(in.original.points.back(), r->program.motions.back().end);
    EXPECT_EQ(in.original.line.back(), r->program.motionLine(r->program.motions.size() - 1));
    // The fitted samples: arc length grows; the planned speed never exceeds the cap or the VLC.
    const auto& f = in.fitted;
    ASSERT_GT(f.points.size(), 1000u);
    EXPECT_TRUE(std::is_sorted(f.s.begin(), f.s.end()));
    const auto& p = in.profile;
    for (std::size_t i = 0; i < p.s.size(); ++i) {
        EXPECT_LE(p.v[i], p.cap[i] * (1 + 1e-6) + 1e-9) << "at s = " << p.s[i];
        EXPECT_LE(p.cap[i], p.vlc[i] * (1 + 1e-9) + 1e-9) << "at s = " << p.s[i];
    }
    EXPECT_GT(in.maxSpeed, 10.0f);
    // The stream: one row per setpoint, within the axis bounds, ending where the path ends.
    const auto& sp = in.setpoints;
    EXPECT_EQ(sp.stride, 1u);
    EXPECT_EQ(sp.count, r->setpointCheck->points);
    EXPECT_EQ(sp.t.size(), r->setpointCheck->points);
    double worst = 0;
    for (std::size_t i = 0; i < sp.t.size(); ++i)
        worst = std::max({worst, std::abs(sp.ax[i]) / sp.bounds.x(), std::abs(sp.ay[i]) / sp.bounds.y(),
                          std::abs(sp.az[i]) / sp.bounds.z()});
    EXPECT_NEAR(worst, r->setpointCheck->maxAxisAccRatio, 1e-12);
    EXPECT_NEAR(sp.s.back(), f.s.back(), 0.01 * f.s.back());
    EXPECT_EQ(nearestByArcLength(f, f.s.back() + 1), f.s.size() - 1);
    EXPECT_EQ(nearestByArcLength(f, -1), 0u);
}

TEST(Inspection, ALongStreamIsGroupedAndKeepsItsPeaks)
{
    PipelineOptions o;
    o.machine.period = 1e-5; // 100 kHz: millions of setpoints on the sample
    o.checkSetpoints = true;
    auto r = runPipeline(samplePath(), o);
    ASSERT_TRUE(r.ok() && r->setpointCheck);
    ASSERT_GT(r->setpointCheck->points, kMaxSetpointRows);
    const Inspection in = inspect(*r, o);
    const auto& sp = in.setpoints;
    EXPECT_GT(sp.stride, 1u);
    EXPECT_EQ(sp.count, r->setpointCheck->points);
    EXPECT_LE(sp.t.size(), kMaxSetpointRows + 2);
    EXPECT_TRUE(std::is_sorted(sp.t.begin(), sp.t.end()));
    double worst = 0;
    for (std::size_t i = 0; i < sp.t.size(); ++i)
        worst = std::max({worst, std::abs(sp.ax[i]) / sp.bounds.x(), std::abs(sp.ay[i]) / sp.bounds.y(),
                          std::abs(sp.az[i]) / sp.bounds.z()});
    EXPECT_NEAR(worst, r->setpointCheck->maxAxisAccRatio, 1e-12);
}

TEST(PathJson, ReadsBackWhatItWrites)
{
    PipelineOptions o;
    auto r = runPipeline(samplePath(), o);
    ASSERT_TRUE(r.ok());
    const std::string text = sp::exporting::pathToJson(r->program, r->path, o.tolerance, &r->plan);
    auto doc = sp::exporting::readPathJson(text, "vase.path.json");
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    ASSERT_EQ(doc->segments.size(), r->path.segments.size());
    EXPECT_EQ(doc->toleranceMm, o.tolerance);
    for (std::size_t i = 0; i < doc->segments.size(); ++i) {
        const auto& a = doc->segments[i];
        const auto& b = r->path.segments[i];
        ASSERT_EQ(a.type, b.type) << i;
        EXPECT_LT((a.end - b.end).norm(), 1e-12) << i;
        EXPECT_EQ(a.firstLine, b.firstLine);
        if (a.type == sp::fitting::SegmentType::BSpline) {
            EXPECT_EQ(a.spline.knots, r->path.splines[static_cast<std::size_t>(b.spline)].knots);
        }
    }
}

TEST(PathJson, BadDocumentsAreLocated)
{
    auto syntax = sp::exporting::readPathJson("{\"format\": \"splinepost-path\",\n \"version\": 1,\n \"segments\": [}", "p.json");
    ASSERT_FALSE(syntax.ok());
    EXPECT_EQ(syntax.error().code, sp::util::ErrorCode::BadInput);
    ASSERT_EQ(syntax.error().diagnostics.size(), 1u);
    EXPECT_EQ(syntax.error().diagnostics[0].line, 3u);
    const std::string head = "{\"format\": \"splinepost-path\", \"version\": 1, \"segments\": [";
    const char* bad[] = {
        "{\"type\": \"bspline\", \"degree\": 2, \"knots\": [0, 0, 0, 1], \"control_points\": [[0,0,0],[1,0,0],[2,0,0]]}",
        "{\"type\": \"line\", \"start\": [0, 0], \"end\": [1, 0, 0]}",
        "{\"type\": \"circle\"}",
        "{\"type\": \"line\", \"start\": [0, 0, 0], \"end\": [1, 0, 0]}, {\"type\": \"line\", \"start\": [5, 0, 0], \"end\": [6, 0, 0]}",
        "{\"type\": \"arc\", \"start\": [0,0,0], \"end\": [0,0,0], \"center\": [1,0,0], \"plane\": \"XZ\", \"direction\": \"cw\"}",
    };
    for (const char* seg : bad) {
        auto r = sp::exporting::readPathJson(head + seg + "]}", "p.json");
        ASSERT_FALSE(r.ok()) << seg;
        EXPECT_NE(r.error().message.find("segment "), std::string::npos) << r.error().message;
    }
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
