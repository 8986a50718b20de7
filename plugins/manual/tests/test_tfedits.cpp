// The manual editor's operations against hand-computed tables.
#include "TfEdits.h"

#include "Numeric.h"

#include <QTest>

#include <cmath>

using namespace tfd;
using namespace tfd::manual;
using tfd::test::near;

namespace {
TransferFunction1D flat(float alpha, Rgba colour = {0.2f, 0.4f, 0.6f, 0.f}) {
    TransferFunction1D tf({0.0, 100.0}, 100);  // bin i is centred on i + 0.5
    colour.a = alpha;
    tf.setPoints({{0.0, colour}, {100.0, colour}});
    return tf;
}
}  // namespace

class TestTfEdits : public QObject {
    Q_OBJECT
private slots:
    void drawOpacitySetsTheSweptBins() {
        const auto tf = manual::drawOpacity(flat(0.1f), 10.0, 0.0f, 30.0, 1.0f);
        const auto& t = tf.table();
        QVERIFY(near(t[5].a, 0.1f));          // before the stroke: untouched
        QVERIFY(near(t[10].a, 0.5f / 20.f));  // centre 10.5 is 0.5/20 of the way
        QVERIFY(near(t[20].a, 10.5f / 20.f));
        QVERIFY(near(t[29].a, 19.5f / 20.f));
        QVERIFY(near(t[31].a, 0.1f));  // after: untouched
        QCOMPARE(t[20].r, 0.2f);       // colour untouched
        // A stroke drawn backwards is the same stroke.
        QCOMPARE(manual::drawOpacity(flat(0.1f), 30.0, 1.0f, 10.0, 0.0f).table(), t);
        // A click (zero-length stroke) sets the bin under the cursor.
        QVERIFY(near(manual::drawOpacity(flat(0.1f), 42.2, 0.7f, 42.2, 0.7f).table()[42].a, 0.7f));
    }

    void paintIntervalFadesFromTheCentre() {
        const Rgba red{1, 0, 0, 1};
        const auto tf = manual::paintInterval(flat(0.3f), 20.0, 40.0, red);
        const auto& t = tf.table();
        // Centre 30: bins 29 (29.5) and 30 (30.5) are 0.05 from full weight.
        QVERIFY(near(t[29].r, 0.2f + 0.8f * 0.95f));
        QVERIFY(near(t[29].g, 0.4f * 0.05f));
        // Bin 24 (24.5): weight 1 - 5.5/10 = 0.45.
        QVERIFY(near(t[24].r, 0.2f + 0.8f * 0.45f));
        QVERIFY(near(t[24].b, 0.6f + (0.f - 0.6f) * 0.45f));
        QCOMPARE(t[15], flat(0.3f).table()[15]);  // outside: untouched
        QVERIFY(near(t[29].a, 0.3f));             // opacity untouched
    }

    void scaleAndRaiseOpacity() {
        const auto scaled = manual::scaleOpacity(flat(0.4f), 50.0, 60.0, 2.0f).table();
        QVERIFY(near(scaled[55].a, 0.8f));
        QVERIFY(near(scaled[45].a, 0.4f));
        QVERIFY(near(manual::scaleOpacity(flat(0.8f), 0, 100, 3.0f).table()[50].a, 1.0f));  // clamped
        const auto raised = manual::raiseOpacityAt(flat(0.f), 70.5, 0.4f, 3).table();
        QVERIFY(near(raised[70].a, 0.4f));
        QVERIFY(near(raised[72].a, 0.4f * 0.5f));
        QVERIFY(near(raised[74].a, 0.f));
        QVERIFY(raised[69].a < raised[70].a);
    }

    void shapesAreControlPoints() {
        const auto base = flat(0.1f);
        const auto tri = manual::insertShape(base, manual::Shape::Triangle, 20, 60, 0.9f);
        QVERIFY(near(tri.evaluate(40).a, 0.9f));
        QVERIFY(near(tri.evaluate(30).a, 0.5f));  // halfway up from 0.1
        QVERIFY(near(tri.evaluate(10).a, 0.1f));
        QVERIFY(near(tri.evaluate(80).a, 0.1f));
        QVERIFY(tri.points().size() <= 8);  // stays editable
        const auto trap = manual::insertShape(base, manual::Shape::Trapezoid, 20, 60, 0.9f);
        QVERIFY(near(trap.evaluate(35).a, 0.9f) && near(trap.evaluate(45).a, 0.9f));
        QVERIFY(near(trap.evaluate(25).a, 0.5f));
        const auto ramp = manual::insertShape(base, manual::Shape::Ramp, 20, 60, 0.8f);
        QVERIFY(near(ramp.evaluate(40).a, 0.45f));  // from 0.1 at 20 up to 0.8 at 60
        QVERIFY(near(ramp.evaluate(90).a, 0.8f));
        QVERIFY(near(ramp.evaluate(10).a, 0.1f));
        const auto gauss = manual::insertShape(base, manual::Shape::Gaussian, 20, 80, 1.0f);
        QVERIFY(near(gauss.evaluate(50).a, 1.0f));
        const float expected = float(std::exp(-0.5 * 1.0));  // 10 away = one sigma (w / 6)
        QVERIFY(std::abs(gauss.evaluate(40).a - expected) < 0.03f);
        QVERIFY(near(gauss.evaluate(90).a, 0.1f));
        // Colours are kept from the TF as it was.
        QVERIFY(near(tri.evaluate(40).g, 0.4f));
    }
};

QTEST_GUILESS_MAIN(TestTfEdits)
#include "test_tfedits.moc"
