#pragma once
// Temporary files of the tests, one name space per test process.

#include <filesystem>
#include <string>

#include <unistd.h>

namespace sp::testing {

/// A path of this test process's own under the temporary directory: two test runs on one
/// machine (a build's and a sanitizer build's) must not write each other's files.
inline std::filesystem::path processTempPath(const std::string& name)
{
    return std::filesystem::temp_directory_path() / ("sp_" + std::to_string(::getpid()) + "_" + name);
}

} // namespace sp::testing
