#pragma once
/// @file Whole-file reads and crash-safe writes. A regular file is replaced whole: written to an
/// unnamed temporary file in its folder (O_TMPFILE; where the file system has none, a hidden
/// named one, removed on SIGINT, SIGTERM and SIGHUP), then renamed over it, keeping its mode.
/// Anything else is written straight: a device, a FIFO, `-` (standard output). A symlink is
/// written through, to its target.

#include "core/util/expected.h"

#include <cstdio>
#include <string>
#include <string_view>

namespace sp::util {

/// Reads a whole file. Errors: InputMissing when it does not exist or cannot be read.
Expected<std::string> readFile(const std::string& path);

/// Writes `content` to `path` (AtomicFileWriter). Refuses to write over `protectedPath` (the
/// input) when both name the same file. Errors: OutputNotWritable.
Expected<bool> writeFileAtomically(const std::string& path, const std::string& content,
                                   const std::string& protectedPath = {});

/// A file written piece by piece, put in place by commit(); destroyed uncommitted, it leaves
/// `path` as it was (a regular file) and no temporary file. For outputs too long to hold in
/// memory (the setpoint stream).
class AtomicFileWriter {
public:
    AtomicFileWriter() = default;
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
    ~AtomicFileWriter();

    /// Opens the output: refuses `protectedPath` as writeFileAtomically() does, and a regular
    /// file that is read-only (whoever runs the program: root too).
    Expected<bool> open(const std::string& path, const std::string& protectedPath = {});
    /// Appends; false once a write has failed (commit() then reports it).
    bool write(std::string_view data);
    /// Flushes, closes and puts the file in place. Errors: OutputNotWritable, with the system's
    /// reason.
    Expected<bool> commit();
    std::size_t bytes() const { return m_bytes; }

private:
    void discard();
    std::string m_path;   ///< as the user named it, for messages
    std::string m_target; ///< the file written: `m_path` with its symlinks followed
    std::string m_named;  ///< the named temporary file, where there is one
    std::FILE* m_file = nullptr;
    bool m_direct = false;   ///< written straight (not a regular file)
    bool m_unnamed = false;  ///< an O_TMPFILE file, linked in at commit()
    std::size_t m_bytes = 0;
    int m_errno = 0; ///< the first write's failure
};

/// Whether `path` is `-` or names something other than a regular file (a device, a FIFO), which
/// is written straight and may be named by several outputs.
bool isStreamPath(const std::string& path);

/// Whether two paths name one file: the same file where it exists, else the same place.
bool sameFile(const std::string& a, const std::string& b);

/// Removes the named temporary files of the writers still open and restores the signal's
/// default action, on SIGINT, SIGTERM and SIGHUP. Called once by the CLI and the window.
void removeTemporariesOnSignals();

} // namespace sp::util
