#include "app/cli.h"
#include "core/util/huge_pages.h"
#include "ui/gui_main.h"

#include <QCoreApplication>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#if defined(__linux__)
#include <gnu/libc-version.h>
#include <unistd.h>
#endif

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kOwnAllocator = true; // AddressSanitizer replaces malloc: glibc's tunable does nothing
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kOwnAllocator = true;
#else
constexpr bool kOwnAllocator = false;
#endif
#else
constexpr bool kOwnAllocator = false;
#endif

// The bytes of the files a command line reads: every argument naming an existing file but the
// outputs (-o, --report). 0 for a command that names none.
std::uintmax_t inputBytes(int argc, char** argv)
{
    std::uintmax_t bytes = 0;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "-o") == 0 || std::strcmp(argv[i], "--output") == 0 ||
            std::strcmp(argv[i], "--report") == 0) {
            ++i;
            continue;
        }
        std::error_code ec;
        if (std::filesystem::is_regular_file(argv[i], ec)) {
            const std::uintmax_t size = std::filesystem::file_size(argv[i], ec);
            if (!ec)
                bytes += size;
        }
    }
    return bytes;
}

// A CLI run on less input than this is not started again: the second start costs about 15 ms
// (loading the libraries again), more than the heap gains on a program of a few hundred
// kilobytes (the 222 KB vase sample: 0.045 s whole, 0.061 s started again; the 889 KB relief
// 0.228 s, 0.208 s started again).
constexpr std::uintmax_t kRestartInputBytes = 512 * 1024;

// Starts the program again with glibc's heap on transparent huge pages where that is asked for
// on request (util::heapHugePageTunables()): a tunable is read only at start-up. Every fault on
// a fresh 4 KiB page costs microseconds in a virtual machine, and a run touches its heap once;
// on the bear a run takes 5,100 faults, 2,800 so. Under Valgrind the process it watches is
// kept. Where the exec fails the run goes on as it is.
void restartWithHugePageHeap(char** argv)
{
#if defined(__linux__)
    if (kOwnAllocator)
        return;
    const char* preload = std::getenv("LD_PRELOAD");
    if (preload != nullptr && std::strstr(preload, "vgpreload") != nullptr)
        return;
    std::ifstream modes("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string thp;
    std::getline(modes, thp);
    const char* before = std::getenv("GLIBC_TUNABLES");
    const bool wasSet = before != nullptr;
    const std::string previous = wasSet ? before : "";
    const std::string tunables =
        sp::util::heapHugePageTunables(before, thp, gnu_get_libc_version(), std::getenv("SPLINEPOST_HEAP_HUGE_PAGES"));
    if (tunables.empty() || setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0)
        return;
    // The executable by its own name (/proc/self/exe would name the process "exe" in ps and top).
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n > 0) {
        self[n] = '\0';
        execv(self, argv);
    }
    execv("/proc/self/exe", argv);
    // Not started again: the environment says what this process runs with (the report reads it).
    if (wasSet)
        setenv("GLIBC_TUNABLES", previous.c_str(), 1);
    else
        unsetenv("GLIBC_TUNABLES");
#else
    (void)argv;
#endif
}

} // namespace

int main(int argc, char** argv)
{
    bool cli = false;
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--cli") == 0 || std::strcmp(argv[i], "--help") == 0 ||
            std::strcmp(argv[i], "-h") == 0 || std::strcmp(argv[i], "--version") == 0 ||
            std::strcmp(argv[i], "-v") == 0)
            cli = true;
    // The window opens programs of any size, again and again: there the heap is always worth it.
    if (!cli || inputBytes(argc, argv) >= kRestartInputBytes)
        restartWithHugePageHeap(argv);
    try {
        if (!cli)
            return sp::ui::runGui(argc, argv);
        QCoreApplication app(argc, argv);
        QCoreApplication::setApplicationName(QStringLiteral("splinepost"));
        QCoreApplication::setApplicationVersion(QStringLiteral(SPLINEPOST_VERSION));
        return sp::app::runCli();
    } catch (const std::exception& e) { // core never throws across its API; Qt or the STL might
        std::fprintf(stderr, "splinepost: internal error: %s\n", e.what());
        return sp::app::kExitInternal;
    }
}
