// The 2D designer's command line, as scripts use it: render --tf with the documented JSON,
// tf convert through Slicer's gradient opacity and ParaView's 2D boxes (and, where Debian's
// paraview is installed, through ParaView itself), and tf2d histogram.
#include "CliRun.h"
#include "FileSupport.h"
#include "TestData.h"

#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using tfd::test::cli;

namespace {

using tfd::test::readFile;
using tfd::test::writeFile;

int litPixels(const QImage& image) {
    const QRgb background = image.pixel(0, 0);
    int lit = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) lit += image.pixel(x, y) != background;
    return lit;
}

}  // namespace

class TestTf2dCli : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void renderReadsTheDocumentedForm() {
        // The sample's values are CT-like (HU): soft tissue near 40, bone above 300.
        const QString tf = m_dir.filePath(QStringLiteral("bone.tf2d.json"));
        QVERIFY(writeFile(tf,
                          "{\"kind\": \"tf2d\", \"attributes\": [\"value\", \"gradient-magnitude\"],\n"
                          " \"widgets\": [\n"
                          "  {\"shape\": \"triangle\", \"value\": 700, \"halfWidth\": 400, \"gradient\": [0, 2000], \"color\": [1, 0.9, 0.8], "
                          "\"opacity\": 0.8},\n"
                          "  {\"shape\": \"rectangle\", \"value\": [0, 100], \"gradient\": [0, 30], \"color\": [0.8, 0.3, 0.2], \"opacity\": 0.05},\n"
                          "  {\"shape\": \"gaussian\", \"centre\": [300, 200], \"sigma\": [80, 100], \"angle\": 20, \"color\": [0.2, 0.5, 1], "
                          "\"opacity\": 0.5}]}\n"));
        const QString out = m_dir.filePath(QStringLiteral("bone.png"));
        const auto run = cli({QStringLiteral("render"), QStringLiteral("sample:64"), QStringLiteral("--tf"), tf, QStringLiteral("--size"),
                              QStringLiteral("128x128"), QStringLiteral("-o"), out});
        QVERIFY2(run.code == 0, run.err.constData());
        const QImage image(out);
        QCOMPARE(image.size(), QSize(128, 128));
        QVERIFY2(litPixels(image) > 128 * 128 / 10, qPrintable(QString::number(litPixels(image))));
        // A widget list that is not one is named.
        const QString bad = m_dir.filePath(QStringLiteral("bad.tf2d.json"));
        QVERIFY(writeFile(bad, "{\"kind\": \"tf2d\", \"widgets\": [{\"shape\": \"hexagon\"}]}"));
        const auto refused = cli({QStringLiteral("render"), QStringLiteral("sample:64"), QStringLiteral("--tf"), bad, QStringLiteral("-o"), out});
        QCOMPARE(refused.code, 1);
        QVERIFY2(refused.err.contains("bad.tf2d.json") && refused.err.contains("hexagon"), refused.err.constData());
    }

    void slicersGradientOpacitySurvivesTheRoundTrip() {
        // A .vp as Slicer writes it: shading, lighting, scalar opacity, gradient opacity, colour.
        const QString vp = m_dir.filePath(QStringLiteral("ct.vp"));
        QVERIFY(writeFile(vp, "1\n1\n0.2\n0.9\n0.3\n10\n6 -1000 0 200 0.1 1500 0.9\n6 0 0 40 0.5 200 1\n8 -1000 0 0 0 1500 1 1 0.9\n"));
        const QString json = m_dir.filePath(QStringLiteral("ct.json"));
        const auto in = cli({QStringLiteral("tf"), QStringLiteral("convert"), vp, json});
        QVERIFY2(in.code == 0, in.err.constData());
        QVERIFY2(in.out.contains("kind tf2d"), in.out.constData());
        const QJsonObject tf = QJsonDocument::fromJson(readFile(json)).object();
        QCOMPARE(tf.value("kind").toString(), QStringLiteral("tf2d"));
        QCOMPARE(tf.value("separable").toObject().value("secondOpacity").toArray().size(), 3);
        const QString back = m_dir.filePath(QStringLiteral("back.vp"));
        const auto out = cli({QStringLiteral("tf"), QStringLiteral("convert"), json, back});
        QVERIFY2(out.code == 0, out.err.constData());
        const QList<QByteArray> lines = readFile(back).split('\n');
        QVERIFY(lines.size() > 7);
        QCOMPARE(lines[7].simplified(), QByteArray("6 0 0 40 0.5 200 1"));
        // A Slicer file is 1D times a gradient opacity: widgets do not fit and are refused.
        const QString box = m_dir.filePath(QStringLiteral("box.tf2d.json"));
        QVERIFY(writeFile(
            box, "{\"kind\": \"tf2d\", \"widgets\": [{\"shape\": \"rectangle\", \"value\": [0, 1], \"gradient\": [0, 1], \"opacity\": 1}]}"));
        const auto refused = cli({QStringLiteral("tf"), QStringLiteral("convert"), box, m_dir.filePath(QStringLiteral("box.vp"))});
        QCOMPARE(refused.code, 1);
        QVERIFY2(refused.err.contains("Slicer"), refused.err.constData());
    }

    void paraViewsBoxesConvertBothWays() {
        const QString state = QStringLiteral(TFD_SOURCE_DIR "/plugins/tf2d/tests/data/paraview-5.11-wavelet-two-boxes.pvsm");
        const QString json = m_dir.filePath(QStringLiteral("boxes.json"));
        const auto in = cli({QStringLiteral("tf"), QStringLiteral("convert"), state, json});
        QVERIFY2(in.code == 0, in.err.constData());
        QCOMPARE(QJsonDocument::fromJson(readFile(json)).object().value("widgets").toArray().size(), 2);
        const QString script = m_dir.filePath(QStringLiteral("boxes.py"));
        const auto out = cli({QStringLiteral("tf"), QStringLiteral("convert"), json, script});
        QVERIFY2(out.code == 0, out.err.constData());
        QVERIFY(readFile(script).contains("tf2d.Boxes = [40, 0, 100, 10, 1, 0, 0, 0.5, 150, 20, 60, 30, 0.2"));
        // Through ParaView itself: its pvbatch runs the script on a wavelet and saves its state,
        // which reads back as the same two boxes.
        const QString pvbatch = QStandardPaths::findExecutable(QStringLiteral("pvbatch"));
        if (pvbatch.isEmpty()) QFAIL("Debian's paraview (pvbatch) is not installed: the round trip through ParaView is not run");
        const QString driver = m_dir.filePath(QStringLiteral("driver.py"));
        QVERIFY(writeFile(driver,
                          "import sys\n"
                          "from paraview.simple import *\n"
                          "w = Wavelet()\n"
                          "d = Show(w, GetActiveViewOrCreate('RenderView'))\n"
                          "d.ColorArrayName = ['POINTS', 'RTData']\n"
                          "SetActiveSource(w)\n"
                          "exec(open(sys.argv[1]).read())\n"
                          "SaveState(sys.argv[2])\n"));
        const QString saved = m_dir.filePath(QStringLiteral("saved.pvsm"));
        // Debian's pvbatch renders through X: under Xvfb on a loaded machine it sometimes loses
        // its connection while opening the window and aborts (as test_export_paraview sees), so
        // that one failure is tried again; any other failure fails at once.
        QByteArray errors;
        int exitCode = -1;
        for (int attempt = 0; attempt < 3; ++attempt) {
            QProcess p;
            p.start(pvbatch, {driver, script, saved});
            QVERIFY(p.waitForFinished(120000));
            exitCode = p.exitCode();
            errors = p.readAllStandardError();
            if (exitCode == 0 || !errors.contains("bad X server connection")) break;
            qInfo("pvbatch lost its X connection (attempt %d); trying again", attempt + 1);
        }
        QVERIFY2(exitCode == 0, errors.constData());
        const QString again = m_dir.filePath(QStringLiteral("again.json"));
        QVERIFY(cli({QStringLiteral("tf"), QStringLiteral("convert"), saved, again}).code == 0);
        QCOMPARE(QJsonDocument::fromJson(readFile(again)).object().value("widgets"),
                 QJsonDocument::fromJson(readFile(json)).object().value("widgets"));
    }

    void histogramWritesTheImageAndItsAxes() {
        const QString out = m_dir.filePath(QStringLiteral("hist.png"));
        const auto run = cli({QStringLiteral("tf2d"), QStringLiteral("histogram"), QStringLiteral("sample:64"), QStringLiteral("--bins"),
                              QStringLiteral("128x64"), QStringLiteral("-o"), out, QStringLiteral("--json")});
        QVERIFY2(run.code == 0, run.err.constData());
        const QJsonObject j = QJsonDocument::fromJson(run.out).object();
        QCOMPARE(j.value("attributes").toArray(), (QJsonArray{QStringLiteral("value"), QStringLiteral("gradient-magnitude")}));
        QCOMPARE(j.value("bins").toArray(), (QJsonArray{128, 64}));
        QCOMPARE(j.value("y").toArray().at(0).toDouble(), 0.0);
        QVERIFY(j.value("y").toArray().at(1).toDouble() > 0.0);
        QVERIFY(j.value("occupied_bins").toDouble() > 100);
        QCOMPARE(QImage(out).size(), QSize(128, 64));
        const auto bad = cli({QStringLiteral("tf2d"), QStringLiteral("histogram"), QStringLiteral("sample:64"), QStringLiteral("--attributes"),
                              QStringLiteral("value,colour"), QStringLiteral("-o"), out});
        QCOMPARE(bad.code, 2);
        QVERIFY2(bad.err.contains("colour"), bad.err.constData());
    }
    // Issue 26, "Make visible" on a 2D widget, on ch2 (mricron's T1 MRI): the scalp's fat and the
    // white matter share values, so no 1D TF hides one and keeps the other; over value x occlusion
    // they part (the scalp borders air, the brain is buried). With the scalp's widget opaque the
    // brain's is hidden; made visible, it is most of what the view shows.
    void makeVisibleOnTheBrainsWidgetOfCh2() {
        TFD_REQUIRE_FILE(tfd::test::ch2Path(), "Debian's mricron-data");
        const QString tf = m_dir.filePath(QStringLiteral("ch2.tf2d.json"));
        QVERIFY(writeFile(tf,
                          "{\"kind\": \"tf2d\", \"attributes\": [\"value\", \"occlusion\"],\n"
                          " \"widgets\": [\n"
                          "  {\"shape\": \"rectangle\", \"value\": [60, 255], \"gradient\": [0, 0.42], \"color\": [1, 0.85, 0.7], "
                          "\"opacity\": 0.8, \"falloff\": 0.2},\n"
                          "  {\"shape\": \"rectangle\", \"value\": [95, 135], \"gradient\": [0.42, 1], \"color\": [0.6, 0.7, 1], "
                          "\"opacity\": 0.8, \"falloff\": 0.2}]}\n"));
        const QString out = m_dir.filePath(QStringLiteral("ch2-visible.tf2d.json"));
        const auto run = cli({QStringLiteral("tf2d"), QStringLiteral("visible"), tfd::test::ch2Path(), QStringLiteral("--tf"), tf,
                              QStringLiteral("--widget"), QStringLiteral("2"), QStringLiteral("-o"), out, QStringLiteral("--json")});
        QVERIFY2(run.code == 0, run.err.constData());
        const QJsonObject j = QJsonDocument::fromJson(run.out).object();
        qInfo("brain's widget: share %.3f -> %.3f (scalp's %.3f -> %.3f), %d evaluations, %.0f ms", j.value("before").toDouble(),
              j.value("after").toDouble(), j.value("sharesBefore").toArray().at(0).toDouble(), j.value("sharesAfter").toArray().at(0).toDouble(),
              j.value("evaluations").toInt(), j.value("milliseconds").toDouble());
        QVERIFY(j.value("before").toDouble() < 0.05);
        QVERIFY(j.value("after").toDouble() > 0.6);
        // The TF written is the same widgets, the scalp's lowered; it renders.
        const QJsonObject made = QJsonDocument::fromJson(readFile(out)).object();
        QCOMPARE(made.value("kind").toString(), QStringLiteral("tf2d"));
        const QJsonArray widgets = made.value("widgets").toArray();
        QCOMPARE(widgets.size(), 2);
        QVERIFY(widgets.at(0).toObject().value("opacity").toDouble() < 0.4);
        QCOMPARE(widgets.at(1).toObject().value("value").toArray(), (QJsonArray{95, 135}));
        for (const auto& [file, name] : {std::pair{tf, QStringLiteral("ch2-2d-before.png")}, std::pair{out, QStringLiteral("ch2-2d-after.png")}}) {
            const auto drawn = cli({QStringLiteral("render"), tfd::test::ch2Path(), QStringLiteral("--tf"), file, QStringLiteral("--size"),
                                    QStringLiteral("256x256"), QStringLiteral("-o"), QStringLiteral(TFD_TEST_OUTPUT_DIR "/") + name});
            QVERIFY2(drawn.code == 0, drawn.err.constData());
        }
        // Refusals name the problem: a widget the TF does not have, a TF that is not 2D.
        const auto missing = cli({QStringLiteral("tf2d"), QStringLiteral("visible"), tfd::test::ch2Path(), QStringLiteral("--tf"), tf,
                                  QStringLiteral("--widget"), QStringLiteral("3"), QStringLiteral("-o"), out});
        QCOMPARE(missing.code, 2);
        QVERIFY2(missing.err.contains("--widget") && missing.err.contains("2 widgets"), missing.err.constData());
        const QString oneD = m_dir.filePath(QStringLiteral("one.json"));
        QVERIFY(writeFile(oneD, "{\"kind\": \"tf1d\", \"range\": [0, 255], \"points\": [[0, 1, 1, 1, 0], [255, 1, 1, 1, 1]]}"));
        const auto notTwoD = cli({QStringLiteral("tf2d"), QStringLiteral("visible"), tfd::test::ch2Path(), QStringLiteral("--tf"), oneD,
                                  QStringLiteral("--widget"), QStringLiteral("1"), QStringLiteral("-o"), out});
        QCOMPARE(notTwoD.code, 1);
        QVERIFY2(notTwoD.err.contains("one.json") && notTwoD.err.contains("not a 2D TF"), notTwoD.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestTf2dCli)
#include "test_tf2d_cli.moc"
