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
