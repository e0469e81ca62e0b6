#include "core/mesh/drop_cutter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace sp::mesh {

std::string Cutter::parse(const std::string& text, Cutter& out)
{
    const auto colon = text.find(':');
    if (colon == std::string::npos)
        return "expected ball:R or flat:R (R the radius in mm), got '" + text + "'";
    const std::string kind = text.substr(0, colon);
    const std::string value = text.substr(colon + 1);
    char* end = nullptr;
    const double r = std::strtod(value.c_str(), &end);
    if (value.empty() || end == nullptr || *end != '\0' || !(r > 0.0) || !std::isfinite(r))
        return "tool radius must be a positive number, got '" + value + "'";
    if (kind == "ball")
        out.shape = CutterShape::Ball;
    else if (kind == "flat")
        out.shape = CutterShape::Flat;
    else
        return "unknown cutter '" + kind + "' (ball or flat)";
    out.radius = r;
    return {};
}

std::string Cutter::describe() const
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s R%g mm", shape == CutterShape::Ball ? "ball" : "flat", radius);
    return buf;
}

namespace {

void keepHigher(DropResult& best, double z, Contact c)
{
    if (best.contact == Contact::None || z > best.z) {
        best.z = z;
        best.contact = c;
    }
}

/// True when (px, py) lies in the XY projection of triangle abc (closed).
bool insideXY(const Vec3& a, const Vec3& b, const Vec3& c, double px, double py)
{
    const double d1 = (b.x() - a.x()) * (py - a.y()) - (b.y() - a.y()) * (px - a.x());
    const double d2 = (c.x() - b.x()) * (py - b.y()) - (c.y() - b.y()) * (px - b.x());
    const double d3 = (a.x() - c.x()) * (py - c.y()) - (a.y() - c.y()) * (px - c.x());
    const bool neg = d1 < 0.0 || d2 < 0.0 || d3 < 0.0;
    const bool pos = d1 > 0.0 || d2 > 0.0 || d3 > 0.0;
    return !(neg && pos);
}

/// The profile height of the cutter at horizontal distance d from its axis, above its tip.
double profileHeight(const Cutter& cutter, double d2)
{
    if (cutter.shape == CutterShape::Flat)
        return 0.0;
    const double r = cutter.radius;
    return r - std::sqrt(std::max(0.0, r * r - d2));
}

void vertexContact(const Cutter& cutter, const Vec3& v, double x, double y, DropResult& best)
{
    const double dx = v.x() - x, dy = v.y() - y;
    const double d2 = dx * dx + dy * dy;
    if (d2 > cutter.radius * cutter.radius)
        return;
    keepHigher(best, v.z() - profileHeight(cutter, d2), Contact::Vertex);
}

void edgeContact(const Cutter& cutter, const Vec3& a, const Vec3& b, double x, double y,
                 DropResult& best)
{
    const double ux0 = b.x() - a.x(), uy0 = b.y() - a.y();
    const double len = std::hypot(ux0, uy0);
    if (!(len > 1e-12))
        return; // vertical edge: its end points are the contacts
    const double ux = ux0 / len, uy = uy0 / len;
    const double px = x - a.x(), py = y - a.y();
    const double d = ux * py - uy * px; // horizontal distance of the axis from the edge's line
    const double r = cutter.radius;
    if (std::abs(d) > r)
        return; // out of reach (a tangent edge counts, as a tangent vertex does)
    const double s = std::sqrt(std::max(0.0, r * r - d * d)); // half-chord of the cutter in the edge's vertical plane
    const double t0 = ux * px + uy * py;       // foot of the axis along the edge
    const double m = (b.z() - a.z()) / len;    // slope of the edge
    double t = 0.0, tip = 0.0;
    if (cutter.shape == CutterShape::Ball) {
        // In the edge's vertical plane the ball is a circle of radius s centred at t0; resting on
        // the line z = a.z + m·t it touches at t0 + s·m/√(1+m²), its centre s·√(1+m²) above.
        const double root = std::sqrt(1.0 + m * m);
        t = t0 + s * m / root;
        tip = a.z() + m * t0 + s * root - r;
    } else {
        // The flat bottom is a chord [t0 − s, t0 + s] at the tip height: the edge's highest point
        // over it is the chord end uphill.
        // A level edge is at one height along the whole overlap of chord and edge.
        if (m == 0.0) {
            if (t0 + s < 0.0 || t0 - s > len)
                return;
            t = std::clamp(t0, 0.0, len);
        } else {
            t = m > 0.0 ? t0 + s : t0 - s;
        }
        tip = a.z() + m * t;
    }
    if (t < 0.0 || t > len)
        return; // the contact lies beyond an end point: a vertex contact
    keepHigher(best, tip, Contact::Edge);
}

void facetContact(const Cutter& cutter, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n,
                  double x, double y, DropResult& best)
{
    if (!(n.z() > 1e-12))
        return; // vertical facet: its edges hold the tool
    const double r = cutter.radius;
    const double h = std::hypot(n.x(), n.y());
    if (cutter.shape == CutterShape::Ball) {
        // Centre on the plane's offset at distance r; contact = centre − r·n.
        // Solve n·((x, y, zc) − a) = r for zc.
        const double zc = a.z() + (r - n.x() * (x - a.x()) - n.y() * (y - a.y())) / n.z();
        const double cx = x - r * n.x(), cy = y - r * n.y();
        if (!insideXY(a, b, c, cx, cy))
            return;
        keepHigher(best, zc - r, Contact::Facet);
        return;
    }
    // Flat: the rim point uphill, (x, y) + R·w with w = −(nx, ny)/|(nx, ny)|; a level facet
    // touches the whole bottom, (x, y) stands for it (contacts off the facet are its edges').
    double qx = x, qy = y;
    if (h > 1e-15) {
        qx = x - r * n.x() / h;
        qy = y - r * n.y() / h;
    }
    if (!insideXY(a, b, c, qx, qy))
        return;
    const double planeZ = a.z() - (n.x() * (qx - a.x()) + n.y() * (qy - a.y())) / n.z();
    keepHigher(best, planeZ, Contact::Facet);
}

Vec3 upNormal(const Vec3& a, const Vec3& b, const Vec3& c)
{
    Vec3 n = (b - a).cross(c - a);
    const double len = n.norm();
    if (!(len > 0.0))
        return Vec3::Zero();
    n /= len;
    // Meshes come with either winding (and many with no normals at all): the tool only ever
    // meets a facet from above.
    return n.z() < 0.0 ? Vec3(-n) : n;
}

DropResult contactOf(const Cutter& cutter, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n,
                     double x, double y)
{
    DropResult best;
    facetContact(cutter, a, b, c, n, x, y, best);
    edgeContact(cutter, a, b, x, y, best);
    edgeContact(cutter, b, c, x, y, best);
    edgeContact(cutter, c, a, x, y, best);
    vertexContact(cutter, a, x, y, best);
    vertexContact(cutter, b, x, y, best);
    vertexContact(cutter, c, x, y, best);
    return best;
}

} // namespace

