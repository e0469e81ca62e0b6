#pragma once
/// @file Errors and diagnostics shared by every core stage.

#include <cstdint>
#include <string>
#include <vector>

namespace sp::util {

/// What went wrong, coarse enough for the CLI to map to an exit code.
enum class ErrorCode {
    BadInput,          ///< the input data is malformed (exit 65)
    InputMissing,      ///< the input file is missing or unreadable (exit 66)
    OutputNotWritable, ///< an output could not be written (exit 73)
    InvalidOptions,    ///< options or machine profile fail validation (exit 64)
    Cancelled,         ///< the caller's CancelToken was set
    Internal,          ///< a bug: an invariant failed (exit 70)
};

/// One located message about an input file.
struct Diagnostic {
    enum class Severity { Error, Warning };
    Severity severity = Severity::Error;
    std::string file;      ///< path as given by the caller; may be empty
    std::uint32_t line = 0;   ///< 1-based; 0 when not tied to a line
    std::uint32_t column = 0; ///< 1-based; 0 when not tied to a column
    std::string message;

    /// `FILE:LINE:COL: error: MESSAGE`, the GNU format editors understand.
    std::string format() const;
};

/// Line and column (1-based) of byte offset `at` in `text`, for errors of parsers that report
/// offsets (JSON).
void locateOffset(const std::string& text, std::size_t at, std::uint32_t& line, std::uint32_t& column);

/// Appends to `all` each of the "; "-separated problems of `more` that it does not hold yet, so
/// that a problem found by two checks is named once.
void appendProblems(std::string& all, const std::string& more);

/// The failure half of Expected<T>.
struct Error {
    ErrorCode code = ErrorCode::Internal;
    std::string message;                  ///< one line, English
    std::vector<Diagnostic> diagnostics;  ///< located details, possibly several
};

} // namespace sp::util
