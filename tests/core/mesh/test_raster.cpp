// Raster toolpaths (raster.cpp): within the chord tolerance and gouge-free, walls climbed, the
// program they give read back whole, bad options and rasters too large refused.
#include "core/gcode/reader.h"
#include "core/mesh/raster.h"
#include "tests/core/mesh/mesh_test.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sp::mesh;
using namespace sp::test;
using sp::testgen::heightField;

TEST(Raster, SphereToolpathStaysWithinChordToleranceWithoutGouging)
{
    const auto tris = sp::testgen::uvSphere(Vec3(0, 0, 0), 8.0, 48, 24);
    const TriangleMesh m = makeMesh(tris);
    for (const RasterPattern pattern : {RasterPattern::ZigZag, RasterPattern::OneWay}) {
        RasterOptions o;
        o.cutter = ball(1.0);
        o.stepOver = 1.0;
        o.angleDeg = pattern == RasterPattern::ZigZag ? 0.0 : 30.0;
        o.pattern = pattern;
        o.chordTolerance = 0.002;
        o.threads = 2;
        auto tp = rasterToolpath(m, o);
        ASSERT_TRUE(tp.ok()) << tp.error().message;
        EXPECT_GT(tp->rasterPasses, 16u);
        EXPECT_EQ(tp->passes.size(), pattern == RasterPattern::ZigZag ? 1u : tp->rasterPasses);
        const DropCutter dc(m, o.cutter);
        std::size_t checked = 0;
        // The true tool path at points between the written ones is within the tolerance of the
        // polyline, except across a jump (the climb-over-a-step stairs, vertical segments).
        auto vertical = [](const Pass& p, std::size_t i) {
            return i + 1 < p.size() && std::abs(p[i + 1].x() - p[i].x()) + std::abs(p[i + 1].y() - p[i].y()) < 1e-9;
        };
        for (const Pass& p : tp->passes)
            for (std::size_t i = 0; i + 1 < p.size(); ++i) {
                if (i % 7 == 0) {
                    EXPECT_GE(distanceToMesh(p[i] + Vec3(0, 0, 1.0), m.triangles), 1.0 - 1e-6);
                }
                if (vertical(p, i) || (i > 0 && vertical(p, i - 1)) || vertical(p, i + 1))
                    continue;
                for (double f : {0.25, 0.5, 0.75}) {
                    const Vec3 q = p[i] + f * (p[i + 1] - p[i]);
                    const Vec3 truth(q.x(), q.y(), dc.drop(q.x(), q.y(), tp->floorZ).z);
                    double dist = sp::geometry::distanceToSegment(truth, p[i], p[i + 1]);
                    if (i > 0)
                        dist = std::min(dist, sp::geometry::distanceToSegment(truth, p[i - 1], p[i]));
                    if (i + 2 < p.size())
                        dist = std::min(dist, sp::geometry::distanceToSegment(truth, p[i + 1], p[i + 2]));
                    EXPECT_LE(dist, o.chordTolerance + 1e-9) << "at " << q.transpose();
                    ++checked;
                }
            }
        EXPECT_GT(checked, 1000u);
    }
}

TEST(Raster, FlatEndClimbsWallsInsteadOfCuttingThem)
{
    const TriangleMesh m = makeMesh(sp::testgen::step(3.0, 6));
    RasterOptions o;
    o.cutter = flat(1.0);
    o.stepOver = 2.0;
    o.threads = 1;
    auto tp = rasterToolpath(m, o);
    ASSERT_TRUE(tp.ok());
    const DropCutter dc(m, o.cutter);
    for (const Pass& p : tp->passes)
        for (std::size_t i = 0; i + 1 < p.size(); ++i)
            for (double f : {0.1, 0.3, 0.5, 0.7, 0.9}) {
                const Vec3 q = p[i] + f * (p[i + 1] - p[i]);
                EXPECT_LE(dc.drop(q.x(), q.y(), tp->floorZ).z - q.z(), o.chordTolerance + 1e-9);
            }
}

