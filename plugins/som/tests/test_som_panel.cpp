// The SOM map designer driven with QTest events: train a small map in the background, move the
// Gaussian's circle over the map with the mouse (the 3D preview follows), change sigma and k with
// the wheel and keys, commit with Space, undo and redo; the probe links voxel and map.
#include "SomPanel.h"

#include "PanelFixture.h"
#include "tfd/CpuRenderer.h"
#include "tfd/SamplePhantom.h"
#include "tfd/VolumeIO.h"

#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>

using namespace tfd;
using namespace tfd::som;
using tfd::som::MapView;
using tfd::som::SomPanel;

namespace {

struct Setup : test::PanelFixture<SomPanel> {
    explicit Setup(std::shared_ptr<Volume> volume, bool sphere = false)
        : PanelFixture(std::move(volume), VolumeIO::sampleSource(40), QSize(460, 900)) {
        panel->show();
        if (sphere) panel->findChild<QComboBox*>(QStringLiteral("somMapKind"))->setCurrentIndex(1);
        panel->findChild<QSpinBox*>(QStringLiteral("somMapSize"))->setValue(sphere ? 4 : 12);
        panel->findChild<QSpinBox*>(QStringLiteral("somSteps1"))->setValue(40000);
        panel->findChild<QSpinBox*>(QStringLiteral("somSteps2"))->setValue(20000);
    }
    bool train() {
        QSignalSpy done(panel.get(), &SomPanel::trainingFinished);
        QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("somTrainButton")), Qt::LeftButton);
        return done.wait(120000) && done.at(0).at(0).toBool();
    }
    const MapTransferFunction* mapTf() const { return dynamic_cast<const MapTransferFunction*>(&doc.transferFunction()); }
};

double maxAlpha(const MapTransferFunction& tf) {
    double a = 0;
    for (const auto& t : tf.texels()) a = std::max(a, double(t.a));
    return a;
}

}  // namespace

class TestSomPanel : public QObject {
    Q_OBJECT
    std::shared_ptr<Volume> m_volume = SamplePhantom::create(40);

private slots:
    void trainMoveCommitUndoRedo() {
        Setup s(m_volume);
        QVERIFY(QTest::qWaitForWindowExposed(s.panel.get()));
        QVERIFY(s.train());
        QVERIFY(s.panel->isTrained());
        // Training started an (empty) map TF on the undo stack.
        QVERIFY(s.mapTf());
        QCOMPARE(maxAlpha(*s.mapTf()), 0.0);
        const int undoBase = s.doc.undoStack()->count();

        MapView* view = s.panel->mapView();
        const QRect r = view->rect();
        // Moving the mouse puts the circle's centre under it and previews in the 3D view.
        const QPoint at(r.left() + r.width() * 3 / 10, r.top() + r.height() * 6 / 10);
        QTest::mouseMove(view, at);
        QTRY_VERIFY(view->isGaussianActive());
        const auto expected = view->mapPositionAt(QPointF(at));
        QVERIFY(expected.has_value());
        QVERIFY((view->gaussian().centre - *expected).length() < 1e-4f);
        QVERIFY(s.context.interaction().previewTransferFunction() != nullptr);
        // The preview does not touch the undo stack.
        QCOMPARE(s.doc.undoStack()->count(), undoBase);

        // Keys and wheel: + widens, - narrows, Up raises k, Down lowers it.
        view->setFocus();
        const float sigma0 = view->gaussian().sigma, k0 = view->gaussian().k;
        QTest::keyClick(view, Qt::Key_Plus);
        QVERIFY(view->gaussian().sigma > sigma0);
        QTest::keyClick(view, Qt::Key_Minus);
        QTest::keyClick(view, Qt::Key_Minus);
        QVERIFY(view->gaussian().sigma < sigma0);
        QTest::keyClick(view, Qt::Key_Up);
        QTest::keyClick(view, Qt::Key_Up);
        QVERIFY(std::abs(view->gaussian().k - (k0 + 0.1f)) < 1e-5f);
        QTest::keyClick(view, Qt::Key_Down);
        QVERIFY(std::abs(view->gaussian().k - (k0 + 0.05f)) < 1e-5f);
        const float k = view->gaussian().k;

        // Space commits: one undoable edit; the map TF's opacity peaks at k near the centre.
        QTest::keyClick(view, Qt::Key_Space);
        QCOMPARE(s.doc.undoStack()->count(), undoBase + 1);
        QVERIFY(!s.context.interaction().previewTransferFunction());
        QVERIFY(s.mapTf());
        const Rgba peak = s.mapTf()->lookup(view->gaussian().centre);
        QVERIFY2(std::abs(double(peak.a) - double(k)) < 0.03, qPrintable(QString::number(double(peak.a))));
        const auto committed = s.doc.transferFunction().clone();

        // The committed TF renders something on the CPU reference renderer.
        RenderOptions options;
        options.size = QSize(96, 96);
        const QImage withTf = renderVolume(*s.doc.volume(), s.doc.transferFunction(), s.doc.viewState(), options, nullptr, &s.doc.derived());
        QImage empty(96, 96, QImage::Format_RGB32);
        empty.fill(options.background);
        QVERIFY(withTf != empty);
        QDir().mkpath(QStringLiteral(TFD_TEST_OUTPUT_DIR));
        withTf.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/som-render.png"));

        s.doc.undoStack()->undo();
        QCOMPARE(maxAlpha(*s.mapTf()), 0.0);
        s.doc.undoStack()->redo();
        QVERIFY(s.doc.transferFunction().equals(*committed));

        // A second Gaussian with a different colour source composes with the first.
        s.panel->findChild<QComboBox*>(QStringLiteral("somColourSource"))->setCurrentIndex(1);
        QTest::mouseMove(view, QPoint(r.left() + r.width() * 7 / 10, r.top() + r.height() * 3 / 10));
        QTest::keyClick(view, Qt::Key_Space);
        QCOMPARE(s.doc.undoStack()->count(), undoBase + 2);
        QVERIFY(!s.doc.transferFunction().equals(*committed));

        // Each layer draws; a picture of the panel for the docs.
        for (int layer = 0; layer < 3; ++layer) {
            s.panel->findChild<QComboBox*>(QStringLiteral("somLayer"))->setCurrentIndex(layer);
            QTest::qWait(20);
        }
        s.panel->findChild<QComboBox*>(QStringLiteral("somLayer"))->setCurrentIndex(1);
        QTest::mouseMove(view, QPoint(r.left() + r.width() / 2, r.top() + r.height() / 2));
        s.panel->grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/som-panel.png"));
    }

