#pragma once
/// @file Fitting settings (tolerance, α, break length, method, corner blends), run and cancel, progress, and
/// the statistics, live while the fit runs and final once planned.

#include "core/fitting/fitted_path.h"
#include "core/pipeline/pipeline.h"
#include "ui/models/pipeline_runner.h"

#include <QTimer>
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QCheckBox;
class QFormLayout;
class QVBoxLayout;

namespace sp::ui {

class FittingPanel : public QWidget {
    Q_OBJECT
public:
    explicit FittingPanel(QWidget* parent = nullptr);

    double tolerance() const;
    void setTolerance(double mm);
    /// The G-code export the statistics describe ("fanuc", "linuxcnc", "g01", as --format).
    QString exportFormatName() const;
    pipeline::OutputFormat exportFormat() const;
    void setExportFormat(const QString& name);
    /// The method ("approximate" or "paper"), blends and arcs, as the settings keep them.
    QString methodName() const;
    bool cornerBlend() const;
    bool arcs() const;
    void setChoices(const QString& method, bool cornerBlend, bool arcs);
    double alpha() const;
    double breakLength() const;
    fitting::FitMethod method() const;
    /// Writes α and the break length into the profile (they live there) and the rest into options.
    void applyTo(pipeline::PipelineOptions& options) const;
    void setFromProfile(const machine::MachineProfile& profile);

    void setRunning(bool running);
    void showProgress(const QString& stage, double fraction);
    void showLiveStats(const fitting::FitStats& stats);
    /// The run's statistics: what its export gains (blocks, bytes, against Douglas–Peucker,
    /// cycle time against the original program), then the fit in the paper's terms.
    void showResult(const RunOutcome& outcome);
    /// The original program's cycle times against the export's `cycle` [s] (they come after
    /// the result: PipelineRunner::originalReady).
    void showOriginal(const pipeline::OriginalPlans& original, double cycle);
    void clearStats();

    /// The statistic labels by key (tests read them). What the export gains: "exportBlocks",
    /// "dpRatio", "exportBytes", "cycleTime", "originalExactStop", "originalBlended", "stops",
    /// "maxDeviation"; the fit: "g01", "splines", "pieces", "compression", "pieceCompression",
    /// "featurePoints", "breakingPoints", "blendedCorners", "arcs".
    QString statText(const QString& key) const;

signals:
    void runRequested();
    void cancelRequested();

private:
    QLabel* stat(const QString& key) const;
    void addStat(QFormLayout* form, const char* key, const QString& name, const QString& tip);
    /// What the export gains, then the fit in detail.
    void buildStatistics(QVBoxLayout* layout);

    QDoubleSpinBox* m_tolerance;
    QDoubleSpinBox* m_alpha;
    QDoubleSpinBox* m_breakLength;
    QComboBox* m_method;
    QCheckBox* m_cornerBlend;
    QCheckBox* m_arcs;
    QComboBox* m_format;
    QPushButton* m_run;
    QPushButton* m_cancel;
    QProgressBar* m_progress;
    QLabel* m_stage;
    QTimer m_debounce;
};

} // namespace sp::ui
