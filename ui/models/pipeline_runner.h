#pragma once
/// @file Runs the pipeline off the GUI thread (QtConcurrent) on a snapshot of the inputs:
/// throttled progress and live statistics come back as queued signals, cancel goes through a
/// CancelToken that core polls. Once a run is shown, the original program is planned beside
/// it in the background (two more plans of every G1 move: on a million-line program they take
/// longer than the run).

#include "core/pipeline/inspection.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/render_output.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <memory>

namespace sp::ui {

/// A finished run: the result and what the inspector shows of it. Immutable once made.
struct RunOutcome {
    QString inputPath;
    pipeline::PipelineOptions options;
    pipeline::OutputFormat format = pipeline::OutputFormat::Fanuc; ///< the export the run is for
    pipeline::PipelineResult result;
    /// What an export in `format` at the default decimals writes (the CLI's -o, byte for byte).
    pipeline::RenderedOutput rendered;
    pipeline::Inspection inspection;
};
using RunOutcomePtr = std::shared_ptr<const RunOutcome>;

/// The program as written, planned by the same planner after the run (what the run gains over
/// it): both plans, and the blended one's speed for the plots.
struct OriginalOutcome {
    pipeline::OriginalPlans plans;
    pipeline::VelocityProfile profile; ///< pipeline::originalProfile
};
using OriginalOutcomePtr = std::shared_ptr<const OriginalOutcome>;

class PipelineRunner : public QObject {
    Q_OBJECT
public:
    explicit PipelineRunner(QObject* parent = nullptr);
    ~PipelineRunner() override;

    /// Starts a run of `path` with `options`, rendered as an export in `format` would be (a
    /// running one is cancelled first).
    void start(const QString& path, const pipeline::PipelineOptions& options, pipeline::OutputFormat format);
    void cancel();
    bool isRunning() const;
    /// Blocks until the current run, if any, has finished (tests, shutdown).
    void wait();

signals:
    void progress(const QString& stage, double fraction);
    void liveStats(const sp::fitting::FitStats& stats);
    void finished(sp::ui::RunOutcomePtr outcome);
    /// The original program of `outcome`, planned (after finished; not when cancelled).
    void originalReady(sp::ui::OriginalOutcomePtr original, sp::ui::RunOutcomePtr outcome);
    void failed(const sp::util::Error& error, const QString& inputPath);
    void cancelled();

private:
    struct Job;
    void onJobDone();
    void onOriginalDone();

    std::shared_ptr<Job> m_job;
    QFutureWatcher<void> m_watcher;
    QFutureWatcher<void> m_originalWatcher;
};

} // namespace sp::ui

Q_DECLARE_METATYPE(sp::ui::RunOutcomePtr)
Q_DECLARE_METATYPE(sp::ui::OriginalOutcomePtr)
Q_DECLARE_METATYPE(sp::fitting::FitStats)
Q_DECLARE_METATYPE(sp::util::Error)
