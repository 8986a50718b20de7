// The 1D TF model: the table from control points (against hand-computed interpolation), direct
// table edits, value-range mapping for 8-bit, 16-bit signed and float data, and JSON.
#include "tfd/TransferFunction1D.h"

#include <QJsonArray>
#include "Numeric.h"

#include <QTest>

#include <cmath>

using namespace tfd;

namespace {
// This suite's tolerance is tighter than the shared default: the table is computed in float from
// exact control points.
bool near(double a, double b) { return tfd::test::near(a, b, 1e-6); }
}  // namespace

class TestTransferFunction : public QObject {
    Q_OBJECT
private slots:
    void tableFromPointsIsPiecewiseLinearAtBinCentres() {
        TransferFunction1D tf({0.0, 100.0}, 10);
        tf.setPoints({{20.0, {1, 0, 0, 0.0f}}, {60.0, {0, 0, 1, 0.8f}}});
        const auto& t = tf.table();
        QCOMPARE(int(t.size()), 10);
        // Bin centres are 5, 15, ..., 95.
        QCOMPARE(tf.binCentre(0), 5.0);
        QCOMPARE(tf.binCentre(9), 95.0);
        QCOMPARE(t[0], (Rgba{1, 0, 0, 0}));     // constant before the first point
        QCOMPARE(t[9], (Rgba{0, 0, 1, 0.8f}));  // constant after the last
        // 45 lies 25/40 of the way from 20 to 60.
        QVERIFY(near(t[4].a, 0.8f * 25.f / 40.f));
        QVERIFY(near(t[4].r, 1.f - 25.f / 40.f));
        QVERIFY(near(t[4].b, 25.f / 40.f));
    }

    void emptyTfIsTransparent() {
        TransferFunction1D tf({0, 1}, 4);
        for (const auto& e : tf.table()) QCOMPARE(e, Rgba{});
    }

    void pointsStaySortedAndClamped() {
        TransferFunction1D tf({0, 10});
        QCOMPARE(tf.addPoint({5, {0, 0, 0, 0.5f}}), 0);
        QCOMPARE(tf.addPoint({2, {0, 0, 0, 2.0f}}), 0);  // opacity clamped to 1
        QCOMPARE(tf.points()[0].colour.a, 1.f);
        QCOMPARE(tf.addPoint({std::nan(""), {}}), -1);  // NaN refused
        QCOMPARE(tf.movePoint(0, {9, {0, 0, 0, 0.1f}}), 1);
        QCOMPARE(tf.points()[1].value, 9.0);
        tf.removePoint(0);
        QCOMPARE(int(tf.points().size()), 1);
        tf.removePoint(7);  // out of range: ignored
        QCOMPARE(int(tf.points().size()), 1);
    }

    void tableEditsAreExact() {
        TransferFunction1D tf({-1000.0, 3000.0}, 16);
        std::vector<Rgba> genes(16);
        for (int i = 0; i < 16; ++i) genes[std::size_t(i)] = {float(i) / 15.f, 0.5f, 1.f - float(i) / 15.f, float(i % 3) / 2.f};
        tf.setTable(genes);
        QCOMPARE(tf.table(), genes);
        QCOMPARE(int(tf.points().size()), 16);
        // Editors keep working on the result: a point edit changes only its neighbourhood.
        tf.movePoint(3, {tf.binCentre(3), {0, 0, 0, 1}});
        QCOMPARE(tf.table()[3].a, 1.f);
        QCOMPARE(tf.table()[10], genes[10]);
    }

    void valueRangeMapping8Bit() {
        TransferFunction1D tf({0.0, 255.0}, 256);
        QCOMPARE(tf.binOf(0.0), 0);
        QCOMPARE(tf.binOf(255.0), 255);
        QCOMPARE(tf.binOf(128.0), 128);
        QCOMPARE(tf.binOf(-5.0), 0);     // clamped
        QCOMPARE(tf.binOf(300.0), 255);  // clamped
    }

    void valueRangeMappingSigned16Hounsfield() {
        TransferFunction1D tf({-1024.0, 3071.0}, 4096);
        QCOMPARE(tf.binOf(-1024.0), 0);
        QCOMPARE(tf.binOf(0.0), 1024);
        QCOMPARE(tf.binOf(3071.0), 4095);
        tf.setPoints({{-1000.0, {0, 0, 0, 0}}, {400.0, {1, 1, 1, 1}}});
        // Bone (700 HU) is opaque, air (-1000 HU) clear, water (0 HU) at 1000/1400 of the ramp.
        QCOMPARE(tf.table()[std::size_t(tf.binOf(700.0))].a, 1.f);
        QCOMPARE(tf.table()[std::size_t(tf.binOf(-1010.0))].a, 0.f);
        QVERIFY(near(tf.evaluate(0.0).a, 1000.f / 1400.f));
    }

    void valueRangeMappingFloat() {
        Volume v({3, 1, 1});
        auto& f = v.addField(QStringLiteral("pressure"), ScalarType::Float32);
        f.as<float>()[0] = -0.25f;
        f.as<float>()[1] = std::nanf("");
        f.as<float>()[2] = 0.75f;
        const auto tf = TransferFunction1D::defaultFor(f);
        QCOMPARE(tf.range(), (ValueRange{-0.25, 0.75}));
        QCOMPARE(tf.binOf(0.25), 128);
        QCOMPARE(tf.binOf(std::nan("")), 0);
    }

    void constantFieldStillHasADomain() {
        Volume v({2, 1, 1});
        v.addField(QStringLiteral("c"), ScalarType::UInt8);
        const auto tf = TransferFunction1D::defaultFor(v.primary());
        QVERIFY(tf.range().span() > 0.0);
        QCOMPARE(int(tf.table().size()), TransferFunction1D::kDefaultTableSize);
    }

    void jsonRoundTrip() {
        TransferFunction1D tf({-1024.0, 3071.0}, 1024);
        tf.setPoints({{-500.5, {0.1f, 0.2f, 0.3f, 0.0f}}, {250.25, {1.0f, 0.5f, 0.25f, 0.75f}}});
        QString error;
        auto back = TransferFunction::fromJson(tf.toJson(), &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->kind(), QStringLiteral("tf1d"));
        QVERIFY(back->equals(tf));
        QCOMPARE(static_cast<TransferFunction1D&>(*back).table(), tf.table());
    }

    void jsonErrorsNameTheProblem() {
        QString error;
        QVERIFY(!TransferFunction::fromJson(QJsonObject{{"kind", "hologram"}}, &error));
        QVERIFY(error.contains(QStringLiteral("hologram")));
        QJsonObject bad = TransferFunction1D().toJson();
        bad["range"] = QJsonArray{5.0, 1.0};
        QVERIFY(!TransferFunction::fromJson(bad, &error));
        QVERIFY(error.contains(QStringLiteral("range")));
        bad = TransferFunction1D().toJson();
        bad["points"] = QJsonArray{QJsonArray{1.0, 2.0}};
        QVERIFY(!TransferFunction::fromJson(bad, &error));
        QVERIFY(error.contains(QStringLiteral("point 0")));
        bad = TransferFunction1D().toJson();
        bad["tableSize"] = 1 << 30;
        QVERIFY(!TransferFunction::fromJson(bad, &error));
    }

    void otherKindsCanRegister() {
        QVERIFY(TransferFunction::isKindRegistered(QStringLiteral("tf1d")));
        QVERIFY(!TransferFunction::isKindRegistered(QStringLiteral("test-map")));
    }
};

QTEST_GUILESS_MAIN(TestTransferFunction)
#include "test_transferfunction.moc"
