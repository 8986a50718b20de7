// VTK's image formats against files ParaView 5.11's own writers made (tests/data/vtk, by
// make_fixtures.py under pvpython): every .vti encoding (ascii, inline base64, appended raw and
// base64, with and without zlib, UInt32 and UInt64 headers) and legacy .vtk ASCII and BINARY, read
// with their values, types, geometry and fields; our .vti writer read back bit for bit, and, where
// Debian's paraview is installed, read by ParaView's reader with the same values; bad files named
// with their problem.
#include "FileSupport.h"
#include "tfd/VolumeIO.h"

#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstring>

using namespace tfd;

namespace {

const QString kFixtures = QStringLiteral(TFD_SOURCE_DIR "/tests/data/vtk/");

std::shared_ptr<Volume> open(const QString& path, QString* error = nullptr) {
    NullJobControl control;
    QString e;
    auto v = VolumeIO::open(path, control, &e);
    if (error) *error = e;
    if (!v && !error) qWarning("%s", qPrintable(e));
    return std::shared_ptr<Volume>(std::move(v));
}

// What make_fixtures.py writes: value i of array k is (i * (3 + k)) % 251, minus 100 for signed
// integers, times 0.25 minus 7.5 for floats.
double expected(std::size_t i, int k, bool isSigned, bool isFloat) {
    const double v = double((i * std::size_t(3 + k)) % 251);
    return isFloat ? v * 0.25 - 7.5 : isSigned ? v - 100.0 : v;
}

using tfd::test::readFile;
using tfd::test::writeFile;

}  // namespace

