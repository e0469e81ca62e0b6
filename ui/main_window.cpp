#include "ui/main_window.h"

#include "core/mesh/mesh_import.h"
#include "core/util/tolerances.h"
#include "ui/charts/plots_panel.h"
#include "ui/dialogs/export_dialog.h"
#include "ui/dialogs/input_errors_dialog.h"
#include "ui/dialogs/machine_profile_dialog.h"
#include "ui/panels/fitting_panel.h"
#include "ui/views/program_view.h"
#include "ui/views/toolpath_view.h"

#include <algorithm>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QCoreApplication>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QLayout>
#include <QSplitter>
#include <QStatusBar>
#include <QToolBar>

namespace sp::ui {

QString MainWindow::samplePath()
{
    const QString installed = QCoreApplication::applicationDirPath() + QStringLiteral("/../share/splinepost/samples/vase.ngc");
    if (QFileInfo::exists(installed))
        return QDir::cleanPath(installed);
    return QStringLiteral(SPLINEPOST_SAMPLE_PATH);
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setObjectName(QStringLiteral("mainWindow"));
    setWindowTitle(tr("SplinePost"));
    setAcceptDrops(true);
    if (const QString json = m_settings.machineProfileJson(); !json.isEmpty()) {
        auto p = planning::parseMachineProfile(json.toStdString(), "settings");
        if (p)
            m_profile = *p;
    }

    m_runner = new PipelineRunner(this);
    m_program = new ProgramView(this);
    m_view = new ToolpathView(this);
    m_plots = new PlotsPanel(this);
    m_fitting = new FittingPanel(this);
    m_fitting->setFromProfile(m_profile);
    m_fitting->setTolerance(m_settings.tolerance());
    m_fitting->setChoices(m_settings.fitMethod(), m_settings.cornerBlend(), m_settings.arcs());

    auto* right = new QSplitter(Qt::Vertical, this);
    right->addWidget(m_view);
    right->addWidget(m_plots);
    right->setObjectName(QStringLiteral("viewSplitter"));
    right->setSizes({480, 400});
    auto* centre = new QSplitter(Qt::Horizontal, this);
    centre->setObjectName(QStringLiteral("centralSplitter"));
    centre->addWidget(m_program);
    centre->addWidget(right);
    centre->setSizes({300, 800});
    centre->setStretchFactor(0, 0); // a wider window widens the views, not the program
    centre->setStretchFactor(1, 1);
    setCentralWidget(centre);
    m_splitters = {centre, right};
    for (QSplitter* s : m_splitters)
        m_splitterRestored = s->restoreState(m_settings.splitterState(s->objectName())) || m_splitterRestored;
    auto* dock = new QDockWidget(tr("Fitting and planning"), this);
    dock->setObjectName(QStringLiteral("fittingDock"));
    dock->setWidget(m_fitting);
    addDockWidget(Qt::RightDockWidgetArea, dock);

    m_statusUnits = new QLabel(this);
    m_statusUnits->setObjectName(QStringLiteral("statusUnits"));
    m_statusSegments = new QLabel(this);
    m_statusSegments->setObjectName(QStringLiteral("statusSegments"));
    m_statusCompression = new QLabel(this);
    m_statusCompression->setObjectName(QStringLiteral("statusCompression"));
    m_statusCycle = new QLabel(this);
    m_statusCycle->setObjectName(QStringLiteral("statusCycle"));
    for (QLabel* l : {m_statusUnits, m_statusSegments, m_statusCompression, m_statusCycle})
        statusBar()->addPermanentWidget(l);

    buildActions();

    connect(m_fitting, &FittingPanel::runRequested, this, &MainWindow::rerun);
    connect(m_fitting, &FittingPanel::cancelRequested, m_runner, &PipelineRunner::cancel);
    connect(m_runner, &PipelineRunner::progress, m_fitting, &FittingPanel::showProgress);
    connect(m_runner, &PipelineRunner::liveStats, m_fitting, &FittingPanel::showLiveStats);
    connect(m_runner, &PipelineRunner::finished, this, &MainWindow::onFinished);
    connect(m_runner, &PipelineRunner::failed, this, &MainWindow::onFailed);
    connect(m_runner, &PipelineRunner::cancelled, this, [this]() {
        m_fitting->setRunning(false);
        statusBar()->showMessage(tr("Cancelled"), 5000);
    });
    connect(m_program, &ProgramView::lineSelected, this, [this](int line) {
        m_view->highlightLine(static_cast<std::uint32_t>(line));
    });
    connect(m_view, &ToolpathView::linePicked, this, [this](std::uint32_t line) {
        m_program->selectLine(static_cast<int>(line));
    });
    connect(m_plots, &PlotsPanel::arcLengthClicked, this, [this](double s) {
        if (!m_outcome || m_outcome->inspection.fitted.points.empty())
            return;
        const auto& f = m_outcome->inspection.fitted;
        const std::size_t i = pipeline::nearestByArcLength(f, s);
        m_view->showMarker(f.points[i]);
        m_program->selectLine(static_cast<int>(f.line[i]));
    });
    connect(m_plots, &PlotsPanel::timeClicked, this, [this](double t) {
        if (!m_outcome || m_outcome->inspection.setpoints.t.empty())
            return;
        const auto& sp = m_outcome->inspection.setpoints;
        const std::size_t i = std::min<std::size_t>(sp.t.size() - 1, static_cast<std::size_t>(std::lower_bound(sp.t.begin(), sp.t.end(), t) - sp.t.begin()));
        m_view->showMarker(sp.position[i]);
    });

    resize(1400, 900);
    restoreGeometry(m_settings.windowGeometry());
    restoreState(m_settings.windowState());
    showStatus();
}

MainWindow::~MainWindow() { m_runner->cancel(); m_runner->wait(); }

void MainWindow::buildActions()
{
    auto* file = menuBar()->addMenu(tr("&File"));
    auto* tools = addToolBar(tr("Main"));
    tools->setObjectName(QStringLiteral("mainToolBar"));
    auto* open = file->addAction(tr("&Open…"), this, [this]() {
        const QString filter = tr("Programs and meshes (*.ngc *.nc *.gcode *.tap *.cnc *.txt *.stl *.obj *.ply *.off);;All files (*)");
        const QString path = QFileDialog::getOpenFileName(this, tr("Open"), m_settings.lastFolder(), filter);
        if (!path.isEmpty())
            openFile(path);
    });
    open->setObjectName(QStringLiteral("openAction"));
    open->setShortcut(QKeySequence::Open);
    tools->addAction(open);
    m_recent = file->addMenu(tr("Open &recent"));
    m_recent->setObjectName(QStringLiteral("recentMenu"));
    updateRecentMenu();
    auto* sample = file->addAction(tr("Open the &sample"), this, [this]() { openFile(samplePath()); });
    sample->setObjectName(QStringLiteral("openSampleAction"));
    auto* exp = file->addAction(tr("&Export…"), this, &MainWindow::exportDialog);
    exp->setObjectName(QStringLiteral("exportAction"));
    exp->setShortcut(QKeySequence(tr("Ctrl+E")));
    tools->addAction(exp);
    auto* machine = file->addAction(tr("&Machine profile…"), this, &MainWindow::editMachineProfile);
    machine->setObjectName(QStringLiteral("machineAction"));
    machine->setShortcut(QKeySequence(tr("Ctrl+M")));
    tools->addAction(machine);
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);

