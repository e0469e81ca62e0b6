#include "ui/panels/fitting_panel.h"

#include "core/export/dialect.h"

#include "ui/option_ranges.h"
#include "core/util/defaults.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace sp::ui {

namespace {
// The headline: what the export gains. Then the fit in the paper's terms.
const char* const kGainKeys[] = {"exportBlocks", "dpRatio",  "exportBytes",     "cycleTime",
                                 "originalExactStop", "originalBlended", "stops", "maxDeviation"};
const char* const kDetailKeys[] = {"g01",          "splines",        "pieces",         "compression",
                                   "pieceCompression", "featurePoints", "breakingPoints", "blendedCorners",
                                   "arcs"};
} // namespace

FittingPanel::FittingPanel(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("fittingPanel"));
    auto* layout = new QVBoxLayout(this);

    auto* settings = new QGroupBox(tr("Fitting"), this);
    auto* form = new QFormLayout(settings);
    m_tolerance = new QDoubleSpinBox(settings);
    m_tolerance->setObjectName(QStringLiteral("toleranceSpin"));
    m_tolerance->setDecimals(4);
    setOptionRange(m_tolerance, "tolerance");
    m_tolerance->setSingleStep(0.001);
    m_tolerance->setSuffix(tr(" mm"));
    m_tolerance->setValue(util::kDefaultTolerance);
    m_tolerance->setToolTip(tr("Two-sided fitting tolerance: the fitted path stays this close to the program's polyline, and the polyline to it."));
    form->addRow(tr("Tolerance"), m_tolerance);
    m_alpha = new QDoubleSpinBox(settings);
    m_alpha->setObjectName(QStringLiteral("alphaSpin"));
    setOptionRange(m_alpha, "alpha");
    m_alpha->setValue(util::kDefaultAlpha);
    m_alpha->setToolTip(tr("Curvature breaking coefficient α of eq. (2): κ > α·amax/F² breaks the path."));
    form->addRow(tr("α (curvature breaks)"), m_alpha);
    m_breakLength = new QDoubleSpinBox(settings);
    m_breakLength->setObjectName(QStringLiteral("breakLengthSpin"));
    setOptionRange(m_breakLength, "break-length");
    m_breakLength->setValue(util::kDefaultBreakLength);
    m_breakLength->setSuffix(tr(" mm"));
    m_breakLength->setToolTip(tr("G01 segments longer than this stay lines."));
    form->addRow(tr("Break length"), m_breakLength);
    m_method = new QComboBox(settings);
    m_method->setObjectName(QStringLiteral("methodCombo"));
    m_method->addItem(tr("Least-squares span chain"), QStringLiteral("approximate"));
    m_method->addItem(tr("Paper (feature points, interpolation)"), QStringLiteral("paper"));
    form->addRow(tr("Method"), m_method);
    m_cornerBlend = new QCheckBox(tr("Blend corners"), settings);
    m_cornerBlend->setObjectName(QStringLiteral("cornerBlendCheck"));
    m_cornerBlend->setChecked(true);
    m_cornerBlend->setToolTip(tr("Replace corners by blends within the tolerance, so the tool slows down there instead of stopping. Off: stop at every corner, as the paper does (shorter programs)."));
    form->addRow(QString(), m_cornerBlend);
    m_arcs = new QCheckBox(tr("Arcs for flat contours"), settings);
    m_arcs->setObjectName(QStringLiteral("arcsCheck"));
    m_arcs->setChecked(true);
    m_arcs->setToolTip(tr("Fit runs at constant Z by arcs and lines too (G2/G3), where they need fewer blocks than splines and their stops cost little time."));
    form->addRow(QString(), m_arcs);
    m_format = new QComboBox(settings);
    m_format->setObjectName(QStringLiteral("exportFormatCombo"));
    // Every dialect of the export, from its entry (labels translated where the .ts has them).
    for (const exporting::Dialect& d : exporting::dialects())
        m_format->addItem(tr(d.label), QString::fromLatin1(d.name));
    m_format->setToolTip(tr("The G-code the statistics describe: where the fit would cost more blocks than the program's own lines in this format, the export keeps the lines, and the plan is made of what is written."));
    form->addRow(tr("Export as"), m_format);
    layout->addWidget(settings);

    auto* buttons = new QHBoxLayout;
    m_run = new QPushButton(tr("Fit and plan"), this);
    m_run->setObjectName(QStringLiteral("runButton"));
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setObjectName(QStringLiteral("cancelButton"));
    m_cancel->setEnabled(false);
    buttons->addWidget(m_run);
    buttons->addWidget(m_cancel);
    layout->addLayout(buttons);
    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("progressBar"));
    m_progress->setRange(0, 1000);
    m_progress->setValue(0);
    m_progress->setTextVisible(false);
    layout->addWidget(m_progress);
    m_stage = new QLabel(this);
    m_stage->setObjectName(QStringLiteral("stageLabel"));
    layout->addWidget(m_stage);

    buildStatistics(layout);
    layout->addStretch(1);

    // A changed setting re-runs after a short pause, so the statistics follow the spin box.
    m_debounce.setSingleShot(true);
    m_debounce.setInterval(400);
    connect(&m_debounce, &QTimer::timeout, this, &FittingPanel::runRequested);
    auto changed = [this]() { m_debounce.start(); };
    connect(m_tolerance, qOverload<double>(&QDoubleSpinBox::valueChanged), this, changed);
    connect(m_alpha, qOverload<double>(&QDoubleSpinBox::valueChanged), this, changed);
    connect(m_breakLength, qOverload<double>(&QDoubleSpinBox::valueChanged), this, changed);
    connect(m_method, qOverload<int>(&QComboBox::currentIndexChanged), this, changed);
    connect(m_cornerBlend, &QCheckBox::toggled, this, changed);
    connect(m_arcs, &QCheckBox::toggled, this, changed);
    connect(m_format, qOverload<int>(&QComboBox::currentIndexChanged), this, changed);
    connect(m_run, &QPushButton::clicked, this, &FittingPanel::runRequested);
    connect(m_cancel, &QPushButton::clicked, this, &FittingPanel::cancelRequested);
}

