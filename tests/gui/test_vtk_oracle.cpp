// An independent oracle for the renderer (issue 17): our CPU reference renderer against VTK's CPU
// fixed-point ray-cast mapper (bench/vtk_render.py, with the VTK Python module Debian gives: 9.1
// from python3-vtk9, or 9.2 from python3-paraview; the two packages conflict) on the same volume, TF,
// image size, sample distance, opacity unit and camera, post-classified as VTK is. Our GL paths
// are tested against our CPU renderer elsewhere; this catches a modelling error all of ours would
// share (opacity correction, the camera, where voxel centres sit, the TF's data units). The bar is
// the PSNR measured here, with the same comparison ten degrees off as the negative control.
#include "ImageCompare.h"
#include "TestData.h"
#include "tfd/CpuRenderer.h"
#include "tfd/SamplePhantom.h"
#include "tfd/TfFormats.h"
#include "tfd/TransferFunction1D.h"
#include "tfd/VolumeIO.h"

#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace tfd;

namespace {

// Measured on the 2-core Intel Xeon VM, VTK 9.2 (python3-paraview) under Xvfb, the sample at 96^3, 256 x 256, step
// 0.5, unshaded, bench/render_scene.pv.json: ours against VTK 45.0 dB; the same with the camera 30
// degrees off 28.9 dB, and with the TF 60 HU off 33.7 dB. The bar sits between.
constexpr double kOursVsVtkDb = 41.0;
constexpr double kWrongDb = 37.0;

const QString kScript = QStringLiteral(TFD_SOURCE_DIR "/bench/vtk_render.py");
const QString kTf = QStringLiteral(TFD_SOURCE_DIR "/bench/render_scene.pv.json");

bool haveVtk() {
    QProcess p;
    p.start(QStringLiteral("/usr/bin/python3"), {QStringLiteral("-c"), QStringLiteral("import vtk")});
    return p.waitForFinished(60000) && p.exitCode() == 0;
}

QImage ours(const Volume& volume, const TransferFunction& tf, float azimuth) {
    ViewState view;
    view.camera.azimuth = azimuth;
    view.camera.elevation = 0.f;
    RenderOptions options;
    options.size = QSize(256, 256);
    options.stepVoxels = 0.5f;
    options.preIntegrated = false;  // post-classified, as VTK's mappers are
    return renderVolume(volume, tf, view, options);
}

// VTK's GPU mapper (it has every blend mode) on `mha` with `tf`, 256 x 256, straight on.
QImage vtkImage(const QString& mha, const QString& tf, const QString& blend, const QString& step, const QString& png, QString* log) {
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(QStringLiteral("/usr/bin/python3"),
            {kScript, QStringLiteral("--volume"), mha, QStringLiteral("--tf"), tf, QStringLiteral("--size"), QStringLiteral("256"),
             QStringLiteral("--frames"), QStringLiteral("1"), QStringLiteral("--azimuth"), QStringLiteral("0"), QStringLiteral("--mapper"),
             QStringLiteral("gpu"), QStringLiteral("--blend"), blend, QStringLiteral("--step"), step, QStringLiteral("--save"), png});
    if (!p.waitForFinished(300000) || p.exitCode() != 0) {
        *log = QString::fromUtf8(p.readAll());
        return {};
    }
    return QImage(png).convertToFormat(QImage::Format_RGB32);
}

}  // namespace

class TestVtkOracle : public QObject {
    Q_OBJECT
private slots:
    void cpuReferenceAgreesWithVtkFixedPoint() {
        if (!haveVtk())
            QFAIL(
                "no VTK Python module (python3-paraview or python3-vtk9): the comparison with VTK's CPU mapper is not run "
                "(scripts/deps --test installs python3-paraview)");
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QFAIL("VTK's render window needs X: run under xvfb-run");
        QTemporaryDir dir;
        auto volume = SamplePhantom::create(96);
        const QString mha = dir.filePath(QStringLiteral("phantom.mha"));
        QString error;
        QVERIFY2(VolumeIO::write(*volume, mha, &error), qPrintable(error));
        auto tf = TfFormats::read(kTf, TfReadOptions{volume->primary().range(), {}}, &error);
        QVERIFY2(tf, qPrintable(error));
        const QString vtkPng = dir.filePath(QStringLiteral("vtk.png"));
        QProcess p;
        p.setProcessChannelMode(QProcess::MergedChannels);
        p.start(QStringLiteral("/usr/bin/python3"),
                {kScript, QStringLiteral("--volume"), mha, QStringLiteral("--tf"), kTf, QStringLiteral("--size"), QStringLiteral("256"),
                 QStringLiteral("--frames"), QStringLiteral("1"), QStringLiteral("--azimuth"), QStringLiteral("0"), QStringLiteral("--mapper"),
                 QStringLiteral("cpu"), QStringLiteral("--save"), vtkPng});
        QVERIFY(p.waitForFinished(300000));
        QVERIFY2(p.exitCode() == 0, p.readAll().constData());
        const QImage theirs = QImage(vtkPng).convertToFormat(QImage::Format_RGB32);
        const QImage right = ours(*volume, *tf, 0.f).convertToFormat(QImage::Format_RGB32);
        const QImage turned = ours(*volume, *tf, 30.f).convertToFormat(QImage::Format_RGB32);
        // The TF 60 HU off: what a data-unit error (a rescale slope or intercept) would look like.
        auto shifted = std::unique_ptr<TransferFunction1D>(static_cast<TransferFunction1D*>(tf->clone().release()));
        auto pts = shifted->points();
        for (auto& pt : pts) pt.value += 60.0;
        shifted->setPoints(pts);
        const QImage offUnits = ours(*volume, *shifted, 0.f).convertToFormat(QImage::Format_RGB32);
        QCOMPARE(theirs.size(), right.size());
        QVERIFY(test::pixelsShowingVolume(theirs) > 3000);
        const double agree = test::psnr(right, theirs), off = test::psnr(turned, theirs), units = test::psnr(offUnits, theirs);
        qInfo("PSNR against VTK's fixed-point mapper: %.1f dB (30 degrees off: %.1f dB; the TF 60 HU off: %.1f dB)", agree, off, units);
        right.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/oracle-ours.png"));
        theirs.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/oracle-vtk.png"));
        QVERIFY(agree >= kOursVsVtkDb);
        QVERIFY(off < kWrongDb);
        QVERIFY(units < kWrongDb);
    }

