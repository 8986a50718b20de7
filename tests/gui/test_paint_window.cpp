// Painting in the main window as a user paints: the Paint panel's keep and hide brushes, strokes
// dragged on the axial slice with the mouse, training in the background after the stroke, the
// classifier's TF in the view, undo of the training and of a stroke, Ctrl+wheel resizing the
// brush, Make TF with its IoU, the classification saved as a label and exported as a DICOM SEG, and the session with strokes,
// model and label map round-tripping byte for byte. Screenshots go to the test output (the README's come from here).
#include "MprPanel.h"
#include "VolumeView.h"
#include "WindowTestSupport.h"

#include "TestData.h"
#include "tfd/HistoryTree.h"
#include "tfd/JobRunner.h"
#include "tfd/LabelMap.h"
#include "tfd/LabelMapIO.h"

#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>

using namespace tfd;
using tfd::app::MainWindow;
using tfd::app::SliceView;

namespace {

constexpr int kSize = 96;
// The phantom's brain (inside the bony shell), in voxels of the 96^3 sample.
int voxelOf(double n) { return int(std::lround(((n + 1.0) * kSize - 1.0) / 2.0)); }

// A left drag along `voxels` (grid x, y on the axial slice shown).
void drag(SliceView* view, const Volume& volume, const std::vector<std::pair<int, int>>& voxels, int z) {
    auto at = [&](int x, int y) { return view->widgetPointOf(Mpr::pixelOf(volume, Mpr::Plane::Axial, {x, y, z})).toPoint(); };
    QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, at(voxels.front().first, voxels.front().second));
    for (const auto& [x, y] : voxels) {
        QMouseEvent move(QEvent::MouseMove, QPointF(at(x, y)), view->mapToGlobal(QPointF(at(x, y))), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view, &move);
    }
    QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, at(voxels.back().first, voxels.back().second));
}

}  // namespace

class TestPaintWindow : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void paintTrainUndoMakeTfAndTheSession() {
        const QString first = m_dir.filePath(QStringLiteral("paint.tfds")), second = m_dir.filePath(QStringLiteral("again.tfds"));
        {
            MainWindow w;
            QVERIFY(test::showAndOpen(w, QSize(1500, 950), QStringLiteral("sample:%1").arg(kSize)));
            QVERIFY2(test::raisePluginDock(w, QStringLiteral("org.tfdesigner.paint")), "the Paint plugin's dock is missing");
            auto* keep = w.findChild<QToolButton*>(QStringLiteral("paintKeep"));
            auto* hide = w.findChild<QToolButton*>(QStringLiteral("paintHide"));
            auto* counts = w.findChild<QLabel*>(QStringLiteral("paintCounts"));
            auto* status = w.findChild<QLabel*>(QStringLiteral("paintStatus"));
            auto* radius = w.findChild<QDoubleSpinBox*>(QStringLiteral("paintRadius"));
            QVERIFY(keep && hide && counts && status && radius);
            SliceView* axial = w.slices()->view(Mpr::Plane::Axial);
            const int z = voxelOf(-0.40), cx = voxelOf(0.30), cy = voxelOf(0.12);
            w.slices()->setCursor({cx, cy, z});
            const Volume& volume = *w.document().volume();
            QUndoStack& undo = *w.document().undoStack();

            QTest::mouseClick(keep, Qt::LeftButton);
            QVERIFY(keep->isChecked());
            QVERIFY(w.interaction().brush().has_value());
            radius->setValue(2.5);
            drag(axial, volume, {{cx - 5, cy}, {cx, cy}, {cx + 5, cy}, {cx + 5, cy + 4}}, z);
            QTRY_VERIFY(counts->text().startsWith(QLatin1Char('0')) == false);
            const int afterKeep = undo.count();
            // Ctrl+wheel on the slice resizes the brush, in the panel too.
            QWheelEvent wheel(QPointF(axial->rect().center()), axial->mapToGlobal(QPointF(axial->rect().center())), QPoint(), QPoint(0, 120),
                              Qt::NoButton, Qt::ControlModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(axial, &wheel);
            QVERIFY(std::abs(radius->value() - 2.5 * 1.15) < 0.06);
            radius->setValue(2.5);

            // Hide strokes: the shell, the soft tissue around it, air. The first stroke of the
            // second class starts training; the TF lands as one undo step with a history node.
            QTest::mouseClick(hide, Qt::LeftButton);
            const int nodes = int(w.document().history()->size());
            const int shell = voxelOf(0.30 + 0.28);
            drag(axial, volume, {{shell, cy - 6}, {shell, cy}, {shell, cy + 6}}, z);
            drag(axial, volume, {{voxelOf(0.0), voxelOf(-0.35)}, {voxelOf(0.1), voxelOf(-0.35)}}, z);
            drag(axial, volume, {{voxelOf(0.9), voxelOf(0.9)}, {voxelOf(0.95), voxelOf(0.9)}}, z);
            drag(axial, volume, {{voxelOf(-0.77), voxelOf(0.0)}, {voxelOf(-0.72), voxelOf(0.1)}}, z);
            QTRY_VERIFY_WITH_TIMEOUT(w.document().transferFunction().kind() == QStringLiteral("paint-classifier"), 60000);
            QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("Trained")), 60000);
            // Trainings queued by the strokes after the first end too.
            QTRY_VERIFY_WITH_TIMEOUT(w.findChild<QPushButton*>(QStringLiteral("paintTrain"))->isEnabled(), 60000);
            QVERIFY(int(w.document().history()->size()) > nodes);
            QVERIFY(undo.count() > afterKeep);
            qInfo("%s | %s", qPrintable(counts->text()), qPrintable(status->text()));
            QTRY_VERIFY_WITH_TIMEOUT(w.view()->drawError().isEmpty(), 30000);
            // The slices beside the render, for the screenshot: the strokes on the axial slice.
            QVERIFY(test::raiseDock(w.slices()));
            QTest::qWait(200);
            w.grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/paint-window.png"));

