#include "core/util/file_io.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace sp::util {

namespace fs = std::filesystem;

namespace {
Error inputError(const std::string& path, const std::string& what)
{
    return makeError(ErrorCode::InputMissing, "cannot read " + path + ": " + what,
                     {Diagnostic{Diagnostic::Severity::Error, path, 0, 0, what}});
}
} // namespace

Expected<std::string> readFile(const std::string& path)
{
    std::error_code ec;
    if (!fs::exists(path, ec))
        return inputError(path, "no such file");
    if (fs::is_directory(path, ec))
        return inputError(path, "is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return inputError(path, std::string("cannot open for reading: ") + std::strerror(errno));
    std::string text;
    in.seekg(0, std::ios::end);
    const auto size = in.tellg();
    if (size > 0) {
        text.resize(static_cast<std::size_t>(size));
        in.seekg(0, std::ios::beg);
        in.read(text.data(), size);
    }
    if (in.bad())
        return inputError(path, "read failed");
    return text;
}

namespace {

Error writeError(const std::string& path, const std::string& what)
{
    return makeError(ErrorCode::OutputNotWritable, path + ": error: " + what);
}

// `path` with its symlinks followed (at most 40, as the kernel does), to what is written.
fs::path followLinks(const std::string& path)
{
    fs::path p(path);
    for (int i = 0; i < 40; ++i) {
        std::error_code ec;
        if (!fs::is_symlink(p, ec))
            break;
        const fs::path to = fs::read_symlink(p, ec);
        if (ec)
            break;
        p = to.is_absolute() ? to : p.parent_path() / to;
    }
    return p;
}

// The named temporary files of open writers, for the signal handler: fixed slots, so that it
// needs no allocation and no lock.
constexpr int kTemporarySlots = 16;
constexpr std::size_t kSlotBytes = 4096;
char g_temporaries[kTemporarySlots][kSlotBytes];
std::atomic<bool> g_slotUsed[kTemporarySlots];

// Where all slots are taken (or the name is too long) the file is only removed by its writer.
void holdTemporary(const std::string& name)
{
    if (name.size() >= kSlotBytes)
        return;
    for (int k = 0; k < kTemporarySlots; ++k) {
        bool expected = false;
        if (g_slotUsed[k].compare_exchange_strong(expected, true)) {
            std::memcpy(g_temporaries[k], name.c_str(), name.size() + 1);
            return;
        }
    }
}

void releaseTemporary(const std::string& name)
{
    for (int k = 0; k < kTemporarySlots; ++k)
        if (g_slotUsed[k].load() && name == g_temporaries[k])
            g_slotUsed[k].store(false);
}

extern "C" void removeTemporariesAndDie(int sig)
{
    for (int k = 0; k < kTemporarySlots; ++k)
        if (g_slotUsed[k].load())
            ::unlink(g_temporaries[k]);
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

// A hidden name beside `target` for a temporary file.
std::string temporaryName(const fs::path& target)
{
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::random_device rd;
    return (dir / ("." + target.filename().string() + ".tmp" + std::to_string(rd()))).string();
}

} // namespace

bool isStreamPath(const std::string& path)
{
    if (path == "-")
        return true;
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

bool sameFile(const std::string& a, const std::string& b)
{
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec))
        return fs::equivalent(a, b, ec);
    const fs::path ca = fs::weakly_canonical(followLinks(a), ec);
    const fs::path cb = fs::weakly_canonical(followLinks(b), ec);
    return !ca.empty() && ca == cb;
}

void removeTemporariesOnSignals()
{
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        // A signal the process was started to ignore (nohup, a background job) stays ignored.
        struct sigaction now {};
        if (::sigaction(sig, nullptr, &now) == 0 && now.sa_handler == SIG_IGN)
            continue;
        ::signal(sig, removeTemporariesAndDie);
    }
}

AtomicFileWriter::~AtomicFileWriter()
{
    discard();
}

void AtomicFileWriter::discard()
{
    if (m_file != nullptr && m_file != stdout)
        std::fclose(m_file);
    m_file = nullptr;
    if (!m_named.empty()) {
        ::unlink(m_named.c_str());
        releaseTemporary(m_named);
        m_named.clear();
    }
}

