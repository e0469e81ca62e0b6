#include "core/machine/machine_profile.h"

#include "core/util/file_io.h"
#include "core/util/tolerances.h"

#include "core/util/json_text.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace sp::machine {

using nlohmann::json;
using util::Diagnostic;
using util::ErrorCode;

namespace {
constexpr const char* kFormat = "splinepost-machine";

bool positive(double v) { return v > 0.0 && std::isfinite(v); }

constexpr double kPerMinute = 1.0 / util::kSecondsPerMinute; // mm/min → mm/s
using P = MachineProfile;
using T = ProfileField::Type;

std::vector<ProfileField> makeFields()
{
    return {
        {"name", T::Text, 1.0, 1.0, nullptr, [](P& m) { return &m.name; }},
        {"acceleration_mm_s2", T::Triple, 1.0, 1.0, [](P& m) { return m.acceleration.data(); }, nullptr},
        {"velocity_mm_min", T::Triple, kPerMinute, util::kSecondsPerMinute, [](P& m) { return m.velocity.data(); }, nullptr},
        {"max_feed_mm_min", T::Number, kPerMinute, util::kSecondsPerMinute, [](P& m) { return &m.maxFeed; }, nullptr},
        {"rapid_feed_mm_min", T::Number, kPerMinute, util::kSecondsPerMinute, [](P& m) { return &m.rapidFeed; }, nullptr},
        {"sampling_period_ms", T::Number, 1e-3, 1e3, [](P& m) { return &m.period; }, nullptr},
        {"chord_error_mm", T::Number, 1.0, 1.0, [](P& m) { return &m.chordError; }, nullptr},
        {"alpha", T::Number, 1.0, 1.0, [](P& m) { return &m.alpha; }, nullptr},
        {"break_length_mm", T::Number, 1.0, 1.0, [](P& m) { return &m.breakLength; }, nullptr},
        {"arc_spiral_tolerance_mm", T::Number, 1.0, 1.0, [](P& m) { return &m.arcSpiralToleranceMm; }, nullptr},
        {"arc_spiral_tolerance_inch", T::Number, 1.0, 1.0, [](P& m) { return &m.arcSpiralToleranceInch; }, nullptr},
        {"fanuc_mode", T::Text, 1.0, 1.0, nullptr, [](P& m) { return &m.fanucMode; }},
        {"increment", T::Text, 1.0, 1.0, nullptr, [](P& m) { return &m.increment; }},
        {"arc_segment_mm", T::Number, 1.0, 1.0, [](P& m) { return &m.arcSegmentMm; }, nullptr},
    };
}

// Reads the value `v` of field `f` into the profile; throws with the key where it has the
// wrong type.
void readField(const ProfileField& f, const json& v, MachineProfile& p)
{
    const std::string key = f.key;
    switch (f.type) {
    case T::Text:
        if (!v.is_string())
            throw std::runtime_error("'" + key + "' must be a string");
        *f.text(p) = v.get<std::string>();
        return;
    case T::Number:
        if (!v.is_number())
            throw std::runtime_error("'" + key + "' must be a number");
        *f.number(p) = v.get<double>() * f.scale;
        return;
    case T::Triple: {
        if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
            throw std::runtime_error("'" + key + "' must be an array of three numbers");
        double* out = f.number(p);
        for (std::size_t i = 0; i < 3; ++i)
            out[i] = v.at(i).get<double>() * f.scale;
        return;
    }
    }
}

} // namespace

const std::vector<ProfileField>& profileFields()
{
    static const std::vector<ProfileField> fields = makeFields();
    return fields;
}

const ProfileField* findProfileField(std::string_view key)
{
    for (const ProfileField& f : profileFields())
        if (key == f.key)
            return &f;
    return nullptr;
}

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
    try {
        for (auto it = j.begin(); it != j.end(); ++it) {
            const std::string& key = it.key();
            const json& v = it.value();
            if (key == "format") {
                if (v != kFormat)
                    throw std::runtime_error("'format' must be \"splinepost-machine\"");
            } else if (key == "version") {
                if (v != 1)
                    throw std::runtime_error("unsupported 'version' (this build reads 1)");
            } else if (const ProfileField* f = findProfileField(key)) {
                readField(*f, v, p);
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

std::string machineProfileToJson(const MachineProfile& profile)
{
    MachineProfile p = profile; // the fields' accessors take a record they may write
    json j;
    j["format"] = kFormat;
    j["version"] = 1;
    for (const ProfileField& f : profileFields()) {
        if (f.type == T::Text) {
            j[f.key] = *f.text(p);
        } else if (f.type == T::Number) {
            j[f.key] = *f.number(p) * f.toFile;
        } else {
            const double* v = f.number(p);
            j[f.key] = {v[0] * f.toFile, v[1] * f.toFile, v[2] * f.toFile};
        }
    }
    return j.dump(2);
}

} // namespace sp::machine