DropResult dropOnTriangle(const Cutter& cutter, const Triangle& t, double x, double y)
{
    return contactOf(cutter, t.v[0], t.v[1], t.v[2], upNormal(t.v[0], t.v[1], t.v[2]), x, y);
}

DropCutter::DropCutter(const TriangleMesh& mesh, const Cutter& cutter) : m_cutter(cutter)
{
    const double r = cutter.radius;
    m_triangles.reserve(mesh.triangles.size());
    std::vector<double> extents;
    extents.reserve(mesh.triangles.size());
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const Triangle& t : mesh.triangles) {
        Prepared p;
        p.a = t.v[0];
        p.b = t.v[1];
        p.c = t.v[2];
        p.normal = upNormal(p.a, p.b, p.c);
        p.maxZ = std::max({p.a.z(), p.b.z(), p.c.z()});
        p.minX = std::min({p.a.x(), p.b.x(), p.c.x()});
        p.maxX = std::max({p.a.x(), p.b.x(), p.c.x()});
        p.minY = std::min({p.a.y(), p.b.y(), p.c.y()});
        p.maxY = std::max({p.a.y(), p.b.y(), p.c.y()});
        x0 = std::min(x0, p.minX);
        y0 = std::min(y0, p.minY);
        x1 = std::max(x1, p.maxX);
        y1 = std::max(y1, p.maxY);
        extents.push_back(std::max(p.maxX - p.minX, p.maxY - p.minY));
        m_triangles.push_back(p);
    }
    if (m_triangles.empty()) {
        m_cellStart.assign(2, 0);
        return;
    }
    // Cell size: half the tool radius, but not below half the median triangle extent, so that a
    // triangle's reach covers at most about 7×7 cells; at most 4 M cells.
    std::nth_element(extents.begin(), extents.begin() + extents.size() / 2, extents.end());
    const double median = extents[extents.size() / 2];
    const double spanX = x1 - x0 + 2.0 * r, spanY = y1 - y0 + 2.0 * r;
    m_cell = std::max({0.5 * r, 0.5 * median, std::sqrt(spanX * spanY / 4.0e6), 1e-9});
    m_x0 = x0 - r;
    m_y0 = y0 - r;
    m_nx = static_cast<int>(std::floor(spanX / m_cell)) + 1; // reach's far edge inside
    m_ny = static_cast<int>(std::floor(spanY / m_cell)) + 1;
    auto cellRange = [&](const Prepared& p, int& i0, int& i1, int& j0, int& j1) {
        i0 = std::clamp(static_cast<int>(std::floor((p.minX - r - m_x0) / m_cell)), 0, m_nx - 1);
        i1 = std::clamp(static_cast<int>(std::floor((p.maxX + r - m_x0) / m_cell)), 0, m_nx - 1);
        j0 = std::clamp(static_cast<int>(std::floor((p.minY - r - m_y0) / m_cell)), 0, m_ny - 1);
        j1 = std::clamp(static_cast<int>(std::floor((p.maxY + r - m_y0) / m_cell)), 0, m_ny - 1);
    };
    // Two passes (count, fill): a compact CSR layout, one allocation.
    std::vector<std::uint32_t> count(static_cast<std::size_t>(m_nx) * m_ny + 1, 0);
    for (const Prepared& p : m_triangles) {
        int i0, i1, j0, j1;
        cellRange(p, i0, i1, j0, j1);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                ++count[static_cast<std::size_t>(j) * m_nx + i + 1];
    }
    for (std::size_t k = 1; k < count.size(); ++k)
        count[k] += count[k - 1];
    m_cellStart = count;
    m_entries.resize(count.back());
    for (std::uint32_t idx = 0; idx < m_triangles.size(); ++idx) {
        int i0, i1, j0, j1;
        cellRange(m_triangles[idx], i0, i1, j0, j1);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                m_entries[count[static_cast<std::size_t>(j) * m_nx + i]++] = idx;
    }
    // Highest triangles first: the tip never rests above a triangle's highest vertex, so a query
    // stops at the first triangle whose top is below the best contact found.
    for (std::size_t cell = 0; cell + 1 < m_cellStart.size(); ++cell)
        std::sort(m_entries.begin() + m_cellStart[cell], m_entries.begin() + m_cellStart[cell + 1],
                  [&](std::uint32_t a, std::uint32_t b) { return m_triangles[a].maxZ > m_triangles[b].maxZ; });
}