Expected<bool> AtomicFileWriter::open(const std::string& path, const std::string& protectedPath)
{
    m_path = path;
    if (path == "-") {
        m_file = stdout;
        m_direct = true;
        return true;
    }
    const fs::path target = followLinks(path);
    m_target = target.string();
    std::error_code ec;
    if (!protectedPath.empty() && fs::exists(target, ec) && fs::equivalent(target, protectedPath, ec))
        return writeError(path, "refusing to overwrite the input file");
    struct stat st {};
    const bool exists = ::stat(m_target.c_str(), &st) == 0;
    if (exists && S_ISDIR(st.st_mode))
        return writeError(path, "is a folder");
    if (exists && !S_ISREG(st.st_mode)) {
        // A device or a FIFO: written straight, never replaced.
        m_direct = true;
        m_file = std::fopen(m_target.c_str(), "wb");
        if (m_file == nullptr)
            return writeError(path, std::string("cannot write: ") + std::strerror(errno));
        return true;
    }
    if (exists && ((st.st_mode & 0222) == 0 || ::access(m_target.c_str(), W_OK) != 0))
        return writeError(path, "the file is read-only; it is not replaced");
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    m_unnamed = fd >= 0;
    if (!m_unnamed) {
        // No O_TMPFILE here (or the folder is missing): a named file, removed on signals too.
        m_named = temporaryName(target);
        holdTemporary(m_named);
        fd = ::open(m_named.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0) {
            const int err = errno;
            releaseTemporary(m_named);
            m_named.clear();
            return writeError(path, std::string("cannot write: ") + std::strerror(err));
        }
    }
    if (exists) {
        // The file replaced keeps its mode and, where we may, its owner.
        ::fchmod(fd, st.st_mode & 07777);
        const bool ownerKept = ::fchown(fd, st.st_uid, st.st_gid) == 0; // only root may give a file away
        (void)ownerKept;
    }
    m_file = ::fdopen(fd, "wb");
    if (m_file == nullptr) {
        ::close(fd);
        discard();
        return writeError(path, std::string("cannot write: ") + std::strerror(errno));
    }
    return true;
}

bool AtomicFileWriter::write(std::string_view data)
{
    if (m_file == nullptr || m_errno != 0)
        return false;
    if (std::fwrite(data.data(), 1, data.size(), m_file) != data.size())
        m_errno = errno != 0 ? errno : EIO;
    m_bytes += data.size();
    return m_errno == 0;
}

Expected<bool> AtomicFileWriter::commit()
{
    if (m_file == nullptr)
        return writeError(m_path, "not open");
    if (std::fflush(m_file) != 0 && m_errno == 0)
        m_errno = errno;
    if (m_direct) {
        const bool closed = m_file == stdout || std::fclose(m_file) == 0;
        if (!closed && m_errno == 0)
            m_errno = errno;
        m_file = nullptr;
        if (m_errno != 0)
            return writeError(m_path, std::string("write failed: ") + std::strerror(m_errno));
        return true;
    }
    if (m_errno != 0) {
        const int err = m_errno;
        discard();
        return writeError(m_path, std::string("write failed: ") + std::strerror(err));
    }
    if (m_unnamed) {
        // Give the unnamed file a name: the target's where there is none yet, else a temporary
        // one renamed over it.
        const std::string self = "/proc/self/fd/" + std::to_string(fileno(m_file));
        if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, m_target.c_str(), AT_SYMLINK_FOLLOW) == 0) {
            m_unnamed = false;
        } else {
            m_named = temporaryName(m_target);
            holdTemporary(m_named);
            if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, m_named.c_str(), AT_SYMLINK_FOLLOW) != 0) {
                const int err = errno;
                releaseTemporary(m_named);
                m_named.clear();
                discard();
                return writeError(m_path, std::string("cannot name the written file: ") + std::strerror(err));
            }
        }
    }
    const bool closed = std::fclose(m_file) == 0;
    const int closeErr = errno;
    m_file = nullptr;
    if (!closed) {
        discard();
        return writeError(m_path, std::string("write failed: ") + std::strerror(closeErr));
    }
    if (!m_named.empty()) {
        if (std::rename(m_named.c_str(), m_target.c_str()) != 0) {
            const int err = errno;
            discard();
            return writeError(m_path, std::string("cannot rename temporary file: ") + std::strerror(err));
        }
        releaseTemporary(m_named);
        m_named.clear();
    }
    return true;
}

Expected<bool> writeFileAtomically(const std::string& path, const std::string& content,
                                   const std::string& protectedPath)
{
    AtomicFileWriter out;
    if (auto opened = out.open(path, protectedPath); !opened)
        return opened.takeError();
    out.write(content);
    return out.commit();
}

} // namespace sp::util
