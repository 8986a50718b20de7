#include "tfd/JobRunner.h"

#include <QCoreApplication>
#include <QPointer>
#include <QThreadPool>

#include <algorithm>
#include <cmath>
#include <exception>

namespace tfd {

JobControl::~JobControl() = default;

void JobControl::throwIfCancelled() const {
    if (isCancelled()) throw JobCancelled{};
}

struct JobRunner::Job final : JobControl {
    int id = 0;
    QPointer<JobRunner> runner;
    std::atomic<bool> cancelled{false};
    std::atomic<int> lastPercent{-1};

    void setProgress(double fraction) override {
        const int percent = int(std::lround(std::clamp(fraction, 0.0, 1.0) * 100.0));
        // Post at most one update per percent: progress may be reported per voxel row.
        if (lastPercent.exchange(percent) == percent) return;
        QMetaObject::invokeMethod(
            runner,
            [r = runner, jobId = id, fraction] {
                if (r) emit r->jobProgress(jobId, fraction);
            },
            Qt::QueuedConnection);
    }
    bool isCancelled() const override { return cancelled.load(); }
};

JobRunner::JobRunner(QObject* parent) : QObject(parent), m_pool(new QThreadPool(this)), m_alive(std::make_shared<std::atomic<bool>>(true)) {
    qRegisterMetaType<tfd::JobOutcome>("tfd::JobOutcome");
}

JobRunner::~JobRunner() {
    m_alive->store(false);
    cancelAll();
    m_pool->waitForDone();
}

int JobRunner::submit(const QString& title, Work work, Done done) {
    auto job = std::make_shared<Job>();
    job->id = m_nextId++;
    job->runner = this;
    m_jobs.push_back(job);
    emit jobStarted(job->id, title);
    m_pool->start([job, work = std::move(work), done = std::move(done), alive = m_alive]() mutable {
        JobOutcome outcome;
        try {
            work(*job);
            if (job->isCancelled()) outcome.status = JobOutcome::Status::Cancelled;
        } catch (const JobCancelled&) {
            outcome.status = JobOutcome::Status::Cancelled;
        } catch (const std::exception& e) {
            outcome = {JobOutcome::Status::Failed, QString::fromUtf8(e.what())};
        } catch (...) {
            outcome = {JobOutcome::Status::Failed, QCoreApplication::translate("tfd::JobRunner", "unknown error")};
        }
        if (!alive->load()) return;
        QMetaObject::invokeMethod(
            job->runner,
            [job, done = std::move(done), outcome] {
                JobRunner* r = job->runner;
                if (!r) return;
                std::erase(r->m_jobs, job);
                if (done) done(outcome);
                emit r->jobFinished(job->id, outcome);
            },
            Qt::QueuedConnection);
    });
    return job->id;
}

void JobRunner::cancel(int id) {
    for (auto& j : m_jobs)
        if (j->id == id) j->cancelled = true;
}

void JobRunner::cancelAll() {
    for (auto& j : m_jobs) j->cancelled = true;
}

bool JobRunner::waitForDone(int msecs) {
    const bool ok = m_pool->waitForDone(msecs);
    QCoreApplication::sendPostedEvents(this);
    return ok;
}

int JobRunner::activeCount() const { return int(m_jobs.size()); }

}  // namespace tfd
