// Meshes: import, drop-cutter against analytic cases and brute force, raster toolpaths, and the
// corpus meshes in ../shared/testdata (skipped where that folder is absent).
#include "core/gcode/reader.h"
#include "core/mesh/drop_cutter.h"
#include "core/mesh/mesh_import.h"
#include "core/mesh/raster.h"
#include "core/pipeline/pipeline.h"
#include "core/util/file_io.h"

#include "tests/tools/mesh_generator.h"
#include "tests/core/temp_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

using namespace sp::mesh;
using sp::testgen::heightField;

namespace fs = std::filesystem;

namespace {

Cutter ball(double r) { return Cutter{CutterShape::Ball, r}; }
Cutter flat(double r) { return Cutter{CutterShape::Flat, r}; }

/// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection §5.1.5), written
/// independently of the drop-cutter so that it can check it.
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
        return a;
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
        return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
        return a + d1 / (d1 - d3) * ab;
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
        return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
        return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

double distanceToMesh(const Vec3& p, const std::vector<Triangle>& tris)
{
    double best = 1e300;
    for (const Triangle& t : tris)
        best = std::min(best, (p - closestOnTriangle(p, t.v[0], t.v[1], t.v[2])).norm());
    return best;
}

/// Highest point of the triangles inside the vertical cylinder of radius R about (x, y), by
/// dense barycentric sampling (a check for the flat cutter: slightly below the exact value).
double highestInCylinder(const std::vector<Triangle>& tris, double x, double y, double R, int n)
{
    double best = -1e300;
    for (const Triangle& t : tris)
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) {
                const double u = double(i) / n, v = double(j) / n;
                const Vec3 p = t.v[0] + u * (t.v[1] - t.v[0]) + v * (t.v[2] - t.v[0]);
                if (std::hypot(p.x() - x, p.y() - y) <= R)
                    best = std::max(best, p.z());
            }
    return best;
}

fs::path testdataDir()
{
    if (const char* env = std::getenv("SPLINEPOST_TESTDATA"))
        return env;
    return SPLINEPOST_TESTDATA_DIR;
}

fs::path tempFile(const std::string& name)
{
    // This process's folder, removed when the tests end.
    static const struct Folder {
        fs::path path = sp::testing::processTempPath("mesh_tests");
        Folder() { fs::create_directories(path); }
        ~Folder()
        {
            std::error_code ec;
            fs::remove_all(path, ec);
        }
    } folder;
    return folder.path / name;
}

} // namespace

TEST(Cutter, ParsesShapeAndRadius)
{
    Cutter c;
    EXPECT_EQ(Cutter::parse("ball:3", c), "");
    EXPECT_EQ(c.shape, CutterShape::Ball);
    EXPECT_DOUBLE_EQ(c.radius, 3.0);
    EXPECT_EQ(Cutter::parse("flat:0.5", c), "");
    EXPECT_EQ(c.shape, CutterShape::Flat);
    EXPECT_NE(Cutter::parse("ball", c), "");
    EXPECT_NE(Cutter::parse("ball:-1", c), "");
    EXPECT_NE(Cutter::parse("ball:3mm", c), "");
    EXPECT_NE(Cutter::parse("taper:3", c), "");
}

