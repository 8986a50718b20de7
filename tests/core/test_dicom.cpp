// DICOM import on series written by DCMTK itself (tests/data/SyntheticDicom) and on pydicom's
// DICOMDIR test tree: series found, splits, sorting, geometry, rescale, codecs, what is skipped.

#include "tfd/DicomImport.h"
#include "tfd/VolumeIO.h"

#include "../data/SyntheticDicom.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace tfd;
using namespace tfd::dicom;

namespace {

const QString kPydicomDicomDirs = QStringLiteral("/usr/lib/python3/dist-packages/pydicom/data/test_files/dicomdirtests");

bool copyTree(const QString& from, const QString& to) {
    QDir().mkpath(to);
    for (const QFileInfo& e : QDir(from).entryInfoList(QDir::AllEntries | QDir::NoDotAndDotDot)) {
        const QString target = QDir(to).filePath(e.fileName());
        if (e.isDir() ? !copyTree(e.filePath(), target) : !QFile::copy(e.filePath(), target)) return false;
    }
    return true;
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

    void phasesAtTheSamePositionsAreSplit() {
        const ScanResult scan = scanCase(QStringLiteral("two_phases"));
        QCOMPARE(int(scan.series.size()), 2);
        for (const Series& s : scan.series) {
            QCOMPARE(s.dimensions, (Volume::Dimensions{32, 24, 10}));
            QVERIFY(s.refusal.isEmpty());
            QVERIFY2(s.splitReason.contains(QStringLiteral("trigger time")), qPrintable(s.splitReason));
        }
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
    }

    void obliqueGeometry() {
        auto v = loadOnly(QStringLiteral("oblique"));
        QVERIFY(v);
        const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
        const Volume::Matrix3 expected{c, 0, -s, s, 0, c, 0, -1, 0};
        for (int i = 0; i < 9; ++i) QVERIFY2(std::abs(v->direction()[std::size_t(i)] - expected[std::size_t(i)]) < 1e-6, qPrintable(QString::number(i)));
        QCOMPARE(v->origin(), (Volume::Vector3{-10.0, -20.0, 30.0}));
        QCOMPARE(v->primary().value(v->index(5, 6, 7)), synthetic::storedValue(5, 6, 7) - 1024.0);
    }

    void enhancedMultiFrameSortedWithPerFrameRescale() {
        auto v = loadOnly(QStringLiteral("enhanced"));
        QVERIFY(v);
        QCOMPARE(v->dimensions(), (Volume::Dimensions{32, 24, 20}));
        QVERIFY(std::abs(v->spacing()[2] - 1.5) < 1e-9);
        QCOMPARE(v->origin(), (Volume::Vector3{-10.0, -20.0, 30.0}));
        for (int z = 0; z < 20; ++z) QCOMPARE(v->primary().value(v->index(3, 4, z)), synthetic::storedValue(3, 4, z) - (z % 2 == 0 ? 1024.0 : 1000.0));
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
        if (!QFileInfo::exists(kPydicomDicomDirs)) QSKIP("python3-pydicom is not installed");
        NullJobControl control;
        const ScanResult scan = Importer::scan(kPydicomDicomDirs + QStringLiteral("/DICOMDIR"), control);
        QVERIFY2(scan.notes.join(' ').contains(QStringLiteral("lists 31 images")), qPrintable(scan.notes.join('\n')));
        QCOMPARE(int(scan.series.size() + scan.skipped.size()) > 0, true);
        int images = 0;
        for (const auto& s : scan.series) images += int(s.slices.size());
        QCOMPARE(images + int(scan.skipped.size()), 31);
    }

    void dicomDirWithMissingFilesFallsBackToTheFolder() {
        if (!QFileInfo::exists(kPydicomDicomDirs)) QSKIP("python3-pydicom is not installed");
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
