#pragma once
/// @file Douglas–Peucker polyline simplification: the baseline a spline fit must beat, and the
/// filter the mesh raster applies to its dense samples.

#include "core/geometry/vec3.h"

#include <vector>

namespace sp::geometry {

/// Indices of the vertices a 3D Douglas–Peucker simplification keeps at `tolerance` [mm]
/// (first and last always). Iterative, so long polylines do not exhaust the stack.
std::vector<std::size_t> douglasPeucker(const std::vector<Vec3>& points, double tolerance);

} // namespace sp::geometry
