// The Rendering dock and the 3D view's navigation, driven with real mouse and key events: the
// trackball turns the camera, a pause in the drag draws the full-quality frame, the dock's
// controls reach the renderer (back-end, classification, lighting), standard views look from the
// patient side, and the view's image follows each setting.

#include "ImageCompare.h"
#include "MainWindow.h"
#include "VolumeView.h"
#include "WindowTestSupport.h"

#include "tfd/CpuRenderer.h"
#include "tfd/Document.h"
#include "tfd/PluginInterface.h"
#include "tfd/TransferFunction1D.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

using namespace tfd;
using tfd::app::MainWindow;

namespace {
bool openSample(MainWindow& w) { return tfd::test::openAndWait(w, QStringLiteral("sample:64")); }

// The window at a size where the docks leave the 3D view room, shown, on the sample.
bool showSample(MainWindow& w, QSize size = QSize(1100, 800)) {
    w.resize(size);
    w.show();
    return QTest::qWaitForWindowExposed(&w) && openSample(w);
}
}  // namespace

class TestRenderPanel : public QObject {
    Q_OBJECT
private slots:
    void trackballTurnsTheCamera() {
        MainWindow w;
        QVERIFY(showSample(w, QSize(1100, 800)));
        auto* view = w.view();
        const Camera before = w.document().viewState().camera;
        const QPoint c = view->rect().center();
        QTest::mousePress(view, Qt::LeftButton, {}, c);
        for (int i = 1; i <= 10; ++i) QTest::mouseMove(view, c + QPoint(0, 6 * i));
        // A vertical drag turns about the view's x axis: the elevation changes, the azimuth stays.
        const Camera during = w.document().viewState().camera;
        QVERIFY(std::abs(during.elevation - before.elevation) > 20.f);
        QVERIFY(std::abs(during.azimuth - before.azimuth) < 1.f);
        QTest::mouseRelease(view, Qt::LeftButton, {}, c + QPoint(0, 60));
        // Home resets it (the View menu's shortcut).
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        view->setFocus();
        QTest::keyClick(view, Qt::Key_Home);
        QCOMPARE(w.document().viewState().camera, Camera{});
    }