double FittingPanel::tolerance() const { return m_tolerance->value(); }
void FittingPanel::setTolerance(double mm)
{
    const QSignalBlocker block(m_tolerance);
    m_tolerance->setValue(mm);
}
QString FittingPanel::exportFormatName() const { return m_format->currentData().toString(); }
pipeline::OutputFormat FittingPanel::exportFormat() const
{
    pipeline::OutputFormat f = pipeline::OutputFormat::Fanuc;
    pipeline::parseOutputFormat(exportFormatName().toStdString(), f);
    return f;
}
void FittingPanel::setExportFormat(const QString& name)
{
    const QSignalBlocker block(m_format);
    const int i = m_format->findData(name);
    m_format->setCurrentIndex(i >= 0 ? i : 0);
}
QString FittingPanel::methodName() const { return m_method->currentData().toString(); }
bool FittingPanel::cornerBlend() const { return m_cornerBlend->isChecked(); }
bool FittingPanel::arcs() const { return m_arcs->isChecked(); }
void FittingPanel::setChoices(const QString& method, bool cornerBlend, bool arcs)
{
    const QSignalBlocker a(m_method), b(m_cornerBlend), c(m_arcs);
    const int i = m_method->findData(method);
    m_method->setCurrentIndex(i >= 0 ? i : 0);
    m_cornerBlend->setChecked(cornerBlend);
    m_arcs->setChecked(arcs);
}
double FittingPanel::alpha() const { return m_alpha->value(); }
double FittingPanel::breakLength() const { return m_breakLength->value(); }
fitting::FitMethod FittingPanel::method() const
{
    return m_method->currentData().toString() == QLatin1String("paper") ? fitting::FitMethod::Paper
                                                                        : fitting::FitMethod::Approximate;
}

void FittingPanel::applyTo(pipeline::PipelineOptions& options) const
{
    options.tolerance = tolerance();
    options.fitMethod = method();
    options.cornerBlend = m_cornerBlend->isChecked();
    options.arcs = m_arcs->isChecked();
    options.machine.alpha = alpha();
    options.machine.breakLength = breakLength();
}

void FittingPanel::setFromProfile(const machine::MachineProfile& profile)
{
    const QSignalBlocker a(m_alpha), b(m_breakLength);
    m_alpha->setValue(profile.alpha);
    m_breakLength->setValue(profile.breakLength);
}

void FittingPanel::setRunning(bool running)
{
    m_cancel->setEnabled(running);
    if (!running) {
        m_progress->setValue(m_progress->maximum());
        m_stage->clear();
    } else {
        m_progress->setValue(0);
    }
}

void FittingPanel::showProgress(const QString& stage, double fraction)
{
    static const QHash<QString, QString> names = {
        {QStringLiteral("read"), tr("Reading")},       {QStringLiteral("toolpath"), tr("Drop-cutter toolpath")},
        {QStringLiteral("fit"), tr("Fitting")},        {QStringLiteral("plan"), tr("Planning")},
        {QStringLiteral("inspect"), tr("Sampling for the views")}};
    m_stage->setText(names.value(stage, stage));
    m_progress->setValue(static_cast<int>(fraction * 1000.0));
}