TEST(DropCutter, SingleTriangleByFacetEdgeAndVertex)
{
    const double r = 2.0;
    // Facet: a level triangle under the tool.
    const Triangle level{{Vec3(-10, -10, 1), Vec3(10, -10, 1), Vec3(0, 10, 1)}};
    auto d = dropOnTriangle(ball(r), level, 0, 0);
    EXPECT_EQ(d.contact, Contact::Facet);
    EXPECT_NEAR(d.z, 1.0, 1e-12);
    d = dropOnTriangle(flat(r), level, 0, 0);
    EXPECT_NEAR(d.z, 1.0, 1e-12);

    // Facet of a tilted plane z = 0.5 x: the ball's centre is r/nz above the plane at (0, 0),
    // the flat end rests on its uphill rim point.
    const Triangle tilted{{Vec3(-20, -20, -10), Vec3(20, -20, 10), Vec3(0, 20, 0)}};
    d = dropOnTriangle(ball(r), tilted, 0, 0);
    EXPECT_EQ(d.contact, Contact::Facet);
    EXPECT_NEAR(d.z, r * std::sqrt(1.25) - r, 1e-12);
    d = dropOnTriangle(flat(r), tilted, 0, 0);
    EXPECT_EQ(d.contact, Contact::Facet);
    EXPECT_NEAR(d.z, 0.5 * r, 1e-12);

    // Edge: a level ridge along Y at x = 1, falling away steeply.
    const Triangle ridge{{Vec3(1, -5, 3), Vec3(1, 5, 3), Vec3(11, 0, -30)}};
    d = dropOnTriangle(ball(r), ridge, 0, 0);
    EXPECT_EQ(d.contact, Contact::Edge);
    EXPECT_NEAR(d.z, 3.0 + std::sqrt(r * r - 1.0) - r, 1e-12);
    d = dropOnTriangle(flat(r), ridge, 0, 0);
    EXPECT_EQ(d.contact, Contact::Edge);
    EXPECT_NEAR(d.z, 3.0, 1e-12);

    // Vertex: a spike at (1.2, 0.5, 4).
    const Triangle spike{{Vec3(1.2, 0.5, 4), Vec3(12, -1, -40), Vec3(12, 1, -40)}};
    d = dropOnTriangle(ball(r), spike, 0, 0);
    EXPECT_EQ(d.contact, Contact::Vertex);
    const double d2 = 1.2 * 1.2 + 0.5 * 0.5;
    EXPECT_NEAR(d.z, 4.0 - (r - std::sqrt(r * r - d2)), 1e-12);

    // Out of reach.
    EXPECT_EQ(dropOnTriangle(ball(r), spike, -1.0, 0).contact, Contact::None);
}

