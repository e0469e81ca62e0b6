#pragma once
// The fuzz targets: one input through a reader (and, for small programs, the fitter). Shared by
// the libFuzzer executables (clang, `cmake --preset fuzz`) and the regression runner that the
// ordinary test suite runs over the seeds and every crash ever found.
#include <cstddef>
#include <cstdint>
#include <string>

namespace sp::fuzz {

int gcodeReader(const std::uint8_t* data, std::size_t size);
int machineProfile(const std::uint8_t* data, std::size_t size);
int pathJson(const std::uint8_t* data, std::size_t size);

/// The target by name ("gcode", "machine", "path"), or nullptr.
using Target = int (*)(const std::uint8_t*, std::size_t);
Target targetByName(const std::string& name);

} // namespace sp::fuzz
