#pragma once
/// @file Whole-file reads and crash-safe writes (temporary file in the same folder, then rename).

#include "core/util/expected.h"

#include <cstdio>
#include <string>
#include <string_view>

namespace sp::util {

/// Reads a whole file. Errors: InputMissing when it does not exist or cannot be read.
Expected<std::string> readFile(const std::string& path);

/// Writes `content` to `path` via a temporary file beside it and an atomic rename, so an
/// interrupted run never leaves a half-written output. Refuses to write over `protectedPath`
/// (the input) when both name the same file. Errors: OutputNotWritable.
Expected<bool> writeFileAtomically(const std::string& path, const std::string& content,
                                   const std::string& protectedPath = {});

/// A file written piece by piece to a temporary file beside `path`, renamed over `path` by
/// commit(); destroyed uncommitted, it removes the temporary file and leaves `path` as it was.
/// For outputs too long to hold in memory (the setpoint stream).
class AtomicFileWriter {
public:
    AtomicFileWriter() = default;
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
    ~AtomicFileWriter();

    /// Opens the temporary file; refuses `protectedPath` as writeFileAtomically() does.
    Expected<bool> open(const std::string& path, const std::string& protectedPath = {});
    /// Appends; false once a write has failed (commit() then reports it).
    bool write(std::string_view data);
    /// Flushes, closes and renames. Errors: OutputNotWritable.
    Expected<bool> commit();
    std::size_t bytes() const { return m_bytes; }

private:
    std::string m_path, m_tmp;
    std::FILE* m_file = nullptr;
    std::size_t m_bytes = 0;
    bool m_failed = false;
};

} // namespace sp::util
