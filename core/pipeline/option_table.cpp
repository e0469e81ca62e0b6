#include "core/pipeline/option_table.h"

#include "core/pipeline/render_output.h"

#include "core/util/error.h"
#include "core/util/tolerances.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sp::pipeline {

namespace {

constexpr double kNone = 0.0;

std::string onOff(bool& target, const std::string& value, const char* name)
{
    if (value != "on" && value != "off")
        return std::string("--") + name + " needs on or off";
    target = value == "on";
    return {};
}

std::string formatNumber(double v)
{
    char text[32];
    // Whole numbers in full (10000000, not 1e+07), others in the shortest form.
    std::snprintf(text, sizeof text, v == std::floor(v) && std::abs(v) < 1e15 ? "%.0f" : "%g", v);
    return text;
}

// The table's rows. A number's field is reached through a captureless lambda, so that the
// table is plain data built once; `scale` turns the option's unit into the field's.
using T = OptionType;
using P = PipelineOptions;

void app(std::vector<OptionSpec>& t, const char* name, char shortName, T type, const char* valueName,
         const char* help, const char* defaultText = "")
{
    t.push_back({name, shortName, type, valueName, kNone, kNone, "", help, defaultText, nullptr, 1.0, nullptr});
}

void number(std::vector<OptionSpec>& t, const char* name, const char* valueName, double min, double max,
            const char* unit, const char* help, double* (*field)(P&), double scale = 1.0,
            const char* defaultText = "")
{
    t.push_back({name, 0, T::Number, valueName, min, max, unit, help, defaultText, field, scale, nullptr});
}

// A number or triple the machine profile holds: its place, unit and key from the profile's
// field `key`.
void machineNumber(std::vector<OptionSpec>& t, const char* name, const char* valueName, double min, double max,
                   const char* unit, const char* help, const char* key)
{
    const machine::ProfileField* f = machine::findProfileField(key);
    const T type = f->type == machine::ProfileField::Type::Triple ? T::Triple : T::Number;
    t.push_back({name, 0, type, valueName, min, max, unit, help, "", nullptr, f->scale, nullptr, f});
}

void word(std::vector<OptionSpec>& t, const char* name, const char* valueName, const char* help,
          const char* defaultText, std::string (*parse)(P&, const std::string&))
{
    t.push_back({name, 0, T::Word, valueName, kNone, kNone, "", help, defaultText, nullptr, 1.0, parse});
}

void flag(std::vector<OptionSpec>& t, const char* name, const char* help, std::string (*parse)(P&, const std::string&))
{
    t.push_back({name, 0, T::Flag, "", kNone, kNone, "", help, "", nullptr, 1.0, parse});
}

/// What to run and where the results go: handled by the application.
void addFileOptions(std::vector<OptionSpec>& t)
{
    app(t, "help", 'h', T::Flag, "", "Show this help and exit.");
    app(t, "version", 'v', T::Flag, "", "Show the version and exit.");
    app(t, "cli", 0, T::Flag, "", "Run headless (batch).");
    app(t, "output", 'o', T::Word, "FILE",
        "Write the result to FILE (a temporary file, then renamed; never over the input).");
    app(t, "output-dir", 'O', T::Word, "DIR",
        "Batch: write each INPUT's output into DIR (INPUT may be several files, run on every core; "
        "--report then lists every file).");
    static const std::string formatHelp =
        "Output format: " + outputFormatList() +
        ". Without it, -o NAME.json writes json, NAME.csv setpoints, any other name is refused; "
        "a batch (-O) writes json.";
    app(t, "format", 0, T::Word, "FORMAT", formatHelp.c_str(), "json");
    app(t, "report", 0, T::Word, "FILE", "Write a JSON run report to FILE.");
    app(t, "machine", 0, T::Word, "FILE",
        "Machine profile JSON (format splinepost-machine, see docs/formats.md); the options below override it.");
    app(t, "tool-table", 0, T::Word, "FILE",
        "LinuxCNC tool table (T1 P1 D6 Z0 per tool, as rs274 -t takes it) with the diameters cutter radius "
        "compensation needs: with it, G41/G42 moves are read as LinuxCNC compensates them and written without "
        "G41/G42; without it, they are read as programmed and kept for the controller.");
    app(t, "tool-table-units", 0, T::Word, "mm|inch", "Units of the tool table's diameters (the machine's).", "mm");
    app(t, "precision", 0, T::Number, "N", "Decimals of G-code output, from 0 to 9.",
        "4 in mm programs, 5 in inch; up to 6 where the program wrote a point so");
    t.back().min = 0;
    t.back().max = 9;
    app(t, "verify", 0, T::Flag, "",
        "splinepost --cli --verify ORIGINAL EXPORTED [--tolerance MM]: measure the two-sided distance "
        "between the two programs' tool paths; exit 0 when within the tolerance, 1 when not.");
    app(t, "quiet", 'q', T::Flag, "", "No summary line, no progress.");
}

/// What the controllers' own rules need (exporting::DialectOptions).
void addControllerOptions(std::vector<OptionSpec>& t)
{
    word(t, "fanuc-mode", "none|hpcc|aicc",
         "Fanuc output: the smoothing mode G06.2 runs in, turned on before the first curve and off after the "
         "last: hpcc (high-precision contour control, G05 P10000 ... G05 P0; 16i/18i, Mitsubishi), aicc "
         "(AI contour control, G05.1 Q1 ... G05.1 Q0; 30i) or none.",
         "hpcc", [](P& o, const std::string& v) -> std::string {
             if (v != "none" && v != "hpcc" && v != "aicc")
                 return "unknown --fanuc-mode '" + v + "' (none, hpcc or aicc)";
             o.machine.fanucMode = v;
             return {};
         });
    t.back().profile = machine::findProfileField("fanuc_mode");
    word(t, "increment", "IS-B|IS-C",
         "Fanuc output: the control's least input increment: IS-B writes positions, I J K and knots with 3 "
         "decimals in mm and 4 in inch, IS-C one more. --precision may only lower it.",
         "IS-B", [](P& o, const std::string& v) -> std::string {
             if (v != "IS-B" && v != "IS-C")
                 return "unknown --increment '" + v + "' (IS-B or IS-C)";
             o.machine.increment = v;
             return {};
         });
    t.back().profile = machine::findProfileField("increment");
    machineNumber(t, "arc-segment-mm", "MM", 0.001, 100.0, "mm",
                  "Marlin output: the chord length the firmware cuts arcs into (MM_PER_ARC_SEGMENT); an arc is "
                  "written only where those chords stay within half the tolerance.",
                  "arc_segment_mm");
}

/// The machine, the fit and the plan.
void addFitPlanOptions(std::vector<OptionSpec>& t)
{
    number(t, "tolerance", "MM", 0.0001, 10.0, "mm", "Two-sided fitting tolerance.",
           [](P& o) { return &o.tolerance; });
    machineNumber(t, "acc", "AX,AY,AZ", 1.0, 1e6, "mm/s^2", "Axis acceleration bounds.", "acceleration_mm_s2");
    machineNumber(t, "feed", "F", 1.0, util::kMaxFeed, "mm/min", "Maximum feed.", "max_feed_mm_min");
    machineNumber(t, "alpha", "A", 0.1, 100.0, "", "Curvature breaking coefficient (eq. 2).", "alpha");
    machineNumber(t, "break-length", "MM", 0.01, 1e4, "mm", "G01 segments longer than this stay lines.",
                  "break_length_mm");
    word(t, "method", "METHOD",
         "Fitting method: approximate (least-squares span chain) or paper (Algorithm 1 feature points "
         "and B-spline interpolation).",
         "approximate", [](P& o, const std::string& v) -> std::string {
             if (v != "approximate" && v != "paper")
                 return "unknown --method '" + v + "' (approximate or paper)";
             o.fitMethod = v == "paper" ? fitting::FitMethod::Paper : fitting::FitMethod::Approximate;
             return {};
         });
    word(t, "corner-blend", "on|off",
         "Blend corners within the corner tolerance so the tool need not stop there (on), or stop at "
         "every corner as the paper does (off).",
         "on", [](P& o, const std::string& v) { return onOff(o.cornerBlend, v, "corner-blend"); });
    word(t, "arcs", "on|off",
         "Fit runs at constant Z by circular arcs and lines too, and keep them where they make fewer "
         "elements than splines (on), or splines only (off).",
         "on", [](P& o, const std::string& v) { return onOff(o.arcs, v, "arcs"); });
    number(t, "arc-stop-budget", "FRACTION", 0.0, 1e9, "",
           "Arcs stop the tool where they meet at an angle (the plan blends no arc corner yet): a "
           "stretch is written as arcs only where those extra stops cost at most this fraction of its "
           "machining time. Above the default, raster passes at constant Y or X are fitted by arcs in "
           "G18 or G19 too; a large value (1e9) writes arcs wherever they take fewer blocks: on raster "
           "finishing programs about half as many, with a longer planned cycle time.",
           [](P& o) { return &o.arcStopBudget; }, 1.0, "0.05; printers: no limit");
    number(t, "corner-tolerance", "MM", 0.0, 10.0, "mm",
           "Largest deviation of a corner blend in mm, at most the tolerance.",
           [](P& o) { return &o.cornerTolerance; }, 1.0, "the tolerance");
    machineNumber(t, "period", "MS", 0.01, 1000.0, "ms", "Interpolation sampling period.", "sampling_period_ms");
    machineNumber(t, "chord-error", "MM", 0.0, 10.0, "mm", "Interpolation chord tolerance; 0 turns that bound off.",
                  "chord_error_mm");
    flag(t, "keep-compensation",
         "Leave cutter radius compensation (G41/G42) to the controller: compensated moves are read as "
         "programmed and written as read, never fitted.",
         [](P& o, const std::string&) -> std::string {
             o.keepCompensation = true;
             return {};
         });
    flag(t, "ignore-program-feed",
         "Plan every cutting move at the machine's maximum feed (for programs whose F words are placeholders).",
         [](P& o, const std::string&) -> std::string {
             o.ignoreProgramFeed = true;
             return {};
         });
    word(t, "optimize", "blocks|time",
         "G-code output: blocks writes each fitted run as the fit or as a polyline at the same tolerance "
         "(Douglas-Peucker's or LinuxCNC's own merge), whichever has fewer blocks; time writes the fit "
         "everywhere (its blended curves plan fastest). In the linuxcnc format both write the polyline "
         "where LinuxCNC's least time per G5.1 (24 servo periods) would hold the fit back.",
         "blocks", [](P& o, const std::string& v) -> std::string {
             if (v != "blocks" && v != "time")
                 return "unknown --optimize '" + v + "' (blocks or time)";
             o.optimize = v == "time" ? Optimize::Time : Optimize::Blocks;
             return {};
         });
    flag(t, "compare-original",
         "Also plan the program as written, every G1 as it is, with the same planner and machine: stopping at "
         "every corner (G61) and blended within the corner tolerance (G64 P). The report's original_program "
         "gives both cycle times against the export's. Costs about two more plans.",
         [](P& o, const std::string&) -> std::string {
             o.planOriginal = true;
             return {};
         });
    flag(t, "check-setpoints",
         "Run the setpoint stream and measure it against the bounds (the report's plan.setpoint_check). The "
         "cycle time comes from the plan either way; without this and without --format setpoints no setpoint "
         "is computed.",
         [](P& o, const std::string&) -> std::string {
             o.checkSetpoints = true;
             return {};
         });

}

/// Mesh inputs (STL, OBJ, PLY, OFF, ...): the raster finishing toolpath.
void addMeshOptions(std::vector<OptionSpec>& t)
{
    word(t, "tool", "SHAPE:R", "Mesh input: cutter ball:R or flat:R, R the radius in mm.", "ball:3",
         [](P& o, const std::string& v) -> std::string {
             const std::string why = mesh::Cutter::parse(v, o.raster.cutter);
             return why.empty() ? why : "--tool: " + why;
         });
    number(t, "stepover", "MM", 0.001, 1e4, "mm", "Mesh input: distance between passes.",
           [](P& o) { return &o.raster.stepOver; });
    word(t, "direction", "x|y|DEG", "Mesh input: passes along x, y or at an angle in degrees from X.", "x",
         [](P& o, const std::string& v) -> std::string {
             if (v == "x" || v == "X") {
                 o.raster.angleDeg = 0.0;
             } else if (v == "y" || v == "Y") {
                 o.raster.angleDeg = 90.0;
             } else {
                 char* end = nullptr;
                 const double deg = std::strtod(v.c_str(), &end);
                 if (v.empty() || *end != '\0' || !std::isfinite(deg) || std::abs(deg) > 360.0)
                     return "--direction needs x, y or an angle in degrees from -360 to 360";
                 o.raster.angleDeg = deg;
             }
             return {};
         });
    word(t, "pattern", "PATTERN", "Mesh input: zigzag (linked passes) or oneway (retract between passes).",
         "zigzag", [](P& o, const std::string& v) -> std::string {
             if (v != "zigzag" && v != "oneway")
                 return "unknown --pattern '" + v + "' (zigzag or oneway)";
             o.raster.pattern = v == "oneway" ? mesh::RasterPattern::OneWay : mesh::RasterPattern::ZigZag;
             return {};
         });
    number(t, "mesh-scale", "S", 1e-6, 1e6, "", "Mesh input: model units to mm.",
           [](P& o) { return &o.meshImport.scale; });
    flag(t, "y-up", "Mesh input: the model is Y-up; turn it Z-up.", [](P& o, const std::string&) -> std::string {
        o.meshImport.yUp = true;
        return {};
    });
    number(t, "margin", "MM", 0.0, 1e4, "mm", "Mesh input: passes extend this far beyond the part, in mm.",
           [](P& o) { return &o.raster.margin; }, 1.0, "the tool radius");
    number(t, "safe-height", "MM", 0.0, 1e4, "mm", "Mesh input: retract height above the part's top, in mm.",
           [](P& o) { return &o.raster.safeHeight; }, 1.0, "5");
    number(t, "toolpath-tolerance", "MM", 0.0001, 10.0, "mm",
           "Mesh input: chord tolerance of the G01 toolpath.", [](P& o) { return &o.raster.chordTolerance; });
    number(t, "sample-step", "MM", 0.001, 1e3, "mm", "Mesh input: initial drop-cutter step along a pass.",
           [](P& o) { return &o.raster.sampleStep; });
    number(t, "cut-feed", "F", 1.0, util::kMaxFeed, "mm/min", "Mesh input: programmed cutting feed in mm/min.",
           [](P& o) { return &o.raster.feed; }, 1.0, "the machine's maximum feed");
    number(t, "plunge-feed", "F", 1.0, util::kMaxFeed, "mm/min", "Mesh input: plunge feed in mm/min.",
           [](P& o) { return &o.raster.plungeFeed; }, 1.0, "a third of the cutting feed");
    number(t, "spindle", "RPM", 0.0, 1e6, "rpm", "Mesh input: spindle speed; 0 writes none.",
           [](P& o) { return &o.raster.spindle; });
}

std::vector<OptionSpec> makeTable()
{
    std::vector<OptionSpec> t;
    addFileOptions(t);
    addFitPlanOptions(t);
    addControllerOptions(t);
    addMeshOptions(t);
    return t;
}

// Where a number or triple option's value goes: its field, or the machine profile's.
double* numberTarget(const OptionSpec& spec, PipelineOptions& o)
{
    if (spec.field)
        return spec.field(o);
    if (spec.profile && spec.profile->number)
        return spec.profile->number(o.machine);
    return nullptr;
}

} // namespace