    auto* run = menuBar()->addMenu(tr("&Run"));
    auto* again = run->addAction(tr("&Fit and plan"), this, &MainWindow::rerun);
    again->setShortcut(QKeySequence(Qt::Key_F5));
    tools->addAction(again);
    auto* cancel = run->addAction(tr("&Cancel"), m_runner, &PipelineRunner::cancel);
    cancel->setShortcut(QKeySequence(Qt::Key_Escape));

    auto* view = menuBar()->addMenu(tr("&View"));
    tools->addSeparator();
    struct LayerAction {
        QString text;
        ToolpathView::Layer layer;
        const char* name;
    };
    const LayerAction layers[] = {{tr("Original G01 path"), ToolpathView::Layer::Original, "layerOriginal"},
                                  {tr("Fitted path"), ToolpathView::Layer::Fitted, "layerFitted"},
                                  {tr("Rapids"), ToolpathView::Layer::Rapids, "layerRapids"},
                                  {tr("Breaking and feature points"), ToolpathView::Layer::Markers, "layerMarkers"}};
    for (const LayerAction& l : layers) {
        auto* a = view->addAction(l.text);
        a->setObjectName(QLatin1String(l.name));
        a->setCheckable(true);
        a->setChecked(true);
        const ToolpathView::Layer layer = l.layer;
        connect(a, &QAction::toggled, this, [this, layer](bool on) { m_view->setLayerVisible(layer, on); });
        tools->addAction(a);
    }
    view->addSeparator();
    tools->addSeparator();
    struct ViewAction {
        QString text;
        ToolpathView::StandardView v;
        const char* key;
    };
    const ViewAction views[] = {{tr("Top"), ToolpathView::StandardView::Top, "Ctrl+1"},
                                {tr("Front"), ToolpathView::StandardView::Front, "Ctrl+2"},
                                {tr("Side"), ToolpathView::StandardView::Side, "Ctrl+3"},
                                {tr("Isometric"), ToolpathView::StandardView::Iso, "Ctrl+4"}};
    for (const ViewAction& v : views) {
        const ToolpathView::StandardView sv = v.v;
        auto* a = view->addAction(v.text, this, [this, sv]() { m_view->setStandardView(sv); });
        a->setShortcut(QKeySequence(QLatin1String(v.key)));
        tools->addAction(a);
    }
    auto* fit = view->addAction(tr("Fit to view"), this, [this]() { m_view->fitToView(); });
    fit->setShortcut(QKeySequence(Qt::Key_F));
    tools->addAction(fit);

