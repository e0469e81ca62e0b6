#pragma once
/// @file The triangle mesh core works on: a flat triangle soup in mm, Z up.

#include "core/geometry/vec3.h"

#include <array>
#include <cstdint>
#include <vector>

namespace sp::mesh {

using geometry::Vec3;

struct Triangle {
    std::array<Vec3, 3> v;
};

struct Bounds {
    Vec3 min = Vec3::Constant(0.0);
    Vec3 max = Vec3::Constant(0.0);
    bool empty = true;
    void add(const Vec3& p)
    {
        if (empty) {
            min = max = p;
            empty = false;
        } else {
            min = min.cwiseMin(p);
            max = max.cwiseMax(p);
        }
    }
};

/// What the importer found and skipped.
struct MeshStats {
    std::size_t meshes = 0;             ///< meshes in the scene (flattened)
    std::size_t triangles = 0;          ///< triangles kept
    std::size_t degenerateSkipped = 0;  ///< zero-area triangles dropped (no contact can use them)
    std::size_t nonTriangleFaces = 0;   ///< points and lines in the file, ignored
    Bounds bounds;                      ///< of the kept triangles [mm]
};

struct TriangleMesh {
    std::vector<Triangle> triangles;
    MeshStats stats;
};

/// Twice the area of a triangle [mm²].
inline double doubleArea(const Triangle& t)
{
    return (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]).norm();
}

/// A triangle is degenerate when its area is below this fraction of its longest edge squared
/// (collinear or repeated vertices): it has no facet and its edges belong to its neighbours.
constexpr double kDegenerateRelArea = 1e-12;

} // namespace sp::mesh
