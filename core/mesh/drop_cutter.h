#pragma once
/// @file Drop-cutter: the lowest tool position above (x, y) at which an axial cutter touches a
/// triangle mesh without cutting into it. Exact vertex, edge and facet contacts for ball-end and
/// flat-end cutters; an XY grid limits each query to the triangles within the tool's reach.

#include "core/mesh/mesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sp::mesh {

enum class CutterShape : std::uint8_t { Ball, Flat };

struct Cutter {
    CutterShape shape = CutterShape::Ball;
    double radius = 3.0; ///< [mm]

    /// Parses `ball:R` or `flat:R` (R the radius in mm). Empty string on success, else why not.
    static std::string parse(const std::string& text, Cutter& out);
    std::string describe() const; ///< "ball R3 mm"
};

/// Which feature of a triangle holds the tool.
enum class Contact : std::uint8_t { None, Vertex, Edge, Facet };

struct DropResult {
    double z = 0.0;               ///< tool tip (lowest point of the cutter) [mm]
    Contact contact = Contact::None;
};

/// The tool tip height at which the cutter, centred on (x, y), rests on triangle `t` from above,
/// or Contact::None when the triangle is out of the tool's reach. Exact.
DropResult dropOnTriangle(const Cutter& cutter, const Triangle& t, double x, double y);

/// Drop-cutter against a whole mesh, with an XY grid over the triangles' reach.
/// Thread-safe for queries once built.
class DropCutter {
public:
    DropCutter(const TriangleMesh& mesh, const Cutter& cutter);

    /// The tool tip height above (x, y): the highest contact, or `floor` when no triangle is in
    /// reach (or all contacts are below it).
    DropResult drop(double x, double y, double floor) const;

    const Cutter& cutter() const { return m_cutter; }
    std::size_t gridEntries() const { return m_entries.size(); }

private:
    struct Prepared {
        Vec3 a, b, c;
        Vec3 normal; ///< unit, nz ≥ 0
        double minX, minY, maxX, maxY, maxZ;
    };
    Cutter m_cutter;
    std::vector<Prepared> m_triangles;
    double m_x0 = 0.0, m_y0 = 0.0, m_cell = 1.0;
    int m_nx = 1, m_ny = 1;
    std::vector<std::uint32_t> m_cellStart; ///< m_nx·m_ny + 1 offsets into m_entries
    std::vector<std::uint32_t> m_entries;   ///< triangle indices per cell
};

} // namespace sp::mesh
