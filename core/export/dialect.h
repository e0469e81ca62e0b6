#pragma once
/// @file What each controller takes, in one place: its curve blocks, arcs, path control, the
/// decimals of its words, its header and mode words, what a block costs. The writer, the
/// choice of representation, the option table, `--help`, the man page and the window's format
/// list ask this table; each controller's entry and its own writing live in one file under
/// core/export/ (fanuc.cpp, linuxcnc.cpp, g01.cpp, grbl.cpp, printer.cpp, siemens.cpp).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sp::exporting {

enum class GcodeDialect : std::uint8_t {
    Fanuc,          ///< G06.2 P3 quadratic NURBS (Fanuc 16i/18i/30i, Mitsubishi)
    LinuxCnc,       ///< G5.1 quadratic Bézier spans (XY only; spans with Z keep their G1 blocks)
    G01,            ///< the G01 program itself, normalised (absolute X Y Z on every motion)
    Grbl,           ///< grbl / grblHAL: G1 and G2/G3, no spline block
    Marlin,         ///< Marlin 2: G1/G2/G3 with E, arcs cut into chords of --arc-segment-mm
    RepRapFirmware, ///< RepRapFirmware 3 (Duet): G1/G2/G3 with E
    Klipper,        ///< Klipper: G1/G2/G3 with E, arcs in G90 only, cut into 1 mm chords
    Siemens,        ///< Sinumerik 840D: POLY blocks for quadratic spans, G2/G3, G1
};

/// The block a controller takes for a quadratic spline, if any.
enum class CurveBlock : std::uint8_t {
    None,  ///< none: a spline is written as the program's G1 blocks (or a polyline)
    Nurbs, ///< G06.2 P3: one curve of control-point blocks and three knot-only blocks, any direction
    G51,   ///< G5.1: one block per quadratic span, in the XY plane only
    Poly,  ///< Sinumerik POLY: one block per quadratic span, any direction
};

/// Fanuc's smoothing mode, which G06.2 needs to run (issue 30; the control's manual).
enum class FanucMode : std::uint8_t {
    None, ///< no mode words (a control set up otherwise, or another program adds them)
    Hpcc, ///< high-precision contour control: G05 P10000 before the first G06.2, G05 P0 after the last
    Aicc, ///< AI contour control (30i): G05.1 Q1 … G05.1 Q0
};

/// The least input increment of a Fanuc control.
enum class Increment : std::uint8_t {
    IsB, ///< 0.001 mm / 0.0001 inch: 3 decimals in mm, 4 in inch
    IsC, ///< 0.0001 mm / 0.00001 inch: 4 decimals in mm, 5 in inch
};

/// The options of a dialect's own rules, from the machine profile and the command line.
struct DialectOptions {
    FanucMode fanucMode = FanucMode::Hpcc;
    Increment increment = Increment::IsB;
    /// Marlin: the chord length it cuts an arc into [mm] (its MM_PER_ARC_SEGMENT); an arc is
    /// written only where those chords stay within the tolerance.
    double arcSegmentMm = 1.0;
};

struct Dialect {
    GcodeDialect id;
    const char* name;      ///< the --format word
    const char* label;     ///< the window's format list
    const char* help;      ///< what --help says after the name ("G06.2 NURBS")
    const char* suffix;    ///< a batch output's file suffix
    const char* curveName; ///< the summary's name of a curve block ("G06.2 blocks"), or ""
    CurveBlock curve = CurveBlock::None;
    /// Writes the fit at all; false: the program itself, normalised (g01).
    bool writesFit = true;
    /// Writes the fit's arcs as G2/G3, in the planes of `arcPlanes` (bits: 1 G17, 2 G18, 4 G19;
    /// the fit makes arcs only there, fitting::FitOptions::arcPlanes).
    bool arcs = true;
    std::uint8_t arcPlanes = 7;
    /// A curve is written where it costs no more blocks than the G1 it replaces (LinuxCNC:
    /// the smoother path at the same count); false: only where it costs fewer (Fanuc).
    bool curveOnTie = false;
    /// A whole fitted run may be one curve, its elements joined by double knots (G06.2 P3).
    bool wholeRunCurves = false;
    /// Sets its own path control before the first motion, dropping the program's: `blendWord`
    /// where corners are blended (%s: the corner tolerance; LinuxCNC G64 P%s Q0, Sinumerik
    /// G642), `exactStopWord` where the plan stops at every corner (G61, G60).
    bool setsPathControl = false;
    const char* blendWord = "";
    const char* exactStopWord = "";
    /// Knows G90.1/G91.1 (arc centres absolute or incremental): the fit's arcs are written with
    /// incremental I J under G91.1 where the program is in G90.1.
    bool arcCentreModes = false;
    /// Writes every position, I J K, R and knot at the least input increment's decimals
    /// (DialectOptions::increment), the program's own words too: a Fanuc control takes no more.
    /// Otherwise positions keep up to 6 of the program's own decimals (ownDecimals()).
    bool atIncrement = false;
    /// Comments it writes of its own: ";" (printers: Marlin reads "(" only when built so), or "(".
    bool semicolonComments = false;
    /// Arcs only where the firmware, cutting them into chords of this length [mm], stays within
    /// the tolerance; 0: any arc (the control interpolates it). DialectOptions::arcSegmentMm
    /// where the dialect takes it from the options (arcSegmentFromOptions).
    double arcChordMm = 0.0;
    bool arcSegmentFromOptions = false;
    /// Writes E: a printer's extruding moves are fitted too, each element with the E of the
    /// moves it replaces (fitting::FitOptions::extrusion).
    bool carriesE = false;
    /// Arcs only in G90 (Klipper refuses G2/G3 in G91).
    bool arcsAbsoluteOnly = false;
    /// LinuxCNC's least time of a block, in servo periods (0: none known): its planner runs a
    /// G5.1 as about a dozen internal moves of two periods each.
    double curvePeriods = 0.0, movePeriods = 0.0;
    /// Merges G1 runs itself under G64 P Q (LinuxCNC's naive-CAM merge, linuxcnc.h).
    bool mergesLines = false;
};

/// An entry with its names, the rest as a Dialect{} has it: what each controller's file starts from.
Dialect namedDialect(GcodeDialect id, const char* name, const char* label, const char* help, const char* suffix,
                     const char* curveName = "");

/// Every G-code dialect, in the order of --help and the window's list.
const std::vector<Dialect>& dialects();
const Dialect& dialect(GcodeDialect id);
/// The dialect named `name` (the --format word), or null.
const Dialect* findDialect(std::string_view name);
/// "fanuc (G06.2 NURBS), linuxcnc (G5.1), …": for --help and the man page.
std::string dialectList();

/// The decimals a dialect writes positions with in mm or inch programs, `precision` asked for
/// (−1: none): Fanuc at its least input increment (a precision asked for may only lower it),
/// the others at the precision, or 4 in mm and 5 in inch (Dialect::atIncrement).
int dialectDecimals(const Dialect& d, const DialectOptions& o, int precision, bool inch);

/// Each controller's entry, defined in its own file.
const Dialect& fanucDialect();
const Dialect& linuxCncDialect();
const Dialect& g01Dialect();
const Dialect& grblDialect();
const Dialect& marlinDialect();
const Dialect& repRapFirmwareDialect();
const Dialect& klipperDialect();
const Dialect& siemensDialect();

} // namespace sp::exporting
