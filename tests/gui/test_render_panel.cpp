// The Rendering dock and the 3D view's navigation, driven with real mouse and key events: the
// trackball turns the camera, a pause in the drag draws the full-quality frame, the dock's
// controls reach the renderer (back-end, classification, lighting), standard views look from the
// patient side, and the view's image follows each setting.

#include "CropBoxHandles.h"
#include "ImageCompare.h"
#include "MainWindow.h"
#include "MprPanel.h"
#include "VolumeView.h"
#include "WindowTestSupport.h"

#include "tfd/CpuRenderer.h"
#include "tfd/Document.h"
#include "tfd/PluginInterface.h"
#include "tfd/SamplePhantom.h"
#include "tfd/TransferFunction1D.h"
#include "tfd/VolumeIO.h"

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QMouseEvent>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace tfd;
using tfd::app::MainWindow;

namespace {

// The window at a size where the docks leave the 3D view room, shown, on the sample.
bool showSample(MainWindow& w, QSize size = QSize(1100, 800)) { return tfd::test::showAndOpen(w, size, QStringLiteral("sample:64")); }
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
        const ClippingPlane clip = w.document().viewState().clip();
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
        QVERIFY(!(w.document().viewState().clip().normal == clip.normal));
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

    // The cropping box from the dock (on, a face as a voxel index and in mm, scoop), from the 3D
    // view's face handles (a drag moves one face, as one undo step), outlined in the slice views,
    // and Crop to Box: a smaller volume, undoable back to the whole one.
    void cropBoxFromTheDockTheHandlesAndCropToBox() {
        MainWindow w;
        QVERIFY(showSample(w, QSize(1200, 800)));
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("dock_rendering"));
        dock->show();
        dock->raise();
        Document& doc = w.document();
        auto* view = w.view();
        const auto dims = doc.volume()->dimensions();
        const QImage whole = view->renderImage(QSize(160, 120));
        auto* enabled = dock->findChild<QCheckBox*>(QStringLiteral("cropEnabled"));
        QVERIFY(enabled);
        QTest::mouseClick(enabled, Qt::LeftButton, {}, QPoint(8, enabled->height() / 2));
        QVERIFY(doc.viewState().crop.enabled);
        QVERIFY(w.findChild<QAction*>(QStringLiteral("cropBoxAction"))->isChecked());
        QCOMPARE(tfd::test::psnr(view->renderImage(QSize(160, 120)), whole), 99.0);  // the whole volume: nothing cut yet
        auto* x0 = dock->findChild<QDoubleSpinBox*>(QStringLiteral("cropX0"));
        QVERIFY(x0 && x0->isEnabled());
        x0->setFocus();
        x0->selectAll();
        QTest::keyClicks(x0, QStringLiteral("32"));
        QTest::keyClick(x0, Qt::Key_Return);
        QCOMPARE(doc.viewState().crop.voxelRange(dims)[0], 32);
        const QImage cropped = view->renderImage(QSize(160, 120));
        QVERIFY(tfd::test::psnr(cropped, whole) < 40.0);
        // mm: the face sits at 32 voxels of the sample's spacing from the grid's first face.
        auto* units = dock->findChild<QComboBox*>(QStringLiteral("cropUnits"));
        units->setCurrentIndex(1);
        QVERIFY(std::abs(x0->value() - 32.0 * doc.volume()->spacing()[0]) < 0.06);
        units->setCurrentIndex(0);
        // Scoop it out instead: another picture.
        auto* keep = dock->findChild<QComboBox*>(QStringLiteral("cropKeep"));
        keep->setCurrentIndex(1);
        QVERIFY(!doc.viewState().crop.keepInside);
        QVERIFY(tfd::test::psnr(view->renderImage(QSize(160, 120)), cropped) < 40.0);
        keep->setCurrentIndex(0);