            // Undo takes back the last training (the TF before it), then strokes.
            const QString countsBefore = counts->text();
            undo.undo();
            int guard = 0;
            while (undo.canUndo() && counts->text() == countsBefore && guard++ < 10) undo.undo();
            QVERIFY2(counts->text() != countsBefore, "no stroke was undone");
            undo.redo();
            while (undo.canRedo()) undo.redo();
            QCOMPARE(counts->text(), countsBefore);
            QCOMPARE(w.document().transferFunction().kind(), QStringLiteral("paint-classifier"));

            // Make TF: the nearest editable TF, with its IoU.
            QTest::mouseClick(w.findChild<QPushButton*>(QStringLiteral("paintMakeTf")), Qt::LeftButton);
            QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("IoU")), 60000);
            qInfo("%s", qPrintable(status->text()));
            QVERIFY(w.document().transferFunction().kind() != QStringLiteral("paint-classifier"));
            undo.undo();  // back to the classifier, which the session keeps
            QCOMPARE(w.document().transferFunction().kind(), QStringLiteral("paint-classifier"));
            // The classification saved as a label: the label map holds it, the Labels panel lists it.
            QTest::mouseClick(w.findChild<QPushButton*>(QStringLiteral("paintSaveLabel")), Qt::LeftButton);
            QVERIFY2(status->text().contains(QLatin1String("as label 1")), qPrintable(status->text()));
            const auto labelMap = w.document().derived().find<DerivedField>(labels::kLabelMapKey);
            QVERIFY(labelMap);
            QCOMPARE(labels::segmentsOf(*labelMap).size(), std::size_t(1));
            QTRY_COMPARE(w.findChild<QTreeWidget*>(QStringLiteral("labelsList"))->topLevelItemCount(), 1);
            // Exported as a fractional DICOM SEG through the button's file dialog; it reads back
            // as the label above 0.5, voxel for voxel.
            const QString seg = m_dir.filePath(QStringLiteral("classification.dcm"));
            test::answerNextFileDialog(seg);
            QTest::mouseClick(w.findChild<QPushButton*>(QStringLiteral("paintExportSeg")), Qt::LeftButton);
            QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QLatin1String("Exported")), 30000);
            QVERIFY(QFileInfo(seg).size() > 0);
            QString why;
            NullJobControl control;
            const auto read = labels::LabelMapIO::read(seg, volume, control, &why);
            QVERIFY2(read, qPrintable(why));
            std::size_t differ = 0;
            for (std::size_t i = 0; i < volume.voxelCount(); ++i) differ += (read->words()[i] != 0) != (labelMap->words()[i] != 0);
            QVERIFY2(differ == 0, qPrintable(QStringLiteral("%1 voxels differ").arg(differ)));
            QTest::mouseClick(hide, Qt::LeftButton);  // the brush down
            QVERIFY(!w.interaction().brush());
            QVERIFY(w.saveSession(first));
        }
        MainWindow w;
        QVERIFY(test::showAndOpenSession(w, QSize(1500, 950), first));
        auto* counts = w.findChild<QLabel*>(QStringLiteral("paintCounts"));
        QTRY_VERIFY(!counts->text().startsWith(QStringLiteral("0 keep")));
        QCOMPARE(w.document().transferFunction().kind(), QStringLiteral("paint-classifier"));
        // The classifier classifies the volume again on its own, and draws.
        QTRY_VERIFY_WITH_TIMEOUT(w.view()->drawError().isEmpty(), 60000);
        QVERIFY(w.findChild<QPushButton*>(QStringLiteral("paintMakeTf"))->isEnabled());
        QVERIFY(w.document().derived().find<DerivedField>(labels::kLabelMapKey));  // the painted label came back too
        QVERIFY(w.saveSession(second));
        QVERIFY2(test::sameBytes(first, second), "the session with strokes and a model changed on its way through the window");
    }

    void paintingTheBrainOnCh2() {
        // A real MRI: keep strokes on the brain, hide strokes on the scalp (found as a user sees
        // it: the bright ring coming in from outside the head), on one axial slice.
        TFD_REQUIRE_FILE(test::ch2Path(), "mricron-data");
        MainWindow w;
        QVERIFY(test::showAndOpen(w, QSize(1500, 950), test::ch2Path()));
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("dock_org.tfdesigner.paint"));
        QVERIFY(dock);
        dock->show();
        dock->raise();
        for (QWidget* p = w.slices(); p; p = p->parentWidget())
            if (auto* d = qobject_cast<QDockWidget*>(p)) {
                d->show();
                d->raise();
                break;
            }
        const Volume& volume = *w.document().volume();
        const auto& d = volume.dimensions();
        const int z = d[2] * 55 / 100, cx = d[0] / 2, cy = d[1] / 2 + 5;
        w.slices()->setCursor({cx, cy, z});
        SliceView* axial = w.slices()->view(Mpr::Plane::Axial);
        auto* radius = w.findChild<QDoubleSpinBox*>(QStringLiteral("paintRadius"));
        auto* status = w.findChild<QLabel*>(QStringLiteral("paintStatus"));
        radius->setValue(3.0);
        // Trained once, on "Train", so the model does not depend on how the strokes' trainings
        // interleave (each starts from the last).
        auto* automatic = w.findChild<QCheckBox*>(QStringLiteral("paintAutoTrain"));
        QVERIFY(automatic);
        QTest::mouseClick(automatic, Qt::LeftButton, Qt::NoModifier, QPoint(8, automatic->height() / 2));
        QVERIFY(!automatic->isChecked());
        QTest::mouseClick(w.findChild<QToolButton*>(QStringLiteral("paintKeep")), Qt::LeftButton);
        drag(axial, volume, {{cx - 25, cy - 20}, {cx - 10, cy - 5}, {cx + 10, cy - 5}, {cx + 25, cy - 20}}, z);
        drag(axial, volume, {{cx - 20, cy + 25}, {cx, cy + 30}, {cx + 20, cy + 25}}, z);
        radius->setValue(2.0);
        QTest::mouseClick(w.findChild<QToolButton*>(QStringLiteral("paintHide")), Qt::LeftButton);
        const ScalarField& f = volume.primary();
        std::vector<std::pair<int, int>> scalp;
        for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}, std::pair{1, 1}, std::pair{-1, -1}}) {
            int x = cx + dx * d[0], y = cy + dy * d[1];
            x = std::clamp(x, 0, d[0] - 1);
            y = std::clamp(y, 0, d[1] - 1);
            while ((x != cx || y != cy) && f.value(volume.index(x, y, z)) < 120) {
                x -= dx;
                y -= dy;
            }
            scalp.push_back({x - dx, y - dy});
        }
        for (const auto& [x, y] : scalp) drag(axial, volume, {{x, y}, {x, y}}, z);
        QCOMPARE(w.document().transferFunction().kind(), QStringLiteral("tf1d"));  // nothing trained yet
        QTest::mouseClick(w.findChild<QPushButton*>(QStringLiteral("paintTrain")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(w.document().transferFunction().kind() == QStringLiteral("paint-classifier"), 90000);
        QTRY_VERIFY_WITH_TIMEOUT(w.findChild<QPushButton*>(QStringLiteral("paintTrain"))->isEnabled(), 90000);
        QTRY_VERIFY_WITH_TIMEOUT(w.view()->drawError().isEmpty(), 60000);
        qInfo("%s", qPrintable(status->text()));
        // The scalp where it was painted is not kept; most of the painted brain is.
        std::shared_ptr<const DerivedField> probability;
        for (const QString& key : w.document().derived().keys())
            if (key.startsWith(QStringLiteral("paint-probability:"))) probability = w.document().derived().find<DerivedField>(key);
        QVERIFY(probability);
        int scalpKept = 0;
        for (const auto& [x, y] : scalp) scalpKept += probability->value(volume.index(x, y, z)) > 0.5f;
        QVERIFY2(scalpKept <= 1, qPrintable(QString::number(scalpKept)));
        QTest::qWait(300);
        w.grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/paint-ch2.png"));
        int keptStroke = 0, strokeVoxels = 0;
        for (int x = cx - 10; x <= cx + 10; ++x) {
            ++strokeVoxels;
            keptStroke += probability->value(volume.index(x, cy - 5, z)) > 0.5f;
        }
        QVERIFY2(keptStroke * 10 >= strokeVoxels * 8, qPrintable(QString::number(keptStroke)));
        QTest::mouseClick(w.findChild<QToolButton*>(QStringLiteral("paintHide")), Qt::LeftButton);
    }
};

QTEST_MAIN(TestPaintWindow)
#include "test_paint_window.moc"
