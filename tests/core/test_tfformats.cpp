// TF interchange: known files in each format read to the expected points, and every format's
// export read back gives the same table within the format's precision.
#include "tfd/TfFileDetails.h"
#include "tfd/TfFormats.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace tfd;
namespace {

std::unique_ptr<TransferFunction1D> as1D(std::unique_ptr<TransferFunction> tf) {
    if (!dynamic_cast<TransferFunction1D*>(tf.get())) return nullptr;
    return std::unique_ptr<TransferFunction1D>(static_cast<TransferFunction1D*>(tf.release()));
}

std::unique_ptr<TransferFunction1D> parse(const QByteArray& bytes, const QString& format, std::optional<ValueRange> range, QString* error) {
    return as1D(TfFormats::parse(bytes, format, TfReadOptions{range, {}}, error));
}

QByteArray serialise(const TransferFunction1D& tf, const QString& format) {
    QString error;
    const auto bytes = TfFormats::serialise(tf, format, {}, &error);
    if (!bytes) qFatal("%s", qPrintable(error));
    return *bytes;
}

QString nameFor(const QString& path) {
    const auto format = TfFormats::formatForPath(path);
    return format ? format->name : QString();
}

TransferFunction1D sampleTf() {
    TransferFunction1D tf({-1024.0, 3071.0}, 256);
    tf.setPoints({{-1024, {0, 0, 0, 0}},
                  {-300, {0.8f, 0.5f, 0.3f, 0.0f}},
                  {40, {0.9f, 0.2f, 0.2f, 0.15f}},
                  {400, {1.0f, 0.9f, 0.8f, 0.7f}},
                  {3071, {1, 1, 1, 0.9f}}});
    return tf;
}

float maxTableError(const TransferFunction1D& a, const TransferFunction1D& b) {
    float e = 0.f;
    for (int i = 0; i < a.tableSize(); ++i) {
        const Rgba x = a.evaluate(a.binCentre(i)), y = b.evaluate(a.binCentre(i));
        e = std::max({e, std::abs(x.r - y.r), std::abs(x.g - y.g), std::abs(x.b - y.b), std::abs(x.a - y.a)});
    }
    return e;
}

}  // namespace

class TestTfFormats : public QObject {
    Q_OBJECT
private slots:
    void slicerShadingIsReadAndWrittenBack() {
        QTemporaryDir dir;
        const QString vp = dir.filePath(QStringLiteral("in.vp"));
        QFile f(vp);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("1\n0\n0.35\n0.6\n0.45\n24\n4 -1000 0 3000 1\n4 0 1 255 1\n8 -1000 0 0 0 3000 1 1 1\n");
        f.close();
        const auto shading = slicerShading(vp);
        QVERIFY(shading);
        QCOMPARE(shading->shade, false);
        QCOMPARE(shading->ambient, 0.35f);
        QCOMPARE(shading->power, 24.f);
        QString error;
        auto tf = TfFormats::read(vp, {}, &error);
        QVERIFY2(tf, qPrintable(error));
        // Written back with it, in both of Slicer's formats; read again, the same.
        for (const char* name : {"out.vp", "out.vp.json"}) {
            const QString out = dir.filePath(QLatin1String(name));
            QVERIFY2(TfFormats::write(*tf, out, TfWriteOptions{nullptr, shading}, &error), qPrintable(error));
            QCOMPARE(slicerShading(out), shading);
        }
        // Without one, Slicer's usual values; other formats have none.
        const QString plain = dir.filePath(QStringLiteral("plain.vp"));
        QVERIFY(TfFormats::write(*tf, plain, {}, &error));
        QCOMPARE(slicerShading(plain), std::optional<SlicerShading>(SlicerShading{}));
        const QString pv = dir.filePath(QStringLiteral("x.pv.json"));
        QVERIFY(TfFormats::write(*tf, pv, {}, &error));
        QVERIFY(!slicerShading(pv));
    }

