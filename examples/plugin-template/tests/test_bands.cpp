// The example kind against its definition: tents of opacity, the more opaque band winning, a JSON
// round trip through the registered factory, and a 1D table as its classification.
#include "BandsTransferFunction.h"

#include <QTest>

using example::Band;
using example::BandsTransferFunction;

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
};

QTEST_GUILESS_MAIN(TestBands)
#include "test_bands.moc"