    void ctrlShiftDragTurnsTheClippingPlane() {
        MainWindow w;
        QVERIFY(showSample(w, QSize(1100, 800)));
        auto* view = w.view();
        // From the front, the view's x axis is the volume's x (left): a vertical drag turns the
        // normal (z) about it by the drag's angle.
        Camera front;
        front.setStandardView(StandardView::Anterior, w.document().volume()->direction());
        w.document().setCamera(front);
        const QPoint c = view->rect().center();
        const auto mods = Qt::ControlModifier | Qt::ShiftModifier;
        QTest::mousePress(view, Qt::LeftButton, mods, c);
        for (int i = 1; i <= 12; ++i) {
            QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(0, 5 * i)), view->mapToGlobal(QPointF(c + QPoint(0, 5 * i))), Qt::NoButton,
                             Qt::LeftButton, mods);
            QApplication::sendEvent(view, &move);
        }
        QTest::mouseRelease(view, Qt::LeftButton, mods, c + QPoint(0, 60));
        const ClippingPlane clip = w.document().viewState().clip;
        QVERIFY(clip.enabled);
        // 60 pixels: 30 degrees.
        const float turned = qRadiansToDegrees(std::acos(std::clamp(QVector3D::dotProduct(clip.normal, ClippingPlane{}.normal), -1.f, 1.f)));
        qInfo("normal turned by %.1f degrees", turned);
        QVERIFY(std::abs(turned - 30.f) < 1.f);
        QVERIFY(std::abs(clip.normal.length() - 1.f) < 1e-4f);
        QVERIFY(std::abs(clip.normal.x()) < 1e-4f);
        // One undo step for the whole drag (the plane was switched on by it, in the same step or
        // the one before).
        w.document().undoStack()->undo();
        QVERIFY(!(w.document().viewState().clip.normal == clip.normal));
        // A large export through the offscreen framebuffer.
        const QImage big = view->renderImage(QSize(3840, 2160));
        QCOMPARE(big.size(), QSize(3840, 2160));
        QVERIFY(tfd::test::pixelsShowingVolume(big.scaled(384, 216)) > 2000);
    }

    void dockControlsReachTheRenderer() {
        MainWindow w;
        QVERIFY(showSample(w, QSize(1200, 800)));
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("dock_rendering"));
        QVERIFY(dock);
        dock->show();
        dock->raise();
        auto* view = w.view();
        QVERIFY(view->hasGL());
        const QImage start = view->renderImage(QSize(160, 120));

        auto* backend = dock->findChild<QComboBox*>(QStringLiteral("backend"));
        backend->setFocus();
        QTest::keyClick(backend, Qt::Key_Down);  // to the slicer
        QCOMPARE(view->settings().backend, gl::Backend::Slicer);
        const QImage sliced = view->renderImage(QSize(160, 120));
        QVERIFY(view->lastSliceCount() > 100);
        qInfo("slicer vs ray caster in the view: PSNR %.1f dB", tfd::test::psnr(sliced, start));
        QVERIFY(tfd::test::psnr(sliced, start) > 30.0);  // the same picture by another method
        QTest::keyClick(backend, Qt::Key_Up);
        QCOMPARE(view->settings().backend, gl::Backend::RayCast);

        auto* shading = dock->findChild<QCheckBox*>(QStringLiteral("shadingEnabled"));
        auto* specular = dock->findChild<QDoubleSpinBox*>(QStringLiteral("specular"));
        QVERIFY(shading->isChecked());
        for (int i = 0; i < 12; ++i) QTest::keyClick(specular, Qt::Key_Up);  // 0.3 + 12 * 0.05
        QCOMPARE(view->settings().lighting.specular, 0.9f);
        const QImage shiny = view->renderImage(QSize(160, 120));
        QVERIFY(tfd::test::psnr(shiny, start) < 60.0);
        QTest::mouseClick(shading, Qt::LeftButton, {}, QPoint(8, shading->height() / 2));
        QVERIFY(!view->shading());
        QVERIFY(!specular->isEnabled());

        auto* pre = dock->findChild<QComboBox*>(QStringLiteral("preIntegration"));
        pre->setCurrentIndex(pre->findData(int(gl::PreIntegrationMode::Post)));
        QVERIFY(!view->preIntegration());

        // A maximum intensity projection from the dock: one value per ray, so no shading and no
        // classification between samples; the picture changes, and composite brings it back.
        auto* blend = dock->findChild<QComboBox*>(QStringLiteral("blendMode"));
        QVERIFY(blend);
        const QImage composited = view->renderImage(QSize(160, 120));
        blend->setFocus();
        QTest::keyClick(blend, Qt::Key_Down);
        QCOMPARE(view->settings().blend, BlendMode::Maximum);
        QVERIFY(!shading->isEnabled() && !pre->isEnabled());
        const QImage mip = view->renderImage(QSize(160, 120));
        QVERIFY(tfd::test::pixelsShowingVolume(mip) > 160 * 120 / 10);
        QVERIFY(tfd::test::psnr(mip, composited) < 30.0);
        QTest::keyClick(blend, Qt::Key_Up);
        QCOMPARE(view->settings().blend, BlendMode::Composite);
        QVERIFY(shading->isEnabled() && pre->isEnabled());

        // Orthographic projection from the dock's check box; the View menu's action follows.
        auto* perspective = dock->findChild<QCheckBox*>(QStringLiteral("perspective"));
        QTest::mouseClick(perspective, Qt::LeftButton, {}, QPoint(8, perspective->height() / 2));
        QVERIFY(!w.document().viewState().camera.perspective);
        QVERIFY(!w.findChild<QAction*>(QStringLiteral("perspectiveAction"))->isChecked());
    }

    void thumbnailServiceDrawsDistinctImagesAndLeavesTheViewAlone() {
        MainWindow w;
        QVERIFY(showSample(w, QSize(1100, 800)));
        auto* view = w.view();
        const QImage before = view->renderImage(QSize(160, 120));
        const auto& volume = *w.document().volume();
        std::vector<std::shared_ptr<const TransferFunction>> tfs;
        for (int i = 0; i < 36; ++i) {
            auto tf = std::make_shared<TransferFunction1D>(*w.document().transferFunction1D());
            auto points = tf->points();
            for (auto& p : points) p.value += (i - 18) * volume.primary().range().span() / 120.0;  // each TF shifted
            tf->setPoints(points);
            tfs.push_back(tf);
        }
        std::vector<QImage> images;
        QElapsedTimer timer;
        timer.start();
        w.pluginContext().renderer().renderThumbnails(tfs, QSize(128, 128), [&](std::vector<QImage> result) { images = std::move(result); });
        QTRY_COMPARE_WITH_TIMEOUT(images.size(), tfs.size(), 30000);
        qInfo("36 thumbnails at 128 x 128 through the GL service: %lld ms end to end", timer.elapsed());
        for (std::size_t i = 0; i + 1 < images.size(); ++i) {
            QCOMPARE(images[i].size(), QSize(128, 128));
            QVERIFY2(tfd::test::psnr(images[i], images[i + 1]) < 60.0, qPrintable(QString::number(i)));
        }
        // The same pictures as the CPU reference with the gallery's settings.
        RenderOptions o = thumbnailOptions(volume, QSize(128, 128));
        o.lighting = view->settings().lighting;
        const QImage cpu = renderVolume(volume, *tfs[10], w.document().viewState(), o);
        qInfo("GL thumbnail vs CPU reference: PSNR %.1f dB", tfd::test::psnr(images[10], cpu));
        QVERIFY(tfd::test::psnr(images[10], cpu) >= 30.0);
        // The main view did not change.
        QCOMPARE(tfd::test::psnr(view->renderImage(QSize(160, 120)), before), 99.0);
    }

    void standardViewButtonsLookFromThePatientSide() {
        MainWindow w;
        QVERIFY(showSample(w));
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("dock_rendering"));
        dock->show();
        dock->raise();
        auto* anterior = dock->findChild<QPushButton*>(QStringLiteral("view%1").arg(int(StandardView::Anterior)));
        QTest::mouseClick(anterior, Qt::LeftButton);
        // The sample's grid is LPS: anterior is -y, which now faces the viewer.
        const QVector3D towards = w.document().viewState().camera.rotationMatrix().mapVector(QVector3D(0, -1, 0));
        QVERIFY((towards - QVector3D(0, 0, 1)).length() < 1e-4f);
        auto* superior = dock->findChild<QPushButton*>(QStringLiteral("view%1").arg(int(StandardView::Superior)));
        QTest::mouseClick(superior, Qt::LeftButton);
        QVERIFY((w.document().viewState().camera.rotationMatrix().mapVector(QVector3D(0, 0, 1)) - QVector3D(0, 0, 1)).length() < 1e-4f);
        w.grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/render-panel.png"));
    }
};

QTEST_MAIN(TestRenderPanel)
#include "test_render_panel.moc"
