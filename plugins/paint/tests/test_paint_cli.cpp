// The paint designer's command as scripts use it: masks on the sample's grid train the classifier,
// which writes the keep probability, the model, the nearest 1D TF with its IoU and the classifier
// as a TF that `render` draws; the saved model classifies another volume; bad masks are named.
#include "CliRun.h"
#include "PhantomStrokes.h"
#include "TestData.h"

#include "tfd/SamplePhantom.h"
#include "tfd/VolumeIO.h"

#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace tfd;
using namespace tfd::paint;
using tfd::test::cli;

namespace {

// A mask volume of one label of the strokes, on the volume's grid and geometry.
bool writeMask(const Volume& volume, const StrokeMask& strokes, std::uint8_t label, const QString& path) {
    Volume mask(volume.dimensions());
    mask.setSpacing(volume.spacing());
    mask.setOrigin(volume.origin());
    std::uint8_t* m = mask.addField(QStringLiteral("mask"), ScalarType::UInt8).as<std::uint8_t>();
    for (std::size_t i : strokes.voxelsOf(label)) m[i] = 1;
    QString error;
    const bool ok = VolumeIO::write(mask, path, &error);
    if (!ok) qWarning("%s", qPrintable(error));
    return ok;
}

}  // namespace

class TestPaintCli : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString path(const QString& name) const { return m_dir.filePath(name); }

