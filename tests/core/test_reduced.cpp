// Reduced copies of volumes too large to open whole: raw, NRRD (raw and gzip) and MetaImage files
// streamed and box-filtered, against a box filter computed here from the whole volume (partial
// blocks at odd sizes included), with the geometry that keeps the volume's extent; the automatic
// reduction when the free memory is short (TFD_MEMORY_LIMIT_MB), what cannot be reduced, and a
// truncated file, each named in the message.
#include "FileSupport.h"
#include "tfd/ParaViewExport.h"
#include "tfd/Presets.h"
#include "tfd/SamplePhantom.h"
#include "tfd/VolumeIO.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace tfd;

namespace {

std::shared_ptr<Volume> open(const QString& source, QString* error = nullptr) {
    NullJobControl control;
    QString e;
    auto v = VolumeIO::open(source, control, &e);
    if (error) *error = e;
    return v;
}

// The expected copy: each f^3 block's mean (the blocks at the far faces over what they hold),
// rounded for integers.
double blockMean(const Volume& v, int f, int bx, int by, int bz) {
    const auto& d = v.dimensions();
    double sum = 0;
    int n = 0;
    for (int z = bz * f; z < std::min(d[2], bz * f + f); ++z)
        for (int y = by * f; y < std::min(d[1], by * f + f); ++y)
            for (int x = bx * f; x < std::min(d[0], bx * f + f); ++x, ++n) sum += v.primary().value(v.index(x, y, z));
    return sum / n;
}

}  // namespace

class TestReduced : public QObject {
    Q_OBJECT
private slots:
    void cleanup() { qunsetenv("TFD_MEMORY_LIMIT_MB"); }

