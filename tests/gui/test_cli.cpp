// tfdesigner-cli as scripts use it: info (text and JSON), plugins, tf convert, and clear errors.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

#include "../data/SyntheticDicom.h"
#include "CliRun.h"

namespace {
using Run = tfd::test::CliRun;
using tfd::test::cli;
}  // namespace

class TestCli : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
private slots:
    void infoDescribesTheSample() {
        const Run text = cli({QStringLiteral("info")});
        QCOMPARE(text.code, 0);
        QVERIFY(text.out.contains("160 x 160 x 160"));
        QVERIFY(text.out.contains("int16"));
        const Run json = cli({QStringLiteral("info"), QStringLiteral("sample:40"), QStringLiteral("--json")});
        QCOMPARE(json.code, 0);
        const QJsonObject series = QJsonDocument::fromJson(json.out).object().value("series").toArray().first().toObject();
        QCOMPARE(series.value("dimensions").toArray(), (QJsonArray{40, 40, 40}));
        QCOMPARE(series.value("type").toString(), QStringLiteral("int16"));
        QCOMPARE(series.value("direction").toArray().size(), 9);
        QVERIFY(series.value("range").toArray()[0].toDouble() < -900);
    }

    void infoMemoryAccountsForTheVolume() {
        // 40^3 int16: the field's 128000 bytes, and the view's value texture in the same format.
        const Run json = cli({QStringLiteral("info"), QStringLiteral("sample:40"), QStringLiteral("--json"), QStringLiteral("--memory")});
        QCOMPARE(json.code, 0);
        const QJsonObject memory = QJsonDocument::fromJson(json.out).object().value("series").toArray().first().toObject().value("memory").toObject();
        QCOMPARE(memory.value("totalBytes").toDouble(), 40.0 * 40 * 40 * 2);
        QVERIFY(memory.value("peakResidentBytes").toDouble() > memory.value("totalBytes").toDouble());
        for (const char* where : {"hardwareGpu", "softwareRasteriser"}) {
            const QJsonArray items = memory.value(QLatin1String(where)).toObject().value("items").toArray();
            QVERIFY2(!items.isEmpty(), where);
            QCOMPARE(items.first().toObject().value("what").toString(), QStringLiteral("value texture (R16_SNORM)"));
            QCOMPARE(items.first().toObject().value("bytes").toDouble(), 40.0 * 40 * 40 * 2);
        }
        const Run text = cli({QStringLiteral("info"), QStringLiteral("sample:40"), QStringLiteral("--memory")});
        QVERIFY(text.out.contains("Memory held (2.00 B a voxel)"));
        QVERIFY(text.out.contains("The 3D view adds, on a hardware GPU:"));
    }

    void infoAndConvertOnADicomFolder() {
        QString error;
        QVERIFY2(!synthetic::writeAll(m_dir.filePath(QStringLiteral("dicom")), &error).isEmpty(), qPrintable(error));
        const QString twoSeries = m_dir.filePath(QStringLiteral("dicom/two_series"));
        const Run info = cli({QStringLiteral("info"), twoSeries, QStringLiteral("--json")});
        QCOMPARE(info.code, 0);
        const QJsonObject doc = QJsonDocument::fromJson(info.out).object();
        const QJsonArray series = doc.value("series").toArray();
        QCOMPARE(series.size(), 2);
        QCOMPARE(series[1].toObject().value("index").toInt(), 1);
        QCOMPARE(series[1].toObject().value("files").toInt(), 8);
        QCOMPARE(series[1].toObject().value("dimensions").toArray(), (QJsonArray{20, 20, 8}));
        QCOMPARE(series[0].toObject().value("modality").toString(), QStringLiteral("CT"));
        QCOMPARE(series[0].toObject().value("range").toArray().size(), 2);
        QCOMPARE(doc.value("skipped").toArray().size(), 0);
        // Skipped files: one entry each, with the file and the reason.
        const Run shuffled = cli({QStringLiteral("info"), m_dir.filePath(QStringLiteral("dicom/shuffled")), QStringLiteral("--json")});
        const QJsonArray skipped = QJsonDocument::fromJson(shuffled.out).object().value("skipped").toArray();
        QCOMPARE(skipped.size(), 2);
        QVERIFY(skipped[0].toObject().value("file").toString().endsWith(QStringLiteral("EMPTY")));
        QVERIFY(skipped[0].toObject().value("reason").toString().contains(QStringLiteral("empty")));
        // convert --series writes that series, with its geometry, for other tools.
        const QString out = m_dir.filePath(QStringLiteral("second.nii.gz"));
        const Run convert = cli({QStringLiteral("convert"), twoSeries, QStringLiteral("--series"), QStringLiteral("1"), QStringLiteral("-o"), out});
        QCOMPARE(convert.code, 0);
        const Run back = cli({QStringLiteral("info"), out, QStringLiteral("--json")});
        const QJsonObject written = QJsonDocument::fromJson(back.out).object().value("series").toArray().first().toObject();
        QCOMPARE(written.value("dimensions").toArray(), (QJsonArray{20, 20, 8}));
        QCOMPARE(written.value("origin").toArray(), series[1].toObject().value("origin").toArray());
        const Run bad = cli({QStringLiteral("convert"), twoSeries, QStringLiteral("--series"), QStringLiteral("7"), QStringLiteral("-o"), out});
        QCOMPARE(bad.code, 1);
        QVERIFY2(bad.err.contains("no series 7"), bad.err.constData());
        // Every series from one scan: --all with {index} in the name.
        const QString pattern = m_dir.filePath(QStringLiteral("all_{index}_{number}.nrrd"));
        const Run all = cli({QStringLiteral("convert"), twoSeries, QStringLiteral("--all"), QStringLiteral("-o"), pattern});
        QCOMPARE(all.code, 0);
        QVERIFY(QFileInfo::exists(m_dir.filePath(QStringLiteral("all_0_1.nrrd"))));
        QVERIFY(QFileInfo::exists(m_dir.filePath(QStringLiteral("all_1_2.nrrd"))));
        QCOMPARE(all.err.count(QByteArray("scanning ") + QFile::encodeName(twoSeries) + " 100%"), 1);  // one scan for both series
        const Run noPattern = cli(
            {QStringLiteral("convert"), twoSeries, QStringLiteral("--series"), QStringLiteral("0,1"), QStringLiteral("-o"), out});
        QCOMPARE(noPattern.code, 2);
        QVERIFY(noPattern.err.contains("{index}"));
        // A 4D series: its volumes named in info, one of them alone with --volume.
        const Run phases = cli({QStringLiteral("info"), m_dir.filePath(QStringLiteral("dicom/two_phases")), QStringLiteral("--json")});
        const QJsonObject four = QJsonDocument::fromJson(phases.out).object().value("series").toArray().first().toObject();
        QCOMPARE(four.value("volumes").toArray(), (QJsonArray{QStringLiteral("trigger time 0 ms"), QStringLiteral("trigger time 400 ms")}));
        QCOMPARE(four.value("corrections").toArray().first().toObject().value("kind").toString(), QStringLiteral("4d"));
        const QString one = m_dir.filePath(QStringLiteral("phase1.nrrd"));
        QCOMPARE(cli({QStringLiteral("convert"), m_dir.filePath(QStringLiteral("dicom/two_phases")), QStringLiteral("--series"), QStringLiteral("0"),
                      QStringLiteral("--volume"), QStringLiteral("1"), QStringLiteral("-o"), one})
                     .code,
                 0);
        const Run back1 = cli({QStringLiteral("info"), one, QStringLiteral("--json")});
        QCOMPARE(QJsonDocument::fromJson(back1.out).object().value("series").toArray().first().toObject().value("fields").toArray().size(), 1);
        // The corrections a tilted series went through, for scripts.
        const Run tilt = cli({QStringLiteral("info"), m_dir.filePath(QStringLiteral("dicom/tilt")), QStringLiteral("--json")});
        QStringList kinds;
        for (const auto& c : QJsonDocument::fromJson(tilt.out).object().value("series").toArray().first().toObject().value("corrections").toArray())
            kinds << c.toObject().value("kind").toString();
        QCOMPARE(kinds, (QStringList{QStringLiteral("sheared"), QStringLiteral("grid-grown")}));
        const Run raw = cli({QStringLiteral("info"), out, QStringLiteral("--raw"), QStringLiteral("bad")});
        QCOMPARE(raw.code, 2);
        QVERIFY(raw.err.contains("--raw"));
    }

    void renderWritesAnImageWithoutADisplay() {
        const QString png = m_dir.filePath(QStringLiteral("render.png"));
        const Run r = cli({QStringLiteral("render"), QStringLiteral("sample:48"), QStringLiteral("-o"), png, QStringLiteral("--size"),
                           QStringLiteral("160x120"), QStringLiteral("--azimuth"), QStringLiteral("75"), QStringLiteral("--shading")});
        QCOMPARE(r.code, 0);
        const QImage image(png);
        QCOMPARE(image.size(), QSize(160, 120));
        QVERIFY(image.pixelColor(80, 60) != image.pixelColor(2, 2));  // the volume shows over the background
        const Run bad = cli(
            {QStringLiteral("render"), QStringLiteral("sample:48"), QStringLiteral("-o"), png, QStringLiteral("--size"), QStringLiteral("big")});
        QCOMPARE(bad.code, 2);
        QVERIFY(bad.err.contains("--size"));
        // --legend: the same image with a scalar bar at the right edge, the middle untouched.
        const QString legend = m_dir.filePath(QStringLiteral("legend.png"));
        QCOMPARE(cli({QStringLiteral("render"), QStringLiteral("sample:48"), QStringLiteral("-o"), legend, QStringLiteral("--size"),
                      QStringLiteral("160x120"), QStringLiteral("--azimuth"), QStringLiteral("75"), QStringLiteral("--shading"),
                      QStringLiteral("--legend")})
                     .code,
                 0);
        const QImage withLegend(legend);
        int right = 0, middle = 0;
        for (int y = 0; y < 120; ++y)
            for (int x = 0; x < 160; ++x) (x >= 80 ? right : middle) += withLegend.pixel(x, y) != image.pixel(x, y);
        QVERIFY2(right > 200, qPrintable(QString::number(right)));
        QCOMPARE(middle, 0);
        // --blend mip: a maximum intensity projection, not the composited picture; a mode that is
        // not one is refused by name.
        const QString mip = m_dir.filePath(QStringLiteral("mip.png"));
        QCOMPARE(cli({QStringLiteral("render"), QStringLiteral("sample:48"), QStringLiteral("-o"), mip, QStringLiteral("--size"),
                      QStringLiteral("160x120"), QStringLiteral("--azimuth"), QStringLiteral("75"), QStringLiteral("--blend"), QStringLiteral("mip")})
                     .code,
                 0);
        const QImage projected(mip);
        int differ = 0;
        for (int y = 0; y < 120; ++y)
            for (int x = 0; x < 160; ++x) differ += projected.pixel(x, y) != image.pixel(x, y);
        QVERIFY2(differ > 160 * 120 / 20, qPrintable(QString::number(differ)));
        const Run badBlend = cli({QStringLiteral("render"), QStringLiteral("sample:48"), QStringLiteral("-o"), mip, QStringLiteral("--blend"),
                                  QStringLiteral("brightest")});
        QCOMPARE(badBlend.code, 2);
        QVERIFY2(badBlend.err.contains("brightest"), badBlend.err.constData());
        // --crop: the left half of the columns kept, so the image's other half is background; the
        // same box scooped out (--crop-outside) shows it again; bounds off the grid are refused.
        const QString cropped = m_dir.filePath(QStringLiteral("crop.png"));
        auto render = [&](const QStringList& extra) {
            return cli(QStringList{QStringLiteral("render"), QStringLiteral("sample:48"), QStringLiteral("-o"), cropped, QStringLiteral("--size"),
                                   QStringLiteral("160x120"), QStringLiteral("--azimuth"), QStringLiteral("0"), QStringLiteral("--elevation"),
                                   QStringLiteral("0")} +
                       extra);
        };
        QCOMPARE(render({}).code, 0);
        const QImage front(cropped);
        const Run keptRun = render({QStringLiteral("--crop"), QStringLiteral("0,23,0,47,0,47")});
        QVERIFY2(keptRun.code == 0, keptRun.err.constData());
        const QImage kept(cropped);
        QVERIFY2(render({QStringLiteral("--crop"), QStringLiteral("0,23,0,47,0,47"), QStringLiteral("--crop-outside")}).code == 0, "crop-outside");
        const QImage scooped(cropped);
        int keptLit = 0, scoopedLit = 0, frontLit = 0;
        const QRgb bg = front.pixel(1, 1);
        for (int y = 0; y < 120; ++y)
            for (int x = 0; x < 160; ++x) {
                frontLit += front.pixel(x, y) != bg;
                keptLit += kept.pixel(x, y) != bg;
                scoopedLit += scooped.pixel(x, y) != bg;
            }
        qInfo("lit pixels: %d whole, %d kept half, %d the other half", frontLit, keptLit, scoopedLit);
        QVERIFY(keptLit > frontLit / 4 && keptLit < frontLit * 3 / 4);
        QVERIFY(scoopedLit > frontLit / 4 && scoopedLit < frontLit * 3 / 4);
        const Run offGrid = render({QStringLiteral("--crop"), QStringLiteral("0,60,0,47,0,47")});
        QCOMPARE(offGrid.code, 2);
        QVERIFY2(offGrid.err.contains("0-47"), offGrid.err.constData());
        const Run notSix = render({QStringLiteral("--crop"), QStringLiteral("1,2,3")});
        QCOMPARE(notSix.code, 2);
        QVERIFY2(notSix.err.contains("six voxel indices"), notSix.err.constData());
        QCOMPARE(render({QStringLiteral("--crop-outside")}).code, 2);
        // --plane: through the centre, removing the viewer's right half (+x, the patient's left,
        // from the front); with a second removing the top, --planes-remove all cuts only the
        // upper right quarter out.
        QVERIFY(render({QStringLiteral("--plane"), QStringLiteral("0,0,0,1,0,0")}).code == 0);
        const QImage halfPlane(cropped);
        QVERIFY(render({QStringLiteral("--plane"), QStringLiteral("0,0,0,1,0,0"), QStringLiteral("--plane"), QStringLiteral("0,0,0,0,0,1"),
                        QStringLiteral("--planes-remove"), QStringLiteral("all")})
                    .code == 0);
        const QImage wedge(cropped);
        int halfRight = 0, halfLeft = 0, wedgeUpperRight = 0, wedgeLowerRight = 0;
        for (int y = 0; y < 120; ++y)
            for (int x = 0; x < 160; ++x) {
                // A few pixels either side of the centre lines are left out: the cut's edge.
                const bool lit = halfPlane.pixel(x, y) != bg, wedgeLit = wedge.pixel(x, y) != bg;
                if (x > 84) halfRight += lit;
                if (x < 76) halfLeft += lit;
                if (x > 84 && y < 56) wedgeUpperRight += wedgeLit;
                if (x > 84 && y > 64) wedgeLowerRight += wedgeLit;
            }
        qInfo("--plane: %d lit right, %d left; the wedge: %d upper right, %d lower right", halfRight, halfLeft, wedgeUpperRight, wedgeLowerRight);
        QCOMPARE(halfRight, 0);
        QVERIFY(halfLeft > 200);
        QCOMPARE(wedgeUpperRight, 0);
        QVERIFY(wedgeLowerRight > 100);
        const Run badPlane = render({QStringLiteral("--plane"), QStringLiteral("0,0,0,0,0,0")});
        QCOMPARE(badPlane.code, 2);
        QVERIFY2(badPlane.err.contains("not zero"), badPlane.err.constData());
        QCOMPARE(render({QStringLiteral("--planes-remove"), QStringLiteral("some")}).code, 2);
        // --ao and --shadows (issue 25 item 5): shaded under the Studio kit, each changes the
        // picture; a strength outside 0 to 1 is refused by name; without --shading a note says so.
        const QStringList studio{QStringLiteral("--shading"), QStringLiteral("--lights"), QStringLiteral("studio")};
        QCOMPARE(render(studio).code, 0);
        const QImage plainShaded(cropped);
        QCOMPARE(render(studio + QStringList{QStringLiteral("--ao"), QStringLiteral("1")}).code, 0);
        const QImage occluded(cropped);
        QCOMPARE(render(studio + QStringList{QStringLiteral("--shadows"), QStringLiteral("1")}).code, 0);
        const QImage shadowed(cropped);
        QVERIFY(occluded != plainShaded);
        QVERIFY(shadowed != plainShaded && shadowed != occluded);
        const Run badStrength = render(studio + QStringList{QStringLiteral("--shadows"), QStringLiteral("1.5")});
        QCOMPARE(badStrength.code, 2);
        QVERIFY2(badStrength.err.contains("--shadows") && badStrength.err.contains("1.5"), badStrength.err.constData());
        const Run unshaded = render({QStringLiteral("--ao"), QStringLiteral("0.5")});
        QCOMPARE(unshaded.code, 0);
        QVERIFY2(unshaded.err.contains("--shading"), unshaded.err.constData());
    }

    void movieWritesATurntable() {
        const QString webm = m_dir.filePath(QStringLiteral("turn.webm"));
        const Run r = cli({QStringLiteral("movie"), QStringLiteral("sample:32"), QStringLiteral("-o"), webm, QStringLiteral("--frames"),
                           QStringLiteral("8"), QStringLiteral("--size"), QStringLiteral("64x48"), QStringLiteral("--legend")});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(r.out.contains("8 frames of 64 x 48"));
        QVERIFY(QFileInfo(webm).size() > 500);
        const QString frames = m_dir.filePath(QStringLiteral("sweep"));
        QCOMPARE(cli({QStringLiteral("movie"), QStringLiteral("sample:32"), QStringLiteral("-o"), frames, QStringLiteral("--frames"),
                      QStringLiteral("3"), QStringLiteral("--size"), QStringLiteral("32x32"), QStringLiteral("--motion"), QStringLiteral("clip")})
                     .code,
                 0);
        QCOMPARE(QDir(frames).entryList({QStringLiteral("frame-*.png")}).size(), 3);
        const Run badPath = cli(
            {QStringLiteral("movie"), QStringLiteral("sample:32"), QStringLiteral("-o"), m_dir.filePath(QStringLiteral("x.avi"))});
        QCOMPARE(badPath.code, 2);
        QVERIFY(badPath.err.contains("x.avi"));
        const Run badMotion = cli(
            {QStringLiteral("movie"), QStringLiteral("sample:32"), QStringLiteral("-o"), webm, QStringLiteral("--motion"), QStringLiteral("spin")});
        QCOMPARE(badMotion.code, 2);
        QVERIFY(badMotion.err.contains("--motion"));
    }

    void errorsNameTheProblem() {
        const Run missing = cli({QStringLiteral("info"), QStringLiteral("/no/such/scan.nrrd")});
        QCOMPARE(missing.code, 1);
        QVERIFY(missing.err.contains("/no/such/scan.nrrd"));
        const Run unknown = cli({QStringLiteral("frobnicate")});
        QCOMPARE(unknown.code, 2);
        QVERIFY(unknown.err.contains("frobnicate"));
        const Run version = cli({QStringLiteral("--version")});
        QCOMPARE(version.code, 0);
        QVERIFY(version.out.contains("0."));
    }

    void tfConvertBetweenFormats() {
        const QString vp = m_dir.filePath(QStringLiteral("ct.vp"));
        QFile f(vp);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("1\n1\n0.9\n0.1\n0.2\n10\n6 -1000 0 300 0.5 3000 1\n4 0 1 255 1\n12 -1000 0 0 0 300 1 0 0 3000 1 1 1\n");
        f.close();
        const QString tfi = m_dir.filePath(QStringLiteral("ct.tfi"));
        const QString dt = m_dir.filePath(QStringLiteral("ct.1dt"));
        QCOMPARE(cli({QStringLiteral("tf"), QStringLiteral("convert"), vp, tfi}).code, 0);
        const Run second = cli(
            {QStringLiteral("tf"), QStringLiteral("convert"), tfi, dt, QStringLiteral("--range"), QStringLiteral("-1000"), QStringLiteral("3000")});
        QCOMPARE(second.code, 0);
        QVERIFY(second.out.contains("[-1000, 3000]"));
        QFile d(dt);
        QVERIFY(d.open(QIODevice::ReadOnly));
        QCOMPARE(d.readLine().trimmed(), QByteArray("4001"));  // one entry per HU
        const QString pv = m_dir.filePath(QStringLiteral("out.json"));
        QCOMPARE(cli({QStringLiteral("tf"), QStringLiteral("convert"), vp, pv, QStringLiteral("--format"), QStringLiteral("paraview")}).code, 0);
        QVERIFY(QJsonDocument::fromJson([&] {
                    QFile p(pv);
                    p.open(QIODevice::ReadOnly);
                    return p.readAll();
                }())
                    .isArray());
        const Run bad = cli({QStringLiteral("tf"), QStringLiteral("convert"), vp, m_dir.filePath(QStringLiteral("x.png"))});
        QCOMPARE(bad.code, 1);
        QVERIFY(bad.err.contains("unknown transfer function format"));
        QCOMPARE(cli({QStringLiteral("tf"), QStringLiteral("convert"), vp}).code, 2);

        // Voreen's 8-bit colours: the export says what it could not keep.
        const Run lossy = cli({QStringLiteral("tf"), QStringLiteral("convert"), vp, m_dir.filePath(QStringLiteral("again.tfi"))});
        QCOMPARE(lossy.code, 0);
        QVERIFY2(lossy.err.contains("cannot hold") && lossy.err.contains("1/255"), lossy.err.constData());
        QVERIFY(
            !cli({QStringLiteral("tf"), QStringLiteral("convert"), vp, m_dir.filePath(QStringLiteral("again.vp.json"))}).err.contains("cannot hold"));
    }

    void tfConvertPicksAParaViewMapByName() {
        const QString presets = m_dir.filePath(QStringLiteral("presets.json"));
        QFile f(presets);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(
            "[{\"Name\": \"grey\", \"RGBPoints\": [0, 0, 0, 0, 1, 1, 1, 1]},"
            " {\"Name\": \"cool warm\", \"ColorSpace\": \"Diverging\", \"RGBPoints\": [0, 0.23, 0.299, 0.754, 1, 0.706, 0.016, 0.150]}]");
        f.close();
        const QString out = m_dir.filePath(QStringLiteral("picked.json"));
        const Run first = cli({QStringLiteral("tf"), QStringLiteral("convert"), presets, out});
        QCOMPARE(first.code, 0);
        QVERIFY2(first.err.contains("holds 2 colour maps") && first.err.contains("cool warm"), first.err.constData());
        QVERIFY(first.out.contains("2 points"));
        const Run picked = cli({QStringLiteral("tf"), QStringLiteral("convert"), presets, out, QStringLiteral("--map"), QStringLiteral("cool warm")});
        QCOMPARE(picked.code, 0);
        QVERIFY(picked.err.isEmpty());
        QVERIFY2(!picked.out.contains(" 2 points"), picked.out.constData());  // the diverging curve needs more than its 2 nodes
        const Run missing = cli({QStringLiteral("tf"), QStringLiteral("convert"), presets, out, QStringLiteral("--map"), QStringLiteral("nope")});
        QCOMPARE(missing.code, 1);
        QVERIFY(missing.err.contains("no map named \"nope\""));
    }

    void boundaryPrintsTheAnalysisAsJson() {
        const Run run = cli({QStringLiteral("boundary"), QStringLiteral("sample:48"), QStringLiteral("--json")});
        QCOMPARE(run.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(run.out).object();
        QVERIFY(o.value("sigma").toDouble() > 0.0);
        const int n = int(o.value("values").toArray().size());
        QVERIFY(n > 10);
        for (const char* key : {"g", "h", "p"}) QCOMPARE(int(o.value(key).toArray().size()), n);  // aligned by bin
        QVERIFY(!o.value("boundary_values").toArray().isEmpty());
        const double lo = o.value("values").toArray().first().toDouble(), hi = o.value("values").toArray().last().toDouble();
        for (const auto& v : o.value("boundary_values").toArray()) QVERIFY(v.toDouble() >= lo && v.toDouble() <= hi);
        // Distinct boundaries: intervals inside the range, centre inside, between two materials.
        const QJsonArray boundaries = o.value("boundaries").toArray();
        QVERIFY(!boundaries.isEmpty());
        for (const auto& v : boundaries) {
            const QJsonObject b = v.toObject();
            QVERIFY(b.value("lower").toDouble() <= b.value("centre").toDouble() && b.value("centre").toDouble() <= b.value("upper").toDouble());
            QVERIFY(b.value("below").toDouble() < b.value("lower").toDouble() && b.value("upper").toDouble() < b.value("above").toDouble());
            QVERIFY(b.value("strength").toDouble() > 0);
            QCOMPARE(b.value("width").toDouble(), b.value("upper").toDouble() - b.value("lower").toDouble());
        }
        QVERIFY(o.value("materials").toArray().size() >= 2);
        QVERIFY(o.value("sigma_mm").toDouble() > 0);
    }

    void galleryWritesAContactSheet() {
        const QString sheet = m_dir.filePath(QStringLiteral("sheet.png"));
        const QString tfDir = m_dir.filePath(QStringLiteral("tiles"));
        const Run run = cli({QStringLiteral("gallery"), QStringLiteral("sample:40"), QStringLiteral("--seed"), QStringLiteral("5"),
                             QStringLiteral("--count"), QStringLiteral("9"), QStringLiteral("-o"), sheet, QStringLiteral("--tf-dir"), tfDir,
                             QStringLiteral("--json")});
        QCOMPARE(run.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(run.out).object();
        const QJsonArray tiles = o.value("tiles").toArray();
        // Each tile's TF as a file `render --tf` reads, named in the JSON.
        for (int i = 0; i < tiles.size(); ++i) {
            const QString file = tiles.at(i).toObject().value("file").toString();
            QCOMPARE(file, QDir(tfDir).filePath(QStringLiteral("tile-%1.json").arg(i + 1, 2, 10, QLatin1Char('0'))));
            QVERIFY(QFile::exists(file));
        }
        const Run drawn = cli({QStringLiteral("render"), QStringLiteral("sample:40"), QStringLiteral("--tf"),
                               tiles.at(0).toObject().value("file").toString(), QStringLiteral("--size"), QStringLiteral("64x64"),
                               QStringLiteral("-o"), m_dir.filePath(QStringLiteral("tile1.png"))});
        QVERIFY2(drawn.code == 0, drawn.err.constData());
        // At most the tiles asked for; near-duplicates fold into one tile with their count.
        QVERIFY2(tiles.size() >= 2 && tiles.size() <= 9, run.out.constData());
        int folded = 0;
        for (const auto& t : tiles) folded += t.toObject().value("count").toInt();
        QVERIFY(folded >= tiles.size());
        QCOMPARE(o.value("distinct_looks").toInt() <= tiles.size(), true);
        // Every boundary alone in one tile at least.
        for (int b = 0; b < o.value("boundaries").toInt(); ++b)
            QVERIFY2(std::any_of(tiles.begin(), tiles.end(),
                                 [&](const QJsonValue& t) {
                                     return t.toObject().value("boundaries").toArray() == QJsonArray{b} &&
                                            t.toObject().value("materials").toArray().isEmpty();
                                 }),
                     qPrintable(QStringLiteral("boundary %1").arg(b)));
        const QImage image(sheet);
        const int columns = int(std::ceil(std::sqrt(double(tiles.size())))), rows = int((tiles.size() + columns - 1) / columns);
        QCOMPARE(image.size(), QSize(columns * 132 + 4, rows * (132 + 14) + 4));  // 128 px tiles, 4 px gaps, 14 px captions
        // The same seed gives the same sheet.
        const QString again = m_dir.filePath(QStringLiteral("again.png"));
        QCOMPARE(cli({QStringLiteral("gallery"), QStringLiteral("sample:40"), QStringLiteral("--seed"), QStringLiteral("5"),
                      QStringLiteral("--count"), QStringLiteral("9"), QStringLiteral("-o"), again})
                     .code,
                 0);
        QCOMPARE(QImage(again), image);
        QCOMPARE(cli({QStringLiteral("gallery"), QStringLiteral("sample:40")}).code, 2);  // no -o
        const Run palette = cli({QStringLiteral("gallery"), QStringLiteral("sample:40"), QStringLiteral("--palette"), QStringLiteral("pastel"),
                                 QStringLiteral("-o"), again});
        QCOMPARE(palette.code, 2);
        QVERIFY(palette.err.contains("--palette"));
    }

    void pluginsListsTheBundledOnes() {
        const Run run = cli({QStringLiteral("plugins"), QStringLiteral("--json")});
        QCOMPARE(run.code, 0);
        QStringList ids;
        for (const auto& p : QJsonDocument::fromJson(run.out).object().value("plugins").toArray())
            if (p.toObject().value("loaded").toBool()) ids << p.toObject().value("id").toString();
        QVERIFY(ids.contains(QStringLiteral("org.tfdesigner.manual")));
        QVERIFY(ids.contains(QStringLiteral("org.tfdesigner.history")));
    }

    void benchRenderTimesAFrame() {
        // The benchmark command as scripts/bench runs it, reduced to one small frame: it draws the
        // volume with the GL back-end it names and reports every figure.
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QFAIL("bench-render needs a display (ctest runs under xvfb-run in scripts/test)");
        const Run run = cli({QStringLiteral("bench-render"), QStringLiteral("--volume"), QStringLiteral("sample:48"), QStringLiteral("--frames"),
                             QStringLiteral("1"), QStringLiteral("--size"), QStringLiteral("96"), QStringLiteral("--json")});
        QVERIFY2(run.code == 0, run.err.constData());
        const QJsonObject j = QJsonDocument::fromJson(run.out).object();
        QCOMPARE(j.value("backend").toString(), QStringLiteral("raycast"));
        QCOMPARE(j.value("size").toArray(), (QJsonArray{96, 96}));
        QVERIFY(j.value("msPerFrame").toDouble() > 0.0);
        QVERIFY(j.value("editToFrameMs").toDouble() > 0.0);
        QVERIFY(j.value("thumbnails36Ms").toDouble() > 0.0);
        QVERIFY2(j.value("litPixels").toInt() > 96 * 96 / 10, run.out.constData());
        QVERIFY(!j.value("renderer").toString().isEmpty());
        // Its memory account: the field and the view's value texture in its own format.
        const QJsonObject memory = j.value("memory").toObject();
        QCOMPARE(memory.value("textureBytes").toDouble() >= 48.0 * 48 * 48 * 2, true);
        QVERIFY(j.value("peakResidentBytesGl").toDouble() > 0.0);
    }

    void helpListsThePluginsCommands() {
        const Run run = cli({QStringLiteral("--help")});
        QCOMPARE(run.code, 0);
        QVERIFY(run.out.contains("Commands from plugins:"));
        for (const char* command : {"boundary [PATH] [--json]", "gallery [PATH]", "som train VOLUME", "som reduce VOLUME", "tf2d histogram VOLUME",
                                    "visibility VOLUME --tf TF", "visible VOLUME --tf TF", "classify VOLUME", "label-tf LABELS"})
            QVERIFY2(run.out.contains(command), command);
        QVERIFY(run.out.contains("[org.tfdesigner.som]"));
        QVERIFY(run.out.contains("--plugin-path"));
        const Run plugins = cli({QStringLiteral("plugins"), QStringLiteral("--json")});
        QStringList commands;
        for (const auto& c : QJsonDocument::fromJson(plugins.out).object().value("commands").toArray())
            commands << c.toObject().value("name").toString();
        commands.sort();
        QCOMPARE(commands, (QStringList{QStringLiteral("boundary"), QStringLiteral("classify"), QStringLiteral("gallery"), QStringLiteral("label-tf"),
                                        QStringLiteral("som"), QStringLiteral("tf2d"), QStringLiteral("visibility"), QStringLiteral("visible")}));
    }

    void aMissingPluginsCommandNamesThePlugin() {
        // An empty plugin path loads nothing: the SOM designer's command is not there, and the
        // message says which plugin provides it (found by its metadata where the CLI looks by
        // default) and why it is not loaded.
        QTemporaryDir empty;
        const Run run = cli({QStringLiteral("--plugin-path"), empty.path(), QStringLiteral("som"), QStringLiteral("train"),
                             QStringLiteral("sample:16"), QStringLiteral("-o"), m_dir.filePath(QStringLiteral("none.json"))});
        QCOMPARE(run.code, 2);
        QVERIFY2(run.err.contains("\"som\"") && run.err.contains("SOM Map Designer") && run.err.contains("org.tfdesigner.som") &&
                     run.err.contains("not loaded"),
                 run.err.constData());
        QVERIFY2(run.err.contains(empty.path().toUtf8()), run.err.constData());
        // Its help says no plugin gives commands there.
        const Run help = cli({QStringLiteral("--plugin-path"), empty.path(), QStringLiteral("--help")});
        QVERIFY(help.out.contains("(none: no loaded plugin provides a command)"));
        // A command nobody provides.
        const Run unknown = cli({QStringLiteral("frobnicate")});
        QCOMPARE(unknown.code, 2);
        QVERIFY2(unknown.err.contains("Unknown command \"frobnicate\""), unknown.err.constData());
        // Without the SOM plugin its TF kind cannot be read for rendering: the message names it.
        const QString tf = m_dir.filePath(QStringLiteral("map-tf.json"));
        QFile f(tf);
        QVERIFY(f.open(QIODevice::WriteOnly));
        const QJsonObject mapTf{{"kind", "som-map"},
                                {"map", "grid"},
                                {"resolution", 8},
                                {"coordinates", "x"},
                                {"rgba16", QString::fromLatin1(qCompress(QByteArray(8 * 8 * 8, '\0')).toBase64())}};
        f.write(QJsonDocument(mapTf).toJson());
        f.close();
        const Run render = cli({QStringLiteral("--plugin-path"), empty.path(), QStringLiteral("render"), QStringLiteral("sample:16"),
                                QStringLiteral("--tf"), tf, QStringLiteral("-o"), m_dir.filePath(QStringLiteral("x.png"))});
        QCOMPARE(render.code, 1);
        // ... and which plugin provides it, found by its metadata, and why that one is not loaded.
        QVERIFY2(render.err.contains("som-map") && render.err.contains("org.tfdesigner.som") && render.err.contains("not loaded") &&
                     render.err.contains(empty.path().toUtf8()),
                 render.err.constData());
        const Run convert = cli({QStringLiteral("--plugin-path"), empty.path(), QStringLiteral("tf"), QStringLiteral("convert"), tf,
                                 m_dir.filePath(QStringLiteral("map-tf.vp"))});
        QCOMPARE(convert.code, 1);
        QVERIFY2(convert.err.contains("som-map") && convert.err.contains("SOM Map Designer"), convert.err.constData());
        // With the plugin the kind reads, and rendering says what is missing: its coordinates.
        const Run withPlugin = cli({QStringLiteral("render"), QStringLiteral("sample:16"), QStringLiteral("--tf"), tf, QStringLiteral("-o"),
                                    m_dir.filePath(QStringLiteral("y.png"))});
        QCOMPARE(withPlugin.code, 1);
        QVERIFY2(withPlugin.err.contains("som-map") && withPlugin.err.contains("coordinates"), withPlugin.err.constData());
    }

    void somTrainThenReduce() {
        const QString map = m_dir.filePath(QStringLiteral("map.json"));
        const Run train = cli({QStringLiteral("som"), QStringLiteral("train"), QStringLiteral("sample:32"), QStringLiteral("--attributes"),
                               QStringLiteral("scalar,gradient,d2"), QStringLiteral("--weights"), QStringLiteral("1,1,0.7"), QStringLiteral("--map"),
                               QStringLiteral("grid:8x8"), QStringLiteral("--steps1"), QStringLiteral("20000"), QStringLiteral("--steps2"),
                               QStringLiteral("10000"), QStringLiteral("--seed"), QStringLiteral("4"), QStringLiteral("-o"), map});
        QVERIFY2(train.code == 0, train.err.constData());
        QVERIFY(train.out.contains("stage 1: 20000 steps"));
        QVERIFY(train.out.contains("QE"));
        QVERIFY(train.out.contains("TE"));
        QFile f(map);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject model = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(model.value("format").toString(), QStringLiteral("tfdesigner-som"));
        QCOMPARE(model.value("map").toObject().value("topology").toString(), QStringLiteral("grid:8x8"));
        QCOMPARE(model.value("map").toObject().value("weights").toArray().size(), 8 * 8 * 3);

        const QString coords = m_dir.filePath(QStringLiteral("coords.nrrd"));
        const Run reduce = cli({QStringLiteral("som"), QStringLiteral("reduce"), QStringLiteral("sample:32"), map, QStringLiteral("-o"), coords});
        QVERIFY2(reduce.code == 0, reduce.err.constData());
        QFile c(coords);
        QVERIFY(c.open(QIODevice::ReadOnly));
        const QByteArray all = c.readAll();
        const qsizetype headerEnd = all.indexOf("\n\n") + 2;
        const QByteArray header = all.left(headerEnd);
        QVERIFY(header.startsWith("NRRD0005"));
        QVERIFY(header.contains("sizes: 3 32 32 32"));
        QVERIFY(header.contains("type: uint16"));
        QCOMPARE(all.size() - headerEnd, qsizetype(32 * 32 * 32 * 3 * 2));
        // The coordinates themselves (3 x uint16 per voxel, little-endian, x fastest): voxels
        // spread over the 8 x 8 map, not a constant; the background corner and the phantom's
        // centre land on different places; voxels of one constant region share one place.
        const auto* words = reinterpret_cast<const std::uint16_t*>(all.constData() + headerEnd);
        auto at = [&](int x, int y, int z, int k) {
            return int(words[3 * (std::size_t(x) + 32 * (std::size_t(y) + 32 * std::size_t(z))) + std::size_t(k)]);
        };
        int lo = 65535, hi = 0;
        QSet<quint32> places;
        for (int i = 0; i < 32 * 32 * 32; ++i) {
            lo = std::min(lo, int(words[3 * i])), hi = std::max(hi, int(words[3 * i]));
            places.insert((quint32(words[3 * i]) >> 10) << 16 | (quint32(words[3 * i + 1]) >> 10));  // 64 x 64 bins
        }
        QVERIFY2(hi - lo > 65535 / 2, qPrintable(QStringLiteral("%1..%2").arg(lo).arg(hi)));
        QVERIFY2(places.size() >= 8, qPrintable(QString::number(places.size())));
        QVERIFY(at(0, 0, 0, 0) != at(16, 16, 16, 0) || at(0, 0, 0, 1) != at(16, 16, 16, 1));
        QCOMPARE(at(0, 0, 0, 0), at(1, 0, 0, 0));
        QCOMPARE(at(0, 0, 0, 1), at(0, 1, 0, 1));

        // The sphere trains too.
        const Run sphere = cli({QStringLiteral("som"), QStringLiteral("train"), QStringLiteral("sample:24"), QStringLiteral("--map"),
                                QStringLiteral("sphere:3"), QStringLiteral("--steps1"), QStringLiteral("5000"), QStringLiteral("--steps2"),
                                QStringLiteral("5000"), QStringLiteral("-o"), m_dir.filePath(QStringLiteral("sphere.json"))});
        QVERIFY2(sphere.code == 0, sphere.err.constData());
        QVERIFY(sphere.out.contains("92 cells"));
    }

    void somRefusesBadArguments() {
        const QString out = m_dir.filePath(QStringLiteral("x.json"));
        const Run topology = cli({QStringLiteral("som"), QStringLiteral("train"), QStringLiteral("sample:16"), QStringLiteral("--map"),
                                  QStringLiteral("torus:3"), QStringLiteral("-o"), out});
        QCOMPARE(topology.code, 2);
        QVERIFY(topology.err.contains("torus:3"));
        const Run attribute = cli({QStringLiteral("som"), QStringLiteral("train"), QStringLiteral("sample:16"), QStringLiteral("--attributes"),
                                   QStringLiteral("scalar,velocity"), QStringLiteral("-o"), out});
        QCOMPARE(attribute.code, 2);
        QVERIFY(attribute.err.contains("velocity"));
        const Run weights = cli({QStringLiteral("som"), QStringLiteral("train"), QStringLiteral("sample:16"), QStringLiteral("--weights"),
                                 QStringLiteral("1,2"), QStringLiteral("-o"), out});
        QCOMPARE(weights.code, 2);
        QVERIFY(weights.err.contains("2 weights for 3 attributes"));
        const QString notAMap = m_dir.filePath(QStringLiteral("not-a-map.json"));
        QFile f(notAMap);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"kind\": \"tf1d\"}");
        f.close();
        const Run reduce = cli({QStringLiteral("som"), QStringLiteral("reduce"), QStringLiteral("sample:16"), notAMap, QStringLiteral("-o"),
                                m_dir.filePath(QStringLiteral("c.nrrd"))});
        QCOMPARE(reduce.code, 1);
        QVERIFY(reduce.err.contains("not-a-map.json"));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
