// The desktop application, driven through its widgets (Qt Test, under Xvfb: the 3D view needs
// OpenGL). Settings go to a scratch folder (XDG_CONFIG_HOME, set by CTest).
#include "core/gcode/reader.h"
#include "core/pipeline/inspection.h"
#include "tests/tools/program_generator.h"
#include "ui/charts/decimate.h"
#include "ui/charts/plots_panel.h"
#include "ui/dialogs/export_dialog.h"
#include "ui/dialogs/input_errors_dialog.h"
#include "ui/dialogs/machine_profile_dialog.h"
#include "ui/gui_main.h"
#include "ui/main_window.h"
#include "ui/panels/fitting_panel.h"
#include "ui/views/program_view.h"
#include "ui/views/toolpath_view.h"

#include <cmath>
#include <QCheckBox>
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
#include <QTranslator>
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

    void chartsHoldDecimatedSeries()
    {
        MainWindow w;
        w.show();
        QSignalSpy done(&w, &MainWindow::runFinished);
        w.openFile(MainWindow::samplePath());
        QVERIFY(waitFor(done));
        const PlotsPanel* plots = w.plotsPanel();
        const auto& in = w.outcome()->inspection;
        for (const char* name : {"vlcSeries", "capSeries", "plannedSeries", "interpolatedSeries", "axSeries",
                                 "aySeries", "azSeries"}) {
            auto* s = plots->series(QLatin1String(name));
            QVERIFY2(s && s->count() > 10, name);
        }
        // Decimated: far fewer points than setpoints, but the extremes kept.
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
        // The 3D view as wide as it was when the picks below were chosen (a narrower view puts
        // the neighbouring moves of the vase within a pixel of each other).
        w.findChild<QSplitter*>(QStringLiteral("centralSplitter"))->setSizes({300, 800});
        // Program → 3D: clicking line 100 highlights that line's move; the arrow key moves on.
        ProgramView* text = w.programView();
        QCOMPARE(text->lineCount(), 8436);
        QTest::mouseClick(text->viewport(), Qt::LeftButton, {}, text->linePosition(100));
        QCOMPARE(text->currentLine(), 100);
        QCOMPARE(w.toolpathView()->highlightedLine(), 100u);
        QTest::keyClick(text, Qt::Key_Down);
        QCOMPARE(w.toolpathView()->highlightedLine(), 101u);
        QVERIFY(text->lineText(101).startsWith(QStringLiteral("G1")));
        // 3D → program: clicking the middle of line 2000's move selects line 2000.
        const auto& o = w.outcome()->inspection.original;
        std::size_t k = 0;
        while (k < o.line.size() && !(o.line[k] == 2000 && o.kind[k] == sp::pipeline::ToolpathSamples::Feed))
            ++k;
        QVERIFY(k > 0 && k < o.line.size());
        const QPointF a = w.toolpathView()->project(o.points[k - 1]), b = w.toolpathView()->project(o.points[k]);
        const QPoint mid = ((a + b) / 2).toPoint();
        QCOMPARE(w.toolpathView()->pickLine(mid), 2000u);
        QTest::mouseClick(w.toolpathView(), Qt::LeftButton, {}, mid);
        QCOMPARE(text->currentLine(), 2000);
        QCOMPARE(w.toolpathView()->highlightedLine(), 2000u);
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
            // At first a CAM line of 48 characters fits (the panel cut them at about 30).
            const int line = w.programView()->fontMetrics().horizontalAdvance(QString(48, QLatin1Char('0')));
            QVERIFY2(centre->sizes().at(0) >= line, qPrintable(QString::number(centre->sizes().at(0))));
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
        MachineProfileDialog d(sp::planning::MachineProfile{});
        const auto presets = MachineProfileDialog::presets();
        QVERIFY(presets.size() >= 3);
        d.setProfile(presets[2]);
        const QString path = dir.filePath(QStringLiteral("m.json"));
        QString error;
        QVERIFY2(d.saveFile(path, &error), qPrintable(error));
        MachineProfileDialog e(sp::planning::MachineProfile{});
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
};

QTEST_MAIN(GuiTest)
#include "test_gui.moc"
