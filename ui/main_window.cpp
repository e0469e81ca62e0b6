#include "ui/main_window.h"

#include "core/gcode/tool_table.h"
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
#include <QResizeEvent>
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
#include <QInputDialog>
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
        auto p = machine::parseMachineProfile(json.toStdString(), "settings");
        if (p)
            m_profile = *p;
    }

    m_runner = new PipelineRunner(this);
    m_program = new ProgramView(this);
    m_view = new ToolpathView(this);
    m_plots = new PlotsPanel(this);
    if (const int span = m_settings.plotSpan(); span >= 0 && span <= static_cast<int>(PlotsPanel::Span::Whole))
        m_plots->setSpan(static_cast<PlotsPanel::Span>(span));
    m_plots->setAgainstTime(m_settings.plotAgainstTime());
    connect(m_plots, &PlotsPanel::viewChanged, this, [this]() {
        m_settings.setPlotSpan(static_cast<int>(m_plots->span()));
        m_settings.setPlotAgainstTime(m_plots->againstTime());
    });
    m_fitting = new FittingPanel(this);
    m_fitting->setFromProfile(m_profile);
    m_fitting->setTolerance(m_settings.tolerance());
    m_fitting->setChoices(m_settings.fitMethod(), m_settings.cornerBlend(), m_settings.arcs());
    m_fitting->setExportFormat(m_settings.exportFormat());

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
    connect(centre, &QSplitter::splitterMoved, this, [this] { m_splitterRestored = true; });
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
    connect(m_runner, &PipelineRunner::originalReady, this, [this](OriginalOutcomePtr original, RunOutcomePtr of) {
        if (of != m_outcome)
            return;
        m_original = std::move(original);
        m_fitting->showOriginal(m_original->plans, pipeline::cycleTime(m_outcome->result));
        m_plots->setOriginal(m_original);
        emit originalPlanned();
    });
    connect(m_runner, &PipelineRunner::cancelled, this, [this]() {
        m_fitting->setRunning(false);
        statusBar()->showMessage(tr("Cancelled"), 5000);
    });
    connect(m_program, &ProgramView::lineSelected, this, &MainWindow::selectLine);
    connect(m_view, &ToolpathView::linePicked, this, [this](std::uint32_t line) { selectLine(static_cast<int>(line)); });
    connect(m_plots, &PlotsPanel::arcLengthClicked, this, [this](double s) {
        if (m_outcome && !m_outcome->inspection.fitted.points.empty())
            selectPlace(pipeline::nearestByArcLength(m_outcome->inspection.fitted, s));
    });
    connect(m_plots, &PlotsPanel::timeClicked, this, [this](double t) {
        if (m_outcome && !m_outcome->inspection.fitted.points.empty())
            selectPlace(pipeline::nearestByTime(m_outcome->inspection.fitted, t));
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
    file->addAction(tr("&Tool table…"), this, &MainWindow::openToolTable)->setObjectName(QStringLiteral("toolTableAction"));
    auto* keep = file->addAction(tr("&Keep cutter compensation for the controller"));
    keep->setObjectName(QStringLiteral("keepCompensationAction"));
    keep->setCheckable(true);
    keep->setToolTip(tr("G41/G42 moves read as programmed and written as read, never fitted"));
    connect(keep, &QAction::toggled, this, [this](bool on) {
        m_keepCompensation = on;
        rerun();
    });
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);

    auto* run = menuBar()->addMenu(tr("&Run"));
    auto* again = run->addAction(tr("&Fit and plan"), this, &MainWindow::rerun);
    again->setShortcut(QKeySequence(Qt::Key_F5));
    tools->addAction(again);
    auto* cancel = run->addAction(tr("&Cancel"), m_runner, &PipelineRunner::cancel);
    cancel->setShortcut(QKeySequence(Qt::Key_Escape));

    auto* view = menuBar()->addMenu(tr("&View"));
    buildViewMenu(view, tools);
    buildGoMenu();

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

void MainWindow::buildViewMenu(QMenu* view, QToolBar* tools)
{
    tools->addSeparator();
    struct LayerAction {
        QString text;
        ToolpathView::Layer layer;
        const char* name;
    };
    const LayerAction layers[] = {{tr("Original G01 path"), ToolpathView::Layer::Original, "layerOriginal"},
                                  {tr("Fitted path"), ToolpathView::Layer::Fitted, "layerFitted"},
                                  {tr("Rapids"), ToolpathView::Layer::Rapids, "layerRapids"},
                                  {tr("Stops"), ToolpathView::Layer::Stops, "layerStops"},
                                  {tr("Breaking and feature points"), ToolpathView::Layer::Markers, "layerMarkers"}};
    for (const LayerAction& l : layers) {
        auto* a = view->addAction(l.text);
        a->setObjectName(QLatin1String(l.name));
        a->setCheckable(true);
        const ToolpathView::Layer layer = l.layer;
        const bool rapids = layer == ToolpathView::Layer::Rapids;
        a->setChecked(rapids ? m_settings.rapidsShown() : m_view->layerVisible(layer));
        m_view->setLayerVisible(layer, a->isChecked());
        connect(a, &QAction::toggled, this, [this, layer, rapids](bool on) {
            m_view->setLayerVisible(layer, on);
            if (rapids)
                m_settings.setRapidsShown(on);
        });
        tools->addAction(a);
    }
    view->addSeparator();
    auto* colour = view->addMenu(tr("&Colour the fitted path by"));
    auto* colours = new QActionGroup(this);
    struct ColourAction {
        QString text;
        ToolpathView::ColourMode mode;
        const char* name;
        const char* key;
    };
    const ColourAction modes[] = {{tr("Planned speed"), ToolpathView::ColourMode::Speed, "colourBySpeed", "speed"},
                                  {tr("Element type"), ToolpathView::ColourMode::Element, "colourByElement", "element"},
                                  {tr("Deviation from the program"), ToolpathView::ColourMode::Deviation, "colourByDeviation", "deviation"}};
    for (const ColourAction& c : modes) {
        auto* a = colour->addAction(c.text);
        a->setObjectName(QLatin1String(c.name));
        a->setCheckable(true);
        colours->addAction(a);
        const ToolpathView::ColourMode mode = c.mode;
        const QString key = QLatin1String(c.key);
        if (m_settings.colourMode() == key) {
            a->setChecked(true);
            m_view->setColourMode(mode);
        }
        connect(a, &QAction::triggered, this, [this, mode, key]() {
            m_view->setColourMode(mode);
            m_settings.setColourMode(key);
        });
    }
    if (colours->checkedAction() == nullptr)
        colours->actions().front()->setChecked(true);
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
}

void MainWindow::buildGoMenu()
{
    auto* menu = menuBar()->addMenu(tr("&Go"));
    struct GoAction {
        QString text;
        Go where;
        const char* name;
        QKeySequence key;
    };
    const GoAction actions[] = {{tr("&Next stop"), Go::NextStop, "nextStopAction", QKeySequence(Qt::Key_F6)},
                                {tr("&Previous stop"), Go::PreviousStop, "previousStopAction", QKeySequence(Qt::SHIFT + Qt::Key_F6)},
                                {tr("Next cutting &run"), Go::NextRun, "nextRunAction", QKeySequence(Qt::Key_F7)},
                                {tr("Previous cutting r&un"), Go::PreviousRun, "previousRunAction", QKeySequence(Qt::SHIFT + Qt::Key_F7)},
                                {tr("The &slowest place"), Go::Slowest, "slowestAction", QKeySequence(Qt::Key_F8)}};
    for (const GoAction& g : actions) {
        const Go where = g.where;
        auto* a = menu->addAction(g.text, this, [this, where]() {
            if (!go(where))
                statusBar()->showMessage(tr("There is no such place."), 3000);
        });
        a->setObjectName(QLatin1String(g.name));
        a->setShortcut(g.key);
    }
}

std::size_t MainWindow::placeOfLine(std::uint32_t line) const
{
    constexpr std::size_t none = static_cast<std::size_t>(-1);
    if (!m_outcome)
        return none;
    const auto& o = m_outcome->inspection.original;
    const auto& f = m_outcome->inspection.fitted;
    // The line's move on the program's polyline (its middle vertex)...
    std::vector<std::size_t> own;
    for (std::size_t i = 0; i < o.line.size(); ++i)
        if (o.line[i] == line && o.kind[i] != pipeline::ToolpathSamples::StripStart)
            own.push_back(i);
    // ...and the fitted vertex nearest it among those standing for lines near it (a span
    // stands for several moves, so not every line has a vertex of its own).
    constexpr std::uint32_t kNear = 64;
    std::size_t best = none;
    double bestDistance = 0.0;
    for (std::size_t i = 0; i < f.line.size(); ++i) {
        const std::uint32_t l = f.line[i];
        if (own.empty() ? l < line : (l + kNear < line || l > line + kNear))
            continue;
        const double d = own.empty() ? static_cast<double>(l - line) : (f.points[i] - o.points[own[own.size() / 2]]).norm();
        if (best == none || d < bestDistance)
            best = i, bestDistance = d;
    }
    return best;
}

void MainWindow::showPlace(std::size_t i)
{
    const auto& f = m_outcome->inspection.fitted;
    m_selected = i;
    m_selectedS = f.s[i];
    m_view->showMarker(f.points[i]);
    m_plots->centreOn(i);
}

void MainWindow::selectPlace(std::size_t i)
{
    if (!m_outcome || i >= m_outcome->inspection.fitted.points.size())
        return;
    const std::uint32_t line = m_outcome->inspection.fitted.line[i];
    m_program->selectLine(static_cast<int>(line));
    m_view->highlightLine(line);
    showPlace(i);
}

void MainWindow::selectLine(int line)
{
    m_program->selectLine(line);
    m_view->highlightLine(static_cast<std::uint32_t>(line));
    if (const std::size_t i = placeOfLine(static_cast<std::uint32_t>(line)); i != static_cast<std::size_t>(-1))
        showPlace(i);
}

bool MainWindow::go(Go where)
{
    if (!m_outcome || m_outcome->inspection.fitted.points.empty())
        return false;
    const auto& in = m_outcome->inspection;
    const bool none = m_selected == static_cast<std::size_t>(-1);
    const std::vector<std::size_t>& marks = where == Go::NextStop || where == Go::PreviousStop ? in.stops : in.runStarts;
    std::size_t target = static_cast<std::size_t>(-1);
    switch (where) {
    case Go::NextStop:
    case Go::NextRun: {
        const auto it = none ? marks.begin() : std::upper_bound(marks.begin(), marks.end(), m_selected);
        if (it != marks.end())
            target = *it;
        break;
    }
    case Go::PreviousStop:
    case Go::PreviousRun: {
        const auto it = none ? marks.begin() : std::lower_bound(marks.begin(), marks.end(), m_selected);
        if (it != marks.begin())
            target = *(it - 1);
        break;
    }
    case Go::Slowest:
        target = in.slowest;
        break;
    }
    if (target >= in.fitted.points.size())
        return false;
    selectPlace(target);
    return true;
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
    o.tools = m_tools;
    o.keepCompensation = m_keepCompensation;
    m_fitting->applyTo(o);
    o.raster.setFeeds(o.machine.maxFeed * util::kSecondsPerMinute);
    // The window shows what an export in the chosen format at the default precision writes,
    // planned as written (the runner plans the original program beside it afterwards).
    return pipeline::optionsForExport(o, m_fitting->exportFormat(), -1);
}

void MainWindow::setMachineProfile(const machine::MachineProfile& profile)
{
    m_profile = profile;
    m_fitting->setFromProfile(profile);
    m_settings.setMachineProfileJson(QString::fromStdString(machine::machineProfileToJson(profile)));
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
    m_selected = static_cast<std::size_t>(-1);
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
    m_settings.setExportFormat(m_fitting->exportFormatName());
    m_fitting->setRunning(true);
    m_runner->start(m_path, currentOptions(), m_fitting->exportFormat());
}

void MainWindow::onFinished(RunOutcomePtr outcome)
{
    m_outcome = std::move(outcome);
    m_original.reset();
    m_fitting->setRunning(false);
    m_fitting->showResult(*m_outcome);
    if (m_outcome->result.meshRun)
        m_program->setProgramText(QByteArray::fromStdString(m_outcome->result.program.text));
    m_view->setInspection(std::shared_ptr<const pipeline::Inspection>(m_outcome, &m_outcome->inspection),
                          m_outcome->result.path.breakingPoints, m_outcome->result.path.featurePoints);
    m_view->setTolerance(m_outcome->options.tolerance);
    if (m_cameraPath != m_path) {
        m_cameraPath = m_path;
        m_view->resetCamera();
        m_selected = static_cast<std::size_t>(-1);
    }
    m_plots->setOutcome(m_outcome);
    // A re-run keeps the selected place (found again by its arc length).
    if (m_selected != static_cast<std::size_t>(-1) && !m_outcome->inspection.fitted.points.empty())
        selectPlace(pipeline::nearestByArcLength(m_outcome->inspection.fitted, m_selectedS));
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
    std::string reason;
    for (const auto& d : error.diagnostics)
        reason += d.format() + "\n";
    if (error.diagnostics.size() != 1)
        reason += error.message + "\n";
    emit runFailed(QString::fromStdString(reason));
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
    const pipeline::Compression c = pipeline::compression(r, m_outcome->rendered.blocks, m_outcome->rendered.text.size());
    m_statusCompression->setText(tr("%1 export: %2 blocks (%3× fewer)")
                                     .arg(QLatin1String(pipeline::outputFormatName(m_outcome->format)))
                                     .arg(loc.toString(static_cast<qulonglong>(c.outputBlocks)))
                                     .arg(loc.toString(c.blockRatio(), 'f', 2)));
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

// A LinuxCNC tool table: with it, G41/G42 moves are read as LinuxCNC compensates them.
void MainWindow::openToolTable()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open tool table"), QString(),
                                                      tr("Tool tables (*.tbl);;All files (*)"));
    if (path.isEmpty())
        return;
    bool ok = false;
    const QString units = QInputDialog::getItem(this, tr("Tool table"), tr("Units of its diameters:"),
                                                {QStringLiteral("mm"), QStringLiteral("inch")}, 0, false, &ok);
    if (!ok)
        return;
    auto table = gcode::readToolTable(path.toStdString(), units == QLatin1String("inch") ? util::kMmPerInch : 1.0);
    if (!table) {
        const auto& e = table.error();
        QMessageBox::warning(this, tr("Tool table"),
                             QString::fromStdString(e.diagnostics.empty() ? e.message : e.diagnostics.front().format()));
        return;
    }
    m_tools = std::move(table).value();
    rerun();
}

void MainWindow::showEvent(QShowEvent* e)
{
    QMainWindow::showEvent(e);
    fitProgramPanel();
}

void MainWindow::resizeEvent(QResizeEvent* e)
{
    QMainWindow::resizeEvent(e);
    // The window may get its size only after it is shown (a window manager, or a screen smaller
    // than the window asked for): the panel is fitted again until the user drags it.
    if (isVisible())
        fitProgramPanel();
}

// The program panel shows a CAM line of 48 characters whole at first (as in "G1 X-123.4567
// Y-123.4567 Z-12.3456 F12000"), as long as that leaves the views more than half the width;
// wider or narrower as the user drags it, kept across restarts (longer lines scroll).
void MainWindow::fitProgramPanel()
{
    if (m_splitterRestored)
        return;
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