const std::vector<OptionSpec>& optionTable()
{
    static const std::vector<OptionSpec> table = makeTable();
    return table;
}

const OptionSpec* findOption(std::string_view name)
{
    for (const OptionSpec& s : optionTable())
        if (name == s.name)
            return &s;
    return nullptr;
}

std::string parseOptionNumber(const OptionSpec& spec, const std::string& text, double& out)
{
    const std::string unit = *spec.unit ? std::string(" of ") + spec.unit : std::string();
    const std::string want = std::string("--") + spec.name + " needs a number" + unit + " from " +
                             formatNumber(spec.min) + " to " + formatNumber(spec.max);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v) || v < spec.min || v > spec.max)
        return want + " (not '" + text + "')";
    out = v;
    return {};
}

std::string applyOption(const OptionSpec& spec, const std::string& value, PipelineOptions& options)
{
    if (spec.parse)
        return spec.parse(options, value);
    double* target = numberTarget(spec, options);
    if (target == nullptr)
        return {};
    if (spec.type == OptionType::Number) {
        double v = 0.0;
        std::string why = parseOptionNumber(spec, value, v);
        if (why.empty())
            *target = v * spec.scale;
        return why;
    }
    // A triple: three numbers, each in the range; the options change only when all three are.
    double v[3];
    std::size_t begin = 0;
    for (int i = 0; i < 3; ++i) {
        const std::size_t comma = value.find(',', begin);
        const bool last = i == 2;
        if (last != (comma == std::string::npos))
            return std::string("--") + spec.name + " needs three numbers " + spec.valueName + " in " + spec.unit;
        const std::string part = value.substr(begin, last ? std::string::npos : comma - begin);
        if (std::string why = parseOptionNumber(spec, part, v[i]); !why.empty())
            return why;
        begin = comma + 1;
    }
    for (int i = 0; i < 3; ++i)
        target[i] = v[i] * spec.scale;
    return {};
}