TEST(Raster, ProgramReadsBackWithEveryPosition)
{
    const TriangleMesh m = makeMesh(sp::testgen::uvSphere(Vec3(0, 0, 0), 5.0, 32, 16));
    RasterOptions o;
    o.cutter = ball(1.0);
    o.stepOver = 1.5;
    o.pattern = RasterPattern::OneWay;
    auto tp = rasterToolpath(m, o);
    ASSERT_TRUE(tp.ok());
    const std::string text = writeProgram(*tp, o, "sphere");
    sp::gcode::ReadOptions ro;
    ro.fileName = "sphere.ngc";
    auto prog = sp::gcode::readProgram(text, ro);
    ASSERT_TRUE(prog.ok());
    const auto stats = sp::gcode::computeStats(*prog);
    // Each pass: a plunge and its cutting moves; rapids: retract, approach per pass, plus the first.
    std::size_t cuts = 0;
    for (const Pass& p : tp->passes)
        cuts += p.size(); // plunge + (size − 1) moves
    EXPECT_EQ(stats.g01Segments + stats.zeroLengthG01, cuts);
    EXPECT_EQ(stats.rapids, 2 * tp->passes.size() + 1);
    // Every written Z is at or above the computed one (rounded up), by less than 1e-4 mm.
    std::size_t k = 0;
    for (const Pass& p : tp->passes)
        for (const Vec3& v : p) {
            while (k < prog->motions.size() && prog->motions[k].type != sp::gcode::MotionType::Linear)
                ++k;
            ASSERT_LT(k, prog->motions.size());
            const Vec3& e = prog->motions[k].end;
            EXPECT_NEAR(e.x(), v.x(), 0.5e-4 + 1e-12);
            EXPECT_GE(e.z(), v.z() - 1e-12);
            EXPECT_LT(e.z(), v.z() + 1e-4 + 1e-12);
            ++k;
        }
}

TEST(Raster, CancelAndBadOptions)
{
    const TriangleMesh m = makeMesh(sp::testgen::uvSphere(Vec3(0, 0, 0), 5.0, 32, 16));
    RasterOptions o;
    sp::util::CancelToken cancel;
    cancel.cancel();
    auto tp = rasterToolpath(m, o, nullptr, &cancel);
    ASSERT_FALSE(tp.ok());
    EXPECT_EQ(tp.error().code, sp::util::ErrorCode::Cancelled);
    o.stepOver = 0.0;
    tp = rasterToolpath(m, o);
    ASSERT_FALSE(tp.ok());
    EXPECT_EQ(tp.error().code, sp::util::ErrorCode::InvalidOptions);
}

// A raster that would sample more tool positions than a run may take (a model in µm read as
// mm, a triangle 10 km long) is refused before any sampling, with the number and the hint.
TEST(Raster, ARasterTooLargeIsRefusedBeforeSampling)
{
    std::vector<sp::geometry::Vec3> tri = {Vec3(0, 0, 0), Vec3(1e7, 0, 0), Vec3(0, 100, 1)};
    const TriangleMesh m = makeMesh({{tri[0], tri[1], tri[2]}});
    RasterOptions o;
    o.cutter = ball(1.0);
    auto tp = rasterToolpath(m, o);
    ASSERT_FALSE(tp.ok());
    EXPECT_EQ(tp.error().code, sp::util::ErrorCode::BadInput);
    EXPECT_NE(tp.error().message.find("--mesh-scale"), std::string::npos) << tp.error().message;
    EXPECT_NE(tp.error().message.find("e+10 tool positions ("), std::string::npos) << tp.error().message;
    o.sampleStep = 1000.0; // a few passes of 10 km sampled every metre: within the bound
    o.stepOver = 100.0;
    o.threads = 1;
    auto coarse = rasterToolpath(m, o);
    EXPECT_TRUE(coarse.ok()) << coarse.error().message;
}
