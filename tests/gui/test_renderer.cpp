// The GL back-ends (ray caster and slicer) under Xvfb with Mesa llvmpipe, against the CPU
// reference renderer: same volume, TF, camera and settings. On the built-in sample and a real MRI
// (mricron's ch2 template). Also: empty-space skipping changes nothing, pre-integration beats
// post-classification at few slices (as numbers), clipping removes what it should, and volumes
// over the GPU limits are downsampled with a notice.

#include "ImageCompare.h"
#include "LabelScenes.h"
#include "RenderTestSupport.h"
#include "render/OffscreenRenderer.h"

#include "tfd/CpuRenderer.h"
#include "tfd/Derivatives.h"
#include "tfd/LabelMap.h"
#include "tfd/SamplePhantom.h"
#include "tfd/TransferFunction1D.h"
#include "tfd/VolumeIO.h"

#include "TestData.h"

#include <QFile>
#include <QGuiApplication>
#include <QTest>

#include <map>
#include <random>

using namespace tfd;
using tfd::gl::Backend;
using tfd::gl::PreIntegrationMode;
using tfd::test::ballTf;
using tfd::test::ballVolume;
using tfd::test::load;
using tfd::test::psnr;
using tfd::test::rmsDifference;
using tfd::test::sampleTotal;

namespace {

// Narrow opacity spikes: a TF whose features fall between samples at large steps.
TransferFunction1D spikyTf(const ValueRange& range) {
    TransferFunction1D tf(range);
    std::vector<ControlPoint> points;
    const double w = range.span() / 256.0;
    for (int i = 1; i <= 6; ++i) {
        const double v = range.min + range.span() * (0.25 + 0.1 * i);
        const Rgba c{0.3f + 0.1f * float(i), 0.9f - 0.1f * float(i), 0.5f, 0.9f};
        points.push_back({v - w, {c.r, c.g, c.b, 0.f}});
        points.push_back({v, c});
        points.push_back({v + w, {c.r, c.g, c.b, 0.f}});
    }
    tf.setPoints(points);
    return tf;
}

// A 2D table over value x gradient magnitude, opaque where the value is in the upper half and the
// gradient is strong (surfaces); coloured along both axes, or in one colour.
Table2D surfaceTable(const Volume& v, bool colourful) {
    const auto g = derived::computeDerivatives(v, 0, 0.5, false).gradient;
    Table2D t;
    t.width = 64;
    t.height = 32;
    t.x.range = v.primary().range();
    t.y.derived = g;
    t.y.range = {0.0, g->range().max * 0.6};
    for (int j = 0; j < t.height; ++j)
        for (int i = 0; i < t.width; ++i) {
            const float a = i > 24 && j > 6 ? 0.05f + 0.3f * float(j) / 31.f : 0.f;
            t.table.push_back(colourful ? Rgba{float(i) / 63.f, 0.4f, 1.f - float(j) / 31.f, a} : Rgba{0.8f, 0.4f, 0.3f, a});
        }
    return t;
}

// Bias of an image against a reference, in 8-bit levels of luminance: the RMS over blocks of the
// difference of block means, and the mean signed difference over the frame.
struct BlockBias {
    double blockRms = 0, meanSigned = 0;
};

BlockBias blockBias(const QImage& image, const QImage& reference, int block) {
    const QImage a = image.convertToFormat(QImage::Format_RGB32), b = reference.convertToFormat(QImage::Format_RGB32);
    BlockBias out;
    double sumSquares = 0, sumSigned = 0;
    int blocks = 0;
    for (int by = 0; by + block <= a.height(); by += block)
        for (int bx = 0; bx + block <= a.width(); bx += block) {
            double d = 0;
            for (int y = by; y < by + block; ++y)
                for (int x = bx; x < bx + block; ++x) d += qGray(a.pixel(x, y)) - qGray(b.pixel(x, y));
            d /= block * block;
            sumSquares += d * d;
            sumSigned += d;
            ++blocks;
        }
    out.blockRms = std::sqrt(sumSquares / blocks);
    out.meanSigned = sumSigned / blocks;
    return out;
}

// Measured on llvmpipe (jitterIsUnbiased's qInfo): block means 0.19 levels RMS jittered, 0.54 with a
// fixed start, 0.37 with offsets squeezed into the first half of the step (a deliberately biased
// jitter, tried once); mean signed -0.007. The bounds sit between what is right and what is wrong.
constexpr double kJitterMeanBound = 0.2;
constexpr double kJitterBlockBound = 0.3;

}  // namespace

class TestRenderer : public QObject {
    Q_OBJECT
    test::GlScans m_scans;
    gl::OffscreenRenderer& m_gl = m_scans.gl;
    const std::shared_ptr<Volume>&m_sample = m_scans.sample, &m_ch2 = m_scans.ch2;