TEST(DropCutter, PlaneSphereCylinderStepAndWall)
{
    const double r = 1.5;
    // A tilted plane (as a height field): ball centre r/nz above it, everywhere.
    {
        const auto tris = heightField([](double x, double y) { return 0.2 * x - 0.1 * y + 3; }, -20, 20, -20, 20, 8, 8);
        const DropCutter dc(makeMesh(tris), ball(r));
        const double nz = 1.0 / std::sqrt(1 + 0.04 + 0.01);
        for (double x : {-7.3, 0.0, 4.9})
            for (double y : {-3.3, 0.1, 9.2}) {
                const auto d = dc.drop(x, y, -100);
                EXPECT_NEAR(d.z + r, 0.2 * x - 0.1 * y + 3 + r / nz, 1e-9);
            }
    }
    // A sphere of radius R: straight above the pole the centre is at R + r; elsewhere between the
    // inscribed polyhedron's facet distance + r and R + r.
    {
        const double R = 10.0;
        const auto tris = sp::testgen::uvSphere(Vec3(0, 0, 0), R, 64, 32);
        const TriangleMesh m = makeMesh(tris);
        const DropCutter dc(m, ball(r));
        auto d = dc.drop(0, 0, -100);
        EXPECT_NEAR(d.z + r, R + r, 1e-9);
        double inscribed = 1e300;
        for (const Triangle& t : m.triangles) {
            const Vec3 n = (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]).normalized();
            inscribed = std::min(inscribed, std::abs(n.dot(t.v[0])));
        }
        for (double x : {1.0, 3.5, -6.0})
            for (double y : {0.5, -2.0, 4.0}) {
                d = dc.drop(x, y, -100);
                const double dist = Vec3(x, y, d.z + r).norm();
                EXPECT_LE(dist, R + r + 1e-9);
                EXPECT_GE(dist, inscribed + r - 1e-9);
            }
    }
    // A cylinder along X: centre at Rc + r above the axis over its top line.
    {
        const double Rc = 4.0;
        const DropCutter dc(makeMesh(sp::testgen::xCylinder(Rc, -10, 10, 2.0, 48)), ball(r));
        for (double x : {-5.0, 0.3, 7.7})
            EXPECT_NEAR(dc.drop(x, 0, -100).z + r, 2.0 + Rc + r, 1e-9);
    }
    // A step of height h at x = 0 (with a vertical riser) and a lone vertical wall.
    {
        const double h = 2.0;
        const auto tris = sp::testgen::step(h, 10);
        const DropCutter b(makeMesh(tris), ball(r)), f(makeMesh(tris), flat(r));
        for (double dist : {0.2, 0.9, 1.4}) {
            EXPECT_NEAR(b.drop(-dist, 0.0, -100).z, h + std::sqrt(r * r - dist * dist) - r, 1e-9);
            EXPECT_NEAR(f.drop(-dist, 0.0, -100).z, h, 1e-12);
        }
        EXPECT_NEAR(b.drop(-r - 0.01, 0.0, -100).z, 0.0, 1e-12);
        EXPECT_NEAR(f.drop(-r - 0.01, 0.0, -100).z, 0.0, 1e-12);
        EXPECT_NEAR(b.drop(3.0, 0.0, -100).z, h, 1e-12);

        std::vector<Triangle> wall{{{Vec3(0, -5, 0), Vec3(0, 5, 0), Vec3(0, 5, 3)}},
                                   {{Vec3(0, -5, 0), Vec3(0, 5, 3), Vec3(0, -5, 3)}}};
        const DropCutter w(makeMesh(wall), ball(r));
        EXPECT_NEAR(w.drop(0.5, 0.0, -100).z, 3.0 + std::sqrt(r * r - 0.25) - r, 1e-9);
        EXPECT_NEAR(w.drop(0.0, 0.0, -100).z, 3.0, 1e-12);
        EXPECT_EQ(w.drop(2.0, 0.0, -100).contact, Contact::None);
    }
}

TEST(DropCutter, NeverGougesAndTouchesRandomMeshes)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 6; ++trial) {
        // A bumpy height field plus loose random triangles (any winding, some near-vertical).
        const double a = 1 + 2 * (u(rng) + 1), k = 0.5 + (u(rng) + 1);
        auto tris = heightField([&](double x, double y) { return a * std::sin(k * x) * std::cos(0.7 * k * y); },
                                -6, 6, -6, 6, 14, 11);
        for (int i = 0; i < 25; ++i) {
            const Vec3 c(5 * u(rng), 5 * u(rng), 3 + 2 * u(rng));
            tris.push_back({{c + Vec3(u(rng), u(rng), u(rng)), c + Vec3(u(rng), u(rng), u(rng)),
                             c + Vec3(u(rng), u(rng), 2 * u(rng))}});
        }
        const TriangleMesh m = makeMesh(tris);
        const double r = 0.4 + (u(rng) + 1);
        const DropCutter b(m, ball(r)), f(m, flat(r));
        for (int q = 0; q < 60; ++q) {
            const double x = 5.5 * u(rng), y = 5.5 * u(rng);
            const auto d = b.drop(x, y, -1000);
            ASSERT_NE(d.contact, Contact::None);
            const double dist = distanceToMesh(Vec3(x, y, d.z + r), m.triangles);
            EXPECT_GE(dist, r - 1e-6) << "ball gouges at " << x << ", " << y;
            EXPECT_NEAR(dist, r, 1e-6) << "ball does not touch at " << x << ", " << y;
            // The grid finds what a scan of every triangle finds, also at the reach's very edge.
            for (const Cutter& c : {ball(r), flat(r)}) {
                const double ex = q % 2 ? m.stats.bounds.max.x() + r : x;
                double scan = -1000;
                for (const Triangle& t : m.triangles) {
                    const auto h = dropOnTriangle(c, t, ex, y);
                    if (h.contact != Contact::None && h.z > scan) {
                        scan = h.z;
                    }
                }
                EXPECT_EQ(DropCutter(m, c).drop(ex, y, -1000).z, scan) << (q % 2) << " " << int(c.shape) << " " << ex << "," << y;
            }
            if (q % 6 == 0) {
                const auto e = f.drop(x, y, -1000);
                const double top = highestInCylinder(m.triangles, x, y, r, 60);
                EXPECT_GE(e.z, top - 1e-9) << "flat end gouges at " << x << ", " << y;
                EXPECT_LE(e.z - top, 0.05) << "flat end floats at " << x << ", " << y;
            }
        }
    }
}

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

