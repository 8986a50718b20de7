// tfdesigner-cli export-paraview, run as a ParaView user would: the exported script under
// Debian's pvbatch and under `mpiexec -n 2 pvbatch` (two processes, each reading part of the
// .vti, composited by IceT), both images against each other and against our CPU reference
// renderer on the same volume, TF and camera. The PSNR bars are measured (see the constants):
// VTK's GPU mapper samples and composites differently from ours, so the bar against ours is set
// from what it gives, not from hope; a wrong camera, TF or opacity unit drops far below it.
#include "CliRun.h"
#include "FileSupport.h"
#include "ImageCompare.h"

#include <QDir>
#include <QImage>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <map>

using tfd::test::cli;
using tfd::test::CliRun;

namespace {

// Measured on the 2-core Intel Xeon VM, Mesa 22.3 llvmpipe, ParaView 5.11, 256 x 256, sample:64.
constexpr double kSerialVsDistributedDb = 45.0;  // one process against two: measured 52.2 dB (IceT's
                                                 // sort-last blend differs by a level at the seam)
constexpr double kParaViewVsOursDb = 35.0;       // ParaView against our renderer: measured 39.5 dB
constexpr double kWrongCameraDb = 32.0;          // against ours ten degrees off: measured 26.6 dB, so
                                                 // the bar above tells a right camera from a wrong one

struct PvRun {
    int code;
    QString output;
};

// A run takes 10 to 40 s here; one that has not ended after two minutes is stuck (pvbatch waiting
// on an X connection it lost): it is stopped (SIGTERM first, which mpiexec passes to its ranks)
// and reported as timed out.
PvRun run(const QStringList& command) {
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(command.first(), command.mid(1));
    if (!p.waitForFinished(120000)) {
        p.terminate();
        if (!p.waitForFinished(10000)) {
            p.kill();
            p.waitForFinished(5000);
        }
        return {-1, QStringLiteral("timed out after 120 s: ") + QString::fromUtf8(p.readAll()).right(1000)};
    }
    return {p.exitCode(), QString::fromUtf8(p.readAll())};
}

// pvbatch opening its X connection under Xvfb on a loaded machine, and two ranks opening theirs at
// once, sometimes lose it ("bad X server connection", ParaView's abort, not ours) or hang on it:
// that start is tried again after a pause, four times at most; any other failure fails at once.
PvRun runRetryingXLoss(const QStringList& args) {
    PvRun r{-1, {}};
    for (int attempt = 0; attempt < 5; ++attempt) {
        r = run(args);
        const bool lostX = r.output.contains(QLatin1String("bad X server connection")) || r.output.startsWith(QLatin1String("timed out"));
        if (r.code == 0 || !lostX) break;
        qInfo("pvbatch lost an X connection (attempt %d); trying again", attempt + 1);
        QThread::sleep(2);
    }
    return r;
}

}  // namespace