std::string optionDefault(const OptionSpec& spec)
{
    PipelineOptions defaults;
    const double* v = numberTarget(spec, defaults);
    if (*spec.defaultText || v == nullptr)
        return spec.defaultText;
    if (spec.type == OptionType::Triple)
        return formatNumber(v[0] / spec.scale) + "," + formatNumber(v[1] / spec.scale) + "," +
               formatNumber(v[2] / spec.scale);
    return formatNumber(*v / spec.scale);
}

std::string optionHelp(const OptionSpec& spec)
{
    std::string text = spec.help;
    const std::string d = optionDefault(spec);
    if (!d.empty()) {
        text += " Default: " + d;
        if (*spec.unit && !*spec.defaultText) // a number: in the option's unit
            text += std::string(" ") + spec.unit;
        text += ".";
    }
    return text;
}

std::string machineProfileProblems(const machine::MachineProfile& profile)
{
    PipelineOptions o;
    o.machine = profile;
    std::string out;
    for (const OptionSpec& s : optionTable()) {
        const double* v = s.profile ? numberTarget(s, o) : nullptr;
        if (v == nullptr)
            continue;
        for (int i = 0; i < (s.type == OptionType::Triple ? 3 : 1); ++i) {
            const double x = v[i] / s.scale;
            if (!(x >= s.min && x <= s.max))
                util::appendProblems(out, std::string(s.profile->key) + " " + formatNumber(x) + " is outside " +
                                              formatNumber(s.min) + " to " + formatNumber(s.max) +
                                              (*s.unit ? std::string(" ") + s.unit : std::string()));
        }
    }
    return out;
}