    void formatsByName() {
        QCOMPARE(nameFor(QStringLiteral("a/b.VP.json")), QStringLiteral("slicer-json"));
        QCOMPARE(nameFor(QStringLiteral("x.vp")), QStringLiteral("slicer-vp"));
        QCOMPARE(nameFor(QStringLiteral("x.1dt")), QStringLiteral("imagevis3d"));
        QCOMPARE(nameFor(QStringLiteral("x.tfi")), QStringLiteral("voreen"));
        QCOMPARE(nameFor(QStringLiteral("x.itf")), QStringLiteral("inviwo"));
        QCOMPARE(nameFor(QStringLiteral("x.pv.json")), QStringLiteral("paraview"));
        QCOMPARE(nameFor(QStringLiteral("x.json")), QStringLiteral("native"));
        QVERIFY(!TfFormats::formatForPath(QStringLiteral("x.png")));
        QVERIFY(TfFormats::formatByName(QStringLiteral("voreen")));
        QVERIFY(!TfFormats::formatByName(QStringLiteral("nope")));
        const QStringList names = TfFormats::formatNames();
        for (const char* n : {"native", "paraview", "slicer-vp", "slicer-json", "imagevis3d", "voreen", "inviwo"})
            QVERIFY2(names.contains(QLatin1String(n)), n);
    }