    const std::shared_ptr<Volume>& scan(const QString& name) const { return m_scans.scan(name); }
    QImage renderGl(const Volume& volume, const TransferFunction& tf, const ViewState& view, const gl::RenderSettings& s, QSize size) {
        return m_scans.render(volume, tf, view, s, size);
    }
    // A label scene's labels as a LabelMap, each value given its own row in one colour.
    static Classification labelScene(const labels::test::SphereScene& scene, const std::vector<std::pair<int, Rgba>>& colourOfValue) {
        std::vector<std::uint8_t> rowOfValue(65536, 0);
        LabelMap map;
        map.axis.range = scene.volume->primary().range();
        map.rows.assign(std::size_t(labels::kMaxRows) * 256, Rgba{});
        for (std::size_t k = 0; k < colourOfValue.size(); ++k) {
            const int row = int(k) + 1;
            rowOfValue[std::size_t(colourOfValue[k].first)] = std::uint8_t(row);
            for (int e = 0; e < 256; ++e) map.rows[std::size_t(row * 256 + e)] = colourOfValue[k].second;
        }
        map.surface = labels::LabelSurface::build(*scene.labels, scene.volume->spacing(), rowOfValue);
        return Classification(map);
    }
    // What the GL ray caster draws of a label map, unshaded, at 400 x 400 (null when it cannot).
    QImage drawLabelsGl(const Volume& volume, const Classification& c, const ViewState& view) {
        gl::RenderSettings s;
        s.background = Qt::black;
        s.shading = false;
        s.stepVoxels = 0.25f;
        const QSize size(400, 400);
        if (!m_gl.begin(size)) return {};
        m_gl.renderer().uploadVolume(volume);
        m_gl.renderer().uploadClassification(volume, c);
        QImage image;
        if (m_gl.renderer().canDraw()) {
            m_gl.renderer().draw(size, view, s);
            image = m_gl.image();
        } else {
            qWarning("%s", qPrintable(m_gl.renderer().drawError()));
        }
        m_gl.end();
        return image;
    }
    // A classification drawn by GL and by the CPU reference, compared: at least a tenth of the
    // pixels lit and a PSNR of 30 dB or more. Fails the calling test otherwise.
    void compareGlToCpu(const Volume& v, const Classification& c, const ViewState& view, const gl::RenderSettings& s, QSize size) {
        QVERIFY(m_gl.begin(size));
        m_gl.renderer().uploadVolume(v);
        m_gl.renderer().uploadClassification(v, c);
        QVERIFY2(m_gl.renderer().canDraw(), qPrintable(m_gl.renderer().drawError()));
        m_gl.renderer().draw(size, view, s);
        const QImage gl = m_gl.image();
        m_gl.end();
        const QImage cpu = renderVolume(v, c, view, gl::referenceOptions(s, size));
        if (qEnvironmentVariableIsSet("TFD_DUMP")) {
            gl.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/dump-gl.png"));
            cpu.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/dump-cpu.png"));
        }
        int lit = 0;
        for (int y = 0; y < gl.height(); ++y)
            for (int x = 0; x < gl.width(); ++x) lit += gl.pixelColor(x, y) != s.background;
        QVERIFY(lit > gl.width() * gl.height() / 10);
        const double db = psnr(gl, cpu);
        qInfo("%s: GL vs CPU PSNR %.1f dB, %d pixels lit", qPrintable(Classification::kindName(c.kind())), db, lit);
        QVERIFY2(db >= 30.0, qPrintable(QString::number(db)));
    }

private slots:
    void initTestCase() { TFD_OPEN_GL_SCANS(m_scans); }

    // Every shader variant the tests compiled reads at most the 16 texture units GL guarantees a
    // shader stage (GL_MAX_TEXTURE_IMAGE_UNITS), however many the renderer binds.
    void cleanupTestCase() {
        QVERIFY(m_gl.begin(QSize(8, 8)));
        const auto [most, variants] = m_gl.renderer().mostSamplersInAVariant();
        m_gl.end();
        qInfo("%d shader variants compiled; the most samplers one reads: %d", variants, most);
        QVERIFY(variants > 10);
        QVERIFY2(most <= 16, qPrintable(QString::number(most)));
    }

    void backendsAgreeWithTheCpuReference_data() {
        QTest::addColumn<QString>("volume");
        QTest::addColumn<int>("backend");
        QTest::addColumn<int>("mode");
        QTest::addColumn<int>("shading");  // 0 off, 1 headlight, 2 fixed light, 3 the Studio kit
        for (const char* volume : {"sample", "ch2"})
            for (Backend backend : {Backend::RayCast, Backend::Slicer})
                for (PreIntegrationMode mode : {PreIntegrationMode::Post, PreIntegrationMode::Simplified, PreIntegrationMode::Full})
                    for (int shading : {0, 1, 2, 3}) {
                        if (mode != PreIntegrationMode::Full && shading >= 2) continue;
                        const QString name = QStringLiteral("%1 %2 %3 %4")
                                                 .arg(QLatin1String(volume), gl::backendName(backend))
                                                 .arg(int(mode))
                                                 .arg(shading == 0   ? "unshaded"
                                                      : shading == 1 ? "headlight"
                                                      : shading == 2 ? "fixed light"
                                                                     : "studio kit");
                        QTest::newRow(qPrintable(name)) << QString::fromLatin1(volume) << int(backend) << int(mode) << shading;
                    }
    }

    void backendsAgreeWithTheCpuReference() {
        QFETCH(QString, volume);
        QFETCH(int, backend);
        QFETCH(int, mode);
        QFETCH(int, shading);
        const auto& v = volume == QLatin1String("sample") ? m_sample : m_ch2;
        const TransferFunction1D tf = TransferFunction1D::defaultFor(v->primary(), v->modality);
        ViewState view;
        view.camera.zoom = 1.6f;
        gl::RenderSettings s;
        s.backend = Backend(backend);
        s.preIntegration = PreIntegrationMode(mode);
        s.shading = shading > 0;
        if (shading == 2) {
            // One light fixed to the volume, above left: the kit's key light alone.
            s.lighting.followsCamera = false;
            s.lighting.light(LightRole::Head).enabled = false;
            s.lighting.light(LightRole::Key) = Light{true, -45.f, 45.f, 1.f, 0.5f};
        } else if (shading == 3) {
            const float shininess = s.lighting.shininess;
            s.lighting = Lighting::preset(LightPreset::Studio);
            s.lighting.shininess = shininess;
        }
        const QSize size(200, 160);
        const QImage gl = renderGl(*v, tf, view, s, size);
        const QImage cpu = renderVolume(*v, tf, view, gl::referenceOptions(s, size));
        QCOMPARE(gl.size(), cpu.size());
        const double db = psnr(gl, cpu);
        QVERIFY(tfd::test::pixelsShowingVolume(gl) > size.width() * size.height() / 8);
        qInfo("PSNR %.1f dB", db);
        if (QTest::currentDataTag() == QByteArray("ch2 slicer 2 headlight") || QTest::currentDataTag() == QByteArray("sample raycast 2 headlight")) {
            gl.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/renderer-%1-%2-gl.png").arg(volume, gl::backendName(Backend(backend))));
            cpu.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/renderer-%1-cpu.png").arg(volume));
        }
        QVERIFY2(db >= 30.0, qPrintable(QString::number(db)));
    }