util::Expected<machine::MachineProfile> readCheckedMachineProfile(const std::string& path)
{
    auto profile = machine::readMachineProfile(path);
    if (!profile)
        return profile;
    if (const std::string problems = machineProfileProblems(*profile); !problems.empty())
        return util::makeError(util::ErrorCode::InvalidOptions, path + ": " + problems);
    return profile;
}

std::string manPageOptions()
{
    // troff: a leading '.' or '\'' would start a request, '-' is written '\-', '\' '\e'.
    auto escape = [](const std::string& s) {
        std::string out;
        for (char c : s) {
            if (c == '-')
                out += "\\-";
            else if (c == '\\')
                out += "\\e";
            else
                out += c;
        }
        return out;
    };
    std::string out;
    for (const OptionSpec& s : optionTable()) {
        std::string head;
        if (s.shortName)
            head += std::string("\\-") + s.shortName + ", ";
        head += "\\-\\-" + escape(s.name);
        out += ".TP\n";
        if (*s.valueName)
            out += ".BI \"" + head + " \" " + escape(s.valueName) + "\n";
        else
            out += ".B " + head + "\n";
        std::string help = escape(optionHelp(s));
        if (!help.empty() && (help[0] == '.' || help[0] == '\''))
            help = "\\&" + help;
        out += help + "\n";
    }
    return out;
}

} // namespace sp::pipeline
