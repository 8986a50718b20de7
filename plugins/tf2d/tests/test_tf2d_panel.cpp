// The 2D designer's panel driven by real mouse and key events: a new 2D TF, a widget added by
// double-click, moved and resized by dragging (each gesture one undo step), turned (a Gaussian),
// edited by numbers, deleted with the Delete key, and the probed voxel marked on the histogram.
#include "Tf2dPanel.h"

#include "PanelFixture.h"
#include "Shells.h"
#include "tfd/CpuRenderer.h"
#include "tfd/Derivatives.h"
#include "tfd/SamplePhantom.h"
#include "tfd/VolumeIO.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QTest>

using namespace tfd;
using namespace tfd::tf2d;
using tf2d::TransferFunction2D;
using tf2d::Widget;

namespace {

struct Setup : test::PanelFixture<Tf2dPanel> {
    explicit Setup(bool show = true) : PanelFixture(SamplePhantom::create(48), VolumeIO::sampleSource(48), QSize(900, 560)) {
        if (show) panel->show();
    }
    const TransferFunction2D* tf() const { return dynamic_cast<const TransferFunction2D*>(&doc.transferFunction()); }
};

}  // namespace

class TestTf2dPanel : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { tf2d::registerKind(); }

    void theHistogramWaitsUntilThePanelIsShown() {
        // Hidden (a dock tab behind another), the panel computes nothing: the gradient field its
        // histogram needs costs 2 bytes a voxel (issue 24). Shown, it computes it.
        Setup s(false);
        QTest::qWait(300);
        QVERIFY(!s.panel->histogramReady());
        QVERIFY(!s.doc.derived().find(derived::gradientMagnitudeKey(0, 0.5)));
        s.panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(s.panel.get()));
        QTRY_VERIFY_WITH_TIMEOUT(s.panel->histogramReady(), 30000);
        QVERIFY(s.doc.derived().find(derived::gradientMagnitudeKey(0, 0.5)));
    }

    // Issue 26: the view's visibility per 2D bin, in orange over the joint histogram, where the 3D
    // view drew this TF (the CPU reference's histogram stands in for the view's).
    void theViewsVisibilityIsDrawnPerBin() {
        Setup s;
        QVERIFY(QTest::qWaitForWindowExposed(s.panel.get()));
        QTRY_VERIFY_WITH_TIMEOUT(s.panel->histogramReady(), 30000);
        QTest::mouseClick(s.panel->findChild<QPushButton*>(QStringLiteral("tf2dNew")), Qt::LeftButton);
        QVERIFY(s.tf());
        Histogram2DView* view = s.panel->view();
        const QPointF at = view->toScreen(60.0, view->histogram()->y.max * 0.5);
        QTest::mouseDClick(view, Qt::LeftButton, {}, at.toPoint());
        QCOMPARE(int(s.tf()->widgets().size()), 1);
        auto orange = [](const QImage& image) {
            int n = 0;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x) {
                    const QColor c = image.pixelColor(x, y);
                    n += c.red() > 120 && c.red() > c.green() + 40 && c.green() > c.blue() + 20;
                }
            return n;
        };
        const int before = orange(view->grab().toImage());
        s.tf()->prepare({s.doc.volume(), &s.doc.derived(), nullptr});
        const auto seen = std::make_shared<VisibilityHistogram>(measureVisibility(
            *s.doc.volume(), s.doc.transferFunction().classification({*s.doc.volume(), &s.doc.derived()}), s.doc.viewState(), RenderOptions{}));
        QVERIFY(seen->isTwoDimensional() && seen->total() > 0.0);
        s.context.interaction().setViewVisibility(seen);
        const int after = orange(view->grab().toImage());
        qInfo("orange pixels: %d without the view's visibility, %d with it", before, after);
        QVERIFY(after > before + 50);
    }

    // Issue 26: "Make visible" on a 2D widget, from the panel. The nested shells, a widget each
    // over value x gradient: a click selects the inner one's widget, the button runs the search
    // in the background, and its TF lands as one undo step with a history snapshot.
    void makeTheSelectedWidgetVisible() {
        using namespace tfd::test::shells;
        test::PanelFixture<Tf2dPanel> s(nestedShells(), QStringLiteral("shells"), QSize(900, 560));
        s.panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(s.panel.get()));
        QTRY_VERIFY_WITH_TIMEOUT(s.panel->histogramReady(), 30000);
        auto* button = s.panel->findChild<QPushButton*>(QStringLiteral("tf2dMakeVisible"));
        QVERIFY(button && !button->isEnabled());  // no 2D TF yet
        QTest::mouseClick(s.panel->findChild<QPushButton*>(QStringLiteral("tf2dNew")), Qt::LeftButton);
        const auto* made = dynamic_cast<const TransferFunction2D*>(&s.doc.transferFunction());
        QVERIFY(made);
        Histogram2DView* view = s.panel->view();
        const double top = view->histogram()->y.max;
        auto widget = [&](double value, Rgba colour) {
            Widget w;
            w.shape = Widget::Shape::Rectangle;
            w.x0 = value - 30, w.x1 = value + 30, w.y0 = 0, w.y1 = top;
            w.colour = colour;
            return w;
        };
        auto tf = std::make_unique<TransferFunction2D>(*made);
        tf->setWidgets({widget(kOuter, {0.2f, 0.3f, 1.f, 0.9f}), widget(kInner, {1.f, 0.1f, 0.1f, 0.9f})});
        s.doc.editTransferFunction(std::move(tf), QStringLiteral("two widgets"));
        QVERIFY(!button->isEnabled());  // nothing selected
        QTest::mouseClick(view, Qt::LeftButton, {}, view->toScreen(kInner, top * 0.5).toPoint());
        QCOMPARE(view->selected(), 1);
        QVERIFY(button->isEnabled());
        const int steps = s.doc.undoStack()->count(), nodes = int(s.doc.history()->size());
        QTest::mouseClick(button, Qt::LeftButton);
        QVERIFY(s.panel->searching() && !button->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(!s.panel->searching(), 60000);
        const auto* after = dynamic_cast<const TransferFunction2D*>(&s.doc.transferFunction());
        QVERIFY(after);
        const QString status = s.panel->findChild<QLabel*>(QStringLiteral("tf2dStatus"))->text();
        qInfo("%s", qPrintable(status));
        QVERIFY2(status.contains(QStringLiteral("after")), qPrintable(status));
        QVERIFY(after->widgets()[0].colour.a < 0.9f && after->widgets()[1].colour.a >= 0.9f - 1e-6f);
        QCOMPARE(s.doc.undoStack()->count(), steps + 1);
        QCOMPARE(int(s.doc.history()->size()), nodes + 1);
        QCOMPARE(view->selected(), 1);
        s.doc.undoStack()->undo();
        QCOMPARE(dynamic_cast<const TransferFunction2D*>(&s.doc.transferFunction())->widgets()[0].colour.a, 0.9f);

        // An edit while the search runs stands: the search's result is dropped, and said so.
        view->select(1);
        QTest::mouseClick(button, Qt::LeftButton);
        QVERIFY(s.panel->searching());
        auto edited = std::make_unique<TransferFunction2D>(*dynamic_cast<const TransferFunction2D*>(&s.doc.transferFunction()));
        std::vector<Widget> widgets = edited->widgets();
        widgets[0].colour.a = 0.5f;
        edited->setWidgets(widgets);
        s.doc.editTransferFunction(std::move(edited), QStringLiteral("user's edit"));
        QTRY_VERIFY_WITH_TIMEOUT(!s.panel->searching(), 60000);
        QCOMPARE(dynamic_cast<const TransferFunction2D*>(&s.doc.transferFunction())->widgets()[0].colour.a, 0.5f);
        const QString dropped = s.panel->findChild<QLabel*>(QStringLiteral("tf2dStatus"))->text();
        QVERIFY2(dropped.contains(QStringLiteral("changed")), qPrintable(dropped));
    }

    void drawWidgetsWithTheMouse() {
        Setup s;
        QVERIFY(QTest::qWaitForWindowExposed(s.panel.get()));
        QTRY_VERIFY_WITH_TIMEOUT(s.panel->histogramReady(), 30000);
        QVERIFY(!s.tf());
        QTest::mouseClick(s.panel->findChild<QPushButton*>(QStringLiteral("tf2dNew")), Qt::LeftButton);
        QVERIFY(s.tf());
        QCOMPARE(s.tf()->y().kind, tf2d::Attribute::Kind::GradientMagnitude);
        const int base = s.doc.undoStack()->count();
        Histogram2DView* view = s.panel->view();

        // Double-click: a triangle (the default shape) with its apex at the clicked value.
        const QPointF at = view->toScreen(40.0, view->histogram()->y.max * 0.5);
        QTest::mouseDClick(view, Qt::LeftButton, {}, at.toPoint());
        QCOMPARE(int(s.tf()->widgets().size()), 1);
        QCOMPARE(s.doc.undoStack()->count(), base + 1);
        const Widget added = s.tf()->widgets()[0];
        QCOMPARE(added.shape, Widget::Shape::Triangle);
        QVERIFY(std::abs(added.centreX - 40.0) < view->histogram()->x.span() / 100);

        // Drag it sideways: one step, moved by the drag's value.
        const QPointF inside = view->toScreen(added.centreX, added.y1 * 0.8);
        const double dv = view->histogram()->x.span() * 0.1;
        QTest::mousePress(view, Qt::LeftButton, {}, inside.toPoint());
        for (int k = 1; k <= 5; ++k) QTest::mouseMove(view, (inside + (view->toScreen(dv * k / 5, 0) - view->toScreen(0, 0))).toPoint());
        const QPointF end = inside + (view->toScreen(dv, 0) - view->toScreen(0, 0));
        QTest::mouseRelease(view, Qt::LeftButton, {}, end.toPoint());
        QCOMPARE(s.doc.undoStack()->count(), base + 2);
        const double moved = s.tf()->widgets()[0].centreX - added.centreX;
        QVERIFY2(std::abs(moved - dv) < view->histogram()->x.span() / 100, qPrintable(QString::number(moved)));

        // Drag its top corner outwards: wider, one step.
        const auto handles = view->handles(0);
        QCOMPARE(int(handles.size()), 2);
        QTest::mousePress(view, Qt::LeftButton, {}, handles[0].toPoint());
        QTest::mouseMove(view, (handles[0] + QPointF(30, 0)).toPoint());
        QTest::mouseRelease(view, Qt::LeftButton, {}, (handles[0] + QPointF(30, 0)).toPoint());
        QCOMPARE(s.doc.undoStack()->count(), base + 3);
        QVERIFY(s.tf()->widgets()[0].halfWidth > added.halfWidth * 1.2);

        // The numbers: opacity 0.8.
        auto* opacity = s.panel->findChild<QDoubleSpinBox*>(QStringLiteral("tf2dOpacity"));
        opacity->setValue(0.8);
        QCOMPARE(s.tf()->widgets()[0].colour.a, 0.8f);
        QCOMPARE(s.doc.undoStack()->count(), base + 4);

        // A Gaussian, turned with Shift+drag.
        s.panel->findChild<QComboBox*>(QStringLiteral("tf2dShape"))->setCurrentIndex(2);
        const QPointF g = view->toScreen(view->histogram()->x.min + view->histogram()->x.span() * 0.7, view->histogram()->y.max * 0.5);
        QTest::mouseDClick(view, Qt::LeftButton, {}, g.toPoint());
        QCOMPARE(int(s.tf()->widgets().size()), 2);
        QCOMPARE(s.tf()->widgets()[1].shape, Widget::Shape::Gaussian);
        QTest::mousePress(view, Qt::LeftButton, Qt::ShiftModifier, (g + QPointF(6, 0)).toPoint());
        QTest::mouseMove(view, (g + QPointF(6, -6)).toPoint());
        QTest::mouseRelease(view, Qt::LeftButton, Qt::ShiftModifier, (g + QPointF(6, -6)).toPoint());
        QVERIFY(std::abs(s.tf()->widgets()[1].angleDegrees) > 5.0);

        // The probe marks the voxel's (value, gradient) on the plot.
        s.context.interaction().setProbe(ProbeSample{QVector3D(24, 24, 24), 0.0});
        QTest::qWait(20);
        s.panel->grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/tf2d-panel.png"));

        // Delete removes the selected one; undo brings it back.
        view->setFocus();
        QTest::keyClick(view, Qt::Key_Delete);
        QCOMPARE(int(s.tf()->widgets().size()), 1);
        s.doc.undoStack()->undo();
        QCOMPARE(int(s.tf()->widgets().size()), 2);

        // The TF draws: its classification is a 2D table once its gradient is prepared.
        QTRY_VERIFY_WITH_TIMEOUT(s.doc.classify(s.doc.transferFunction()).isDrawable(), 30000);
    }
};

QTEST_MAIN(TestTf2dPanel)
#include "test_tf2d_panel.moc"
