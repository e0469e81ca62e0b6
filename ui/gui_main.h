#pragma once
/// @file The desktop application's entry: `splinepost [FILE]`, `splinepost --screenshot OUT.png
/// [FILE]`, `--lang de|zh_CN|en`.

namespace sp::ui {

/// Runs the GUI; returns the process exit code. Without a display it says so and returns 64.
int runGui(int& argc, char** argv);

/// Registers the resources compiled into the UI library (translations).
void initUiResources();

/// Loads the translators for `code` ("" = the system locale) into the running application.
void installTranslators(const char* code);

} // namespace sp::ui