DropResult DropCutter::drop(double x, double y, double floor) const
{
    DropResult best;
    best.z = floor;
    const int i = static_cast<int>(std::floor((x - m_x0) / m_cell));
    const int j = static_cast<int>(std::floor((y - m_y0) / m_cell));
    if (i < 0 || j < 0 || i >= m_nx || j >= m_ny || m_triangles.empty())
        return best;
    const std::size_t cell = static_cast<std::size_t>(j) * m_nx + i;
    const double r = m_cutter.radius;
    for (std::uint32_t k = m_cellStart[cell]; k < m_cellStart[cell + 1]; ++k) {
        const Prepared& p = m_triangles[m_entries[k]];
        if (p.maxZ <= best.z)
            break;
        const double ex = std::max({p.minX - x, x - p.maxX, 0.0});
        const double ey = std::max({p.minY - y, y - p.maxY, 0.0});
        const double e2 = ex * ex + ey * ey;
        if (e2 > r * r)
            continue;
        // Nothing of the triangle is nearer the axis than its box: the profile lifts it at least
        // that much.
        if (p.maxZ - profileHeight(m_cutter, e2) <= best.z)
            continue;
        const DropResult c = contactOf(m_cutter, p.a, p.b, p.c, p.normal, x, y);
        if (c.contact != Contact::None && c.z > best.z) {
            best = c;
        }
    }
    return best;
}

} // namespace sp::mesh