TEST(MeshImport, StlObjAndErrors)
{
    // ASCII STL with one degenerate (collinear) triangle.
    auto tris = sp::testgen::uvSphere(Vec3(1, 2, 3), 2.0, 12, 6);
    const std::size_t good = makeMesh(tris).triangles.size();
    tris.push_back({{Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2)}});
    const fs::path stl = tempFile("sphere.stl");
    ASSERT_TRUE(sp::util::writeFileAtomically(stl.string(), sp::testgen::asciiStl(tris, "sphere")).ok());
    auto m = importMesh(stl.string(), {});
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->stats.triangles, good);
    EXPECT_EQ(m->stats.degenerateSkipped, 1u + (tris.size() - 1 - good));
    EXPECT_NEAR(m->stats.bounds.max.z(), 5.0, 1e-6);
    EXPECT_TRUE(isMeshFile(stl.string()));
    EXPECT_FALSE(isMeshFile("part.ngc"));

    // Binary STL: header, count, then per triangle normal, 3 vertices, attribute (floats).
    const fs::path bin = tempFile("tri.stl");
    {
        std::ofstream f(bin, std::ios::binary);
        char header[80] = "binary STL written by the SplinePost tests";
        f.write(header, 80);
        const std::uint32_t n = 1;
        f.write(reinterpret_cast<const char*>(&n), 4);
        const float data[12] = {0, 0, 0, 0, 0, 0, 10, 0, 0, 0, 20, 5};
        f.write(reinterpret_cast<const char*>(data), sizeof data);
        const std::uint16_t attr = 0;
        f.write(reinterpret_cast<const char*>(&attr), 2);
    }
    ImportOptions scaled;
    scaled.scale = 2.0;
    m = importMesh(bin.string(), scaled);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->stats.triangles, 1u);
    EXPECT_NEAR(m->stats.bounds.max.y(), 40.0, 1e-9);
    EXPECT_NEAR(m->stats.bounds.max.z(), 10.0, 1e-9);

    // OBJ, Y-up: (x, y, z) → (x, −z, y).
    const fs::path obj = tempFile("tri.obj");
    ASSERT_TRUE(sp::util::writeFileAtomically(obj.string(), "v 0 0 0\nv 1 0 0\nv 0 3 -2\nf 1 2 3\n").ok());
    ImportOptions yUp;
    yUp.yUp = true;
    m = importMesh(obj.string(), yUp);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_NEAR(m->stats.bounds.max.z(), 3.0, 1e-9);
    EXPECT_NEAR(m->stats.bounds.max.y(), 2.0, 1e-9);

    auto missing = importMesh(tempFile("nothing_here.stl").string(), {});
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().code, sp::util::ErrorCode::InputMissing);
    const fs::path junk = tempFile("junk.stl");
    ASSERT_TRUE(sp::util::writeFileAtomically(junk.string(), "solid x\n  facet normal 0 0\nendsolid\n").ok());
    auto bad = importMesh(junk.string(), {});
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().code, sp::util::ErrorCode::BadInput);
    EXPECT_NE(bad.error().message.find("junk.stl"), std::string::npos);
}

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