    void probeLinksVoxelAndMap() {
        Setup s(m_volume);
        QVERIFY(s.train());
        const auto coords = s.panel->coordinates();
        QVERIFY(coords);
        // A voxel inside the phantom (not background): its map position is marked and a click
        // moves the Gaussian there.
        const QVector3D voxel(20, 20, 20);
        const std::size_t i = m_volume->index(20, 20, 20);
        const QVector3D expected(coords->channel(i, 0), coords->channel(i, 1), 0.f);
        s.context.interaction().clickProbe(ProbeSample{voxel, 0.0});
        QVERIFY((s.panel->mapView()->gaussian().centre - expected).length() < 1e-5f);
        QVERIFY(s.context.interaction().previewTransferFunction() != nullptr);
    }

    void sphereTrainsAndCommits() {
        Setup s(m_volume, true);
        QVERIFY(s.train());
        QVERIFY(s.mapTf());
        QCOMPARE(s.mapTf()->mapKind(), SomTopology::Kind::Sphere);
        MapView* view = s.panel->mapView();
        QTest::mouseMove(view, view->rect().center());
        QTRY_VERIFY(view->isGaussianActive());
        // Right-drag turns the sphere: the same pixel shows another map position.
        const auto before = view->mapPositionAt(QPointF(view->rect().center()));
        QTest::mousePress(view, Qt::RightButton, {}, view->rect().center());
        QTest::mouseMove(view, view->rect().center() + QPoint(40, 0));
        QTest::mouseRelease(view, Qt::RightButton, {}, view->rect().center() + QPoint(40, 0));
        const auto after = view->mapPositionAt(QPointF(view->rect().center()));
        QVERIFY(before && after && (*before - *after).length() > 0.1f);
        QTest::mouseMove(view, view->rect().center());
        view->setFocus();
        QTest::keyClick(view, Qt::Key_Space);
        QVERIFY(maxAlpha(*s.mapTf()) > 0.4);
        s.panel->grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/som-panel-sphere.png"));
    }

    void sessionStateRestoresWithoutTraining() {
        Setup s(m_volume);
        QVERIFY(s.train());
        MapView* view = s.panel->mapView();
        QTest::mouseMove(view, view->rect().center());
        view->setFocus();
        QTest::keyClick(view, Qt::Key_Space);
        const QJsonObject state = s.panel->saveState();
        const auto tf = s.doc.transferFunction().clone();
        QVERIFY(!state.isEmpty());

        // A second panel on the same volume restores the map (no training) and its coordinates.
        Setup t(m_volume);
        t.doc.restoreState(tf->clone(), t.doc.viewState());
        QSignalSpy restored(t.doc.undoStack(), &QUndoStack::indexChanged);
        t.panel->restoreState(state);
        QTRY_VERIFY_WITH_TIMEOUT(t.panel->isTrained(), 60000);
        QVERIFY(t.panel->model().map->toJson() == s.panel->model().map->toJson());
        QCOMPARE(t.panel->coordinates()->id(), s.panel->coordinates()->id());
        QVERIFY(std::equal(t.panel->coordinates()->data(), t.panel->coordinates()->data() + 3 * t.panel->coordinates()->voxelCount(),
                           s.panel->coordinates()->data()));

        // With the session's derived data (the coordinates saved with it), nothing is reduced:
        // the panel adopts the very field the document restored.
        Setup u(m_volume);
        QString error;
        QVERIFY(u.doc.restoreState(tf->clone(), u.doc.viewState(), QJsonObject{}, s.doc.derived().persistentToJson(), &error));
        const auto restoredField = u.doc.derived().find<DerivedField>(MapCoordinates::derivedKey(s.panel->coordinates()->id()));
        QVERIFY(restoredField);
        u.panel->restoreState(state);
        QTRY_VERIFY_WITH_TIMEOUT(u.panel->isTrained(), 60000);
        QCOMPARE(u.panel->coordinates()->field().get(), restoredField.get());
        QVERIFY(u.panel->findChild<QLabel*>(QStringLiteral("somStatus"))->text().contains(QStringLiteral("nothing recomputed")));
        // And the map TF draws from them.
        RenderOptions options;
        options.size = QSize(64, 64);
        QString why;
        QVERIFY2(!renderVolume(*u.doc.volume(), u.doc.transferFunction(), u.doc.viewState(), options, nullptr, &u.doc.derived(), &why).isNull(),
                 qPrintable(why));
    }
};

QTEST_MAIN(TestSomPanel)
#include "test_som_panel.moc"
