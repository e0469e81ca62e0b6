#pragma once
// Analytic meshes for the drop-cutter and raster tests and the benchmark: every one built here,
// with known answers.

#include "core/mesh/mesh.h"

#include <functional>
#include <string>
#include <vector>

namespace sp::testgen {

using mesh::Triangle;
using mesh::Vec3;

/// z = f(x, y) over [x0, x1] × [y0, y1], n × m cells, two triangles each.
std::vector<Triangle> heightField(const std::function<double(double, double)>& f, double x0,
                                  double x1, double y0, double y1, int n, int m);

/// UV sphere of radius R about `centre` (vertices on the sphere, poles on the Z axis).
std::vector<Triangle> uvSphere(const Vec3& centre, double radius, int slices, int stacks);

/// Cylinder of radius R along X from x0 to x1, axis at height zAxis, y = 0; one vertex row on top.
std::vector<Triangle> xCylinder(double radius, double x0, double x1, double zAxis, int segments);

/// A step: z = 0 for x < 0, z = h for x ≥ 0, over [−w, w]²; the riser is a vertical face.
std::vector<Triangle> step(double h, double w);

/// ASCII STL text of the triangles.
std::string asciiStl(const std::vector<Triangle>& triangles, const std::string& name);

} // namespace sp::testgen
