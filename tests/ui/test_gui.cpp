// The desktop application, driven through its widgets (Qt Test, under Xvfb: the 3D view needs
// OpenGL). Settings go to a scratch folder (XDG_CONFIG_HOME, set by CTest).
#include "core/gcode/reader.h"
#include "core/pipeline/inspection.h"
#include "tests/tools/program_generator.h"
#include "ui/charts/decimate.h"
#include "ui/charts/overview_strip.h"
#include "ui/charts/plots_panel.h"
#include "ui/dialogs/export_dialog.h"
#include "ui/dialogs/input_errors_dialog.h"
#include "ui/dialogs/machine_profile_dialog.h"
#include "ui/gui_main.h"
#include "ui/main_window.h"
#include "ui/panels/fitting_panel.h"
#include "ui/views/program_view.h"
#include "ui/views/toolpath_view.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QProcess>
#include <QSettings>
#include <QSplitter>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QElapsedTimer>
#include <QTranslator>
#include <QWheelEvent>
#include <QtTest>

#include <set>

using namespace sp::ui;

namespace {

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& text)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write(text);
    return path;
}

bool waitFor(QSignalSpy& spy, int ms = 60000)
{
    return spy.count() > 0 || spy.wait(ms);
}

/// Shows the window, opens `path` and waits for its run: false when it did not finish.
bool openAndWait(MainWindow& w, const QString& path)
{
    w.show();
    QSignalSpy done(&w, &MainWindow::runFinished);
    w.openFile(path);
    return waitFor(done);
}

/// The number a statistic label shows ("8,421" → 8421; "–" → 0).
double number(const QString& text)
{
    QString t = text;
    t.remove(QLocale().groupSeparator());
    t = t.section(QLatin1Char(' '), 0, 0);
    bool ok = false;
    const double v = QLocale().toDouble(t, &ok);
    return ok ? v : 0.0;
}

} // namespace

class GuiTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QLocale::setDefault(QLocale::c());
        initUiResources();
    }
    void init() { QSettings(QStringLiteral("SplinePost"), QStringLiteral("splinepost")).clear(); }

    void openingTheSampleShowsStatistics()
    {
        MainWindow w;
        w.show();
        QSignalSpy done(&w, &MainWindow::runFinished);
        w.openFile(MainWindow::samplePath());
        QVERIFY(waitFor(done));
        const FittingPanel* p = w.fittingPanel();
        QCOMPARE(number(p->statText(QStringLiteral("g01"))), 8421.0);
        QVERIFY(number(p->statText(QStringLiteral("splines"))) > 0);
        QVERIFY(number(p->statText(QStringLiteral("pieces"))) > 0);
        QVERIFY(number(p->statText(QStringLiteral("compression"))) > 1.0);
        QVERIFY(number(p->statText(QStringLiteral("pieceCompression"))) > 1.0);
        QVERIFY(number(p->statText(QStringLiteral("maxDeviation"))) <= 0.01);
        QVERIFY(number(p->statText(QStringLiteral("featurePoints"))) > 0);
        QVERIFY(number(p->statText(QStringLiteral("cycleTime"))) > 1.0);
        QVERIFY(w.findChild<QLabel*>(QStringLiteral("statusCycle"))->text().contains(QStringLiteral("cycle time")));
        QVERIFY(w.toolpathView()->segmentCount() > 8000);
        QVERIFY(w.toolpathView()->glReady());
    }

    void changingTheToleranceUpdatesTheStatistics()
    {
        MainWindow w;
        w.show();
        QSignalSpy done(&w, &MainWindow::runFinished);
        w.openFile(MainWindow::samplePath());
        QVERIFY(waitFor(done));
        const double piecesBefore = number(w.fittingPanel()->statText(QStringLiteral("pieces")));
        done.clear();
        auto* spin = w.findChild<QDoubleSpinBox*>(QStringLiteral("toleranceSpin"));
        QVERIFY(spin);
        spin->setValue(0.05); // as a user would; the panel re-runs after a short pause
        QVERIFY(waitFor(done));
        const double piecesAfter = number(w.fittingPanel()->statText(QStringLiteral("pieces")));
        QVERIFY2(piecesAfter < piecesBefore, qPrintable(QStringLiteral("%1 -> %2").arg(piecesBefore).arg(piecesAfter)));
        QVERIFY(number(w.fittingPanel()->statText(QStringLiteral("maxDeviation"))) <= 0.05);
        QCOMPARE(w.outcome()->options.tolerance, 0.05);
    }

    void aToleranceChangeOnA100kProgramKeepsTheWindowResponsive()
    {
        // The re-fit and re-plan of a 100,000-line raster run beside the event loop: a timer
        // keeps ticking while they do (the longest gap between ticks is the longest freeze; the
        // bound is generous, for a loaded or sanitised build), and then the statistics and the
        // 3D view show the new fit. The time it takes is a figure of splinepost_bench_window.
        QTemporaryDir dir;
        MainWindow w;
        QVERIFY(openAndWait(w, writeFile(dir, QStringLiteral("raster.ngc"),
                                         QByteArray::fromStdString(sp::testgen::makeRasterProgram(100000)))));
        const double piecesBefore = number(w.fittingPanel()->statText(QStringLiteral("pieces")));
        using Layer = ToolpathView::Layer;
        w.toolpathView()->grabFramebuffer(); // uploads the buffers
        const int sampledBefore = w.toolpathView()->sampledVertices(Layer::Fitted);
        QVERIFY(piecesBefore > 1000);
        QSignalSpy done(&w, &MainWindow::runFinished);
        QElapsedTimer clock;
        qint64 last = 0, longestGap = 0;
        int ticks = 0;
        QTimer tick;
        tick.setInterval(20);
        connect(&tick, &QTimer::timeout, [&] {
            const qint64 now = clock.elapsed();
            longestGap = std::max(longestGap, now - last);
            last = now;
            ++ticks;
        });
        clock.start();
        tick.start();
        w.findChild<QDoubleSpinBox*>(QStringLiteral("toleranceSpin"))->setValue(0.05);
        QVERIFY(waitFor(done, 120000));
        tick.stop();
        QVERIFY(ticks > 10);
        QVERIFY2(longestGap < 5000, qPrintable(QStringLiteral("the event loop stopped for %1 ms").arg(longestGap)));
        const double piecesAfter = number(w.fittingPanel()->statText(QStringLiteral("pieces")));
        QVERIFY2(piecesAfter < piecesBefore, qPrintable(QStringLiteral("%1 -> %2").arg(piecesBefore).arg(piecesAfter)));
        QCOMPARE(w.outcome()->options.tolerance, 0.05);
        // The 3D view samples the new fit: fewer pieces, fewer vertices along them.
        w.toolpathView()->grabFramebuffer();
        const int sampledAfter = w.toolpathView()->sampledVertices(Layer::Fitted);
        QVERIFY2(sampledAfter > 0 && sampledAfter < sampledBefore,
                 qPrintable(QStringLiteral("%1 -> %2").arg(sampledBefore).arg(sampledAfter)));
        qInfo("tolerance change on 100,000 lines: finished after %lld ms, longest gap %lld ms", clock.elapsed(), longestGap);
    }

    void switchingCornerBlendsOffStopsAtTheCorners()
    {
        MainWindow w;
        w.show();
        QSignalSpy done(&w, &MainWindow::runFinished);
        w.openFile(MainWindow::samplePath());
        QVERIFY(waitFor(done));
        const double stopsBefore = number(w.fittingPanel()->statText(QStringLiteral("stops")));
        const double timeBefore = number(w.fittingPanel()->statText(QStringLiteral("cycleTime")));
        QVERIFY(number(w.fittingPanel()->statText(QStringLiteral("blendedCorners"))) > 0);
        done.clear();
        auto* box = w.findChild<QCheckBox*>(QStringLiteral("cornerBlendCheck"));
        QVERIFY(box && box->isChecked());
        box->setChecked(false);
        QVERIFY(waitFor(done));
        QVERIFY(!w.outcome()->options.cornerBlend);
        QCOMPARE(number(w.fittingPanel()->statText(QStringLiteral("blendedCorners"))), 0.0);
        QVERIFY(number(w.fittingPanel()->statText(QStringLiteral("stops"))) > stopsBefore);
        QVERIFY(number(w.fittingPanel()->statText(QStringLiteral("cycleTime"))) > timeBefore);
    }

    void flatContoursBecomeArcsUnlessSwitchedOff()
    {
        // An engraved circle at constant Z (300 G1 segments, F300): arcs; switched off: splines.
        QByteArray text = "G21 G90 G17\nG0 X8 Y0 Z1\nG1 Z-0.5 F300\n";
        for (int i = 1; i <= 300; ++i) {
            const double a = i * 3.14159265358979 / 180.0;
            text += QByteArray("X") + QByteArray::number(8 * std::cos(a), 'f', 4) + " Y" +
                    QByteArray::number(8 * std::sin(a), 'f', 4) + "\n";
        }
        text += "G0 Z1\nM2\n";
        QTemporaryDir dir;
        MainWindow w;
        w.show();
        QSignalSpy done(&w, &MainWindow::runFinished);
        w.openFile(writeFile(dir, QStringLiteral("circle.ngc"), text));
        QVERIFY(waitFor(done));
        QVERIFY(number(w.fittingPanel()->statText(QStringLiteral("arcs"))) >= 1);
        QCOMPARE(number(w.fittingPanel()->statText(QStringLiteral("splines"))), 0.0);
        done.clear();
        auto* box = w.findChild<QCheckBox*>(QStringLiteral("arcsCheck"));
        QVERIFY(box && box->isChecked());
        box->setChecked(false);
        QVERIFY(waitFor(done));
        QVERIFY(!w.outcome()->options.arcs);
        QCOMPARE(number(w.fittingPanel()->statText(QStringLiteral("arcs"))), 0.0);
        QVERIFY(number(w.fittingPanel()->statText(QStringLiteral("splines"))) >= 1);
        // The choice is kept for the next session, as the tolerance is.
        MainWindow next;
        QVERIFY(!next.findChild<QCheckBox*>(QStringLiteral("arcsCheck"))->isChecked());
        QVERIFY(next.findChild<QCheckBox*>(QStringLiteral("cornerBlendCheck"))->isChecked());
    }

    void aLongFitCanBeCancelled()
    {
        QTemporaryDir dir;
        const QString path = writeFile(dir, QStringLiteral("big.ngc"),
                                       QByteArray::fromStdString(sp::testgen::makeRasterProgram(600000)));
        MainWindow w;
        w.show();
        QSignalSpy cancelled(w.runner(), &PipelineRunner::cancelled);
        QSignalSpy done(&w, &MainWindow::runFinished);
        w.openFile(path);
        auto* cancel = w.findChild<QPushButton*>(QStringLiteral("cancelButton"));
        QVERIFY(cancel->isEnabled());
        QTest::mouseClick(cancel, Qt::LeftButton);
        QVERIFY(waitFor(cancelled));
        QCOMPARE(done.count(), 0);
        QVERIFY(!w.outcome());
        QVERIFY(!cancel->isEnabled());
    }

    // At 1600 x 1000 every legend entry of both plots is shown whole (Qt's own legend cut them
    // to "VLC (a…"), and speeds are in the unit the program writes its feeds in.
    void plotLegendsAreWholeAndSpeedsInFeedUnits()
    {
        MainWindow w;
        w.resize(1600, 1000);
        w.show();
        QSignalSpy done(&w, &MainWindow::runFinished);
        w.openFile(MainWindow::samplePath());
        QVERIFY(waitFor(done));
        PlotsPanel* plots = w.plotsPanel();
        for (const char* name : {"velocityLegend", "accelerationLegend"}) {
            plots->tabs()->setCurrentIndex(QLatin1String(name) == QLatin1String("velocityLegend") ? 0 : 1);
            QApplication::processEvents();
            auto* legend = plots->findChild<QLabel*>(QLatin1String(name));
            QVERIFY2(legend, name);
            QVERIFY2(legend->isVisible(), name);
            QVERIFY2(legend->heightForWidth(legend->width()) <= legend->height(),
                     qPrintable(QStringLiteral("%1: %2 px of text in %3 px").arg(QLatin1String(name))
                                    .arg(legend->heightForWidth(legend->width())).arg(legend->height())));
            QVERIFY(!legend->text().contains(QChar(0x2026)));
        }
        const QString velocity = plots->findChild<QLabel*>(QStringLiteral("velocityLegend"))->text();
        for (const char* series : {"vlcSeries", "capSeries", "plannedSeries", "interpolatedSeries", "originalSeries"}) {
            const QString n = plots->series(QLatin1String(series))->name().toHtmlEscaped().replace(
                QLatin1Char(' '), QStringLiteral("&nbsp;"));
            QVERIFY2(velocity.contains(n), qPrintable(n));
        }
        auto* vAxis = qobject_cast<QtCharts::QValueAxis*>(plots->velocityView()->chart()->axes(Qt::Vertical).value(0));
        QVERIFY(vAxis);
        QVERIFY2(vAxis->titleText().contains(QStringLiteral("mm/min")), qPrintable(vAxis->titleText()));
        plots->setSpan(PlotsPanel::Span::Whole);
        double top = 0.0, shown = 0.0;
        for (double v : w.outcome()->inspection.profile.v)
            top = std::max(top, v);
        for (const QPointF& p : plots->series(QStringLiteral("plannedSeries"))->points())
            shown = std::max(shown, p.y());
        QVERIFY2(std::abs(shown - 60.0 * top) <= 1e-9 * shown, qPrintable(QString::number(shown))); // mm/s → mm/min
    }

    void chartsHoldDecimatedSeries()
    {
        MainWindow w;
        w.show();
        QSignalSpy done(&w, &MainWindow::runFinished);
        QSignalSpy planned(&w, &MainWindow::originalPlanned);
        w.openFile(MainWindow::samplePath());
        QVERIFY(waitFor(done));
        QVERIFY(waitFor(planned)); // the original program's speed comes after the run
        PlotsPanel* plots = w.plotsPanel();
        const auto& in = w.outcome()->inspection;
        for (const char* name : {"vlcSeries", "capSeries", "plannedSeries", "interpolatedSeries", "originalSeries",
                                 "axSeries", "aySeries", "azSeries"}) {
            auto* s = plots->series(QLatin1String(name));
            QVERIFY2(s && s->count() > 10, name);
        }
        // Decimated: far fewer points than setpoints, but the extremes of the window kept.
        plots->setSpan(PlotsPanel::Span::Whole);
        auto* ax = plots->series(QStringLiteral("axSeries"));
        QVERIFY(static_cast<std::size_t>(ax->count()) < in.setpoints.t.size() / 4);
        double top = 0, shown = 0;
        for (double a : in.setpoints.ax)
            top = std::max(top, std::abs(a));
        for (const QPointF& p : ax->points())
            shown = std::max(shown, std::abs(p.y()));
        QCOMPARE(shown, top);
    }

    void decimationKeepsExtremesInOrder()
    {
        std::vector<double> x, y;
        for (int i = 0; i < 100000; ++i) {
            x.push_back(i * 0.01);
            y.push_back(std::sin(i * 0.01) + (i == 51234 ? 5.0 : 0.0));
        }
        const QVector<QPointF> d = decimateMinMax(x, y, 0.0, 1000.0, 300);
        QVERIFY(d.size() <= 4 * 300 + 2);
        QVERIFY(std::is_sorted(d.begin(), d.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); }));
        bool spike = false;
        for (const QPointF& p : d)
            spike = spike || (p.x() == x[51234] && p.y() == y[51234]);
        QVERIFY(spike);
        // A zoomed range keeps every sample when few are in it.
        QCOMPARE(decimateMinMax(x, y, 10.0, 10.5, 300).size(), 53);
    }

    void programLineAndSegmentSelectEachOther()
    {
        MainWindow w;
        w.show();
        QSignalSpy done(&w, &MainWindow::runFinished);
        w.openFile(MainWindow::samplePath());
        QVERIFY(waitFor(done));
        w.findChild<QSplitter*>(QStringLiteral("centralSplitter"))->setSizes({300, 800});
        w.toolpathView()->fitToView();
        // Program → 3D: clicking line 100 highlights that line's move; the arrow key moves on.
        ProgramView* text = w.programView();
        QCOMPARE(text->lineCount(), 8436);
        QTest::mouseClick(text->viewport(), Qt::LeftButton, {}, text->linePosition(100));
        QCOMPARE(text->currentLine(), 100);
        QCOMPARE(w.toolpathView()->highlightedLine(), 100u);
        QTest::keyClick(text, Qt::Key_Down);
        QCOMPARE(w.toolpathView()->highlightedLine(), 101u);
        QVERIFY(text->lineText(101).startsWith(QStringLiteral("G1")));
        // 3D → program: clicking the middle of a move selects its line. The move: the first from
        // line 2000 on whose middle is 1.5 px clear of every other move on the screen.
        const auto& o = w.outcome()->inspection.original;
        ToolpathView* view = w.toolpathView();
        std::vector<QPointF> screen(o.points.size());
        for (std::size_t i = 0; i < o.points.size(); ++i)
            screen[i] = view->project(o.points[i]);
        auto clearance = [&](std::size_t k, const QPointF& c) {
            double best = 1e300;
            for (std::size_t i = 1; i < o.points.size(); ++i) {
                if (i == k || o.kind[i] == sp::pipeline::ToolpathSamples::StripStart)
                    continue;
                const QPointF d = screen[i] - screen[i - 1];
                const double len2 = QPointF::dotProduct(d, d);
                const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(c - screen[i - 1], d) / len2, 0.0, 1.0) : 0.0;
                const QPointF e = screen[i - 1] + t * d - c;
                best = std::min(best, std::sqrt(QPointF::dotProduct(e, e)));
            }
            return best;
        };
        std::size_t k = 1;
        while (k < o.line.size() && !(o.line[k] >= 2000 && o.kind[k] == sp::pipeline::ToolpathSamples::Feed &&
                                      clearance(k, (screen[k - 1] + screen[k]) / 2) > 1.5))
            ++k;
        QVERIFY(k < o.line.size());
        const std::uint32_t line = o.line[k];
        const QPoint mid = ((screen[k - 1] + screen[k]) / 2).toPoint();
        QCOMPARE(view->pickLine(mid), line);
        QTest::mouseClick(view, Qt::LeftButton, {}, mid);
        QCOMPARE(text->currentLine(), static_cast<int>(line));
        QCOMPARE(view->highlightedLine(), line);
    }

    void theProgramPanelShowsWholeLinesAndKeepsItsWidth()
    {
        int wider = 0;
        {
            MainWindow w;
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            auto* centre = w.findChild<QSplitter*>(QStringLiteral("centralSplitter"));
            QVERIFY(centre != nullptr);
            // At first a CAM line of 48 characters fits (the panel cut them at about 30), in the
            // display's own font, as long as that leaves the views more than half the width and
            // the room they need at least (on a small screen, or with large fonts, less shows).
            const int line = w.programView()->fontMetrics().horizontalAdvance(QString(48, QLatin1Char('0')));
            const int total = centre->width() - centre->handleWidth();
            const int views = centre->widget(1)->minimumSizeHint().width();
            const int want = std::min({line, total * 45 / 100, total - views});
            QVERIFY2(centre->sizes().at(0) >= want,
                     qPrintable(QStringLiteral("%1 of %2, a line takes %3")
                                    .arg(centre->sizes().at(0)).arg(total).arg(line)));
            // Dragged wider, and the window closed.
            wider = centre->sizes().at(0) + 150;
            centre->setSizes({wider, centre->sizes().at(1) - 150});
            wider = centre->sizes().at(0);
            w.close();
        }
        MainWindow again;
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        auto* centre = again.findChild<QSplitter*>(QStringLiteral("centralSplitter"));
        QCOMPARE(centre->sizes().at(0), wider);
    }

    void exportEqualsTheCliOutput()
    {
        QTemporaryDir dir;
        MainWindow w;
        w.show();
        QSignalSpy done(&w, &MainWindow::runFinished);
        w.openFile(MainWindow::samplePath());
        QVERIFY(waitFor(done));
        for (const char* format : {"fanuc", "linuxcnc", "json"}) {
            sp::pipeline::OutputFormat f;
            QVERIFY(sp::pipeline::parseOutputFormat(format, f));
            ExportDialog d(w.outcome());
            d.setFormat(f);
            QVERIFY(d.waitForSummary());
            QVERIFY(d.summaryText().contains(QStringLiteral("cycle time")));
            const QString gui = dir.filePath(QStringLiteral("gui.%1").arg(QLatin1String(format)));
            QString error;
            QVERIFY2(d.writeTo(gui, &error), qPrintable(error));
            const QString cli = dir.filePath(QStringLiteral("cli.%1").arg(QLatin1String(format)));
            QProcess p;
            p.start(QStringLiteral(SPLINEPOST_EXECUTABLE),
                    {QStringLiteral("--cli"), MainWindow::samplePath(), QStringLiteral("-o"), cli,
                     QStringLiteral("--format"), QLatin1String(format), QStringLiteral("-q")});
            QVERIFY(p.waitForFinished(120000));
            QCOMPARE(p.exitCode(), 0);
            QFile a(gui), b(cli);
            QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
            QCOMPARE(a.readAll(), b.readAll());
        }
        // Never over the input.
        ExportDialog d(w.outcome());
        QString error;
        QVERIFY(!d.writeTo(MainWindow::samplePath(), &error));
        QVERIFY(!error.isEmpty());
    }

    void aMalformedFileShowsTheErrorsWithTheirLines()
    {
        QTemporaryDir dir;
        const QString path = writeFile(dir, QStringLiteral("bad.ngc"), "G21 G90\nG1 X1 Y1 F100\nG1 X@2\nG1 X3\n");
        MainWindow w;
        w.show();
        QSignalSpy failed(&w, &MainWindow::runFailed);
        w.openFile(path);
        QVERIFY(waitFor(failed));
        // The reason goes with the signal (--screenshot prints it): file, line and column.
        const QString reason = failed.takeFirst().at(0).toString();
        QVERIFY2(reason.contains(QStringLiteral("bad.ngc:3:")), qPrintable(reason));
        InputErrorsDialog* d = w.errorsDialog();
        QVERIFY(d && d->isVisible());
        QListWidget* list = d->list();
        QVERIFY(list->count() >= 1);
        QVERIFY2(list->item(0)->text().contains(QStringLiteral("line 3")), qPrintable(list->item(0)->text()));
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->item(0)).center());
        QCOMPARE(w.programView()->currentLine(), 3);
    }

    void machineProfileDialogPresetsAndFiles()
    {
        QTemporaryDir dir;
        MachineProfileDialog d(sp::machine::MachineProfile{});
        const auto presets = MachineProfileDialog::presets();
        QVERIFY(presets.size() >= 3);
        d.setProfile(presets[2]);
        const QString path = dir.filePath(QStringLiteral("m.json"));
        QString error;
        QVERIFY2(d.saveFile(path, &error), qPrintable(error));
        MachineProfileDialog e(sp::machine::MachineProfile{});
        QVERIFY2(e.loadFile(path, &error), qPrintable(error));
        QCOMPARE(e.profile().acceleration.x(), presets[2].acceleration.x());
        QCOMPARE(e.profile().name, presets[2].name);
        const QString bad = writeFile(dir, QStringLiteral("bad.json"), "{\"format\": \"splinepost-machine\", \"version\": 1, \"acceleraton\": [1,2,3]}");
        QVERIFY(!e.loadFile(bad, &error));
        QVERIFY(error.contains(QStringLiteral("acceleraton")));
    }

    void translationsAreCompiledIn()
    {
        for (const char* code : {"de", "zh_CN"}) {
            QTranslator t;
            QVERIFY2(t.load(QStringLiteral(":/translations/splinepost_%1.qm").arg(QLatin1String(code))), code);
            const QString s = t.translate("sp::ui::FittingPanel", "Fit and plan");
            QVERIFY2(!s.isEmpty() && s != QLatin1String("Fit and plan"), code);
        }
    }

    void theScreenshotIsWrittenAndNotBlank()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("shot.png"));
        QProcess p;
        p.start(QStringLiteral(SPLINEPOST_EXECUTABLE), {QStringLiteral("--screenshot"), out});
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.exitCode(), 0);
        const QImage img(out);
        QVERIFY(!img.isNull());
        QVERIFY(img.width() >= 800 && img.height() >= 600);
        std::set<QRgb> colours;
        for (int y = 0; y < img.height(); y += 7)
            for (int x = 0; x < img.width(); x += 7)
                colours.insert(img.pixel(x, y));
        QVERIFY2(colours.size() > 50, qPrintable(QString::number(colours.size())));
        // The speed colours of the fitted path are in the 3D view.
        int red = 0;
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x) {
                const QColor c = img.pixelColor(x, y);
                red += c.red() > 180 && c.green() < 90 && c.blue() < 90;
            }
        QVERIFY(red > 200);
    }

    void selectingALineMovesThePlotWindowsAndTheOverviewMarksThem()
    {
        MainWindow w;
        w.show();
        QSignalSpy done(&w, &MainWindow::runFinished);
        w.openFile(MainWindow::samplePath());
        QVERIFY(waitFor(done));
        PlotsPanel* plots = w.plotsPanel();
        QCOMPARE(plots->span(), PlotsPanel::Span::Seconds5);
        const double span = PlotsPanel::seconds(plots->span());
        const auto& in = w.outcome()->inspection;
        const auto& f = in.fitted;
        // At first the plots show the first five seconds, not the whole program.
        QCOMPARE(plots->timeWindow().first, 0.0);
        QVERIFY(std::abs(plots->timeWindow().second - span) < 1e-9);
        QVERIFY(plots->arcLengthWindow().second < 0.5 * f.s.back());
        // Clicking a line late in the program centres both plots on its place.
        ProgramView* text = w.programView();
        QTest::mouseClick(text->viewport(), Qt::LeftButton, {}, text->linePosition(6000));
        QCOMPARE(text->currentLine(), 6000);
        const std::size_t i = w.selectedPlace();
        QVERIFY(i < f.points.size());
        // The place is on the fitted path at that line's move (within a sample spacing).
        const auto& o = in.original;
        const std::size_t end = static_cast<std::size_t>(std::find(o.line.begin(), o.line.end(), 6000u) - o.line.begin());
        QVERIFY(end < o.line.size());
        QVERIFY2((f.points[i] - o.points[end]).norm() < 0.5, qPrintable(QString::number((f.points[i] - o.points[end]).norm())));
        const auto tw = plots->timeWindow();
        QVERIFY2(std::abs(0.5 * (tw.first + tw.second) - f.t[i]) < 1e-6 || tw.second == f.t.back(),
                 qPrintable(QStringLiteral("%1..%2 around %3").arg(tw.first).arg(tw.second).arg(f.t[i])));
        QVERIFY(std::abs(tw.second - tw.first - span) < 1e-9);
        const auto sw = plots->arcLengthWindow();
        QVERIFY(sw.first < f.s[i] && f.s[i] < sw.second);
        // The marker in both plots is at the place.
        QCOMPARE(plots->series(QStringLiteral("selectionSeries"))->at(0).x(), f.s[i]);
        QCOMPARE(plots->series(QStringLiteral("selectionTimeSeries"))->at(0).x(), f.t[i]);
        // The overview marks that window, and draws it where it says.
        OverviewStrip* strip = plots->overview();
        QCOMPARE(strip->windowStart(), sw.first);
        QCOMPARE(strip->windowEnd(), sw.second);
        const QRect band = strip->windowRect();
        QVERIFY(band.left() > strip->width() / 2); // line 6000 of 8436
        const QImage img = strip->grab().toImage();
        auto orange = [&](int x) {
            const QColor c = img.pixelColor(x, 2);
            return c.red() > 200 && c.green() > 140 && c.green() < 235 && c.blue() < 200;
        };
        QVERIFY(orange(band.center().x()));
        QVERIFY(!orange(band.left() - 20));
        // A click on the overview selects that place.
        QTest::mouseClick(strip, Qt::LeftButton, {}, QPoint(strip->width() / 4, strip->height() / 2));
        QVERIFY(w.selectedPlace() < i);
        QVERIFY(plots->arcLengthWindow().second < sw.first);
        // One cutting run, and the whole program.
        plots->setSpan(PlotsPanel::Span::Run);
        const std::size_t j = w.selectedPlace();
        const auto next = std::upper_bound(in.runStarts.begin(), in.runStarts.end(), j);
        QVERIFY(next != in.runStarts.begin());
        QCOMPARE(plots->timeWindow().first, f.t[*(next - 1)]);
        plots->setSpan(PlotsPanel::Span::Whole);
        QCOMPARE(plots->timeWindow().first, 0.0);
        QCOMPARE(plots->timeWindow().second, f.t.back());
        // Against time: the velocity plot shows the same window as the accelerations.
        plots->setSpan(PlotsPanel::Span::Seconds2);
        plots->setAgainstTime(true);
        const std::size_t k = w.selectedPlace();
        auto* axis = qobject_cast<QtCharts::QValueAxis*>(plots->velocityView()->chart()->axes(Qt::Horizontal).value(0));
        QVERIFY(axis);
        QCOMPARE(axis->min(), plots->timeWindow().first);
        QCOMPARE(axis->max(), plots->timeWindow().second);
        QCOMPARE(plots->series(QStringLiteral("selectionSeries"))->at(0).x(), f.t[k]);
        const auto planned = plots->series(QStringLiteral("plannedSeries"))->points();
        QVERIFY(planned.size() > 10);
        for (int p = 1; p + 1 < planned.size(); ++p) // one point either side runs to the edges
            QVERIFY(planned[p].x() >= axis->min() && planned[p].x() <= axis->max());
        QVERIFY(plots->arcLengthWindow().first <= f.s[k] && f.s[k] <= plots->arcLengthWindow().second);
        // Kept for the next start.
        MainWindow again;
        QCOMPARE(again.plotsPanel()->span(), PlotsPanel::Span::Seconds2);
        QVERIFY(again.plotsPanel()->againstTime());
    }

    void colourModesColourTheExpectedElements()
    {
        QTemporaryDir dir;
        MainWindow w;
        QVERIFY(openAndWait(w, writeFile(dir, QStringLiteral("mixed.ngc"), QByteArray::fromStdString(sp::testgen::makeMixedElementsProgram()))));
        ToolpathView* view = w.toolpathView();
        const auto& in = w.outcome()->inspection;
        const auto& f = in.fitted;
        using sp::pipeline::ElementKind;
        // By element type: each vertex has its element's colour, and the legend names them.
        w.findChild<QAction*>(QStringLiteral("colourByElement"))->trigger();
        QCOMPARE(view->colourMode(), ToolpathView::ColourMode::Element);
        std::set<int> seen;
        for (std::size_t i = 0; i < f.points.size(); ++i) {
            QCOMPARE(view->fittedColour(i), elementColour(static_cast<ElementKind>(f.element[i])));
            seen.insert(f.element[i]);
        }
        QCOMPARE(seen.size(), 6u);
        QVERIFY(view->legendText().contains(QStringLiteral("arc")));
        QVERIFY(view->legendText().contains(QStringLiteral("blend")));
        // Drawn: the arc's green is on the screen in this mode and not in the speed colours.
        const QVector3D arc = elementColour(ElementKind::Arc);
        auto arcPixels = [&]() {
            view->update();
            QCoreApplication::processEvents();
            const QImage img = view->grabFramebuffer();
            int n = 0;
            for (int y = 0; y < img.height(); ++y)
                for (int x = 0; x < img.width(); ++x) {
                    const QColor c = img.pixelColor(x, y);
                    n += std::abs(c.redF() - arc.x()) < 0.02 && std::abs(c.greenF() - arc.y()) < 0.02 && std::abs(c.blueF() - arc.z()) < 0.02;
                }
            return n;
        };
        view->setLayerVisible(ToolpathView::Layer::Original, false);
        QVERIFY2(arcPixels() > 30, qPrintable(QString::number(arcPixels())));
        // By speed: scaled to the plan's own range, so the fastest vertex is red and a stop blue.
        w.findChild<QAction*>(QStringLiteral("colourBySpeed"))->trigger();
        QCOMPARE(arcPixels(), 0);
        QVERIFY(!in.stops.empty());
        QCOMPARE(view->fittedColour(in.stops.front()), speedColour(0.0f));
        const std::size_t fastest = static_cast<std::size_t>(std::max_element(f.speed.begin(), f.speed.end()) - f.speed.begin());
        QCOMPARE(view->fittedColour(fastest), speedColour(1.0f));
        QVERIFY(view->legendText().contains(QStringLiteral("%1 mm/min").arg(QLocale().toString(in.maxSpeed * 60.0, 'f', 0))));
        // By deviation: 0 to the tolerance.
        w.findChild<QAction*>(QStringLiteral("colourByDeviation"))->trigger();
        const double tol = w.outcome()->options.tolerance;
        for (std::size_t i = 0; i < f.points.size(); i += 7)
            QCOMPARE(view->fittedColour(i), speedColour(static_cast<float>(f.deviation[i] / tol)));
        QVERIFY(view->legendText().contains(QStringLiteral("deviation")));
        // Rapids can be hidden, and stay hidden at the next start.
        auto* rapids = w.findChild<QAction*>(QStringLiteral("layerRapids"));
        rapids->setChecked(false);
        QVERIFY(!view->layerVisible(ToolpathView::Layer::Rapids));
        MainWindow again;
        QVERIFY(!again.toolpathView()->layerVisible(ToolpathView::Layer::Rapids));
        QVERIFY(!again.findChild<QAction*>(QStringLiteral("layerRapids"))->isChecked());
        QCOMPARE(again.toolpathView()->colourMode(), ToolpathView::ColourMode::Deviation);
    }

    void aFlatProgramOpensFromTheTop()
    {
        QTemporaryDir dir;
        MainWindow w;
        QVERIFY(openAndWait(w, writeFile(dir, QStringLiteral("flat.ngc"), QByteArray::fromStdString(sp::testgen::makeEngravingProgram(3000)))));
        QVERIFY(w.toolpathView()->isPlanar());
        // Looking down Z: a point's screen position does not depend on its Z.
        const QPointF a = w.toolpathView()->project({10.0, 10.0, 0.0}), b = w.toolpathView()->project({10.0, 10.0, 5.0});
        QVERIFY((a - b).manhattanLength() < 1e-3);
        // The sample, a 3D finish, opens in the isometric view.
        QVERIFY(openAndWait(w, MainWindow::samplePath()));
        QVERIFY(!w.toolpathView()->isPlanar());
        const QPointF c = w.toolpathView()->project({10.0, 10.0, 0.0}), d = w.toolpathView()->project({10.0, 10.0, 5.0});
        QVERIFY((c - d).manhattanLength() > 1.0);
    }

    void navigationLandsOnTheRightPlace()
    {
        MainWindow w;
        w.show();
        QSignalSpy done(&w, &MainWindow::runFinished);
        w.openFile(MainWindow::samplePath());
        QVERIFY(waitFor(done));
        const auto& in = w.outcome()->inspection;
        const auto& f = in.fitted;
        QVERIFY(in.stops.size() >= 2 && in.runStarts.size() >= 2);
        auto landed = [&](std::size_t expected) {
            const std::size_t i = w.selectedPlace();
            if (i != expected)
                return false;
            // In all three views: the program's line, the 3D highlight, the plots' window.
            const auto sw = w.plotsPanel()->arcLengthWindow();
            return w.programView()->currentLine() == static_cast<int>(f.line[i]) &&
                   w.toolpathView()->highlightedLine() == f.line[i] && sw.first <= f.s[i] && f.s[i] <= sw.second;
        };
        auto trigger = [&](const char* name) { w.findChild<QAction*>(QLatin1String(name))->trigger(); };
        trigger("nextStopAction");
        QVERIFY(landed(in.stops[0]));
        trigger("nextStopAction");
        QVERIFY(landed(in.stops[1]));
        trigger("previousStopAction");
        QVERIFY(landed(in.stops[0]));
        trigger("previousStopAction"); // none before the first: stays
        QVERIFY(landed(in.stops[0]));
        trigger("nextRunAction");
        const auto run = std::upper_bound(in.runStarts.begin(), in.runStarts.end(), in.stops[0]);
        QVERIFY(run != in.runStarts.end() && run + 1 != in.runStarts.end());
        QVERIFY(landed(*run));
        trigger("nextRunAction");
        QVERIFY(landed(*(run + 1)));
        trigger("previousRunAction");
        QVERIFY(landed(*run));
        trigger("slowestAction");
        QVERIFY(landed(in.slowest));
        QVERIFY(f.speed[in.slowest] > sp::pipeline::kStoppedSpeed);
        // On keys: F6 and Shift+F6 the stops, F7 and Shift+F7 the runs, F8 the slowest place.
        QCOMPARE(w.findChild<QAction*>(QStringLiteral("nextStopAction"))->shortcut(), QKeySequence(Qt::Key_F6));
        QCOMPARE(w.findChild<QAction*>(QStringLiteral("previousRunAction"))->shortcut(), QKeySequence(Qt::SHIFT + Qt::Key_F7));
        QCOMPARE(w.findChild<QAction*>(QStringLiteral("slowestAction"))->shortcut(), QKeySequence(Qt::Key_F8));
    }

    void headlineStatisticsEqualTheCliReportAndTheExportSummary()
    {
        MainWindow w;
        w.show();
        QSignalSpy done(&w, &MainWindow::runFinished);
        QSignalSpy planned(&w, &MainWindow::originalPlanned);
        // The run is shown at once; the original program's rows follow when it is planned.
        QString atFinish;
        connect(&w, &MainWindow::runFinished, this, [&]() { atFinish = w.fittingPanel()->statText(QStringLiteral("originalBlended")); });
        w.openFile(MainWindow::samplePath());
        QVERIFY(waitFor(done));
        QCOMPARE(atFinish, QStringLiteral("planning…"));
        QTemporaryDir dir;
        for (const char* format : {"fanuc", "linuxcnc"}) {
            auto* combo = w.findChild<QComboBox*>(QStringLiteral("exportFormatCombo"));
            if (combo->currentData().toString() != QLatin1String(format)) {
                done.clear();
                planned.clear();
                combo->setCurrentIndex(combo->findData(QLatin1String(format)));
                QVERIFY(waitFor(done));
            }
            QVERIFY(waitFor(planned));
            QCOMPARE(w.original() != nullptr, true);
            QCOMPARE(w.outcome()->format == sp::pipeline::OutputFormat::Fanuc, std::strcmp(format, "fanuc") == 0);
            const QString report = dir.filePath(QStringLiteral("%1.json").arg(QLatin1String(format)));
            QProcess p;
            p.start(QStringLiteral(SPLINEPOST_EXECUTABLE),
                    {QStringLiteral("--cli"), MainWindow::samplePath(), QStringLiteral("-o"), dir.filePath(QStringLiteral("out")),
                     QStringLiteral("--format"), QLatin1String(format), QStringLiteral("--report"), report,
                     QStringLiteral("--compare-original"), QStringLiteral("-q")});
            QVERIFY(p.waitForFinished(120000));
            QCOMPARE(p.exitCode(), 0);
            QFile file(report);
            QVERIFY(file.open(QIODevice::ReadOnly));
            const QJsonObject r = QJsonDocument::fromJson(file.readAll()).object();
            const FittingPanel* panel = w.fittingPanel();
            auto stat = [&](const char* key) { return panel->statText(QLatin1String(key)); };
            const QJsonObject output = r[QStringLiteral("output")].toObject();
            const QJsonObject compression = r[QStringLiteral("compression")].toObject();
            const QJsonObject original = r[QStringLiteral("original_program")].toObject();
            const QJsonObject plan = r[QStringLiteral("plan")].toObject();
            const QLocale loc;
            QCOMPARE(number(stat("exportBlocks")), output[QStringLiteral("blocks")].toDouble());
            QVERIFY2(stat("exportBlocks").contains(loc.toString(compression[QStringLiteral("block_ratio")].toDouble(), 'f', 2)), qPrintable(stat("exportBlocks")));
            QCOMPARE(number(stat("exportBytes")), output[QStringLiteral("bytes")].toDouble());
            QVERIFY(stat("dpRatio").contains(loc.toString(compression[QStringLiteral("block_ratio_vs_dp")].toDouble(), 'f', 2)));
            QVERIFY(stat("dpRatio").contains(loc.toString(compression[QStringLiteral("douglas_peucker_blocks")].toInt())));
            QCOMPARE(stat("cycleTime"), QStringLiteral("%1 s").arg(loc.toString(plan[QStringLiteral("cycle_time_s")].toDouble(), 'f', 2)));
            QCOMPARE(number(stat("stops")), plan[QStringLiteral("stops")].toDouble());
            QCOMPARE(number(stat("originalExactStop")),
                     loc.toString(original[QStringLiteral("exact_stop")].toObject()[QStringLiteral("cycle_time_s")].toDouble(), 'f', 2).toDouble());
            QCOMPARE(number(stat("originalBlended")),
                     loc.toString(original[QStringLiteral("blended")].toObject()[QStringLiteral("cycle_time_s")].toDouble(), 'f', 2).toDouble());
            QCOMPARE(stat("maxDeviation"), QStringLiteral("%1 mm").arg(loc.toString(r[QStringLiteral("fit")].toObject()[QStringLiteral("max_deviation_mm")].toDouble(), 'f', 4)));
            // The export dialog's summary for the same format says the same.
            ExportDialog d(w.outcome());
            d.setFormat(w.outcome()->format);
            QVERIFY(d.waitForSummary());
            const QString summary = d.summaryText();
            QVERIFY2(summary.startsWith(loc.toString(output[QStringLiteral("blocks")].toInt()) + QStringLiteral(" motion blocks")), qPrintable(summary));
            QVERIFY(summary.contains(loc.toString(output[QStringLiteral("bytes")].toInt()) + QStringLiteral(" bytes")));
            QVERIFY(summary.contains(stat("cycleTime")));
        }
    }

    void theViewDrawsLessDetailWhenZoomedOut()
    {
        QTemporaryDir dir;
        MainWindow w;
        QVERIFY(openAndWait(w, writeFile(dir, QStringLiteral("raster.ngc"), QByteArray::fromStdString(sp::testgen::makeRasterProgram(20000)))));
        ToolpathView* view = w.toolpathView();
        view->grabFramebuffer(); // uploads the buffers
        using L = ToolpathView::Layer;
        // The whole raster in the window: 0.5 mm moves, far below a pixel, are merged.
        QVERIFY(view->sampledVertices(L::Original) >= 40000);
        QVERIFY2(view->drawnVertices(L::Original) < view->sampledVertices(L::Original) / 2,
                 qPrintable(QStringLiteral("%1 of %2").arg(view->drawnVertices(L::Original)).arg(view->sampledVertices(L::Original))));
        QVERIFY(view->drawnVertices(L::Fitted) < view->sampledVertices(L::Fitted));
        QVERIFY(view->drawnVertices(L::Fitted) > 0);
        // Zoomed in, every sample is drawn.
        for (int i = 0; i < 30; ++i) {
            QWheelEvent e(QPointF(50, 50), view->mapToGlobal(QPoint(50, 50)), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
            QCoreApplication::sendEvent(view, &e);
        }
        QCOMPARE(view->drawnVertices(L::Original), view->sampledVertices(L::Original));
        QCOMPARE(view->drawnVertices(L::Fitted), view->sampledVertices(L::Fitted));
    }
};

QTEST_MAIN(GuiTest)
#include "test_gui.moc"
