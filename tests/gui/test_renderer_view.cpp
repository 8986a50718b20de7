// The view around the GL back-ends (issue 25), under Xvfb with Mesa llvmpipe, against the CPU
// reference renderer on real scans (mricron's ch2 MRI, the Philips head CT): the cropping box
// kept or scooped out, several clipping planes (any or all removing, with a scooped box: two gaps
// in a ray), the light kit, ambient occlusion and shadows, and the empty-space skipping honouring
// the box.

#include "IlluminationScenes.h"
#include "ImageCompare.h"
#include "RenderTestSupport.h"
#include "TestData.h"
#include "render/OffscreenRenderer.h"

#include "tfd/CpuRenderer.h"
#include "tfd/TransferFunction1D.h"
#include "tfd/VolumeIO.h"

#include <QGuiApplication>
#include <QTest>

using namespace tfd;
using tfd::gl::Backend;
using tfd::test::ballTf;
using tfd::test::ballVolume;
using tfd::test::load;
using tfd::test::psnr;
using tfd::test::sampleTotal;

class TestRendererView : public QObject {
    Q_OBJECT
    test::GlScans m_scans;
    const std::shared_ptr<Volume>& m_sample = m_scans.sample;

    const std::shared_ptr<Volume>& scan(const QString& name) const { return m_scans.scan(name); }
    QImage renderGl(const Volume& volume, const TransferFunction& tf, const ViewState& view, const gl::RenderSettings& s, QSize size) {
        return m_scans.render(volume, tf, view, s, size);
    }

private slots:
    void initTestCase() { TFD_OPEN_GL_SCANS(m_scans); }

    // The cropping box (issue 25 item 1), kept or scooped out, composited and projected, on both
    // back-ends against the CPU reference, on ch2 and the Philips CT. Controls: the
    // cropped image is not the uncropped one, and a box shifted by 5 voxels is told apart.
    void croppingAgreesWithTheCpuReference_data() {
        QTest::addColumn<QString>("volume");
        QTest::addColumn<int>("backend");
        QTest::addColumn<bool>("keepInside");
        QTest::addColumn<int>("blend");
        for (const char* volume : {"ch2", "ct"})  // real scans (the sample's phantom shows little of a notch)
            for (Backend backend : {Backend::RayCast, Backend::Slicer})
                for (bool keep : {true, false})
                    for (BlendMode blend : {BlendMode::Composite, BlendMode::Maximum}) {
                        if (backend == Backend::Slicer && blend != BlendMode::Composite) continue;  // projections are the ray caster's
                        QTest::newRow(
                            qPrintable(QStringLiteral("%1 %2 %3 %4")
                                           .arg(QLatin1String(volume), gl::backendName(backend), keep ? "inside" : "outside", blendModeName(blend))))
                            << QString::fromLatin1(volume) << int(backend) << keep << int(blend);
                    }
    }

