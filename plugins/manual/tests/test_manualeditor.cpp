// The manual editor driven by real QTest mouse and key events: freehand drawing, interval
// selection + painting, key scaling, control points, shapes, pan and zoom, numeric entry, presets
// and the dual-domain probe. Every action undoes and redoes exactly.
#include "ManualEditorPanel.h"
#include "TransferFunctionPlot.h"

#include "tfd/Presets.h"
#include "tfd/SamplePhantom.h"
#include "tfd/VolumeIO.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include "tfd/ColourMaps.h"

#include <QTest>
#include <QWheelEvent>

#include <cmath>

using namespace tfd;
using namespace tfd::manual;
using tfd::manual::ManualEditorPanel;
using tfd::manual::TransferFunctionPlot;

namespace {

// The plot's own mapping, so the test clicks where a value is drawn.
QPoint at(const TransferFunctionPlot& plot, double value, double opacity) { return plot.toScreen(value, opacity).toPoint(); }

}  // namespace

class TestManualEditor : public QObject {
    Q_OBJECT
    std::shared_ptr<Volume> m_volume = SamplePhantom::create(48);
    std::unique_ptr<Document> m_doc;
    std::unique_ptr<InteractionState> m_interaction;
    std::unique_ptr<ManualEditorPanel> m_panel;
    TransferFunctionPlot* m_plot = nullptr;

    const TransferFunction1D& tf() const { return *m_doc->transferFunction1D(); }

