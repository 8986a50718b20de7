// The CPU reference renderer against closed-form answers: a transparent TF shows the
// background, a constant TF over a slab gives 1 - (1 - a)^L, the clipping plane removes what it
// should, and the camera frames the volume.
#include "tfd/CpuRenderer.h"
#include "tfd/TransferFunction1D.h"

#include <QTest>

#include <atomic>

#include <cmath>

using namespace tfd;

namespace {

std::shared_ptr<Volume> constantVolume(int n, std::uint8_t value) {
    auto v = std::make_shared<Volume>(Volume::Dimensions{n, n, n});
    auto& f = v->addField(QStringLiteral("c"), ScalarType::UInt8);
    std::fill_n(f.as<std::uint8_t>(), v->voxelCount(), value);
    f.as<std::uint8_t>()[0] = 0;  // a non-empty range
    return v;
}

TransferFunction1D constantTf(float alpha, Rgba colour = {1, 1, 1, 0}) {
    TransferFunction1D tf({0, 255}, 256);
    colour.a = alpha;
    tf.setPoints({{0.0, colour}, {255.0, colour}});
    return tf;
}

ViewState frontOrtho() {
    ViewState view;
    view.camera.azimuth = 0;
    view.camera.elevation = 0;
    view.camera.perspective = false;
    return view;
}

}  // namespace

class TestCpuRenderer : public QObject {
    Q_OBJECT
private slots:
    void transparentTfShowsBackground() {
        auto v = constantVolume(16, 200);
        RenderOptions o;
        o.size = {32, 32};
        const QImage img = renderVolume(*v, constantTf(0.f), frontOrtho(), o);
        QCOMPARE(img.pixelColor(16, 16), o.background);
    }

    void constantSlabFollowsBeerLambert() {
        // A cube of side 16 voxels viewed straight on: the ray crosses 16 voxel lengths.
        auto v = constantVolume(16, 200);
        RenderOptions o;
        o.size = {33, 33};
        o.background = Qt::black;
        o.stepVoxels = 0.25f;
        const float a = 0.1f;
        const QImage img = renderVolume(*v, constantTf(a), frontOrtho(), o);
        const double expected = 1.0 - std::pow(1.0 - a, 16.0);
        QVERIFY2(std::abs(img.pixelColor(16, 16).redF() - expected) < 2.5 / 255.0,
                 qPrintable(QStringLiteral("got %1, expected %2").arg(img.pixelColor(16, 16).redF()).arg(expected)));
    }

    void clippingRemovesTheRemovedSide() {
        auto v = constantVolume(16, 200);
        RenderOptions o;
        o.size = {32, 32};
        ViewState view = frontOrtho();
        view.clip().enabled = true;
        view.clip().normal = QVector3D(0, -1, 0);  // everything facing the camera (anterior, -y) ...
        view.clip().offset = -100.f;               // ... is beyond the plane: all removed
        const QImage img = renderVolume(*v, constantTf(1.f), view, o);
        QCOMPARE(img.pixelColor(16, 16), o.background);
        view.clip().offset = 0.f;  // half removed: the back half still renders
        const QImage half = renderVolume(*v, constantTf(1.f, {1, 0, 0, 0}), view, o);
        QCOMPARE(half.pixelColor(16, 16).red(), 255);
    }

    // Two planes, seen from the front: removing what either removes leaves a quadrant; removing
    // only what both remove cuts that quadrant out (a wedge) and leaves the rest.
    void twoPlanesKeepAQuadrantOrCutOneOut() {
        auto v = constantVolume(16, 200);
        RenderOptions o;
        o.size = {32, 32};
        o.background = Qt::black;
        ViewState view = frontOrtho();
        ClippingPlane right, up;
        right.enabled = up.enabled = true;
        right.normal = QVector3D(1, 0, 0);  // removes x > 0
        up.normal = QVector3D(0, 0, 1);     // removes z > 0 (up on the screen)
        view.clipping.planes = {right, up};
        const TransferFunction1D tf = constantTf(1.f);
        const QImage any = renderVolume(*v, tf, view, o);
        view.clipping.combination = ClippingPlanes::Combination::AllRemove;
        const QImage all = renderVolume(*v, tf, view, o);
        // From the front (anterior, -y), +x (the patient's left) is on the viewer's right.
        const QPoint upperRight(24, 8), upperLeft(8, 8), lowerLeft(8, 24), lowerRight(24, 24);
        QCOMPARE(any.pixelColor(upperRight), QColor(Qt::black));
        QCOMPARE(any.pixelColor(upperLeft), QColor(Qt::black));
        QCOMPARE(any.pixelColor(lowerRight), QColor(Qt::black));
        QVERIFY(any.pixelColor(lowerLeft) != QColor(Qt::black));
        QCOMPARE(all.pixelColor(upperRight), QColor(Qt::black));
        for (QPoint kept : {upperLeft, lowerLeft, lowerRight}) QVERIFY(all.pixelColor(kept) != QColor(Qt::black));
    }