    void croppingAgreesWithTheCpuReference() {
        QFETCH(QString, volume);
        QFETCH(int, backend);
        QFETCH(bool, keepInside);
        QFETCH(int, blend);
        const std::shared_ptr<Volume>& v = scan(volume);
        const auto& d = v->dimensions();
        // A box from the front face and the top: a fifth to three quarters across, three fifths
        // deep, the upper two thirds (scooped out, a notch the camera sees from the front, left
        // and above).
        const std::array<int, 6> range{d[0] / 5, d[0] * 3 / 4, 0, d[1] * 3 / 5, d[2] / 3, d[2] - 1};
        ViewState view;
        view.camera.zoom = 1.6f;
        view.crop = CropBox::fromVoxelRange(range, d);
        view.crop.keepInside = keepInside;
        gl::RenderSettings s;
        s.backend = Backend(backend);
        s.blend = BlendMode(blend);
        s.shading = true;
        const TransferFunction1D tf = TransferFunction1D::defaultFor(v->primary(), v->modality);
        const QSize size(160, 128);
        const QImage gl = renderGl(*v, tf, view, s, size);
        const QImage cpu = renderVolume(*v, tf, view, gl::referenceOptions(s, size));
        const double db = psnr(gl, cpu);
        ViewState plain = view;
        plain.crop = CropBox{};
        const QImage cpuUncropped = renderVolume(*v, tf, plain, gl::referenceOptions(s, size));
        // The back-ends' agreement without the box (the CT's 5 mm slices with its bone TF give
        // 32 dB there): the box must not lose more than 2 dB of it.
        const double baseline = psnr(renderGl(*v, tf, plain, s, size), cpuUncropped);
        qInfo("GL vs CPU PSNR %.1f dB (%.1f dB without the box)", db, baseline);
        if (volume == QLatin1String("ct") && backend == int(Backend::RayCast) && blend == int(BlendMode::Composite))
            gl.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/crop-ct-%1.png").arg(keepInside ? "inside" : "outside"));
        QVERIFY2(db >= std::min(35.0, baseline - 2.0), qPrintable(QString::number(db)));
        QVERIFY(tfd::test::pixelsShowingVolume(cpu) > size.width() * size.height() / 20);
        // The box changes the picture: pixels more than 8 levels off the uncropped one.
        const int changed = tfd::test::pixelsDiffering(cpu, cpuUncropped, 8);
        qInfo("the box changes %d pixels of %d", changed, size.width() * size.height());
        // A scooped box changes a MIP only where the ray's brightest value lay in it.
        const bool scoopedProjection = !keepInside && blend != int(BlendMode::Composite);
        QVERIFY(changed > size.width() * size.height() / (scoopedProjection ? 500 : 30));
        if (qEnvironmentVariableIsSet("TFD_SAVE_CROP")) {
            gl.save(QStringLiteral("/tmp/crop-gl.png"));
            cpu.save(QStringLiteral("/tmp/crop-cpu.png"));
        }
        ViewState shifted = view;
        std::array<int, 6> moved = range;
        for (int i : {0, 1}) moved[std::size_t(i)] += 5;
        shifted.crop = CropBox::fromVoxelRange(moved, d);
        shifted.crop.keepInside = keepInside;
        const double shiftedDb = psnr(gl, renderVolume(*v, tf, shifted, gl::referenceOptions(s, size)));
        qInfo("against a box 5 voxels over: PSNR %.1f dB", shiftedDb);
        QVERIFY(shiftedDb < db - 2.5);
    }

    // Several clipping planes (issue 25 item 2), removing what any removes or only what all do
    // (a wedge), alone and with a scooped crop box (two holes in a ray), composited and projected,
    // on both back-ends against the CPU reference, on ch2 and the Philips CT.
    void severalPlanesAgreeWithTheCpuReference_data() {
        QTest::addColumn<QString>("volume");
        QTest::addColumn<int>("backend");
        QTest::addColumn<bool>("wedge");
        QTest::addColumn<bool>("scoop");
        QTest::addColumn<int>("blend");
        for (const char* volume : {"ch2", "ct"})
            for (Backend backend : {Backend::RayCast, Backend::Slicer})
                for (bool wedge : {false, true})
                    for (bool scoop : {false, true})
                        for (BlendMode blend : {BlendMode::Composite, BlendMode::Maximum}) {
                            if (backend == Backend::Slicer && blend != BlendMode::Composite) continue;
                            if (scoop && !wedge) continue;  // one hole is the crop tests'
                            // The CT: the ray caster's composite (its MIP and the slicer are ch2's).
                            if (QLatin1String(volume) == QLatin1String("ct") && (backend != Backend::RayCast || blend != BlendMode::Composite))
                                continue;
                            QTest::newRow(qPrintable(QStringLiteral("%1 %2 %3%4 %5")
                                                         .arg(QLatin1String(volume), gl::backendName(backend), wedge ? "wedge" : "any",
                                                              scoop ? "+scoop" : "", blendModeName(blend))))
                                << QString::fromLatin1(volume) << int(backend) << wedge << scoop << int(blend);
                        }
    }

