#pragma once
/// @file `splinepost --cli`: the batch front door. Exit codes (sysexits.h): 0 ok, 64 usage,
/// 65 bad input data, 66 input missing or unreadable, 70 internal error, 73 output not writable.

namespace sp::app {

enum ExitCode : int {
    kExitOk = 0,
    kExitUsage = 64,
    kExitDataError = 65,
    kExitNoInput = 66,
    kExitInternal = 70,
    kExitCantCreate = 73,
};

/// Runs the CLI on the process arguments (a QCoreApplication must exist).
int runCli();

} // namespace sp::app
