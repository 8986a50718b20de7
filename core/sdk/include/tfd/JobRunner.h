#pragma once
// Background work with progress and cancel. Work runs on a private thread pool; progress and the
// outcome come back on the runner's (GUI) thread through queued calls, so handlers may touch
// widgets and the document.

#include "tfd/tfcore_export.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>

class QThreadPool;

namespace tfd {

class TFCORE_EXPORT JobControl {
public:
    virtual ~JobControl();
    // fraction in [0, 1]; cheap enough to call per slice.
    virtual void setProgress(double fraction) = 0;
    virtual bool isCancelled() const = 0;
    // For work that can stop part-way: throws JobCancelled when cancelled.
    void throwIfCancelled() const;
};

struct JobCancelled {};

// A JobControl that reports nowhere: for synchronous callers (CLI, tests).
class TFCORE_EXPORT NullJobControl final : public JobControl {
public:
    void setProgress(double) override {}
    bool isCancelled() const override { return false; }
};

// Reports a part of a job: progress in [0, 1] here is [from, to] of the parent's.
class TFCORE_EXPORT ScaledJobControl final : public JobControl {
public:
    ScaledJobControl(JobControl& parent, double from, double to) : m_parent(parent), m_from(from), m_to(to) {}
    void setProgress(double fraction) override { m_parent.setProgress(m_from + (m_to - m_from) * fraction); }
    bool isCancelled() const override { return m_parent.isCancelled(); }

private:
    JobControl& m_parent;
    double m_from, m_to;
};

struct JobOutcome {
    enum class Status { Finished, Cancelled, Failed };
    Status status = Status::Finished;
    QString error;  // for Failed
};

class TFCORE_EXPORT JobRunner : public QObject {
    Q_OBJECT
public:
    explicit JobRunner(QObject* parent = nullptr);
    ~JobRunner() override;  // cancels and waits for running work

    using Work = std::function<void(JobControl&)>;
    using Done = std::function<void(const JobOutcome&)>;

    // Starts `work` in the background; `done` runs on this object's thread afterwards. Exceptions
    // thrown by `work` become a Failed outcome with their message; JobCancelled a Cancelled one.
    int submit(const QString& title, Work work, Done done = {});

    // Convenience for work that computes a value: `done` gets it when the job finished.
    template <class T>
    int run(const QString& title, std::function<T(JobControl&)> work, std::function<void(const JobOutcome&, std::optional<T>&)> done) {
        auto result = std::make_shared<std::optional<T>>();
        return submit(
            title, [work = std::move(work), result](JobControl& c) { result->emplace(work(c)); },
            [done = std::move(done), result](const JobOutcome& o) { done(o, *result); });
    }

    void cancel(int id);
    void cancelAll();
    bool waitForDone(int msecs = -1);
    int activeCount() const;

signals:
    void jobStarted(int id, const QString& title);
    void jobProgress(int id, double fraction);
    void jobFinished(int id, const tfd::JobOutcome& outcome);

private:
    struct Job;
    QThreadPool* m_pool;
    std::shared_ptr<std::atomic<bool>> m_alive;
    std::vector<std::shared_ptr<Job>> m_jobs;
    int m_nextId = 1;
};

}  // namespace tfd
