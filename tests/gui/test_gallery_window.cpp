// The gallery's two levels in the real window, under Xvfb: the 3D view is the centre of the
// window (at least half its width at 1600 x 1000; View > Reset Layout brings that back), a
// double-click on a tile switches to level 2 (the gallery hidden, the manual editor and the
// boundary panel in front, a banner over the view with the way back), and the banner's Back
// returns to the gallery. Screenshots of the gallery on ch2 and on the shared CT, and of level 2,
// go to the test output.
#include "MainWindow.h"
#include "VolumeView.h"
#include "WindowTestSupport.h"
#include "WorkspaceLayout.h"

#include "TestData.h"

#include <QDir>
#include <QDockWidget>
#include <QFrame>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QToolButton>

using namespace tfd;
using tfd::app::MainWindow;

namespace {

QDockWidget* dock(MainWindow& w, const char* id) { return w.findChild<QDockWidget*>(QStringLiteral("dock_") + QLatin1String(id)); }

// Opens `source` and waits for the gallery it fills.
bool openWithGallery(MainWindow& w, const QString& source) {
    QObject* gallery = w.findChild<QObject*>(QStringLiteral("galleryPanel"));
    if (!gallery) return false;
    QSignalSpy ready(gallery, SIGNAL(thumbnailsReady()));
    if (!tfd::test::openAndWait(w, source)) return false;
    return ready.wait(120000);
}

QWidget* tile(MainWindow& w) { return w.findChild<QWidget*>(QStringLiteral("thumbnailGrid")); }

}  // namespace

class TestGalleryWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        tfd::app::VolumeView::requestSurfaceFormat();
        QSettings().clear();  // the default layout, not one an earlier test left
    }

    void theViewIsTheCentreOfTheWindow() {
        MainWindow w;
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.workspace().resetLayout();
        QTRY_VERIFY2(w.view()->width() >= 800, qPrintable(QString::number(w.view()->width())));
        QCOMPARE(w.size(), QSize(1600, 1000));
        // A user pulls the gallery wide; Reset Layout gives the view its room back.
        w.resizeDocks({dock(w, "org.tfdesigner.genetic")}, {1000}, Qt::Horizontal);
        QTRY_VERIFY(w.view()->width() < 800);
        w.workspace().resetLayout();
        QTRY_VERIFY2(w.view()->width() >= 800, qPrintable(QString::number(w.view()->width())));
        for (const char* id : {"org.tfdesigner.genetic", "org.tfdesigner.manual", "org.tfdesigner.history"})
            QVERIFY2(dock(w, id)->toggleViewAction()->isChecked(), id);
    }

    void levelTwoInTheWindow() {
        MainWindow w;
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.workspace().resetLayout();
        QVERIFY(openWithGallery(w, QStringLiteral("sample:96")));
        QDockWidget* gallery = dock(w, "org.tfdesigner.genetic");
        QVERIFY(gallery->isVisible());
        const int widthAtLevel1 = w.view()->width();
        auto* banner = w.findChild<QFrame*>(QStringLiteral("workspaceBanner"));
        QVERIFY(banner && !banner->isVisible());

        QWidget* grid = tile(w);
        QVERIFY(grid);
        QTest::mouseDClick(grid, Qt::LeftButton, {}, QPoint(40, 40));  // the first tile
        // Level 2: the gallery hidden, the editors in front, the banner with the ways back.
        QTRY_VERIFY(!gallery->isVisible());
        QVERIFY(dock(w, "org.tfdesigner.manual")->isVisible());
        QVERIFY(dock(w, "org.tfdesigner.boundary")->isVisible());
        QVERIFY(banner->isVisible());
        QTRY_VERIFY(w.view()->width() > widthAtLevel1);  // one large view
        QCOMPARE(w.document().history()->size(), 1);
        QTest::qWait(1000);
        QVERIFY(w.grab().toImage().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/gallery-level2.png")));

        QToolButton* back = nullptr;
        for (auto* b : banner->findChildren<QToolButton*>())
            if (b->defaultAction() && b->defaultAction()->objectName() == QLatin1String("backToGalleryAction")) back = b;
        QVERIFY(back);
        QTest::mouseClick(back, Qt::LeftButton);
        QTRY_VERIFY(gallery->isVisible());
        QVERIFY(!banner->isVisible());
        // And both levels are undo steps: undo returns to level 2, again to level 1.
        w.document().undoStack()->undo();
        QTRY_VERIFY(!gallery->isVisible());
        w.document().undoStack()->undo();
        QTRY_VERIFY(gallery->isVisible());
    }

    void galleryOnRealScans_data() {
        QTest::addColumn<QString>("source");
        QTest::addColumn<QString>("picture");
        QTest::newRow("ch2") << test::ch2Path() << QStringLiteral("gallery-ch2.png");
        QTest::newRow("CT") << test::philipsCtFolder() << QStringLiteral("gallery-ct.png");
    }

    void galleryOnRealScans() {
        QFETCH(QString, source);
        QFETCH(QString, picture);
        TFD_REQUIRE_FILE(source, "tests/data/real, or Debian's mricron-data for ch2");
        MainWindow w;
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.workspace().resetLayout();
        QVERIFY(openWithGallery(w, source));
        dock(w, "org.tfdesigner.genetic")->raise();  // a DICOM series brings the slices forward
        QTest::qWait(1000);
        QVERIFY(w.grab().toImage().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/") + picture));
        // Level 2 on the fifth tile, for the picture.
        auto* grid = tile(w);
        QVERIFY(grid);
        QTest::mouseDClick(grid, Qt::LeftButton, {}, QPoint(grid->width() * 5 / 6, grid->width() / 2));
        QTRY_VERIFY(!dock(w, "org.tfdesigner.genetic")->isVisible());
        QTest::qWait(2500);
        QVERIFY(w.grab().toImage().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/level2-") + picture));
    }
};

QTEST_MAIN(TestGalleryWindow)
#include "test_gallery_window.moc"
