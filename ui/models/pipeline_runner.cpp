#include "ui/models/pipeline_runner.h"

#include <QElapsedTimer>
#include <QMetaObject>
#include <QtConcurrent>

#include <mutex>

namespace sp::ui {

/// One run's shared state: the worker writes, the GUI thread reads once the future is done.
struct PipelineRunner::Job {
    QString path;
    pipeline::PipelineOptions options;
    pipeline::OutputFormat format = pipeline::OutputFormat::Fanuc;
    util::CancelToken cancel;
    std::shared_ptr<RunOutcome> outcome;
    std::shared_ptr<OriginalOutcome> original;
    std::optional<util::Error> error;
    QElapsedTimer sinceSignal; ///< throttles queued signals to ~30 per second
    std::mutex signalMutex;
};

PipelineRunner::PipelineRunner(QObject* parent) : QObject(parent)
{
    qRegisterMetaType<sp::ui::RunOutcomePtr>();
    qRegisterMetaType<sp::ui::OriginalOutcomePtr>();
    qRegisterMetaType<sp::fitting::FitStats>();
    qRegisterMetaType<sp::util::Error>();
    connect(&m_watcher, &QFutureWatcher<void>::finished, this, &PipelineRunner::onJobDone);
    connect(&m_originalWatcher, &QFutureWatcher<void>::finished, this, &PipelineRunner::onOriginalDone);
}

PipelineRunner::~PipelineRunner()
{
    cancel();
    wait();
}

bool PipelineRunner::isRunning() const { return m_watcher.isRunning(); }

void PipelineRunner::cancel()
{
    if (m_job)
        m_job->cancel.cancel();
}

void PipelineRunner::wait()
{
    m_watcher.waitForFinished();
    m_originalWatcher.waitForFinished();
}

void PipelineRunner::start(const QString& path, const pipeline::PipelineOptions& options, pipeline::OutputFormat format)
{
    if (m_job) {
        // The old run's original program may still be planning: it sees the cancel between two
        // stops, which on a raster can be the whole program, so it is not waited for. It
        // only touches its own job, and what it makes is dropped (onOriginalDone).
        m_job->cancel.cancel();
        m_watcher.waitForFinished();
        // setFuture() below drops a finished signal the old future may still have pending, and
        // onJobDone() emits nothing for a job that has neither outcome nor error.
    }
    auto job = std::make_shared<Job>();
    job->path = path;
    job->options = options;
    job->format = format;
    job->sinceSignal.start();
    // Progress and live statistics: queued to this object, at most ~30 per second.
    auto ready = [job]() {
        std::lock_guard<std::mutex> lock(job->signalMutex);
        if (job->sinceSignal.elapsed() < 33)
            return false;
        job->sinceSignal.restart();
        return true;
    };
    job->options.liveFitStats = [this, job, ready](const fitting::FitStats& s) {
        if (ready())
            QMetaObject::invokeMethod(this, [this, s]() { emit liveStats(s); }, Qt::QueuedConnection);
    };
    m_job = job;
    m_watcher.setFuture(QtConcurrent::run([this, job, ready]() {
        const util::ProgressSink sink = [this, ready](std::string_view stage, double f) {
            if (f < 1.0 && !ready())
                return;
            const QString name = QString::fromUtf8(stage.data(), static_cast<int>(stage.size()));
            QMetaObject::invokeMethod(this, [this, name, f]() { emit progress(name, f); }, Qt::QueuedConnection);
        };
        auto r = pipeline::runPipeline(job->path.toStdString(), job->options, &sink, &job->cancel);
        if (!r) {
            job->error = r.takeError();
            return;
        }
        auto outcome = std::make_shared<RunOutcome>();
        outcome->inputPath = job->path;
        outcome->options = job->options;
        outcome->options.liveFitStats = nullptr; // the outcome outlives the runner's lambdas
        outcome->format = job->format;
        outcome->result = std::move(r).value();
        outcome->rendered = pipeline::renderOutput(outcome->result, outcome->options, job->format, -1);
        sink("inspect", 0.0);
        outcome->inspection = pipeline::inspect(outcome->result, outcome->options, &job->cancel);
        if (job->cancel.cancelled()) {
            job->error = util::makeError(util::ErrorCode::Cancelled, "cancelled");
            return;
        }
        job->outcome = std::move(outcome);
    }));
}

void PipelineRunner::onJobDone()
{
    const std::shared_ptr<Job> job = m_job;
    if (!job)
        return;
    if (job->outcome) {
        emit finished(job->outcome);
        if (m_job != job) // a new run was started from the slot
            return;
        m_originalWatcher.setFuture(QtConcurrent::run([job]() {
            auto plans = pipeline::planOriginalProgram(job->outcome->result, job->outcome->options, &job->cancel);
            if (!plans)
                return;
            auto original = std::make_shared<OriginalOutcome>();
            original->plans = std::move(plans).value();
            original->profile = pipeline::originalProfile(original->plans, job->outcome->inspection, &job->cancel);
            // Sampled: the plan itself (a million-line program's is half a gigabyte) is not kept.
            original->plans.blendedPlan.reset();
            original->plans.segmentMotions = {};
            original->plans.segmentIsLine = {};
            if (!job->cancel.cancelled())
                job->original = std::move(original);
        }));
    } else if (job->error && job->error->code == util::ErrorCode::Cancelled) {
        emit cancelled();
    } else if (job->error) {
        emit failed(*job->error, job->path);
    }
}

void PipelineRunner::onOriginalDone()
{
    const std::shared_ptr<Job> job = m_job;
    if (job && job->original && !job->cancel.cancelled())
        emit originalReady(job->original, job->outcome);
}

} // namespace sp::ui