    view->addSeparator();
    auto* language = view->addMenu(tr("&Language"));
    auto* group = new QActionGroup(this);
    const QPair<QString, QString> langs[] = {{tr("System"), QString()},
                                             {QStringLiteral("English"), QStringLiteral("en")},
                                             {QStringLiteral("Deutsch"), QStringLiteral("de")},
                                             {QStringLiteral("简体中文"), QStringLiteral("zh_CN")}};
    for (const auto& l : langs) {
        auto* a = language->addAction(l.first);
        a->setCheckable(true);
        a->setChecked(m_settings.language() == l.second);
        group->addAction(a);
        const QString code = l.second;
        connect(a, &QAction::triggered, this, [this, code]() {
            m_settings.setLanguage(code);
            QMessageBox::information(this, tr("Language"), tr("The language changes when SplinePost is started again."));
        });
    }

    auto* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About SplinePost"), this, [this]() {
        QMessageBox::about(this, tr("About SplinePost"),
                           tr("<b>SplinePost %1</b><p>Quadratic B-spline fitting and time-optimal feedrate "
                              "planning for CNC milling programs, after Zhang, Yan, Yuan, Wang and Gao, Sci "
                              "China Inf Sci 2011.</p>").arg(QStringLiteral(SPLINEPOST_VERSION)));
    });
}

void MainWindow::updateRecentMenu()
{
    m_recent->clear();
    for (const QString& path : m_settings.recentFiles())
        m_recent->addAction(QFileInfo(path).fileName(), this, [this, path]() { openFile(path); })->setToolTip(path);
    m_recent->setEnabled(!m_recent->isEmpty());
}

pipeline::PipelineOptions MainWindow::currentOptions() const
{
    pipeline::PipelineOptions o;
    o.machine = m_profile;
    m_fitting->applyTo(o);
    // The window shows the fit a G-code export at the default precision would write.
    o.exportDefaultDecimals = true;
    o.raster.setFeeds(o.machine.maxFeed * util::kSecondsPerMinute);
    return o;
}

void MainWindow::setMachineProfile(const planning::MachineProfile& profile)
{
    m_profile = profile;
    m_fitting->setFromProfile(profile);
    m_settings.setMachineProfileJson(QString::fromStdString(planning::machineProfileToJson(profile)));
}

void MainWindow::openFile(const QString& path)
{
    if (!QFileInfo::exists(path)) {
        QMessageBox::warning(this, tr("Open"), tr("%1 does not exist.").arg(path));
        return;
    }
    m_path = path;
    m_settings.setLastFolder(QFileInfo(path).absolutePath());
    m_settings.addRecentFile(QFileInfo(path).absoluteFilePath());
    updateRecentMenu();
    setWindowTitle(tr("%1 – SplinePost").arg(QFileInfo(path).fileName()));
    if (!mesh::isMeshFile(path.toStdString())) {
        QFile f(path);
        if (f.open(QIODevice::ReadOnly))
            m_program->setProgramText(f.readAll());
    } else {
        m_program->setProgramText(tr("(making the toolpath from the mesh…)"));
    }
    m_outcome.reset();
    m_view->setInspection(nullptr, {}, {});
    m_plots->clear();
    m_fitting->clearStats();
    rerun();
}

void MainWindow::rerun()
{
    if (m_path.isEmpty())
        return;
    m_settings.setTolerance(m_fitting->tolerance());
    m_settings.setFitMethod(m_fitting->methodName());
    m_settings.setCornerBlend(m_fitting->cornerBlend());
    m_settings.setArcs(m_fitting->arcs());
    m_fitting->setRunning(true);
    m_runner->start(m_path, currentOptions());
}

