#include "core/export/path_json.h"
#include "core/util/error.h"
#include "core/gcode/reader.h"
#include "core/pipeline/inspection.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/representation.h"
#include "tests/tools/program_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

using nlohmann::json;
using namespace sp::pipeline;

namespace {
std::string samplePath() { return std::string(SPLINEPOST_SOURCE_DIR) + "/resources/samples/vase.ngc"; }
} // namespace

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

namespace {

/// The mixed-elements program, fitted and planned as a Fanuc export would be, with the
/// original program planned beside it.
struct MixedRun {
    PipelineOptions options;
    PipelineResult result;
    Inspection inspection;
};

MixedRun runMixed()
{
    MixedRun m;
    m.options.planOriginal = true;
    auto program = sp::gcode::readProgram(sp::testgen::makeMixedElementsProgram(), {});
    EXPECT_TRUE(program.ok());
    auto r = runPipelineOnProgram(std::move(program).value(), m.options);
    EXPECT_TRUE(r.ok());
    m.result = std::move(r).value();
    m.inspection = inspect(m.result, m.options);
    return m;
}

/// Distance from q to the nearest G1 move of the program (all of them).
double bruteDeviation(const sp::gcode::Program& p, const sp::geometry::Vec3& q)
{
    double best = 1e300;
    for (std::size_t mi = 0; mi < p.motions.size(); ++mi) {
        if (p.motions[mi].type != sp::gcode::MotionType::Linear)
            continue;
        const sp::geometry::Vec3 a = p.motionStart(mi), d = p.motions[mi].end - a;
        const double len2 = d.squaredNorm();
        const double t = len2 > 0 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, (a + t * d - q).norm());
    }
    return best;
}

} // namespace

TEST(Inspection, TellsTheElementsApartAndMarksStopsRunsAndTheSlowestPlace)
{
    const MixedRun m = runMixed();
    const auto& r = m.result;
    const auto& in = m.inspection;
    const auto& f = in.fitted;
    ASSERT_GT(f.points.size(), 100u);
    ASSERT_EQ(f.element.size(), f.points.size());
    ASSERT_EQ(f.deviation.size(), f.points.size());
    ASSERT_EQ(f.t.size(), f.points.size());
    // One of each: the fit made a spline with blends, an arc and lines; the G2 and the rapids
    // pass through.
    EXPECT_GE(r.path.stats.arcs, 1u);
    EXPECT_GE(r.path.stats.blendedCorners, 1u);
    std::size_t count[6] = {};
    for (std::size_t i = 0; i < f.points.size(); ++i)
        if (f.kind[i] != ToolpathSamples::StripStart)
            ++count[f.element[i]];
    for (int k = 0; k < 6; ++k)
        EXPECT_GT(count[k], 0u) << "element kind " << k;
    // The blends the fit counted are the spans it marked: one or two per blended corner.
    std::size_t blendSpans = 0;
    for (const auto& info : r.path.splineInfo) {
        EXPECT_TRUE(std::is_sorted(info.blendSpans.begin(), info.blendSpans.end()));
        blendSpans += info.blendSpans.size();
    }
    EXPECT_GE(blendSpans, r.path.stats.blendedCorners);
    EXPECT_LE(blendSpans, 2 * r.path.stats.blendedCorners);
    // The arc samples lie on the flat half circle (Z = 0, 10 mm from (30, 10)).
    for (std::size_t i = 0; i < f.points.size(); ++i)
        if (f.kind[i] == ToolpathSamples::Feed && f.element[i] == static_cast<std::uint8_t>(ElementKind::Arc)) {
            EXPECT_NEAR(f.points[i].z(), 0.0, 1e-9);
            EXPECT_NEAR(std::hypot(f.points[i].x() - 30.0, f.points[i].y() - 10.0), 10.0, 0.01);
        }
    // The deviation is the distance to the program's G1 moves (within the tolerance), as a
    // search of all of them finds it.
    for (std::size_t i = 0; i < f.points.size(); ++i)
        if (f.element[i] != static_cast<std::uint8_t>(ElementKind::Rapid) &&
            f.element[i] != static_cast<std::uint8_t>(ElementKind::PassedThrough)) {
            EXPECT_NEAR(f.deviation[i], bruteDeviation(r.program, f.points[i]), 1e-6) << "vertex " << i;
            EXPECT_LE(f.deviation[i], m.options.tolerance * (1 + 1e-6));
        }
    EXPECT_NEAR(in.maxDeviation, r.path.stats.maxDeviation, 0.2 * m.options.tolerance);
    // Time goes forward and ends with the plan.
    EXPECT_TRUE(std::is_sorted(f.t.begin(), f.t.end()));
    EXPECT_NEAR(f.t.back(), r.plan.time, 1e-9);
    EXPECT_EQ(nearestByTime(f, f.t.back() + 1), f.t.size() - 1);
    // Every stop of the plan is marked, where the speed is zero.
    EXPECT_EQ(in.stops.size(), r.plan.stops);
    EXPECT_TRUE(std::is_sorted(in.stops.begin(), in.stops.end()));
    for (const std::size_t i : in.stops)
        EXPECT_LE(f.speed[i], kStoppedSpeed);
    // Runs: the plunge and line with the half circle (F600), the waves (F500), the G2.
    EXPECT_EQ(in.runStarts.size(), 3u);
    // The slowest place is a dip of the speed above zero and below the feed, and no lower dip
    // is missed.
    ASSERT_LT(in.slowest, f.points.size());
    EXPECT_GT(f.speed[in.slowest], kStoppedSpeed);
    for (std::size_t i = 1; i + 1 < f.points.size(); ++i) {
        if (f.kind[i] == ToolpathSamples::Feed && f.kind[i + 1] == ToolpathSamples::Feed && f.speed[i] > kStoppedSpeed &&
            f.speed[i] <= f.speed[i - 1] && f.speed[i] <= f.speed[i + 1]) {
            EXPECT_GE(f.speed[i], f.speed[in.slowest]);
        }
    }
    EXPECT_LT(f.speed[in.slowest], 0.9f * in.maxSpeed);
    // The original program's planned speed, at the fitted path's arc length of the same moves:
    // in order, within the fitted path and the feed, stopping where it stops.
    const auto& op = in.originalProfile;
    ASSERT_GT(op.s.size(), r.programStats.g01Segments);
    EXPECT_TRUE(std::is_sorted(op.s.begin(), op.s.end()));
    EXPECT_GE(op.s.front(), 0.0);
    EXPECT_LE(op.s.back(), f.s.back());
    EXPECT_LE(*std::max_element(op.v.begin(), op.v.end()), m.options.machine.maxFeed * (1 + 1e-9));
    EXPECT_GT(*std::max_element(op.v.begin(), op.v.end()), 0.5 * in.maxSpeed);
    EXPECT_LE(*std::min_element(op.v.begin(), op.v.end()), kStoppedSpeed);
}

