#include "app/cli.h"
#include "ui/gui_main.h"

#include <QCoreApplication>

#include <cstdio>
#include <cstring>
#include <exception>

namespace {

// Whether the command line asks for the batch command rather than the window: `--cli`, or
// the help and version, which the batch command prints (its option table has them).
bool batchCommand(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i)
        for (const char* word : {"--cli", "--help", "-h", "--version", "-v"})
            if (std::strcmp(argv[i], word) == 0)
                return true;
    return false;
}

} // namespace

int main(int argc, char** argv)
{
    try {
        if (!batchCommand(argc, argv))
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
