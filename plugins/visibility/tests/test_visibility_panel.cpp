// The visibility panel driven as a user drives it: the 1D editor's selection becomes the target,
// a click on "Make visible" runs the search in the background and lands one undoable edit and a
// history snapshot with the shares before and after; "Balance" the same; the view's histogram
// lists the TF's ranges with their shares; "Compute occlusion" stores the persistent field.
#include "PanelFixture.h"
#include "Shells.h"
#include "VisibilityPanel.h"

#include "tfd/CpuRenderer.h"
#include "tfd/HistoryTree.h"
#include "tfd/Occlusion.h"

#include <QApplication>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>

using namespace tfd;
using namespace tfd::visibility;
using namespace tfd::test::shells;

class TestVisibilityPanel : public QObject {
    Q_OBJECT
    struct Fixture : tfd::test::PanelFixture<VisibilityPanel> {
        Fixture() : PanelFixture(nestedShells(), QStringLiteral("shells"), QSize(420, 560)) {
            Camera camera = doc.viewState().camera;
            camera.azimuth = 0.f;
            camera.elevation = 0.f;
            doc.setCamera(camera);
            doc.editTransferFunction(std::make_unique<TransferFunction1D>(shellsTf()), QStringLiteral("shells"));
            panel->show();
        }
        double innerShare() {
            return makeVisibilityEvaluator(doc.volume(), nullptr, doc.viewState(), QSize(96, 96))(doc.transferFunction(), nullptr)
                .shareOf({170, 230});
        }
    };

private slots:
    void makeVisibleFromThePlotsSelectionIsOneUndoableEdit() {
        Fixture f;
        const int undoBefore = f.doc.undoStack()->count();
        const int nodesBefore = int(f.doc.history()->size());
        QVERIFY(f.innerShare() < 0.01);
        // The 1D editor's interval selection arrives through the interaction state.
        f.context.interaction().setSelectedRange(ValueRange{170, 230});
        QCOMPARE(f.panel->target().min, 170.0);
        QCOMPARE(f.panel->target().max, 230.0);
        QSignalSpy designed(f.panel.get(), &VisibilityPanel::designed);
        auto* button = f.panel->findChild<QPushButton*>(QStringLiteral("makeVisible"));
        QVERIFY(button && button->isEnabled());
        QTest::mouseClick(button, Qt::LeftButton);
        QVERIFY(!button->isEnabled());  // busy while the search runs
        QVERIFY(designed.wait(60000));
        QVERIFY(button->isEnabled());
        const double after = f.innerShare();
        qInfo("inner shell's share after Make visible: %.3f", after);
        QVERIFY(after > 0.5);
        QCOMPARE(f.doc.undoStack()->count(), undoBefore + 1);
        QCOMPARE(int(f.doc.history()->size()), nodesBefore + 1);
        const QString result = f.panel->findChild<QLabel*>(QStringLiteral("visibilityResult"))->text();
        QVERIFY2(result.contains(QLatin1String("before")) && result.contains(QLatin1String("after")), qPrintable(result));
        f.doc.undoStack()->undo();
        QVERIFY(f.innerShare() < 0.01);
    }

    void balanceAndTheViewsShares() {
        Fixture f;
        // The view's histogram, as the 3D view publishes it after a full frame: one row per range.
        auto view = std::make_shared<VisibilityHistogram>(
            makeVisibilityEvaluator(f.doc.volume(), nullptr, f.doc.viewState(), QSize(64, 64))(f.doc.transferFunction(), nullptr));
        f.context.interaction().setViewVisibility(view);
        auto* ranges = f.panel->findChild<QTreeWidget*>(QStringLiteral("visibleRanges"));
        QCOMPARE(ranges->topLevelItemCount(), 2);
        QVERIFY(ranges->topLevelItem(0)->text(1).startsWith(QLatin1String("10")));  // the outer shell: all of it
        // A click on a row makes it the target.
        QTest::mouseClick(ranges->viewport(), Qt::LeftButton, {}, ranges->visualItemRect(ranges->topLevelItem(1)).center());
        QVERIFY(f.panel->target().min > 160 && f.panel->target().max < 240);
        QSignalSpy designed(f.panel.get(), &VisibilityPanel::designed);
        QTest::mouseClick(f.panel->findChild<QPushButton*>(QStringLiteral("balance")), Qt::LeftButton);
        QVERIFY(designed.wait(60000));
        QVERIFY(f.panel->lastDesign());
        for (const VisibleRange& r : f.panel->lastDesign()->rangesAfter) QVERIFY(r.share > 0.35 && r.share < 0.65);
    }

    void occlusionIsComputedAndKeptWithTheSession() {
        Fixture f;
        QSignalSpy computed(f.panel.get(), &VisibilityPanel::occlusionComputed);
        QTest::mouseClick(f.panel->findChild<QPushButton*>(QStringLiteral("computeOcclusion")), Qt::LeftButton);
        QVERIFY(computed.wait(60000));
        const auto field = f.doc.derived().find<DerivedField>(derived::occlusionKey(0));
        QVERIFY(field);
        QCOMPARE(field->meta.value("radius").toInt(), 4);
        QVERIFY(f.doc.derived().persistentToJson().contains(derived::occlusionKey(0)));
    }
};

QTEST_MAIN(TestVisibilityPanel)
#include "test_visibility_panel.moc"
