// The tf2d kind through every renderer: the GL ray caster and slicer against the CPU reference,
// shaded and unshaded, with and without a clipping plane, on the built-in sample and a real MRI
// (mricron's ch2 template). Also: empty-space skipping over the 2D table changes nothing.

#include "ImageCompare.h"
#include "TransferFunction2D.h"
#include "render/OffscreenRenderer.h"

#include "tfd/CpuRenderer.h"
#include "tfd/DerivedData.h"
#include "tfd/VolumeIO.h"

#include "TestData.h"

#include <QFile>
#include <QGuiApplication>
#include <QTest>

using namespace tfd;
using namespace tfd::tf2d;
using tfd::gl::Backend;
using tfd::test::psnr;

namespace {

std::shared_ptr<const Volume> load(const QString& source) {
    NullJobControl control;
    QString error;
    auto volume = VolumeIO::open(source, control, &error);
    if (!volume) qWarning("%s: %s", qPrintable(source), qPrintable(error));
    return std::shared_ptr<const Volume>(std::move(volume));
}

// One widget of each shape, placed by the volume's value range and its gradient axis: a triangle
// over the upper values' boundary, a rectangle over the middle at low gradient, and a turned
// Gaussian between them.
TransferFunction2D threeWidgets(const Volume& v, const DerivedData& store) {
    TransferFunction2D tf;
    const ValueRange x = v.primary().range();
    const ValueRange g = *tf.rangeOf(tf.y(), v, &store);
    Widget triangle;
    triangle.shape = Widget::Shape::Triangle;
    triangle.centreX = x.min + 0.7 * x.span();
    triangle.halfWidth = 0.25 * x.span();
    triangle.y0 = 0, triangle.y1 = 0.8 * g.max;
    triangle.colour = {1.f, 0.9f, 0.7f, 0.5f};
    triangle.falloff = 0.5f;
    Widget rectangle;
    rectangle.shape = Widget::Shape::Rectangle;
    rectangle.x0 = x.min + 0.35 * x.span(), rectangle.x1 = x.min + 0.55 * x.span();
    rectangle.y0 = 0, rectangle.y1 = 0.3 * g.max;
    rectangle.colour = {0.9f, 0.3f, 0.2f, 0.15f};
    rectangle.falloff = 0.3f;
    Widget gaussian;
    gaussian.shape = Widget::Shape::Gaussian;
    gaussian.centreX = x.min + 0.5 * x.span(), gaussian.centreY = 0.4 * g.max;
    gaussian.sigmaX = 0.08 * x.span(), gaussian.sigmaY = 0.15 * g.max;
    gaussian.angleDegrees = 30;
    gaussian.colour = {0.3f, 0.6f, 1.f, 0.4f};
    tf.setWidgets({triangle, rectangle, gaussian});
    return tf;
}

}  // namespace

class TestTf2dRender : public QObject {
    Q_OBJECT
    gl::OffscreenRenderer m_gl;

    QImage renderGl(const Volume& volume, const Classification& c, const ViewState& view, const gl::RenderSettings& s, QSize size) {
        QImage image = m_gl.render(volume, c, view, s, size);
        if (!m_gl.renderer().drawError().isEmpty()) qWarning("%s", qPrintable(m_gl.renderer().drawError()));
        return image;
    }

private slots:
    void initTestCase() {
        QString error;
        QVERIFY2(m_gl.initialize(&error), qPrintable(error));
    }

    void glAgreesWithTheCpuReference_data() {
        QTest::addColumn<QString>("volume");
        QTest::addColumn<int>("backend");
        QTest::addColumn<bool>("shading");
        QTest::addColumn<bool>("clipped");
        for (const char* volume : {"sample", "ch2"})
            for (Backend backend : {Backend::RayCast, Backend::Slicer})
                for (bool shading : {false, true})
                    for (bool clipped : {false, true})
                        QTest::newRow(qPrintable(
                            QStringLiteral("%1 %2 %3%4")
                                .arg(QLatin1String(volume), gl::backendName(backend), shading ? "shaded" : "unshaded", clipped ? " clipped" : "")))
                            << QString::fromLatin1(volume) << int(backend) << shading << clipped;
    }

    void glAgreesWithTheCpuReference() {
        QFETCH(QString, volume);
        QFETCH(int, backend);
        QFETCH(bool, shading);
        QFETCH(bool, clipped);
        const auto v = load(volume == QLatin1String("sample") ? VolumeIO::sampleSource() : test::ch2Path());
        QVERIFY(v);
        DerivedData store;
        store.reset(v);
        TransferFunction2D tf = threeWidgets(*v, DerivedData{});  // ranges before prepare: none yet
        QVERIFY(!tf.classification({*v, &store}).isDrawable());
        tf.prepare({v, &store, nullptr});
        tf = threeWidgets(*v, store);
        const Classification c = tf.classification({*v, &store});
        QVERIFY2(c.isDrawable(), qPrintable(c.refusal()));
        ViewState view;
        view.camera.zoom = 1.4f;
        view.camera.azimuth = 30;
        if (clipped) {
            view.clip().enabled = true;
            view.clip().normal = QVector3D(0.3f, 0.f, 1.f).normalized();
            view.clip().offset = 0.f;
        }
        gl::RenderSettings s;
        s.backend = Backend(backend);
        s.shading = shading;
        s.preIntegration = gl::PreIntegrationMode::Post;  // a 2D table is post-classified
        const QSize size(160, 160);
        const QImage gl = renderGl(*v, c, view, s, size);
        const QImage cpu = renderVolume(*v, c, view, gl::referenceOptions(s, size));
        QVERIFY(!gl.isNull() && !cpu.isNull());
        QVERIFY(tfd::test::pixelsShowingVolume(gl) > size.width() * size.height() / 12);
        const double db = psnr(gl, cpu);
        qInfo("GL vs CPU PSNR %.1f dB", db);
        if (QTest::currentDataTag() == QByteArray("ch2 raycast shaded")) {
            gl.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/tf2d-ch2-gl.png"));
            cpu.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/tf2d-ch2-cpu.png"));
        }
        QVERIFY2(db >= 30.0, qPrintable(QString::number(db)));
    }

    void emptySpaceSkippingOverTheTableChangesNothing() {
        const auto v = load(test::ch2Path());
        QVERIFY(v);
        DerivedData store;
        store.reset(v);
        TransferFunction2D tf;
        tf.prepare({v, &store, nullptr});
        tf = threeWidgets(*v, store);
        const Classification c = tf.classification({*v, &store});
        gl::RenderSettings s;
        s.preIntegration = gl::PreIntegrationMode::Post;
        s.emptySpaceSkipping = false;
        const QImage plain = renderGl(*v, c, ViewState{}, s, QSize(160, 160));
        s.emptySpaceSkipping = true;
        const QImage skipping = renderGl(*v, c, ViewState{}, s, QSize(160, 160));
        qInfo("skipping on vs off: PSNR %.1f dB", psnr(plain, skipping));
        QVERIFY(psnr(plain, skipping) >= 50.0);
    }
};

int main(int argc, char** argv) {
    QGuiApplication app(argc, argv);
    TestTf2dRender test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_tf2d_render.moc"