    void streamsEveryRawLayoutAsABoxFilter_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("factor");
        QTest::newRow("nrrd raw, 2") << QStringLiteral("v.nhdr") << 2;
        QTest::newRow("nrrd gzip, 3") << QStringLiteral("v.nrrd") << 3;
        QTest::newRow("metaimage, 2") << QStringLiteral("v.mha") << 2;
        QTest::newRow("metaimage, 4") << QStringLiteral("v.mhd") << 4;
    }
    void streamsEveryRawLayoutAsABoxFilter() {
        QFETCH(QString, file);
        QFETCH(int, factor);
        QTemporaryDir dir;
        auto full = SamplePhantom::create(37);  // odd: the far blocks are partial
        full->setSpacing({0.5, 0.75, 1.25});
        full->setOrigin({-10.0, 20.0, 5.0});
        const QString path = dir.filePath(file);
        QString error;
        QVERIFY2(VolumeIO::write(*full, path, &error), qPrintable(error));
        auto reduced = open(VolumeIO::reducedSource(path, factor), &error);
        QVERIFY2(reduced, qPrintable(error));
        const int n = (37 + factor - 1) / factor;
        QCOMPARE(reduced->dimensions(), (Volume::Dimensions{n, n, n}));
        QCOMPARE(reduced->reducedBy, factor);
        QCOMPARE(reduced->fullDimensions, full->dimensions());
        QCOMPARE(reduced->primary().type(), full->primary().type());
        for (int z = 0; z < n; ++z)
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) {
                    const double want = std::round(blockMean(*full, factor, x, y, z));
                    const double got = reduced->primary().value(reduced->index(x, y, z));
                    if (got != want) QFAIL(qPrintable(QStringLiteral("block %1 %2 %3: %4, expected %5").arg(x).arg(y).arg(z).arg(got).arg(want)));
                }
        // The same extent: spacing times the factor, the origin at the first block's centre.
        QCOMPARE(reduced->spacing()[0], 0.5 * factor);
        QCOMPARE(reduced->spacing()[2], 1.25 * factor);
        QVERIFY(std::abs(reduced->origin()[1] - (20.0 + 0.75 * (factor - 1) / 2.0)) < 1e-9);
        QVERIFY(reduced->warnings.join(' ').contains(QLatin1String("reduced copy")));
    }

    void readsABoxOfTheFileAtFullResolution_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("factor");
        QTest::newRow("nrrd raw") << QStringLiteral("v.nhdr") << 1;
        QTest::newRow("nrrd gzip") << QStringLiteral("v.nrrd") << 1;
        QTest::newRow("metaimage") << QStringLiteral("v.mha") << 1;
        QTest::newRow("raw, by name") << QStringLiteral("v-37x37x37-int16.raw") << 1;
        QTest::newRow("nrrd gzip, reduced by 2") << QStringLiteral("v.nrrd") << 2;
    }
    void readsABoxOfTheFileAtFullResolution() {
        // Crop to Box on a reduced copy reads its box from the file: the voxels are the whole
        // volume's (or their blocks' means, with a reduction), the geometry puts the box where it
        // lies in the patient.
        QFETCH(QString, file);
        QFETCH(int, factor);
        QTemporaryDir dir;
        auto full = SamplePhantom::create(37);
        full->setSpacing({0.5, 0.75, 1.25});
        full->setOrigin({-10.0, 20.0, 5.0});
        const QString path = dir.filePath(file);
        QString error;
        if (file.endsWith(QLatin1String(".raw"))) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(static_cast<const char*>(full->primary().data()), qint64(full->primary().byteSize()));
        } else {
            QVERIFY2(VolumeIO::write(*full, path, &error), qPrintable(error));
        }
        QVERIFY(VolumeIO::canReadBox(path));
        const std::array<int, 6> box{3, 20, 0, 36, 11, 29};
        const QString source = VolumeIO::boxSource(factor > 1 ? VolumeIO::reducedSource(path, factor) : path, box);
        QCOMPARE(VolumeIO::pathOf(source), path);
        auto boxed = open(source, &error);
        QVERIFY2(boxed, qPrintable(error));
        const Volume::Dimensions sub{18, 37, 19};
        const Volume::Dimensions want{(sub[0] + factor - 1) / factor, (sub[1] + factor - 1) / factor, (sub[2] + factor - 1) / factor};
        QCOMPARE(boxed->dimensions(), want);
        QCOMPARE(boxed->reducedBy, factor);
        auto inBox = cropVolume(*full, box);
        for (int z = 0; z < want[2]; ++z)
            for (int y = 0; y < want[1]; ++y)
                for (int x = 0; x < want[0]; ++x) {
                    const double expected = std::round(blockMean(*inBox, factor, x, y, z));
                    const double got = boxed->primary().value(boxed->index(x, y, z));
                    if (got != expected)
                        QFAIL(qPrintable(QStringLiteral("voxel %1 %2 %3: %4, expected %5").arg(x).arg(y).arg(z).arg(got).arg(expected)));
                }
        if (!file.endsWith(QLatin1String(".raw"))) {  // a raw file has no geometry of its own
            // The first voxel where the box's first voxel lies (the first block's centre, reduced).
            QVERIFY(std::abs(boxed->origin()[0] - (-10.0 + 0.5 * (3 + (factor - 1) / 2.0))) < 1e-9);
            QVERIFY(std::abs(boxed->origin()[2] - (5.0 + 1.25 * (11 + (factor - 1) / 2.0))) < 1e-9);
            QCOMPARE(boxed->spacing()[1], 0.75 * factor);
        }
        QVERIFY(boxed->warnings.join(' ').contains(QLatin1String("sub-volume 3..20, 0..36, 11..29")));
        // A box outside the grid, or of a file that cannot stream one, is refused by name.
        QVERIFY(!open(VolumeIO::boxSource(path, {0, 40, 0, 36, 0, 36}), &error));
        QVERIFY2(error.contains(path) && error.contains(QLatin1String("does not lie inside")), qPrintable(error));
        QVERIFY(!open(QStringLiteral("box:1,2,3:") + path, &error));
        QVERIFY2(error.contains(QLatin1String("six whole numbers")), qPrintable(error));
    }

    void aBoxOfAFileThatCannotStreamOneIsRefused() {
        QTemporaryDir dir;
        const QString nii = dir.filePath(QStringLiteral("v.nii"));
        QString error;
        QVERIFY(VolumeIO::write(*SamplePhantom::create(16), nii, &error));
        QVERIFY(!VolumeIO::canReadBox(nii));
        QVERIFY(!open(VolumeIO::boxSource(nii, {0, 7, 0, 7, 0, 7}), &error));
        QVERIFY2(error.contains(nii) && error.contains(QLatin1String("Crop to Box")), qPrintable(error));
    }

    void rawFilesByTheirParameters() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("v.raw"));
        auto full = SamplePhantom::create(20);
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(static_cast<const char*>(full->primary().data()), qint64(full->primary().byteSize()));
        f.close();
        RawParameters p;
        p.dimensions = full->dimensions();
        p.type = full->primary().type();
        QString error;
        auto reduced = open(VolumeIO::reducedSource(p.toSource(path), 2), &error);
        QVERIFY2(reduced, qPrintable(error));
        QCOMPARE(reduced->dimensions()[0], 10);
        QCOMPARE(reduced->primary().value(reduced->index(3, 4, 5)), std::round(blockMean(*full, 2, 3, 4, 5)));
    }

    void vtiAppendedRawAsParaViewWritesIt() {
        // ParaView 5.11's own appended raw .vti (tests/data/vtk), streamed and averaged.
        const QString vti = QStringLiteral(TFD_SOURCE_DIR "/tests/data/vtk/appended-raw-f32.vti");
        QString error;
        auto full = open(vti, &error);
        QVERIFY2(full, qPrintable(error));
        auto reduced = open(VolumeIO::reducedSource(vti, 2), &error);
        QVERIFY2(reduced, qPrintable(error));
        QCOMPARE(reduced->reducedBy, 2);
        const auto& d = full->dimensions();
        QCOMPARE(reduced->dimensions(), (Volume::Dimensions{(d[0] + 1) / 2, (d[1] + 1) / 2, (d[2] + 1) / 2}));
        for (int z = 0; z < reduced->dimensions()[2]; ++z)
            for (int y = 0; y < reduced->dimensions()[1]; ++y)
                for (int x = 0; x < reduced->dimensions()[0]; ++x)
                    QVERIFY(std::abs(reduced->primary().value(reduced->index(x, y, z)) - blockMean(*full, 2, x, y, z)) < 1e-4);
        QCOMPARE(reduced->spacing()[0], full->spacing()[0] * 2);
        // zlib-compressed appended data (what our writer makes) is read whole; asked to reduce, it says why.
        QVERIFY(!open(VolumeIO::reducedSource(QStringLiteral(TFD_SOURCE_DIR "/tests/data/vtk/appended-raw-zlib-i32-two.vti"), 2), &error));
        QVERIFY2(error.contains(QLatin1String("appended raw and uncompressed")), qPrintable(error));
    }

    void reducesByItselfWhenMemoryIsShort() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("big.nrrd"));
        auto full = SamplePhantom::create(128);  // 4 MiB of int16
        QString error;
        QVERIFY(VolumeIO::write(*full, path, &error));
        qputenv("TFD_MEMORY_LIMIT_MB", "2");
        auto reduced = open(path, &error);
        QVERIFY2(reduced, qPrintable(error));
        QCOMPARE(reduced->reducedBy, 2);  // 4 MiB does not fit 2 MiB; 0.5 MiB does
        QVERIFY(reduced->warnings.join(' ').contains(path));
        // Export to ParaView then points at the full-resolution file, not at the copy.
        QTemporaryDir out;
        ParaViewExportRequest request;
        request.volume = reduced.get();
        auto tf = defaultTransferFunction(*reduced);
        request.tf = tf.get();
        request.sourcePath = path;
        request.directory = out.path();
        const auto result = ParaViewExport::write(request, &error);
        QVERIFY2(result, qPrintable(error));
        QCOMPARE(result->dataPath, QFileInfo(path).absoluteFilePath());
        QVERIFY(!QFile::exists(out.filePath(QStringLiteral("volume.vti"))));
        // A box of it, reduced again, is not the whole file: ParaView gets the box as .vti.
        auto boxed = open(VolumeIO::boxSource(VolumeIO::reducedSource(path, 2), {0, 63, 0, 127, 0, 127}), &error);
        QVERIFY2(boxed && boxed->reducedBy == 2, qPrintable(error));
        QTemporaryDir boxOut;
        request.volume = boxed.get();
        request.directory = boxOut.path();
        const auto boxResult = ParaViewExport::write(request, &error);
        QVERIFY2(boxResult, qPrintable(error));
        QCOMPARE(boxResult->dataPath, boxOut.filePath(QStringLiteral("volume.vti")));
        // reduce:1 insists on the whole volume: the memory check answers, naming the file.
        QVERIFY(!open(VolumeIO::reducedSource(path, 1), &error));
        QVERIFY2(error.contains(path) && error.contains(QLatin1String("MB")), qPrintable(error));
    }

    void saysWhatCannotBeReduced() {
        QTemporaryDir dir;
        QString error;
        const QString nii = dir.filePath(QStringLiteral("v.nii"));
        QVERIFY(VolumeIO::write(*SamplePhantom::create(16), nii, &error));
        QVERIFY(!open(VolumeIO::reducedSource(nii, 2), &error));
        QVERIFY2(error.contains(nii) && error.contains(QLatin1String("raw, NRRD, MetaImage and .vti")), qPrintable(error));
        QVERIFY(!open(QStringLiteral("reduce:x:") + nii, &error));
        QVERIFY2(error.contains(QLatin1String("reduce:N:SOURCE")), qPrintable(error));
        // A truncated file: the stream runs out, and says so.
        const QString mha = dir.filePath(QStringLiteral("cut.mha"));
        QVERIFY(VolumeIO::write(*SamplePhantom::create(16), mha, &error));
        QFile f(mha);
        QVERIFY(f.open(QIODevice::ReadWrite));
        QVERIFY(f.resize(f.size() - 4000));
        f.close();
        QVERIFY(!open(VolumeIO::reducedSource(mha, 2), &error));
        QVERIFY2(error.contains(QLatin1String("cut.mha")) && error.contains(QLatin1String("truncated")), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestReduced)
#include "test_reduced.moc"