void MainWindow::onFinished(RunOutcomePtr outcome)
{
    m_outcome = std::move(outcome);
    m_fitting->setRunning(false);
    m_fitting->showResult(m_outcome->result);
    if (m_outcome->result.meshRun)
        m_program->setProgramText(QByteArray::fromStdString(m_outcome->result.program.text));
    m_view->setInspection(std::shared_ptr<const pipeline::Inspection>(m_outcome, &m_outcome->inspection),
                          m_outcome->result.path.breakingPoints, m_outcome->result.path.featurePoints);
    m_plots->setOutcome(m_outcome);
    showStatus();
    emit runFinished();
}

void MainWindow::onFailed(const util::Error& error, const QString& path)
{
    m_fitting->setRunning(false);
    if (error.code == util::ErrorCode::BadInput || error.code == util::ErrorCode::InputMissing) {
        delete m_errors;
        m_errors = new InputErrorsDialog(path, error, this);
        connect(m_errors, &InputErrorsDialog::lineActivated, this, [this](int line) { m_program->selectLine(line); });
        m_errors->show();
    } else {
        QMessageBox* box = new QMessageBox(QMessageBox::Warning, tr("SplinePost"), QString::fromStdString(error.message),
                                           QMessageBox::Ok, this);
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->show();
    }
    showStatus();
    emit runFailed();
}

void MainWindow::showStatus()
{
    const QLocale loc;
    if (!m_outcome) {
        m_statusUnits->setText(tr("no program"));
        m_statusSegments->clear();
        m_statusCompression->clear();
        m_statusCycle->clear();
        return;
    }
    const auto& r = m_outcome->result;
    m_statusUnits->setText(r.program.units == gcode::Units::Inch ? tr("program in inch (shown in mm)") : tr("mm"));
    m_statusSegments->setText(tr("%1 G01 segments").arg(loc.toString(static_cast<qulonglong>(r.programStats.g01Segments))));
    const auto& fs = r.path.stats;
    m_statusCompression->setText(fs.splines ? tr("compression %1").arg(loc.toString(static_cast<double>(r.programStats.g01Segments) / static_cast<double>(fs.splines), 'f', 2))
                                            : QString());
    m_statusCycle->setText(tr("cycle time %1 s").arg(loc.toString(pipeline::cycleTime(r), 'f', 2)));
}

void MainWindow::exportDialog()
{
    if (!m_outcome) {
        QMessageBox::information(this, tr("Export"), tr("Open a program first."));
        return;
    }
    ExportDialog dialog(m_outcome, this);
    dialog.exec();
}

void MainWindow::editMachineProfile()
{
    MachineProfileDialog dialog(m_profile, this);
    if (dialog.exec() == QDialog::Accepted) {
        setMachineProfile(dialog.profile());
        rerun();
    }
}

void MainWindow::showEvent(QShowEvent* e)
{
    QMainWindow::showEvent(e);
    if (m_splitterRestored)
        return;
    // The program panel shows a CAM line of 48 characters whole at first (as in "G1 X-123.4567
    // Y-123.4567 Z-12.3456 F12000"), as long as that leaves the views more than half the width;
    // wider or narrower as the user drags it, kept across restarts (longer lines scroll).
    m_splitterRestored = true;
    QSplitter* centre = m_splitters.front();
    if (layout() != nullptr)
        layout()->activate(); // the central splitter's width in the window as shown
    const int total = centre->width() - centre->handleWidth();
    const int programWidth =
        std::min(m_program->fontMetrics().horizontalAdvance(QString(48, QLatin1Char('0'))) + 60, total * 45 / 100);
    if (programWidth > centre->sizes().at(0))
        centre->setSizes({programWidth, total - programWidth});
}

void MainWindow::closeEvent(QCloseEvent* e)
{
    m_settings.setWindowGeometry(saveGeometry());
    m_settings.setWindowState(saveState());
    for (QSplitter* s : m_splitters)
        m_settings.setSplitterState(s->objectName(), s->saveState());
    QMainWindow::closeEvent(e);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e)
{
    if (e->mimeData()->hasUrls())
        e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e)
{
    const auto urls = e->mimeData()->urls();
    if (!urls.isEmpty() && urls.front().isLocalFile())
        openFile(urls.front().toLocalFile());
}

} // namespace sp::ui