    // The cropping box: keeping its inside leaves the rays outside its projection empty and those
    // through it as without the box when the box holds what they meet; scooping it out removes
    // exactly that; the whole-volume box changes nothing.
    void croppingKeepsOrScoopsTheBox() {
        auto v = constantVolume(16, 200);
        RenderOptions o;
        o.size = {32, 32};
        o.background = Qt::black;
        o.stepVoxels = 0.25f;
        const TransferFunction1D tf = constantTf(0.1f);
        const QImage plain = renderVolume(*v, tf, frontOrtho(), o);
        ViewState view = frontOrtho();
        view.crop.enabled = true;
        QCOMPARE(renderVolume(*v, tf, view, o), plain);  // the whole volume: nothing changes
        // x 4..11 (of 16) and the front half in depth (y, towards the camera: anterior is -y).
        view.crop = CropBox::fromVoxelRange({4, 11, 0, 7, 0, 15}, v->dimensions());
        const QImage kept = renderVolume(*v, tf, view, o);
        QCOMPARE(kept.pixelColor(2, 16), QColor(Qt::black));  // outside the box's x range
        const double halfDepth = 1.0 - std::pow(1.0 - 0.1, 8.0);
        QVERIFY2(std::abs(kept.pixelColor(16, 16).redF() - halfDepth) < 2.5 / 255.0, qPrintable(QString::number(kept.pixelColor(16, 16).redF())));
        view.crop.keepInside = false;
        const QImage scooped = renderVolume(*v, tf, view, o);
        QCOMPARE(scooped.pixelColor(2, 16), plain.pixelColor(2, 16));  // not behind the box
        QVERIFY2(std::abs(scooped.pixelColor(16, 16).redF() - halfDepth) < 2.5 / 255.0,
                 qPrintable(QString::number(scooped.pixelColor(16, 16).redF())));  // the back half is left
        // Projections honour it too: a MIP of the scooped ramp's box.
        o.blend = BlendMode::Maximum;
        view.crop = CropBox::fromVoxelRange({0, 15, 0, 15, 0, 15}, v->dimensions());
        view.crop.keepInside = false;
        QCOMPARE(renderVolume(*v, constantTf(1.f), view, o).pixelColor(16, 16), QColor(Qt::black));
    }

