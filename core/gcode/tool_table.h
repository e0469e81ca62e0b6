#pragma once
/// @file A LinuxCNC tool table (`T1 P1 D6.35 Z0 ;comment` per tool, as `rs274 -t` and the
/// [EMCIO]TOOL_TABLE file take it): the diameters cutter radius compensation needs.

#include "core/util/expected.h"

#include <map>
#include <string>

namespace sp::gcode {

struct ToolTable {
    /// Tool number → diameter [mm]. Tool 0 is "no tool": compensation with it offsets nothing.
    std::map<int, double> diameters;
    bool empty() const { return diameters.empty(); }
};

/// Parses a tool table's text. Its lengths are in `unitMm` millimetres each (1 for a mm machine,
/// 25.4 for an inch one: LinuxCNC's table is in the machine's units). T is required on each
/// tool's line; D is its diameter (0 where missing); P, Z, the other offsets, orientation (Q),
/// angles (I J) and the `;` comment are read past. A bad word is an error at its line and column.
util::Expected<ToolTable> parseToolTable(const std::string& text, const std::string& fileName, double unitMm);

/// Reads and parses the tool table at `path` (InputMissing where it cannot be read).
util::Expected<ToolTable> readToolTable(const std::string& path, double unitMm);

} // namespace sp::gcode