    void severalPlanesAgreeWithTheCpuReference() {
        QFETCH(QString, volume);
        QFETCH(int, backend);
        QFETCH(bool, wedge);
        QFETCH(bool, scoop);
        QFETCH(int, blend);
        const std::shared_ptr<Volume>& v = scan(volume);
        const VolumeFrame frame(*v);
        ViewState view;
        view.camera.zoom = 1.6f;
        // Three planes off the axes: each removes from half to three quarters of the box; all
        // three, a quarter of it (the front, top, right).
        const QVector3D h = frame.halfExtent;
        ClippingPlane a, b, c;
        a.enabled = b.enabled = c.enabled = true;
        a.normal = QVector3D(1.f, -0.3f, 0.2f).normalized();
        a.offset = -0.5f * h.x();
        b.normal = QVector3D(-0.2f, -1.f, 0.1f).normalized();  // towards the front: anterior is -y
        b.offset = -0.3f * h.y();
        c.normal = QVector3D(0.1f, 0.2f, 1.f).normalized();
        c.offset = 0.f;
        ClippingPlane off = c;
        off.enabled = false;  // a plane that is off changes nothing
        off.normal = -off.normal;
        // Any plane removing: the flipped planes keep that quarter (and remove the rest).
        if (!wedge) a = a.flipped(), b = b.flipped(), c = c.flipped();
        view.clipping.planes = {a, b, off, c};
        view.clipping.active = 1;
        view.clipping.combination = wedge ? ClippingPlanes::Combination::AllRemove : ClippingPlanes::Combination::AnyRemoves;
        if (scoop) {
            const auto& d = v->dimensions();
            view.crop = CropBox::fromVoxelRange({0, d[0] / 3, 0, d[1] / 2, 0, d[2] / 2}, d);
            view.crop.keepInside = false;
        }
        gl::RenderSettings s;
        s.backend = Backend(backend);
        s.blend = BlendMode(blend);
        s.shading = true;
        const TransferFunction1D tf = TransferFunction1D::defaultFor(v->primary(), v->modality);
        const QSize size(160, 128);
        const QImage gl = renderGl(*v, tf, view, s, size);
        const QImage cpu = renderVolume(*v, tf, view, gl::referenceOptions(s, size));
        ViewState plain;
        plain.camera = view.camera;
        const QImage cpuPlain = renderVolume(*v, tf, plain, gl::referenceOptions(s, size));
        const double db = psnr(gl, cpu), baseline = psnr(renderGl(*v, tf, plain, s, size), cpuPlain);
        qInfo("GL vs CPU PSNR %.1f dB (%.1f dB without the planes)", db, baseline);
        if (volume == QLatin1String("ct") && backend == int(Backend::RayCast) && blend == int(BlendMode::Composite))
            gl.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/planes-ct-%1%2.png").arg(wedge ? "wedge" : "any", scoop ? "-scoop" : ""));
        QVERIFY2(db >= std::min(35.0, baseline - 2.0), qPrintable(QString::number(db)));
        QVERIFY(tfd::test::pixelsShowingVolume(cpu) > size.width() * size.height() / 20);
        // The planes cut: pixels more than 8 levels off the uncut picture (a wedge changes a MIP
        // only where the ray's brightest value lay in it).
        const int changed = tfd::test::pixelsDiffering(cpu, cpuPlain, 8);
        qInfo("the planes change %d pixels of %d", changed, size.width() * size.height());
        QVERIFY(changed > size.width() * size.height() / (wedge && blend != int(BlendMode::Composite) ? 500 : 30));
        // The other combination is another picture.
        ViewState other = view;
        other.clipping.combination = wedge ? ClippingPlanes::Combination::AnyRemoves : ClippingPlanes::Combination::AllRemove;
        QVERIFY(psnr(gl, renderVolume(*v, tf, other, gl::referenceOptions(s, size))) < db - 3.0);
    }

