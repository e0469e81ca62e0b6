#include "ui/panels/fitting_panel.h"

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
const char* const kStatKeys[] = {"g01",           "splines",        "pieces",  "compression",
                                 "pieceCompression", "maxDeviation", "featurePoints",
                                 "breakingPoints", "blendedCorners", "arcs", "stops", "cycleTime"};
}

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

    auto* statsBox = new QGroupBox(tr("Statistics"), this);
    auto* statsForm = new QFormLayout(statsBox);
    const QString names[] = {tr("G01 segments"), tr("Splines"), tr("Pieces"), tr("Compression (G01/splines)"),
                             tr("Compression (G01/pieces)"), tr("Max deviation"), tr("Feature points"),
                             tr("Breaking points"), tr("Blended corners"), tr("Arcs"), tr("Stops"), tr("Cycle time")};
    for (int i = 0; i < 12; ++i) {
        auto* value = new QLabel(QStringLiteral("–"), statsBox);
        value->setObjectName(QStringLiteral("stat_") + QLatin1String(kStatKeys[i]));
        value->setTextInteractionFlags(Qt::TextSelectableByMouse);
        statsForm->addRow(names[i], value);
    }
    layout->addWidget(statsBox);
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
    connect(m_run, &QPushButton::clicked, this, &FittingPanel::runRequested);
    connect(m_cancel, &QPushButton::clicked, this, &FittingPanel::cancelRequested);
}

double FittingPanel::tolerance() const { return m_tolerance->value(); }
void FittingPanel::setTolerance(double mm)
{
    const QSignalBlocker block(m_tolerance);
    m_tolerance->setValue(mm);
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

void FittingPanel::setFromProfile(const planning::MachineProfile& profile)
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
    for (const char* k : kStatKeys)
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

void FittingPanel::showResult(const pipeline::PipelineResult& r)
{
    const QLocale loc;
    const auto& s = r.path.stats;
    showLiveStats(s);
    const double g01 = static_cast<double>(r.programStats.g01Segments);
    stat(QStringLiteral("g01"))->setText(loc.toString(static_cast<qulonglong>(r.programStats.g01Segments)));
    stat(QStringLiteral("compression"))->setText(s.splines ? loc.toString(g01 / static_cast<double>(s.splines), 'f', 2) : QStringLiteral("–"));
    stat(QStringLiteral("pieceCompression"))->setText(s.pieces ? loc.toString(g01 / static_cast<double>(s.pieces), 'f', 2) : QStringLiteral("–"));
    stat(QStringLiteral("stops"))->setText(loc.toString(static_cast<qulonglong>(r.plan.stops)));
    stat(QStringLiteral("cycleTime"))->setText(tr("%1 s").arg(loc.toString(pipeline::cycleTime(r), 'f', 2)));
}

} // namespace sp::ui