private slots:
    void classifyWritesTheProbabilityTheModelAndATf() {
        constexpr int size = 96;
        const auto volume = SamplePhantom::create(size);
        const StrokeMask strokes = paint::test::phantomStrokes(*volume, size);
        QVERIFY(writeMask(*volume, strokes, kKeep, path("keep.nrrd")));
        QVERIFY(writeMask(*volume, strokes, kHide, path("hide.nrrd")));
        const QString sample = QStringLiteral("sample:%1").arg(size);
        const auto run = cli({QStringLiteral("classify"), sample, QStringLiteral("--keep"), path("keep.nrrd"), QStringLiteral("--hide"),
                              path("hide.nrrd"), QStringLiteral("-o"), path("probability.nrrd"), QStringLiteral("--model"), path("model.json"),
                              QStringLiteral("--tf-out"), path("tf.json"), QStringLiteral("--classifier-tf"), path("classifier.json"),
                              QStringLiteral("--json")});
        QVERIFY2(run.code == 0, run.err.constData());
        const QJsonObject json = QJsonDocument::fromJson(run.out).object();
        qInfo("%s", run.out.constData());
        QCOMPARE(json.value("keepVoxels").toInteger(), qint64(strokes.keepCount()));
        QCOMPARE(json.value("hideVoxels").toInteger(), qint64(strokes.hideCount()));
        QVERIFY(json.value("trainingAccuracy").toDouble() > 0.98);
        // The brain's values are also those of the body's blurred fat-to-soft-tissue edge: the 1D
        // TF lights that edge, the 2D TF (value x gradient, the 2D designer being loaded) does not.
        QCOMPARE(json.value("tfKind").toString(), QStringLiteral("tf2d"));
        QVERIFY(json.value("iou2d").toDouble() > json.value("iou1d").toDouble() + 0.2);
        QCOMPARE(json.value("iou").toDouble(), json.value("iou2d").toDouble());
        QCOMPARE(json.value("features").toArray().size(), 7);
        // The probability volume: floats in [0, 1] on the grid, high on the brain.
        NullJobControl control;
        QString error;
        const auto probability = VolumeIO::open(path("probability.nrrd"), control, &error);
        QVERIFY2(probability, qPrintable(error));
        QCOMPARE(probability->dimensions(), volume->dimensions());
        QCOMPARE(probability->primary().type(), ScalarType::Float32);
        std::size_t brain = 0, pure = 0, keptPure = 0, keptOther = 0;
        for (std::size_t i = 0; i < volume->voxelCount(); ++i) {
            const double p = probability->primary().value(i);
            QVERIFY(p >= 0.0 && p <= 1.0);
            const bool isBrain = paint::test::isBrain(*volume, i, size), isPure = paint::test::isPureBrain(*volume, i, size);
            brain += isBrain;
            pure += isPure;
            keptPure += isPure && p > 0.5;
            keptOther += !isBrain && p > 0.5;
        }
        qInfo("unmixed brain kept %zu of %zu; voxels outside the brain kept %zu (the brain has %zu)", keptPure, pure, keptOther, brain);
        QVERIFY(keptPure > pure * 9 / 10);
        QVERIFY(keptOther < brain / 10);
        // The fitted TF is the 2D designer's interchange: rectangles from zero gradient.
        QFile tfFile(path("tf.json"));
        QVERIFY(tfFile.open(QIODevice::ReadOnly));
        const QJsonObject fitted = QJsonDocument::fromJson(tfFile.readAll()).object();
        QCOMPARE(fitted.value("kind").toString(), QStringLiteral("tf2d"));
        QVERIFY(!fitted.value("widgets").toArray().isEmpty());
        QCOMPARE(fitted.value("widgets").toArray().first().toObject().value("shape").toString(), QStringLiteral("rectangle"));
        const auto drawn = cli({QStringLiteral("render"), sample, QStringLiteral("--tf"), path("tf.json"), QStringLiteral("--size"),
                                QStringLiteral("64x64"), QStringLiteral("-o"), path("fitted.png")});
        QVERIFY2(drawn.code == 0, drawn.err.constData());
        // The classifier as a TF: `render` prepares and draws it, in the keep colour.
        const auto render = cli({QStringLiteral("render"), sample, QStringLiteral("--tf"), path("classifier.json"), QStringLiteral("--size"),
                                 QStringLiteral("128x128"), QStringLiteral("-o"), path("kept.png")});
        QVERIFY2(render.code == 0, render.err.constData());
        const QImage image(path("kept.png"));
        int orange = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QColor c = image.pixelColor(x, y);
                orange += c.red() > 90 && c.red() > c.blue() + 40;
            }
        qInfo("orange pixels: %d", orange);
        QVERIFY(orange > 200);

        // The saved model on another volume of the modality (another grid): no masks needed.
        const auto reuse = cli({QStringLiteral("classify"), QStringLiteral("sample:72"), QStringLiteral("--apply"), path("model.json"),
                                QStringLiteral("-o"), path("other.nrrd"), QStringLiteral("--json")});
        QVERIFY2(reuse.code == 0, reuse.err.constData());
        const QJsonObject reused = QJsonDocument::fromJson(reuse.out).object();
        QVERIFY(reused.value("keptShare").toDouble() > 0.005);
        QVERIFY(reused.value("keptShare").toDouble() < 0.03);
        // The same as a fractional DICOM Segmentation: read back as labels (above half), the same
        // voxels the float volume keeps.
        const auto seg = cli({QStringLiteral("classify"), QStringLiteral("sample:72"), QStringLiteral("--apply"), path("model.json"),
                              QStringLiteral("-o"), path("other.dcm")});
        QVERIFY2(seg.code == 0, seg.err.constData());
        QFile dcm(path("other.dcm"));
        QVERIFY(dcm.open(QIODevice::ReadOnly) && dcm.read(132).mid(128, 4) == "DICM");
        const auto segments = cli(
            {QStringLiteral("label-tf"), path("other.dcm"), QStringLiteral("-o"), path("other-labels.json"), QStringLiteral("--json")});
        QVERIFY2(segments.code == 0, segments.err.constData());
        QVERIFY2(segments.out.contains("keep"), segments.out.constData());  // its one segment, by name
        const auto asLabels = cli({QStringLiteral("render"), QStringLiteral("sample:72"), QStringLiteral("--labels"), path("other.dcm"),
                                   QStringLiteral("--label-tf"), path("other-labels.json"), QStringLiteral("--size"), QStringLiteral("32x32"),
                                   QStringLiteral("-o"), path("other-labels.png")});
        QVERIFY2(asLabels.code == 0, asLabels.err.constData());
    }

    void badMasksAreNamed() {
        const auto small = SamplePhantom::create(32);
        StrokeMask strokes(small->dimensions());
        strokes.dab(*small, QVector3D(16, 16, 16), 2, 3.0, kKeep, nullptr);
        QVERIFY(writeMask(*small, strokes, kKeep, path("small.nrrd")));
        // A mask on another grid.
        const auto wrong = cli({QStringLiteral("classify"), QStringLiteral("sample:40"), QStringLiteral("--keep"), path("small.nrrd"),
                                QStringLiteral("--hide"), path("small.nrrd"), QStringLiteral("-o"), path("p.nrrd")});
        QCOMPARE(wrong.code, 1);
        QVERIFY2(wrong.err.contains("32 x 32 x 32") && wrong.err.contains("40 x 40 x 40"), wrong.err.constData());
        // A mask that is not there, a model that is not one, and wrong usage.
        const auto missing = cli({QStringLiteral("classify"), QStringLiteral("sample:32"), QStringLiteral("--keep"), path("nope.nrrd"),
                                  QStringLiteral("--hide"), path("small.nrrd"), QStringLiteral("-o"), path("p.nrrd")});
        QCOMPARE(missing.code, 1);
        QVERIFY2(missing.err.contains("nope.nrrd"), missing.err.constData());
        QFile junk(path("junk.json"));
        QVERIFY(junk.open(QIODevice::WriteOnly));
        junk.write("{\"features\": {\"attributes\": [{\"name\": \"scalar\"}]}, \"w1\": [1]}");
        junk.close();
        const auto damaged = cli({QStringLiteral("classify"), QStringLiteral("sample:32"), QStringLiteral("--apply"), path("junk.json"),
                                  QStringLiteral("-o"), path("p.nrrd")});
        QCOMPARE(damaged.code, 1);
        QVERIFY2(damaged.err.contains("junk.json") && damaged.err.contains("damaged"), damaged.err.constData());
        // Only one painted class: training needs both.
        const auto oneClass = cli({QStringLiteral("classify"), QStringLiteral("sample:32"), QStringLiteral("--keep"), path("small.nrrd"),
                                   QStringLiteral("--hide"), path("small.nrrd"), QStringLiteral("-o"), path("p.nrrd")});
        QCOMPARE(oneClass.code, 1);
        QVERIFY2(oneClass.err.contains("hide"), oneClass.err.constData());
        QCOMPARE(cli({QStringLiteral("classify"), QStringLiteral("sample:32"), QStringLiteral("-o"), path("p.nrrd")}).code, 2);
    }
};

QTEST_GUILESS_MAIN(TestPaintCli)
#include "test_paint_cli.moc"
