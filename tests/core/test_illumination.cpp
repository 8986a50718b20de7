// Ambient occlusion and shadows (issue 25 item 5) on the CPU: the grid against analytic
// transmittance and occlusion, the cut taking tissue out of both, and the pixel tests the issue
// asks for on the phantoms of IlluminationScenes.h: a ball's shadow on a slab darker than the
// slab's lit pixels by at least the strength's fraction (equal with shadows off), and occlusion
// darkening a pit against the flat face around it. The GL back-ends are held to these images in
// tests/gui/test_renderer_view.

#include "IlluminationScenes.h"
#include "TestData.h"

#include "tfd/CpuRenderer.h"
#include "tfd/Illumination.h"
#include "tfd/TransferFunction1D.h"

#include <QTest>
#include <QtMath>

#include <cmath>

using namespace tfd;
using namespace tfd::test;

namespace {

// A cube of n^3 1 mm voxels, tissue where `inside(x, y, z)`.
std::shared_ptr<Volume> cube(int n, const std::function<bool(int, int, int)>& inside) {
    auto v = std::make_shared<Volume>(Volume::Dimensions{n, n, n});
    auto* data = v->addField(QStringLiteral("density"), ScalarType::Int16).as<std::int16_t>();
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) data[v->index(x, y, z)] = inside(x, y, z) ? 1000 : 0;
    return v;
}

Classification classify(const Volume& v, const TransferFunction& tf) { return tf.classification({v, nullptr}); }

// A TF of constant opacity `alpha` (per voxel) over tissue, nothing over air.
TransferFunction1D constantTissue(float alpha) {
    TransferFunction1D tf(ValueRange{0, 1000});
    tf.setPoints({{0, {1, 1, 1, 0}}, {480, {1, 1, 1, 0}}, {520, {1, 1, 1, alpha}}, {1000, {1, 1, 1, alpha}}});
    return tf;
}

}  // namespace

class TestIllumination : public QObject {
    Q_OBJECT
private slots:
    void gridKeepsToItsBudget() {
        auto v = std::make_shared<Volume>(Volume::Dimensions{512, 512, 140});
        v->setSpacing({0.49, 0.49, 1.0});
        const auto dims = IlluminationGrid::shapeFor(*v, IlluminationGrid::kFullCells);
        const double cells = double(dims[0]) * dims[1] * dims[2];
        qInfo("512 x 512 x 140 at 0.49 x 0.49 x 1 mm: %d x %d x %d cells", dims[0], dims[1], dims[2]);
        QVERIFY(cells <= double(IlluminationGrid::kFullCells));
        QVERIFY(cells >= 0.5 * double(IlluminationGrid::kFullCells));
        // Near cubic cells: 251 x 251 x 140 mm.
        const double cx = 251.0 / dims[0], cz = 140.0 / dims[2];
        QVERIFY2(std::abs(cx / cz - 1.0) < 0.2, qPrintable(QString::number(cx / cz)));
        // Never finer than the voxels: a small volume gets a cell per voxel.
        const auto small = IlluminationGrid::shapeFor(*cube(20, [](int, int, int) { return false; }), IlluminationGrid::kFullCells);
        QCOMPARE(small[0], 20);
        QCOMPARE(small[2], 20);
    }

    // Uniform extinction lit along +x: the transmittance at each cell centre is the analytic
    // exp(-sigma * distance through the cells before it), the blur changing nothing (laterally
    // uniform, and the light enters every cell of the first slice at 1).
    void transmittanceIsBeerLambert() {
        const int n = 24;
        auto v = cube(n, [](int x, int y, int z) { return x + y + z > 0; });  // one voxel of air: a range for the TF
        const float alpha = 0.1f;
        const IlluminationGrid grid = IlluminationGrid::build(*v, classify(*v, constantTissue(alpha)), ViewState{}, IlluminationGrid::kFullCells);
        QCOMPARE(grid.dims()[0], n);
        const float sigma = -std::log(1.f - alpha);  // per mm: opacity per 1 mm voxel
        QVERIFY(std::abs(grid.extinction()[grid.index(5, 5, 5)] - sigma) < 1e-4f);
        const std::vector<float> t = grid.transmittance(QVector3D(1, 0, 0));  // the light on the +x side
        for (int x : {n - 1, n - 2, n / 2, 0}) {
            const float expected = std::exp(-sigma * float(n - 1 - x));
            const float got = t[grid.index(x, n / 2, n / 2)];
            QVERIFY2(std::abs(got - expected) < 1e-3f, qPrintable(QStringLiteral("x %1: %2, expected %3").arg(x).arg(got).arg(expected)));
        }
        // An oblique light (30 degrees from +x): still Beer-Lambert along the longer path, for a
        // cell whose path stays far from the sides (where light blurred in from outside leaks).
        const QVector3D oblique(std::cos(qDegreesToRadians(30.f)), std::sin(qDegreesToRadians(30.f)), 0.f);
        const std::vector<float> td = grid.transmittance(oblique);
        const float got = td[grid.index(n - 5, n / 2, n / 2)], expected = std::exp(-sigma * 4.f / oblique.x());
        QVERIFY2(std::abs(got - expected) < 0.02f, qPrintable(QStringLiteral("%1, expected %2").arg(got).arg(expected)));
        // Nothing: all lit.
        auto empty = cube(n, [](int, int, int) { return false; });
        const IlluminationGrid none = IlluminationGrid::build(*empty, classify(*empty, constantTissue(alpha)), ViewState{}, 1 << 20);
        for (float value : none.transmittance(QVector3D(0, 0, -1))) QCOMPARE(value, 1.f);
        for (float value : none.visibility()) QCOMPARE(value, 1.f);
    }

