// Volume storage: types, value ranges (NaN ignored), histograms, the normalised form the renderers
// sample, and refusal of impossible geometry.
#include "tfd/SamplePhantom.h"
#include "tfd/Volume.h"
#include "tfd/VolumeIO.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace tfd;

class TestVolume : public QObject {
    Q_OBJECT
private slots:
    void scalarTypesRoundTripNames() {
        for (ScalarType t : {ScalarType::UInt8, ScalarType::Int8, ScalarType::UInt16, ScalarType::Int16, ScalarType::UInt32, ScalarType::Int32,
                             ScalarType::Float32}) {
            QCOMPARE(scalarTypeFromName(scalarTypeName(t)), std::optional<ScalarType>(t));
        }
        QCOMPARE(scalarSize(ScalarType::Int16), std::size_t(2));
        QCOMPARE(scalarSize(ScalarType::Float32), std::size_t(4));
        QVERIFY(!scalarTypeFromName(QStringLiteral("complex128")));
    }

    void rangeOfUnsigned8() {
        Volume v({4, 2, 1});
        auto& f = v.addField(QStringLiteral("a"), ScalarType::UInt8);
        const std::uint8_t values[] = {7, 0, 255, 3, 9, 9, 9, 9};
        std::copy(std::begin(values), std::end(values), f.as<std::uint8_t>());
        QCOMPARE(f.range(), (ValueRange{0.0, 255.0}));
        QCOMPARE(f.value(2), 255.0);
        const auto& n = f.normalised16();
        QCOMPARE(n[1], std::uint16_t(0));
        QCOMPARE(n[2], std::uint16_t(65535));
        QCOMPARE(n[0], std::uint16_t(std::lround(7.0 / 255.0 * 65535.0)));
    }

    void rangeOfSigned16InHounsfield() {
        Volume v({3, 1, 1});
        auto& f = v.addField(QStringLiteral("ct"), ScalarType::Int16);
        f.as<std::int16_t>()[0] = -1024;
        f.as<std::int16_t>()[1] = 40;
        f.as<std::int16_t>()[2] = 3071;
        QCOMPARE(f.range(), (ValueRange{-1024.0, 3071.0}));
        QCOMPARE(f.normalised16()[0], std::uint16_t(0));
        QCOMPARE(f.normalised16()[2], std::uint16_t(65535));
        QCOMPARE(f.normalised16()[1], std::uint16_t(std::lround((40.0 + 1024.0) / 4095.0 * 65535.0)));
    }

    void floatRangeIgnoresNaNAndInfinity() {
        Volume v({5, 1, 1});
        auto& f = v.addField(QStringLiteral("t"), ScalarType::Float32);
        float* p = f.as<float>();
        p[0] = -2.5f;
        p[1] = std::numeric_limits<float>::quiet_NaN();
        p[2] = 0.5f;
        p[3] = std::numeric_limits<float>::infinity();
        p[4] = 1.5f;
        QCOMPARE(f.range(), (ValueRange{-2.5, 1.5}));
        QVERIFY(f.hasNonFiniteValues());
        QCOMPARE(f.normalised16()[1], std::uint16_t(0));  // NaN maps to the bottom, never to garbage
        const auto h = f.histogram(4, f.range());
        QCOMPARE(h[0] + h[1] + h[2] + h[3], std::uint64_t(3));
    }

    void statisticsFollowWrites() {
        Volume v({2, 1, 1});
        auto& f = v.addField(QStringLiteral("a"), ScalarType::UInt16);
        f.as<std::uint16_t>()[1] = 10;
        QCOMPARE(f.range().max, 10.0);
        f.as<std::uint16_t>()[1] = 20;  // writing through as<>() invalidates the cache
        QCOMPARE(f.range().max, 20.0);
    }

    void histogramBinsAndEdges() {
        Volume v({4, 1, 1});
        auto& f = v.addField(QStringLiteral("a"), ScalarType::Int32);
        const int values[] = {0, 1, 2, 3};
        std::copy(std::begin(values), std::end(values), f.as<std::int32_t>());
        const auto h = f.histogram(2, {0.0, 3.0});
        QCOMPARE(h[0], std::uint64_t(2));  // 0, 1
        QCOMPARE(h[1], std::uint64_t(2));  // 2, 3 (the top edge belongs to the last bin)
    }

    void refusesImpossibleGeometry() {
        QVERIFY_THROWS_EXCEPTION(VolumeError, Volume({0, 10, 10}));
        QVERIFY_THROWS_EXCEPTION(VolumeError, Volume({-4, 10, 10}));
        QVERIFY_THROWS_EXCEPTION(VolumeError, Volume({1 << 20, 1 << 20, 1 << 20}));
        Volume v({2, 2, 2});
        QVERIFY_THROWS_EXCEPTION(VolumeError, v.setSpacing({1.0, 0.0, 1.0}));
        QVERIFY_THROWS_EXCEPTION(VolumeError, v.setSpacing({1.0, std::nan(""), 1.0}));
        try {
            Volume({1 << 20, 1 << 20, 1 << 20});
        } catch (const VolumeError& e) {
            QVERIFY(QString::fromUtf8(e.what()).contains(QStringLiteral("1048576 x 1048576 x 1048576")));
        }
    }

    void samplePhantomHasItsMaterials() {
        auto v = SamplePhantom::create(64);
        QCOMPARE(v->dimensions(), (Volume::Dimensions{64, 64, 64}));
        QCOMPARE(v->primary().type(), ScalarType::Int16);
        QCOMPARE(v->modality, QStringLiteral("CT"));
        const auto r = v->primary().range();
        QVERIFY(r.min <= SamplePhantom::kAir + 10);
        QVERIFY(r.max >= SamplePhantom::kSpine - 20);
        // Corners are air, the centre is soft tissue, the spine column is bone.
        QVERIFY(std::abs(v->primary().value(v->index(0, 0, 0)) - SamplePhantom::kAir) <= 5);
        QVERIFY(std::abs(SamplePhantom::valueAt(0.0, 0.0, 0.0) - SamplePhantom::kSoftTissue) < 1.0);
        QVERIFY(std::abs(SamplePhantom::valueAt(0.0, 0.46, 0.0) - SamplePhantom::kSpine) < 1.0);
        QVERIFY(std::abs(SamplePhantom::valueAt(-0.36, -0.02, 0.18) - SamplePhantom::kLung) < 1.0);
        // Deterministic: the same sample every time.
        auto again = SamplePhantom::create(64);
        QVERIFY(std::memcmp(v->primary().data(), again->primary().data(), v->primary().byteSize()) == 0);
    }

    void volumeIOOpensTheSampleAndExplainsFailures() {
        NullJobControl control;
        QString error;
        auto v = VolumeIO::open(VolumeIO::sampleSource(32), control, &error);
        QVERIFY2(v, qPrintable(error));
        QCOMPARE(v->dimensions()[0], 32);
        QVERIFY(!VolumeIO::open(QStringLiteral("sample:huge"), control, &error));
        QVERIFY(error.contains(QStringLiteral("huge")));
        QVERIFY(!VolumeIO::open(QStringLiteral("/nonexistent/scan.nrrd"), control, &error));
        QVERIFY(error.contains(QStringLiteral("/nonexistent/scan.nrrd")));
    }
};

QTEST_GUILESS_MAIN(TestVolume)
#include "test_volume.moc"
