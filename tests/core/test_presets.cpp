// The built-in presets in data units, and the clipping-plane probe and slice on the sample phantom.
#include "tfd/Presets.h"
#include "tfd/Probe.h"
#include "tfd/SamplePhantom.h"

#include "Numeric.h"

#include <QTest>

#include <cmath>

using namespace tfd;
using tfd::test::near;

class TestPresets : public QObject {
    Q_OBJECT
private slots:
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

    void probeFindsTheVoxelOnThePlane() {
        auto v = SamplePhantom::create(64);
        ViewState view;
        view.camera.azimuth = 0;
        view.camera.elevation = 0;
        view.camera.perspective = false;
        view.clip().enabled = true;
        view.clip().normal = QVector3D(0, -1, 0);  // removes the anterior half; the plane is y = 0
        view.clip().offset = 0;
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
        const PlaneSlice slice = PlaneSlice::compute(*v, view.clip(), 128);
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

QTEST_GUILESS_MAIN(TestPresets)
#include "test_presets.moc"