    // The light kit (issue 25 item 4): a key light from the view's right lights a ball's right
    // side, on both back-ends as on the CPU; following the camera it stays on the view's right as
    // the camera turns, fixed to the volume it moves across the screen; warmth tints the light.
    void lightKitLightsTheSideItShinesFrom() {
        auto ball = ballVolume(48, {23.5, 23.5, 23.5}, 16.0);
        const TransferFunction1D tf = ballTf({0.9f, 0.9f, 0.9f, 1.f});
        auto sideBrightness = [](const QImage& image) {
            // Mean grey of the ball's left and right thirds along the middle row band.
            double left = 0, right = 0;
            int nl = 0, nr = 0;
            for (int y = image.height() * 2 / 5; y < image.height() * 3 / 5; ++y)
                for (int x = 0; x < image.width(); ++x) {
                    const int g = qGray(image.pixel(x, y));
                    if (g < 40) continue;  // the background
                    if (x < image.width() * 2 / 5) left += g, ++nl;
                    if (x > image.width() * 3 / 5) right += g, ++nr;
                }
            return std::pair{nl ? left / nl : 0.0, nr ? right / nr : 0.0};
        };
        ViewState view;
        view.camera.azimuth = 0.f;
        view.camera.elevation = 0.f;
        view.camera.perspective = false;
        gl::RenderSettings s;
        s.shading = true;
        s.background = Qt::black;
        s.lighting.ambient = 0.1f;
        s.lighting.light(LightRole::Head).enabled = false;
        s.lighting.light(LightRole::Key) = Light{true, 90.f, 0.f, 1.f, 0.5f};  // from the view's right
        const QSize size(96, 96);
        for (Backend backend : {Backend::RayCast, Backend::Slicer}) {
            s.backend = backend;
            const QImage gl = renderGl(*ball, tf, view, s, size);
            const QImage cpu = renderVolume(*ball, tf, view, gl::referenceOptions(s, size));
            const auto [left, right] = sideBrightness(gl);
            qInfo("%s: key light from the right: left %.1f, right %.1f; GL vs CPU %.1f dB", qPrintable(gl::backendName(backend)), left, right,
                  psnr(gl, cpu));
            QVERIFY(right > left + 40.0);
            QVERIFY(psnr(gl, cpu) >= 35.0);
        }
        s.backend = Backend::RayCast;
        // Following the camera: turned half way round, still lit from the view's right.
        ViewState turned = view;
        turned.camera.azimuth = 180.f;
        auto [l1, r1] = sideBrightness(renderGl(*ball, tf, turned, s, size));
        QVERIFY(r1 > l1 + 40.0);
        // Fixed to the volume (the light where the view's right was at azimuth 0): from behind,
        // the other side is lit.
        s.lighting.followsCamera = false;
        const Lighting::Resolved fixedFromRight = s.lighting.resolve(view.camera.rotationMatrix())[0];
        const QVector3D screenRight = view.camera.rotationMatrix().inverted().mapVector(QVector3D(1, 0, 0));
        qInfo("fixed key light towards (%.2f, %.2f, %.2f), the front view's right (%.2f, %.2f, %.2f)", double(fixedFromRight.toLight.x()),
              double(fixedFromRight.toLight.y()), double(fixedFromRight.toLight.z()), double(screenRight.x()), double(screenRight.y()),
              double(screenRight.z()));
        const QImage fixedFront = renderGl(*ball, tf, view, s, size), fixedBack = renderGl(*ball, tf, turned, s, size);
        const auto [fl, fr] = sideBrightness(fixedFront);
        const auto [bl, br] = sideBrightness(fixedBack);
        qInfo("fixed to the volume: front view left %.1f right %.1f; back view left %.1f right %.1f", fl, fr, bl, br);
        QVERIFY((fr > fl + 40.0) != (br > bl + 40.0));  // lit on one side from the front, the other from behind
        QVERIFY(psnr(fixedBack, renderVolume(*ball, tf, turned, gl::referenceOptions(s, size))) >= 35.0);
        // Warm light: more red than blue on the lit side.
        s.lighting.followsCamera = true;
        s.lighting.light(LightRole::Key).warmth = 1.f;
        const QImage warm = renderGl(*ball, tf, view, s, size);
        QColor lit;  // the brightest pixel of the lit (right) half
        for (int y = 0; y < size.height(); ++y)
            for (int x = size.width() / 2; x < size.width(); ++x)
                if (qGray(warm.pixel(x, y)) > qGray(lit.rgb())) lit = warm.pixelColor(x, y);
        QVERIFY2(lit.red() > lit.blue() + 20, qPrintable(QStringLiteral("%1 %2 %3").arg(lit.red()).arg(lit.green()).arg(lit.blue())));
    }