        // A face handle dragged in the 3D view: from the front, +x runs to the viewer's left or
        // right; dragging the x-upper handle towards the box's centre moves that face in.
        Camera front;
        front.setStandardView(StandardView::Anterior, doc.volume()->direction());
        doc.setCamera(front);
        QTRY_VERIFY(view->cropHandles().has_value());
        const auto handles = *view->cropHandles();
        const tfd::app::CropBoxHandles::Face upperX{0, true};
        const QPointF at = *handles.handle(upperX), lowerAt = *handles.handle({0, false});
        QCOMPARE(handles.faceAt(at), std::optional<tfd::app::CropBoxHandles::Face>(upperX));
        const int stepsBefore = doc.undoStack()->count();
        const float upperBefore = doc.viewState().crop.upper.x();
        const QPoint start = at.toPoint(), inwards = ((lowerAt - at) / 4.0).toPoint();
        QTest::mouseMove(view, start);
        QTest::mousePress(view, Qt::LeftButton, {}, start);
        for (int i = 1; i <= 5; ++i) QTest::mouseMove(view, start + inwards * i / 5);
        QTest::mouseRelease(view, Qt::LeftButton, {}, start + inwards);
        const float upperAfter = doc.viewState().crop.upper.x();
        qInfo("x-upper face: %.3f -> %.3f", double(upperBefore), double(upperAfter));
        QVERIFY(upperAfter < upperBefore - 0.1f);
        QCOMPARE(doc.viewState().crop.lower.x(), 32.f / float(dims[0]));  // the other face stayed
        QCOMPARE(doc.undoStack()->count(), stepsBefore + 1);              // one step for the drag
        QCOMPARE(doc.viewState().camera, front);                          // the camera did not turn
        view->grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/crop-handles.png"));

        // The slice views outline the box.
        auto* mpr = w.findChild<tfd::app::MprPanel*>();
        QVERIFY(mpr);
        auto* axial = mpr->view(Mpr::Plane::Axial);
        const QImage slice = axial->grab().toImage();
        int outline = 0;
        for (int y = 0; y < slice.height(); ++y)
            for (int x = 0; x < slice.width(); ++x) {
                const QColor c = slice.pixelColor(x, y);
                outline += c.red() > 200 && c.green() > 160 && c.blue() < 120;
            }
        QVERIFY2(outline > 40, qPrintable(QString::number(outline)));