    // MIP, MinIP and average of a ramp along the view axis (values 10 j in slice j = 0..15), with
    // an opaque grey TF (the pixel is the value): the highest value 150, the lowest 0, and the
    // mean of the ray's samples, 75.
    void projectionsFindTheHighestLowestAndMeanValue() {
        const int n = 16;
        auto v = std::make_shared<Volume>(Volume::Dimensions{n, n, n});
        auto& f = v->addField(QStringLiteral("ramp"), ScalarType::UInt8);
        for (int z = 0; z < n; ++z)
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) f.as<std::uint8_t>()[v->index(x, y, z)] = std::uint8_t(10 * y);
        TransferFunction1D grey({0, 255}, 256);
        grey.setPoints({{0.0, {0, 0, 0, 1}}, {255.0, {1, 1, 1, 1}}});
        RenderOptions o;
        o.size = {33, 33};
        o.stepVoxels = 0.25f;
        for (auto [mode, expected] : {std::pair{BlendMode::Maximum, 150}, {BlendMode::Minimum, 0}, {BlendMode::Average, 75}}) {
            o.blend = mode;
            const QImage img = renderVolume(*v, grey, frontOrtho(), o);
            const int got = img.pixelColor(16, 16).red();
            QVERIFY2(std::abs(got - expected) <= 2,
                     qPrintable(QStringLiteral("%1: got %2, expected %3").arg(blendModeName(mode)).arg(got).arg(expected)));
        }
        QCOMPARE(blendModeFromName(QStringLiteral("minip")), std::optional<BlendMode>(BlendMode::Minimum));
        QVERIFY(!blendModeFromName(QStringLiteral("sum")));
    }

    void cameraFramesTheVolume() {
        auto v = constantVolume(16, 200);
        RenderOptions o;
        o.size = {64, 64};
        o.background = Qt::black;
        ViewState view = frontOrtho();
        const QImage img = renderVolume(*v, constantTf(1.f), view, o);
        // The bounding sphere fits the view, so the cube's face is inside and corners are empty.
        QCOMPARE(img.pixelColor(32, 32), QColor(Qt::white));
        QCOMPARE(img.pixelColor(1, 1), QColor(Qt::black));
    }

    void preIntegrationCatchesThinFeaturesBetweenSamples() {
        // Values rise along the viewing direction (the volume's y axis), through a TF spike.
        const int n = 64;
        auto v = std::make_shared<Volume>(Volume::Dimensions{n, n, n});
        auto& f = v->addField(QStringLiteral("ramp"), ScalarType::UInt8);
        for (int z = 0; z < n; ++z)
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) f.as<std::uint8_t>()[v->index(x, y, z)] = std::uint8_t(std::lround(y * 255.0 / (n - 1)));
        f.invalidateStatistics();
        TransferFunction1D tf({0, 255}, 256);
        tf.setPoints({{0, {1, 1, 1, 0}}, {126, {1, 1, 1, 0}}, {128, {1, 1, 1, 0.6f}}, {130, {1, 1, 1, 0}}, {255, {1, 1, 1, 0}}});
        RenderOptions o;
        o.size = {9, 9};
        o.background = Qt::black;
        auto centre = [&](float step, bool pre) {
            o.stepVoxels = step;
            o.preIntegrated = pre;
            ViewState view = frontOrtho();
            view.camera.zoom = 4.f;
            view.camera.pan = QVector2D(0.f, 0.f);
            return renderVolume(*v, tf, view, o).pixelColor(4, 4).redF();
        };
        const double reference = centre(0.05f, false);
        QVERIFY(reference > 0.2);
        const double post = centre(5.0f, false), pre = centre(5.0f, true);
        // At 5 voxels a step, post-classification samples past the spike; pre-integration does not.
        QVERIFY2(std::abs(pre - reference) < std::abs(post - reference),
                 qPrintable(QStringLiteral("reference %1, pre-integrated %2, post-classified %3").arg(reference).arg(pre).arg(post)));
        QVERIFY(std::abs(pre - reference) < 0.1);
        qInfo("reference %.3f, pre-integrated %.3f, post-classified %.3f", reference, pre, post);
    }

    void cancelStopsRendering() {
        // Cancelled after its first few checks (each row asks once): the render stops there, so
        // most rows are never drawn and keep the background; uncancelled, every row shows the
        // opaque volume.
        struct CancelAfter : JobControl {
            mutable std::atomic<int> checks{0};
            int allowed;
            explicit CancelAfter(int n) : allowed(n) {}
            void setProgress(double) override {}
            bool isCancelled() const override { return checks.fetch_add(1) >= allowed; }
        };
        auto v = constantVolume(8, 100);
        RenderOptions o;
        o.size = {64, 64};
        o.background = Qt::black;
        auto drawnRows = [](const QImage& img) {
            int rows = 0;
            for (int y = 0; y < img.height(); ++y) rows += img.pixel(img.width() / 2, y) != qRgb(0, 0, 0);
            return rows;
        };
        CancelAfter never(1 << 30);
        const QImage full = renderVolume(*v, constantTf(1.f, {1, 1, 1, 0}), frontOrtho(), o, &never);
        QVERIFY2(drawnRows(full) > 24, qPrintable(QString::number(drawnRows(full))));
        CancelAfter early(4);
        const QImage cut = renderVolume(*v, constantTf(1.f, {1, 1, 1, 0}), frontOrtho(), o, &early);
        QCOMPARE(cut.size(), QSize(64, 64));
        QVERIFY2(drawnRows(cut) <= 4 + 8, qPrintable(QString::number(drawnRows(cut))));  // a few rows per thread at most
        CancelAfter atOnce(0);
        QCOMPARE(drawnRows(renderVolume(*v, constantTf(1.f, {1, 1, 1, 0}), frontOrtho(), o, &atOnce)), 0);
    }
};

QTEST_GUILESS_MAIN(TestCpuRenderer)
#include "test_cpurenderer.moc"
