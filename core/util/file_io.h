#pragma once
/// @file Whole-file reads and crash-safe writes (temporary file in the same folder, then rename).

#include "core/util/expected.h"

#include <string>

namespace sp::util {

/// Reads a whole file. Errors: InputMissing when it does not exist or cannot be read.
Expected<std::string> readFile(const std::string& path);

/// Writes `content` to `path` via a temporary file beside it and an atomic rename, so an
/// interrupted run never leaves a half-written output. Refuses to write over `protectedPath`
/// (the input) when both name the same file. Errors: OutputNotWritable.
Expected<bool> writeFileAtomically(const std::string& path, const std::string& content,
                                   const std::string& protectedPath = {});

} // namespace sp::util
