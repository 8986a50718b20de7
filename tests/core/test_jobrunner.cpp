// Background jobs: the result and progress arrive on the runner's thread, cancel stops work,
// exceptions become failures with their message, and destroying the runner waits for its work.
#include "tfd/JobRunner.h"

#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include <atomic>
#include <stdexcept>

using namespace tfd;

class TestJobRunner : public QObject {
    Q_OBJECT
private slots:
    void resultComesBackOnTheGuiThread() {
        JobRunner jobs;
        QSignalSpy progress(&jobs, &JobRunner::jobProgress);
        QThread* workerThread = nullptr;
        QThread* doneThread = nullptr;
        std::optional<int> result;
        jobs.run<int>(
            QStringLiteral("sum"),
            [&](JobControl& c) {
                workerThread = QThread::currentThread();
                int s = 0;
                for (int i = 1; i <= 100; ++i) {
                    s += i;
                    c.setProgress(i / 100.0);
                }
                return s;
            },
            [&](const JobOutcome& o, std::optional<int>& value) {
                QCOMPARE(o.status, JobOutcome::Status::Finished);
                doneThread = QThread::currentThread();
                result = value;
            });
        QTRY_VERIFY(result.has_value());
        QCOMPARE(*result, 5050);
        QVERIFY(workerThread != QThread::currentThread());
        QCOMPARE(doneThread, QThread::currentThread());
        QVERIFY(progress.count() >= 2);
        QCOMPARE(progress.last().at(1).toDouble(), 1.0);
        QCOMPARE(jobs.activeCount(), 0);
    }

    void cancelStopsWork() {
        JobRunner jobs;
        std::atomic<bool> started{false};
        std::optional<JobOutcome> outcome;
        const int id = jobs.submit(
            QStringLiteral("forever"),
            [&](JobControl& c) {
                started = true;
                for (;;) {
                    c.throwIfCancelled();
                    QThread::msleep(1);
                }
            },
            [&](const JobOutcome& o) { outcome = o; });
        QTRY_VERIFY(started.load());
        jobs.cancel(id);
        QTRY_VERIFY(outcome.has_value());
        QCOMPARE(outcome->status, JobOutcome::Status::Cancelled);
    }

    void exceptionsBecomeFailures() {
        JobRunner jobs;
        QSignalSpy finished(&jobs, &JobRunner::jobFinished);
        std::optional<JobOutcome> outcome;
        jobs.submit(
            QStringLiteral("bad"), [](JobControl&) { throw std::runtime_error("disk on fire"); }, [&](const JobOutcome& o) { outcome = o; });
        QTRY_VERIFY(outcome.has_value());
        QCOMPARE(outcome->status, JobOutcome::Status::Failed);
        QCOMPARE(outcome->error, QStringLiteral("disk on fire"));
        QCOMPARE(finished.count(), 1);
    }

    void destructionWaitsForRunningWork() {
        std::atomic<bool> finished{false};
        {
            JobRunner jobs;
            jobs.submit(QStringLiteral("slow"), [&](JobControl& c) {
                for (int i = 0; i < 50 && !c.isCancelled(); ++i) QThread::msleep(2);
                finished = true;
            });
        }
        QVERIFY(finished.load());
    }
};

QTEST_GUILESS_MAIN(TestJobRunner)
#include "test_jobrunner.moc"
