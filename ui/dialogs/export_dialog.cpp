#include "ui/dialogs/export_dialog.h"

#include "core/export/dialect.h"

#include "core/util/file_io.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QtConcurrent>

namespace sp::ui {

namespace {
// How long waitForSummary() waits for a finished render to be delivered [ms].
constexpr qint64 kSummaryWaitMs = 30000;
} // namespace

ExportDialog::Rendered ExportDialog::render(const RunOutcome& outcome, pipeline::OutputFormat format, int precision)
{
    Rendered r;
    pipeline::PipelineOptions options = pipeline::optionsForExport(outcome.options, format, precision);
    options.planOriginal = false; // the window has planned it already; the summary does not show it
    r.inputBlocks = outcome.result.programStats.motionBlocks;
    r.inputBytes = outcome.result.program.text.size();
    auto run = pipeline::runPipelineOnProgram(outcome.result.program, options);
    if (!run) {
        r.error = QString::fromStdString(run.error().message);
        return r;
    }
    r.output = pipeline::renderOutput(*run, options, format, precision);
    r.cycleTime = pipeline::cycleTime(*run);
    return r;
}

ExportDialog::ExportDialog(RunOutcomePtr outcome, QWidget* parent) : QDialog(parent), m_outcome(std::move(outcome))
{
    setObjectName(QStringLiteral("exportDialog"));
    setWindowTitle(tr("Export"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    m_format = new QComboBox(this);
    m_format->setObjectName(QStringLiteral("formatCombo"));
    for (const exporting::Dialect& d : exporting::dialects())
        m_format->addItem(tr(d.label), static_cast<int>(pipeline::formatOf(d.id)));
    m_format->addItem(tr("Path JSON with the plan"), static_cast<int>(pipeline::OutputFormat::Json));
    m_format->addItem(tr("Setpoint stream (CSV)"), static_cast<int>(pipeline::OutputFormat::Setpoints));
    form->addRow(tr("Format"), m_format);
    m_precision = new QSpinBox(this);
    m_precision->setObjectName(QStringLiteral("precisionSpin"));
    m_precision->setRange(-1, 9);
    m_precision->setValue(-1);
    m_precision->setSpecialValueText(tr("default (4 in mm, 5 in inch; the program's own up to 6)"));
    form->addRow(tr("Decimals"), m_precision);
    layout->addLayout(form);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("exportSummary"));
    m_summary->setWordWrap(true);
    m_summary->setMinimumWidth(380);
    layout->addWidget(m_summary);
    auto* box = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    m_save = box->addButton(tr("Export…"), QDialogButtonBox::AcceptRole);
    m_save->setObjectName(QStringLiteral("exportButton"));
    layout->addWidget(box);

    connect(box, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_save, &QPushButton::clicked, this, [this]() {
        const QFileInfo in(m_outcome->inputPath);
        const auto fmt = static_cast<pipeline::OutputFormat>(m_format->currentData().toInt());
        const QString suffix = QLatin1String(pipeline::outputSuffix(fmt));
        const QString path = QFileDialog::getSaveFileName(this, tr("Export"), in.absolutePath() + QLatin1Char('/') + in.completeBaseName() + suffix);
        if (path.isEmpty())
            return;
        QString error;
        if (!writeTo(path, &error)) {
            QMessageBox::warning(this, tr("Export"), error);
            return;
        }
        accept();
    });
    connect(m_format, qOverload<int>(&QComboBox::currentIndexChanged), this, &ExportDialog::recompute);
    connect(m_precision, qOverload<int>(&QSpinBox::valueChanged), this, &ExportDialog::recompute);
    connect(&m_watcher, &QFutureWatcher<Rendered>::finished, this, [this]() {
        m_rendered = std::make_shared<Rendered>(m_watcher.result());
        if (m_pending) {
            m_pending = false;
            recompute();
            return;
        }
        showSummary();
    });
    recompute();
}

ExportDialog::~ExportDialog() { m_watcher.waitForFinished(); }

void ExportDialog::setFormat(pipeline::OutputFormat format)
{
    m_format->setCurrentIndex(m_format->findData(static_cast<int>(format)));
}

void ExportDialog::setPrecision(int decimals) { m_precision->setValue(decimals); }

void ExportDialog::recompute()
{
    if (m_watcher.isRunning()) {
        m_pending = true;
        return;
    }
    m_rendered.reset();
    m_save->setEnabled(false);
    m_summary->setText(tr("Computing what the export writes…"));
    const RunOutcomePtr outcome = m_outcome;
    const auto fmt = static_cast<pipeline::OutputFormat>(m_format->currentData().toInt());
    const int precision = m_precision->value();
    m_watcher.setFuture(QtConcurrent::run([outcome, fmt, precision]() { return render(*outcome, fmt, precision); }));
}

bool ExportDialog::waitForSummary()
{
    // The watcher's finished signal arrives through the event loop some time after the render
    // has finished (on a loaded machine, after more than one round of events): wait for it,
    // not just for the render.
    QElapsedTimer waited;
    waited.start();
    while (m_watcher.isRunning() || m_pending || !m_rendered) {
        m_watcher.waitForFinished();
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
        if (!m_watcher.isRunning() && !m_pending && !m_rendered && waited.elapsed() > kSummaryWaitMs)
            return false;
    }
    return m_rendered && m_rendered->error.isEmpty();
}

QString ExportDialog::summaryText() const { return m_summary->text(); }

void ExportDialog::showSummary()
{
    if (!m_rendered)
        return;
    if (!m_rendered->error.isEmpty()) {
        m_summary->setText(m_rendered->error);
        return;
    }
    const QLocale loc;
    const auto& o = m_rendered->output;
    const auto fmt = static_cast<pipeline::OutputFormat>(m_format->currentData().toInt());
    QString text;
    if (pipeline::isGcodeFormat(fmt)) {
        text += tr("%1 motion blocks (input %2): block ratio %3").arg(loc.toString(static_cast<qulonglong>(o.blocks)))
                    .arg(loc.toString(static_cast<qulonglong>(m_rendered->inputBlocks)))
                    .arg(o.blocks ? loc.toString(static_cast<double>(m_rendered->inputBlocks) / static_cast<double>(o.blocks), 'f', 2) : QStringLiteral("–"));
        text += QLatin1Char('\n');
        if (o.zFallbackSplines > 0)
            text += tr("%1 splines move in Z and keep their G1 blocks (G5.1 is XY only)").arg(o.zFallbackSplines) + QLatin1Char('\n');
        if (o.splinesAsLines > 0)
            text += tr("%1 splines of the program are written as G1 blocks (the format has no curve for them)").arg(o.splinesAsLines) + QLatin1Char('\n');
    }
    text += tr("%1 bytes (input %2)").arg(loc.toString(static_cast<qulonglong>(o.text.size())))
                .arg(loc.toString(static_cast<qulonglong>(m_rendered->inputBytes)));
    text += QLatin1Char('\n') + tr("cycle time %1 s").arg(loc.toString(m_rendered->cycleTime, 'f', 2));
    m_summary->setText(text);
    m_save->setEnabled(true);
}

bool ExportDialog::writeTo(const QString& path, QString* error)
{
    if (!waitForSummary()) {
        if (error)
            *error = m_rendered ? m_rendered->error : tr("nothing to export");
        return false;
    }
    auto w = util::writeFileAtomically(path.toStdString(), m_rendered->output.text, m_outcome->inputPath.toStdString());
    if (!w) {
        if (error)
            *error = QString::fromStdString(w.error().message);
        return false;
    }
    emit exported(path);
    return true;
}

} // namespace sp::ui
