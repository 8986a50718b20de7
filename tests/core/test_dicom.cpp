// DICOM import on series written by DCMTK itself (tests/data/SyntheticDicom) and on pydicom's
// DICOMDIR test tree: series found, splits, sorting, geometry, rescale, codecs, what is skipped.

#include "tfd/DicomImport.h"
#include "tfd/Mpr.h"
#include "tfd/VolumeIO.h"

#include "../data/SyntheticDicom.h"

#include "TestData.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace tfd;
using namespace tfd::dicom;

namespace {

const QString kPydicomDicomDirs = test::pydicomFile(QStringLiteral("dicomdirtests"));

bool copyTree(const QString& from, const QString& to) {
    QDir().mkpath(to);
    for (const QFileInfo& e : QDir(from).entryInfoList(QDir::AllEntries | QDir::NoDotAndDotDot)) {
        const QString target = QDir(to).filePath(e.fileName());
        if (e.isDir() ? !copyTree(e.filePath(), target) : !QFile::copy(e.filePath(), target)) return false;
    }
    return true;
}

bool hasCorrection(const Series& s, const QString& kind) {
    return std::any_of(s.corrections.begin(), s.corrections.end(), [&](const Correction& c) { return c.kind == kind; });
}

}  // namespace

class TestDicom : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

    ScanResult scanCase(const QString& name) {
        NullJobControl control;
        return Importer::scan(m_dir.filePath(name), control);
    }
    std::shared_ptr<Volume> loadOnly(const QString& name, ScanResult* scanOut = nullptr) {
        const ScanResult scan = scanCase(name);
        if (scanOut) *scanOut = scan;
        if (scan.series.size() != 1) return nullptr;
        NullJobControl control;
        QString error;
        auto v = Importer::load(scan.series.front(), control, &error);
        if (!v) qWarning() << error;
        return v;
    }
    // The axial cases: 32 x 24 x 20, spacing 0.7 x 0.8 x 1.5, origin (-10, -20, 30), HU = stored - 1024.
    void checkAxialStack(const Volume& v, double slope = 1.0, double intercept = -1024.0) {
        QCOMPARE(v.dimensions(), (Volume::Dimensions{32, 24, 20}));
        QCOMPARE(v.spacing()[0], 0.7);
        QCOMPARE(v.spacing()[1], 0.8);
        QVERIFY(std::abs(v.spacing()[2] - 1.5) < 1e-9);
        QCOMPARE(v.origin(), (Volume::Vector3{-10.0, -20.0, 30.0}));
        QCOMPARE(v.direction(), (Volume::Matrix3{1, 0, 0, 0, 1, 0, 0, 0, 1}));
        for (int z : {0, 7, 19})
            for (int y : {0, 11, 23})
                for (int x : {0, 5, 31}) QCOMPARE(v.primary().value(v.index(x, y, z)), synthetic::storedValue(x, y, z) * slope + intercept);
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        QString error;
        const QStringList written = synthetic::writeAll(m_dir.path(), &error);
        QVERIFY2(!written.isEmpty(), qPrintable(error));
    }

    void shuffledNamesSortByPosition() {
        ScanResult scan;
        auto v = loadOnly(QStringLiteral("shuffled"), &scan);
        QVERIFY(v);
        checkAxialStack(*v);
        QCOMPARE(v->primary().type(), ScalarType::Int16);  // 12 bits stored, intercept -1024
        // The README and the empty file are skipped and counted, each with its reason.
        QCOMPARE(int(scan.skipped.size()), 2);
        QStringList reasons;
        for (const auto& s : scan.skipped) reasons << QFileInfo(s.file).fileName() + QStringLiteral(": ") + s.reason;
        QVERIFY2(reasons.join(' ').contains(QStringLiteral("README.txt: not a DICOM file")), qPrintable(reasons.join('\n')));
        QVERIFY2(reasons.join(' ').contains(QStringLiteral("EMPTY: empty file")), qPrintable(reasons.join('\n')));
        // Window presets from the data.
        QCOMPARE(int(v->windows.size()), 2);
        QCOMPARE(v->windows[1].name, QStringLiteral("BONE"));
        QCOMPARE(v->windows[1].width, 2000.0);
    }

    void reverseOrder() {
        auto v = loadOnly(QStringLiteral("reverse"));
        QVERIFY(v);
        checkAxialStack(*v);
    }

    void everyTransferSyntax_data() {
        QTest::addColumn<QString>("name");
        for (const char* n : {"no_meta", "big_endian", "jpeg_lossless", "jpeg_ls", "rle", "deflate"}) QTest::newRow(n) << QString::fromLatin1(n);
    }
    void everyTransferSyntax() {
        QFETCH(QString, name);
        auto v = loadOnly(name);
        QVERIFY(v);
        checkAxialStack(*v);
    }

    void twoSeriesInOneFolder() {
        const ScanResult scan = scanCase(QStringLiteral("two_series"));
        QCOMPARE(int(scan.series.size()), 2);
        QCOMPARE(scan.series[0].dimensions, (Volume::Dimensions{32, 24, 20}));
        QCOMPARE(scan.series[1].dimensions, (Volume::Dimensions{20, 20, 8}));
        QCOMPARE(scan.series[1].seriesDescription, QStringLiteral("Second series"));
        // The source form opens series 1 of the folder.
        NullJobControl control;
        QString error;
        auto second = VolumeIO::open(VolumeIO::dicomSeriesSource(m_dir.filePath(QStringLiteral("two_series")), 1), control, &error);
        QVERIFY2(second, qPrintable(error));
        QCOMPARE(second->dimensions(), (Volume::Dimensions{20, 20, 8}));
    }

    void localizerLeftOutAndListed() {
        ScanResult scan;
        auto v = loadOnly(QStringLiteral("localizer"), &scan);
        QVERIFY(v);
        checkAxialStack(*v);
        QCOMPARE(int(scan.skipped.size()), 1);
        QVERIFY(scan.skipped[0].file.endsWith(QStringLiteral("SCOUT.dcm")));
        QVERIFY(scan.skipped[0].reason.contains(QStringLiteral("localizer")));
    }

    void missingSliceNamedAndResampled() {
        ScanResult scan;
        auto v = loadOnly(QStringLiteral("missing_slice"), &scan);
        QVERIFY(v);
        const Series& s = scan.series.front();
        QVERIFY(s.resampleEvenly);
        QVERIFY2(s.warnings.join(' ').contains(QStringLiteral("missing slices: 3.00 mm between slices 7 and 8")), qPrintable(s.warnings.join('\n')));
        QVERIFY(s.warnings.join(' ').contains(QStringLiteral("resampled")));
        QCOMPARE(v->dimensions(), (Volume::Dimensions{32, 24, 20}));
        QVERIFY(std::abs(v->spacing()[2] - 1.5) < 1e-9);
        // Slice 7 is interpolated halfway between 6 and 8; the values are linear in z at x = y = 0.
        QCOMPARE(v->primary().value(v->index(0, 0, 7)), synthetic::storedValue(0, 0, 7) - 1024.0);
        QCOMPARE(v->primary().value(v->index(0, 0, 12)), synthetic::storedValue(0, 0, 12) - 1024.0);
    }

    void gantryTiltDetectedAndSheared() {
        ScanResult scan;
        auto v = loadOnly(QStringLiteral("tilt"), &scan);
        QVERIFY(v);
        const Series& s = scan.series.front();
        QVERIFY2(std::abs(s.tiltDegrees - 15.0) < 0.01, qPrintable(QString::number(s.tiltDegrees)));
        QVERIFY(s.warnings.join(' ').contains(QStringLiteral("gantry tilt of 15.00 degrees")));
        // The grid grows by the largest shift (19 x 1.5 x tan(15) / 0.8 = 9.5 rows) instead of
        // cutting shifted rows off.
        QCOMPARE(v->dimensions(), (Volume::Dimensions{32, 34, 20}));
        // The output grid is orthogonal: slice z sits above slice 0; its content moved by
        // -z * 1.5 * tan(15) / 0.8 rows, interpolated linearly (the values are linear in y at x = 0).
        QCOMPARE(v->direction(), (Volume::Matrix3{1, 0, 0, 0, 1, 0, 0, 0, 1}));
        QCOMPARE(v->origin(), (Volume::Vector3{-10.0, -20.0, 30.0}));
        const int z = 4;
        const double shift = z * 1.5 * std::tan(15.0 * M_PI / 180.0) / 0.8;
        for (int y = 4; y < 12; ++y) {
            const double expected = 13.0 * (y - shift) + 29.0 * z + 100.0 - 1024.0;
            QVERIFY2(std::abs(v->primary().value(v->index(0, y, z)) - expected) <= 0.5 + 1e-9,
                     qPrintable(QStringLiteral("y %1: %2 vs %3").arg(y).arg(v->primary().value(v->index(0, y, z))).arg(expected)));
        }
    }

    void phasesAtTheSamePositionsAreVolumesOfOneSeries() {
        const ScanResult scan = scanCase(QStringLiteral("two_phases"));
        QCOMPARE(int(scan.series.size()), 1);
        const Series& s = scan.series.front();
        QCOMPARE(s.dimensions, (Volume::Dimensions{32, 24, 10}));
        QVERIFY(s.refusal.isEmpty());
        QCOMPARE(int(s.volumes.size()), 2);
        QCOMPARE(s.volumes[0].name, QStringLiteral("trigger time 0 ms"));
        QCOMPARE(s.volumes[1].name, QStringLiteral("trigger time 400 ms"));
        QVERIFY(hasCorrection(s, QStringLiteral("4d")));
        NullJobControl control;
        QString error;
        auto both = Importer::load(s, control, &error);
        QVERIFY2(both, qPrintable(error));
        QCOMPARE(both->fieldCount(), 2);
        QCOMPARE(both->field(1).name(), QStringLiteral("trigger time 400 ms"));
        auto second = Importer::load(s, control, &error, 1);
        QVERIFY2(second, qPrintable(error));
        QCOMPARE(second->fieldCount(), 1);
        QVERIFY(!Importer::load(s, control, &error, 2));
        QVERIFY2(error.contains(QStringLiteral("no volume 2")), qPrintable(error));
    }

    // Volumes whose stored values are storedValue + 100 x volume, in the order of `names`.
    void checkVolumes(const QString& name, const QStringList& names) {
        const ScanResult scan = scanCase(name);
        QCOMPARE(int(scan.series.size()), 1);
        const Series& s = scan.series.front();
        QCOMPARE(int(s.volumes.size()), names.size());
        for (int v = 0; v < names.size(); ++v) QCOMPARE(s.volumes[std::size_t(v)].name, names[v]);
        NullJobControl control;
        QString error;
        auto volume = Importer::load(s, control, &error);
        QVERIFY2(volume, qPrintable(error));
        QCOMPARE(volume->fieldCount(), names.size());
        for (int v = 0; v < names.size(); ++v)
            for (int z : {0, 4, 9})
                for (int y : {0, 11, 23}) {
                    const ScalarField& f = volume->field(v);
                    QCOMPARE(f.value(volume->index(3, y, z)), double(synthetic::storedValue(3, y, z) + 100 * v));
                }
    }

    void diffusionVolumesOfOneSeries() {
        checkVolumes(QStringLiteral("dti"), {QStringLiteral("b = 0 s/mm2"), QStringLiteral("b = 1000 s/mm2, direction (1.000, 0.000, 0.000)"),
                                             QStringLiteral("b = 1000 s/mm2, direction (0.000, 1.000, 0.000)")});
    }

    void volumesToldApartByInstanceNumbersOnly() {
        checkVolumes(QStringLiteral("instance_order"),
                     {QStringLiteral("instance order 1"), QStringLiteral("instance order 2"), QStringLiteral("instance order 3")});
    }

    void gePepolarRowsPutBack_data() {
        QTest::addColumn<int>("mode");
        for (int mode = 0; mode <= 3; ++mode) QTest::addRow("UserData12 %d", mode) << mode;
    }

    void gePepolarRowsPutBack() {
        // Four volumes, the reversed-polarity ones of each mode stored upside down; read back,
        // every volume matches its value pattern, and exactly those were flipped.
        QFETCH(int, mode);
        const QString name = QStringLiteral("ge_pepolar_%1").arg(mode);
        checkVolumes(name, {QStringLiteral("temporal position 1"), QStringLiteral("temporal position 2"), QStringLiteral("temporal position 3"),
                            QStringLiteral("temporal position 4")});
        const ScanResult scan = scanCase(name);
        const Series& s = scan.series.front();
        QCOMPARE(hasCorrection(s, QStringLiteral("rows-flipped")), mode != 0);
        for (int v = 0; v < 4; ++v)
            for (const auto& slice : s.volumes[std::size_t(v)].slices) QCOMPARE(slice.flipRows, synthetic::pepolarReversed(mode, v));
    }

    void seriesNumbersSharingOneUidAreSplit() {
        const ScanResult scan = scanCase(QStringLiteral("series_numbers"));
        QCOMPARE(int(scan.series.size()), 2);
        QCOMPARE(scan.series[0].seriesNumber, 3);
        QCOMPARE(scan.series[1].seriesNumber, 4);
        for (const Series& s : scan.series) {
            QVERIFY(s.refusal.isEmpty());
            QVERIFY(hasCorrection(s, QStringLiteral("split")));
        }
        NullJobControl control;
        QString error;
        auto second = Importer::load(scan.series[1], control, &error);
        QVERIFY2(second, qPrintable(error));
        QCOMPARE(second->primary().value(second->index(2, 3, 4)), synthetic::storedValue(2, 3, 4) + 50 - 1024.0);
    }

    void nestedDirectoryFilesAreFollowed() {
        const ScanResult scan = scanCase(QStringLiteral("nested_dicomdir"));
        QVERIFY2(scan.notes.join(' ').contains(QStringLiteral("lists 10 images through 2 directory file(s)")), qPrintable(scan.notes.join('\n')));
        QCOMPARE(int(scan.series.size()), 1);
        QCOMPARE(int(scan.series.front().slices.size()), 10);
        QVERIFY(scan.skipped.empty());
        // The DICOMDIR itself, as a CD's root is often given.
        NullJobControl control;
        const ScanResult direct = Importer::scan(m_dir.filePath(QStringLiteral("nested_dicomdir/DICOMDIR")), control);
        QCOMPARE(int(direct.series.size()), 1);
    }

    void directoryFilesInACycleFallBackToTheFolder() {
        const ScanResult scan = scanCase(QStringLiteral("dicomdir_cycle"));
        QVERIFY2(scan.notes.join(' ').contains(QStringLiteral("refers back")) &&
                     scan.notes.join(' ').contains(QStringLiteral("Scanned the folder instead")),
                 qPrintable(scan.notes.join('\n')));
        QCOMPARE(int(scan.series.size()), 1);
        QCOMPARE(int(scan.series.front().slices.size()), 10);
        for (const auto& k : scan.skipped) QVERIFY2(k.reason.contains(QStringLiteral("directory file")), qPrintable(k.reason));
    }

    void mixedThicknessIsOneSeriesOnAnEvenGrid() {
        ScanResult scan;
        auto v = loadOnly(QStringLiteral("mixed_thickness"), &scan);
        QVERIFY(v);
        const Series& s = scan.series.front();
        QVERIFY(hasCorrection(s, QStringLiteral("merged")));
        QVERIFY(hasCorrection(s, QStringLiteral("resampled")));
        // 4 mm then 7 mm: the even grid keeps the finer step (150 mm in 38 steps of 3.947 mm).
        QCOMPARE(v->dimensions()[2], 39);
        QVERIFY(std::abs(v->spacing()[2] - 150.0 / 38.0) < 1e-9);
        for (int y : {0, 12, 23}) {
            QCOMPARE(v->primary().value(v->index(5, y, 0)), synthetic::storedValue(5, y, 0) - 1024.0);
            QCOMPARE(v->primary().value(v->index(5, y, 38)), synthetic::storedValue(5, y, 27) - 1024.0);
        }
    }

    void tiltedContentAtTheEdgeIsNotLost() {
        ScanResult scan;
        auto v = loadOnly(QStringLiteral("tilt_edge"), &scan);
        QVERIFY(v);
        const Series& s = scan.series.front();
        QVERIFY(hasCorrection(s, QStringLiteral("sheared")));
        QVERIFY(hasCorrection(s, QStringLiteral("grid-grown")));
        // 19 slices x 1.5 mm x tan(20 degrees) / 0.8 mm = 12.97 rows of shift: 13 rows more.
        QCOMPARE(v->dimensions(), (Volume::Dimensions{32, 37, 20}));
        // Every bright voxel of the input is still there: as many voxels above the background or
        // more (interpolation spreads them), and the same sum above it (shifts keep sums).
        double inputSum = 0, outputSum = 0;
        std::size_t inputCount = 0, outputCount = 0;
        for (int z = 0; z < 20; ++z)
            for (int y = 0; y < 24; ++y)
                for (int x = 0; x < 32; ++x) {
                    const int stored = x >= 6 && x <= 25 ? 1500 + ((x + 2 * y + 3 * z) % 40) : 0;
                    inputSum += stored;
                    inputCount += stored > 0;
                }
        for (std::size_t i = 0; i < v->voxelCount(); ++i) {
            const double above = v->primary().value(i) + 1024.0;
            outputSum += above;
            outputCount += above > 24.0;
        }
        QVERIFY2(outputCount >= inputCount, qPrintable(QStringLiteral("%1 of %2").arg(outputCount).arg(inputCount)));
        QVERIFY2(std::abs(outputSum - inputSum) <= 1e-4 * inputSum, qPrintable(QStringLiteral("%1 vs %2").arg(outputSum).arg(inputSum)));
    }

    void realMosaicIsCutIntoSlices() {
        const QString file = test::realData(QStringLiteral("dicom-validation/ts/In/1.dcm"));
        TFD_REQUIRE_FILE(file, "tests/data/real in the clone");
        NullJobControl control;
        const ScanResult scan = Importer::scan(file, control);
        QCOMPARE(int(scan.series.size()), 1);
        const Series& s = scan.series.front();
        QCOMPARE(s.dimensions, (Volume::Dimensions{64, 64, 35}));
        QVERIFY(hasCorrection(s, QStringLiteral("mosaic")));
        QVERIFY(std::abs(s.spacing[2] - 3.6) < 1e-6);  // SpacingBetweenSlices, not SliceThickness (3)
        // The first slice's corner: the montage's, moved by half its surplus ((384 - 64) / 2
        // pixels of 3.25 mm) along the row and column directions (dcm2niix gives the same).
        QVERIFY(std::abs(s.origin[0] - (-104.0)) < 1e-3);
    }

    void duplicatePositionsWithoutATellAreRefused() {
        const ScanResult scan = scanCase(QStringLiteral("duplicates"));
        QCOMPARE(int(scan.series.size()), 1);
        QVERIFY2(scan.series[0].refusal.contains(QStringLiteral("share a position")), qPrintable(scan.series[0].refusal));
        NullJobControl control;
        QString error;
        QVERIFY(!Importer::load(scan.series[0], control, &error));
        QVERIFY2(error.contains(QStringLiteral("cannot be opened")) && error.contains(QStringLiteral("share a position")), qPrintable(error));
    }

    void fractionalRescaleGivesFloat() {
        auto v = loadOnly(QStringLiteral("fractional"));
        QVERIFY(v);
        QCOMPARE(v->primary().type(), ScalarType::Float32);
        checkAxialStack(*v, 0.5, -3.25);
    }

    void signedTwelveBitsWithGarbage() {
        auto v = loadOnly(QStringLiteral("signed12"));
        QVERIFY(v);
        QCOMPARE(v->primary().type(), ScalarType::Int16);
        checkAxialStack(*v, 1.0, -800.0);  // stored = value - 800, the overlay bits masked off
        QVERIFY(v->primary().range().min < 0);
    }

    void monochrome1KeepsData() {
        auto v = loadOnly(QStringLiteral("monochrome1"));
        QVERIFY(v);
        QVERIFY(v->invertedDisplay);
        checkAxialStack(*v);
        // Shown inverted: the slice view of the same stored values as MONOCHROME2 (the
        // "shuffled" case), pixel for pixel 255 - grey, under the same window.
        auto plain = loadOnly(QStringLiteral("shuffled"));
        QVERIFY(plain && !plain->invertedDisplay);
        const ValueRange r = plain->primary().range();
        const double centre = 0.5 * (r.min + r.max), width = r.span();
        const QImage inverted = Mpr::render(*v, Mpr::Plane::Axial, 10, centre, width),
                     normal = Mpr::render(*plain, Mpr::Plane::Axial, 10, centre, width);
        QCOMPARE(inverted.size(), normal.size());
        int differing = 0, mid = 0;
        for (int y = 0; y < normal.height(); ++y)
            for (int x = 0; x < normal.width(); ++x) {
                const int a = qGray(inverted.pixel(x, y)), b = qGray(normal.pixel(x, y));
                differing += std::abs(a - (255 - b)) > 1;
                mid += b > 10 && b < 245;
            }
        QCOMPARE(differing, 0);
        QVERIFY2(mid > normal.width() * normal.height() / 4, qPrintable(QString::number(mid)));  // the window shows grey levels
    }

    void jpeg2000IsRefusedWithTheReason() {
        // Debian's DCMTK has no JPEG 2000 decoder: pydicom's JPEG 2000 file is skipped with a
        // message naming the file, the syntax and why.
        const QString file = test::pydicomFile(QStringLiteral("JPEG2000.dcm"));
        TFD_REQUIRE_FILE(file, "Debian's python3-pydicom");
        NullJobControl control;
        const ScanResult scan = Importer::scan(file, control);
        QVERIFY(scan.series.empty());
        QCOMPARE(int(scan.skipped.size()), 1);
        const QString reason = scan.skipped.front().reason;
        QVERIFY2(scan.skipped.front().file.endsWith(QStringLiteral("JPEG2000.dcm")), qPrintable(scan.skipped.front().file));
        QVERIFY2(reason.contains(QStringLiteral("JPEG 2000")) && reason.contains(QStringLiteral("1.2.840.10008.1.2.4.9")) &&
                     reason.contains(QStringLiteral("no JPEG 2000 decoder")),
                 qPrintable(reason));
        QString error;
        QVERIFY(!VolumeIO::open(file, control, &error));
        QVERIFY2(error.contains(QStringLiteral("JPEG2000.dcm")) && error.contains(QStringLiteral("JPEG 2000")), qPrintable(error));
    }

    void obliqueGeometry() {
        auto v = loadOnly(QStringLiteral("oblique"));
        QVERIFY(v);
        const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
        const Volume::Matrix3 expected{c, 0, -s, s, 0, c, 0, -1, 0};
        for (int i = 0; i < 9; ++i)
            QVERIFY2(std::abs(v->direction()[std::size_t(i)] - expected[std::size_t(i)]) < 1e-6, qPrintable(QString::number(i)));
        QCOMPARE(v->origin(), (Volume::Vector3{-10.0, -20.0, 30.0}));
        QCOMPARE(v->primary().value(v->index(5, 6, 7)), synthetic::storedValue(5, 6, 7) - 1024.0);
    }

    void enhancedMultiFrameSortedWithPerFrameRescale() {
        auto v = loadOnly(QStringLiteral("enhanced"));
        QVERIFY(v);
        QCOMPARE(v->dimensions(), (Volume::Dimensions{32, 24, 20}));
        QVERIFY(std::abs(v->spacing()[2] - 1.5) < 1e-9);
        QCOMPARE(v->origin(), (Volume::Vector3{-10.0, -20.0, 30.0}));
        for (int z = 0; z < 20; ++z)
            QCOMPARE(v->primary().value(v->index(3, 4, z)), synthetic::storedValue(3, 4, z) - (z % 2 == 0 ? 1024.0 : 1000.0));
    }

    void memoryRefusedWithNumbers() {
        qputenv("TFD_MEMORY_LIMIT_MB", "0.001");  // not a whole number: ignored
        QVERIFY(loadOnly(QStringLiteral("shuffled")));
        // 32 x 24 x 20 int16 is 30 KiB; a 1 MB cap still fits it, so test with a size it cannot fit.
        ScanResult scan = scanCase(QStringLiteral("shuffled"));
        Series huge = scan.series.front();
        huge.dimensions = {512, 512, 4000};
        qputenv("TFD_MEMORY_LIMIT_MB", "100");
        NullJobControl control;
        QString error;
        QVERIFY(!Importer::load(huge, control, &error));
        qunsetenv("TFD_MEMORY_LIMIT_MB");
        QVERIFY2(error.contains(QStringLiteral("needs 2000 MB")) && error.contains(QStringLiteral("100 MB")), qPrintable(error));
    }

    void pydicomDicomDir() {
        TFD_REQUIRE_FILE(kPydicomDicomDirs, "Debian's python3-pydicom");
        NullJobControl control;
        const ScanResult scan = Importer::scan(kPydicomDicomDirs + QStringLiteral("/DICOMDIR"), control);
        QVERIFY2(scan.notes.join(' ').contains(QStringLiteral("lists 31 images")), qPrintable(scan.notes.join('\n')));
        QCOMPARE(int(scan.series.size() + scan.skipped.size()) > 0, true);
        int images = 0;
        for (const auto& s : scan.series) images += int(s.slices.size());
        QCOMPARE(images + int(scan.skipped.size()), 31);
    }

    void dicomDirWithMissingFilesFallsBackToTheFolder() {
        TFD_REQUIRE_FILE(kPydicomDicomDirs, "Debian's python3-pydicom");
        QTemporaryDir copy;
        QVERIFY(copyTree(kPydicomDicomDirs, copy.path()));
        // CD exports: upper-case names in the DICOMDIR, other case on disk.
        QVERIFY(QDir(copy.filePath(QStringLiteral("98892003"))).rename(QStringLiteral("MR700"), QStringLiteral("mr700")));
        NullJobControl control;
        ScanResult scan = Importer::scan(copy.filePath(QStringLiteral("DICOMDIR")), control);
        QVERIFY2(scan.notes.join(' ').contains(QStringLiteral("lists 31 images")), qPrintable(scan.notes.join('\n')));
        // A listed file gone: the folder is scanned instead, and the note says so.
        QVERIFY(QFile::remove(copy.filePath(QStringLiteral("98892003/MR2/4981"))));
        scan = Importer::scan(copy.filePath(QStringLiteral("DICOMDIR")), control);
        QVERIFY2(scan.notes.join(' ').contains(QStringLiteral("1 of them missing; scanned the folder instead")), qPrintable(scan.notes.join('\n')));
        int images = 0;
        for (const auto& s : scan.series) images += int(s.slices.size());
        QVERIFY(images >= 30);
    }

    void inputsFuzzingFoundAreRefusedByName() {
        // Each file under tests/data/fuzz-regressions once crashed a reader (here DCMTK's RLE
        // decoder, on segment offsets past the fragment); now each is refused with a message.
        const QDir dir(QStringLiteral(TFD_SOURCE_DIR "/tests/data/fuzz-regressions"));
        const QStringList files = dir.entryList(QDir::Files);
        QVERIFY(!files.isEmpty());
        for (const QString& name : files) {
            NullJobControl control;
            QString error;
            QVERIFY2(!VolumeIO::open(dir.filePath(name), control, &error), qPrintable(name));
            QVERIFY2(error.contains(name), qPrintable(error));
        }
    }

    void nonDicomAndTruncatedFilesNamed() {
        QTemporaryDir dir;
        QFile text(dir.filePath(QStringLiteral("notes.dcm")));
        QVERIFY(text.open(QIODevice::WriteOnly));
        text.write("this is not DICOM at all, though its name says so");
        text.close();
        // A real slice cut in half.
        const QString source = QDir(m_dir.filePath(QStringLiteral("reverse"))).entryInfoList({QStringLiteral("*.dcm")}).value(0).filePath();
        QFile in(source);
        QVERIFY(in.open(QIODevice::ReadOnly));
        const QByteArray bytes = in.readAll();
        QFile cut(dir.filePath(QStringLiteral("cut.dcm")));
        QVERIFY(cut.open(QIODevice::WriteOnly));
        cut.write(bytes.left(bytes.size() - 700));
        cut.close();
        NullJobControl control;
        QString error;
        QVERIFY(!VolumeIO::open(dir.filePath(QStringLiteral("notes.dcm")), control, &error));
        QVERIFY2(error.contains(QStringLiteral("notes.dcm")), qPrintable(error));
        QVERIFY(!VolumeIO::open(dir.filePath(QStringLiteral("cut.dcm")), control, &error));
        QVERIFY2(error.contains(QStringLiteral("cut.dcm")) && error.contains(QStringLiteral("truncated")), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestDicom)
#include "test_dicom.moc"