    // MIP and MinIP (issue 25): our CPU reference against VTK's GPU mapper's blend modes, step
    // 0.25, on ch2 and the Philips CT, with the TFs the benchmarks use. Measured on the 2-core
    // AMD EPYC VM, VTK 9.2 (python3-paraview): ch2 MIP 40.8 dB (whole image), MinIP identical
    // (both transparent air); the CT's MIP 56.0 dB in the central band of rows and 31.2 dB over
    // the whole image: the rest is the top and bottom half-voxel shell, which our box includes
    // (voxel edges, as GL textures are) and VTK's does not (voxel centres), 2.5 mm at the CT's 5 mm
    // slices. The negative control: our composite against VTK's MIP, 16-17 dB. VTK's average
    // blend is left out: it draws the average with full opacity, ours with the TF's opacity for it
    // (as MIP does), so they differ by definition (24-25 dB).
    void projectionsAgreeWithVtksBlendModes() {
        if (!haveVtk()) QFAIL("no VTK Python module (python3-paraview or python3-vtk9): scripts/deps --test installs python3-paraview");
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QFAIL("VTK's render window needs X: run under xvfb-run");
        QTemporaryDir dir;
        QString error;
        struct Case {
            QString name, source, tf;
            bool band;  // compare the central band of rows only (the CT's thick slices)
        };
        const Case cases[] = {{QStringLiteral("ch2"), test::ch2Path(), QStringLiteral(TFD_SOURCE_DIR "/bench/render_ch2.pv.json"), false},
                              {QStringLiteral("ct"), test::philipsCtFolder(), QStringLiteral(TFD_SOURCE_DIR "/bench/render_ct.pv.json"), true}};
        for (const Case& c : cases) {
            NullJobControl control;
            auto volume = VolumeIO::open(c.source, control, &error);
            QVERIFY2(volume, qPrintable(error));
            const QString mha = dir.filePath(c.name + QStringLiteral(".mha"));
            QVERIFY2(VolumeIO::write(*volume, mha, &error), qPrintable(error));
            auto tf = TfFormats::read(c.tf, TfReadOptions{volume->primary().range(), {}}, &error);
            QVERIFY2(tf, qPrintable(error));
            ViewState view;
            view.camera.azimuth = 0.f;
            view.camera.elevation = 0.f;
            RenderOptions options;
            options.size = QSize(256, 256);
            options.stepVoxels = 0.25f;
            auto band = [&](const QImage& image) { return c.band ? image.copy(0, 90, 256, 76) : image; };
            const QImage composite = renderVolume(*volume, *tf, view, options);
            for (BlendMode mode : {BlendMode::Maximum, BlendMode::Minimum}) {
                options.blend = mode;
                const QImage theirs = vtkImage(mha, c.tf, blendModeName(mode), QStringLiteral("0.25"),
                                               dir.filePath(c.name + blendModeName(mode) + QStringLiteral(".png")), &error);
                QVERIFY2(!theirs.isNull(), qPrintable(error));
                const QImage mine = renderVolume(*volume, *tf, view, options).convertToFormat(QImage::Format_RGB32);
                const double agree = test::psnr(band(mine), band(theirs));
                qInfo("%s %s against VTK's GPU mapper: %.1f dB%s", qPrintable(c.name), qPrintable(blendModeName(mode)), agree,
                      c.band ? " (central rows)" : "");
                QVERIFY2(agree >= 40.0, qPrintable(QString::number(agree)));
                if (mode == BlendMode::Maximum) {
                    QVERIFY(test::pixelsShowingVolume(theirs) > 3000);
                    const double negative = test::psnr(band(composite.convertToFormat(QImage::Format_RGB32)), band(theirs));
                    qInfo("  negative control, our composite against VTK's MIP: %.1f dB", negative);
                    QVERIFY(negative < 25.0);
                }
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestVtkOracle)
#include "test_vtk_oracle.moc"
