// The shell as a user meets it, under Xvfb: the window opens on the sample, every bundled plugin
// has its dock, a TF edit made with the mouse on the manual editor undoes and redoes through the
// Edit menu's actions, the history panel saves a node, broken plugins do not stop the shell, and a
// screenshot of the window is written to the test output.
#include "ImageCompare.h"
#include "MainWindow.h"
#include "TestData.h"
#include "VolumeView.h"
#include "WindowTestSupport.h"

#include "tfd/Derivatives.h"
#include "tfd/TransferFunction1D.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QGraphicsRectItem>
#include <QGraphicsView>
#include <QJsonArray>
#include <QJsonObject>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTimer>
#include <QToolButton>

using namespace tfd;
using tfd::app::MainWindow;

namespace {

QStringList bundledPluginFiles() { return QDir(QStringLiteral(TFD_BUNDLED_PLUGIN_DIR)).entryList({QStringLiteral("*.so")}, QDir::Files); }

QAction* actionNamed(QWidget& w, const QString& name) {
    for (QAction* a : w.findChildren<QAction*>())
        if (a->objectName() == name) return a;
    return nullptr;
}

bool waitForVolume(MainWindow& w) { return tfd::test::openAndWait(w, QStringLiteral("sample:96")); }

}  // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        tfd::app::VolumeView::requestSurfaceFormat();
        QVERIFY2(!bundledPluginFiles().isEmpty(), "the bundled plugins were not built");
    }

    void opensOnTheSampleWithEveryBundledDock() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(waitForVolume(w));
        QVERIFY(w.document().volume());
        QCOMPARE(w.document().volume()->dimensions()[0], 96);
        QVERIFY(w.windowTitle().contains(QStringLiteral("TF Designer")));

        // One plugin per bundled library, each with its dock, and none failed.
        QCOMPARE(int(w.plugins().failed().size()), 0);
        QCOMPARE(int(w.plugins().initialized().size()), bundledPluginFiles().size());
        for (const PluginSpec* spec : w.plugins().initialized()) {
            auto* dock = w.findChild<QDockWidget*>(QStringLiteral("dock_") + spec->id);
            QVERIFY2(dock, qPrintable(spec->id));
            QVERIFY(dock->toggleViewAction()->isChecked());  // shown (tabbed docks share a place)
        }
        QVERIFY(w.findChild<QDockWidget*>(QStringLiteral("dock_org.tfdesigner.manual")));
        QVERIFY(w.findChild<QDockWidget*>(QStringLiteral("dock_org.tfdesigner.history")));
        // The manual editor (dockFront) is the bottom area's front tab, not the last panel loaded.
        auto* plot = w.findChild<QWidget*>(QStringLiteral("transferFunctionPlot"));
        QVERIFY(plot);
        QTRY_VERIFY(plot->isVisible());
        QVERIFY(w.findChild<QDockWidget*>(QStringLiteral("dock_org.tfdesigner.tf2d"))->widget()->visibleRegion().isEmpty());
    }

    void mouseEditOnTheTfPlotUndoesAndRedoes() {
        MainWindow w;
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(waitForVolume(w));
        w.findChild<QDockWidget*>(QStringLiteral("dock_org.tfdesigner.manual"))->raise();
        auto* plot = w.findChild<QWidget*>(QStringLiteral("transferFunctionPlot"));
        QVERIFY(plot);
        QTRY_VERIFY(plot->isVisible());
        QVERIFY(plot->isVisible());
        const auto before = w.document().transferFunction().clone();
        const int pointsBefore = int(w.document().transferFunction1D()->points().size());

        // Click on an empty spot high in the plot, drag it, release: one new point, one step.
        const QPoint start(plot->width() / 5, plot->height() / 4);
        QTest::mousePress(plot, Qt::LeftButton, {}, start);
        for (int i = 1; i <= 10; ++i) QTest::mouseMove(plot, start + QPoint(3 * i, 2 * i));
        QTest::mouseRelease(plot, Qt::LeftButton, {}, start + QPoint(30, 20));
        QCOMPARE(int(w.document().transferFunction1D()->points().size()), pointsBefore + 1);
        QCOMPARE(w.document().undoStack()->count(), 1);
        QVERIFY(w.windowTitle().contains(QLatin1Char('*')));
        const auto after = w.document().transferFunction().clone();

        QAction* undo = actionNamed(w, QStringLiteral("actionUndo"));
        QAction* redo = actionNamed(w, QStringLiteral("actionRedo"));
        QVERIFY(undo && redo);
        QCOMPARE(undo->shortcut(), QKeySequence(QKeySequence::Undo));
        undo->trigger();
        QVERIFY(w.document().transferFunction().equals(*before));
        redo->trigger();
        QVERIFY(w.document().transferFunction().equals(*after));
        // The keyboard shortcut reaches the same action.
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(w.document().transferFunction().equals(*before));
    }

    void historyPanelSavesAndRestores() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(waitForVolume(w));
        auto* save = w.findChild<QPushButton*>(QStringLiteral("saveToHistoryButton"));
        QVERIFY(save);
        QTest::mouseClick(save, Qt::LeftButton);
        QCOMPARE(w.document().history()->size(), 1);
        const int first = w.document().history()->currentId();
        QVERIFY(!w.document().history()->node(first)->snapshot.isNull());
        auto edited = std::make_unique<TransferFunction1D>(*w.document().transferFunction1D());
        edited->addPoint({0.0, {0, 1, 0, 1}});
        w.document().editTransferFunction(std::move(edited), QStringLiteral("edit"));
        QTest::mouseClick(save, Qt::LeftButton);
        QCOMPARE(w.document().history()->size(), 2);
        QCOMPARE(w.document().history()->node(w.document().history()->currentId())->parent, first);
        // A click on the first node's thumbnail in the tree view restores it (one undo step).
        auto* view = w.findChild<QGraphicsView*>(QStringLiteral("historyTreeView"));
        QVERIFY(view && view->scene());
        QGraphicsItem* node = nullptr;
        for (QGraphicsItem* item : view->scene()->items())
            if (item->data(0).isValid() && item->data(0).toInt() == first && dynamic_cast<QGraphicsRectItem*>(item)) node = item;
        QVERIFY(node);
        view->ensureVisible(node);
        const QPoint at = view->mapFromScene(node->sceneBoundingRect().center());
        QVERIFY(view->viewport()->rect().contains(at));
        QVERIFY(!w.document().transferFunction().equals(*w.document().history()->node(first)->tf));
        const int undo = w.document().undoStack()->count();
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at);
        QVERIFY(w.document().transferFunction().equals(*w.document().history()->node(first)->tf));
        QCOMPARE(w.document().history()->currentId(), first);
        QCOMPARE(w.document().undoStack()->count(), undo + 1);
    }

    void theFieldSelectorSetsTheFieldEveryDesignerUses() {
        // An RGB DICOM (pydicom's test file) opens as luminance, red, green and blue: picking
        // green in the shell's selector moves the TF, its histogram, the slice views and the probe
        // to that field, in one undo step, and the session keeps it.
        const QString rgb = test::pydicomFile(QStringLiteral("SC_rgb_rle_2frame.dcm"));
        TFD_REQUIRE_FILE(rgb, "Debian's python3-pydicom");
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("rgb.tfsession"));
        {
            MainWindow w;
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            QVERIFY(tfd::test::openAndWait(w, rgb));
            auto* selector = w.findChild<QComboBox*>(QStringLiteral("fieldSelector"));
            QVERIFY(selector && selector->isVisible());
            QCOMPARE(selector->count(), 4);
            QCOMPARE(selector->itemText(2), QStringLiteral("green"));
            auto* axial = w.findChild<QWidget*>(QStringLiteral("mprAxial"));
            QVERIFY(axial);
            const QImage luminance = axial->grab().toImage();
            const int undo = w.document().undoStack()->count();
            selector->setFocus();
            QTest::keyClick(selector, Qt::Key_Down);
            QCOMPARE(w.document().activeField(), 1);
            QCOMPARE(w.document().undoStack()->count(), undo + 1);  // each pick one step
            QTest::keyClick(selector, Qt::Key_Down);
            QCOMPARE(selector->currentIndex(), 2);
            QCOMPARE(w.document().activeField(), 2);
            QCOMPARE(w.document().transferFunction1D()->field(), 2);
            QCOMPARE(w.document().undoStack()->count(), undo + 2);
            QTest::qWait(200);
            QVERIFY2(axial->grab().toImage() != luminance, "the slice view still shows the luminance");
            // The probe over the slice view reads the selected field's value.
            const auto& v = *w.document().volume();
            tfd::test::hover(axial, axial->rect().center());
            const auto probe = w.pluginContext().interaction().probe();
            QVERIFY(probe);
            const std::size_t i = v.index(int(probe->voxel.x()), int(probe->voxel.y()), int(probe->voxel.z()));
            QCOMPARE(probe->value, v.field(2).value(i));
            w.document().undoStack()->undo();
            QCOMPARE(w.document().activeField(), 1);
            QCOMPARE(selector->currentIndex(), 1);
            w.document().undoStack()->redo();
            QCOMPARE(selector->currentIndex(), 2);
            QVERIFY(w.saveSession(session));
        }
        MainWindow again;
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        QSignalSpy opened(&again, &MainWindow::volumeOpened);
        again.openSession(session);
        QVERIFY(opened.wait(30000));
        QTRY_COMPARE(again.document().activeField(), 2);
        QCOMPARE(again.findChild<QComboBox*>(QStringLiteral("fieldSelector"))->currentIndex(), 2);
    }

    void brokenPluginsDoNotStopTheShell() {
        MainWindow w({QStringLiteral(TFD_BUNDLED_PLUGIN_DIR), QStringLiteral(TFD_TEST_PLUGIN_DIR)});
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(waitForVolume(w));
        QVERIFY(w.plugins().failed().size() >= 5);
        for (const PluginSpec* f : w.plugins().failed()) QVERIFY(!f->error.isEmpty() && !f->file.isEmpty());
        QVERIFY(w.findChild<QDockWidget*>(QStringLiteral("dock_org.tfdesigner.test.good")));
        QVERIFY(w.findChild<QDockWidget*>(QStringLiteral("dock_org.tfdesigner.manual")));
    }

    // Help > Memory, through the real menu: the open volume's field, the view's textures in the
    // field's own format (2 bytes a voxel for the int16 sample) and the process's sizes.
    void helpMemoryAccountsForTheOpenVolume() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(waitForVolume(w));
        const Volume& v = *w.document().volume();
        const MemoryAccount account = w.memoryAccount();
        std::size_t field = 0, valueTexture = 0;
        for (const auto& item : account.items()) {
            if (item.what.startsWith(QLatin1String("field \"")) && !item.what.contains(QLatin1String("normalised"))) field = item.bytes;
            if (item.what == QLatin1String("3D view: value texture")) valueTexture = item.bytes;
        }
        QCOMPARE(field, v.voxelCount() * 2);
        QCOMPARE(valueTexture, v.voxelCount() * 2);
        QVERIFY(account.total() >= field + valueTexture);
        QAction* memory = nullptr;
        for (QAction* a : w.findChildren<QAction*>())
            if (a->text() == QLatin1String("&Memory...")) memory = a;
        QVERIFY(memory);
        QString shown;
        QTimer::singleShot(200, [&shown] {
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            if (!box) return;
            shown = box->informativeText();
            box->grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/memory-dialog.png"));
            QTest::keyClick(box, Qt::Key_Escape);
        });
        memory->trigger();
        QVERIFY2(shown.contains(QLatin1String("3D view: value texture")), qPrintable(shown));
        QVERIFY(shown.contains(QLatin1String("at the peak")));
    }

    // Help > User Guide (F1) shows docs/USER_GUIDE.md rendered, its screenshots loaded from beside
    // it, and following a link to another guide stays in the browser.
    void helpUserGuideShowsTheLocalDocs() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* action = w.findChild<QAction*>(QStringLiteral("userGuideAction"));
        QVERIFY(action);
        QCOMPARE(action->shortcut(), QKeySequence(QKeySequence::HelpContents));
        action->trigger();
        QDialog* guide = nullptr;
        QTRY_VERIFY((guide = w.findChild<QDialog*>(QStringLiteral("userGuide"))) != nullptr && guide->isVisible());
        auto* browser = guide->findChild<QTextBrowser*>(QStringLiteral("userGuideBrowser"));
        QVERIFY(browser);
        QCOMPARE(QFileInfo(browser->source().toLocalFile()).fileName(), QStringLiteral("USER_GUIDE.md"));
        const QString text = browser->toPlainText();
        QVERIFY2(text.contains(QLatin1String("Opening data")) && text.contains(QLatin1String("boundary emphasis")), qPrintable(text.left(300)));
        QVERIFY(!text.contains(QLatin1String("](screenshots/")));  // Markdown, not shown as source
        const QVariant shot = browser->document()->resource(QTextDocument::ImageResource, QUrl(QStringLiteral("screenshots/gallery-ch2.png")));
        QVERIFY2(shot.isValid() && !qvariant_cast<QImage>(shot).isNull(), "the guide's screenshot did not load");
        QTest::qWait(200);
        guide->grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/user-guide.png"));
        browser->setSource(browser->source().resolved(QUrl(QStringLiteral("PLUGINS.md"))));  // as a click on the link does
        QVERIFY(browser->source().toLocalFile().endsWith(QLatin1String("PLUGINS.md")));
        QVERIFY(browser->toPlainText().contains(QLatin1String("plugin")));
        guide->close();
    }

    void screenshotOfTheWindow() {
        MainWindow w;
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(waitForVolume(w));
        QVERIFY2(w.view()->hasGL(), qPrintable(w.view()->glDescription()));
        // A scene worth a picture: a few saved TFs in the history tree and the clipping plane on.
        auto* save = w.findChild<QPushButton*>(QStringLiteral("saveToHistoryButton"));
        QTest::mouseClick(save, Qt::LeftButton);
        auto bone = std::make_unique<TransferFunction1D>(*w.document().transferFunction1D());
        bone->addPoint({150.0, {0.2f, 0.4f, 1.0f, 0.5f}});
        w.document().editTransferFunction(std::move(bone), QStringLiteral("edit"));
        QTest::mouseClick(save, Qt::LeftButton);
        w.document().restoreHistoryNode(w.document().history()->roots().front());
        QTest::mouseClick(save, Qt::LeftButton);
        ClippingPlane clip;
        clip.enabled = true;
        clip.normal = QVector3D(0, -1, 0);
        clip.offset = 10.f;
        w.document().editClippingPlane(clip, QStringLiteral("clip"));
        // The gallery fills itself from the data when a volume opens.
        QObject* gallery = w.findChild<QObject*>(QStringLiteral("galleryPanel"));
        QVERIFY(gallery);
        QSignalSpy galleryReady(gallery, SIGNAL(thumbnailsReady()));
        QVERIFY(galleryReady.count() > 0 || galleryReady.wait(60000));
        QTest::qWait(800);
        // What the picture shows: three saved TFs, the plane's inset, the volume in the view.
        QCOMPARE(w.document().history()->size(), 3);
        QWidget* inset = w.findChild<QWidget*>(QStringLiteral("clippingPlaneInset"));
        QVERIFY(inset && inset->isVisible());
        const QImage shot = w.grab().toImage();
        const QString path = QStringLiteral(TFD_TEST_OUTPUT_DIR "/main-window.png");
        QVERIFY(shot.save(path));
        qInfo("screenshot: %s", qPrintable(path));
        // The boundary-emphasis panel with its pictures.
        w.findChild<QDockWidget*>(QStringLiteral("dock_org.tfdesigner.boundary"))->raise();
        QObject* boundary = w.findChild<QObject*>(QStringLiteral("boundaryPanel"));
        QVERIFY(boundary);
        QSignalSpy analysed(boundary, SIGNAL(analysed()));
        QTest::mouseClick(w.findChild<QPushButton*>(QStringLiteral("analyseButton")), Qt::LeftButton);
        QVERIFY(analysed.wait(30000));
        const auto before = w.document().transferFunction().clone();
        const int undo = w.document().undoStack()->count();
        QTest::mouseClick(w.findChild<QPushButton*>(QStringLiteral("generateButton")), Qt::LeftButton);
        // Generate TF made a new 1D TF (triangles on boundaries) as one undo step.
        QVERIFY(!w.document().transferFunction().equals(*before));
        QVERIFY(w.document().transferFunction1D());
        QVERIFY(w.document().transferFunction1D()->points().size() >= 3);
        QCOMPARE(w.document().undoStack()->count(), undo + 1);
        QTest::qWait(800);
        QVERIFY(w.grab().toImage().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/boundary-panel.png")));
        // The 3D view drew the volume: its centre is not the plain background.
        const QImage view = w.view()->grabFramebuffer();
        QVERIFY(view.pixelColor(view.width() / 2, view.height() / 2) != QColor(24, 26, 32));
        // Offscreen export at a size other than the window's.
        const QImage exported = w.view()->renderImage(QSize(640, 360));
        QCOMPARE(exported.size(), QSize(640, 360));
        QVERIFY(exported.pixelColor(320, 180) != QColor(24, 26, 32));
    }

    // Issue 26 in the window: the 3D view measures its visibility after a full frame and the 1D
    // plot draws it (the hover names a bin's share); Alt+click on the view asks what a pixel is
    // made of; an interval selected on the plot and the editor's "Make visible" run the Visibility
    // designer's search, which lands as one undo step.
    void visibilityFromTheViewToThePlotAndBack() {
        MainWindow w;
        QVERIFY(tfd::test::showAndOpen(w, QSize(1600, 1000), QStringLiteral("sample:48")));
        QTRY_VERIFY_WITH_TIMEOUT(w.interaction().viewVisibility(), 30000);
        const auto seen = w.interaction().viewVisibility();
        QVERIFY(seen->total() > 0.0);
        QVERIFY(std::abs(seen->total() - seen->accumulatedAlpha) <= 0.01 * seen->accumulatedAlpha);
        QCOMPARE(seen->pixels.width(), int(float(w.view()->width() * w.view()->devicePixelRatioF()) * app::VolumeView::kVisibilityScale));
        // What is this? Alt+click on the middle of the volume.
        QTest::mouseClick(w.view(), Qt::LeftButton, Qt::AltModifier, w.view()->rect().center());
        QTRY_VERIFY(w.interaction().rayVisibility());
        QVERIFY(w.interaction().rayVisibility()->accumulatedAlpha > 0.0);
        // The plot's hover reads the bin's share.
        w.findChild<QDockWidget*>(QStringLiteral("dock_org.tfdesigner.manual"))->raise();
        auto* plot = w.findChild<QWidget*>(QStringLiteral("transferFunctionPlot"));
        QVERIFY(plot);
        QTRY_VERIFY(plot->isVisible());
        // Moved until the hover answers (a move delivered while the dock settles is not repeated).
        // The move is sent to the plot itself: QTest::mouseMove warps the shared Xvfb pointer, and
        // another suite's window on top (ctest -j2) takes it.
        const auto labels = w.findChild<QWidget*>(QStringLiteral("manualEditorPanel"))->findChildren<QLabel*>();
        int moves = 0;
        QTRY_VERIFY_WITH_TIMEOUT(([&] {
                                     tfd::test::hover(plot, QPoint(plot->width() / 2 + moves++ % 9, plot->height() / 2));
                                     return std::any_of(labels.begin(), labels.end(),
                                                        [](const QLabel* l) { return l->text().contains(QLatin1String("visibility")); });
                                 }()),
                                 60000);
        // An interval on the plot (right-drag), then the editor's Make visible.
        const int undoBefore = w.document().undoStack()->count();
        const QPoint from(int(0.55 * plot->width()), plot->height() / 2), to(int(0.8 * plot->width()), from.y());
        QTest::mousePress(plot, Qt::RightButton, {}, from);
        for (int i = 1; i <= 8; ++i) QTest::mouseMove(plot, from + (to - from) * i / 8);
        QTest::mouseRelease(plot, Qt::RightButton, {}, to);
        QTRY_VERIFY(w.interaction().selectedRange());
        auto* makeVisible = w.findChild<QToolButton*>(QStringLiteral("makeIntervalVisible"));
        QVERIFY(makeVisible && makeVisible->isEnabled());
        QTest::mouseClick(makeVisible, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(w.document().undoStack()->count() == undoBefore + 1, 60000);
        auto* result = w.findChild<QLabel*>(QStringLiteral("visibilityResult"));
        QVERIFY(result && result->text().contains(QLatin1String("after")));
    }

    void theTwoDimensionalHistogramWaitsForItsTab() {
        // Behind the TF editor's tab at start-up, the 2D designer computes nothing (its gradient
        // field is 2 bytes a voxel, issue 24); its tab brought to the front computes it.
        MainWindow w;
        QVERIFY(tfd::test::showAndOpen(w, QSize(1600, 1000), QStringLiteral("sample:48")));
        QTest::qWait(500);
        const QString gradient = derived::gradientMagnitudeKey(0, 0.5);
        QVERIFY(!w.document().derived().find(gradient));
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("dock_org.tfdesigner.tf2d"));
        QVERIFY(dock);
        dock->raise();
        QTRY_VERIFY_WITH_TIMEOUT(w.document().derived().find(gradient), 30000);
    }

    void twoDimensionalTfFromBoundariesOnARealScan() {
        // As a user reaches it on ch2: boundary emphasis, Make 2D TF (one Kniss triangle per
        // boundary), the 2D designer's dock showing the histogram under them, the 3D view drawing
        // the 2D TF. The window is saved as docs/screenshots/tf2d-ch2.png is.
        const QString ch2 = test::ch2Path();
        TFD_REQUIRE_FILE(ch2, "Debian's mricron-data");
        MainWindow w;
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(tfd::test::openAndWait(w, ch2));
        w.findChild<QDockWidget*>(QStringLiteral("dock_org.tfdesigner.boundary"))->raise();
        QObject* boundary = w.findChild<QObject*>(QStringLiteral("boundaryPanel"));
        QVERIFY(boundary);
        QSignalSpy analysed(boundary, SIGNAL(analysed()));
        QTest::mouseClick(w.findChild<QPushButton*>(QStringLiteral("analyseButton")), Qt::LeftButton);
        QVERIFY(analysed.wait(60000));
        auto* make2d = w.findChild<QPushButton*>(QStringLiteral("make2dButton"));
        QVERIFY(make2d && make2d->isEnabled());
        const int undo = w.document().undoStack()->count();
        QTest::mouseClick(make2d, Qt::LeftButton);
        QCOMPARE(w.document().transferFunction().kind(), QStringLiteral("tf2d"));
        QCOMPARE(w.document().undoStack()->count(), undo + 1);
        const QJsonArray widgets = w.document().transferFunction().toJson().value("widgets").toArray();
        QVERIFY(!widgets.isEmpty());
        for (const auto& widget : widgets) QCOMPARE(widget.toObject().value("shape").toString(), QStringLiteral("triangle"));
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("dock_org.tfdesigner.tf2d"));
        dock->raise();
        w.resizeDocks({dock}, {420}, Qt::Vertical);  // as a user drags the dock's edge up
        QWidget* histogram = w.findChild<QWidget*>(QStringLiteral("histogram2DView"));
        QVERIFY(histogram);
        QTRY_VERIFY_WITH_TIMEOUT(histogram->isVisible(), 5000);
        // The histogram job, the gradient field the 2D TF reads (the boundary analysis streams its
        // own g and h, and keeps neither), and the frame.
        QImage view;
        int lit = 0;
        auto litPixels = [&] {
            view = w.view()->grabFramebuffer();
            lit = 0;
            for (int y = 0; y < view.height(); y += 4)
                for (int x = 0; x < view.width(); x += 4) lit += view.pixelColor(x, y) != QColor(24, 26, 32);
            return lit;
        };
        QTRY_VERIFY2_WITH_TIMEOUT(w.view()->drawError().isEmpty(), qPrintable(w.view()->drawError()), 60000);
        QTRY_VERIFY_WITH_TIMEOUT(litPixels() > view.width() * view.height() / 16 / 20, 10000);
        QTest::qWait(500);  // the 2D designer's histogram, for the screenshot
        QVERIFY(w.grab().toImage().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/tf2d-ch2.png")));
        // Undo in the shell takes the 1D TF back.
        w.document().undoStack()->undo();
        QCOMPARE(w.document().transferFunction().kind(), QStringLiteral("tf1d"));
    }

    void somDesignerFromTheWindow() {
        // The map designer as a user reaches it: its dock, Train, a Gaussian placed and committed
        // on the map, the 3D view showing the map TF.
        MainWindow w;
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(tfd::test::openAndWait(w, QStringLiteral("sample:80")));
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("dock_org.tfdesigner.som"));
        QVERIFY(dock);
        dock->raise();
        w.findChild<QSpinBox*>(QStringLiteral("somMapSize"))->setValue(24);
        w.findChild<QSpinBox*>(QStringLiteral("somSteps1"))->setValue(400000);
        w.findChild<QSpinBox*>(QStringLiteral("somSteps2"))->setValue(200000);
        QTest::mouseClick(w.findChild<QPushButton*>(QStringLiteral("somTrainButton")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(w.document().transferFunction().kind() == QStringLiteral("som-map"), 120000);
        QWidget* map = w.findChild<QWidget*>(QStringLiteral("somMapView"));
        QVERIFY(map);
        const int undo = w.document().undoStack()->count();
        // Three Gaussians, each centred by clicking a voxel of a structure (the probe moves the
        // circle to that voxel's map position), narrowed, coloured by the signature (the automatic
        // colour TFs).
        w.findChild<QComboBox*>(QStringLiteral("somColourSource"))->setCurrentIndex(2);
        for (const QVector3D voxel : {QVector3D(40, 58, 40), QVector3D(46, 29, 40), QVector3D(52, 44, 24)}) {
            w.pluginContext().interaction().clickProbe(ProbeSample{voxel, 0.0});
            map->setFocus();
            for (int i = 0; i < 4; ++i) {
                QTest::keyClick(map, Qt::Key_Up);
                QTest::keyClick(map, Qt::Key_Minus);
            }
            QTest::keyClick(map, Qt::Key_Space);
        }
        QCOMPARE(w.document().undoStack()->count(), undo + 3);
        // Undo in the shell takes the last Gaussian back; redo restores it.
        const auto withAll = w.document().transferFunction().clone();
        w.document().undoStack()->undo();
        QVERIFY(!w.document().transferFunction().equals(*withAll));
        w.document().undoStack()->redo();
        QVERIFY(w.document().transferFunction().equals(*withAll));
        w.findChild<QComboBox*>(QStringLiteral("somLayer"))->setCurrentIndex(1);
        // The clipping plane's slice is coloured by map position (the spatial domain).
        ClippingPlane clip;
        clip.enabled = true;
        clip.normal = QVector3D(0, 0, -1);
        clip.offset = 0.f;
        w.document().editClippingPlane(clip, QStringLiteral("clip"));
        QTest::qWait(500);
        QWidget* inset = w.findChild<QWidget*>(QStringLiteral("clippingPlaneInset"));
        QVERIFY(inset && inset->isVisible());
        const QImage slice = inset->grab().toImage();
        int coloured = 0;
        for (int y = 0; y < slice.height(); ++y)
            for (int x = 0; x < slice.width(); ++x) {
                const QColor c = slice.pixelColor(x, y);
                coloured += std::abs(c.red() - c.green()) > 20 || std::abs(c.green() - c.blue()) > 20;
            }
        QVERIFY2(coloured > slice.width() * slice.height() / 10, qPrintable(QString::number(coloured)));
        const QImage shot = w.grab().toImage();
        QVERIFY(shot.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/som-designer.png")));
    }

    void colourMapPresetAndLegendOnARealCt() {
        // The Philips head CT, as a user would: Presets > Inferno on the CT default TF, then an
        // exported image with its colour legend in HU (saved as docs/screenshots/colourmap-ct.png).
        const QString ct = test::philipsCtFolder();
        TFD_REQUIRE_FILE(ct, "tests/data/real in the clone");
        MainWindow w;
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(tfd::test::openAndWait(w, ct));
        QCOMPARE(w.document().volume()->modality, QStringLiteral("CT"));
        w.findChild<QDockWidget*>(QStringLiteral("dock_org.tfdesigner.manual"))->raise();
        auto* presets = w.findChild<QComboBox*>(QStringLiteral("presetCombo"));
        QVERIFY(presets);
        const int inferno = presets->findData(QStringLiteral("colourmap:inferno"));
        QVERIFY(inferno > 0);
        const TransferFunction1D before = *w.document().transferFunction1D();
        emit presets->activated(inferno);
        const TransferFunction1D* after = w.document().transferFunction1D();
        QVERIFY(after && !after->equals(before));
        // Bone (1000 HU) shows, and in inferno's pale yellow end; the opacity curve is the same.
        QCOMPARE(after->evaluate(1000.0).a, before.evaluate(1000.0).a);
        QTest::qWait(300);
        const QString path = QStringLiteral(TFD_TEST_OUTPUT_DIR "/colourmap-ct.png");
        QVERIFY(w.exportImageTo(path, QSize(960, 720), true));
        const QImage image(path);
        QCOMPARE(image.size(), QSize(960, 720));
        // The legend's bar: a column of inferno colours near the right edge, dark at the bottom.
        int legendColumn = -1;
        for (int x = 959; x > 700 && legendColumn < 0; --x)
            if (image.pixelColor(x, 360).red() > 120 && image.pixelColor(x, 520).red() < image.pixelColor(x, 200).red()) legendColumn = x;
        QVERIFY2(legendColumn > 0, "no legend bar near the right edge");
        QVERIFY(tfd::test::pixelsShowingVolume(image) > 20000);
    }
};

QTEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"