    // MIP, MinIP and average (issue 25): the GL ray caster (also when the slicer is chosen: a
    // projection is the ray caster's) against the CPU reference, on the sample, ch2 and the
    // Philips CT. With an opaque grey ramp (the pixel is the projected value), each pixel orders
    // as the projections must: MIP >= average >= MinIP.
    void projectionsAgreeWithTheCpuReferenceAndOrder_data() {
        QTest::addColumn<QString>("volume");
        QTest::addColumn<int>("backend");
        for (const char* volume : {"sample", "ch2", "ct"})
            for (Backend backend : {Backend::RayCast, Backend::Slicer})
                QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(QLatin1String(volume), gl::backendName(backend))))
                    << QString::fromLatin1(volume) << int(backend);
    }

    void projectionsAgreeWithTheCpuReferenceAndOrder() {
        QFETCH(QString, volume);
        QFETCH(int, backend);
        const std::shared_ptr<Volume>& v = scan(volume);
        const ValueRange r = v->primary().range();
        TransferFunction1D ramp(r);
        ramp.setPoints({{r.min, {0, 0, 0, 1}}, {r.max, {1, 1, 1, 1}}});
        ViewState view;
        view.camera.zoom = 1.6f;
        gl::RenderSettings s;
        s.backend = Backend(backend);
        s.shading = true;  // ignored by projections
        const QSize size(160, 128);
        std::map<BlendMode, QImage> cpuOf;
        for (BlendMode mode : {BlendMode::Maximum, BlendMode::Minimum, BlendMode::Average}) {
            s.blend = mode;
            const QImage gl = renderGl(*v, ramp, view, s, size);
            const QImage cpu = renderVolume(*v, ramp, view, gl::referenceOptions(s, size));
            const double db = psnr(gl, cpu);
            qInfo("%s: GL vs CPU PSNR %.1f dB", qPrintable(blendModeName(mode)), db);
            QVERIFY2(db >= 35.0, qPrintable(QString::number(db)));
            cpuOf[mode] = cpu;
            // The modality's default TF, transparent below (or above) a value: the GL projection
            // starts past that run and skips its blocks, and must still draw the same picture.
            const TransferFunction1D preset = TransferFunction1D::defaultFor(v->primary(), v->modality);
            const double presetDb = psnr(renderGl(*v, preset, view, s, size), renderVolume(*v, preset, view, gl::referenceOptions(s, size)));
            qInfo("%s, default TF: GL vs CPU PSNR %.1f dB", qPrintable(blendModeName(mode)), presetDb);
            QVERIFY2(presetDb >= 35.0, qPrintable(QString::number(presetDb)));
            if (volume == QLatin1String("ct") && backend == int(Backend::RayCast))
                gl.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/projection-ct-%1.png").arg(blendModeName(mode)));
        }
        int ordered = 0, inside = 0;
        const QColor bg = s.background;
        for (int y = 0; y < size.height(); ++y)
            for (int x = 0; x < size.width(); ++x) {
                const int mip = cpuOf[BlendMode::Maximum].pixelColor(x, y).red(), avg = cpuOf[BlendMode::Average].pixelColor(x, y).red(),
                          minip = cpuOf[BlendMode::Minimum].pixelColor(x, y).red();
                if (cpuOf[BlendMode::Maximum].pixelColor(x, y) == bg) continue;  // the ray misses the box
                ++inside;
                ordered += mip >= avg && avg >= minip;
            }
        QVERIFY(inside > size.width() * size.height() / 8);
        QCOMPARE(ordered, inside);
        // The maximum is brighter than the mean somewhere: the projections differ.
        QVERIFY(psnr(cpuOf[BlendMode::Maximum], cpuOf[BlendMode::Average]) < 30.0);
    }

    // The field's own texels (R16_SNORM for the int16 sample, R16 for a uint16 copy, R8 for
    // ch2's uint8), uploaded with no normalised copy, normals precomputed or by central
    // differences in the shader (TFD_GL_NORMALS): each against the CPU reference and against R32F
    // texels of the normalised words (TFD_GL_TEXELS=float, issue 17's format).
    void fieldTexelsAgreeWithTheCpuReference_data() {
        QTest::addColumn<QString>("volume");
        QTest::addColumn<int>("backend");
        QTest::addColumn<QString>("normals");
        for (const char* volume : {"sample int16", "sample uint16", "ch2 uint8"})
            for (Backend backend : {Backend::RayCast, Backend::Slicer})
                for (const char* normals : {"texture", "shader"})
                    QTest::newRow(
                        qPrintable(QStringLiteral("%1 %2 %3 normals").arg(QLatin1String(volume), gl::backendName(backend), QLatin1String(normals))))
                        << QString::fromLatin1(volume) << int(backend) << QString::fromLatin1(normals);
    }

    void fieldTexelsAgreeWithTheCpuReference() {
        QFETCH(QString, volume);
        QFETCH(int, backend);
        QFETCH(QString, normals);
        std::shared_ptr<Volume> v = volume.startsWith(QLatin1String("ch2")) ? m_ch2 : m_sample;
        if (volume.endsWith(QLatin1String("uint16"))) {
            // The sample shifted into uint16 storage: the same picture from other texels.
            auto u = std::make_shared<Volume>(m_sample->dimensions());
            u->setSpacing(m_sample->spacing());
            auto* out = u->addField(QStringLiteral("density"), ScalarType::UInt16).as<std::uint16_t>();
            const auto* in = m_sample->primary().as<std::int16_t>();
            for (std::size_t i = 0; i < u->voxelCount(); ++i) out[i] = std::uint16_t(int(in[i]) + 32768);
            v = u;
        }
        const TransferFunction1D tf = TransferFunction1D::defaultFor(v->primary(), v->modality);
        ViewState view;
        view.camera.zoom = 1.6f;
        gl::RenderSettings s;
        s.backend = Backend(backend);
        s.shading = true;
        const QSize size(200, 160);
        const bool fresh = v->primary().cacheBytes() == 0;
        qputenv("TFD_GL_NORMALS", normals.toLatin1());
        QVERIFY(m_gl.begin(size));
        m_gl.renderer().uploadVolume(*v);
        m_gl.renderer().uploadClassification(*v, tf.classification({*v, nullptr}));
        m_gl.renderer().draw(size, view, s);
        const QImage own = m_gl.image();
        std::size_t valueBytes = 0, normalBytes = 0;
        for (const auto& use : m_gl.renderer().textureMemory()) {
            if (use.what == QLatin1String("value texture")) valueBytes = use.bytes;
            if (use.what == QLatin1String("normal texture")) normalBytes = use.bytes;
        }
        const std::size_t cacheAfter = v->primary().cacheBytes();
        m_gl.end();
        qputenv("TFD_GL_TEXELS", "float");
        const QImage floats = m_gl.render(*v, tf.classification({*v, nullptr}), view, s, size);
        qunsetenv("TFD_GL_TEXELS");
        qunsetenv("TFD_GL_NORMALS");
        // The field went up in its own format (1 or 2 bytes a voxel), with no copy of its own.
        QCOMPARE(valueBytes, v->voxelCount() * scalarSize(v->primary().type()));
        QCOMPARE(normalBytes, normals == QLatin1String("texture") ? v->voxelCount() * 4 : std::size_t(0));
        if (fresh) QCOMPARE(cacheAfter, std::size_t(0));
        const QImage cpu = renderVolume(*v, tf, view, gl::referenceOptions(s, size));
        const double toCpu = psnr(own, cpu), toFloats = psnr(own, floats);
        qInfo("field texels vs CPU %.1f dB, vs R32F texels %.1f dB", toCpu, toFloats);
        QVERIFY(tfd::test::pixelsShowingVolume(own) > size.width() * size.height() / 8);
        QVERIFY2(toCpu >= 30.0, qPrintable(QString::number(toCpu)));
        QVERIFY2(toFloats >= 40.0, qPrintable(QString::number(toFloats)));
    }

    // The render contract's other classifications through both back-ends: a 2D table over value
    // and gradient magnitude (real data: ch2 when installed), and per-voxel colours.
    void twoDimensionalTablesAndVoxelColoursAgreeWithTheCpuReference_data() {
        QTest::addColumn<int>("backend");
        QTest::addColumn<bool>("shading");
        for (Backend backend : {Backend::RayCast, Backend::Slicer})
            for (bool shading : {false, true})
                QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(gl::backendName(backend), shading ? "shaded" : "unshaded")))
                    << int(backend) << shading;
    }

    void twoDimensionalTablesAndVoxelColoursAgreeWithTheCpuReference() {
        QFETCH(int, backend);
        QFETCH(bool, shading);
        const auto& v = m_ch2 ? m_ch2 : m_sample;
        const Table2D t = surfaceTable(*v, true);
        VoxelColours colours;
        auto rgba = std::make_shared<std::vector<std::array<std::uint8_t, 4>>>(v->voxelCount());
        for (std::size_t i = 0; i < rgba->size(); ++i) {
            const double value = (v->primary().value(i) - v->primary().range().min) / v->primary().range().span();
            (*rgba)[i] = {std::uint8_t(255 * value), 90, std::uint8_t(255 * (1 - value)), std::uint8_t(value > 0.45 ? 40 : 0)};
        }
        colours.rgba = rgba;
        ViewState view;
        view.camera.zoom = 1.4f;
        gl::RenderSettings s;
        s.backend = Backend(backend);
        s.shading = shading;
        s.preIntegration = PreIntegrationMode::Post;
        const QSize size(160, 160);
        for (const Classification& c : {Classification(t), Classification(colours)}) {
            compareGlToCpu(*v, c, view, s, size);
            if (QTest::currentTestFailed()) return;
        }
    }

    // A 1D table over a derived field (the paint classifier's keep probability, issue 27): a soft
    // ball of probability on the sample's grid, drawn in one colour with opacity from the
    // probability, through both back-ends, shaded and not, with the view's default pre-integration.
    void aTableOverADerivedFieldAgreesWithTheCpuReference_data() { twoDimensionalTablesAndVoxelColoursAgreeWithTheCpuReference_data(); }

    void aTableOverADerivedFieldAgreesWithTheCpuReference() {
        QFETCH(int, backend);
        QFETCH(bool, shading);
        const auto& v = m_sample;
        const auto& d = v->dimensions();
        auto probability = std::make_shared<DerivedField>(d, 1, DerivedField::Storage::UInt16);
        probability->setRange(0, {0.0, 1.0});
        const double radius = 0.3 * d[0];
        for (int z = 0; z < d[2]; ++z)
            for (int y = 0; y < d[1]; ++y)
                for (int x = 0; x < d[0]; ++x) {
                    const double r = std::sqrt(std::pow(x - d[0] / 2.0, 2) + std::pow(y - d[1] / 2.0, 2) + std::pow(z - d[2] / 2.0, 2));
                    probability->words()[v->index(x, y, z)] = probability->quantise(float(1.0 / (1.0 + std::exp((r - radius) / 1.5))));
                }
        Table1D t;
        t.axis.derived = probability;
        t.axis.range = {0.0, 1.0};
        t.table.resize(256);
        for (int i = 0; i < 256; ++i) {
            const float p = (float(i) + 0.5f) / 256.f, u = std::clamp((p - 0.4f) / 0.2f, 0.f, 1.f);
            t.table[std::size_t(i)] = {0.9f, 0.47f, 0.24f, 0.8f * u * u * (3.f - 2.f * u)};
        }
        const Classification c(t);
        QVERIFY(c.validate(*v).isEmpty());
        ViewState view;
        view.camera.zoom = 1.4f;
        gl::RenderSettings s;
        s.backend = Backend(backend);
        s.shading = shading;
        compareGlToCpu(*v, c, view, s, QSize(160, 160));
    }

    // A label map (issue 27): the sample's shell, spine and vessel as labels, as painted, the shell
    // in a solid colour, the spine through a 1D ramp over the values inside it, the vessel opaque;
    // through both back-ends, shaded and not.
    void labelMapsAgreeWithTheCpuReference_data() { twoDimensionalTablesAndVoxelColoursAgreeWithTheCpuReference_data(); }

    void labelMapsAgreeWithTheCpuReference() {
        QFETCH(int, backend);
        QFETCH(bool, shading);
        const auto& v = m_sample;
        const auto& d = v->dimensions();
        std::vector<std::uint16_t> values(v->voxelCount(), 0);
        for (int z = 0; z < d[2]; ++z)
            for (int y = 0; y < d[1]; ++y)
                for (int x = 0; x < d[0]; ++x) {
                    const double m = SamplePhantom::materialAt((2.0 * x + 1) / d[0] - 1, (2.0 * y + 1) / d[1] - 1, (2.0 * z + 1) / d[2] - 1);
                    values[v->index(x, y, z)] = m == SamplePhantom::kShell ? 7 : m == SamplePhantom::kSpine ? 8 : m == SamplePhantom::kVessel ? 9 : 0;
                }
        const auto field = labels::makeLabelField(d, values, {}, QStringLiteral("sample"));
        std::vector<std::uint8_t> rowOfValue(65536, 0);
        rowOfValue[7] = 1;
        rowOfValue[8] = 2;
        rowOfValue[9] = 3;
        LabelMap map;
        map.surface = labels::LabelSurface::build(*field, v->spacing(), rowOfValue);
        map.axis.range = v->primary().range();
        map.entries = 256;
        map.rows.assign(std::size_t(labels::kMaxRows) * 256, Rgba{});
        for (int e = 0; e < 256; ++e) {
            map.rows[std::size_t(1 * 256 + e)] = {0.9f, 0.85f, 0.7f, 0.15f};
            map.rows[std::size_t(2 * 256 + e)] = {0.3f, 0.5f, 1.f, float(e) / 255.f};
            map.rows[std::size_t(3 * 256 + e)] = {1.f, 0.2f, 0.2f, 1.f};
        }
        const Classification c(map);
        QVERIFY(c.validate(*v).isEmpty());
        ViewState view;
        view.camera.zoom = 3.f;  // the labels fill a tenth of the picture
        view.camera.azimuth = 35.f;
        gl::RenderSettings s;
        s.backend = Backend(backend);
        s.shading = shading;
        compareGlToCpu(*v, c, view, s, QSize(160, 160));
        if (QTest::currentTestFailed()) return;
        // Every row one colour: the shaders' variant that reads no value (LABEL_VALUE_FREE).
        for (int e = 0; e < 256; ++e) map.rows[std::size_t(2 * 256 + e)] = {0.3f, 0.5f, 1.f, 0.5f};
        compareGlToCpu(*v, Classification(map), view, s, QSize(160, 160));
    }

    // A label volume holding a voxelised sphere draws as that sphere, with no staircase: the GL ray
    // caster's silhouette against the analytic circle (the CPU reference's: test_labels).
    void aLabelledSphereHasACircularSilhouette() {
        const labels::test::SphereScene scene = labels::test::sphereScene(64, 20.3);
        ViewState view;
        view.camera.azimuth = 23.f;
        view.camera.elevation = 31.f;
        const QImage image = drawLabelsGl(*scene.volume, labelScene(scene, {{1, {1.f, 1.f, 1.f, 1.f}}}), view);
        QVERIFY(!image.isNull());
        image.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/labels-sphere-gl.png"));
        const auto sil = labels::test::measureSilhouette(image, *scene.volume, view, scene.radius, [](QRgb p) { return qGray(p) > 127; });
        const double pixelsPerVoxel = sil.analyticRadius / scene.radius;
        qInfo("GL silhouette: analytic radius %.2f px, mean %.2f px, max deviation %.2f px (%.2f voxel), rms %.2f px", sil.analyticRadius,
              sil.meanRadius, sil.maxDeviation, sil.maxDeviation / pixelsPerVoxel, sil.rmsDeviation);
        QVERIFY(sil.boundaryPixels > 100);
        QVERIFY2(sil.maxDeviation / pixelsPerVoxel < 0.4, qPrintable(QString::number(sil.maxDeviation)));
    }

    // Two labels that meet on a circle (a cylinder of one inside a sphere of the other, seen along
    // the cylinder): the GL ray caster blends them across the smooth line, as the CPU reference
    // does (test_labels measures it there), and agrees with it.
    void labelsMeetOnASmoothLine() {
        ViewState view;
        view.camera.azimuth = 23.f;
        view.camera.elevation = 31.f;
        view.camera.perspective = false;
        const QVector3D axis = view.camera.viewMatrix(1.f).inverted().map(QVector3D(0, 0, 0)).normalized();
        const double rho = 9.3;
        const labels::test::SphereScene scene = labels::test::cylinderInSphereScene(48, 20.0, rho, axis);
        const Classification c = labelScene(scene, {{1, {1.f, 0.f, 0.f, 1.f}}, {2, {0.f, 0.f, 1.f, 1.f}}});
        QVERIFY(c.as<LabelMap>()->surface->labelsMeet());
        const QImage image = drawLabelsGl(*scene.volume, c, view);
        QVERIFY(!image.isNull());
        image.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/labels-two-meet-gl.png"));
        const labels::test::MeetingLine line = labels::test::measureMeetingLine(image, *scene.volume, view, axis, rho);
        QCOMPARE(line.rays, 360);
        qInfo("GL: labels meeting on a circle of radius %.1f voxels: max deviation %.3f voxel, rms %.3f, roughness %.3f", rho, line.maxDeviation,
              line.rmsDeviation, line.roughness);
        QVERIFY2(line.maxDeviation < 0.5, qPrintable(QString::number(line.maxDeviation)));
        QVERIFY2(line.roughness < 0.15, qPrintable(QString::number(line.roughness)));
        RenderOptions o;
        o.size = image.size();
        o.background = Qt::black;
        o.shading = false;
        o.stepVoxels = 0.25f;
        const double p = psnr(image, renderVolume(*scene.volume, c, view, o));
        qInfo("GL vs CPU where labels meet: PSNR %.1f dB", p);
        QVERIFY(p > 35.0);
        // The cylinder's colour through a TF over the value (which rises along x): the value packed
        // beside the rows where they meet (LABEL_VALUE_PACKED), against the CPU reference.
        LabelMap ramp = *c.as<LabelMap>();
        for (int e = 0; e < 256; ++e) ramp.rows[std::size_t(1 * 256 + e)] = {1.f - float(e) / 255.f, float(e) / 255.f, 0.f, 1.f};
        const Classification withTf(ramp);
        const QImage tfImage = drawLabelsGl(*scene.volume, withTf, view);
        QVERIFY(!tfImage.isNull());
        const double q = psnr(tfImage, renderVolume(*scene.volume, withTf, view, o));
        qInfo("GL vs CPU where labels meet, one through a TF: PSNR %.1f dB", q);
        QVERIFY(q > 35.0);
        QVERIFY(psnr(tfImage, image) < 30.0);  // the TF shows
    }

    // Visibility histograms (issue 26): the GL ray caster's atomics against the CPU reference, on
    // the sample and ch2, for a 1D table (full pre-integration, the view's default), a 2D table and
    // per-voxel colours. Each sums to its own image's accumulated opacity, the GL total is the CPU's
    // within 1 %, and the bins agree (L1 distance of the shares).
    void visibilityAgreesWithTheCpuReference_data() {
        QTest::addColumn<QString>("volume");
        QTest::addColumn<QString>("kind");
        for (const char* volume : {"sample", "ch2"})
            for (const char* kind : {"1D", "2D", "voxel colours"})
                QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(volume, kind))) << volume << kind;
    }

    void visibilityAgreesWithTheCpuReference() {
        QFETCH(QString, volume);
        QFETCH(QString, kind);
        const auto& v = volume == QLatin1String("sample") ? m_sample : m_ch2;
        if (!v) QSKIP("ch2 is not installed");
        std::optional<Classification> c;
        gl::RenderSettings s;
        if (kind == QLatin1String("1D")) {
            c = TransferFunction1D::defaultFor(v->primary(), v->modality).classification({*v, nullptr});
        } else if (kind == QLatin1String("2D")) {
            s.preIntegration = PreIntegrationMode::Post;
            c = Classification(surfaceTable(*v, false));
        } else {
            s.preIntegration = PreIntegrationMode::Post;
            VoxelColours colours;
            auto rgba = std::make_shared<std::vector<std::array<std::uint8_t, 4>>>(v->voxelCount());
            for (std::size_t i = 0; i < rgba->size(); ++i) {
                const double value = (v->primary().value(i) - v->primary().range().min) / v->primary().range().span();
                (*rgba)[i] = {200, 90, 60, std::uint8_t(value > 0.45 ? 40 : 0)};
            }
            colours.rgba = rgba;
            c = Classification(colours);
        }
        ViewState view;
        view.camera.zoom = 1.4f;
        view.camera.azimuth = 30.f;
        const QSize size(128, 128);
        QVERIFY(m_gl.begin(size));
        m_gl.renderer().uploadVolume(*v);
        m_gl.renderer().uploadClassification(*v, *c);
        m_gl.end();
        const VisibilityHistogram gl = m_gl.measureVisibility(size, view, s);
        if (gl.isEmpty()) QSKIP("this OpenGL has no shader storage buffers (4.3)");
        const VisibilityHistogram cpu = measureVisibility(*v, *c, view, gl::referenceOptions(s, size));
        QCOMPARE(gl.bins.size(), cpu.bins.size());
        QCOMPARE(gl.pixels, size);
        QVERIFY(cpu.accumulatedAlpha > 0.05 * size.width() * size.height());  // something to see
        const double glTotal = gl.total(), cpuTotal = cpu.total();
        // The bins: the L1 distance of the shares (reported), and the largest gap between the two
        // cumulative shares along x (bounded): GL filters a field's own 8-bit texels (ch2) in 8-bit
        // fixed point, which moves samples into neighbouring bins (measured on llvmpipe, ch2: L1
        // 0.03 and gap 0.010 for the 1D table; 0.08 and 0.031 for per-voxel colours, whose sharp
        // threshold gathers samples where the rounding moves them; the sample: below 0.001) but
        // not along the axis: a mapping off by a tenth of the range gives gaps above 0.3.
        const std::vector<double> pg = gl.profile(), pc = cpu.profile();
        double l1 = 0.0, ks = 0.0, cg = 0.0, cc = 0.0;
        for (std::size_t i = 0; i < gl.bins.size(); ++i) l1 += std::abs(gl.bins[i] / glTotal - cpu.bins[i] / cpuTotal);
        for (std::size_t i = 0; i < pg.size(); ++i) {
            cg += pg[i] / glTotal;
            cc += pc[i] / cpuTotal;
            ks = std::max(ks, std::abs(cg - cc));
        }
        qInfo("visibility: GL total %.2f (its pixels' opacity %.2f), CPU %.2f (%.2f); shares L1 %.4f, cumulative gap %.4f", glTotal,
              gl.accumulatedAlpha, cpuTotal, cpu.accumulatedAlpha, l1, ks);
        QVERIFY(std::abs(cpuTotal - cpu.accumulatedAlpha) <= 1e-6 * cpu.accumulatedAlpha);
        QVERIFY(std::abs(glTotal - gl.accumulatedAlpha) <= 0.01 * gl.accumulatedAlpha);
        QVERIFY2(std::abs(glTotal - cpuTotal) <= 0.01 * cpuTotal, qPrintable(QStringLiteral("GL %1 CPU %2").arg(glTotal).arg(cpuTotal)));
        QVERIFY2(ks <= 0.04, qPrintable(QStringLiteral("L1 %1, cumulative gap %2").arg(l1).arg(ks)));
    }

    void aClassificationThatDoesNotFitIsRefusedWithTheReason() {
        Table2D t;  // a 2D table whose table is missing
        t.width = t.height = 8;
        QVERIFY(m_gl.begin(QSize(32, 32)));
        m_gl.renderer().uploadVolume(*m_sample);
        m_gl.renderer().uploadClassification(*m_sample, Classification(t));
        QVERIFY(!m_gl.renderer().canDraw());
        QVERIFY2(m_gl.renderer().drawError().contains(QStringLiteral("8 x 8")), qPrintable(m_gl.renderer().drawError()));
        m_gl.renderer().uploadClassification(*m_sample, Classification::refused(QStringLiteral("not computed yet")));
        QVERIFY(!m_gl.renderer().canDraw());
        QCOMPARE(m_gl.renderer().drawError(), QStringLiteral("not computed yet"));
        m_gl.end();
    }

    void emptySpaceSkippingChangesNothing() {
        // Blocks the TF leaves transparent are crossed in one step, on the same sample lattice.
        for (const auto& v : {m_sample, m_ch2}) {
            if (!v) continue;
            const TransferFunction1D tf = TransferFunction1D::defaultFor(v->primary(), v->modality);
            gl::RenderSettings s;
            s.emptySpaceSkipping = false;
            const QImage plain = renderGl(*v, tf, ViewState{}, s, QSize(160, 160));
            s.emptySpaceSkipping = true;
            const QImage skipping = renderGl(*v, tf, ViewState{}, s, QSize(160, 160));
            qInfo("skipping on vs off: PSNR %.1f dB", psnr(plain, skipping));
            QVERIFY(psnr(plain, skipping) >= 50.0);
        }
    }

    void raysSkipEmptyBlocksAndStopWhenOpaque() {
        // The samples each ray classified (RenderSettings::countSamples), summed over the image.
        auto samples = [&](const TransferFunction& tf, bool skipping) {
            gl::RenderSettings s;
            s.shading = false;
            s.emptySpaceSkipping = skipping;
            s.countSamples = true;
            return sampleTotal(renderGl(*m_sample, tf, ViewState{}, s, QSize(128, 128)));
        };
        // Skipping: the CT default leaves air and fat transparent, so whole blocks are crossed.
        const TransferFunction1D ct = TransferFunction1D::defaultFor(m_sample->primary(), m_sample->modality);
        const qint64 all = samples(ct, false), skipped = samples(ct, true);
        qInfo("samples classified: %lld without skipping, %lld with", all, skipped);
        QVERIFY(all > 0);
        QVERIFY2(skipped < all * 7 / 10, "skipping took almost no samples away");
        // Early termination: opaque everywhere, each ray stops after its first few samples; the
        // same volume nearly transparent everywhere (never opaque, nothing to skip) walks to the end.
        const ValueRange r = m_sample->primary().range();
        TransferFunction1D opaque(r), faint(r);
        opaque.setPoints({{r.min, {1, 1, 1, 1}}, {r.max, {1, 1, 1, 1}}});
        faint.setPoints({{r.min, {1, 1, 1, 0.0005f}}, {r.max, {1, 1, 1, 0.0005f}}});
        const qint64 stopped = samples(opaque, false), walked = samples(faint, false);
        qInfo("samples classified: %lld opaque (rays stop), %lld faint (rays walk through)", stopped, walked);
        QVERIFY(walked > 0);
        QVERIFY2(stopped < walked / 10, "rays did not stop when the colour was opaque");
    }

    void raysJumpRunsOfEmptyBlocks() {
        // A small opaque ball in a large empty box, seen from a corner: the distance map lets a
        // ray in the empty space jump all the blocks it knows to be empty at once, so rays cross
        // the box in a few samples, and the image is the one without skipping. Measured: 1/24 of
        // the samples; with the distances capped at 1 (a skip block by block) it was 1/2.2.
        const auto box = ballVolume(128, {70.5, 60.5, 64.5}, 12.0);
        const TransferFunction1D tf = ballTf({1.f, 0.8f, 0.6f, 0.9f});
        ViewState view;
        view.camera.azimuth = 35.f;
        view.camera.elevation = 25.f;
        auto draw = [&](bool skipping, bool count) {
            gl::RenderSettings s;
            s.shading = false;
            s.emptySpaceSkipping = skipping;
            s.countSamples = count;
            return renderGl(*box, tf, view, s, QSize(128, 128));
        };
        const qint64 all = sampleTotal(draw(false, true)), skipped = sampleTotal(draw(true, true));
        qInfo("samples classified: %lld without skipping, %lld with", all, skipped);
        QVERIFY(all > 0);
        QVERIFY2(skipped * 12 < all, "rays did not jump runs of empty blocks");
        const double db = psnr(draw(false, false), draw(true, false));
        qInfo("skipping on vs off: PSNR %.1f dB", db);
        QVERIFY(db >= 50.0);
        // TF edits on the uploaded volume, as the view makes them: the distance map is kept while
        // the occupancy stays the same (a colour edit) and rebuilt when it changes (the empty
        // space made faintly visible: nothing left to skip; then back to the ball's TF).
        const QSize size(128, 128);
        QVERIFY(m_gl.begin(size));
        m_gl.renderer().uploadVolume(*box);
        m_gl.end();
        auto edit = [&](const TransferFunction1D& next, bool skipping) {
            m_gl.renderer().uploadClassification(*box, next.classification({*box, nullptr}));
            gl::RenderSettings s;
            s.shading = false;
            s.emptySpaceSkipping = skipping;
            s.countSamples = true;
            return sampleTotal(m_gl.render(size, view, s));
        };
        QCOMPARE(edit(tf, true), skipped);
        const TransferFunction1D recoloured = ballTf({0.2f, 0.5f, 1.f, 0.9f});
        QCOMPARE(edit(recoloured, true), skipped);
        TransferFunction1D faint = tf;
        faint.setPoints({{0, {1.f, 1.f, 1.f, 0.002f}}, {1000, {1.f, 0.8f, 0.6f, 0.9f}}});
        QCOMPARE(edit(faint, true), edit(faint, false));
        QCOMPARE(edit(tf, true), skipped);
    }

    void jitterIsUnbiased() {
        // A ball of faint, constant material at 4-voxel steps against a 0.25-voxel reference.
        // With a fixed start, the number of samples on a chord steps as the chord's length
        // varies across the image: rings, the same error over whole bands of pixels. A jittered
        // start (uniform over one step) makes the expected sample count equal the chord over the
        // step, so averaging over pixel blocks (each pixel has its own offset) approximates that
        // expectation and comes back to the reference. A start that is not uniform over the step
        // (offsets clustered, or part of the first step skipped) moves every block the same way.
        const auto ball = ballVolume(64, {31.5, 31.5, 31.5}, 29.0);
        const TransferFunction1D tf = ballTf({1.f, 1.f, 1.f, 0.015f});
        ViewState view;
        view.camera.zoom = 1.3f;
        const QSize size(192, 192);
        gl::RenderSettings ref;
        ref.shading = false;
        ref.preIntegration = PreIntegrationMode::Post;
        ref.stepVoxels = 0.25f;
        gl::RenderSettings coarse = ref;
        coarse.stepVoxels = 4.0f;
        const QImage reference = renderGl(*ball, tf, view, ref, size);
        const QImage plain = renderGl(*ball, tf, view, coarse, size);
        coarse.jitter = true;
        const QImage jittered = renderGl(*ball, tf, view, coarse, size);
        reference.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/renderer-jitter-reference.png"));
        plain.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/renderer-jitter-plain.png"));
        jittered.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/renderer-jitter-jittered.png"));
        const BlockBias p = blockBias(plain, reference, 8), j = blockBias(jittered, reference, 8);
        qInfo(
            "against the 0.25-voxel reference: per-pixel RMS %.2f plain, %.2f jittered; "
            "8x8 block means RMS %.2f plain, %.2f jittered; mean signed %.3f plain, %.3f jittered",
            rmsDifference(plain, reference), rmsDifference(jittered, reference), p.blockRms, j.blockRms, p.meanSigned, j.meanSigned);
        QVERIFY(psnr(plain, jittered) < 99.0);  // it is applied
        QVERIFY2(std::abs(j.meanSigned) < kJitterMeanBound, "the jittered image is biased over the whole frame");
        QVERIFY2(j.blockRms < kJitterBlockBound, "the jittered block means stray from the reference");
        QVERIFY2(j.blockRms < p.blockRms, "jitter did not bring the block means closer than a fixed start");
    }

    void preIntegrationBeatsPostClassificationAtFewSlices() {
        // A high-frequency TF at 4-voxel steps against a 0.25-voxel reference: pre-integrated
        // slabs catch the spikes the post-classified samples step over. Both back-ends.
        const TransferFunction1D tf = spikyTf(m_sample->primary().range());
        ViewState view;
        view.camera.zoom = 1.6f;
        const QSize size(160, 160);
        gl::RenderSettings ref;
        ref.shading = false;
        ref.stepVoxels = 0.25f;
        ref.preIntegration = PreIntegrationMode::Full;
        const QImage reference = renderGl(*m_sample, tf, view, ref, size);
        reference.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/renderer-spiky-reference.png"));
        for (Backend backend : {Backend::RayCast, Backend::Slicer}) {
            double error[3];
            for (PreIntegrationMode mode : {PreIntegrationMode::Post, PreIntegrationMode::Simplified, PreIntegrationMode::Full}) {
                gl::RenderSettings s = ref;
                s.backend = backend;
                s.stepVoxels = 4.f;
                s.preIntegration = mode;
                const QImage image = renderGl(*m_sample, tf, view, s, size);
                error[int(mode)] = rmsDifference(image, reference);
                image.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/renderer-spiky-%1-%2.png").arg(gl::backendName(backend)).arg(int(mode)));
            }
            qInfo("%s at 4-voxel steps, RMS vs reference: post %.1f, simplified %.1f, full %.1f", qPrintable(gl::backendName(backend)), error[0],
                  error[1], error[2]);
            QVERIFY(error[2] < 0.6 * error[0]);
            QVERIFY(error[1] < 0.6 * error[0]);
        }
    }

    void clippedVoxelsContributeNothing() {
        // Scrambling every voxel on the removed side changes nothing in the image.
        auto scrambled = std::make_shared<Volume>(m_sample->dimensions());
        scrambled->setSpacing(m_sample->spacing());
        auto& field = scrambled->addField(QStringLiteral("hu"), m_sample->primary().type());
        std::memcpy(field.data(), m_sample->primary().data(), m_sample->primary().byteSize());
        ClippingPlane clip;
        clip.enabled = true;
        clip.normal = QVector3D(1, 0, 0);
        clip.offset = 0.f;
        const VolumeFrame frame(*m_sample);
        const auto& d = m_sample->dimensions();
        const auto& sp = m_sample->spacing();
        std::mt19937 rng(3);
        const double lo = m_sample->primary().range().min, hi = m_sample->primary().range().max;
        std::uniform_real_distribution<double> value(lo, hi);
        auto* data = field.as<std::int16_t>();
        QCOMPARE(field.type(), ScalarType::Int16);
        for (int z = 0; z < d[2]; ++z)
            for (int y = 0; y < d[1]; ++y)
                for (int x = 0; x < d[0]; ++x) {
                    // Two voxels clear of the plane: trilinear samples near it read both sides.
                    const float px = float((x + 0.5) * sp[0]) - frame.halfExtent.x();
                    if (px > 2.f * float(sp[0])) data[scrambled->index(x, y, z)] = std::int16_t(value(rng));
                }
        // Keep the range (the TF maps over it): the corners carry the original extremes.
        data[0] = std::int16_t(lo);
        data[1] = std::int16_t(hi);
        const TransferFunction1D tf = TransferFunction1D::defaultFor(m_sample->primary(), m_sample->modality);
        ViewState view;
        view.clip() = clip;
        for (Backend backend : {Backend::RayCast, Backend::Slicer}) {
            gl::RenderSettings s;
            s.backend = backend;
            s.shading = false;
            const QImage original = renderGl(*m_sample, tf, view, s, QSize(160, 160));
            const QImage changed = renderGl(*scrambled, tf, view, s, QSize(160, 160));
            qInfo("%s: clipped original vs scrambled removed side: PSNR %.1f dB", qPrintable(gl::backendName(backend)), psnr(original, changed));
            QVERIFY(psnr(original, changed) >= 40.0);
            view.clip().enabled = false;
            const QImage unclipped = renderGl(*scrambled, tf, view, s, QSize(160, 160));
            view.clip().enabled = true;
            QVERIFY(psnr(unclipped, changed) < 30.0);  // without the plane the scrambled half shows
        }
    }

    void volumesOverTheGpuLimitsAreDownsampledWithANotice() {
        qputenv("TFD_GL_MAX_TEXTURE_SIZE", "32");
        gl::OffscreenRenderer small;
        QVERIFY(small.initialize());
        qunsetenv("TFD_GL_MAX_TEXTURE_SIZE");
        const TransferFunction1D tf = TransferFunction1D::defaultFor(m_sample->primary(), m_sample->modality);
        QVERIFY(small.begin(QSize(160, 160)));
        small.renderer().uploadVolume(*m_sample);
        small.renderer().uploadClassification(*m_sample, tf.classification({*m_sample, nullptr}));
        const QString notice = small.renderer().notice();
        small.renderer().draw(QSize(160, 160), ViewState{}, gl::RenderSettings{});
        const QImage image = small.image();
        small.end();
        qInfo("%s", qPrintable(notice));
        QVERIFY(notice.contains(QLatin1String("downsampled to 32 x 32 x 32")));
        // Still the same picture, at half the resolution.
        const QImage cpu = renderVolume(*m_sample, tf, ViewState{}, gl::referenceOptions(gl::RenderSettings{}, QSize(160, 160)));
        qInfo("downsampled GL vs full CPU: PSNR %.1f dB", psnr(image, cpu));
        QVERIFY(psnr(image, cpu) >= 20.0);
        // A volume within the limits has no notice.
        QVERIFY(m_gl.begin(QSize(16, 16)));
        m_gl.renderer().uploadVolume(*m_sample);
        QVERIFY(m_gl.renderer().notice().isEmpty());
        m_gl.end();
    }
};

int main(int argc, char** argv) {
    QGuiApplication app(argc, argv);
    TestRenderer test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_renderer.moc"
