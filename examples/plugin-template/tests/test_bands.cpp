// The example kind against its definition: tents of opacity, the more opaque band winning, a JSON
// round trip through the registered factory, and a 1D table as its classification.
#include "BandsFileFormat.h"
#include "BandsTransferFunction.h"
#include "EdgeBandsTransferFunction.h"

#include <tfd/Derivatives.h>

#include <QTest>

using example::Band;
using example::BandsTransferFunction;
using example::EdgeBandsTransferFunction;

class TestBands : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        tfd::TransferFunction::registerKind(BandsTransferFunction::kindName(), [](const QJsonObject& json, QString* error) {
            return std::unique_ptr<tfd::TransferFunction>(BandsTransferFunction::fromJsonBands(json, error));
        });
    }

    void tentsAndTheMoreOpaqueBandWin() {
        const BandsTransferFunction tf({0, 100}, {Band{40, 20, Qt::red, 0.8f}, Band{50, 40, Qt::blue, 0.5f}});
        QCOMPARE(tf.evaluate(40).a, 0.8f);                    // the red band's peak
        QVERIFY(std::abs(tf.evaluate(45).a - 0.4f) < 1e-6f);  // red 0.4 against blue 0.375
        QCOMPARE(tf.evaluate(45).r, 1.f);
        QCOMPARE(tf.evaluate(65).b, 1.f);  // only blue reaches 65
        QCOMPARE(tf.evaluate(90).a, 0.f);
    }

    void roundTripsThroughTheRegisteredFactory() {
        const BandsTransferFunction tf({-1000, 3000}, {Band{300, 200, QColor(250, 220, 180), 0.6f}});
        QString error;
        const auto back = tfd::TransferFunction::fromJson(tf.toJson(), &error);
        QVERIFY2(back, qPrintable(error));
        QVERIFY(back->equals(tf));
        QVERIFY(!BandsTransferFunction::fromJsonBands(QJsonObject{{"kind", BandsTransferFunction::kindName()}}, &error));
    }

    void classifiesIntoItsTable() {
        const BandsTransferFunction tf({0, 255}, {Band{128, 50, Qt::white, 1.f}});
        tfd::Volume volume({2, 2, 2});
        volume.addField(QStringLiteral("v"), tfd::ScalarType::UInt8).as<std::uint8_t>()[1] = 255;
        const tfd::Classification c = tf.classification({volume, nullptr});
        const auto* table = c.as<tfd::Table1D>();
        QVERIFY(table);
        QCOMPARE(int(table->table.size()), BandsTransferFunction::kTableSize);
        QCOMPARE(table->axis.range, tfd::ValueRange(0, 255));
        QVERIFY(table->table[std::size_t(BandsTransferFunction::kTableSize / 2)].a > 0.95f);
    }

    // The 2D kind: refused (saying why) until prepare() has computed the gradient, then a table
    // over (value, gradient magnitude) whose opacity is the band's on boundaries only.
    void edgeBandsClassifyOverTheDerivedGradient() {
        auto volume = std::make_shared<tfd::Volume>(tfd::Volume::Dimensions{16, 16, 16});
        auto* v = volume->addField(QStringLiteral("v"), tfd::ScalarType::UInt8).as<std::uint8_t>();
        for (std::size_t i = 0; i < volume->voxelCount(); ++i) v[i] = (i % 16) < 8 ? 0 : 200;  // a step along x
        const EdgeBandsTransferFunction tf(BandsTransferFunction({0, 255}, {Band{100, 200, Qt::white, 1.f}}), {0.1, 0.5});
        tfd::DerivedData store;
        store.reset(volume);
        const tfd::Classification before = tf.classification({*volume, &store});
        QVERIFY(!before.isDrawable());
        QVERIFY2(before.refusal().contains(QLatin1String("not computed yet")), qPrintable(before.refusal()));
        tf.prepare({volume, &store, nullptr});
        const tfd::Classification after = tf.classification({*volume, &store});
        const auto* t = after.as<tfd::Table2D>();
        QVERIFY2(t, qPrintable(after.refusal()));
        QVERIFY(t->y.derived);
        QCOMPARE(t->width, EdgeBandsTransferFunction::kValueBins);
        QCOMPARE(t->height, EdgeBandsTransferFunction::kGradientBins);
        QCOMPARE(t->at(t->width / 2 - 20, 0).a, 0.f);                             // flat: nothing
        QVERIFY(t->at(t->width / 2 - 20, t->height - 1).a > 0.5f);                // a strong edge: the band
        QVERIFY(tf.evaluate(100, 0.3).a > 0.f && tf.evaluate(100, 0.3).a < 1.f);  // on the ramp
        QString error;
        const auto back = EdgeBandsTransferFunction::fromJsonEdgeBands(tf.toJson(), &error);
        QVERIFY2(back && back->equals(tf), qPrintable(error));
    }

    // The plugin's file format: written and read back equal; a file that is not one is named so.
    void bandsCsvRoundTrips() {
        const tfd::TfFileFormat f = example::bandsCsvFormat();
        const BandsTransferFunction tf({-1000, 3000}, {Band{300, 200, QColor(250, 220, 180), 0.6f}, Band{1200, 400, Qt::white, 0.9f}});
        QString error;
        const auto bytes = f.write(tf, {}, &error);
        QVERIFY2(bytes, qPrintable(error));
        const auto back = f.read(*bytes, {}, &error);
        QVERIFY2(back && back->equals(tf), qPrintable(error + QString::fromUtf8(*bytes)));
        QVERIFY(!f.read("centre,width\n", {}, &error));  // not a band
        QVERIFY2(error.contains(QLatin1String("line 1")), qPrintable(error));
        QVERIFY(!f.read("100,50,#ffffff,0.5\n", {}, &error));  // bands, but no range
        QVERIFY2(error.contains(QLatin1String("range")), qPrintable(error));
        QVERIFY(!f.write(EdgeBandsTransferFunction(tf), {}, &error));
    }
};

QTEST_GUILESS_MAIN(TestBands)
#include "test_bands.moc"
