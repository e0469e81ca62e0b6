// Keeping the tool moving: corner blends, tangent-continuous joins and the planner's
// stops (issue: tangent-continuous fitting and corner blending).
#include "core/fitting/corner_blend.h"
#include "core/fitting/fitter.h"
#include "core/fitting/span_chain.h"
#include "core/gcode/reader.h"
#include "core/pipeline/pipeline.h"
#include "core/planning/planner.h"

#include "tests/core/fit_checker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

using sp::geometry::QuadraticBezier;
using sp::geometry::Vec3;
using namespace sp;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string g1(const std::vector<Vec3>& pts, double feedMmMin = 6000)
{
    std::string s = "G21 G90\nG0 X" + std::to_string(pts[0].x()) + " Y" + std::to_string(pts[0].y()) +
                    " Z" + std::to_string(pts[0].z()) + "\nG1 F" + std::to_string(feedMmMin) + "\n";
    char buf[128];
    for (std::size_t i = 1; i < pts.size(); ++i) {
        std::snprintf(buf, sizeof buf, "X%.6f Y%.6f Z%.6f\n", pts[i].x(), pts[i].y(), pts[i].z());
        s += buf;
    }
    return s;
}

pipeline::PipelineOptions machineOptions(bool blend)
{
    pipeline::PipelineOptions o;
    o.tolerance = 0.01;
    o.cornerBlend = blend;
    o.machine.acceleration = {2000, 2000, 1000};
    o.machine.maxFeed = 10000.0 / 60.0;
    o.ignoreProgramFeed = true;
    o.checkSetpoints = true;
    return o;
}

util::Expected<pipeline::PipelineResult> run(const std::vector<Vec3>& pts, bool blend)
{
    auto prog = gcode::readProgram(g1(pts), {});
    EXPECT_TRUE(prog.ok());
    return pipeline::runPipelineOnProgram(std::move(prog).value(), machineOptions(blend));
}

// The polyline of the fitted run's points (the G1 run starting after the rapid).
std::vector<Vec3> lCorner()
{
    std::vector<Vec3> p;
    for (int i = 0; i <= 10; ++i)
        p.push_back({double(i), 0, 0});
    for (int i = 1; i <= 10; ++i)
        p.push_back({10, double(i), 0});
    return p;
}

double joinAngleOf(const planning::PathPiece& a, const planning::PathPiece& b)
{
    Vec3 a1, a2, b1, b2;
    a.derivatives(1.0, a1, a2);
    b.derivatives(0.0, b1, b2);
    return std::atan2(a1.cross(b1).norm(), a1.dot(b1));
}

} // namespace

TEST(CornerBlend, NinetyDegreeCornerIsBlendedWithinToleranceAndPassedAtItsVlc)
{
    const std::vector<Vec3> pts = lCorner();
    auto r = run(pts, true);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->path.stats.blendedCorners, 1u);
    EXPECT_EQ(r->path.stats.c0Joins(), 0u);
    // Two-sided, by the independent brute-force checker, on the fitted run.
    fitting::FittedPath fp;
    const pipeline::PipelineOptions po = machineOptions(true);
    const fitting::FitOptions fo = po.fitOptions();
    const auto elems = fitting::fitPolyline(pts, po.machine, fo, fp);
    ASSERT_EQ(elems.size(), 1u); // line, blend, line: one tangent-continuous spline
    EXPECT_LE(sp::testing::twoSidedDistance(pts, sp::testing::curveOf(pts, elems, fp), 256), fo.tolerance * (1 + 1e-9));
    // The blend deviates from the corner by most of the tolerance: it is as large as allowed.
    const sp::testing::Curve c = sp::testing::curveOf(pts, elems, fp);
    EXPECT_GT(sp::testing::distanceToCurve(c, {10, 0, 0}), 0.5 * fo.tolerance);

    // The plan does not stop at the corner; its speed there is the blend's VLC at its tightest.
    const planning::Plan& plan = r->plan;
    EXPECT_EQ(plan.stops, 0u); // the cut starts where the tool is: no rapid, no stop
    std::size_t blend = plan.pieces.size();
    double best = 1e300;
    for (std::size_t i = 0; i < plan.pieces.size(); ++i) {
        const double d = (plan.pieces[i].point(0.5) - Vec3(10, 0, 0)).norm();
        if (!plan.pieces[i].rapid && d < best) {
            best = d;
            blend = i;
        }
    }
    ASSERT_LT(blend, plan.pieces.size());
    const planning::PathPiece& piece = plan.pieces[blend];
    // The tightest point of a symmetric blend is its middle.
    const double u = 0.5;
    Vec3 d1, d2;
    piece.derivatives(u, d1, d2);
    const double vlc = d1.norm() * std::sqrt(planning::capX(piece, u, plan.bounds));
    double planned = -1.0;
    for (const planning::ProfileArc& arc : plan.arcs)
        if (arc.piece == blend && arc.u0 <= u && u <= arc.u1)
            planned = d1.norm() * std::sqrt(planning::arcX(plan, arc, u));
    EXPECT_GT(planned, 1.0);
    EXPECT_NEAR(planned, vlc, 1e-6 * vlc);
    EXPECT_LE(r->setpointCheck->maxAxisAccRatio, 1.005);
}

