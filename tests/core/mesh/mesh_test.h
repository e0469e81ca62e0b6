#pragma once
// What the mesh tests build on: the two cutters, the distance of a point to a mesh and the
// highest point under a flat cutter (written independently of the drop-cutter, to check it),
// the corpus folder and a temporary folder for this process.

#include "core/mesh/drop_cutter.h"
#include "core/mesh/mesh_import.h"
#include "core/mesh/raster.h"

#include "tests/core/temp_path.h"
#include "tests/tools/mesh_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace sp::test {

using namespace sp::mesh;
namespace fs = std::filesystem;

inline Cutter ball(double r) { return Cutter{CutterShape::Ball, r}; }
inline Cutter flat(double r) { return Cutter{CutterShape::Flat, r}; }

/// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection §5.1.5), written
/// independently of the drop-cutter so that it can check it.
inline Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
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

inline double distanceToMesh(const Vec3& p, const std::vector<Triangle>& tris)
{
    double best = 1e300;
    for (const Triangle& t : tris)
        best = std::min(best, (p - closestOnTriangle(p, t.v[0], t.v[1], t.v[2])).norm());
    return best;
}

/// Highest point of the triangles inside the vertical cylinder of radius R about (x, y), by
/// dense barycentric sampling (a check for the flat cutter: slightly below the exact value).
inline double highestInCylinder(const std::vector<Triangle>& tris, double x, double y, double R, int n)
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

inline fs::path testdataDir()
{
    if (const char* env = std::getenv("SPLINEPOST_TESTDATA"))
        return env;
    return SPLINEPOST_TESTDATA_DIR;
}

inline fs::path tempFile(const std::string& name)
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

} // namespace sp::test
