#pragma once
/// @file Every user-facing option, declared once: its name, value, unit, range, default and
/// help. The command line is built from this table (its parser, `--help`), the man page's
/// option list is written from it (packaging/make_manpage.cpp), and the window's spin boxes
/// take their ranges from it, so the three cannot drift apart.

#include "core/machine/machine_profile.h"
#include "core/pipeline/pipeline.h"

#include <string>
#include <string_view>
#include <vector>

namespace sp::pipeline {

enum class OptionType : std::uint8_t {
    Flag,   ///< no value
    Number, ///< one number in the option's unit, within [min, max]
    Triple, ///< three numbers X,Y,Z, each within [min, max]
    Word,   ///< one of the words in `choices`, or what `parse` accepts
};

struct OptionSpec {
    const char* name;      ///< long name: --name
    char shortName;        ///< one-letter alias (-o), or 0
    OptionType type;
    const char* valueName; ///< placeholder in the help ("MM"); empty for flags
    double min, max;       ///< the accepted range of a number, in the option's unit
    const char* unit;      ///< the unit a number is written in ("mm", "mm/min"), or ""
    const char* help;      ///< what it does, without the default
    /// The default, as written in the help; empty: computed from PipelineOptions{} (numbers),
    /// or none shown.
    const char* defaultText;
    /// Where a number goes: the field of the options, and the factor from the option's unit
    /// to the field's (mm/min → mm/s is 1/60). Null for options the application handles.
    double* (*field)(PipelineOptions&);
    double scale;
    /// Other types: sets the options from the value, returns the problem ("" when valid).
    std::string (*parse)(PipelineOptions&, const std::string& value);
    /// The field of the machine profile this option sets (machine::profileFields(): its JSON
    /// key, its place in the record, and the unit, which the option takes too), or null. A
    /// number's `field` is then null and `scale` is the field's.
    const machine::ProfileField* profile = nullptr;
};

/// Every option, in the order of `--help` and the man page.
const std::vector<OptionSpec>& optionTable();

/// The option named `name` (long name), or null.
const OptionSpec* findOption(std::string_view name);

/// Applies `value` of option `spec` to `options`: a number is checked against the range
/// (for a triple, each of its three), a word by the option's parser. Returns the problem,
/// naming the option, or "" when applied. Options the application handles are not applied.
std::string applyOption(const OptionSpec& spec, const std::string& value, PipelineOptions& options);

/// Reads a number in the option's unit within its range: the problem, or "" and `out`.
std::string parseOptionNumber(const OptionSpec& spec, const std::string& text, double& out);

/// The default of an option as the help shows it ("0.01", "3000,3000,1000"), or "".
std::string optionDefault(const OptionSpec& spec);

/// The help text of an option: its help and, where it has one, "Default: …".
std::string optionHelp(const OptionSpec& spec);

/// The machine profile's values outside the ranges of their options, "; "-separated (each
/// named by its JSON key, with the range), or "".
std::string machineProfileProblems(const machine::MachineProfile& profile);

/// Reads a machine profile (machine::readMachineProfile) and checks its values against the
/// options' ranges: InvalidOptions naming each value outside.
util::Expected<machine::MachineProfile> readCheckedMachineProfile(const std::string& path);

/// The option list of the man page (troff, one .TP paragraph per option).
std::string manPageOptions();

} // namespace sp::pipeline
