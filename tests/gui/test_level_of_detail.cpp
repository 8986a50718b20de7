// The interactive level of detail (issue 17): against a simulated renderer whose frame time is
// proportional to pixels x samples (the cost model, with a fixed overhead added), frames settle at
// the target rate whatever the full frame costs, reach full quality when it is cheap enough, never
// go below the floor, and do not swing on one slow frame.
#include "render/LevelOfDetail.h"

#include <QTest>

#include <cmath>

using tfd::gl::LevelOfDetail;

namespace {

// A frame's time at a reduction: `full` ms at full quality, plus `overhead` ms whatever the size.
double simulatedMs(const LevelOfDetail::Reduction& r, double full, double overhead = 2.0) {
    return overhead + full * double(r.resolutionScale) * double(r.resolutionScale) / double(r.stepFactor);
}

}  // namespace

class TestLevelOfDetail : public QObject {
    Q_OBJECT
private slots:
    void settlesAtTheTargetRate_data() {
        QTest::addColumn<double>("fullMs");
        QTest::newRow("slow (800 ms full frames)") << 800.0;
        QTest::newRow("medium (200 ms)") << 200.0;
        QTest::newRow("fast (60 ms)") << 60.0;
    }
    void settlesAtTheTargetRate() {
        QFETCH(double, fullMs);
        LevelOfDetail lod(50.0);
        double ms = 0;
        for (int i = 0; i < 20; ++i) {
            ms = simulatedMs(lod.reduction(), fullMs);
            lod.measured(ms);
        }
        // 20 frames per second within 10 %, the overhead included.
        QVERIFY2(std::abs(ms - 50.0) < 5.0, qPrintable(QStringLiteral("%1 ms after settling").arg(ms)));
        // The reduction is shared between pixels and samples.
        const auto r = lod.reduction();
        QVERIFY(r.resolutionScale < 1.f && r.stepFactor > 1.f);
        QVERIFY(std::abs(double(r.resolutionScale * r.resolutionScale) / double(r.stepFactor) - lod.quality()) < 1e-3);
    }

    void fullQualityWhenTheMachineAffordsIt() {
        LevelOfDetail lod(50.0);
        for (int i = 0; i < 20; ++i) lod.measured(simulatedMs(lod.reduction(), 20.0));
        QCOMPARE(lod.quality(), 1.0);
        QCOMPARE(lod.reduction().resolutionScale, 1.f);
        QCOMPARE(lod.reduction().stepFactor, 1.f);
    }

    void neverBelowTheFloorAndSmoothed() {
        LevelOfDetail lod(50.0);
        for (int i = 0; i < 40; ++i) lod.measured(simulatedMs(lod.reduction(), 1e6));  // hopeless
        QCOMPARE(lod.quality(), LevelOfDetail::kMinQuality);
        QVERIFY(lod.reduction().resolutionScale >= 0.25f);
        QVERIFY(lod.reduction().stepFactor <= 16.f);
        // Settled at 200 ms full frames, one 10x slower frame moves the quality by at most half (in the log).
        LevelOfDetail steady(50.0);
        for (int i = 0; i < 20; ++i) steady.measured(simulatedMs(steady.reduction(), 200.0));
        const double before = steady.quality();
        steady.measured(10 * simulatedMs(steady.reduction(), 200.0));
        QVERIFY(steady.quality() >= before / std::sqrt(10.0) - 1e-9);
        // Nonsense measurements change nothing.
        const double q = steady.quality();
        steady.measured(-1.0);
        steady.measured(std::nan(""));
        QCOMPARE(steady.quality(), q);
    }
};

QTEST_GUILESS_MAIN(TestLevelOfDetail)
#include "test_level_of_detail.moc"
