// The MPR panel driven with the mouse: the wheel steps slices, a click in one view moves the
// crosshair and the other views' slices, right-drag changes window/level, the DICOM presets
// apply, hovering probes the voxel for the TF editors and a double-click puts the clipping plane
// on the slice (one undo step). A screenshot goes to the test output.
#include "MprPanel.h"
#include "WindowTestSupport.h"

#include "tfd/SamplePhantom.h"
#include "tfd/VolumeIO.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

using namespace tfd;
using tfd::app::MprPanel;
using tfd::app::SliceView;

class TestMprPanel : public QObject {
    Q_OBJECT
    std::unique_ptr<Document> m_doc;
    std::unique_ptr<InteractionState> m_interaction;
    std::unique_ptr<MprPanel> m_panel;

private slots:
    void init() {
        m_doc = std::make_unique<Document>();
        auto volume = SamplePhantom::create(40);
        volume->windows = {{40, 400, QStringLiteral("SOFT TISSUE")}, {400, 1800, QStringLiteral("BONE")}};
        m_doc->setVolume(volume, VolumeIO::sampleSource(40));
        m_interaction = std::make_unique<InteractionState>(*m_doc);
        m_panel = std::make_unique<MprPanel>(m_doc.get(), m_interaction.get());
        m_panel->resize(700, 700);
        m_panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_panel.get()));
    }
    void cleanup() {
        m_panel.reset();
        m_interaction.reset();
        m_doc.reset();
    }

    void wheelStepsThroughSlices() {
        SliceView* axial = m_panel->view(Mpr::Plane::Axial);
        QCOMPARE(axial->slice(), 20);
        QWheelEvent wheel(QPointF(axial->rect().center()), axial->mapToGlobal(QPointF(axial->rect().center())), QPoint(), QPoint(0, 240),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(axial, &wheel);
        QCOMPARE(axial->slice(), 22);
        QCOMPARE(m_panel->cursor()[2], 22);
    }

    void clickMovesTheCrosshairInTheOtherViews() {
        SliceView* coronal = m_panel->view(Mpr::Plane::Coronal);
        SliceView* axial = m_panel->view(Mpr::Plane::Axial);
        SliceView* sagittal = m_panel->view(Mpr::Plane::Sagittal);
        // Coronal pixel (x 10, y 30): grid x 10, z = 39 - 30 = 9.
        QTest::mouseClick(coronal, Qt::LeftButton, Qt::NoModifier, coronal->widgetPointOf(QPoint(10, 30)).toPoint());
        QCOMPARE(m_panel->cursor()[0], 10);
        QCOMPARE(m_panel->cursor()[2], 9);
        QCOMPARE(axial->slice(), 9);
        QCOMPARE(sagittal->slice(), 10);
        m_panel->grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/mpr-panel.png"));
    }

    void rightDragChangesWindowAndPresetsApply() {
        const QComboBox* presets = m_panel->findChild<QComboBox*>(QStringLiteral("mprWindowPresets"));
        QCOMPARE(presets->count(), 3);  // two from the data, then the full range
        QCOMPARE(m_panel->windowCentre(), 40.0);
        QCOMPARE(m_panel->windowWidth(), 400.0);
        SliceView* axial = m_panel->view(Mpr::Plane::Axial);
        const QPoint start = axial->rect().center();
        QTest::mousePress(axial, Qt::RightButton, Qt::NoModifier, start);
        QMouseEvent move(QEvent::MouseMove, QPointF(start + QPoint(50, -20)), axial->mapToGlobal(QPointF(start + QPoint(50, -20))), Qt::NoButton,
                         Qt::RightButton, Qt::NoModifier);
        QApplication::sendEvent(axial, &move);
        QTest::mouseRelease(axial, Qt::RightButton, Qt::NoModifier, start + QPoint(50, -20));
        QVERIFY(m_panel->windowWidth() > 400.0);  // right: wider
        QVERIFY(m_panel->windowCentre() > 40.0);  // up: brighter structures centred
        emit const_cast<QComboBox*>(presets)->activated(1);
        QCOMPARE(m_panel->windowCentre(), 400.0);
        QCOMPARE(m_panel->windowWidth(), 1800.0);
    }

    // The slab controls: a slab MIP makes the axial view at least as bright everywhere as the
    // slice, and brighter somewhere; the thickness is enabled only with a slab.
    void slabMipFromTheControls() {
        auto* mode = m_panel->findChild<QComboBox*>(QStringLiteral("mprSlabMode"));
        auto* thickness = m_panel->findChild<QDoubleSpinBox*>(QStringLiteral("mprSlabThickness"));
        QVERIFY(mode && thickness);
        QVERIFY(!thickness->isEnabled());
        SliceView* axial = m_panel->view(Mpr::Plane::Axial);
        const QImage slice = axial->image();
        mode->setFocus();
        QTest::keyClick(mode, Qt::Key_Down);
        QCOMPARE(m_panel->slab().mode, Mpr::SlabMode::Maximum);
        QVERIFY(thickness->isEnabled());
        thickness->setValue(20.0);
        const QImage slab = axial->image();
        QCOMPARE(slab.size(), slice.size());
        int brighter = 0, darker = 0;
        for (int y = 0; y < slab.height(); ++y)
            for (int x = 0; x < slab.width(); ++x) {
                brighter += qGray(slab.pixel(x, y)) > qGray(slice.pixel(x, y));
                darker += qGray(slab.pixel(x, y)) < qGray(slice.pixel(x, y));
            }
        QCOMPARE(darker, 0);
        QVERIFY(brighter > 0);
        m_panel->grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/mpr-slab-mip.png"));
    }

    void hoverProbesAndDoubleClickClips() {
        SliceView* axial = m_panel->view(Mpr::Plane::Axial);
        const QPointF at = axial->widgetPointOf(QPoint(12, 15));
        tfd::test::hover(axial, at.toPoint());  // an event, not a pointer warp: tests share one display
        QVERIFY(m_interaction->probe().has_value());
        QCOMPARE(m_interaction->probe()->voxel, QVector3D(12, 15, 20));
        const auto& volume = *m_doc->volume();
        QCOMPARE(m_interaction->probe()->value, volume.primary().value(volume.index(12, 15, 20)));
        const int steps = m_doc->undoStack()->count();
        QTest::mouseDClick(axial, Qt::LeftButton, Qt::NoModifier, at.toPoint());
        QCOMPARE(m_doc->undoStack()->count(), steps + 1);
        const ClippingPlane& clip = m_doc->viewState().clip();
        QVERIFY(clip.enabled);
        QCOMPARE(clip.normal, QVector3D(0, 0, 1));
        // Through the centres of slice 20 of 40 (spacing 1): 20.5 - 20 = 0.5 mm from the centre.
        QVERIFY(std::abs(clip.offset - 0.5f * float(volume.spacing()[2])) < 1e-4f);
    }

    void aBrushPaintsDabsResizesAndLabelsShow() {
        SliceView* axial = m_panel->view(Mpr::Plane::Axial);
        std::vector<BrushDab> dabs;
        connect(m_interaction.get(), &InteractionState::painted, this, [&dabs](const BrushDab& d) { dabs.push_back(d); });
        // Without a brush a drag moves the crosshair and paints nothing.
        QTest::mouseClick(axial, Qt::LeftButton, Qt::NoModifier, axial->widgetPointOf(QPoint(12, 14)).toPoint());
        QVERIFY(dabs.empty());
        PaintBrush brush;
        brush.radiusMm = 2.0;
        m_interaction->setBrush(brush);
        const Mpr::Voxel cursor = m_panel->cursor();
        const QPoint from = axial->widgetPointOf(QPoint(10, 10)).toPoint(), to = axial->widgetPointOf(QPoint(20, 10)).toPoint();
        QTest::mousePress(axial, Qt::LeftButton, Qt::NoModifier, from);
        QMouseEvent move(QEvent::MouseMove, QPointF(to), axial->mapToGlobal(QPointF(to)), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(axial, &move);
        QTest::mouseRelease(axial, Qt::LeftButton, Qt::NoModifier, to);
        QCOMPARE(m_panel->cursor(), cursor);  // painting does not move the crosshair
        QCOMPARE(int(dabs.size()), 3);
        QCOMPARE(dabs.front().phase, BrushDab::Phase::Begin);
        QCOMPARE(dabs[1].phase, BrushDab::Phase::Continue);
        QCOMPARE(dabs.back().phase, BrushDab::Phase::End);
        // On the axial slice at the crosshair: grid x from the pixel column, z the slice.
        const Mpr::Voxel a = Mpr::voxelAt(*m_doc->volume(), Mpr::Plane::Axial, axial->slice(), QPoint(10, 10));
        QCOMPARE(dabs.front().centre, QVector3D(float(a[0]), float(a[1]), float(a[2])));
        QCOMPARE(dabs.front().axis, 2);
        QCOMPARE(dabs.front().brush.radiusMm, 2.0);
        // Ctrl+wheel resizes the brush; the plain wheel still steps slices.
        QWheelEvent wheel(QPointF(axial->rect().center()), axial->mapToGlobal(QPointF(axial->rect().center())), QPoint(), QPoint(0, 240),
                          Qt::NoButton, Qt::ControlModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(axial, &wheel);
        QVERIFY(std::abs(m_interaction->brush()->radiusMm - 2.0 * 1.15 * 1.15) < 1e-9);
        QCOMPARE(m_panel->cursor(), cursor);
        // Labels show over the grey in their colour, on the slice that holds them only.
        auto labels = std::make_shared<std::vector<std::uint8_t>>(m_doc->volume()->voxelCount(), std::uint8_t(0));
        const int z = axial->slice();
        for (int y = 0; y < 40; ++y)
            for (int x = 0; x < 40; ++x)
                (*labels)[m_doc->volume()->index(x, y, Mpr::voxelAt(*m_doc->volume(), Mpr::Plane::Axial, z, QPoint(0, 0))[2])] = 1;
        auto overlay = std::make_shared<LabelOverlay>();
        overlay->labels = labels;
        overlay->colours = {QColor(), QColor(0, 255, 0)};
        overlay->opacity = 1.f;
        m_interaction->setLabelOverlay(QStringLiteral("labels"), overlay);
        const QImage shown = axial->grab().toImage();
        const QColor c = shown.pixelColor(axial->widgetPointOf(QPoint(5, 5)).toPoint());
        QVERIFY2(c.green() > 200 && c.red() < 60, qPrintable(c.name()));
        SliceView* coronal = m_panel->view(Mpr::Plane::Coronal);
        const QImage other = coronal->grab().toImage();
        // The coronal view crosses that axial slice in one row; elsewhere it stays grey.
        const QColor g = other.pixelColor(coronal->imageRect().topLeft().toPoint() + QPoint(3, 3));
        QVERIFY2(!(g.green() > 200 && g.red() < 60), qPrintable(g.name()));
        // A second owner's layer (strokes over a label map), set first but drawn over it by its
        // layer; each owner removes only its own.
        m_interaction->setLabelOverlay(QStringLiteral("labels"), nullptr);
        auto strokes = std::make_shared<LabelOverlay>();
        strokes->labels = labels;
        strokes->colours = {QColor(), QColor(255, 0, 0)};
        strokes->opacity = 1.f;
        strokes->layer = 1;
        m_interaction->setLabelOverlay(QStringLiteral("paint"), strokes);
        m_interaction->setLabelOverlay(QStringLiteral("labels"), overlay);
        QCOMPARE(m_interaction->labelOverlays().size(), std::size_t(2));
        const QColor top = axial->grab().toImage().pixelColor(axial->widgetPointOf(QPoint(5, 5)).toPoint());
        QVERIFY2(top.red() > 200 && top.green() < 60, qPrintable(top.name()));
        m_interaction->setLabelOverlay(QStringLiteral("paint"), nullptr);
        QVERIFY(m_interaction->labelOverlay(QStringLiteral("labels")) == overlay);
        const QColor back = axial->grab().toImage().pixelColor(axial->widgetPointOf(QPoint(5, 5)).toPoint());
        QVERIFY2(back.green() > 200 && back.red() < 60, qPrintable(back.name()));
        m_interaction->setLabelOverlay(QStringLiteral("labels"), nullptr);
        QVERIFY(m_interaction->labelOverlays().empty());
        m_interaction->setBrush(std::nullopt);
    }
};

QTEST_MAIN(TestMprPanel)
#include "test_mpr_panel.moc"
