// Sessions beyond the round trip: the volume checksum, recovery files left by crashed processes,
// and a process killed while writing a large session (the previous file stays whole).
#include "tfd/SamplePhantom.h"
#include "tfd/Session.h"
#include "tfd/VolumeIO.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRandomGenerator>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace tfd;

class TestSession : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QCoreApplication::setApplicationName(QStringLiteral("tfdesigner-test-session")); }

    void checksumIdentifiesTheVolume() {
        Document a, b, c;
        a.setVolume(SamplePhantom::create(24), VolumeIO::sampleSource(24));
        b.setVolume(SamplePhantom::create(24), VolumeIO::sampleSource(24));
        c.setVolume(SamplePhantom::create(25), VolumeIO::sampleSource(25));
        QVERIFY(a.volumeChecksum().startsWith(QStringLiteral("sha1:")));
        QCOMPARE(a.volumeChecksum(), b.volumeChecksum());
        QVERIFY(a.volumeChecksum() != c.volumeChecksum());
        QTemporaryDir dir;
        QString error;
        QVERIFY(Session::save(a, dir.filePath(QStringLiteral("s.tfds")), &error));
        auto contents = Session::load(dir.filePath(QStringLiteral("s.tfds")), &error);
        QVERIFY2(contents, qPrintable(error));
        QCOMPARE(contents->volumeChecksum, a.volumeChecksum());
    }

    void recoveryFilesOfDeadProcessesAreFound() {
        const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
        QDir().mkpath(dir);
        for (const QString& f : QDir(dir).entryList({QStringLiteral("recovery-*")})) QFile::remove(dir + QLatin1Char('/') + f);
        Document doc;
        doc.setVolume(SamplePhantom::create(16), VolumeIO::sampleSource(16));
        QString error;
        QVERIFY(Session::save(doc, Session::recoveryPath(), &error));
        QVERIFY(Session::orphanedRecoveryFiles().isEmpty());  // our own: we are alive
        // PID 4194304 is above Linux's pid_max limit: no such process can exist.
        const QString orphan = dir + QStringLiteral("/recovery-4194304.tfds");
        QVERIFY(QFile::copy(Session::recoveryPath(), orphan));
        QCOMPARE(Session::orphanedRecoveryFiles(), QStringList{orphan});
        QVERIFY(Session::load(orphan, &error));
        QFile::remove(orphan);
        QFile::remove(Session::recoveryPath());
    }

    void killedWhileSavingLeavesTheLastFileWhole() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("big.tfds"));
        QRandomGenerator rng(42);
        qint64 size = 0;
        for (int round = 0; round < 5; ++round) {
            QProcess writer;
            writer.start(QStringLiteral(TFD_SESSION_WRITER), {path});
            QVERIFY(writer.waitForStarted());
            QVERIFY2(writer.waitForReadyRead(60000), "the writer never saved");
            // Somewhere in the middle of a later save.
            QTest::qWait(int(rng.bounded(400)));
            writer.kill();
            writer.waitForFinished();
            QString error;
            auto contents = Session::load(path, &error);
            QVERIFY2(contents, qPrintable(error));
            HistoryTree tree;
            QVERIFY(tree.fromJson(contents->history, &error));
            QCOMPARE(tree.size(), 200);
            size = QFileInfo(path).size();
        }
        QVERIFY(size > 10'000'000);  // large enough that a kill lands inside a write
        // No temporary file is left looking like a session.
        for (const QString& f : QDir(dir.path()).entryList(QDir::Files))
            QVERIFY2(f == QStringLiteral("big.tfds") || !f.endsWith(QStringLiteral(".tfds")), qPrintable(f));
    }
};

QTEST_GUILESS_MAIN(TestSession)
#include "test_session.moc"
