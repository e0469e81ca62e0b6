#pragma once
/// @file Sinumerik's polynomial block, as the siemens export writes it and a Siemens control
/// reads it: `POLY PO[X]=(x2, a2[, a3]) PO[Y]=(…) Z… F… PL=…`. Each axis moves along
/// a0 + a1·p + a2·p² + a3·p³ for p from 0 to PL, a0 its start, the end x2 given (a1 follows
/// from it); an axis written plainly moves linearly, one not written stays.

#include "core/gcode/line_parser.h"

#include <cstdint>
#include <string>
#include <string_view>

namespace sp::gcode {

struct PolyWords {
    bool axis[3] = {false, false, false}; ///< X Y Z written (PO[…] or plain)
    double end[3] = {0.0, 0.0, 0.0};      ///< as written, in the program's units
    double a2[3] = {0.0, 0.0, 0.0};
    double a3[3] = {0.0, 0.0, 0.0};
    bool hasFeed = false;
    double feed = 0.0; ///< F as written
    std::uint32_t feedColumn = 0;
    double pl = 1.0; ///< the parameter's interval length PL
};

/// Whether the normalised line (from `start`, after block delete) is a POLY block: it begins
/// with POLY, after an optional N number.
bool isPolyBlock(const NormalizedLine& line, std::size_t start);

/// Reads a POLY block's words from the line as written (its parentheses are the coefficients,
/// not a comment; `;` starts the comment): false with the problem and its column where they
/// are not plain numbers in that form. `comment`: the line has a `;` comment.
bool parsePolyBlock(std::string_view line, PolyWords& out, std::string& problem, std::uint32_t& column,
                    bool& comment);

} // namespace sp::gcode