    // An opaque wall casts a shadow behind it and none in front; removed by the crop box, it
    // casts none (and occludes nothing).
    void theCutTakesTissueOutOfTheLight() {
        const int n = 32;
        auto v = cube(n, [](int x, int, int) { return x >= 14 && x < 18; });
        const Classification c = classify(*v, constantTissue(1.f));
        const IlluminationGrid grid = IlluminationGrid::build(*v, c, ViewState{}, 1 << 20);
        const auto t = grid.transmittance(QVector3D(1, 0, 0));
        QVERIFY(t[grid.index(25, 16, 16)] > 0.99f);  // between the light and the wall
        QVERIFY(t[grid.index(8, 16, 16)] < 0.01f);   // behind it
        ViewState cut;
        cut.crop.enabled = true;
        cut.crop.keepInside = false;
        cut.crop.lower = {0.4f, 0.f, 0.f};
        cut.crop.upper = {0.6f, 1.f, 1.f};  // scoops the wall out
        const IlluminationGrid open = IlluminationGrid::build(*v, c, cut, 1 << 20);
        QVERIFY(open.transmittance(QVector3D(1, 0, 0))[open.index(8, 16, 16)] > 0.99f);
        QVERIFY(open.visibility()[open.index(12, 16, 16)] > 0.99f);
    }

    // Occlusion: open air and a flat face read open; a point in a narrow pit reads closed.
    void occlusionClosesPocketsNotFaces() {
        const int n = 40;
        // Tissue below z = 20, with a pit of radius 2 and depth 8 at the centre.
        auto v = cube(n, [](int x, int y, int z) {
            const double dx = x + 0.5 - 20, dy = y + 0.5 - 20;
            return z < 20 && !(dx * dx + dy * dy < 4.0 && z >= 12);
        });
        const IlluminationGrid grid = IlluminationGrid::build(*v, classify(*v, constantTissue(1.f)), ViewState{}, 1 << 20);
        // Where a shaded sample reads them: a sigma (3 cells) out along the normal.
        const float face = grid.visibility()[grid.index(8, 8, 23)];
        const float pit = grid.visibility()[grid.index(20, 20, 15)];
        const float air = grid.visibility()[grid.index(20, 20, 35)];
        qInfo("visibility: open air %.2f, over the flat face %.2f, in the pit %.2f", double(air), double(face), double(pit));
        QVERIFY(air > 0.99f);
        QVERIFY(face > 0.9f);
        QVERIFY(pit < face - 0.3f);
    }

