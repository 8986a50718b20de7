// Sessions, autosave, recovery, TF import/export and the dual-domain probe through the real main
// window and its GL view.
#include "ExportImageDialog.h"
#include "ImageCompare.h"
#include "MainWindow.h"
#include "MovieDialog.h"
#include "MprPanel.h"
#include "VolumeView.h"
#include "WindowTestSupport.h"

#include "BoundaryEmphasis.h"
#include "MapTransferFunction.h"
#include "SomReduction.h"
#include "tfd/CpuRenderer.h"
#include "tfd/Session.h"
#include "tfd/TfFileDetails.h"
#include "tfd/TfFormats.h"
#include "tfd/TransferFunction1D.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFrame>
#include <QImage>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <cmath>

using namespace tfd;
using namespace tfd::boundary;
using namespace tfd::som;
using tfd::app::MainWindow;

namespace {
bool openSample(MainWindow& w) { return tfd::test::openAndWait(w, QStringLiteral("sample:64")); }

// The window on the sample with a GL view and shading off: where GL and CPU images are compared.
bool showSampleUnshaded(MainWindow& w, tfd::app::VolumeView*& view) {
    w.show();
    if (!QTest::qWaitForWindowExposed(&w) || !openSample(w)) return false;
    view = w.view();
    view->setShading(false);
    return view->hasGL();
}

using tfd::test::psnr;
std::unique_ptr<TransferFunction1D> edited(const Document& doc, double value) {
    auto tf = std::make_unique<TransferFunction1D>(*doc.transferFunction1D());
    tf->addPoint({value, {0.1f, 0.9f, 0.2f, 0.7f}});
    return tf;
}
}  // namespace

