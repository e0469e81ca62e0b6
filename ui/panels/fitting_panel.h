#pragma once
/// @file Fitting settings (tolerance, α, break length, method, corner blends), run and cancel, progress, and
/// the statistics, live while the fit runs and final once planned.

#include "core/fitting/fitted_path.h"
#include "core/pipeline/pipeline.h"

#include <QTimer>
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QCheckBox;

namespace sp::ui {

class FittingPanel : public QWidget {
    Q_OBJECT
public:
    explicit FittingPanel(QWidget* parent = nullptr);

    double tolerance() const;
    void setTolerance(double mm);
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
    void setFromProfile(const planning::MachineProfile& profile);

    void setRunning(bool running);
    void showProgress(const QString& stage, double fraction);
    void showLiveStats(const fitting::FitStats& stats);
    void showResult(const pipeline::PipelineResult& result);
    void clearStats();

    /// The statistic labels by key (tests read them): "splines", "pieces", "compression",
    /// "pieceCompression", "maxDeviation", "featurePoints", "breakingPoints", "blendedCorners",
    /// "stops", "cycleTime".
    QString statText(const QString& key) const;

signals:
    void runRequested();
    void cancelRequested();

private:
    QLabel* stat(const QString& key) const;

    QDoubleSpinBox* m_tolerance;
    QDoubleSpinBox* m_alpha;
    QDoubleSpinBox* m_breakLength;
    QComboBox* m_method;
    QCheckBox* m_cornerBlend;
    QCheckBox* m_arcs;
    QPushButton* m_run;
    QPushButton* m_cancel;
    QProgressBar* m_progress;
    QLabel* m_stage;
    QTimer m_debounce;
};

} // namespace sp::ui
