// NRRD and MetaImage readers on files written here byte by byte: every encoding and byte order
// reads to the written values and geometry; truncated files and lying headers are refused with
// the file's name and the problem, before any large allocation.
#include "tfd/VolumeIO.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <zlib.h>

#include <cmath>
#include <cstring>

using namespace tfd;

namespace {

std::vector<std::int16_t> ramp(int n) {
    std::vector<std::int16_t> v(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) v[std::size_t(i)] = std::int16_t(i * 7 - 1000);
    return v;
}

QByteArray bytes(const void* p, std::size_t n) { return QByteArray(static_cast<const char*>(p), qsizetype(n)); }

QByteArray gzip(const QByteArray& in) {
    z_stream z{};
    deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);  // gzip wrapper
    QByteArray out(qsizetype(deflateBound(&z, uLong(in.size())) + 32), 0);
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
    z.avail_in = uInt(in.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = uInt(out.size());
    deflate(&z, Z_FINISH);
    out.resize(qsizetype(z.total_out));
    deflateEnd(&z);
    return out;
}

QByteArray swapped16(const QByteArray& in) {
    QByteArray out = in;
    for (qsizetype i = 0; i + 1 < out.size(); i += 2) std::swap(out[i], out[i + 1]);
    return out;
}

}  // namespace

class TestReaders : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    const std::vector<std::int16_t> m_values = ramp(4 * 3 * 2);

    QString write(const QString& name, const QByteArray& content) {
        QString path = m_dir.filePath(name);
        QFile f(path);
        f.open(QIODevice::WriteOnly);
        f.write(content);
        return path;
    }
    std::shared_ptr<Volume> open(const QString& path, QString* error = nullptr) {
        NullJobControl control;
        QString e;
        auto v = VolumeIO::open(path, control, &e);
        if (error) *error = e;
        return v;
    }
    void checkValues(const Volume& v) {
        QCOMPARE(v.dimensions(), (Volume::Dimensions{4, 3, 2}));
        QCOMPARE(v.primary().type(), ScalarType::Int16);
        for (std::size_t i = 0; i < m_values.size(); ++i) QCOMPARE(v.primary().value(i), double(m_values[i]));
    }

