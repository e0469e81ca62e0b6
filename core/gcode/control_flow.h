#pragma once
/// @file LinuxCNC's O-word statements (subroutines and control flow): recognised on a normalised
/// line, and matched with their partners (if … endif, while … endwhile, do … while, repeat …
/// endrepeat, sub … endsub) before the program runs. Internal to the reader; exposed for tests.

#include "core/gcode/line_parser.h"

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace sp::gcode {

enum class OKind : std::uint8_t {
    Sub, EndSub, Call, Return,
    If, ElseIf, Else, EndIf,
    While,    ///< the start of a while loop …
    DoWhile,  ///< … or the end of a do loop (`o100 while` after `o100 do`)
    EndWhile, Do, Repeat, EndRepeat, Break, Continue,
    /// Fanuc-style subprograms, as LinuxCNC 2.9 runs them: `O100` alone starts subprogram 100,
    /// `M98 P100 L2` calls it L times (parameters are not scoped), `M99` returns.
    ProgramNumber, M98, M99,
};

/// One O-word statement of the program.
struct OStatement {
    std::uint32_t line = 0;    ///< index into the reader's line table
    std::uint32_t column = 1;  ///< of the O word [1-based]
    OKind kind = OKind::Sub;
    std::string label;         ///< "100" or "<NAME>" as normalised (upper case)
    std::uint32_t argsAt = 0;  ///< where the arguments or the condition start (normalised index)
    /// If, ElseIf, Else: the next branch (ElseIf, Else) or the EndIf; EndIf: −1.
    /// While: its EndWhile; EndWhile: its While. Do: its DoWhile; DoWhile: its Do.
    /// Repeat: its EndRepeat; EndRepeat: its Repeat. Sub: its EndSub. Break, Continue: the
    /// start of their loop (While, Do or Repeat). −1: none.
    std::int32_t partner = -1;
    std::int32_t end = -1; ///< If, ElseIf, Else: the EndIf of their chain
    long repeats = 1;      ///< M98: its L
};

/// Recognises an O-word statement on a normalised line (after an optional N number). Returns
/// false for lines that are not one (including a Fanuc program number such as `O1000`).
bool parseOStatement(const NormalizedLine& line, OStatement& out);

/// Recognises a Fanuc-style subprogram statement on a normalised line (after an optional N
/// number): a program number alone (`O100`), `M98 P… [L…]` or `M99` alone. Returns false for
/// any other line; true with `problem` set where the line is one but malformed (M98 without P,
/// P or L not a whole number, other words beside them).
bool parseSubprogramStatement(const NormalizedLine& line, OStatement& out, std::string& problem);

/// The statements of one program (or subroutine file), matched. `problem` is empty, or the
/// first structural error found, at `problemAt` (a statement index).
struct ControlStructure {
    std::vector<OStatement> statements;
    std::unordered_map<std::string, std::int32_t> subs; ///< label → its Sub statement
    std::string problem;
    std::int32_t problemAt = -1;
};

/// Matches `statements` (in line order) with their partners.
void matchControlFlow(ControlStructure& cs);

} // namespace sp::gcode
