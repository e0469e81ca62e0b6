#pragma once
/// @file Export: format and precision, a summary (blocks, compression, cycle time, bytes) of what
/// will be written, computed in the background exactly as `splinepost --cli` computes it, then
/// written atomically; the input is never overwritten.

#include "core/pipeline/render_output.h"
#include "ui/models/pipeline_runner.h"

#include <QDialog>
#include <QFutureWatcher>

class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace sp::ui {

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    ExportDialog(RunOutcomePtr outcome, QWidget* parent = nullptr);
    ~ExportDialog() override;

    void setFormat(pipeline::OutputFormat format);
    void setPrecision(int decimals); ///< −1: the default (4 in mm, 5 in inch)
    /// Blocks until the summary for the current choice is ready; true when it is.
    bool waitForSummary();
    QString summaryText() const;
    /// Writes the rendered output to `path` (not the input). False and a message on failure.
    bool writeTo(const QString& path, QString* error);

    /// What an export of `outcome` in `format` writes: the pipeline run again with the CLI's
    /// options for that format (optionsForExport), then rendered.
    struct Rendered {
        pipeline::RenderedOutput output;
        double cycleTime = 0.0;
        std::size_t inputBlocks = 0, inputBytes = 0;
        QString error;
    };
    static Rendered render(const RunOutcome& outcome, pipeline::OutputFormat format, int precision);

signals:
    void exported(const QString& path);

private:
    void recompute();
    void showSummary();

    RunOutcomePtr m_outcome;
    QComboBox* m_format;
    QSpinBox* m_precision;
    QLabel* m_summary;
    QPushButton* m_save;
    QFutureWatcher<Rendered> m_watcher;
    std::shared_ptr<Rendered> m_rendered;
    bool m_pending = false;
};

} // namespace sp::ui
