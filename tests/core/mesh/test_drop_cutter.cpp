// The drop-cutter (drop_cutter.cpp) against analytic cases and against brute force on random
// meshes: the cutter touches the mesh and never gouges it.
#include "core/mesh/drop_cutter.h"
#include "tests/core/mesh/mesh_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sp::mesh;
using namespace sp::test;
using sp::testgen::heightField;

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
