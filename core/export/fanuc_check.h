#pragma once
/// @file The alarms a Fanuc control raises on a program's NURBS blocks (G06.2), checked on the
/// text alone, apart from the writer that wrote it: the rules of the Fanuc 15i/16i/30i
/// programming manuals, by their alarm numbers.

#include "core/export/dialect.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace sp::exporting {

struct FanucFinding {
    std::size_t line = 0; ///< 1-based
    std::string alarm;    ///< "PS1002", …, or "mode" / "decimals" for the export's own rules
    std::string what;
};

struct FanucCheckOptions {
    /// The smoothing mode every G06.2 must run in (FanucMode::None: not checked).
    FanucMode mode = FanucMode::None;
    /// The most decimals of a position, I J K, R or knot word in mm and in inch programs; −1:
    /// not checked.
    int mmDecimals = -1, inchDecimals = -1;
};

struct FanucCheck {
    std::vector<FanucFinding> findings;
    std::size_t curves = 0;           ///< G06.2 curves read
    std::size_t startsChecked = 0;    ///< of them, whose start could be checked against the position (PS1009)
};

/// Checks every G06.2 curve of `text`:
/// - PS1002: a control-point block without a knot;
/// - PS1004/PS1005: a curve not closed by exactly P knot-only blocks (fewer before another
///   block; a control point after them);
/// - PS1006: G06.2 under G41/G42, G93, G95 or G12.1;
/// - PS1007: the first P or the last P knots not all equal; knots that decrease;
/// - PS1008: a knot value repeated more than P times;
/// - PS1009: the first control point not at the current position (where the position is known:
///   plain numbers since the last G28/G30/G53, cycle or subprogram call);
/// - "mode": a G06.2 outside G05 P10000 … G05 P0 (or G05.1 Q1 … Q0) where a mode is asked;
/// - "decimals": a word with more decimals than the increment allows.
FanucCheck checkFanucProgram(std::string_view text, const FanucCheckOptions& options);

} // namespace sp::exporting
