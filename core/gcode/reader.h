#pragma once
/// @file G-code reader: RS274/NGC as CAM systems write it (LinuxCNC and Fanuc flavours).

#include "core/gcode/program.h"
#include "core/gcode/tool_table.h"
#include "core/machine/machine_profile.h"
#include "core/util/cancel.h"
#include "core/util/expected.h"
#include "core/util/tolerances.h"

#include <string>

namespace sp::gcode {

struct ReadOptions {
    std::string fileName;         ///< used in diagnostics
    std::size_t maxErrors = 20;   ///< stop after this many errors
    std::size_t maxWarnings = 50; ///< keep at most this many warnings (all are counted)
    Vec3 initialPosition = Vec3::Zero(); ///< tool position before the first move [mm]
    /// The machine the program is read for: its reader rules (the spiral tolerances of
    /// centre-format arcs, as LinuxCNC's [RS274NGC]CENTER_ARC_RADIUS_TOLERANCE_INCH and _MM).
    machine::MachineProfile machine;
    /// Where a subroutine the program calls but does not define is looked for, as LinuxCNC
    /// looks next to the program (`o<name> call` → DIR/name.ngc). Empty: nowhere.
    /// readProgramFile() sets it to the program's folder.
    std::string subroutineDir;
    /// Lines a program with O-word control flow may run (each pass of a loop counts): beyond,
    /// it is an error (an endless loop), not a hang.
    std::size_t maxExecutedLines = 10000000;
    /// The tools' diameters for cutter radius compensation (G41/G42 with D, or the tool in the
    /// spindle). Empty: a program's G41/G42 are read as programmed and kept for the controller.
    ToolTable tools;
    /// Leave cutter radius compensation to the controller: compensated moves are read as
    /// programmed and written as read (with their G41/G42), never fitted.
    bool keepCompensation = false;
};

/// Reads a program from its text. Inch programs are converted to mm here, once; feeds to mm/s.
/// On failure the Error (BadInput) carries every diagnostic found, up to maxErrors.
util::Expected<Program> readProgram(std::string text, const ReadOptions& options,
                                    const util::ProgressSink* progress = nullptr,
                                    const util::CancelToken* cancel = nullptr);

/// Reads the file at `path` (InputMissing when it cannot be read), then readProgram().
util::Expected<Program> readProgramFile(const std::string& path, ReadOptions options = {},
                                        const util::ProgressSink* progress = nullptr,
                                        const util::CancelToken* cancel = nullptr);

} // namespace sp::gcode
