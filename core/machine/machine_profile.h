#pragma once
/// @file The machine: axis bounds, feeds, sampling period, the fit's curvature rule, the
/// reader's arc tolerances and the controller's rules for its G-code. One record below the
/// reader, the fit, the plan and the export, read and written as JSON (docs/formats.md) from
/// one table of its fields, which the option table names by their keys.

#include "core/geometry/vec3.h"
#include "core/util/defaults.h"
#include "core/util/expected.h"
#include "core/util/tolerances.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sp::machine {

using geometry::Vec3;

struct MachineProfile {
    std::string name = "default 3-axis mill";
    Vec3 acceleration{util::kDefaultAccelerationXY, util::kDefaultAccelerationXY, util::kDefaultAccelerationZ}; ///< axis bounds Ax, Ay, Az [mm/s²]
    Vec3 velocity{250.0, 250.0, 100.0};        ///< axis velocity bounds [mm/s]
    double maxFeed = util::kDefaultMaxFeed; ///< cutting feed limit F [mm/s]
    double rapidFeed = util::kDefaultRapidFeed; ///< G0 feed [mm/s]
    double period = util::kDefaultPeriod; ///< interpolation sampling period T [s]
    double chordError = 0.001; ///< interpolator chord tolerance δ [mm]; 0 turns the bound off
    double alpha = util::kDefaultAlpha; ///< eq. (2) coefficient [1]
    double breakLength = util::kDefaultBreakLength; ///< segments longer than this stay lines [mm]
    /// How far the end radius of a centre-format G2/G3 may differ from its start radius (the
    /// arc is then read as a spiral), as LinuxCNC's [RS274NGC]CENTER_ARC_RADIUS_TOLERANCE_MM and
    /// _INCH, each in its program unit [mm] and [in].
    double arcSpiralToleranceMm = util::kArcSpiralToleranceMm;
    double arcSpiralToleranceInch = util::kArcSpiralToleranceInch;
    /// The controller's own rules for its G-code (exporting::DialectOptions): Fanuc's smoothing
    /// mode ("none", "hpcc", "aicc") and least input increment ("IS-B", "IS-C"), and the chord
    /// length Marlin cuts arcs into [mm].
    std::string fanucMode = "hpcc";
    std::string increment = "IS-B";
    double arcSegmentMm = 1.0;

    /// Empty when valid, else "; "-separated messages naming each field.
    std::string validate() const;
};

/// One field of the profile as the JSON file has it: its key, and where its value lives in the
/// record, `scale` times the file's number (a key in mm/min to mm/s: 1/60), written back as
/// `toFile` times the record's (60: the two are each other's inverse, both kept exact).
struct ProfileField {
    enum class Type : std::uint8_t { Text, Number, Triple };
    const char* key;
    Type type;
    double scale, toFile;
    double* (*number)(MachineProfile&);    ///< Number and Triple (its first of three)
    std::string* (*text)(MachineProfile&); ///< Text
};

/// Every field, in the order the JSON is written.
const std::vector<ProfileField>& profileFields();

/// The field of JSON key `key`, or null.
const ProfileField* findProfileField(std::string_view key);

/// Reads a profile from JSON text (format "splinepost-machine", version 1). Fields that are
/// absent keep their defaults; unknown fields are an error (a misspelt key must not be
/// silently ignored). Errors: BadInput with the file, line and column of a JSON syntax error,
/// or the field at fault; InvalidOptions when the values fail validate().
util::Expected<MachineProfile> parseMachineProfile(const std::string& text, const std::string& fileName);
util::Expected<MachineProfile> readMachineProfile(const std::string& path);

/// The profile as JSON text (the same format parseMachineProfile() reads).
std::string machineProfileToJson(const MachineProfile& profile);

} // namespace sp::machine