void FittingPanel::buildStatistics(QVBoxLayout* layout)
{
    auto* gains = new QGroupBox(tr("What the export gains"), this);
    gains->setObjectName(QStringLiteral("gainsBox"));
    auto* gainsForm = new QFormLayout(gains);
    const QString gainNames[] = {tr("Blocks"), tr("vs Douglas–Peucker"), tr("Bytes"), tr("Cycle time"),
                                 tr("Original, exact stop (G61)"), tr("Original, blended (G64 P)"), tr("Stops"),
                                 tr("Max deviation")};
    const QString gainTips[] = {
        tr("Motion blocks the export writes, and how many times fewer than the program has."),
        tr("How many times fewer blocks than a Douglas–Peucker polyline of the same runs within the same tolerance (the usual G1 compressor)."),
        tr("Size of the export against the program."),
        tr("Planned cycle time of the export, with the machine profile's bounds, dwells included."),
        tr("The program as written, planned by the same planner stopping at every corner (G61): its cycle time and stops, and the export's time as a fraction of it."),
        tr("The program as written, planned by the same planner with its corners blended within the corner tolerance (G64 P): its cycle time and stops, and the export's time as a fraction of it."),
        tr("Places where the planned speed of the export falls to zero."),
        tr("Largest measured distance between the fitted path and the program's polyline, both ways.")};
    for (int i = 0; i < 8; ++i)
        addStat(gainsForm, kGainKeys[i], gainNames[i], gainTips[i]);
    layout->addWidget(gains);

    auto* details = new QGroupBox(tr("The fit in detail"), this);
    details->setObjectName(QStringLiteral("detailsBox"));
    auto* detailsForm = new QFormLayout(details);
    const QString detailNames[] = {tr("G01 segments"), tr("Splines"), tr("Pieces"), tr("Compression (G01/splines)"),
                                   tr("Compression (G01/pieces)"), tr("Feature points"), tr("Breaking points"),
                                   tr("Blended corners"), tr("Arcs")};
    const QString detailTips[] = {
        tr("Moving G1 blocks of the program."),
        tr("Quadratic B-splines of the fit. Runs joined by blends make one spline however long."),
        tr("Quadratic spans of all splines, blends included."),
        tr("The paper's compression ratio: G01 segments per spline. A spline chained through blended corners counts once, so this says little about the export; see Blocks above."),
        tr("G01 segments per quadratic span. Below 1 where blends add spans at the corners."),
        tr("Points the splines pass through (paper §3.2)."),
        tr("Interior points where a run is split: by distance, by curvature (eq. 2), or to keep the tolerance."),
        tr("Corners replaced by a tangent blend within the corner tolerance."),
        tr("Circular arcs fitted to flat runs.")};
    for (int i = 0; i < 9; ++i)
        addStat(detailsForm, kDetailKeys[i], detailNames[i], detailTips[i]);
    layout->addWidget(details);
}

void FittingPanel::addStat(QFormLayout* form, const char* key, const QString& name, const QString& tip)
{
    auto* value = new QLabel(QStringLiteral("–"), form->parentWidget());
    value->setObjectName(QStringLiteral("stat_") + QLatin1String(key));
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    value->setToolTip(tip);
    auto* label = new QLabel(name, form->parentWidget());
    label->setObjectName(QStringLiteral("statName_") + QLatin1String(key));
    label->setToolTip(tip);
    form->addRow(label, value);
}

QLabel* FittingPanel::stat(const QString& key) const
{
    return findChild<QLabel*>(QStringLiteral("stat_") + key);
}

QString FittingPanel::statText(const QString& key) const
{
    const QLabel* l = stat(key);
    return l ? l->text() : QString();
}

void FittingPanel::clearStats()
{
    for (const char* k : kGainKeys)
        stat(QLatin1String(k))->setText(QStringLiteral("–"));
    for (const char* k : kDetailKeys)
        stat(QLatin1String(k))->setText(QStringLiteral("–"));
}