TEST(Pipeline, PlansTheOriginalProgramStoppingAtCornersAndBlended)
{
    const MixedRun m = runMixed();
    const auto& r = m.result;
    ASSERT_TRUE(r.original.has_value());
    const auto& o = *r.original;
    // Stopping at every corner of the G1 polyline costs more stops and more time than blending
    // them, and the fit (which blends within the same tolerance) is not slower than either.
    EXPECT_GT(o.exactStopStops, o.blendedStops);
    EXPECT_GT(o.exactStopStops, 300u) << "the waves and the half circle turn at every point";
    EXPECT_GT(o.exactStopCycle, o.blendedCycle);
    EXPECT_LT(cycleTime(r), o.exactStopCycle);
    EXPECT_EQ(o.cornerTolerance, m.options.tolerance);
    // The original path: every G1 of the fitted runs as written, the rest as it was.
    const auto g61 = originalPath(r.program, r.path, false);
    std::size_t lines = 0;
    for (const auto& s : g61.segments) {
        EXPECT_FALSE(s.blendIn);
        lines += s.run >= 0 && s.type == sp::fitting::SegmentType::Line;
    }
    EXPECT_EQ(lines, r.programStats.g01Segments);
    const auto g64 = originalPath(r.program, r.path, true);
    EXPECT_EQ(g64.segments.size(), g61.segments.size());
    // The report says the same.
    const json report = json::parse(makeReport(r, m.options));
    EXPECT_EQ(report["original_program"]["exact_stop"]["stops"], o.exactStopStops);
    EXPECT_DOUBLE_EQ(report["original_program"]["blended"]["cycle_time_s"].get<double>(), o.blendedCycle);
    EXPECT_DOUBLE_EQ(report["original_program"]["cycle_ratio_vs_exact_stop"].get<double>(), cycleTime(r) / o.exactStopCycle);
    // Planned after the run (the window's way), the same plans and the same speed samples.
    auto later = planOriginalProgram(r, m.options);
    ASSERT_TRUE(later.ok());
    EXPECT_EQ(later->exactStopCycle, o.exactStopCycle);
    EXPECT_EQ(later->blendedStops, o.blendedStops);
    const VelocityProfile profile = originalProfile(*later, m.inspection);
    EXPECT_EQ(profile.s, m.inspection.originalProfile.s);
    EXPECT_EQ(profile.v, m.inspection.originalProfile.v);
    // Not asked for: not planned.
    PipelineOptions plain;
    auto again = runPipelineOnProgram(r.program, plain);
    ASSERT_TRUE(again.ok());
    EXPECT_FALSE(again->original.has_value());
    EXPECT_FALSE(json::parse(makeReport(*again, plain)).contains("original_program"));
}