    // Ambient occlusion and shadows (issue 25 item 5) on both back-ends against the CPU reference,
    // on the real scans under the Studio kit (its key light casts the shadows), each term alone
    // and both; a control: the terms change the picture.
    void illuminationAgreesWithTheCpuReference_data() {
        QTest::addColumn<QString>("volume");
        QTest::addColumn<int>("backend");
        QTest::addColumn<bool>("occlusion");
        QTest::addColumn<bool>("shadows");
        for (const char* volume : {"ch2", "ct"})
            for (Backend backend : {Backend::RayCast, Backend::Slicer})
                for (auto [occlusion, shadows] : {std::pair{true, false}, std::pair{false, true}, std::pair{true, true}}) {
                    if (backend == Backend::Slicer && !(occlusion && shadows)) continue;  // the slicer shares the shading; both at once suffice
                    QTest::newRow(qPrintable(
                        QStringLiteral("%1 %2%3%4")
                            .arg(QLatin1String(volume), gl::backendName(backend), occlusion ? " occlusion" : "", shadows ? " shadows" : "")))
                        << QString::fromLatin1(volume) << int(backend) << occlusion << shadows;
                }
    }

    void illuminationAgreesWithTheCpuReference() {
        QFETCH(QString, volume);
        QFETCH(int, backend);
        QFETCH(bool, occlusion);
        QFETCH(bool, shadows);
        const std::shared_ptr<Volume>& v = scan(volume);
        ViewState view;
        view.camera.zoom = 1.4f;
        gl::RenderSettings s;
        s.backend = Backend(backend);
        s.shading = true;
        s.lighting = Lighting::preset(LightPreset::Studio);
        const TransferFunction1D tf = TransferFunction1D::defaultFor(v->primary(), v->modality);
        const QSize size(160, 128);
        const QImage plainGl = renderGl(*v, tf, view, s, size);
        const QImage plainCpu = renderVolume(*v, tf, view, gl::referenceOptions(s, size));
        s.lighting.illumination = IlluminationTerms{occlusion, 1.f, shadows, 1.f};
        const QImage gl = renderGl(*v, tf, view, s, size);
        const QImage cpu = renderVolume(*v, tf, view, gl::referenceOptions(s, size));
        const double db = psnr(gl, cpu), baseline = psnr(plainGl, plainCpu);
        const int changed = tfd::test::pixelsDiffering(cpu, plainCpu, 8);
        qInfo("GL vs CPU PSNR %.1f dB (%.1f dB without the terms); the terms change %d pixels of %d", db, baseline, changed,
              size.width() * size.height());
        if (volume == QLatin1String("ct") && backend == int(Backend::RayCast) && occlusion && shadows)
            gl.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/illumination-ct.png"));
        if (qEnvironmentVariableIsSet("TFD_SAVE_ILLUMINATION")) {
            const QString tag = QString::fromLatin1(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('-'));
            gl.save(QStringLiteral("/tmp/illum-%1-gl.png").arg(tag));
            plainGl.save(QStringLiteral("/tmp/illum-%1-plain.png").arg(tag));
        }
        QVERIFY2(db >= std::min(35.0, baseline - 2.0), qPrintable(QString::number(db)));
        QVERIFY(changed > size.width() * size.height() / 40);
        QVERIFY(psnr(gl, plainCpu) < db - 3.0);
    }

