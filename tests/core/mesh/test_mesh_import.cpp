// Mesh import (mesh_import.cpp): STL, binary and ASCII, and OBJ, and the errors of files that
// are not meshes.
#include "core/mesh/mesh_import.h"
#include "core/util/file_io.h"
#include "tests/core/mesh/mesh_test.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace sp::mesh;
using namespace sp::test;
using sp::testgen::heightField;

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
