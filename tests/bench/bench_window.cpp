// The window on a large program (not a test: timings are measured, never asserted). Under Xvfb:
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/bin/splinepost_bench_window PROGRAM
// prints how long until the run is shown, the time of a frame of the 3D view (median of five,
// after the first, which uploads the buffers), until the original program is planned, and a
// re-fit at twice the tolerance as a change of the spin box makes it. Settings go to the
// folder XDG_CONFIG_HOME names, as for the GUI tests.
#include "ui/gui_main.h"
#include "ui/main_window.h"
#include "ui/panels/fitting_panel.h"
#include "ui/views/toolpath_view.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace sp::ui;

namespace {

bool waitFor(QSignalSpy& spy) { return spy.count() > 0 || spy.wait(3600 * 1000); }

double seconds(const QElapsedTimer& t) { return static_cast<double>(t.nsecsElapsed()) * 1e-9; }

} // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    if (argc != 2) {
        std::fprintf(stderr, "usage: splinepost_bench_window PROGRAM\n");
        return 64;
    }
    initUiResources();
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    QSignalSpy done(&w, &MainWindow::runFinished), failed(&w, &MainWindow::runFailed);
    QSignalSpy planned(&w, &MainWindow::originalPlanned);
    QElapsedTimer t;
    t.start();
    w.openFile(QString::fromLocal8Bit(argv[1]));
    if (!waitFor(done) || failed.count() > 0) {
        std::fprintf(stderr, "splinepost_bench_window: the run failed\n");
        return 65;
    }
    std::printf("shown after %.2f s\n", seconds(t));
    ToolpathView* view = w.toolpathView();
    QElapsedTimer f;
    f.start();
    view->grabFramebuffer();
    std::printf("first frame (upload) %.0f ms\n", seconds(f) * 1e3);
    std::vector<double> frames;
    for (int i = 0; i < 5; ++i) {
        f.restart();
        view->grabFramebuffer();
        frames.push_back(seconds(f) * 1e3);
    }
    std::sort(frames.begin(), frames.end());
    std::printf("frame %.0f ms (median of 5); vertices drawn of sampled: fitted %d of %d, program %d of %d\n", frames[2],
                view->drawnVertices(ToolpathView::Layer::Fitted), view->sampledVertices(ToolpathView::Layer::Fitted),
                view->drawnVertices(ToolpathView::Layer::Original), view->sampledVertices(ToolpathView::Layer::Original));
    waitFor(planned);
    std::printf("original program planned after %.2f s\n", seconds(t));
    // A re-fit at another tolerance, as the spin box starts it after its pause (not counted).
    done.clear();
    const double tolerance = 2.0 * w.fittingPanel()->tolerance();
    w.fittingPanel()->setTolerance(tolerance);
    t.restart();
    w.rerun();
    waitFor(done);
    std::printf("re-fit at %.4g mm shown after %.2f s\n", tolerance, seconds(t));
    return 0;
}