void FittingPanel::showLiveStats(const fitting::FitStats& s)
{
    const QLocale loc;
    stat(QStringLiteral("splines"))->setText(loc.toString(static_cast<qulonglong>(s.splines)));
    stat(QStringLiteral("pieces"))->setText(loc.toString(static_cast<qulonglong>(s.pieces)));
    const double segments = static_cast<double>(s.points > s.runs ? s.points - s.runs : 0);
    if (s.splines > 0)
        stat(QStringLiteral("compression"))->setText(loc.toString(segments / static_cast<double>(s.splines), 'f', 2));
    if (s.pieces > 0)
        stat(QStringLiteral("pieceCompression"))->setText(loc.toString(segments / static_cast<double>(s.pieces), 'f', 2));
    stat(QStringLiteral("maxDeviation"))->setText(tr("%1 mm").arg(loc.toString(s.maxDeviation, 'f', 4)));
    stat(QStringLiteral("featurePoints"))->setText(loc.toString(static_cast<qulonglong>(s.featurePoints)));
    stat(QStringLiteral("breakingPoints"))->setText(loc.toString(static_cast<qulonglong>(s.breakingPoints)));
    stat(QStringLiteral("blendedCorners"))->setText(loc.toString(static_cast<qulonglong>(s.blendedCorners)));
    stat(QStringLiteral("arcs"))->setText(loc.toString(static_cast<qulonglong>(s.arcs)));
}

void FittingPanel::showResult(const RunOutcome& outcome)
{
    const QLocale loc;
    const pipeline::PipelineResult& r = outcome.result;
    const auto& s = r.path.stats;
    showLiveStats(s);
    auto count = [&](std::size_t n) { return loc.toString(static_cast<qulonglong>(n)); };
    auto times = [&](double x) { return x > 0.0 ? tr("%1×").arg(loc.toString(x, 'f', 2)) : QStringLiteral("–"); };
    const double g01 = static_cast<double>(r.programStats.g01Segments);
    stat(QStringLiteral("g01"))->setText(count(r.programStats.g01Segments));
    stat(QStringLiteral("compression"))->setText(s.splines ? loc.toString(g01 / static_cast<double>(s.splines), 'f', 2) : QStringLiteral("–"));
    stat(QStringLiteral("pieceCompression"))->setText(s.pieces ? loc.toString(g01 / static_cast<double>(s.pieces), 'f', 2) : QStringLiteral("–"));

    const pipeline::Compression c = pipeline::compression(r, outcome.rendered.blocks, outcome.rendered.text.size());
    stat(QStringLiteral("exportBlocks"))->setText(tr("%1 of %2 (%3)").arg(count(c.outputBlocks), count(c.inputBlocks), times(c.blockRatio())));
    stat(QStringLiteral("dpRatio"))->setText(tr("%1 (%2 blocks)").arg(times(c.blockRatioVsDp()), count(c.douglasPeuckerBlocks)));
    stat(QStringLiteral("exportBytes"))->setText(tr("%1 of %2 (%3)").arg(count(c.outputBytes), count(c.inputBytes), times(c.byteRatio())));
    const double cycle = pipeline::cycleTime(r);
    stat(QStringLiteral("cycleTime"))->setText(tr("%1 s").arg(loc.toString(cycle, 'f', 2)));
    stat(QStringLiteral("stops"))->setText(count(r.plan.stops));
    for (const char* key : {"originalExactStop", "originalBlended"}) {
        stat(QLatin1String(key))->setText(tr("planning…"));
        stat(QLatin1String(key))->setToolTip(findChild<QLabel*>(QStringLiteral("statName_") + QLatin1String(key))->toolTip());
    }
    if (r.original)
        showOriginal(*r.original, cycle);
}

void FittingPanel::showOriginal(const pipeline::OriginalPlans& o, double cycle)
{
    const QLocale loc;
    auto original = [&](const char* key, double t, std::size_t stops) {
        // The export's time against it: −40% is 40% shorter.
        const QString change = t > 0.0 ? loc.toString(100.0 * (cycle - t) / t, 'f', 1) : QStringLiteral("–");
        QLabel* l = stat(QLatin1String(key));
        l->setText(tr("%1 s (export %2%)").arg(loc.toString(t, 'f', 2), change));
        l->setToolTip(tr("%1 stops. %2").arg(loc.toString(static_cast<qulonglong>(stops)),
                                             findChild<QLabel*>(QStringLiteral("statName_") + QLatin1String(key))->toolTip()));
    };
    original("originalExactStop", o.exactStopCycle, o.exactStopStops);
    original("originalBlended", o.blendedCycle, o.blendedStops);
    findChild<QLabel*>(QStringLiteral("statName_originalBlended"))
        ->setText(tr("Original, blended (G64 P%1)").arg(loc.toString(o.cornerTolerance, 'g', 4)));
}

} // namespace sp::ui
