#include "core/gcode/reader.h"
#include "core/gcode/reader_private.h"

namespace sp::gcode {

using detail::Reader;
using util::Diagnostic;
using util::ErrorCode;

void planeAxes(Plane plane, int& a0, int& a1, int& an)
{
    a0 = 0; a1 = 1; an = 2;
    if (plane == Plane::ZX) {
        a0 = 2; a1 = 0; an = 1;
    } else if (plane == Plane::YZ) {
        a0 = 1; a1 = 2; an = 0;
    }
}

ArcGeometry arcGeometry(const ArcData& arc, const Vec3& start, const Vec3& end, bool clockwise)
{
    constexpr double kTwoPi = 6.283185307179586476925;
    ArcGeometry g;
    planeAxes(arc.plane, g.a0, g.a1, g.an);
    const double s0 = start[g.a0] - arc.center[g.a0], s1 = start[g.a1] - arc.center[g.a1];
    const double t0 = end[g.a0] - arc.center[g.a0], t1 = end[g.a1] - arc.center[g.a1];
    g.r0 = std::hypot(s0, s1);
    g.r1 = std::hypot(t0, t1);
    g.theta0 = std::atan2(s1, s0);
    double sweep = std::atan2(t1, t0) - g.theta0;
    if (clockwise) {
        while (sweep >= 0.0)
            sweep -= kTwoPi;
    } else {
        while (sweep <= 0.0)
            sweep += kTwoPi;
    }
    g.sweep = sweep + (clockwise ? -kTwoPi : kTwoPi) * arc.extraTurns;
    return g;
}

Vec3 arcPoint(const ArcData& arc, const ArcGeometry& g, const Vec3& start, const Vec3& end, double t)
{
    const double th = g.theta0 + t * g.sweep;
    const double r = g.r0 + t * (g.r1 - g.r0);
    Vec3 p = start;
    p[g.a0] = arc.center[g.a0] + r * std::cos(th);
    p[g.a1] = arc.center[g.a1] + r * std::sin(th);
    p[g.an] = start[g.an] + t * (end[g.an] - start[g.an]);
    return p;
}

ProgramStats computeStats(const Program& program)
{
    ProgramStats s;
    s.lines = program.blocks.size();
    s.compensatedMoves = program.compensatedMoves;
    s.unknownStartMoves = program.unknownStartMoves;
    for (const Dwell& d : program.dwells)
        s.dwellSeconds += d.seconds;
    // Every block of a G06.2 or G5.2 curve but the closing one: a motion block of no motion.
    for (const Block& b : program.blocks)
        if (b.kind == BlockKind::Motion && b.motion < 0) {
            ++s.splineBlocks;
            ++s.motionBlocks;
        }
    for (std::size_t i = 0; i < program.motions.size(); ++i) {
        const Motion& m = program.motions[i];
        const bool moves = (m.end - program.motionStart(i)).norm() > util::kSamePointMm;
        switch (m.type) {
        case MotionType::Rapid: ++s.rapids; break;
        case MotionType::Linear:
            if (moves) {
                ++s.g01Segments;
                ++s.motionBlocks;
            } else {
                ++s.zeroLengthG01;
            }
            break;
        case MotionType::Quadratic:
            ++s.splineBlocks;
            ++s.motionBlocks;
            break;
        case MotionType::Nurbs: // its closing block; the others below
            ++s.splineBlocks;
            ++s.motionBlocks;
            break;
        default:
            ++s.arcs;
            ++s.motionBlocks; // a full circle has start == end and still moves
            break;
        }
    }
    return s;
}

util::Expected<Program> readProgram(std::string text, const ReadOptions& options,
                                    const util::ProgressSink* progress,
                                    const util::CancelToken* cancel)
{
    Program program;
    program.path = options.fileName;
    program.text = std::move(text);
    // A UTF-8 byte order mark, as some Windows editors write one: not part of the program.
    if (program.text.rfind("\xEF\xBB\xBF", 0) == 0)
        program.text.erase(0, 3);
    if (program.text.find('\0') != std::string::npos) {
        const std::size_t at = program.text.find('\0');
        std::uint32_t line = 1, col = 1;
        for (std::size_t i = 0; i < at; ++i) {
            if (program.text[i] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        return util::makeError(ErrorCode::BadInput, "not a text file (NUL byte)",
                               {Diagnostic{Diagnostic::Severity::Error, options.fileName, line, col,
                                           "NUL byte: this is not a G-code text file"}});
    }
    Reader reader(program, options);
    const bool ok = reader.run(progress, cancel);
    if (reader.cancelled())
        return util::makeError(ErrorCode::Cancelled, "reading cancelled");
    if (!ok) {
        auto& errors = reader.errors();
        std::string message = std::to_string(errors.size()) + " error" +
                              (errors.size() == 1 ? "" : "s") + " in " +
                              (options.fileName.empty() ? std::string("<input>") : options.fileName);
        if (errors.size() >= options.maxErrors)
            message += " (stopped after " + std::to_string(options.maxErrors) + ")";
        return util::makeError(ErrorCode::BadInput, std::move(message), std::move(errors));
    }
    return program;
}

util::Expected<Program> readProgramFile(const std::string& path, ReadOptions options,
                                        const util::ProgressSink* progress,
                                        const util::CancelToken* cancel)
{
    auto text = util::readFile(path);
    if (!text)
        return text.takeError();
    if (options.fileName.empty())
        options.fileName = path;
    if (options.subroutineDir.empty()) {
        const std::size_t slash = path.find_last_of('/');
        options.subroutineDir = slash == std::string::npos ? std::string(".") : path.substr(0, slash);
    }
    return readProgram(std::move(text).value(), options, progress, cancel);
}

} // namespace sp::gcode