class TestSessionsWindow : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void initTestCase() {
        tfd::app::VolumeView::requestSurfaceFormat();
        QCoreApplication::setApplicationName(QStringLiteral("tfdesigner-test-window"));
    }

    void aSessionWhosePluginIsMissingOpensWithANoteAndRoundTripsByteForByte() {
        // A session made with the SOM designer: a map TF as the active TF and in the history, its
        // coordinates in the derived data.
        const QString first = m_dir.filePath(QStringLiteral("map.tfds")), second = m_dir.filePath(QStringLiteral("map-again.tfds"));
        {
            MainWindow w;
            w.show();
            QVERIFY(tfd::test::openAndWait(w, QStringLiteral("sample:32")));
            const auto& volume = w.document().volume();
            auto coords = std::make_shared<MapCoordinates>(SomTopology::Kind::Grid, volume->dimensions(), QStringLiteral("session-map"));
            for (std::size_t i = 0; i < volume->voxelCount(); ++i) coords->set(i, 0.3f + 0.4f * float(i % 32) / 31.f, 0.5f, 1.f);
            w.document().derived().insert(volume, MapCoordinates::derivedKey(coords->id()), coords->field());
            MapTransferFunction tf(SomTopology::Kind::Grid, coords->id(), 32);
            tf = tf.withGaussian({{0.5f, 0.5f, 0.f}, 0.15f, 0.8f}, {MapColourSource::Constant, QColor(250, 210, 160), {0, 1, 2}}, nullptr);
            w.document().editTransferFunction(std::make_unique<MapTransferFunction>(tf), QStringLiteral("map"));
            QTRY_VERIFY(w.view()->drawError().isEmpty());
            w.document().saveToHistory(w.view()->renderImage(QSize(48, 36)), QStringLiteral("map node"));
            QVERIFY(w.saveSession(first));
        }
        // Opened where only the manual editor and the history tree are installed.
        QTemporaryDir only;
        for (const char* plugin : {"libtfd_manual.so", "libtfd_history.so"})
            QVERIFY(QFile::link(QStringLiteral(TFD_BUNDLED_PLUGIN_DIR "/") + QLatin1String(plugin), only.filePath(QLatin1String(plugin))));
        MainWindow w({only.path()});
        w.show();
        QSignalSpy opened(&w, &MainWindow::volumeOpened);
        w.openSession(first);
        QVERIFY(opened.wait(30000));
        QTRY_VERIFY(!w.sessionNotes().isEmpty());
        const QString notes = w.sessionNotes().join(QLatin1Char(' '));
        QVERIFY2(notes.contains(QStringLiteral("som-map")) && notes.contains(QStringLiteral("kept unchanged")), qPrintable(notes));
        QVERIFY2(notes.contains(QStringLiteral("History node")), qPrintable(notes));
        QCOMPARE(w.document().transferFunction().kind(), QStringLiteral("som-map"));
        // The view says what it cannot draw, naming the kind.
        QTRY_VERIFY(!w.view()->drawError().isEmpty());
        QVERIFY2(w.view()->drawError().contains(QStringLiteral("som-map")), qPrintable(w.view()->drawError()));
        auto* banner = w.findChild<QWidget*>(QStringLiteral("workspaceBanner"));
        QVERIFY(banner && banner->isVisible());
        w.grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/session-missing-plugin.png"));
        QVERIFY(w.saveSession(second));
        QFile a(first), b(second);
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        const QByteArray before = a.readAll(), after = b.readAll();
        QCOMPARE(after.size(), before.size());
        QVERIFY2(after == before, "the session changed on the way through a window without its plugin");
    }

    void sessionRoundTripThroughTheWindow() {
        const QString path = m_dir.filePath(QStringLiteral("work.tfds"));
        std::unique_ptr<TransferFunction> savedTf;
        {
            MainWindow w;
            w.show();
            QVERIFY(openSample(w));
            w.document().editTransferFunction(edited(w.document(), 100.0), QStringLiteral("edit"));
            w.document().saveToHistory(w.view()->renderImage(QSize(64, 48)), QStringLiteral("first"));
            w.document().editTransferFunction(edited(w.document(), 300.0), QStringLiteral("edit 2"));
            w.document().saveToHistory(w.view()->renderImage(QSize(64, 48)), QStringLiteral("second"));
            // The view goes with the session: a crop box, two planes, a MIP with the Studio kit,
            // each an undo step.
            CropBox crop = CropBox::fromVoxelRange({4, 40, 0, 63, 10, 50}, w.document().volume()->dimensions());
            w.document().editCropBox(crop, QStringLiteral("crop"));
            ClippingPlanes planes;
            planes.planes = {ClippingPlane{true, QVector3D(1, 0, 0), 3.f, true}, ClippingPlane{true, QVector3D(0, 0, 1), -2.f, false}};
            planes.combination = ClippingPlanes::Combination::AllRemove;
            w.document().editClippingPlanes(planes, QStringLiteral("planes"));
            gl::RenderSettings settings = w.view()->settings();
            settings.blend = BlendMode::Maximum;
            settings.lighting = Lighting::preset(LightPreset::Studio);
            settings.backend = gl::Backend::Slicer;
            const int steps = w.document().undoStack()->count();
            w.view()->editSettings(settings, QStringLiteral("settings"));
            QCOMPARE(w.document().undoStack()->count(), steps + 1);
            w.slices()->setSlab({Mpr::SlabMode::Minimum, 12.5});
            w.document().undoStack()->undo();
            QCOMPARE(w.view()->settings().blend, BlendMode::Composite);
            w.document().undoStack()->redo();
            QCOMPARE(w.view()->settings(), settings);
            QVERIFY(!w.document().undoStack()->isClean());
            QVERIFY(w.saveSession(path));
            QVERIFY(w.document().undoStack()->isClean());
            savedTf = w.document().transferFunction().clone();
        }
        MainWindow w;
        w.show();
        QSignalSpy opened(&w, &MainWindow::volumeOpened);
        w.openSession(path);
        QVERIFY(opened.wait(30000));
        QVERIFY(w.document().transferFunction().equals(*savedTf));
        QCOMPARE(w.document().history()->size(), 2);
        QCOMPARE(w.document().history()->node(w.document().history()->currentId())->label, QStringLiteral("second"));
        QVERIFY(!w.document().history()->node(w.document().history()->currentId())->snapshot.isNull());
        QVERIFY(w.document().undoStack()->isClean());
        QCOMPARE(w.document().viewState().crop.voxelRange(w.document().volume()->dimensions()), (std::array<int, 6>{4, 40, 0, 63, 10, 50}));
        QCOMPARE(int(w.document().viewState().clipping.planes.size()), 2);
        QCOMPARE(w.document().viewState().clipping.combination, ClippingPlanes::Combination::AllRemove);
        QVERIFY(!w.document().viewState().clipping.planes[1].inset);
        QCOMPARE(w.view()->settings().blend, BlendMode::Maximum);
        QCOMPARE(w.view()->settings().backend, gl::Backend::Slicer);
        QCOMPARE(w.view()->settings().lighting, Lighting::preset(LightPreset::Studio));
        QCOMPARE(w.slices()->slab().mode, Mpr::SlabMode::Minimum);
        QCOMPARE(w.slices()->slab().thicknessMm, 12.5);
        QCOMPARE(w.slices()->findChild<QComboBox*>(QStringLiteral("mprSlabMode"))->currentData().toInt(), int(Mpr::SlabMode::Minimum));
    }

    void importAndExportTransferFunctions() {
        MainWindow w;
        w.show();
        QVERIFY(openSample(w));
        w.document().editTransferFunction(edited(w.document(), 200.0), QStringLiteral("edit"));
        const auto original = w.document().transferFunction().clone();
        for (const char* name : {"x.json", "x.pv.json", "x.vp", "x.vp.json", "x.tfi", "x.1dt", "x.itf"}) {
            const QString path = m_dir.filePath(QString::fromLatin1(name));
            QVERIFY(w.exportTransferFunction(path));
            w.document().undoStack()->setIndex(1);
            QVERIFY(w.importTransferFunction(path));
            const auto* back = w.document().transferFunction1D();
            const auto* want = static_cast<const TransferFunction1D*>(original.get());
            for (double v : {-900.0, -100.0, 150.0, 200.0, 600.0}) QVERIFY2(std::abs(back->evaluate(v).a - want->evaluate(v).a) < 0.02f, name);
        }
        QSignalSpy failed(&w, &MainWindow::openFailed);
        QVERIFY(!w.importTransferFunction(m_dir.filePath(QStringLiteral("missing.vp"))));

        // A Slicer file's shading comes with it: the view takes it and says so.
        const QString vp = m_dir.filePath(QStringLiteral("shaded.vp"));
        QFile vpFile(vp);
        QVERIFY(vpFile.open(QIODevice::WriteOnly));
        vpFile.write("1\n1\n0.4\n0.5\n0.6\n20\n4 -1000 0 3000 1\n4 0 1 255 1\n8 -1000 0 0 0 3000 1 1 1\n");
        vpFile.close();
        QVERIFY(w.importTransferFunction(vp));
        QVERIFY(w.view()->settings().shading);
        QCOMPARE(w.view()->settings().lighting.ambient, 0.4f);
        QCOMPARE(w.view()->settings().lighting.shininess, 20.f);
        QVERIFY(w.findChild<QFrame*>(QStringLiteral("workspaceBanner"))->findChild<QLabel*>()->text().contains(QLatin1String("ambient 0.4")));
        // ... and goes back out with the view's settings.
        const QString back = m_dir.filePath(QStringLiteral("back.vp.json"));
        QVERIFY(w.exportTransferFunction(back));
        QCOMPARE(slicerShading(back)->diffuse, 0.5f);

        // Voreen keeps 8 bits a channel: the export says so over the view.
        auto* banner = w.findChild<QFrame*>(QStringLiteral("workspaceBanner"));
        QVERIFY(banner);
        QVERIFY(w.exportTransferFunction(m_dir.filePath(QStringLiteral("again.tfi"))));
        QVERIFY(banner->isVisible());
        QVERIFY(banner->findChild<QLabel*>()->text().contains(QLatin1String("1/255")));
    }

    void exportImageDialogAndLegend() {
        // The dialog: a typed size is checked as the user types; the legend is offered for 1D TFs.
        tfd::app::ExportImageDialog dialog(QSize(640, 480), true);
        auto* size = dialog.findChild<QComboBox*>(QStringLiteral("exportImageSize"));
        auto* legend = dialog.findChild<QCheckBox*>(QStringLiteral("exportImageLegend"));
        QVERIFY(size && legend);
        size->lineEdit()->selectAll();
        QTest::keyClicks(size->lineEdit(), QStringLiteral("800x600"));
        QCOMPARE(dialog.imageSize(), QSize(800, 600));
        size->lineEdit()->selectAll();
        QTest::keyClicks(size->lineEdit(), QStringLiteral("800 by 600"));
        QVERIFY(!dialog.imageSize().isValid());
        QVERIFY(!dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->isEnabled());
        QTest::mouseClick(legend, Qt::LeftButton, {}, QPoint(8, legend->height() / 2));
        QVERIFY(dialog.legend());
        QVERIFY(!tfd::app::ExportImageDialog(QSize(10, 10), false).legend());

        MainWindow w;
        w.show();
        QVERIFY(openSample(w));
        const QString plain = m_dir.filePath(QStringLiteral("plain.png")), withLegend = m_dir.filePath(QStringLiteral("legend.png"));
        QVERIFY(w.exportImageTo(plain, QSize(400, 300), false));
        QVERIFY(w.exportImageTo(withLegend, QSize(400, 300), true));
        const QImage a(plain), b(withLegend);
        QCOMPARE(b.size(), QSize(400, 300));
        // The legend sits at the right edge: the bar's colours there, the volume's middle untouched.
        int changedRight = 0, changedMiddle = 0;
        for (int y = 0; y < 300; ++y)
            for (int x = 0; x < 400; ++x) (x > 300 ? changedRight : changedMiddle) += a.pixel(x, y) != b.pixel(x, y);
        QVERIFY2(changedRight > 1500, qPrintable(QString::number(changedRight)));
        QCOMPARE(changedMiddle, 0);
    }

    void exportMovieInTheBackgroundAndCancel() {
        // The dialog: what the user sets is what the request says; no nodes, no history walk.
        tfd::app::MovieDialog dialog(QSize(321, 200), 0, true);
        auto* motion = dialog.findChild<QComboBox*>(QStringLiteral("movieMotion"));
        auto* frames = dialog.findChild<QSpinBox*>(QStringLiteral("movieFrames"));
        QVERIFY(motion && frames);
        QVERIFY(!qobject_cast<QStandardItemModel*>(motion->model())->item(3)->isEnabled());
        motion->setFocus();
        QTest::keyClick(motion, Qt::Key_Down);  // the turntable over the top
        frames->selectAll();
        QTest::keyClicks(frames, QStringLiteral("48"));
        MovieRequest chosen = dialog.request();
        QCOMPARE(chosen.motion, MovieMotion::Elevation);
        QCOMPARE(chosen.frames, 48);
        QCOMPARE(chosen.render.size, QSize(320, 200));  // even, for the video codecs

        MainWindow w;
        w.show();
        QVERIFY(openSample(w));
        QSignalSpy done(&w, &MainWindow::movieExported);
        MovieRequest q;
        q.frames = 6;
        q.render.size = QSize(96, 64);
        const QString path = m_dir.filePath(QStringLiteral("turn.mp4"));
        QVERIFY(w.exportMovieTo(path, q) > 0);
        QVERIFY(done.wait(60000));
        QCOMPARE(done.last().at(1).toBool(), true);
        QVERIFY(QFileInfo(path).size() > 1000);
        // A long one, cancelled through the job runner (the job bar's Cancel): no file left.
        q.frames = 5000;
        const QString cancelled = m_dir.filePath(QStringLiteral("long.mp4"));
        const int job = w.exportMovieTo(cancelled, q);
        QTest::qWait(300);
        w.jobs().cancel(job);
        QVERIFY(done.wait(60000));
        QCOMPARE(done.last().at(1).toBool(), false);
        QVERIFY(!QFileInfo::exists(cancelled));
    }

    void exportToParaViewWritesTheSceneAndSaysWhatIsLeft() {
        MainWindow w;
        w.show();
        QVERIFY(openSample(w));
        ClippingPlane clip = w.document().viewState().clip();
        clip.enabled = true;
        w.document().editClippingPlane(clip, QStringLiteral("clip"));
        const QString dir = m_dir.filePath(QStringLiteral("paraview"));
        QVERIFY(w.exportToParaView(dir));
        for (const char* f : {"volume.vti", "transfer_function.json", "render.py"}) QVERIFY2(QFileInfo::exists(dir + QLatin1Char('/') + f), f);
        auto* banner = w.findChild<QFrame*>(QStringLiteral("workspaceBanner"));
        QVERIFY(banner->isVisible());
        const QString text = banner->findChild<QLabel*>()->text();
        QVERIFY2(text.contains(QLatin1String("render.py")) && text.contains(QLatin1String("clipping plane")), qPrintable(text));
    }

    void importOffersEveryMapOfAParaViewPresetFile() {
        MainWindow w;
        w.show();
        QVERIFY(openSample(w));
        const QString path = m_dir.filePath(QStringLiteral("presets.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(
            "[{\"Name\": \"first\", \"ColorSpace\": \"RGB\", \"RGBPoints\": [-1000, 0, 0, 0, 3000, 1, 1, 1]},"
            " {\"Name\": \"second\", \"ColorSpace\": \"Diverging\", \"RGBPoints\": [-1000, 0.23, 0.299, 0.754, 3000, 0.706, 0.016, 0.150],"
            " \"Points\": [-1000, 0, 0.5, 0, 3000, 1, 0.5, 0]}]");
        f.close();
        // The chooser lists both maps; the user picks the second.
        QStringList offered;
        QTimer::singleShot(0, &w, [&] {
            auto* chooser = w.findChild<QInputDialog*>(QStringLiteral("paraViewMapChooser"));
            QVERIFY(chooser);
            offered = chooser->comboBoxItems();
            chooser->setTextValue(QStringLiteral("second"));
            chooser->accept();
        });
        QVERIFY(w.importTransferFunction(path));
        QCOMPARE(offered, (QStringList{QStringLiteral("first"), QStringLiteral("second")}));
        const auto* tf = w.document().transferFunction1D();
        QVERIFY(tf);
        // The diverging map's white middle, not the grey an RGB blend gives.
        const Rgba middle = tf->evaluate(1000.0);
        QVERIFY2(middle.r > 0.8f && middle.g > 0.8f && middle.b > 0.8f, qPrintable(QString::number(middle.g)));
        QVERIFY(w.document().undoStack()->undoText().contains(QLatin1String("second")));
        // Cancelling the chooser imports nothing.
        const int steps = w.document().undoStack()->count();
        QTimer::singleShot(0, &w, [&] { w.findChild<QInputDialog*>(QStringLiteral("paraViewMapChooser"))->reject(); });
        QVERIFY(!w.importTransferFunction(path));
        QCOMPARE(w.document().undoStack()->count(), steps);
    }

    void autosaveFiresByItsTimer() {
        MainWindow w;
        w.show();
        QVERIFY(openSample(w));
        QFile::remove(Session::recoveryPath());
        // The schedule shortened: 200 ms after a change, at most once a second.
        w.setAutosaveSchedule(200, 1000);
        QElapsedTimer clock;
        clock.start();
        w.document().editTransferFunction(edited(w.document(), 80.0), QStringLiteral("change"));
        QVERIFY(!QFile::exists(Session::recoveryPath()));  // not at once: after the delay
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(Session::recoveryPath()), 10000);
        QVERIFY(clock.elapsed() >= 150);
        QString error;
        const auto loaded = Session::load(Session::recoveryPath(), &error);
        QVERIFY2(loaded, qPrintable(error));
        QVERIFY(loaded->tf->equals(w.document().transferFunction()));
        // A second change within the interval waits for the interval, then lands too: the second
        // write comes a second after the first, not 200 ms after the change. (Measured between the
        // writes, not by a wait: a busy machine stretches the test's own waits.)
        const QDateTime first = QFileInfo(Session::recoveryPath()).lastModified();
        QTest::qWait(20);
        w.document().editTransferFunction(edited(w.document(), 120.0), QStringLiteral("again"));
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo(Session::recoveryPath()).lastModified() > first, 10000);
        const qint64 apart = first.msecsTo(QFileInfo(Session::recoveryPath()).lastModified());
        QVERIFY2(apart >= 900, qPrintable(QStringLiteral("%1 ms between the writes").arg(apart)));
    }

    void autosaveAndRecoveryAfterACrash() {
        const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
        QDir().mkpath(dir);
        for (const QString& f : QDir(dir).entryList({QStringLiteral("recovery-*")})) QFile::remove(dir + QLatin1Char('/') + f);
        std::unique_ptr<TransferFunction> lost;
        {
            MainWindow w;
            w.show();
            QVERIFY(openSample(w));
            w.document().editTransferFunction(edited(w.document(), 50.0), QStringLiteral("unsaved work"));
            lost = w.document().transferFunction().clone();
            QVERIFY(w.autosaveNow());
            QVERIFY(QFile::exists(Session::recoveryPath()));
            // Simulate the crash: the recovery file stays behind under a process that is gone.
            QVERIFY(QFile::copy(Session::recoveryPath(), dir + QStringLiteral("/recovery-4194304.tfds")));
        }
        QVERIFY(!QFile::exists(Session::recoveryPath()));  // a normal close removes its own file
        qputenv("TFD_RECOVERY", "accept");
        MainWindow w;
        w.show();
        QSignalSpy opened(&w, &MainWindow::volumeOpened);
        QVERIFY(w.offerRecovery());
        QVERIFY(opened.wait(30000));
        qunsetenv("TFD_RECOVERY");
        QTRY_VERIFY(w.document().transferFunction().equals(*lost));
        QVERIFY(Session::orphanedRecoveryFiles().isEmpty());
        QVERIFY(!w.offerRecovery());
    }

    void glAgreesWithTheCpuReference() {
        MainWindow w;
        tfd::app::VolumeView* view = nullptr;
        QVERIFY(showSampleUnshaded(w, view));
        // A TF with thin features, from boundary emphasis: where pre-integration matters.
        std::mt19937_64 rng(11);
        const auto analysis = BoundaryAnalysis::compute(*w.document().volume(), w.document().transferFunction1D()->range());
        TfGenerationParameters gen;
        gen.minPoints = 3;
        w.document().editTransferFunction(std::make_unique<TransferFunction1D>(generateBoundaryTf(analysis, gen, rng)), QStringLiteral("thin"));
        Camera close;
        close.zoom = 2.2f;
        w.document().setCamera(close);
        for (bool pre : {false, true}) {
            view->setPreIntegration(pre);
            const QImage gl = view->renderImage(QSize(160, 120));
            RenderOptions o;
            o.size = QSize(160, 120);
            o.stepVoxels = view->stepVoxels();
            o.preIntegrated = pre;
            o.fullPreIntegration = pre;  // the view's pre-integration is the full one
            const QImage cpu = renderVolume(*w.document().volume(), *w.document().transferFunction1D(), w.document().viewState(), o);
            int differing = 0, lit = 0;
            for (int y = 0; y < gl.height(); ++y)
                for (int x = 0; x < gl.width(); ++x) {
                    differing += gl.pixel(x, y) != cpu.pixel(x, y);
                    lit += gl.pixelColor(x, y) != QColor(24, 26, 32);
                }
            qInfo("%d of %d pixels differ, %d show the volume", differing, gl.width() * gl.height(), lit);
            QVERIFY(lit > gl.width() * gl.height() / 4);  // the picture shows something
            const double db = psnr(gl, cpu);
            qInfo("GL vs CPU, pre-integration %s: PSNR %.1f dB", pre ? "on" : "off", db);
            QVERIFY2(db >= 30.0, qPrintable(QString::number(db)));
        }
    }

    void mapTfGlAgreesWithTheCpuReference() {
        // The SOM designer's TFs, grid (2D texture) and sphere (cube map), through the GL ray
        // caster and the CPU reference on the same coordinates.
        MainWindow w;
        tfd::app::VolumeView* view = nullptr;
        QVERIFY(showSampleUnshaded(w, view));
        const Volume& volume = *w.document().volume();
        const Signatures sig = Signatures::compute(volume, SignatureParameters{});
        const auto cases = sig.sampleCases(50000, 1);
        for (const QString& topology : {QStringLiteral("grid:12x12"), QStringLiteral("sphere:4")}) {
            auto topo = SomTopology::parse(topology);
            SomMap map(topo, sig.weights(), 2);
            SomTrainingParameters p;
            p.steps1 = 60000;
            p.steps2 = 20000;
            map.train(cases.data(), cases.size() / 3, p);
            std::shared_ptr<const MapCoordinates> coords = RbfMap(map).reduce(sig, QStringLiteral("gl-test-") + topology);
            w.document().derived().insert(w.document().volume(), MapCoordinates::derivedKey(coords->id()), coords->field());
            MapTransferFunction tf(topo->kind(), coords->id());
            // Two Gaussians where voxels are: at the map positions of two voxels of the phantom.
            for (const auto& [voxel, colour] :
                 {std::pair{volume.index(32, 32, 32), QColor(240, 200, 150)}, std::pair{volume.index(32, 12, 32), QColor(90, 160, 255)}}) {
                QVector3D centre(coords->channel(voxel, 0), coords->channel(voxel, 1),
                                 topo->kind() == SomTopology::Kind::Grid ? 0.f : coords->channel(voxel, 2));
                tf = tf.withGaussian({centre, topo->kind() == SomTopology::Kind::Grid ? 0.12f : 0.5f, 0.6f},
                                     {MapColourSource::Constant, colour, {0, 1, 2}}, &map);
            }
            w.document().editTransferFunction(std::make_unique<MapTransferFunction>(tf), QStringLiteral("map"));
            // The lookup path, then the high-quality one (RGBA volume, opacity-gradient shading).
            for (bool hq : {false, true}) {
                view->setMapHighQuality(hq);
                view->setShading(hq);
                if (hq) {
                    // Every voxel's colour is evaluated on the job runner, not in the frame: the
                    // first frame draws the lookup and asks for them.
                    (void)view->renderImage(QSize(160, 120));
                    QVERIFY(!view->voxelColoursReady());
                    QTRY_VERIFY_WITH_TIMEOUT(view->voxelColoursReady(), 30000);
                }
                const QImage gl = view->renderImage(QSize(160, 120));
                RenderOptions o;
                o.size = QSize(160, 120);
                o.stepVoxels = view->stepVoxels();
                o.shading = hq;
                o.preClassifyLookups = hq;
                const QImage cpu = renderVolume(volume, w.document().transferFunction(), w.document().viewState(), o, nullptr,
                                                &w.document().derived());
                int lit = 0;
                for (int y = 0; y < gl.height(); ++y)
                    for (int x = 0; x < gl.width(); ++x) lit += gl.pixelColor(x, y) != QColor(24, 26, 32);
                QVERIFY(lit > gl.width() * gl.height() / 20);
                const double db = psnr(gl, cpu);
                qInfo("map TF (%s%s), GL vs CPU: PSNR %.1f dB, %d pixels show the volume", qPrintable(topology), hq ? ", high quality, shaded" : "",
                      db, lit);
                gl.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/map-tf-gl-%1%2.png")
                            .arg(topo->kind() == SomTopology::Kind::Grid ? "grid" : "sphere", hq ? "-hq" : ""));
                QVERIFY2(db >= 30.0, qPrintable(QString::number(db)));
            }
            view->setMapHighQuality(false);
            view->setShading(false);
        }
    }

    void probeOnTheClippingPlaneRaisesOpacity() {
        MainWindow w;
        w.resize(1200, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(openSample(w));
        ClippingPlane clip;
        clip.enabled = true;
        clip.normal = QVector3D(0, -1, 0);
        w.document().editClippingPlane(clip, QStringLiteral("clip"));
        Camera front;
        front.azimuth = 0;
        front.elevation = 0;
        w.document().setCamera(front);
        tfd::app::VolumeView* view = w.view();
        const QPoint centre(view->width() / 2, view->height() / 2);
        tfd::test::hover(view, centre);
        QTRY_VERIFY(w.pluginContext().interaction().probe().has_value());
        const double value = w.pluginContext().interaction().probe()->value;
        QVERIFY(std::abs(value - 40.0) < 30.0);  // soft tissue at the centre of the phantom
        const float before = w.document().transferFunction1D()->evaluate(value).a;
        const int steps = w.document().undoStack()->count();
        QTest::mouseClick(view, Qt::LeftButton, {}, centre);
        QCOMPARE(w.document().undoStack()->count(), steps + 1);
        const auto* tf = w.document().transferFunction1D();
        QVERIFY(tf->table()[std::size_t(tf->binOf(value))].a > before + 0.1f);

        // The plane's slice is drawn as an inset at the top right: hovering it probes too, and a
        // click there raises the opacity as well.
        auto* insetWidget = view->findChild<QWidget*>(QStringLiteral("clippingPlaneInset"));
        QVERIFY(insetWidget && insetWidget->isVisible());
        const QPoint inset(insetWidget->width() / 2, insetWidget->width() / 2);
        w.pluginContext().interaction().setProbe(std::nullopt);
        tfd::test::hover(insetWidget, inset);
        QTRY_VERIFY(w.pluginContext().interaction().probe().has_value());
        QVERIFY(std::abs(w.pluginContext().interaction().probe()->voxel.y() - 32.f) < 1.5f);  // the plane y = 0 of the 64^3 sample
        const int before2 = w.document().undoStack()->count();
        QTest::mouseClick(insetWidget, Qt::LeftButton, {}, inset);
        QCOMPARE(w.document().undoStack()->count(), before2 + 1);
        QCOMPARE(w.document().viewState().camera, front);  // clicking the inset does not move the camera
        // The inset is drawn: grey levels of the slice where it sits, the background elsewhere.
        const QImage shown = view->grab().toImage();
        shown.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/clipping-inset.png"));
        const QColor insetCentre = shown.pixelColor(insetWidget->geometry().topLeft() + inset);
        QVERIFY2(insetCentre.red() == insetCentre.green() && insetCentre.red() > 40, qPrintable(insetCentre.name()));
        ClippingPlane off = w.document().viewState().clip();
        off.enabled = false;
        w.document().editClippingPlane(off, QStringLiteral("off"));
        QVERIFY(!insetWidget->isVisible());  // no plane, no inset
    }
};

QTEST_MAIN(TestSessionsWindow)
#include "test_sessions_window.moc"
