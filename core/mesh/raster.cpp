#include "core/mesh/raster.h"

#include "core/geometry/douglas_peucker.h"
#include "core/util/number_text.h"
#include "core/util/parallel.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <thread>

namespace sp::mesh {

std::string RasterOptions::validate() const
{
    std::string out;
    auto bad = [&](bool cond, const char* msg) {
        if (cond) {
            if (!out.empty())
                out += "; ";
            out += msg;
        }
    };
    auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
    bad(!positive(cutter.radius), "tool radius must be positive");
    bad(!positive(stepOver), "step-over must be positive");
    bad(!std::isfinite(angleDeg), "pass angle must be a number");
    bad(!positive(chordTolerance), "toolpath tolerance must be positive");
    bad(!positive(sampleStep), "sample step must be positive");
    bad(!positive(minStep) || minStep > sampleStep, "minimum step must be positive and at most the sample step");
    bad(!positive(feed), "cutting feed must be positive");
    bad(!positive(plungeFeed), "plunge feed must be positive");
    bad(!(spindle >= 0.0) || !std::isfinite(spindle), "spindle speed must not be negative");
    bad(!std::isfinite(margin), "margin must be a number");
    bad(!std::isfinite(safeHeight), "safe height must be a number");
    return out;
}

namespace {

struct Line {
    double ax, ay, bx, by;
};

/// Samples the tool path above one XY line: uniform at the sample step, bisected where the
/// midpoint leaves the chord by more than half the tolerance, then Douglas–Peucker within the
/// other half. Where bisection reaches the minimum step and the path still jumps (a flat end
/// meeting a wall), the move climbs first and then goes across, so the chord never dips into
/// the part.
Pass sampleLine(const DropCutter& dc, const Line& line, double floor, const RasterOptions& o,
                std::size_t& queries)
{
    const double dx = line.bx - line.ax, dy = line.by - line.ay;
    const double len = std::hypot(dx, dy);
    const int n = std::max(1, static_cast<int>(std::ceil(len / o.sampleStep)));
    const double half = 0.5 * o.chordTolerance;
    auto at = [&](double u) {
        ++queries;
        const double x = line.ax + u * dx, y = line.ay + u * dy;
        return Vec3(x, y, dc.drop(x, y, floor).z);
    };
    const double minU = len > 0.0 ? o.minStep / len : 1.0;
    std::vector<Vec3> dense;
    dense.reserve(static_cast<std::size_t>(n) + 1);
    Vec3 left = at(0.0);
    dense.push_back(left);
    struct Span {
        double u0, u1;
        Vec3 p1;
    };
    std::vector<Span> stack;
    double u = 0.0;
    for (int i = 1; i <= n; ++i) {
        const double u1 = static_cast<double>(i) / n;
        stack.push_back({u, u1, at(u1)});
        while (!stack.empty()) {
            const Span s = stack.back();
            const Vec3 mid = at(0.5 * (s.u0 + s.u1));
            const double dev = mid.z() - 0.5 * (left.z() + s.p1.z());
            if (std::abs(dev) > half && s.u1 - s.u0 > minU) {
                stack.back().u0 = 0.5 * (s.u0 + s.u1); // right half, done after the left one
                stack.push_back({s.u0, 0.5 * (s.u0 + s.u1), mid});
                continue;
            }
            if (std::abs(dev) > half) {
                // Unresolved jump inside a minimum step: climb, go across, then descend.
                const double top = std::max({left.z(), s.p1.z(), mid.z()});
                if (left.z() < top)
                    dense.push_back(Vec3(left.x(), left.y(), top));
                if (s.p1.z() < top)
                    dense.push_back(Vec3(s.p1.x(), s.p1.y(), top));
            }
            dense.push_back(s.p1);
            left = s.p1;
            stack.pop_back();
        }
        u = u1;
    }
    const std::vector<std::size_t> keep = geometry::douglasPeucker(dense, half);
    Pass out;
    out.reserve(keep.size());
    for (std::size_t k : keep)
        out.push_back(dense[k]);
    return out;
}

} // namespace

namespace {

// The lines to sample over bounds b (plus margin) in the pass frame (direction d at the
// options' angle, step direction w): the passes, then (zig-zag) the links between their ends.
// `passes` is how many passes there are; false when more than a million.
bool rasterLines(const Bounds& b, double margin, const RasterOptions& options, std::vector<Line>& lines,
                 std::size_t& passes)
{
    // Pass frame: direction d, step direction w; passes cover the bounds (plus margin) as seen
    // in that frame.
    const double th = options.angleDeg * M_PI / 180.0;
    const double dx = std::cos(th), dy = std::sin(th);
    const double wx = -dy, wy = dx;
    double s0 = 1e300, s1 = -1e300, w0 = 1e300, w1 = -1e300;
    for (int k = 0; k < 4; ++k) {
        const double x = (k & 1) ? b.max.x() + margin : b.min.x() - margin;
        const double y = (k & 2) ? b.max.y() + margin : b.min.y() - margin;
        s0 = std::min(s0, x * dx + y * dy);
        s1 = std::max(s1, x * dx + y * dy);
        w0 = std::min(w0, x * wx + y * wy);
        w1 = std::max(w1, x * wx + y * wy);
    }
    std::vector<double> offsets;
    for (double w = w0; w < w1 - 1e-9 * (1.0 + std::abs(w1)); w += options.stepOver)
        offsets.push_back(w);
    offsets.push_back(w1);
    passes = offsets.size();
    constexpr std::size_t kMaxPasses = 1000000;
    if (passes > kMaxPasses)
        return false;

    for (std::size_t k = 0; k < passes; ++k) {
        const bool reverse = options.pattern == RasterPattern::ZigZag && (k % 2 == 1);
        const double sa = reverse ? s1 : s0, sb = reverse ? s0 : s1;
        const double w = offsets[k];
        lines.push_back({sa * dx + w * wx, sa * dy + w * wy, sb * dx + w * wx, sb * dy + w * wy});
    }
    if (options.pattern == RasterPattern::ZigZag)
        for (std::size_t k = 0; k + 1 < passes; ++k)
            lines.push_back({lines[k].bx, lines[k].by, lines[k + 1].ax, lines[k + 1].ay});

    return true;
}

// The sampled lines as the toolpath's passes: zig-zag as one continuous cut (pass, link,
// pass, ...; the links' ends are the passes' ends), one-way as the passes.
void joinPasses(std::vector<Pass>& sampled, std::size_t passes, RasterPattern pattern, Toolpath& path)
{
    if (pattern == RasterPattern::ZigZag) {
        // One continuous cut: pass, link, pass, ... (the link's ends are the passes' ends).
        Pass all;
        for (std::size_t k = 0; k < passes; ++k) {
            const Pass& p = sampled[k];
            all.insert(all.end(), p.begin() + (k == 0 ? 0 : 1), p.end());
            if (k + 1 < passes) {
                const Pass& link = sampled[passes + k];
                all.insert(all.end(), link.begin() + 1, link.end());
            }
        }
        path.passes.push_back(std::move(all));
    } else {
        sampled.resize(passes);
        path.passes = std::move(sampled);
    }
}

// The tool positions the first sampling of the passes takes (each pass from end to end at the
// sample step), against kMaxRasterPositions: beyond, a reason naming the number and the part's
// size, else empty. It is a floor: refinement adds positions where the surface bends.
std::string tooManyPositions(const std::vector<Line>& lines, const Bounds& b, const RasterOptions& options)
{
    double positions = 0.0;
    for (const Line& l : lines)
        positions += std::hypot(l.bx - l.ax, l.by - l.ay) / options.sampleStep + 1.0;
    if (!(positions > static_cast<double>(kMaxRasterPositions)))
        return {};
    char text[512];
    const Vec3 size = b.max - b.min;
    std::snprintf(text, sizeof text,
                  "the raster would sample %.3g tool positions (%zu passes over a part of %.6g x %.6g mm at a "
                  "sample step of %g mm), more than the %zu a run may take: check the mesh's size and "
                  "--mesh-scale (or use a larger --stepover or --sample-step)",
                  positions, lines.size(), size.x(), size.y(), options.sampleStep, kMaxRasterPositions);
    return text;
}

} // namespace

util::Expected<Toolpath> rasterToolpath(const TriangleMesh& mesh, const RasterOptions& options,
                                        const util::ProgressSink* progress,
                                        const util::CancelToken* cancel)
{
    using util::ErrorCode;
    if (const std::string why = options.validate(); !why.empty())
        return util::makeError(ErrorCode::InvalidOptions, why);
    if (mesh.triangles.empty())
        return util::makeError(ErrorCode::BadInput, "the mesh holds no triangle");
    const auto t0 = std::chrono::steady_clock::now();

    const Bounds& b = mesh.stats.bounds;
    const double margin = options.margin >= 0.0 ? options.margin : options.cutter.radius;
    Toolpath path;
    path.floorZ = b.min.z();
    path.safeZ = b.max.z() + (options.safeHeight >= 0.0 ? options.safeHeight : 5.0);

    std::vector<Line> lines;
    std::size_t passes = 0;
    if (!rasterLines(b, margin, options, lines, passes))
        return util::makeError(ErrorCode::InvalidOptions, "step-over gives more than 1,000,000 passes over the part");
    if (const std::string why = tooManyPositions(lines, b, options); !why.empty())
        return util::makeError(ErrorCode::BadInput, why);
    const DropCutter dc(mesh, options.cutter);
    std::vector<Pass> sampled(lines.size());
    std::atomic<std::size_t> next{0}, done{0}, queries{0};
    std::atomic<bool> stop{false};
    std::mutex progressMutex;
    util::ProgressThrottle throttle(progress, "toolpath");
    auto work = [&]() {
        std::size_t q = 0;
        for (;;) {
            const std::size_t k = next.fetch_add(1);
            if (k >= lines.size() || stop.load())
                break;
            if (cancel != nullptr && cancel->cancelled()) {
                stop.store(true);
                break;
            }
            sampled[k] = sampleLine(dc, lines[k], path.floorZ, options, q);
            const std::size_t d = done.fetch_add(1) + 1;
            if (progress != nullptr) {
                std::lock_guard<std::mutex> lock(progressMutex);
                throttle.report(static_cast<double>(d) / static_cast<double>(lines.size()));
            }
        }
        queries.fetch_add(q);
    };
    util::runOnThreads(util::threadCount(options.threads > 0 ? static_cast<unsigned>(options.threads) : 0,
                                         lines.size()),
                       work);
    if (stop.load() || (cancel != nullptr && cancel->cancelled()))
        return util::makeError(ErrorCode::Cancelled, "cancelled");

    joinPasses(sampled, passes, options.pattern, path);
    path.rasterPasses = passes;
    for (const Pass& p : path.passes)
        path.points += p.size();
    path.queries = queries.load();
    path.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return path;
}

namespace {

/// 4 decimals without trailing zeros; `up` rounds up (Z: rounding never lowers the tool).
std::string number(double v, bool up = false)
{
    return util::fixedDecimals(up ? std::ceil(v * 1e4 - 1e-6) / 1e4 : v, 4, false);
}

} // namespace

std::string writeProgram(const Toolpath& path, const RasterOptions& o, const std::string& modelName)
{
    std::string out;
    out.reserve(path.points * 28 + 512);
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "(SplinePost raster finishing of %s)\n(cutter %s, step-over %g mm, %g deg, %s, "
                  "toolpath tolerance %g mm)\n(tool tip positions in mm; Z rounded up to 0.0001 mm)\n",
                  modelName.c_str(), o.cutter.describe().c_str(), o.stepOver, o.angleDeg,
                  o.pattern == RasterPattern::ZigZag ? "zig-zag" : "one-way", o.chordTolerance);
    out += buf;
    out += "G21 G90 G17 G94\n";
    out += "G0 Z" + number(path.safeZ, true) + "\n";
    if (o.spindle > 0.0)
        out += "S" + number(o.spindle) + " M3\n";
    std::string lx, ly, lz;
    for (const Pass& pass : path.passes) {
        if (pass.empty())
            continue;
        const std::string x0 = number(pass[0].x()), y0 = number(pass[0].y());
        out += "G0 X" + x0 + " Y" + y0 + "\n";
        lz = number(pass[0].z(), true);
        out += "G1 Z" + lz + " F" + number(o.plungeFeed) + "\n";
        lx = x0;
        ly = y0;
        bool first = true;
        for (std::size_t i = 1; i < pass.size(); ++i) {
            const std::string x = number(pass[i].x()), y = number(pass[i].y()),
                              z = number(pass[i].z(), true);
            if (x == lx && y == ly && z == lz)
                continue;
            std::string line = first ? "G1" : "";
            auto word = [&](char axis, const std::string& v, std::string& last) {
                if (v != last) {
                    if (!line.empty())
                        line += ' ';
                    line += axis;
                    line += v;
                    last = v;
                }
            };
            word('X', x, lx);
            word('Y', y, ly);
            word('Z', z, lz);
            if (first)
                line += " F" + number(o.feed);
            first = false;
            out += line;
            out += '\n';
        }
        out += "G0 Z" + number(path.safeZ, true) + "\n";
    }
    out += "M5\nM30\n";
    return out;
}

} // namespace sp::mesh