    // Issue 25's pixel test: the slab's pixels in the ball's shadow are darker than its lit pixels
    // by at least the strength's fraction; with shadows off the two are equal. The key light
    // alone, no ambient term (a shadow takes the key light's share, so with an ambient term the
    // fraction is of the light's share).
    void ballShadowDarkensTheSlabByTheStrength_data() {
        QTest::addColumn<float>("strength");
        QTest::newRow("0.5") << 0.5f;
        QTest::newRow("0.8") << 0.8f;
        QTest::newRow("1.0") << 1.0f;
    }
    void ballShadowDarkensTheSlabByTheStrength() {
        QFETCH(float, strength);
        const IlluminationScene scene = ballBeforeSlab();
        const TransferFunction1D tf = opaqueTissueTf();
        RenderOptions o;
        o.size = QSize(128, 128);
        o.shading = true;
        o.background = Qt::black;
        o.lighting.ambient = 0.f;
        o.lighting.light(LightRole::Head).enabled = false;
        o.lighting.light(LightRole::Key) = Light{true, -45.f, 0.f, 1.f, 0.5f};  // from the view's left, 45 degrees
        const QVector3D toLight = o.lighting.resolve(scene.view.camera.rotationMatrix())[0].toLight;
        auto pixels = [&](SlabPixel kind) { return [&, kind](int x, int y) { return classifySlabPixel(scene, toLight, x, y, o.size) == kind; }; };
        const QImage off = renderVolume(*scene.volume, tf, scene.view, o);
        o.lighting.illumination.shadows = true;
        o.lighting.illumination.shadowStrength = strength;
        const QImage on = renderVolume(*scene.volume, tf, scene.view, o);
        const auto [litOff, nLit] = meanGrey(off, pixels(SlabPixel::Lit));
        const auto [umbraOff, nUmbra] = meanGrey(off, pixels(SlabPixel::Umbra));
        const auto [litOn, nLitOn] = meanGrey(on, pixels(SlabPixel::Lit));
        const auto [umbraOn, nUmbraOn] = meanGrey(on, pixels(SlabPixel::Umbra));
        qInfo("strength %.1f: %d lit pixels, %d in the umbra; off: lit %.1f, umbra %.1f; on: lit %.1f, umbra %.1f (%.2f of lit)", double(strength),
              nLit, nUmbra, litOff, umbraOff, litOn, umbraOn, umbraOn / litOn);
        QVERIFY(nLit > 500);
        QVERIFY(nUmbra > 60);
        QVERIFY(litOff > 60.0);
        QVERIFY2(std::abs(umbraOff - litOff) < 1.0, "with shadows off the slab is evenly lit");
        QVERIFY2(std::abs(litOn - litOff) < 1.5, "shadows darken only what is in them");
        QVERIFY2(umbraOn <= (1.0 - double(strength)) * litOn + 1.0, "the umbra is darker by at least the strength's fraction");
        QVERIFY(umbraOn >= (1.0 - double(strength)) * litOn - 3.0);  // and not much darker (the light's share is all it takes)
        QCOMPARE(off, renderVolume(*scene.volume, tf, scene.view, [&] {
                     RenderOptions zero = o;
                     zero.lighting.illumination.shadowStrength = 0.f;
                     return zero;
                 }()));
    }

    // Issue 25's pixel test: occlusion darkens the pit against the flat face around it.
    void occlusionDarkensAPitNotTheFace() {
        const IlluminationScene scene = pitInSlab();
        const TransferFunction1D tf = opaqueTissueTf();
        RenderOptions o;
        o.size = QSize(256, 256);
        o.shading = true;
        o.background = Qt::black;   // the head light, ambient 0.25
        o.lighting.specular = 0.f;  // no highlight saturating the face
        auto region = [&](bool pit) {
            return [&, pit](int x, int y) {
                QVector3D lateral = scene.slabPoint(x, y, o.size) - scene.pitCentre;
                lateral[scene.depthAxis] = 0.f;
                const float r = lateral.length();
                return pit ? r < scene.pitRadius - 1.f : (r > scene.pitRadius + 8.f && r < scene.pitRadius + 16.f);
            };
        };
        const QImage off = renderVolume(*scene.volume, tf, scene.view, o);
        o.lighting.illumination.occlusion = true;
        o.lighting.illumination.occlusionStrength = 1.f;
        const QImage on = renderVolume(*scene.volume, tf, scene.view, o);
        const auto [pitOff, nPit] = meanGrey(off, region(true));
        const auto [faceOff, nFace] = meanGrey(off, region(false));
        const auto [pitOn, n1] = meanGrey(on, region(true));
        const auto [faceOn, n2] = meanGrey(on, region(false));
        qInfo("%d pit pixels, %d face pixels; occlusion off: pit %.1f, face %.1f; on: pit %.1f, face %.1f", nPit, nFace, pitOff, faceOff, pitOn,
              faceOn);
        QVERIFY(nPit > 20);
        QVERIFY(nFace > 500);
        QVERIFY2(faceOn > 0.8 * faceOff, "a flat face stays lit");
        QVERIFY2(pitOn < 0.6 * pitOff, "the pit darkens");
        QVERIFY(pitOn / pitOff < faceOn / faceOff - 0.3);
    }

    // Saved with the lighting, outside the presets.
    void termsTravelInTheLightingsJson() {
        Lighting l = Lighting::preset(LightPreset::Studio);
        l.illumination = IlluminationTerms{true, 0.4f, true, 0.9f};
        const Lighting back = Lighting::fromJson(l.toJson());
        QVERIFY(back == l);
        QVERIFY(back.matchingPreset() == LightPreset::Studio);
        QVERIFY(Lighting::fromJson(QJsonObject{}).illumination == IlluminationTerms{});
    }
};

QTEST_GUILESS_MAIN(TestIllumination)
#include "test_illumination.moc"