class TestVtk : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void paraViewsFilesReadWithTheirValuesAndGeometry_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("type");
        QTest::addColumn<int>("fields");
        QTest::addColumn<bool>("isSigned");
        QTest::addColumn<bool>("isFloat");
        QTest::addColumn<bool>("hasDirection");
        QTest::newRow("ascii u8") << QStringLiteral("ascii-u8.vti") << int(ScalarType::UInt8) << 1 << false << false << true;
        QTest::newRow("inline base64 i16") << QStringLiteral("binary-i16.vti") << int(ScalarType::Int16) << 1 << true << false << true;
        QTest::newRow("inline base64 zlib u16") << QStringLiteral("binary-zlib-u16.vti") << int(ScalarType::UInt16) << 1 << false << false << true;
        QTest::newRow("appended raw f32") << QStringLiteral("appended-raw-f32.vti") << int(ScalarType::Float32) << 1 << false << true << true;
        QTest::newRow("appended raw zlib i32, two arrays, UInt64 headers")
            << QStringLiteral("appended-raw-zlib-i32-two.vti") << int(ScalarType::Int32) << 2 << true << false << true;
        QTest::newRow("appended base64 f64 (narrowed)")
            << QStringLiteral("appended-base64-f64.vti") << int(ScalarType::Float32) << 1 << false << true << true;
        QTest::newRow("legacy ascii i16") << QStringLiteral("legacy-ascii-i16.vtk") << int(ScalarType::Int16) << 1 << true << false << false;
        QTest::newRow("legacy binary f32 (big-endian)")
            << QStringLiteral("legacy-binary-f32.vtk") << int(ScalarType::Float32) << 1 << false << true << false;
    }

    void paraViewsFilesReadWithTheirValuesAndGeometry() {
        QFETCH(QString, file);
        QFETCH(int, type);
        QFETCH(int, fields);
        QFETCH(bool, isSigned);
        QFETCH(bool, isFloat);
        QFETCH(bool, hasDirection);
        const auto v = open(kFixtures + file);
        QVERIFY(v);
        QCOMPARE(v->dimensions(), (Volume::Dimensions{7, 5, 4}));
        QCOMPARE(v->spacing(), (Volume::Vector3{0.5, 0.75, 2.0}));
        QCOMPARE(v->origin(), (Volume::Vector3{-3.0, 10.0, 1.5}));
        if (hasDirection) QCOMPARE(v->direction(), (Volume::Matrix3{0, -1, 0, 1, 0, 0, 0, 0, 1}));
        QCOMPARE(v->fieldCount(), fields);
        for (int k = 0; k < fields; ++k) {
            const ScalarField& f = v->field(k);
            QCOMPARE(int(f.type()), type);
            QCOMPARE(f.name(), QStringLiteral("field%1").arg(k));
            for (std::size_t i = 0; i < v->voxelCount(); ++i)
                if (f.value(i) != expected(i, k, isSigned, isFloat))
                    QFAIL(qPrintable(
                        QStringLiteral("field %1, voxel %2: %3, not %4").arg(k).arg(i).arg(f.value(i)).arg(expected(i, k, isSigned, isFloat))));
        }
        if (file.contains(QLatin1String("f64"))) QVERIFY(v->warnings.join(' ').contains(QStringLiteral("narrowed")));
    }

    void ourVtiReadsBackBitForBit() {
        // Every field type, two fields, a grid with an odd direction and origin.
        auto v = std::make_shared<Volume>(Volume::Dimensions{33, 17, 9});
        v->setSpacing({0.3, 0.4, 1.25});
        v->setOrigin({-12.5, 3.25, 100.0});
        const double c = std::cos(0.3), s = std::sin(0.3);
        v->setDirection({c, -s, 0, s, c, 0, 0, 0, 1});
        const ScalarType types[] = {ScalarType::UInt8,  ScalarType::Int8,  ScalarType::UInt16, ScalarType::Int16,
                                    ScalarType::UInt32, ScalarType::Int32, ScalarType::Float32};
        for (ScalarType t : types) {
            auto& f = v->addField(QStringLiteral("f_%1").arg(scalarTypeName(t)), t);
            auto* bytes = static_cast<unsigned char*>(f.data());
            for (std::size_t i = 0; i < f.byteSize(); ++i) bytes[i] = static_cast<unsigned char>((i * 131 + 7) % 253);
            if (t == ScalarType::Float32)
                for (std::size_t i = 0; i < v->voxelCount(); ++i) f.as<float>()[i] = float(i) * 0.125f - 40.f;
            f.invalidateStatistics();
        }
        const QString path = m_dir.filePath(QStringLiteral("ours.vti"));
        QString error;
        QVERIFY2(VolumeIO::write(*v, path, &error), qPrintable(error));
        const auto back = open(path);
        QVERIFY(back);
        QCOMPARE(back->dimensions(), v->dimensions());
        QCOMPARE(back->spacing(), v->spacing());
        QCOMPARE(back->origin(), v->origin());
        QCOMPARE(back->direction(), v->direction());
        QCOMPARE(back->fieldCount(), v->fieldCount());
        for (int k = 0; k < v->fieldCount(); ++k) {
            QCOMPARE(back->field(k).type(), v->field(k).type());
            QCOMPARE(back->field(k).name(), v->field(k).name());
            QVERIFY(std::memcmp(back->field(k).data(), v->field(k).data(), v->field(k).byteSize()) == 0);
        }
    }

    void paraViewReadsOurVtiWithTheSameValues() {
        // ParaView's own reader (pvpython, Debian's paraview) on what we write: every fixture,
        // converted to .vti by us, must give ParaView the values and geometry we read.
        const QString pvpython = QStandardPaths::findExecutable(QStringLiteral("pvpython"));
        if (pvpython.isEmpty()) QFAIL("Debian's paraview (pvpython) is not installed: the check through ParaView's reader is not run");
        const QString script = m_dir.filePath(QStringLiteral("check.py"));
        QVERIFY(writeFile(
            script,
            "import sys\n"
            "from vtkmodules.vtkIOXML import vtkXMLImageDataReader\n"
            "r = vtkXMLImageDataReader()\n"
            "r.SetFileName(sys.argv[1])\n"
            "r.Update()\n"
            "img = r.GetOutput()\n"
            "print('dims', *img.GetDimensions())\n"
            "print('spacing', *img.GetSpacing())\n"
            "print('origin', *img.GetOrigin())\n"
            "m = img.GetDirectionMatrix()\n"
            "print('direction', *[m.GetElement(i, j) for i in range(3) for j in range(3)])\n"
            "pd = img.GetPointData()\n"
            "for a in range(pd.GetNumberOfArrays()):\n"
            "    arr = pd.GetArray(a)\n"
            "    print('array', arr.GetName(), arr.GetDataTypeAsString(), repr(sum(arr.GetTuple1(i) * (i % 7 + 1) for i in range(arr.GetNumberOfTuples()))))\n"));
        for (const char* name : {"ascii-u8.vti", "binary-i16.vti", "binary-zlib-u16.vti", "appended-raw-f32.vti", "appended-raw-zlib-i32-two.vti",
                                 "appended-base64-f64.vti", "legacy-ascii-i16.vtk", "legacy-binary-f32.vtk"}) {
            const auto v = open(kFixtures + QLatin1String(name));
            QVERIFY(v);
            const QString ours = m_dir.filePath(QStringLiteral("pv-%1.vti").arg(QLatin1String(name)));
            QString error;
            QVERIFY2(VolumeIO::write(*v, ours, &error), qPrintable(error));
            QProcess p;
            p.start(pvpython, {script, ours});
            QVERIFY(p.waitForFinished(120000));
            QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
            const QStringList lines = QString::fromUtf8(p.readAllStandardOutput()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
            QCOMPARE(lines.value(0), QStringLiteral("dims 7 5 4"));
            QCOMPARE(lines.value(1), QStringLiteral("spacing 0.5 0.75 2.0"));
            QCOMPARE(lines.value(2), QStringLiteral("origin -3.0 10.0 1.5"));
            QStringList arrays;
            for (const QString& l : lines)
                if (l.startsWith(QLatin1String("array"))) arrays << l;
            QCOMPARE(arrays.size(), v->fieldCount());
            for (int k = 0; k < v->fieldCount(); ++k) {
                double sum = 0;
                for (std::size_t i = 0; i < v->voxelCount(); ++i) sum += v->field(k).value(i) * double(i % 7 + 1);
                const QStringList parts = arrays[k].split(QLatin1Char(' '));
                QCOMPARE(parts.value(1), v->field(k).name());
                QVERIFY2(std::abs(parts.last().toDouble() - sum) <= 1e-9 * std::max(1.0, std::abs(sum)), qPrintable(arrays[k]));
            }
        }
    }

    void badFilesAreNamedWithTheirProblem_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("problem");
        const QByteArray good = readFile(kFixtures + QStringLiteral("appended-raw-f32.vti"));
        const QByteArray zlib = readFile(kFixtures + QStringLiteral("appended-raw-zlib-i32-two.vti"));
        QTest::newRow("truncated appended data") << QStringLiteral("cut.vti") << good.left(good.size() - 200) << QStringLiteral("truncated");
        QByteArray lying = good;
        lying.replace("WholeExtent=\"0 6 0 4 0 3\"", "WholeExtent=\"0 60000 0 60000 0 60000\"");
        lying.replace("Extent=\"0 6 0 4 0 3\"", "Extent=\"0 60000 0 60000 0 60000\"");
        QTest::newRow("a lying extent") << QStringLiteral("huge.vti") << lying << QStringLiteral("");
        QByteArray blocks = zlib;
        const qsizetype at = blocks.indexOf('_', blocks.indexOf("<AppendedData")) + 1;
        blocks[at] = char(0x7f);  // the block count's low byte
        QTest::newRow("a lying compression header") << QStringLiteral("blocks.vti") << blocks << QStringLiteral("compression header");
        QTest::newRow("not image data") << QStringLiteral("poly.vti")
                                        << QByteArray("<?xml version=\"1.0\"?><VTKFile type=\"PolyData\"><PolyData/></VTKFile>")
                                        << QStringLiteral("PolyData");
        QTest::newRow("not XML") << QStringLiteral("junk.vti") << QByteArray("\x01\x02 this is not xml <<<") << QStringLiteral("");
        QByteArray badType = good;
        badType.replace("type=\"Float32\"", "type=\"Complex128\"");
        QTest::newRow("an unknown type") << QStringLiteral("type.vti") << badType << QStringLiteral("Complex128");
        QTest::newRow("legacy without dimensions") << QStringLiteral("nodims.vtk")
                                                   << QByteArray("# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\nPOINT_DATA 8\n")
                                                   << QStringLiteral("DIMENSIONS");
        QTest::newRow("legacy short of values")
            << QStringLiteral("short.vtk")
            << QByteArray(
                   "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nPOINT_DATA 8\nSCALARS s float\nLOOKUP_TABLE default\n1 2 3\n")
            << QStringLiteral("numbers");
        QTest::newRow("legacy polydata") << QStringLiteral("poly.vtk") << QByteArray("# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n")
                                         << QStringLiteral("STRUCTURED_POINTS");
    }

    void badFilesAreNamedWithTheirProblem() {
        QFETCH(QString, name);
        QFETCH(QByteArray, content);
        QFETCH(QString, problem);
        const QString path = m_dir.filePath(name);
        QVERIFY(writeFile(path, content));
        QString error;
        QVERIFY(!open(path, &error));
        QVERIFY2(error.contains(name), qPrintable(error));
        QVERIFY2(error.contains(problem), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestVtk)
#include "test_vtk.moc"
