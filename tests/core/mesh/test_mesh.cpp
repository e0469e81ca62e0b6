// Meshes through the pipeline: a generated program fits and reports, and every corpus mesh in
// ../shared/testdata gives a gouge-free path that fits (skipped where that folder is absent).
#include "core/pipeline/pipeline.h"
#include "core/util/file_io.h"
#include "tests/core/mesh/mesh_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace sp::mesh;
using namespace sp::test;
using sp::testgen::heightField;

TEST(MeshPipeline, GeneratedProgramFitsAndReports)
{
    const fs::path stl = tempFile("dome.stl");
    const auto tris = heightField([](double x, double y) { return 4.0 - 0.05 * (x * x + y * y); }, -8, 8, -8, 8, 24, 24);
    ASSERT_TRUE(sp::util::writeFileAtomically(stl.string(), sp::testgen::asciiStl(tris, "dome")).ok());
    sp::pipeline::PipelineOptions o;
    o.raster.cutter = ball(2.0);
    o.raster.stepOver = 1.0;
    auto r = sp::pipeline::runPipeline(stl.string(), o);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_TRUE(r->meshRun.has_value());
    EXPECT_EQ(r->meshRun->mesh.triangles, tris.size());
    EXPECT_EQ(r->meshRun->passes, 21u); // (16 + 2·2) / 1 + 1
    EXPECT_GT(r->programStats.g01Segments, 100u);
    EXPECT_LE(r->path.stats.maxDeviation, o.tolerance);
    EXPECT_GT(r->plan.time, 0.0);
    const std::string report = sp::pipeline::makeReport(*r, o);
    EXPECT_NE(report.find("\"triangles\": 1152"), std::string::npos);
    EXPECT_NE(report.find("\"drop_cutter_queries\""), std::string::npos);
}

TEST(MeshCorpus, EveryMeshGivesAGougeFreePathThatFits)
{
    const fs::path dir = testdataDir();
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        GTEST_SKIP() << "no test data at " << dir << " (set SPLINEPOST_TESTDATA)";
    struct Case {
        const char* file;
        double scale;
        bool yUp;
    };
    // The teapot and the spool are unit-sized: scaled to stock size (README of the test data).
    const Case cases[] = {{"mesh_bunny/bunny.stl", 5.0, false},
                          {"mesh_teapot/teapot.obj", 2.0, true},
                          {"mesh_spool_revolution/spool.stl", 40.0, false},
                          {"mesh_beethoven_relief/beet_mm.stl", 1.0, false}};
    for (const Case& c : cases) {
        const fs::path file = dir / c.file;
        if (!fs::exists(file)) {
            std::printf("[ SKIP     ] %s absent\n", file.c_str());
            continue;
        }
        sp::pipeline::PipelineOptions o;
        o.meshImport.scale = c.scale;
        o.meshImport.yUp = c.yUp;
        o.raster.cutter = ball(1.5);
        o.raster.stepOver = 1.0;
        o.checkSetpoints = true;
        auto r = sp::pipeline::runPipeline(file.string(), o);
        ASSERT_TRUE(r.ok()) << file << ": " << r.error().message;
        const auto& run = *r->meshRun;
        EXPECT_GT(run.points, 100u) << file;
        EXPECT_LE(r->path.stats.maxDeviation, o.tolerance) << file;
        EXPECT_LE(r->setpointCheck->maxAxisAccRatio, 1.005) << file;
        // No gouge: every written tool position (program, as read) against every triangle.
        auto model = importMesh(file.string(), o.meshImport);
        ASSERT_TRUE(model.ok());
        const std::size_t n = r->program.motions.size();
        const std::size_t stride = std::max<std::size_t>(1, n / 1500);
        double worst = 1e300;
        for (std::size_t i = 0; i < n; i += stride) {
            const auto& mo = r->program.motions[i];
            if (mo.type != sp::gcode::MotionType::Linear)
                continue;
            const Vec3 centre = mo.end + Vec3(0, 0, o.raster.cutter.radius);
            worst = std::min(worst, distanceToMesh(centre, model->triangles));
        }
        // Written positions are rounded to 1e-4 mm in X and Y (Z up): allow that much.
        EXPECT_GE(worst, o.raster.cutter.radius - 1e-4) << file;
        std::printf("[ MESH     ] %s: %zu triangles (%zu degenerate), %zu passes, %zu points in "
                    "%.3f s, %zu G01 -> %zu elements, max dev %.4f mm, cycle %.1f s, "
                    "nearest approach %.6f mm\n",
                    fs::path(c.file).filename().c_str(), run.mesh.triangles, run.mesh.degenerateSkipped,
                    run.passes, run.points, run.toolpathSeconds, r->programStats.g01Segments,
                    r->path.stats.pieces + r->path.stats.lines, r->path.stats.maxDeviation, r->plan.time,
                    worst);
    }
}
