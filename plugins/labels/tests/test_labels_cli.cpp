// The label designer's commands as scripts use them: the sample phantom's materials (known by
// construction) saved as a .seg.nrrd, `label-tf` writes a TF from its segments, and
// `render --labels --label-tf` draws each material in its label's colour; bad calls and bad files
// are named.
#include "CliRun.h"

#include "tfd/LabelMapIO.h"
#include "tfd/SamplePhantom.h"

#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace tfd;
using tfd::test::cli;

class TestLabelsCli : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString path(const QString& name) const { return m_dir.filePath(name); }

private slots:
    void labelTfAndRenderDrawTheSamplesMaterials() {
        constexpr int size = 64;
        const auto volume = SamplePhantom::create(size);
        // The shell (label 1) and the spine (label 2), as painted.
        std::vector<std::uint16_t> values(volume->voxelCount(), 0);
        for (int z = 0; z < size; ++z)
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x) {
                    auto n = [&](int i) { return (2.0 * i + 1.0) / size - 1.0; };
                    const double m = SamplePhantom::materialAt(n(x), n(y), n(z));
                    values[volume->index(x, y, z)] = m == SamplePhantom::kShell ? 1 : m == SamplePhantom::kSpine ? 2 : 0;
                }
        const auto field = labels::makeLabelField(
            volume->dimensions(), values, {{1, QStringLiteral("shell"), QColor(255, 40, 40)}, {2, QStringLiteral("spine"), QColor(40, 80, 255)}},
            QStringLiteral("phantom"));
        QString error;
        QVERIFY2(labels::LabelMapIO::write(*field, *volume, path("phantom.seg.nrrd"), &error), qPrintable(error));

        auto run = cli({QStringLiteral("label-tf"), path("phantom.seg.nrrd"), QStringLiteral("-o"), path("labels.json"), QStringLiteral("--hide"),
                        QStringLiteral("1")});
        QVERIFY2(run.code == 0, run.err.constData());
        QVERIFY(run.out.contains("spine"));
        QFile tfFile(path("labels.json"));
        QVERIFY(tfFile.open(QIODevice::ReadOnly));
        const QJsonObject tf = QJsonDocument::fromJson(tfFile.readAll()).object();
        QCOMPARE(tf.value("kind").toString(), QStringLiteral("label-map"));
        const QJsonArray list = tf.value("labels").toArray();
        QCOMPARE(list.size(), 2);
        QCOMPARE(list[0].toObject().value("visible").toBool(), false);
        QCOMPARE(list[1].toObject().value("colour").toString(), QStringLiteral("#2850ff"));

        const QString sample = QStringLiteral("sample:%1").arg(size);
        run = cli({QStringLiteral("render"), sample, QStringLiteral("--labels"), path("phantom.seg.nrrd"), QStringLiteral("--label-tf"),
                   path("labels.json"), QStringLiteral("--shading"), QStringLiteral("--size"), QStringLiteral("200x200"), QStringLiteral("-o"),
                   path("spine.png")});
        QVERIFY2(run.code == 0, run.err.constData());
        const QImage image(path("spine.png"));
        QVERIFY(!image.isNull());
        image.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/labels-cli-spine.png"));
        int blue = 0, red = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QColor p = image.pixelColor(x, y);
                blue += p.blue() > 80 && p.blue() > 2 * p.red();
                red += p.red() > 80 && p.red() > 2 * p.blue();
            }
        qInfo("spine pixels %d, shell pixels %d", blue, red);
        QVERIFY(blue > 300);  // the spine, in its colour
        QCOMPARE(red, 0);     // the shell is hidden
    }

    void badCallsAndFilesAreNamed() {
        auto run = cli({QStringLiteral("render"), QStringLiteral("sample:32"), QStringLiteral("--labels"), path("x.seg.nrrd"), QStringLiteral("-o"),
                        path("x.png")});
        QCOMPARE(run.code, 2);
        QVERIFY2(run.err.contains("--label-tf"), run.err.constData());
        QFile junk(path("junk.seg.nrrd"));
        QVERIFY(junk.open(QIODevice::WriteOnly));
        junk.write("NRRD0004\ntype: short\ndimension: 3\nsizes: 100000 100000 100000\nencoding: raw\n\n");
        junk.close();
        QFile tf(path("empty.json"));
        QVERIFY(tf.open(QIODevice::WriteOnly));
        tf.write(R"({"kind": "label-map", "labels": []})");
        tf.close();
        run = cli({QStringLiteral("render"), QStringLiteral("sample:32"), QStringLiteral("--labels"), path("junk.seg.nrrd"),
                   QStringLiteral("--label-tf"), path("empty.json"), QStringLiteral("-o"), path("x.png")});
        QCOMPARE(run.code, 1);
        QVERIFY2(run.err.contains("junk.seg.nrrd"), run.err.constData());
        run = cli({QStringLiteral("label-tf"), path("junk.seg.nrrd"), QStringLiteral("-o"), path("l.json")});
        QCOMPARE(run.code, 1);
        QVERIFY2(run.err.contains("junk.seg.nrrd"), run.err.constData());
        run = cli({QStringLiteral("label-tf"), path("junk.seg.nrrd")});
        QCOMPARE(run.code, 2);
    }
};

QTEST_GUILESS_MAIN(TestLabelsCli)
#include "test_labels_cli.moc"
