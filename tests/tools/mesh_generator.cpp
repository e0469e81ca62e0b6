#include "tests/tools/mesh_generator.h"

#include <cmath>
#include <cstdio>

namespace sp::testgen {

std::vector<Triangle> heightField(const std::function<double(double, double)>& f, double x0,
                                  double x1, double y0, double y1, int n, int m)
{
    std::vector<Triangle> out;
    out.reserve(static_cast<std::size_t>(2 * n * m));
    auto p = [&](int i, int j) {
        const double x = x0 + (x1 - x0) * i / n, y = y0 + (y1 - y0) * j / m;
        return Vec3(x, y, f(x, y));
    };
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) {
            out.push_back({{p(i, j), p(i + 1, j), p(i + 1, j + 1)}});
            out.push_back({{p(i, j), p(i + 1, j + 1), p(i, j + 1)}});
        }
    return out;
}

std::vector<Triangle> uvSphere(const Vec3& c, double r, int slices, int stacks)
{
    std::vector<Triangle> out;
    auto p = [&](int i, int j) {
        const double th = M_PI * j / stacks;           // from the north pole
        const double ph = 2.0 * M_PI * i / slices;
        return Vec3(c.x() + r * std::sin(th) * std::cos(ph), c.y() + r * std::sin(th) * std::sin(ph),
                    c.z() + r * std::cos(th));
    };
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            const Vec3 a = p(i, j), b = p(i + 1, j), cc = p(i + 1, j + 1), d = p(i, j + 1);
            if (j > 0)
                out.push_back({{a, b, cc}});
            if (j + 1 < stacks)
                out.push_back({{a, cc, d}});
        }
    return out;
}

std::vector<Triangle> xCylinder(double r, double x0, double x1, double zAxis, int segments)
{
    std::vector<Triangle> out;
    auto p = [&](double x, int k) {
        const double ph = 2.0 * M_PI * k / segments; // 0 = top
        return Vec3(x, r * std::sin(ph), zAxis + r * std::cos(ph));
    };
    for (int k = 0; k < segments; ++k) {
        out.push_back({{p(x0, k), p(x1, k), p(x1, k + 1)}});
        out.push_back({{p(x0, k), p(x1, k + 1), p(x0, k + 1)}});
    }
    return out;
}

std::vector<Triangle> step(double h, double w)
{
    std::vector<Triangle> out;
    const Vec3 a(-w, -w, 0), b(0, -w, 0), c(0, w, 0), d(-w, w, 0);
    out.push_back({{a, b, c}});
    out.push_back({{a, c, d}});
    const Vec3 e(0, -w, h), f(w, -w, h), g(w, w, h), k(0, w, h);
    out.push_back({{e, f, g}});
    out.push_back({{e, g, k}});
    out.push_back({{b, c, k}}); // riser
    out.push_back({{b, k, e}});
    return out;
}

std::string asciiStl(const std::vector<Triangle>& triangles, const std::string& name)
{
    std::string s = "solid " + name + "\n";
    char buf[256];
    for (const Triangle& t : triangles) {
        const Vec3 n = (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]).normalized();
        std::snprintf(buf, sizeof buf, "  facet normal %.9g %.9g %.9g\n    outer loop\n", n.x(), n.y(), n.z());
        s += buf;
        for (const Vec3& v : t.v) {
            std::snprintf(buf, sizeof buf, "      vertex %.9g %.9g %.9g\n", v.x(), v.y(), v.z());
            s += buf;
        }
        s += "    endloop\n  endfacet\n";
    }
    s += "endsolid " + name + "\n";
    return s;
}

} // namespace sp::testgen
