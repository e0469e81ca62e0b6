#include "core/planning/machine_profile.h"

#include "core/util/file_io.h"
#include "core/util/tolerances.h"

#include "core/util/json_text.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace sp::planning {

using nlohmann::json;
using util::Diagnostic;
using util::ErrorCode;

namespace {
constexpr const char* kFormat = "splinepost-machine";

bool positive(double v) { return v > 0.0 && std::isfinite(v); }

} // namespace

std::string MachineProfile::validate() const
{
    std::string out;
    auto bad = [&out](const std::string& m) { out += (out.empty() ? "" : "; ") + m; };
    // Feeds and axis velocities as the command line takes them: from 1 to 10,000,000 mm/min (a
    // feed of 1e-7 would plan a program for years).
    auto feed = [](double mmPerSecond) {
        const double perMin = mmPerSecond * util::kSecondsPerMinute;
        return perMin >= 1.0 && perMin <= util::kMaxFeed;
    };
    for (int i = 0; i < 3; ++i) {
        if (!positive(acceleration[i]))
            bad(std::string("acceleration of axis ") + "XYZ"[i] + " must be positive");
        if (!feed(velocity[i]))
            bad(std::string("velocity of axis ") + "XYZ"[i] + " must be from 1 to 10000000 mm/min");
    }
    if (!feed(maxFeed))
        bad("max feed must be from 1 to 10000000 mm/min");
    if (!feed(rapidFeed))
        bad("rapid feed must be from 1 to 10000000 mm/min");
    if (!positive(period))
        bad("sampling period must be positive");
    else if (period > 1.0)
        bad("sampling period above 1 s is not a servo period");
    if (chordError < 0.0 || !std::isfinite(chordError))
        bad("chord error must be zero (off) or positive");
    if (!positive(alpha))
        bad("alpha must be positive");
    if (!positive(breakLength))
        bad("break length must be positive");
    if (!positive(arcSpiralToleranceMm) || arcSpiralToleranceMm > 10.0)
        bad("arc spiral tolerance (mm) must be positive, at most 10 mm");
    if (!positive(arcSpiralToleranceInch) || arcSpiralToleranceInch > 0.4)
        bad("arc spiral tolerance (inch) must be positive, at most 0.4 in");
    if (fanucMode != "none" && fanucMode != "hpcc" && fanucMode != "aicc")
        bad("fanuc mode must be none, hpcc or aicc");
    if (increment != "IS-B" && increment != "IS-C")
        bad("increment must be IS-B or IS-C");
    if (!positive(arcSegmentMm) || arcSegmentMm > 100.0)
        bad("arc segment must be positive, at most 100 mm");
    return out;
}

util::Expected<MachineProfile> parseMachineProfile(const std::string& text,
                                                   const std::string& fileName)
{
    auto fail = [&](std::size_t at, std::string msg) {
        Diagnostic d{Diagnostic::Severity::Error, fileName, 0, 0, msg};
        if (at != std::string::npos)
            util::locateOffset(text, at, d.line, d.column);
        return util::makeError(ErrorCode::BadInput, d.format(), {d});
    };
    json j;
    auto parsed = util::parseJsonText(text, fileName);
    if (!parsed)
        return parsed.takeError();
    j = std::move(parsed).value();
    if (!j.is_object())
        return fail(std::string::npos, "a machine profile is a JSON object");
    MachineProfile p;
    const double perMin = 1.0 / util::kSecondsPerMinute;
    try {
        for (auto it = j.begin(); it != j.end(); ++it) {
            const std::string& key = it.key();
            const json& v = it.value();
            auto vec3 = [&](Vec3& out, double scale) {
                if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
                    throw std::runtime_error("'" + key + "' must be an array of three numbers");
                for (int i = 0; i < 3; ++i)
                    out[i] = v.at(static_cast<std::size_t>(i)).get<double>() * scale;
            };
            auto num = [&](double& out, double scale) {
                if (!v.is_number())
                    throw std::runtime_error("'" + key + "' must be a number");
                out = v.get<double>() * scale;
            };
            if (key == "format") {
                if (v != kFormat)
                    throw std::runtime_error("'format' must be \"splinepost-machine\"");
            } else if (key == "version") {
                if (v != 1)
                    throw std::runtime_error("unsupported 'version' (this build reads 1)");
            } else if (key == "name") {
                if (!v.is_string())
                    throw std::runtime_error("'name' must be a string");
                p.name = v.get<std::string>();
            } else if (key == "acceleration_mm_s2") {
                vec3(p.acceleration, 1.0);
            } else if (key == "velocity_mm_min") {
                vec3(p.velocity, perMin);
            } else if (key == "max_feed_mm_min") {
                num(p.maxFeed, perMin);
            } else if (key == "rapid_feed_mm_min") {
                num(p.rapidFeed, perMin);
            } else if (key == "sampling_period_ms") {
                num(p.period, 1e-3);
            } else if (key == "chord_error_mm") {
                num(p.chordError, 1.0);
            } else if (key == "alpha") {
                num(p.alpha, 1.0);
            } else if (key == "break_length_mm") {
                num(p.breakLength, 1.0);
            } else if (key == "arc_spiral_tolerance_mm") {
                num(p.arcSpiralToleranceMm, 1.0);
            } else if (key == "arc_spiral_tolerance_inch") {
                num(p.arcSpiralToleranceInch, 1.0);
            } else if (key == "fanuc_mode" || key == "increment") {
                if (!v.is_string())
                    throw std::runtime_error("'" + key + "' must be a string");
                (key == "fanuc_mode" ? p.fanucMode : p.increment) = v.get<std::string>();
            } else if (key == "arc_segment_mm") {
                num(p.arcSegmentMm, 1.0);
            } else {
                throw std::runtime_error("unknown field '" + key + "'");
            }
        }
    } catch (const std::exception& e) {
        return fail(std::string::npos, e.what());
    }
    if (const std::string problems = p.validate(); !problems.empty())
        return util::makeError(ErrorCode::InvalidOptions, fileName + ": error: " + problems);
    return p;
}

util::Expected<MachineProfile> readMachineProfile(const std::string& path)
{
    auto text = util::readFile(path);
    if (!text)
        return text.takeError();
    return parseMachineProfile(*text, path);
}

std::string machineProfileToJson(const MachineProfile& p)
{
    const double perMin = util::kSecondsPerMinute;
    json j;
    j["format"] = kFormat;
    j["version"] = 1;
    j["name"] = p.name;
    j["acceleration_mm_s2"] = {p.acceleration.x(), p.acceleration.y(), p.acceleration.z()};
    j["velocity_mm_min"] = {p.velocity.x() * perMin, p.velocity.y() * perMin,
                            p.velocity.z() * perMin};
    j["max_feed_mm_min"] = p.maxFeed * perMin;
    j["rapid_feed_mm_min"] = p.rapidFeed * perMin;
    j["sampling_period_ms"] = p.period * 1e3;
    j["chord_error_mm"] = p.chordError;
    j["alpha"] = p.alpha;
    j["break_length_mm"] = p.breakLength;
    j["arc_spiral_tolerance_mm"] = p.arcSpiralToleranceMm;
    j["arc_spiral_tolerance_inch"] = p.arcSpiralToleranceInch;
    j["fanuc_mode"] = p.fanucMode;
    j["increment"] = p.increment;
    j["arc_segment_mm"] = p.arcSegmentMm;
    return j.dump(2);
}

} // namespace sp::planning
