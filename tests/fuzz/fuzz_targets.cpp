#include "tests/fuzz/fuzz_targets.h"

#include "core/export/path_json.h"
#include "core/fitting/fitter.h"
#include "core/export/gcode_writer.h"
#include "core/gcode/reader.h"
#include "core/machine/machine_profile.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace sp::fuzz {

namespace {
std::string text(const std::uint8_t* data, std::size_t size)
{
    return std::string(reinterpret_cast<const char*>(data), size);
}

/// An invariant the fuzzer must never break: abort, so it counts as a crash.
void check(bool ok)
{
    if (!ok)
        std::abort();
}
} // namespace

int gcodeReader(const std::uint8_t* data, std::size_t size)
{
    gcode::ReadOptions options;
    options.fileName = "fuzz.ngc";
    // Loops and calls run under a budget of executed lines: an endless loop must end as an
    // error, quickly (the default budget is 10 million lines).
    options.maxExecutedLines = 20000;
    // Tools for cutter radius compensation: G41/G42 D1–D3 are computed, not left to the control.
    options.tools.diameters = {{1, 2.0}, {2, 6.35}, {3, 0.5}};
    auto program = gcode::readProgram(text(data, size), options);
    if (!program) {
        // A failed read always says where.
        check(!program.error().diagnostics.empty() || !program.error().message.empty());
        return 0;
    }
    // Any text makes a block but the empty one, and a UTF-8 byte order mark alone, which the
    // reader skips (a file an editor saved empty).
    const bool onlyMark = size == 3 && data[0] == 0xEF && data[1] == 0xBB && data[2] == 0xBF;
    check(program->blocks.size() >= 1 || size == 0 || onlyMark);
    for (const auto& m : program->motions)
        check(m.block < program->blocks.size() && std::isfinite(m.end.x()) && std::isfinite(m.end.y()) &&
              std::isfinite(m.end.z()));
    // A compensated path is written anew block by block, in order (the export takes them so).
    for (std::size_t i = 1; i < program->evaluatedBlocks.size(); ++i)
        check(program->evaluatedBlocks[i - 1].first < program->evaluatedBlocks[i].first);
    // Small programs go through the fitter too (its tolerance guarantee must hold).
    if (program->motions.size() <= 64) {
        fitting::FitOptions fo;
        fo.tolerance = 0.01;
        fo.arcPlanes = 7; // arcs in every plane, for the writers below
        auto path = fitting::fitProgram(*program, machine::MachineProfile{}, fo);
        if (path) {
            check(!(path->stats.maxDeviation > fo.tolerance * (1 + 1e-9)));
            // And the writers, for every dialect (read curves, kept blocks, modal restores).
            for (const exporting::Dialect& d : exporting::dialects()) {
                exporting::GcodeWriteOptions wo;
                wo.dialect = d.id;
                const auto out = exporting::writeGcode(*program, *path, wo);
                check(!out.text.empty() || program->blocks.empty());
            }
        }
    }
    return 0;
}

int machineProfile(const std::uint8_t* data, std::size_t size)
{
    auto p = machine::parseMachineProfile(text(data, size), "fuzz.json");
    if (p) {
        check(p->validate().empty());
        // What is written reads back the same, to rounding: feeds are stored per second and
        // written per minute, so x / 60 · 60 may differ from x in the last bit (found by fuzzing).
        auto again = machine::parseMachineProfile(machine::machineProfileToJson(*p), "again.json");
        check(again.ok());
        auto same = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); };
        for (int i = 0; i < 3; ++i)
            check(same(again->acceleration[i], p->acceleration[i]) && same(again->velocity[i], p->velocity[i]));
        check(same(again->maxFeed, p->maxFeed) && same(again->rapidFeed, p->rapidFeed) &&
              same(again->period, p->period) && same(again->chordError, p->chordError) &&
              same(again->alpha, p->alpha) && same(again->breakLength, p->breakLength));
        check(again->fanucMode == p->fanucMode && again->increment == p->increment &&
              same(again->arcSegmentMm, p->arcSegmentMm));
    }
    return 0;
}

int pathJson(const std::uint8_t* data, std::size_t size)
{
    auto doc = exporting::readPathJson(text(data, size), "fuzz.path.json");
    if (doc)
        for (const auto& s : doc->segments)
            check(s.type != fitting::SegmentType::BSpline || s.spline.valid());
    return 0;
}

Target targetByName(const std::string& name)
{
    if (name == "gcode")
        return gcodeReader;
    if (name == "machine")
        return machineProfile;
    if (name == "path")
        return pathJson;
    return nullptr;
}

} // namespace sp::fuzz