TEST(CornerBlend, ZigZagRasterAndPolygonArePlannedFasterWithBlendsAndWithinBounds)
{
    std::vector<Vec3> raster;
    for (int pass = 0; pass < 8; ++pass) {
        const double y = pass * 0.5;
        const bool forward = pass % 2 == 0;
        for (int i = 0; i <= 40; ++i)
            raster.push_back({forward ? i * 0.5 : 20 - i * 0.5, y, 0.1 * std::sin(i * 0.3)});
    }
    std::vector<Vec3> polygon;
    for (int i = 0; i <= 72; ++i)
        polygon.push_back({20 * std::cos(2 * kPi * i / 72), 20 * std::sin(2 * kPi * i / 72), 0});
    for (const auto* pts : {&raster, &polygon}) {
        auto with = run(*pts, true);
        auto without = run(*pts, false);
        ASSERT_TRUE(with.ok() && without.ok());
        EXPECT_LT(with->plan.feedTime, without->plan.feedTime);
        EXPECT_LT(with->plan.stops, without->plan.stops);
        EXPECT_LE(with->setpointCheck->maxAxisAccRatio, 1.005);
        EXPECT_LE(with->setpointCheck->maxFeedRatio, 1.0 + 1e-6);
        EXPECT_LE(with->path.stats.maxDeviation, 0.01);
        std::printf("[ BLEND    ] %s: %.3f s with blends (%zu stops), %.3f s without (%zu stops)\n",
                    pts == &raster ? "zig-zag" : "72-gon", with->plan.feedTime, with->plan.stops,
                    without->plan.feedTime, without->plan.stops);
    }
}

TEST(CornerBlend, JoinsWithoutAStopAreTangentTo1e9Radians)
{
    // A random 3D polyline with smooth stretches and sharp corners.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> turn(-0.6, 0.6);
    std::vector<Vec3> pts{Vec3::Zero()};
    Vec3 dir(1, 0, 0);
    for (int i = 0; i < 400; ++i) {
        const double a = i % 37 == 0 ? 1.2 : 0.05 * turn(rng);
        const Vec3 axis = Vec3(turn(rng), turn(rng), 1).normalized();
        dir = Eigen::AngleAxisd(a, axis) * dir;
        pts.push_back(pts.back() + (0.2 + 0.3 * std::abs(turn(rng))) * dir);
    }
    auto r = run(pts, true);
    ASSERT_TRUE(r.ok());
    const auto& P = r->plan.pieces;
    std::size_t checked = 0;
    for (std::size_t i = 1; i < P.size(); ++i) {
        if (P[i].stopBefore)
            continue;
        EXPECT_LE(joinAngleOf(P[i - 1], P[i]), fitting::kC1Angle) << "piece " << i;
        ++checked;
    }
    EXPECT_GT(checked, 50u);
    EXPECT_GT(r->path.stats.blendedCorners, 5u);
    EXPECT_LE(r->path.stats.maxDeviation, 0.01);
    // Every stop inside the run is a join the fit left as a corner.
    std::size_t insideRun = 0;
    for (std::size_t i = 1; i < P.size(); ++i)
        if (P[i].stopBefore && !P[i].rapid && !P[i - 1].rapid)
            ++insideRun;
    EXPECT_EQ(insideRun, r->path.stats.c0Joins());
}

TEST(CornerBlend, ReversalsAndPlungesStop)
{
    // Down, along X, back along X (a reversal), up.
    std::vector<Vec3> pts{{0, 0, 5}, {0, 0, 0}, {5, 0, 0}, {1, 0, 0}, {1, 0, 5}};
    auto r = run(pts, true);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->path.stats.c0Reversals, 1u);
    EXPECT_EQ(r->path.stats.c0Plunges, 2u);
    EXPECT_EQ(r->path.stats.blendedCorners, 0u);
    EXPECT_EQ(r->plan.stops, 1u + 3u); // after the rapid, and at each corner
}

TEST(CornerBlend, BlendCornerRefusesC1JoinsAndReversals)
{
    const std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    fitting::CornerSite site;
    site.points = &p;
    site.corner = 1;
    site.first = 0;
    site.last = 2;
    site.a = {p[0], 0.5 * (p[0] + p[1]), p[1]};
    site.b = {p[1], 0.5 * (p[1] + p[2]), p[2]};
    EXPECT_FALSE(fitting::blendCorner(site, 0.01).has_value()); // straight on: already C1
    const std::vector<Vec3> back{{0, 0, 0}, {1, 0, 0}, {0, 0.001, 0}};
    site.points = &back;
    site.b = {back[1], 0.5 * (back[1] + back[2]), back[2]};
    EXPECT_FALSE(fitting::blendCorner(site, 0.01).has_value()); // a reversal
    // A 60° corner: a blend within the tolerance, tangent to both sides.
    const std::vector<Vec3> bend{{0, 0, 0}, {1, 0, 0}, {1.5, std::sqrt(0.75), 0}};
    site.points = &bend;
    site.b = {bend[1], 0.5 * (bend[1] + bend[2]), bend[2]};
    const auto cb = fitting::blendCorner(site, 0.01);
    ASSERT_TRUE(cb.has_value());
    ASSERT_FALSE(cb->spans.empty());
    EXPECT_LE(cb->deviation, 0.01);
    const QuadraticBezier aKept = site.a.piece(0.0, cb->aEnd);
    const QuadraticBezier bKept = site.b.piece(cb->bStart, 1.0);
    EXPECT_LE(fitting::joinAngle(aKept, cb->spans.front()), fitting::kC1Angle);
    EXPECT_LE(fitting::joinAngle(cb->spans.back(), bKept), fitting::kC1Angle);
    EXPECT_LE((aKept.p2 - cb->spans.front().p0).norm(), 1e-12);
    EXPECT_LE((cb->spans.back().p2 - bKept.p0).norm(), 1e-12);
}