    // The registry: a format registered for a kind is asked before the host's for the files it
    // claims, writes only what it holds (the rest falls to the host's), and goes with its kind.
    void aKindsFormatIsAskedFirstAndGoesWithItsKind() {
        TfFileFormat mine;
        mine.name = QStringLiteral("test-vp");
        mine.kind = QStringLiteral("test-kind");
        mine.priority = 1;
        mine.suffixes = {QStringLiteral(".vp")};
        mine.filter = QStringLiteral("Test (*.vp)");
        mine.read = [](const QByteArray&, const TfReadOptions&, QString* error) -> std::unique_ptr<TransferFunction> {
            if (error) *error = QStringLiteral("test format read");
            return nullptr;
        };
        TfFileFormat::add(mine);
        QCOMPARE(nameFor(QStringLiteral("x.vp")), QStringLiteral("test-vp"));
        const TransferFunction1D tf = sampleTf();
        // It does not hold a 1D TF (it writes nothing): the host's Slicer format writes it.
        QCOMPARE(TfFormats::formatForPath(QStringLiteral("x.vp"), &tf)->name, QStringLiteral("slicer-vp"));
        QVERIFY(TfFormats::nameFilters().contains(QStringLiteral("Test (*.vp)")));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("t.vp"));
        QString error;
        QVERIFY2(TfFormats::write(tf, path, {}, &error), qPrintable(error));
        QVERIFY(!TfFormats::read(path, {}, &error));
        QVERIFY2(error.startsWith(path) && error.contains(QStringLiteral("test format read")), qPrintable(error));
        TfFileFormat::removeKind(mine.kind);
        QCOMPARE(nameFor(QStringLiteral("x.vp")), QStringLiteral("slicer-vp"));
        QVERIFY2(TfFormats::read(path, {}, &error), qPrintable(error));
    }

    // Done once for every format: files too large to be a TF are refused unread, a refused write
    // leaves the old file as it was, and the messages name the file.
    void sizeGuardAndAtomicWriteHoldForEveryFormat() {
        QTemporaryDir dir;
        for (const char* name : {"big.json", "big.vp", "big.1dt", "big.tfi", "big.itf", "big.pv.json"}) {
            const QString path = dir.filePath(QLatin1String(name));
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QVERIFY(f.resize(TfFormats::kMaxFileBytes + 1));  // sparse: no 64 MiB written
            f.close();
            QString error;
            QVERIFY(!TfFormats::read(path, {}, &error));
            QVERIFY2(error.startsWith(path) && error.contains(QStringLiteral("too large")), qPrintable(error));
        }
        const QString kept = dir.filePath(QStringLiteral("kept.tfi"));
        QString error;
        QVERIFY(TfFormats::write(sampleTf(), kept, {}, &error));
        const QByteArray before = TfFormats::readTfFile(kept, &error).value();
        // A TF that is not one-dimensional is refused by every other tool's format, naming its kind.
        class TwoD final : public TransferFunction {
        public:
            QString kind() const override { return QStringLiteral("test-2d"); }
            QJsonObject toJson() const override { return {{"kind", kind()}}; }
            std::unique_ptr<TransferFunction> clone() const override { return std::make_unique<TwoD>(); }
            bool equals(const TransferFunction& other) const override { return other.kind() == kind(); }
            Classification classify(const ClassifyContext&) const override { return Classification::refused(QStringLiteral("test")); }
        } twoD;
        QVERIFY(!TfFormats::write(twoD, kept, {}, &error));
        QVERIFY2(error.startsWith(kept) && error.contains(QStringLiteral("test-2d")), qPrintable(error));
        QCOMPARE(TfFormats::readTfFile(kept, &error).value(), before);
        QVERIFY(!TfFormats::write(sampleTf(), dir.filePath(QStringLiteral("no/such/dir/t.json")), {}, &error));
        QVERIFY2(error.contains(QStringLiteral("no/such/dir/t.json")), qPrintable(error));
    }

    void roundTripsEveryFormat_data() {
        QTest::addColumn<QString>("format");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("native") << QStringLiteral("native") << 0.0;
        QTest::newRow("paraview") << QStringLiteral("paraview") << 1e-6;
        QTest::newRow("slicer-vp") << QStringLiteral("slicer-vp") << 1e-6;
        QTest::newRow("slicer-json") << QStringLiteral("slicer-json") << 1e-6;
        QTest::newRow("imagevis3d") << QStringLiteral("imagevis3d") << 0.02;        // resampled at 256 entries
        QTest::newRow("voreen") << QStringLiteral("voreen") << 0.5 / 255.0 + 1e-6;  // 8-bit colours
    }
    void roundTripsEveryFormat() {
        QFETCH(QString, format);
        QFETCH(double, tolerance);
        const TransferFunction1D tf = sampleTf();
        QString error;
        const QByteArray bytes = serialise(tf, format);
        auto back = parse(bytes, format, tf.range(), &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->range(), tf.range());
        QVERIFY2(maxTableError(tf, *back) <= float(tolerance), qPrintable(QString::number(maxTableError(tf, *back))));
        if (format == QLatin1String("native")) QVERIFY(back->equals(tf));
    }

    void readsSlicerVpAsDocumented() {
        // The CT example from Slicer's documentation of the .vp format.
        const QByteArray vp =
            "1\n1\n0.9\n0.1\n0.2\n10\n"
            "14 -3024 0 -86.9767 0 45.3791 0.169643 139.919 0.589286 347.907 0.607143 1224.16 0.607143 3071 0.616071\n"
            "4 0 1 255 1\n"
            "28 -3024 0 0 0 -86.9767 0 0.25098 1 45.3791 1 0 0 139.919 1 0.894893 0.894893 347.907 1 1 0.25098 1224.16 1 1 1 3071 0.827451 0.658824 1\n";
        QString error;
        auto tf = parse(vp, QStringLiteral("slicer-vp"), std::nullopt, &error);
        QVERIFY2(tf, qPrintable(error));
        QCOMPARE(tf->range(), (ValueRange{-3024, 3071}));
        QCOMPARE(int(tf->points().size()), 7);
        const Rgba c = tf->evaluate(139.919);
        QVERIFY(std::abs(c.a - 0.589286f) < 1e-6f);
        QVERIFY(std::abs(c.g - 0.894893f) < 1e-6f);
        QVERIFY(std::abs(tf->evaluate(-86.9767).b - 1.f) < 1e-6f);
        // Truncated and lying files are refused with the reason.
        QVERIFY(!parse(vp.left(40), QStringLiteral("slicer-vp"), std::nullopt, &error));
        QVERIFY(error.contains(QStringLiteral("9 lines")));
        QByteArray lying = vp;
        lying.replace("14 -3024", "16 -3024");
        QVERIFY(!parse(lying, QStringLiteral("slicer-vp"), std::nullopt, &error));
        QVERIFY(error.contains(QStringLiteral("line 7")));
    }

    void readsParaViewColourMaps() {
        const QByteArray pv = R"([{"ColorSpace": "RGB", "Name": "test", "RGBPoints": [0, 0, 0, 1, 100, 1, 0, 0],
                                   "Points": [0, 0, 0.5, 0, 50, 1, 0.5, 0, 100, 0.5, 0.5, 0]}])";
        QString error;
        auto tf = parse(pv, QStringLiteral("native"), std::nullopt, &error);  // ".json": content decides
        QVERIFY2(tf, qPrintable(error));
        QCOMPARE(int(tf->points().size()), 3);
        const Rgba mid = tf->evaluate(50);
        QVERIFY(std::abs(mid.r - 0.5f) < 1e-6f && std::abs(mid.b - 0.5f) < 1e-6f && std::abs(mid.a - 1.f) < 1e-6f);
        QVERIFY(!parse(R"([{"RGBPoints": [0, 1, 2]}])", QStringLiteral("paraview"), std::nullopt, &error));
        QVERIFY(error.contains(QStringLiteral("RGBPoints")));
    }

    void readsImageVis3DOverTheGivenRange() {
        QString error;
        auto tf = parse("3\n0 0 0 0\n1 0 0 0.5\n1 1 1 1\n", QStringLiteral("imagevis3d"), ValueRange{-100, 100}, &error);
        QVERIFY2(tf, qPrintable(error));
        QCOMPARE(tf->range(), (ValueRange{-100, 100}));
        QCOMPARE(tf->evaluate(0).a, 0.5f);
        QCOMPARE(tf->evaluate(100).g, 1.f);
        QVERIFY(!parse("5\n0 0 0 0\n", QStringLiteral("imagevis3d"), std::nullopt, &error));
        QVERIFY(error.contains(QStringLiteral("5 entries")));
        QVERIFY(!parse("99999999\n", QStringLiteral("imagevis3d"), std::nullopt, &error));
    }

    void readsVoreenKeysAndSplits() {
        const QByteArray tfi = R"(<?xml version="1.0" encoding="UTF-8"?>
<VoreenData version="1"><TransFuncIntensity type="TransFuncIntensity"><Keys>
  <key type="TransFuncMappingKey"><intensity value="0"/><split value="false"/><colorL r="0" g="0" b="0" a="0"/></key>
  <key type="TransFuncMappingKey"><intensity value="0.5"/><split value="true"/><colorL r="255" g="0" b="0" a="51"/><colorR r="0" g="0" b="255" a="255"/></key>
  <key type="TransFuncMappingKey"><intensity value="1"/><split value="false"/><colorL r="255" g="255" b="255" a="255"/></key>
</Keys><lower value="0"/><upper value="1"/><domain x="0" y="1"/></TransFuncIntensity></VoreenData>)";
        QString error;
        auto tf = parse(tfi, QStringLiteral("voreen"), ValueRange{0, 1000}, &error);
        QVERIFY2(tf, qPrintable(error));
        QCOMPARE(int(tf->points().size()), 4);  // the split key is two points
        QVERIFY(std::abs(tf->evaluate(499.9).r - 1.f) < 0.01f);
        QVERIFY(std::abs(tf->evaluate(500.1).b - 1.f) < 0.01f);
        QVERIFY(std::abs(tf->evaluate(250).a - 0.1f) < 1e-3f);
        QVERIFY(!parse("<VoreenData><Keys><key>", QStringLiteral("voreen"), std::nullopt, &error));
    }

    void filesRoundTripThroughDisk() {
        QTemporaryDir dir;
        const TransferFunction1D tf = sampleTf();
        for (const char* name : {"t.json", "t.pv.json", "t.vp", "t.vp.json", "t.1dt", "t.tfi"}) {
            const QString path = dir.filePath(QString::fromLatin1(name));
            QString error;
            QVERIFY2(TfFormats::write(tf, path, {}, &error), qPrintable(error));
            auto back = as1D(TfFormats::read(path, TfReadOptions{tf.range(), {}}, &error));
            QVERIFY2(back, qPrintable(name + QStringLiteral(": ") + error));
            QVERIFY(maxTableError(tf, *back) < 0.02f);
        }
        QString error;
        QVERIFY(!TfFormats::read(dir.filePath(QStringLiteral("x.png")), {}, &error));
        QVERIFY(error.contains(QStringLiteral("unknown transfer function format")));
    }
};

QTEST_GUILESS_MAIN(TestTfFormats)
#include "test_tfformats.moc"
