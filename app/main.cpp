#include "app/cli.h"
#include "ui/gui_main.h"

#include <QCoreApplication>

#include <cstdio>
#include <cstring>
#include <exception>

int main(int argc, char** argv)
{
    bool cli = false;
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--cli") == 0 || std::strcmp(argv[i], "--help") == 0 ||
            std::strcmp(argv[i], "-h") == 0 || std::strcmp(argv[i], "--version") == 0 ||
            std::strcmp(argv[i], "-v") == 0)
            cli = true;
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