        // Crop to Box: the volume becomes the box's voxels; undo gives the whole volume back.
        const auto range = doc.viewState().crop.voxelRange(dims);
        auto* crop = dock->findChild<QPushButton*>(QStringLiteral("cropToBox"));
        QVERIFY(crop->isEnabled());
        const auto original = doc.volume();
        QTest::mouseClick(crop, Qt::LeftButton);
        QTRY_VERIFY(doc.volume() != original);
        QCOMPARE(doc.volume()->dimensions()[0], range[1] - range[0] + 1);
        QCOMPARE(doc.volume()->dimensions()[1], dims[1]);
        QVERIFY(!doc.viewState().crop.enabled);
        QVERIFY(doc.sourceCrop() && *doc.sourceCrop() == range);
        QCOMPARE(doc.volume()->primary().value(doc.volume()->index(0, 5, 7)), original->primary().value(original->index(range[0], 5, 7)));
        doc.undoStack()->undo();
        QCOMPARE(doc.volume(), original);
        QVERIFY(doc.viewState().crop.enabled);
        QVERIFY(!doc.sourceCrop());
    }

    // A scan opened as a reduced copy: Crop to Box reads the box again from the file at full
    // resolution (issue 24), as one undo step whose source sessions save; undo gives the copy back.
    void cropToBoxOfAReducedCopyReadsTheFileAtFullResolution() {
        QTemporaryDir dir;
        auto full = SamplePhantom::create(64);
        const QString path = dir.filePath(QStringLiteral("scan.nhdr"));
        QString error;
        QVERIFY2(VolumeIO::write(*full, path, &error), qPrintable(error));
        MainWindow w;
        QVERIFY(tfd::test::showAndOpen(w, QSize(1200, 800), VolumeIO::reducedSource(path, 4)));
        Document& doc = w.document();
        const auto reduced = doc.volume();
        QCOMPARE(reduced->reducedBy, 4);
        QCOMPARE(reduced->dimensions()[0], 16);
        CropBox box;
        box.enabled = true;
        box.lower = QVector3D(0.25f, 0.0f, 0.5f);
        box.upper = QVector3D(0.75f, 1.0f, 1.0f);
        doc.editCropBox(box, QStringLiteral("box"));
        const auto range = doc.viewState().crop.voxelRange(reduced->dimensions());
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("dock_rendering"));
        dock->show();
        dock->raise();
        auto* crop = dock->findChild<QPushButton*>(QStringLiteral("cropToBox"));
        QVERIFY(crop && crop->isEnabled());
        const int steps = doc.undoStack()->count();
        QTest::mouseClick(crop, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(doc.volume() != reduced, 20000);
        const auto& boxed = *doc.volume();
        QCOMPARE(boxed.reducedBy, 1);
        QCOMPARE(boxed.dimensions()[0], (range[1] - range[0] + 1) * 4);
        QCOMPARE(boxed.dimensions()[1], 64);
        QCOMPARE(boxed.dimensions()[2], (range[5] - range[4] + 1) * 4);
        for (const auto& p : {std::array<int, 3>{0, 0, 0}, std::array<int, 3>{5, 40, 9}, std::array<int, 3>{31, 63, 31}})
            QCOMPARE(boxed.primary().value(boxed.index(p[0], p[1], p[2])),
                     full->primary().value(full->index(range[0] * 4 + p[0], p[1], range[4] * 4 + p[2])));
        QVERIFY2(doc.volumeSource().startsWith(QLatin1String("box:")), qPrintable(doc.volumeSource()));
        QVERIFY(!doc.sourceCrop());
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        doc.undoStack()->undo();
        QCOMPARE(doc.volume(), reduced);
        QCOMPARE(doc.volumeSource(), VolumeIO::reducedSource(path, 4));
    }

    // Several clipping planes: added from the dock (facing the viewer) and by Shift+double-click in
    // a slice view, each with its inset; the active one is what Ctrl+drag sweeps; flip, off, the
    // wedge and remove, each one undo step.
    void clippingPlanesFromTheDockAndTheSlices() {
        MainWindow w;
        QVERIFY(showSample(w, QSize(1200, 800)));
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("dock_rendering"));
        dock->show();
        dock->raise();
        Document& doc = w.document();
        auto* view = w.view();
        auto* add = dock->findChild<QPushButton*>(QStringLiteral("clipAdd"));
        QVERIFY(add && add->isEnabled());
        QTest::mouseClick(add, Qt::LeftButton);
        QCOMPARE(int(doc.viewState().clipping.planes.size()), 1);  // the first (off) plane is used
        QVERIFY(doc.viewState().clip().enabled);
        const QVector3D towardsEye = doc.viewState().camera.rotationMatrix().inverted().mapVector(QVector3D(0, 0, 1));
        QVERIFY((doc.viewState().clip().normal - towardsEye.normalized()).length() < 1e-4f);
        // A second plane from the axial slice view (Shift+double-click), now the active one.
        auto* mpr = w.findChild<tfd::app::MprPanel*>();
        auto* axial = mpr->view(Mpr::Plane::Axial);
        QTest::mouseDClick(axial, Qt::LeftButton, Qt::ShiftModifier, axial->imageRect().center().toPoint());
        QCOMPARE(int(doc.viewState().clipping.planes.size()), 2);
        QCOMPARE(doc.viewState().clipping.active, 1);
        QCOMPARE(doc.viewState().clip().normal, QVector3D(0, 0, 1));
        // Both insets show; the dock lists both planes.
        QTRY_VERIFY(view->findChild<QWidget*>(QStringLiteral("clippingPlaneInset"))->isVisible());
        QVERIFY(view->findChild<QWidget*>(QStringLiteral("clippingPlaneInset2"))->isVisible());
        QVERIFY(dock->findChild<QCheckBox*>(QStringLiteral("clipOn2"))->isChecked());
        // Ctrl+drag sweeps the active plane only.
        const ClippingPlane first = doc.viewState().clipping.planes[0];
        const float before = doc.viewState().clip().offset;
        const QPoint c = view->rect().center();
        QTest::mousePress(view, Qt::LeftButton, Qt::ControlModifier, c);
        for (int i = 1; i <= 6; ++i) {
            QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(0, 5 * i)), view->mapToGlobal(QPointF(c + QPoint(0, 5 * i))), Qt::NoButton,
                             Qt::LeftButton, Qt::ControlModifier);
            QApplication::sendEvent(view, &move);
        }
        QTest::mouseRelease(view, Qt::LeftButton, Qt::ControlModifier, c + QPoint(0, 30));
        QVERIFY(doc.viewState().clip().offset < before - 1.f);
        QCOMPARE(doc.viewState().clipping.planes[0], first);
        // The dock: make the first active, flip it, switch to the wedge, remove the second.
        const int steps = doc.undoStack()->count();
        QTest::mouseClick(dock->findChild<QAbstractButton*>(QStringLiteral("clipActive1")), Qt::LeftButton);
        QCOMPARE(doc.viewState().clipping.active, 0);
        QTest::mouseClick(dock->findChild<QPushButton*>(QStringLiteral("clipFlip1")), Qt::LeftButton);
        QCOMPARE(doc.viewState().clipping.planes[0], first.flipped());
        auto* combination = dock->findChild<QComboBox*>(QStringLiteral("clipCombination"));
        QVERIFY(combination->isEnabled());
        combination->setCurrentIndex(1);
        QCOMPARE(doc.viewState().clipping.combination, ClippingPlanes::Combination::AllRemove);
        const QImage wedge = view->renderImage(QSize(160, 120));
        combination->setCurrentIndex(0);
        QVERIFY(tfd::test::psnr(view->renderImage(QSize(160, 120)), wedge) < 40.0);
        auto* offset = dock->findChild<QDoubleSpinBox*>(QStringLiteral("clipOffset"));
        QCOMPARE(offset->value(), double(doc.viewState().clip().offset));
        QTest::mouseClick(dock->findChild<QPushButton*>(QStringLiteral("clipRemove2")), Qt::LeftButton);
        QCOMPARE(int(doc.viewState().clipping.planes.size()), 1);
        QTRY_VERIFY(!view->findChild<QWidget*>(QStringLiteral("clippingPlaneInset2"))->isVisible());
        QCOMPARE(doc.undoStack()->count(), steps + 5);
        for (int i = 0; i < 5; ++i) doc.undoStack()->undo();
        QCOMPARE(int(doc.viewState().clipping.planes.size()), 2);
        QCOMPARE(doc.viewState().clipping.active, 1);
        w.grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/clipping-planes.png"));
    }

    // The light kit from the dock: Studio turns on key, fill, back and head lights and changes the
    // picture; moving a light makes it Custom; Default gives the head light back.
    void lightKitFromTheDock() {
        MainWindow w;
        QVERIFY(showSample(w, QSize(1200, 800)));
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("dock_rendering"));
        dock->show();
        dock->raise();
        auto* view = w.view();
        const QImage headOnly = view->renderImage(QSize(160, 120));
        auto* preset = dock->findChild<QComboBox*>(QStringLiteral("lightPreset"));
        QVERIFY(preset && preset->isEnabled());
        QCOMPARE(preset->currentData().toInt(), int(LightPreset::Default));
        preset->setCurrentIndex(preset->findData(int(LightPreset::Studio)));
        QVERIFY(view->settings().lighting.light(LightRole::Key).enabled);
        QVERIFY(view->settings().lighting.light(LightRole::Back).enabled);
        const QImage studio = view->renderImage(QSize(160, 120));
        qInfo("Studio vs the head light: PSNR %.1f dB", tfd::test::psnr(studio, headOnly));
        QVERIFY(tfd::test::psnr(studio, headOnly) < 40.0);
        auto* keyAzimuth = dock->findChild<QDoubleSpinBox*>(QStringLiteral("lightKeyAzimuth"));
        keyAzimuth->setFocus();
        for (int i = 0; i < 6; ++i) QTest::keyClick(keyAzimuth, Qt::Key_Up);
        QCOMPARE(view->settings().lighting.light(LightRole::Key).azimuth, 40.f);
        QCOMPARE(preset->currentIndex(), preset->count() - 1);  // Custom
        auto* follows = dock->findChild<QCheckBox*>(QStringLiteral("lightsFollowCamera"));
        QTest::mouseClick(follows, Qt::LeftButton, {}, QPoint(8, follows->height() / 2));
        QVERIFY(!view->settings().lighting.followsCamera);
        preset->setCurrentIndex(preset->findData(int(LightPreset::Default)));
        QVERIFY(!view->settings().lighting.light(LightRole::Key).enabled);
        QVERIFY(view->settings().lighting.light(LightRole::Head).enabled);
        // Without shading the kit has nothing to light: greyed.
        auto* shading = dock->findChild<QCheckBox*>(QStringLiteral("shadingEnabled"));
        QTest::mouseClick(shading, Qt::LeftButton, {}, QPoint(8, shading->height() / 2));
        QVERIFY(!dock->findChild<QWidget*>(QStringLiteral("lightKitPanel"))->isEnabled());
    }

    // Occlusion and shadows from the dock: each box turns its term on (the picture changes), a
    // slider sets the strength (one undo step for the drag), the hint says when the key light is
    // off, a light preset keeps the terms, and undo takes them back.
    void occlusionAndShadowsFromTheDock() {
        MainWindow w;
        QVERIFY(showSample(w, QSize(1200, 900)));
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("dock_rendering"));
        dock->show();
        dock->raise();
        auto* view = w.view();
        QUndoStack* undo = w.document().undoStack();
        const int stepsBefore = undo->count();
        auto* occlusion = dock->findChild<QCheckBox*>(QStringLiteral("occlusionEnabled"));
        auto* shadows = dock->findChild<QCheckBox*>(QStringLiteral("shadowsEnabled"));
        auto* shadowStrength = dock->findChild<QSlider*>(QStringLiteral("shadowStrength"));
        auto* hint = dock->findChild<QLabel*>(QStringLiteral("shadowsHint"));
        QVERIFY(occlusion && shadows && shadowStrength && hint);
        QVERIFY(occlusion->isEnabled() && !occlusion->isChecked());
        QVERIFY(!shadowStrength->isEnabled());  // off: nothing to set
        const QImage plain = view->renderImage(QSize(160, 120));
        QTest::mouseClick(occlusion, Qt::LeftButton, {}, QPoint(8, occlusion->height() / 2));
        QVERIFY(view->settings().lighting.illumination.occlusion);
        const QImage occluded = view->renderImage(QSize(160, 120));
        qInfo("occlusion on the sample: PSNR %.1f dB against none", tfd::test::psnr(occluded, plain));
        QVERIFY(tfd::test::psnr(occluded, plain) < 50.0);
        QTest::mouseClick(shadows, Qt::LeftButton, {}, QPoint(8, shadows->height() / 2));
        QVERIFY(view->settings().lighting.illumination.shadows);
        QVERIFY(shadowStrength->isEnabled());
        QVERIFY2(hint->isVisible(), "the default kit has no key light: the hint says so");
        auto* preset = dock->findChild<QComboBox*>(QStringLiteral("lightPreset"));
        preset->setCurrentIndex(preset->findData(int(LightPreset::Studio)));
        QVERIFY(!hint->isVisible());
        QVERIFY2(view->settings().lighting.illumination.shadows && view->settings().lighting.illumination.occlusion, "a preset keeps the terms");
        const QImage studio = view->renderImage(QSize(160, 120));
        shadowStrength->setFocus();
        const int before = shadowStrength->value();
        for (int i = 0; i < 3; ++i) QTest::keyClick(shadowStrength, Qt::Key_PageDown);
        QCOMPARE(shadowStrength->value(), before - 30);
        QVERIFY(std::abs(view->settings().lighting.illumination.shadowStrength - float(before - 30) / 100.f) < 1e-6f);
        QVERIFY(tfd::test::psnr(view->renderImage(QSize(160, 120)), studio) < 60.0);
        // Occlusion, shadows, the preset, one step for the three key presses (merged).
        QCOMPARE(undo->count(), stepsBefore + 4);
        while (undo->count() > stepsBefore && undo->canUndo()) undo->undo();
        QVERIFY(view->settings().lighting.illumination == IlluminationTerms{});
        QVERIFY(!occlusion->isChecked() && !shadows->isChecked());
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