    // Issue 25's shadow pixel test on the GL back-ends: a ball's shadow on a slab under a side
    // light is darker than the slab's lit pixels by at least the strength's fraction, and equal
    // with shadows off (tests/core/test_illumination holds the CPU reference to the same).
    void ballShadowDarkensTheSlabOnBothBackEnds() {
        const test::IlluminationScene scene = test::ballBeforeSlab();
        const TransferFunction1D tf = test::opaqueTissueTf();
        gl::RenderSettings s;
        s.shading = true;
        s.background = Qt::black;
        s.lighting.ambient = 0.f;
        s.lighting.light(LightRole::Head).enabled = false;
        s.lighting.light(LightRole::Key) = Light{true, -45.f, 0.f, 1.f, 0.5f};
        const QSize size(128, 128);
        const QVector3D toLight = s.lighting.resolve(scene.view.camera.rotationMatrix())[0].toLight;
        auto pixels = [&](test::SlabPixel kind) {
            return [&, kind](int x, int y) { return test::classifySlabPixel(scene, toLight, x, y, size) == kind; };
        };
        const float strength = 0.7f;
        for (Backend backend : {Backend::RayCast, Backend::Slicer}) {
            s.backend = backend;
            s.lighting.illumination = IlluminationTerms{};
            const QImage off = renderGl(*scene.volume, tf, scene.view, s, size);
            s.lighting.illumination = IlluminationTerms{false, 0.7f, true, strength};
            const QImage on = renderGl(*scene.volume, tf, scene.view, s, size);
            const double litOff = test::meanGrey(off, pixels(test::SlabPixel::Lit)).first;
            const double umbraOff = test::meanGrey(off, pixels(test::SlabPixel::Umbra)).first;
            const auto [litOn, nLit] = test::meanGrey(on, pixels(test::SlabPixel::Lit));
            const auto [umbraOn, nUmbra] = test::meanGrey(on, pixels(test::SlabPixel::Umbra));
            qInfo("%s: %d lit, %d umbra pixels; off: lit %.1f umbra %.1f; on: lit %.1f umbra %.1f (%.2f of lit)",
                  qPrintable(gl::backendName(backend)), nLit, nUmbra, litOff, umbraOff, litOn, umbraOn, umbraOn / litOn);
            QVERIFY(nLit > 500 && nUmbra > 60 && litOff > 60.0);
            QVERIFY(std::abs(umbraOff - litOff) < 1.5);
            QVERIFY(std::abs(litOn - litOff) < 3.0);  // llvmpipe filters with 8-bit weights
            QVERIFY2(umbraOn <= (1.0 - double(strength)) * litOn + 1.5, "the umbra is darker by at least the strength's fraction");
            QVERIFY(psnr(on, renderVolume(*scene.volume, tf, scene.view, gl::referenceOptions(s, size))) >= 35.0);
        }
    }

    // Empty-space skipping honours the box: rays cross only the kept box, so a box of an eighth of
    // the volume leaves far fewer samples to classify.
    void croppingLeavesTheRestUnsampled() {
        auto samples = [&](const CropBox& crop) {
            gl::RenderSettings s;
            s.shading = false;
            s.countSamples = true;
            ViewState view;
            view.crop = crop;
            const ValueRange r = m_sample->primary().range();
            TransferFunction1D faint(r);  // never opaque: rays walk to their end
            faint.setPoints({{r.min, {1, 1, 1, 0.0005f}}, {r.max, {1, 1, 1, 0.0005f}}});
            return sampleTotal(renderGl(*m_sample, faint, view, s, QSize(128, 128)));
        };
        const auto& d = m_sample->dimensions();
        const qint64 all = samples(CropBox{}), cropped = samples(CropBox::fromVoxelRange({0, d[0] / 2, 0, d[1] / 2, 0, d[2] / 2}, d));
        qInfo("samples classified: %lld uncropped, %lld in an eighth of the volume", all, cropped);
        QVERIFY(cropped > 0);
        QVERIFY2(cropped < all * 3 / 10, "the box did not shorten the rays");
    }
};

QTEST_MAIN(TestRendererView)
#include "test_renderer_view.moc"
