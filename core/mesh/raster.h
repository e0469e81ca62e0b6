#pragma once
/// @file Parallel-plane finishing: raster passes over a mesh by drop-cutter, sampled so that
/// the G01 polyline stays within a chord tolerance of the true tool path, written as the
/// micro-segment program a CAM system would write.

#include "core/mesh/drop_cutter.h"
#include "core/util/cancel.h"
#include "core/util/expected.h"

#include <string>
#include <vector>

namespace sp::mesh {

enum class RasterPattern : std::uint8_t { ZigZag, OneWay };

/// The most tool positions a raster may sample at first (its passes at the sample step): some
/// 4 GB of memory by the time its program is planned. A larger one is refused before any work,
/// with the number and a hint that the mesh's scale may be wrong.
constexpr std::size_t kMaxRasterPositions = 20000000;

struct RasterOptions {
    Cutter cutter;
    double stepOver = 0.5;     ///< distance between passes [mm]
    double angleDeg = 0.0;     ///< pass direction: 0 along X, 90 along Y
    RasterPattern pattern = RasterPattern::ZigZag;
    double margin = -1.0;      ///< beyond the part's XY bounds [mm]; < 0: the tool radius
    double chordTolerance = 0.002; ///< polyline vs true tool path [mm]
    double sampleStep = 0.1;   ///< initial sampling step along a pass [mm]
    double minStep = 0.005;    ///< refinement stops here [mm]
    double safeHeight = -1.0;  ///< above the part's top [mm]; < 0: 5 mm
    double feed = 1000.0;      ///< cutting feed [mm/min]
    double plungeFeed = 300.0; ///< [mm/min]
    double spindle = 10000.0;  ///< [rpm]; 0 writes no S/M3
    int threads = 0;           ///< 0: every core

    std::string validate() const; ///< empty when valid, else one message per problem

    /// The cutting feed [mm/min], and the plunge feed: `plunge` when not negative, else a third
    /// of the cutting feed (the default both the CLI and the GUI use).
    void setFeeds(double cut, double plunge = -1.0)
    {
        feed = cut;
        plungeFeed = plunge >= 0.0 ? plunge : cut / 3.0;
    }
};

/// One cutting pass: tool tip positions [mm], in cutting order.
using Pass = std::vector<Vec3>;

struct Toolpath {
    std::vector<Pass> passes;  ///< cuts between plunge and retract (zig-zag: one)
    std::size_t rasterPasses = 0; ///< parallel passes over the part
    double safeZ = 0.0;
    double floorZ = 0.0;     ///< where the tool goes with no triangle in reach
    std::size_t points = 0;  ///< tool positions written (all passes)
    std::size_t queries = 0; ///< drop-cutter queries made
    double seconds = 0.0;    ///< wall time of the toolpath computation
};

/// Computes the passes. Progress stage "toolpath"; Cancelled when `cancel` is set.
util::Expected<Toolpath> rasterToolpath(const TriangleMesh& mesh, const RasterOptions& options,
                                        const util::ProgressSink* progress = nullptr,
                                        const util::CancelToken* cancel = nullptr);

/// The program text: header comments, G21 G90 G17, spindle, safe height, each pass plunged
/// into at the plunge feed, linked (zig-zag: fed along the ground; one-way: retract, rapid,
/// plunge), M5 M30. Coordinates with 4 decimals, Z rounded up so rounding never gouges.
std::string writeProgram(const Toolpath& path, const RasterOptions& options,
                         const std::string& modelName);

} // namespace sp::mesh
