// The manual editor's operations against hand-computed tables, the presets, the history tree's
// layout (200 nodes, no overlaps) and the clipping-plane probe on the sample phantom.
#include "tfd/HistoryLayout.h"
#include "tfd/Presets.h"
#include "tfd/Probe.h"
#include "tfd/SamplePhantom.h"
#include "tfd/TfEdits.h"

#include <QRandomGenerator>
#include <QTest>

#include <cmath>
#include <set>

using namespace tfd;

namespace {
bool near(float a, float b, float eps = 1e-5f) { return std::abs(a - b) <= eps; }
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
        const auto tf = edits::drawOpacity(flat(0.1f), 10.0, 0.0f, 30.0, 1.0f);
        const auto& t = tf.table();
        QVERIFY(near(t[5].a, 0.1f));    // before the stroke: untouched
        QVERIFY(near(t[10].a, 0.5f / 20.f));  // centre 10.5 is 0.5/20 of the way
        QVERIFY(near(t[20].a, 10.5f / 20.f));
        QVERIFY(near(t[29].a, 19.5f / 20.f));
        QVERIFY(near(t[31].a, 0.1f));   // after: untouched
        QCOMPARE(t[20].r, 0.2f);        // colour untouched
        // A stroke drawn backwards is the same stroke.
        QCOMPARE(edits::drawOpacity(flat(0.1f), 30.0, 1.0f, 10.0, 0.0f).table(), t);
        // A click (zero-length stroke) sets the bin under the cursor.
        QVERIFY(near(edits::drawOpacity(flat(0.1f), 42.2, 0.7f, 42.2, 0.7f).table()[42].a, 0.7f));
    }

    void paintIntervalFadesFromTheCentre() {
        const Rgba red{1, 0, 0, 1};
        const auto tf = edits::paintInterval(flat(0.3f), 20.0, 40.0, red);
        const auto& t = tf.table();
        // Centre 30: bins 29 (29.5) and 30 (30.5) are 0.05 from full weight.
        QVERIFY(near(t[29].r, 0.2f + 0.8f * 0.95f));
        QVERIFY(near(t[29].g, 0.4f * 0.05f));
        // Bin 24 (24.5): weight 1 - 5.5/10 = 0.45.
        QVERIFY(near(t[24].r, 0.2f + 0.8f * 0.45f));
        QVERIFY(near(t[24].b, 0.6f + (0.f - 0.6f) * 0.45f));
        QCOMPARE(t[15], flat(0.3f).table()[15]);  // outside: untouched
        QVERIFY(near(t[29].a, 0.3f));              // opacity untouched
    }

    void scaleAndRaiseOpacity() {
        const auto scaled = edits::scaleOpacity(flat(0.4f), 50.0, 60.0, 2.0f).table();
        QVERIFY(near(scaled[55].a, 0.8f));
        QVERIFY(near(scaled[45].a, 0.4f));
        QVERIFY(near(edits::scaleOpacity(flat(0.8f), 0, 100, 3.0f).table()[50].a, 1.0f));  // clamped
        const auto raised = edits::raiseOpacityAt(flat(0.f), 70.5, 0.4f, 3).table();
        QVERIFY(near(raised[70].a, 0.4f));
        QVERIFY(near(raised[72].a, 0.4f * 0.5f));
        QVERIFY(near(raised[74].a, 0.f));
        QVERIFY(raised[69].a < raised[70].a);
    }

    void shapesAreControlPoints() {
        const auto base = flat(0.1f);
        const auto tri = edits::insertShape(base, edits::Shape::Triangle, 20, 60, 0.9f);
        QVERIFY(near(tri.evaluate(40).a, 0.9f));
        QVERIFY(near(tri.evaluate(30).a, 0.5f));  // halfway up from 0.1
        QVERIFY(near(tri.evaluate(10).a, 0.1f));
        QVERIFY(near(tri.evaluate(80).a, 0.1f));
        QVERIFY(tri.points().size() <= 8);        // stays editable
        const auto trap = edits::insertShape(base, edits::Shape::Trapezoid, 20, 60, 0.9f);
        QVERIFY(near(trap.evaluate(35).a, 0.9f) && near(trap.evaluate(45).a, 0.9f));
        QVERIFY(near(trap.evaluate(25).a, 0.5f));
        const auto ramp = edits::insertShape(base, edits::Shape::Ramp, 20, 60, 0.8f);
        QVERIFY(near(ramp.evaluate(40).a, 0.45f));  // from 0.1 at 20 up to 0.8 at 60
        QVERIFY(near(ramp.evaluate(90).a, 0.8f));
        QVERIFY(near(ramp.evaluate(10).a, 0.1f));
        const auto gauss = edits::insertShape(base, edits::Shape::Gaussian, 20, 80, 1.0f);
        QVERIFY(near(gauss.evaluate(50).a, 1.0f));
        const float expected = float(std::exp(-0.5 * 1.0));  // 10 away = one sigma (w / 6)
        QVERIFY(std::abs(gauss.evaluate(40).a - expected) < 0.03f);
        QVERIFY(near(gauss.evaluate(90).a, 0.1f));
        // Colours are kept from the TF as it was.
        QVERIFY(near(tri.evaluate(40).g, 0.4f));
    }

    void ctPresetsAreInHounsfieldUnits() {
        auto v = SamplePhantom::create(32);
        const TfPreset* bone = TfPreset::byId(QStringLiteral("ct-bone"));
        QVERIFY(bone);
        const auto tf = bone->apply(v->primary());
        QCOMPARE(tf.range(), v->primary().range());
        QVERIFY(tf.evaluate(SamplePhantom::kSpine).a > 0.6f);
        QVERIFY(near(tf.evaluate(SamplePhantom::kSoftTissue).a, 0.f));
        QCOMPARE(TfPreset::defaultFor(v->primary(), QStringLiteral("CT")).id, QStringLiteral("ct-overview"));
        // MR presets follow the range, whatever it is.
        Volume mr({2, 1, 1});
        auto& f = mr.addField(QStringLiteral("t1"), ScalarType::UInt16);
        f.as<std::uint16_t>()[1] = 4000;
        QCOMPARE(TfPreset::defaultFor(f, QStringLiteral("MR")).id, QStringLiteral("mr-default"));
        const auto mrTf = TfPreset::defaultFor(f, QStringLiteral("MR")).apply(f);
        QVERIFY(near(mrTf.evaluate(4000).a, 0.6f));
        QVERIFY(near(mrTf.evaluate(2000).a, 0.08f));
        // CT-like modality without HU values falls back to the generic ramp.
        QCOMPARE(TfPreset::defaultFor(f, QStringLiteral("CT")).id, QStringLiteral("generic-ramp"));
        for (const auto& p : TfPreset::all()) QVERIFY(!p.name.isEmpty() && !p.points.empty());
    }

    void historyLayoutHas200NodesWithoutOverlap() {
        HistoryTree tree;
        QRandomGenerator rng(7);
        std::vector<int> ids{tree.addNode(-1, std::make_shared<TransferFunction1D>(), {}, {})};
        while (tree.size() < 200) ids.push_back(tree.addNode(ids[rng.bounded(int(ids.size()))], std::make_shared<TransferFunction1D>(), {}, {}));
        const auto pos = layoutHistoryTree(tree);
        QCOMPARE(int(pos.size()), 200);
        std::set<std::pair<double, double>> seen;
        for (const auto& [id, p] : pos) {
            QVERIFY2(seen.insert({p.x(), p.y()}).second, "two nodes share a place");
            QCOMPARE(p.y(), double(tree.depth(id)));
            const HistoryNode* n = tree.node(id);
            if (!n->children.empty()) {
                // Centred over its children, which lie in order, one row down.
                const double first = pos.at(n->children.front()).x(), last = pos.at(n->children.back()).x();
                QCOMPARE(p.x(), 0.5 * (first + last));
            }
        }
        // On each row, cells are at least one column apart.
        std::map<double, std::vector<double>> rows;
        for (const auto& [id, p] : pos) rows[p.y()].push_back(p.x());
        for (auto& [y, xs] : rows) {
            std::sort(xs.begin(), xs.end());
            for (std::size_t i = 1; i < xs.size(); ++i) QVERIFY(xs[i] - xs[i - 1] >= 1.0 - 1e-9);
        }
    }

    void probeFindsTheVoxelOnThePlane() {
        auto v = SamplePhantom::create(64);
        ViewState view;
        view.camera.azimuth = 0;
        view.camera.elevation = 0;
        view.camera.perspective = false;
        view.clip.enabled = true;
        view.clip.normal = QVector3D(0, -1, 0);  // removes the anterior half; the plane is y = 0
        view.clip.offset = 0;
        QVERIFY(!probeClippingPlane(*v, ViewState{}, QPointF(50, 50), QSize(100, 100)));  // plane off
        const auto centre = probeClippingPlane(*v, view, QPointF(50, 50), QSize(100, 100));
        QVERIFY(centre);
        QCOMPARE(int(centre->voxel.y()), 32);  // on the plane y = 0 (voxel 31.5 rounds to 32)
        QCOMPARE(centre->value, v->primary().value(v->index(int(centre->voxel.x()), 32, int(centre->voxel.z()))));
        QVERIFY(std::abs(centre->value - SamplePhantom::kSoftTissue) < 20);  // the centre is soft tissue
        // Far outside the box: nothing.
        QVERIFY(!probeClippingPlane(*v, view, QPointF(1, 1), QSize(100, 100)));

        // The plane's slice as an image: its centre is the voxel at the plane's centre, grey
        // levels follow the data range, and pixels and voxels map both ways.
        const PlaneSlice slice = PlaneSlice::compute(*v, view.clip, 128);
        QCOMPARE(slice.image.size(), QSize(128, 128));
        const auto mid = slice.probe(*v, QPointF(64, 64));
        QVERIFY(mid);
        QCOMPARE(int(mid->voxel.y()), 32);
        const ValueRange r = v->primary().range();
        QVERIFY(std::abs(qGray(slice.image.pixel(64, 64)) - (mid->value - r.min) / r.span() * 255.0) <= 1.5);
        QVERIFY((slice.pixelOf(*v, mid->voxel) - QPointF(64, 64)).manhattanLength() < 3.0);
        QCOMPARE(slice.image.pixel(0, 0), qRgb(0, 0, 0));  // the corner of the square lies outside the volume
        QVERIFY(!slice.probe(*v, QPointF(0.5, 0.5)));
    }
};

QTEST_GUILESS_MAIN(TestTfEdits)
#include "test_tfedits.moc"