class TestExportParaView : public QObject {
    Q_OBJECT
private slots:
    void writesVolumeTfAndScript() {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("scene"));
        const CliRun r = cli({QStringLiteral("export-paraview"), QStringLiteral("sample:48"), QStringLiteral("-o"), out});
        QVERIFY2(r.code == 0, r.err.constData());
        for (const char* f : {"volume.vti", "transfer_function.json", "render.py"}) QVERIFY2(QFileInfo::exists(out + QLatin1Char('/') + f), f);
        const QByteArray script = tfd::test::readFile(out + QStringLiteral("/render.py"));
        QVERIFY(script.contains("ScalarOpacityUnitDistance"));
        QVERIFY(script.contains("CameraViewAngle = 30"));
        QVERIFY(script.contains("--data"));  // point it at the full-resolution file
        // A 2D TF cannot go: said, with the kind, and nothing claims success.
        const QString tf2 = dir.filePath(QStringLiteral("box.json"));
        QVERIFY(tfd::test::writeFile(tf2, "{\"kind\": \"no-such-kind\"}"));
        const CliRun bad = cli(
            {QStringLiteral("export-paraview"), QStringLiteral("sample:48"), QStringLiteral("--tf"), tf2, QStringLiteral("-o"), out});
        QCOMPARE(bad.code, 1);
        QVERIFY(bad.err.contains("no-such-kind"));
        QCOMPARE(cli({QStringLiteral("export-paraview"), QStringLiteral("sample:48")}).code, 2);  // no -o
    }

    void referencesTheOriginalWhenParaViewReadsIt() {
        QTemporaryDir dir;
        const QString mha = dir.filePath(QStringLiteral("v.mha"));
        QCOMPARE(cli({QStringLiteral("convert"), QStringLiteral("sample:32"), QStringLiteral("-o"), mha}).code, 0);
        const QString out = dir.filePath(QStringLiteral("scene"));
        const CliRun r = cli({QStringLiteral("export-paraview"), mha, QStringLiteral("--reference"), QStringLiteral("-o"), out});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(!QFileInfo::exists(out + QStringLiteral("/volume.vti")));
        QVERIFY(tfd::test::readFile(out + QStringLiteral("/render.py")).contains(QFileInfo(mha).absoluteFilePath().toUtf8()));
    }

    void pvbatchSerialAndDistributedMatchUs() {
        const QString pvbatch = QStandardPaths::findExecutable(QStringLiteral("pvbatch"));
        const QString mpiexec = QStandardPaths::findExecutable(QStringLiteral("mpiexec"));
        if (pvbatch.isEmpty() || mpiexec.isEmpty())
            QFAIL("Debian's paraview (pvbatch, mpiexec) is not installed: the exported script is not run (scripts/deps --test installs it)");
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QFAIL("Debian's pvbatch renders through X: run under xvfb-run");
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("scene"));
        const QStringList scene{QStringLiteral("sample:64"), QStringLiteral("--size"),      QStringLiteral("256x256"), QStringLiteral("--azimuth"),
                                QStringLiteral("30"),        QStringLiteral("--elevation"), QStringLiteral("20")};
        QCOMPARE(cli(QStringList{QStringLiteral("export-paraview")} + scene + QStringList{QStringLiteral("-o"), out}).code, 0);
        const QString ours = dir.filePath(QStringLiteral("ours.png"));
        QCOMPARE(cli(QStringList{QStringLiteral("render")} + scene + QStringList{QStringLiteral("-o"), ours}).code, 0);
        const QString off = dir.filePath(QStringLiteral("off.png"));
        QCOMPARE(
            cli({QStringLiteral("render"), QStringLiteral("sample:64"), QStringLiteral("--size"), QStringLiteral("256x256"),
                 QStringLiteral("--azimuth"), QStringLiteral("40"), QStringLiteral("--elevation"), QStringLiteral("20"), QStringLiteral("-o"), off})
                .code,
            0);

        const QString script = out + QStringLiteral("/render.py");
        const QString serial = dir.filePath(QStringLiteral("serial.png")), distributed = dir.filePath(QStringLiteral("distributed.png"));
        const PvRun one = runRetryingXLoss({pvbatch, script, QStringLiteral("--screenshot"), serial});
        QVERIFY2(one.code == 0 && one.output.contains(QLatin1String("rendered by 1 process")), qPrintable(one.output.right(2000)));
        const PvRun two = runRetryingXLoss({mpiexec, QStringLiteral("--allow-run-as-root"), QStringLiteral("--oversubscribe"), QStringLiteral("-n"),
                                            QStringLiteral("2"), pvbatch, script, QStringLiteral("--screenshot"), distributed});
        QVERIFY2(two.code == 0 && two.output.contains(QLatin1String("rendered by 2 process")), qPrintable(two.output.right(2000)));

        const QImage a(serial), b(distributed), o(ours), wrong(off);
        QVERIFY(!a.isNull() && !b.isNull() && a.size() == o.size() && b.size() == o.size());
        QVERIFY(tfd::test::pixelsShowingVolume(a) > 2000);
        const double serialVsDistributed = tfd::test::psnr(a, b), paraViewVsOurs = tfd::test::psnr(a, o), wrongCamera = tfd::test::psnr(a, wrong);
        qInfo("PSNR: pvbatch vs mpiexec -n 2 pvbatch %.1f dB; pvbatch vs ours %.1f dB; vs ours 10 degrees off %.1f dB", serialVsDistributed,
              paraViewVsOurs, wrongCamera);
        QVERIFY(serialVsDistributed >= kSerialVsDistributedDb);
        QVERIFY(paraViewVsOurs >= kParaViewVsOursDb);
        QVERIFY(wrongCamera < kWrongCameraDb);
    }

    // The crop box goes to ParaView as its cropping (CroppingOrigin, CroppingScale): pvbatch's
    // cropped picture against ours cropped, and against ours with the box's back face 5 voxels further, which
    // must fall below the bar (VTK 9.2's GPU mapper as the oracle for cropping).
    void pvbatchCropsAsWeDo() {
        const QString pvbatch = QStandardPaths::findExecutable(QStringLiteral("pvbatch"));
        if (pvbatch.isEmpty()) QFAIL("Debian's paraview (pvbatch) is not installed (scripts/deps --test installs it)");
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QFAIL("Debian's pvbatch renders through X: run under xvfb-run");
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("scene"));
        const QStringList scene{QStringLiteral("sample:64"), QStringLiteral("--size"),      QStringLiteral("256x256"), QStringLiteral("--azimuth"),
                                QStringLiteral("30"),        QStringLiteral("--elevation"), QStringLiteral("20")};
        const QStringList crop{QStringLiteral("--crop"), QStringLiteral("10,50,0,40,8,63")};
        const CliRun exported = cli(QStringList{QStringLiteral("export-paraview")} + scene + crop + QStringList{QStringLiteral("-o"), out});
        QVERIFY2(exported.code == 0, exported.err.constData());
        QVERIFY(tfd::test::readFile(out + QStringLiteral("/render.py")).contains("UseCropping = 1"));
        const QString ours = dir.filePath(QStringLiteral("ours.png")), shifted = dir.filePath(QStringLiteral("shifted.png")),
                      whole = dir.filePath(QStringLiteral("whole.png")), theirs = dir.filePath(QStringLiteral("paraview.png"));
        QCOMPARE(cli(QStringList{QStringLiteral("render")} + scene + crop + QStringList{QStringLiteral("-o"), ours}).code, 0);
        QCOMPARE(cli(QStringList{QStringLiteral("render")} + scene +
                     QStringList{QStringLiteral("--crop"), QStringLiteral("10,50,0,45,8,63"), QStringLiteral("-o"), shifted})
                     .code,
                 0);
        QCOMPARE(cli(QStringList{QStringLiteral("render")} + scene + QStringList{QStringLiteral("-o"), whole}).code, 0);
        const PvRun r = runRetryingXLoss({pvbatch, out + QStringLiteral("/render.py"), QStringLiteral("--screenshot"), theirs});
        QVERIFY2(r.code == 0, qPrintable(r.output.right(2000)));
        const QImage p(theirs), o(ours), s5(shifted), w(whole);
        QVERIFY(tfd::test::pixelsShowingVolume(p) > 2000);
        const double match = tfd::test::psnr(p, o), moved = tfd::test::psnr(p, s5), uncropped = tfd::test::psnr(p, w);
        qInfo("PSNR: ParaView cropped vs ours cropped %.1f dB; vs ours with the back face 5 voxels further %.1f dB; vs ours uncropped %.1f dB", match,
              moved, uncropped);
        QVERIFY(match >= kParaViewVsOursDb);
        QVERIFY(moved < match - 3.0);
        QVERIFY(uncropped < match - 3.0);
        // Scooping out cannot go: said.
        const CliRun scoop = cli(QStringList{QStringLiteral("export-paraview")} + scene + crop +
                                 QStringList{QStringLiteral("--crop-outside"), QStringLiteral("-o"), dir.filePath(QStringLiteral("scoop"))});
        QCOMPARE(scoop.code, 0);
        QVERIFY2(scoop.err.contains("scooped out"), scoop.err.constData());
    }

    // The light kit goes light by light (ParaView's Light proxies: a Headlight, Camera lights):
    // shaded with the head light and with the Studio kit, pvbatch against ours with the same kit
    // and against ours with the other kit, which must fall clearly below.
    void pvbatchLightsAsWeDo() {
        const QString pvbatch = QStandardPaths::findExecutable(QStringLiteral("pvbatch"));
        if (pvbatch.isEmpty()) QFAIL("Debian's paraview (pvbatch) is not installed (scripts/deps --test installs it)");
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QFAIL("Debian's pvbatch renders through X: run under xvfb-run");
        QTemporaryDir dir;
        const QStringList scene{QStringLiteral("sample:64"), QStringLiteral("--size"),      QStringLiteral("256x256"), QStringLiteral("--azimuth"),
                                QStringLiteral("30"),        QStringLiteral("--elevation"), QStringLiteral("20"),      QStringLiteral("--shading")};
        std::map<QString, QImage> theirs, ours;
        for (const QString& kit : {QStringLiteral("default"), QStringLiteral("studio")}) {
            const QStringList lights{QStringLiteral("--lights"), kit};
            const QString out = dir.filePath(kit), png = dir.filePath(kit + QStringLiteral("-paraview.png")),
                          mine = dir.filePath(kit + QStringLiteral("-ours.png"));
            const CliRun exported = cli(QStringList{QStringLiteral("export-paraview")} + scene + lights + QStringList{QStringLiteral("-o"), out});
            QVERIFY2(exported.code == 0, exported.err.constData());
            QCOMPARE(cli(QStringList{QStringLiteral("render")} + scene + lights + QStringList{QStringLiteral("-o"), mine}).code, 0);
            const PvRun r = runRetryingXLoss({pvbatch, out + QStringLiteral("/render.py"), QStringLiteral("--screenshot"), png});
            QVERIFY2(r.code == 0, qPrintable(r.output.right(2000)));
            theirs[kit] = QImage(png);
            ours[kit] = QImage(mine);
        }
        const double head = tfd::test::psnr(theirs[QStringLiteral("default")], ours[QStringLiteral("default")]);
        const double studio = tfd::test::psnr(theirs[QStringLiteral("studio")], ours[QStringLiteral("studio")]);
        const double crossed = tfd::test::psnr(theirs[QStringLiteral("studio")], ours[QStringLiteral("default")]);
        qInfo("PSNR, ParaView against ours, shaded: head light %.1f dB; Studio kit %.1f dB; ParaView's Studio against our head light %.1f dB", head,
              studio, crossed);
        QVERIFY(head >= kParaViewVsOursDb);
        QVERIFY(studio >= kParaViewVsOursDb - 3.0);  // measured 35.7 dB: VTK's kit lights and mixes highlights its own way
        QVERIFY(crossed < studio - 3.0);
    }

    // Shadows (issue 25 item 5) go to ParaView as VTK's volumetric scattering, which pvbatch draws:
    // its picture changes as ours does. The two methods differ (VTK traces shadow rays per sample,
    // we sweep a grid), so the PSNR between them is reported, not held to a bar. Ambient occlusion,
    // which ParaView 5.11 lacks, is named in the notes.
    void pvbatchCastsShadowsWhenWeDo() {
        const QString pvbatch = QStandardPaths::findExecutable(QStringLiteral("pvbatch"));
        if (pvbatch.isEmpty()) QFAIL("Debian's paraview (pvbatch) is not installed (scripts/deps --test installs it)");
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QFAIL("Debian's pvbatch renders through X: run under xvfb-run");
        QTemporaryDir dir;
        const QStringList scene{QStringLiteral("sample:64"), QStringLiteral("--size"),      QStringLiteral("256x256"), QStringLiteral("--azimuth"),
                                QStringLiteral("30"),        QStringLiteral("--elevation"), QStringLiteral("20"),      QStringLiteral("--shading"),
                                QStringLiteral("--lights"),  QStringLiteral("studio")};
        std::map<QString, QImage> theirs, ours;
        for (const QString& name : {QStringLiteral("plain"), QStringLiteral("shadows")}) {
            const QStringList terms = name == QLatin1String("shadows") ? QStringList{QStringLiteral("--shadows"), QStringLiteral("0.8"),
                                                                                     QStringLiteral("--ao"), QStringLiteral("0.5")}
                                                                       : QStringList{};
            const QString out = dir.filePath(name), png = dir.filePath(name + QStringLiteral("-paraview.png")),
                          mine = dir.filePath(name + QStringLiteral("-ours.png"));
            const CliRun exported = cli(QStringList{QStringLiteral("export-paraview")} + scene + terms + QStringList{QStringLiteral("-o"), out});
            QVERIFY2(exported.code == 0, exported.err.constData());
            QFile script(out + QStringLiteral("/render.py"));
            QVERIFY(script.open(QIODevice::ReadOnly));
            const QByteArray text = script.readAll();
            QCOMPARE(text.contains("display.VolumetricScatteringBlending = 0.8"), !terms.isEmpty());
            QCOMPARE(text.contains("display.GlobalIlluminationReach = 0.5"), !terms.isEmpty());
            QCOMPARE(exported.err.contains("ambient occlusion"), !terms.isEmpty());
            QCOMPARE(cli(QStringList{QStringLiteral("render")} + scene + terms + QStringList{QStringLiteral("-o"), mine}).code, 0);
            const PvRun r = runRetryingXLoss({pvbatch, out + QStringLiteral("/render.py"), QStringLiteral("--screenshot"), png});
            QVERIFY2(r.code == 0, qPrintable(r.output.right(2000)));
            theirs[name] = QImage(png);
            ours[name] = QImage(mine);
        }
        const double theirChange = tfd::test::psnr(theirs[QStringLiteral("plain")], theirs[QStringLiteral("shadows")]);
        const double ourChange = tfd::test::psnr(ours[QStringLiteral("plain")], ours[QStringLiteral("shadows")]);
        const double between = tfd::test::psnr(theirs[QStringLiteral("shadows")], ours[QStringLiteral("shadows")]);
        qInfo("PSNR with shadows against without: ParaView %.1f dB, ours %.1f dB; ParaView's shadows against ours %.1f dB", theirChange, ourChange,
              between);
        QVERIFY2(theirChange < 45.0, "ParaView drew no shadows");
        QVERIFY2(ourChange < 45.0, "we drew no shadows");
    }
};

QTEST_GUILESS_MAIN(TestExportParaView)
#include "test_export_paraview.moc"