private slots:
    void nrrdRawLittleEndianWithGeometry() {
        const QByteArray header =
            "NRRD0004\n# a comment\ntype: short\ndimension: 3\nspace: left-posterior-superior\nsizes: 4 3 2\n"
            "space directions: (0.5,0,0) (0,0.75,0) (0,0,2.5)\nspace origin: (-10,20.5,3)\nendian: little\nencoding: raw\n\n";
        auto v = open(write(QStringLiteral("a.nrrd"), header + bytes(m_values.data(), m_values.size() * 2)));
        QVERIFY(v);
        checkValues(*v);
        QCOMPARE(v->spacing(), (Volume::Vector3{0.5, 0.75, 2.5}));
        QCOMPARE(v->origin(), (Volume::Vector3{-10, 20.5, 3}));
        QCOMPARE(v->direction(), (Volume::Matrix3{1, 0, 0, 0, 1, 0, 0, 0, 1}));
    }

    void nrrdBigEndianGzipAndRas() {
        const QByteArray header =
            "NRRD0005\ntype: int16\ndimension: 3\nspace: right-anterior-superior\nsizes: 4 3 2\n"
            "space directions: (1,0,0) (0,1,0) (0,0,1)\nspace origin: (5,6,7)\nendian: big\nencoding: gzip\n\n";
        auto v = open(write(QStringLiteral("b.nrrd"), header + gzip(swapped16(bytes(m_values.data(), m_values.size() * 2)))));
        QVERIFY(v);
        checkValues(*v);
        // RAS to LPS: x and y flip.
        QCOMPARE(v->origin(), (Volume::Vector3{-5, -6, 7}));
        QCOMPARE(v->direction(), (Volume::Matrix3{-1, 0, 0, 0, -1, 0, 0, 0, 1}));
    }

    void nrrdDetachedHeader() {
        write(QStringLiteral("c.raw"), bytes(m_values.data(), m_values.size() * 2));
        const QByteArray header = "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\nspacings: 1 1 3\nencoding: raw\ndata file: c.raw\n\n";
        auto v = open(write(QStringLiteral("c.nhdr"), header));
        QVERIFY(v);
        checkValues(*v);
        QCOMPARE(v->spacing()[2], 3.0);
        QString error;
        QVERIFY(!open(write(QStringLiteral("d.nhdr"), QByteArray(header).replace("c.raw", "gone.raw")), &error));
        QVERIFY2(error.contains(QStringLiteral("gone.raw")), qPrintable(error));
    }

    void nrrdBadInputIsRefusedByName() {
        QString error;
        const QByteArray header = "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\nencoding: raw\n\n";
        QVERIFY(!open(write(QStringLiteral("short.nrrd"), header + QByteArray(10, 'x')), &error));
        QVERIFY(error.contains(QStringLiteral("short.nrrd")) && error.contains(QStringLiteral("truncated")));
        QVERIFY(!open(write(QStringLiteral("huge.nrrd"), QByteArray(header).replace("4 3 2", "100000 100000 100000")), &error));
        QVERIFY2(error.contains(QStringLiteral("exceed")), qPrintable(error));  // refused before allocating 2 PB
        QVERIFY(!open(write(QStringLiteral("gz.nrrd"), QByteArray(header).replace("raw", "gzip") + "not gzip at all"), &error));
        QVERIFY(error.contains(QStringLiteral("gz.nrrd")));
        QVERIFY(!open(write(QStringLiteral("2d.nrrd"), QByteArray(header).replace("dimension: 3", "dimension: 2")), &error));
        QVERIFY(error.contains(QStringLiteral("2-dimensional")));
        QVERIFY(!open(write(QStringLiteral("i64.nrrd"), QByteArray(header).replace("short", "int64")), &error));
        QVERIFY2(error.contains(QStringLiteral("int64")) && error.contains(QStringLiteral("not supported")), qPrintable(error));
        QVERIFY(!open(write(QStringLiteral("fake.nrrd"), "hello"), &error));
        QVERIFY(error.contains(QStringLiteral("not a NRRD")));
        QVERIFY(!open(write(QStringLiteral("empty.nrrd"), ""), &error));
    }

    void nrrdDoubleIsNarrowedToFloat() {
        std::vector<double> values(24);
        for (std::size_t i = 0; i < values.size(); ++i) values[i] = double(i) * 0.37 - 3.0;
        auto v = open(write(QStringLiteral("dbl.nrrd"), QByteArray("NRRD0004\ntype: double\ndimension: 3\nsizes: 4 3 2\nencoding: raw\n\n") +
                                                            bytes(values.data(), values.size() * sizeof(double))));
        QVERIFY(v);
        QCOMPARE(v->primary().type(), ScalarType::Float32);
        QCOMPARE(v->primary().value(23), double(float(23 * 0.37 - 3.0)));
        QVERIFY(v->warnings.join(' ').contains(QStringLiteral("narrowed")));
    }

    void niftiWrittenAndReadBackWithGeometry() {
        auto v = std::make_shared<Volume>(Volume::Dimensions{4, 3, 2});
        std::memcpy(v->addField(QStringLiteral("t1"), ScalarType::Int16).data(), m_values.data(), m_values.size() * 2);
        v->setSpacing({0.5, 0.75, 2.0});
        v->setOrigin({10.0, -20.0, 30.0});
        const double c = std::cos(0.3), s = std::sin(0.3);
        v->setDirection({c, -s, 0, s, c, 0, 0, 0, 1});
        for (const char* name : {"round.nii", "round.nii.gz", "round.nrrd", "round.nhdr", "round.mha", "round.mhd"}) {
            QString error;
            const QString path = m_dir.filePath(QString::fromLatin1(name));
            QVERIFY2(VolumeIO::write(*v, path, &error), qPrintable(error));
            auto back = open(path, &error);
            QVERIFY2(back, qPrintable(error));
            checkValues(*back);
            for (int i = 0; i < 3; ++i) {
                QVERIFY(std::abs(back->spacing()[std::size_t(i)] - v->spacing()[std::size_t(i)]) < 1e-5);
                QVERIFY(std::abs(back->origin()[std::size_t(i)] - v->origin()[std::size_t(i)]) < 1e-4);
            }
            for (int i = 0; i < 9; ++i) QVERIFY2(std::abs(back->direction()[std::size_t(i)] - v->direction()[std::size_t(i)]) < 1e-5, name);
        }
    }

    void niftiLyingAndTruncatedHeadersAreRefused() {
        QString error;
        auto v = std::make_shared<Volume>(Volume::Dimensions{4, 3, 2});
        std::memcpy(v->addField(QStringLiteral("t1"), ScalarType::Int16).data(), m_values.data(), m_values.size() * 2);
        const QString good = m_dir.filePath(QStringLiteral("good.nii"));
        QVERIFY(VolumeIO::write(*v, good, &error));
        QFile f(good);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray bytesOnDisk = f.readAll();
        // Cut the voxels short.
        QVERIFY(!open(write(QStringLiteral("cut.nii"), bytesOnDisk.left(bytesOnDisk.size() - 10)), &error));
        QVERIFY2(error.contains(QStringLiteral("cut.nii")) && error.contains(QStringLiteral("truncated")), qPrintable(error));
        // Claim 30000 x 30000 x 2 voxels (dim[1], dim[2] at byte 42, 44) in a 400-byte file.
        QByteArray lying = bytesOnDisk;
        const std::int16_t big = 30000;
        std::memcpy(lying.data() + 42, &big, 2);
        std::memcpy(lying.data() + 44, &big, 2);
        QVERIFY(!open(write(QStringLiteral("lying.nii"), lying), &error));
        QVERIFY2(error.contains(QStringLiteral("lying.nii")) && error.contains(QStringLiteral("truncated")), qPrintable(error));
        QVERIFY(!open(write(QStringLiteral("junk.nii"), "not a nifti header at all"), &error));
        QVERIFY2(error.contains(QStringLiteral("junk.nii")), qPrintable(error));
    }

    void rawFilesByNameAndByParameters() {
        const QByteArray data = bytes(m_values.data(), m_values.size() * 2);
        auto v = open(write(QStringLiteral("ramp_4x3x2_int16.raw"), data));
        QVERIFY(v);
        checkValues(*v);
        // Big endian with a header, described in full.
        RawParameters p;
        p.dimensions = {4, 3, 2};
        p.type = ScalarType::Int16;
        p.bigEndian = true;
        p.headerBytes = 16;
        p.spacing = {1, 1, 2.5};
        const QString path = write(QStringLiteral("scan.bin"), QByteArray(16, 'h') + swapped16(data));
        v = open(p.toSource(path));
        QVERIFY(v);
        checkValues(*v);
        QCOMPARE(v->spacing()[2], 2.5);
        // The name parser.
        bool complete = false;
        auto g = RawParameters::guessFromName(QStringLiteral("/x/head-512x512x300-int16-be-0.5x0.5x1mm.raw"), 0, &complete);
        QVERIFY(complete);
        QCOMPARE(g.dimensions, (Volume::Dimensions{512, 512, 300}));
        QCOMPARE(g.type, ScalarType::Int16);
        QVERIFY(g.bigEndian);
        QCOMPARE(g.spacing, (Volume::Vector3{0.5, 0.5, 1.0}));
        g = RawParameters::guessFromName(QStringLiteral("engine_256x256x128.raw"), 256 * 256 * 128, &complete);
        QVERIFY(complete);
        QCOMPARE(g.type, ScalarType::UInt8);  // one byte per voxel: the size tells
        RawParameters::guessFromName(QStringLiteral("engine_256x256x128.raw"), 256 * 256 * 128 * 2, &complete);
        QVERIFY(!complete);  // two bytes per voxel: signed or not is the user's call
        // Too short for what the parameters say: refused with the numbers.
        QString error;
        p.dimensions = {40, 30, 20};
        QVERIFY(!open(p.toSource(path), &error));
        QVERIFY2(error.contains(QStringLiteral("scan.bin")) && error.contains(QStringLiteral("48016")), qPrintable(error));
        QVERIFY(!open(write(QStringLiteral("mystery.raw"), data), &error));
        QVERIFY2(error.contains(QStringLiteral("raw dialog")), qPrintable(error));
    }

    void metaImageLocalDetachedAndCompressed() {
        const QByteArray header =
            "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
            "TransformMatrix = 0 1 0 -1 0 0 0 0 1\nOffset = 1 2 3\nElementSpacing = 0.8 0.8 1.5\nDimSize = 4 3 2\n"
            "ElementType = MET_SHORT\n";
        const QByteArray data = bytes(m_values.data(), m_values.size() * 2);
        auto local = open(write(QStringLiteral("a.mha"), header + "ElementDataFile = LOCAL\n" + data));
        QVERIFY(local);
        checkValues(*local);
        QCOMPARE(local->spacing(), (Volume::Vector3{0.8, 0.8, 1.5}));
        QCOMPARE(local->origin(), (Volume::Vector3{1, 2, 3}));
        // Each triple is one axis' direction: x runs along +y, y along -x.
        QCOMPARE(local->direction(), (Volume::Matrix3{0, -1, 0, 1, 0, 0, 0, 0, 1}));
        write(QStringLiteral("b.raw"), swapped16(data));
        auto detached = open(write(QStringLiteral("b.mhd"), QByteArray(header).replace("MSB = False", "MSB = True") + "ElementDataFile = b.raw\n"));
        QVERIFY(detached);
        checkValues(*detached);
        QByteArray z(qsizetype(compressBound(uLong(data.size()))), 0);
        uLongf zl = uLongf(z.size());
        compress2(reinterpret_cast<Bytef*>(z.data()), &zl, reinterpret_cast<const Bytef*>(data.data()), uLong(data.size()), 6);
        z.resize(qsizetype(zl));
        auto compressed = open(write(QStringLiteral("c.mha"), header + "CompressedData = True\nElementDataFile = LOCAL\n" + z));
        QVERIFY(compressed);
        checkValues(*compressed);
        QString error;
        QVERIFY(!open(write(QStringLiteral("t.mha"), header + "ElementDataFile = LOCAL\n" + data.left(7)), &error));
        QVERIFY(error.contains(QStringLiteral("t.mha")) && error.contains(QStringLiteral("truncated")));
        QVERIFY(!open(write(QStringLiteral("x.mha"), "ObjectType = Image\n"), &error));
        QVERIFY(error.contains(QStringLiteral("x.mha")));
    }
};

QTEST_GUILESS_MAIN(TestReaders)
#include "test_readers.moc"