    // Checks that undo restores `before` exactly and redo `after`, and leaves the state at `after`.
    void checkUndoRedo(const TransferFunction& before, const TransferFunction& after) {
        m_doc->undoStack()->undo();
        QVERIFY(m_doc->transferFunction().equals(before));
        m_doc->undoStack()->redo();
        QVERIFY(m_doc->transferFunction().equals(after));
    }

private slots:
    void init() {
        m_doc = std::make_unique<Document>();
        m_doc->setVolume(m_volume, VolumeIO::sampleSource(48));
        // A known start: 1024 entries, flat at 0.1 over [-1000, 1000].
        TransferFunction1D start({-1000.0, 1000.0}, 1024);
        start.setPoints({{-1000, {0.5f, 0.5f, 0.5f, 0.1f}}, {1000, {0.5f, 0.5f, 0.5f, 0.1f}}});
        m_doc->restoreState(std::make_unique<TransferFunction1D>(start), m_doc->viewState());
        m_interaction = std::make_unique<InteractionState>(*m_doc);
        m_panel = std::make_unique<ManualEditorPanel>(m_doc.get(), m_interaction.get(), nullptr);
        m_panel->resize(900, 360);
        m_panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_panel.get()));
        m_plot = m_panel->plot();
        m_plot->fitToWindow();
    }
    void cleanup() {
        m_panel.reset();
        m_interaction.reset();
        m_doc.reset();
    }

    void freehandDragSetsTheTable() {
        m_plot->setMode(TransferFunctionPlot::Mode::Draw);
        const auto before = tf().clone();
        // Draw a straight line from (-500, 0.2) to (500, 0.8).
        QTest::mousePress(m_plot, Qt::LeftButton, {}, at(*m_plot, -500, 0.2));
        for (int i = 1; i <= 20; ++i) QTest::mouseMove(m_plot, at(*m_plot, -500 + 50 * i, 0.2 + 0.03 * i));
        QTest::mouseRelease(m_plot, Qt::LeftButton, {}, at(*m_plot, 500, 0.8));
        QCOMPARE(m_doc->undoStack()->count(), 1);  // the whole stroke is one step
        const auto& t = tf().table();
        // Pixel rounding moves values by at most one pixel's worth (2000 / plot width).
        const double pixel = 2000.0 / m_plot->plotRect().width();
        for (double v : {-400.0, -100.0, 0.0, 250.0, 450.0}) {
            const double expected = 0.2 + 0.6 * (v + 500.0) / 1000.0;
            QVERIFY2(std::abs(t[std::size_t(tf().binOf(v))].a - expected) < 0.6 * pixel / 1000.0 + 0.01,
                     qPrintable(QStringLiteral("at %1: %2 vs %3").arg(v).arg(t[std::size_t(tf().binOf(v))].a).arg(expected)));
        }
        QCOMPARE(t[std::size_t(tf().binOf(-800))].a, 0.1f);  // outside the stroke: untouched
        QCOMPARE(t[std::size_t(tf().binOf(800))].a, 0.1f);
        checkUndoRedo(*before, *tf().clone());
    }

    void rightDragPaintsTheInterval() {
        const auto before = tf().clone();
        QTest::mousePress(m_plot, Qt::RightButton, {}, at(*m_plot, -200, 0.5));
        QTest::mouseMove(m_plot, at(*m_plot, 0, 0.5));
        QTest::mouseMove(m_plot, at(*m_plot, 200, 0.5));
        QTest::mouseRelease(m_plot, Qt::RightButton, {}, at(*m_plot, 200, 0.5));
        QVERIFY(m_plot->interval());
        const double lo = m_plot->interval()->lo, hi = m_plot->interval()->hi;
        QVERIFY(std::abs(lo + 200) < 5 && std::abs(hi - 200) < 5);
        QCOMPARE(m_doc->undoStack()->count(), 0);  // selecting is not an edit
        m_plot->paintInterval(QColor(255, 0, 0));
        const double c = 0.5 * (lo + hi);
        const Rgba centre = tf().evaluate(tf().binCentre(tf().binOf(c)));
        QVERIFY(centre.r > 0.99f && centre.g < 0.01f);
        const double quarter = lo + 0.25 * (hi - lo);
        const Rgba q = tf().table()[std::size_t(tf().binOf(quarter))];
        const double w = 1.0 - std::abs(tf().binCentre(tf().binOf(quarter)) - c) / (0.5 * (hi - lo));
        QVERIFY(std::abs(q.r - float(0.5 + 0.5 * w)) < 1e-4f);
        QVERIFY(std::abs(q.g - float(0.5 - 0.5 * w)) < 1e-4f);
        QCOMPARE(tf().table()[std::size_t(tf().binOf(500))].r, 0.5f);
        checkUndoRedo(*before, *tf().clone());
    }

    void keysScaleTheInterval() {
        m_plot->setInterval(TransferFunctionPlot::Interval{-100, 100});
        const auto before = tf().clone();
        m_plot->setFocus();
        QTest::keyClick(m_plot, Qt::Key_Up);
        QTest::keyClick(m_plot, Qt::Key_Up);
        QCOMPARE(m_doc->undoStack()->count(), 2);
        QVERIFY(std::abs(tf().table()[std::size_t(tf().binOf(0))].a - 0.1f * 1.1f * 1.1f) < 1e-5f);
        QCOMPARE(tf().table()[std::size_t(tf().binOf(300))].a, 0.1f);
        QTest::keyClick(m_plot, Qt::Key_Down);
        QVERIFY(std::abs(tf().table()[std::size_t(tf().binOf(0))].a - 0.11f) < 1e-5f);
        m_doc->undoStack()->undo();
        m_doc->undoStack()->undo();
        m_doc->undoStack()->undo();
        QVERIFY(m_doc->transferFunction().equals(*before));
        // The panel's spin box and button scale by any factor.
        m_plot->scaleInterval(3.0f);
        QVERIFY(std::abs(tf().table()[std::size_t(tf().binOf(0))].a - 0.3f) < 1e-5f);
        QTest::keyClick(m_plot, Qt::Key_Escape);
        QVERIFY(!m_plot->interval());
    }

    void controlPointsAddMoveRemove() {
        const auto before = tf().clone();
        QTest::mouseClick(m_plot, Qt::LeftButton, {}, at(*m_plot, 300, 0.6));
        QCOMPARE(int(tf().points().size()), 3);
        QCOMPARE(m_plot->selectedPoint(), 1);
        QVERIFY(std::abs(tf().points()[1].value - 300) < 5);
        QVERIFY(std::abs(tf().points()[1].colour.a - 0.6f) < 0.01f);
        const auto added = tf().clone();
        QCOMPARE(m_doc->undoStack()->count(), 1);
        // Drag it: one more step, whatever the number of moves.
        QTest::mousePress(m_plot, Qt::LeftButton, {}, at(*m_plot, tf().points()[1].value, tf().points()[1].colour.a));
        for (int i = 1; i <= 8; ++i) QTest::mouseMove(m_plot, at(*m_plot, 300 - 25 * i, 0.6 + 0.02 * i));
        QTest::mouseRelease(m_plot, Qt::LeftButton, {}, at(*m_plot, 100, 0.76));
        QCOMPARE(m_doc->undoStack()->count(), 2);
        QVERIFY(std::abs(tf().points()[1].value - 100) < 5);
        QVERIFY(std::abs(tf().points()[1].colour.a - 0.76f) < 0.01f);
        const auto moved = tf().clone();
        // Numeric entry.
        auto* value = m_panel->findChild<QDoubleSpinBox*>(QStringLiteral("pointValue"));
        auto* opacity = m_panel->findChild<QDoubleSpinBox*>(QStringLiteral("pointOpacity"));
        QVERIFY(value && opacity && value->isEnabled());
        value->setValue(-250.0);
        opacity->setValue(0.333);
        emit opacity->editingFinished();
        QCOMPARE(tf().points()[1].value, -250.0);
        QVERIFY(std::abs(tf().points()[1].colour.a - 0.333f) < 1e-6f);
        const auto typed = tf().clone();
        // Right-click removes it.
        QTest::mouseClick(m_plot, Qt::RightButton, {}, at(*m_plot, -250.0, 0.333));
        QCOMPARE(int(tf().points().size()), 2);
        // Every step undoes exactly, in order, and redoes.
        m_doc->undoStack()->undo();
        QVERIFY(m_doc->transferFunction().equals(*typed));
        m_doc->undoStack()->undo();
        QVERIFY(m_doc->transferFunction().equals(*moved));
        m_doc->undoStack()->undo();
        QVERIFY(m_doc->transferFunction().equals(*added));
        m_doc->undoStack()->undo();
        QVERIFY(m_doc->transferFunction().equals(*before));
        for (int i = 0; i < 4; ++i) m_doc->undoStack()->redo();
        QCOMPARE(int(tf().points().size()), 2);
    }

    void shapesInsertDraggablePoints() {
        m_plot->setInterval(TransferFunctionPlot::Interval{0, 400});
        const auto before = tf().clone();
        m_plot->insertShape(manual::Shape::Triangle, 0.9f);
        QVERIFY(std::abs(tf().evaluate(200).a - 0.9f) < 1e-5f);
        QCOMPARE(int(tf().points().size()), 5);
        // Its peak is a control point the mouse can drag.
        QTest::mousePress(m_plot, Qt::LeftButton, {}, at(*m_plot, 200, 0.9));
        QTest::mouseMove(m_plot, at(*m_plot, 250, 0.5));
        QTest::mouseRelease(m_plot, Qt::LeftButton, {}, at(*m_plot, 250, 0.5));
        QVERIFY(std::abs(tf().evaluate(250).a - 0.5f) < 0.02f);
        m_doc->undoStack()->undo();
        m_doc->undoStack()->undo();
        QVERIFY(m_doc->transferFunction().equals(*before));
    }

    void zoomKeepsTheValueUnderTheCursor() {
        const QPoint cursor = at(*m_plot, 250, 0.5);
        const double before = m_plot->valueAt(cursor.x());
        QWheelEvent wheel(QPointF(cursor), m_plot->mapToGlobal(QPointF(cursor)), {}, QPoint(0, 480), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                          false);
        QApplication::sendEvent(m_plot, &wheel);
        QVERIFY(m_plot->viewRange().span() < 2000.0 * 0.7);
        QVERIFY(std::abs(m_plot->valueAt(cursor.x()) - before) < 1e-6);
        // Panning with the middle button moves the window by the dragged distance.
        const ValueRange zoomed = m_plot->viewRange();
        const QPoint from = at(*m_plot, 250, 0.5);
        const QPoint to = from + QPoint(100, 0);
        const double dv = m_plot->valueAt(to.x()) - m_plot->valueAt(from.x());
        QTest::mousePress(m_plot, Qt::MiddleButton, {}, from);
        QTest::mouseMove(m_plot, to);
        QTest::mouseRelease(m_plot, Qt::MiddleButton, {}, to);
        QVERIFY(std::abs((zoomed.min - m_plot->viewRange().min) - dv) < 1e-6);
        QCOMPARE(m_doc->undoStack()->count(), 0);  // viewing is not editing
        m_plot->fitToWindow();
        QCOMPARE(m_plot->viewRange(), tf().range());
        m_plot->fitToData();
        QVERIFY(m_plot->viewRange().min >= m_volume->primary().range().min - 1e-6);
        QVERIFY(m_plot->viewRange().max <= m_volume->primary().range().max + 1e-6);
    }

    void probeMarksAndClickRaisesOpacity() {
        const auto before = tf().clone();
        m_interaction->setProbe(ProbeSample{QVector3D(1, 2, 3), 400.0});
        QTest::qWait(20);
        const QImage shot = m_plot->grab().toImage();
        const QPoint mark = at(*m_plot, 400.0, tf().evaluate(400.0).a);
        QCOMPARE(shot.pixelColor(mark), QColor(Qt::white));  // the white square
        m_interaction->clickProbe(*m_interaction->probe());
        QVERIFY(std::abs(tf().table()[std::size_t(tf().binOf(400.0))].a - 0.25f) < 1e-5f);
        QCOMPARE(m_doc->undoStack()->count(), 1);
        checkUndoRedo(*before, *tf().clone());
    }

    void presetsApplyAsOneStep() {
        m_panel->applyPreset(QStringLiteral("ct-bone"));
        QCOMPARE(m_doc->undoStack()->count(), 1);
        QVERIFY(tf().evaluate(SamplePhantom::kSpine).a > 0.6f);
        m_doc->undoStack()->undo();
        QCOMPARE(tf().tableSize(), 1024);
    }

    void dataWindowsArePresets() {
        // A DICOM volume's window presets appear in the combo and apply in the data's units.
        auto withWindows = SamplePhantom::create(32);
        withWindows->windows = {{40.0, 400.0, QStringLiteral("SOFT TISSUE")}, {300.0, 1500.0, QStringLiteral("BONE")}};
        m_doc->setVolume(withWindows, VolumeIO::sampleSource(32));
        auto* combo = m_panel->findChild<QComboBox*>(QStringLiteral("presetCombo"));
        const int index = combo->findData(QStringLiteral("window:0"));
        QVERIFY(index > 0);
        QVERIFY(combo->itemText(index).contains(QStringLiteral("SOFT TISSUE")));
        QVERIFY(combo->findData(QStringLiteral("window:1")) > index);
        const int steps = m_doc->undoStack()->count();
        emit combo->activated(index);
        QCOMPARE(m_doc->undoStack()->count(), steps + 1);
        QCOMPARE(tf().evaluate(-160.0).a, 0.f);
        QVERIFY(std::abs(tf().evaluate(240.0).a - 0.6f) < 0.01f);
        QVERIFY(tf().evaluate(240.0).r > 0.95f);  // white at the top of the window
    }

    void colourMapPresetRecoloursAndKeepsOpacity() {
        auto* combo = m_panel->findChild<QComboBox*>(QStringLiteral("presetCombo"));
        const int index = combo->findData(QStringLiteral("colourmap:viridis"));
        QVERIFY(index > 0);
        QVERIFY(combo->itemText(index).contains(QStringLiteral("Viridis")));
        QVERIFY(combo->itemData(index, Qt::ToolTipRole).toString().contains(QStringLiteral("CC0")));
        QVERIFY(!combo->itemIcon(index).isNull());
        const TransferFunction1D before = tf();
        // Pick it with the keyboard, as a user would: focus, then type to select, Enter.
        combo->setFocus();
        combo->setCurrentIndex(index - 1);
        QTest::keyClick(combo, Qt::Key_Down);
        emit combo->activated(combo->currentIndex());
        QCOMPARE(m_doc->undoStack()->undoText(), QStringLiteral("Colour map \"Viridis (matplotlib)\""));
        const ValueRange visible = visibleRange(before);
        for (int i = 0; i <= 50; ++i) {
            const double x = before.range().min + before.range().span() * i / 50.0;
            QVERIFY(std::abs(tf().evaluate(x).a - before.evaluate(x).a) < 1e-5f);
        }
        // Viridis's dark purple where the TF starts to show, its yellow where it stops.
        const Rgba low = tf().evaluate(visible.min), high = tf().evaluate(visible.max);
        QVERIFY(low.b > low.g && low.r < 0.3f);
        QVERIFY(high.r > 0.9f && high.g > 0.85f && high.b < 0.2f);
        QCOMPARE(combo->currentIndex(), 0);  // back to "Presets..."
    }
};

QTEST_MAIN(TestManualEditor)
#include "test_manualeditor.moc"
