// The document and its commands: undo/redo of every command, drags merged into one step, macro
// guards, the history tree (with a non-1D TF kind), and sessions.
#include "tfd/Commands.h"
#include "tfd/HostContext.h"
#include "tfd/JobRunner.h"
#include "tfd/SamplePhantom.h"
#include "tfd/Session.h"
#include "tfd/TransferFunction1D.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace tfd;

namespace {

// A stand-in for the SOM designer's map-space TF: the model must not assume only 1D.
class MapTf final : public TransferFunction {
public:
    explicit MapTf(double s = 0.1) : sigma(s) {}
    double sigma;
    QString kind() const override { return QStringLiteral("test-map"); }
    std::unique_ptr<TransferFunction> clone() const override { return std::make_unique<MapTf>(*this); }
    QJsonObject toJson() const override { return {{"kind", kind()}, {"sigma", sigma}}; }
    bool equals(const TransferFunction& o) const override {
        auto* m = dynamic_cast<const MapTf*>(&o);
        return m && m->sigma == sigma;
    }
    Classification classify(const ClassifyContext&) const override { return Classification::refused(QStringLiteral("a test kind")); }
};

// Counts its classifications: the host and the views share one per change.
int g_classified = 0;
class CountingTf final : public TransferFunction {
public:
    QString kind() const override { return QStringLiteral("test-count"); }
    std::unique_ptr<TransferFunction> clone() const override { return std::make_unique<CountingTf>(); }
    QJsonObject toJson() const override { return {{"kind", kind()}}; }
    bool equals(const TransferFunction& o) const override { return o.kind() == kind(); }
    Classification classify(const ClassifyContext& c) const override {
        ++g_classified;
        return TransferFunction1D(c.volume.primary().range()).classify(c);
    }
};

std::unique_ptr<TransferFunction1D> withPoint(const Document& doc, double value, float alpha) {
    auto tf = std::make_unique<TransferFunction1D>(*doc.transferFunction1D());
    tf->addPoint({value, {1, 1, 1, alpha}});
    return tf;
}

QImage solid(QColor c) {
    QImage img(8, 6, QImage::Format_RGB32);
    img.fill(c);
    return img;
}

}  // namespace

class TestDocument : public QObject {
    Q_OBJECT
    std::shared_ptr<Volume> m_volume = SamplePhantom::create(24);

private slots:
    void initTestCase() {
        TransferFunction::registerKind(QStringLiteral("test-map"), [](const QJsonObject& j, QString*) {
            return std::unique_ptr<TransferFunction>(std::make_unique<MapTf>(j.value("sigma").toDouble()));
        });
    }

    void openingAVolumeStartsOver() {
        Document doc;
        QSignalSpy volumeSpy(&doc, &Document::volumeChanged);
        doc.setVolume(m_volume, QStringLiteral("sample:24"));
        QCOMPARE(volumeSpy.count(), 1);
        QVERIFY(doc.transferFunction1D());
        QCOMPARE(doc.transferFunction1D()->range(), m_volume->primary().range());
        doc.editTransferFunction(withPoint(doc, 0.0, 0.5), QStringLiteral("edit"));
        doc.saveToHistory({});
        doc.setVolume(m_volume, QStringLiteral("sample:24"));
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(doc.history()->isEmpty());
    }

    void transferFunctionEditUndoRedo() {
        Document doc;
        doc.setVolume(m_volume, QStringLiteral("sample:24"));
        const auto original = doc.transferFunction().clone();
        QSignalSpy spy(&doc, &Document::transferFunctionChanged);
        doc.editTransferFunction(withPoint(doc, 100.0, 0.7f), QStringLiteral("Add point"));
        QCOMPARE(spy.count(), 1);
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Add point"));
        const auto edited = doc.transferFunction().clone();
        QVERIFY(!edited->equals(*original));
        doc.undoStack()->undo();
        QVERIFY(doc.transferFunction().equals(*original));
        doc.undoStack()->redo();
        QVERIFY(doc.transferFunction().equals(*edited));
    }

    void dragMergesIntoOneCommand() {
        Document doc;
        doc.setVolume(m_volume, QStringLiteral("sample:24"));
        const auto original = doc.transferFunction().clone();
        for (int i = 0; i < 20; ++i) doc.editTransferFunction(withPoint(doc, -500.0 + 10 * i, 0.3f), QStringLiteral("Drag"), EditPhase::Dragging);
        doc.editTransferFunction(withPoint(doc, 0.0, 0.3f), QStringLiteral("Drag"), EditPhase::Finished);
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(int(doc.transferFunction1D()->points().size()), int(static_cast<const TransferFunction1D&>(*original).points().size()) + 21);
        doc.undoStack()->undo();
        QVERIFY(doc.transferFunction().equals(*original));
        // A new drag after the finished one is a separate step.
        doc.undoStack()->redo();
        doc.editTransferFunction(withPoint(doc, 5.0, 0.1f), QStringLiteral("Drag 2"), EditPhase::Dragging);
        doc.editTransferFunction(withPoint(doc, 6.0, 0.1f), QStringLiteral("Drag 2"), EditPhase::Finished);
        QCOMPARE(doc.undoStack()->count(), 2);
        // A single edit arriving mid-drag (a probe click, say) is a step of its own; the drag goes on.
        doc.editTransferFunction(withPoint(doc, 9.0, 0.1f), QStringLiteral("Drag 3"), EditPhase::Dragging);
        doc.editTransferFunction(withPoint(doc, 9.5, 0.1f), QStringLiteral("Click"));
        doc.editTransferFunction(withPoint(doc, 9.7, 0.1f), QStringLiteral("Drag 3"), EditPhase::Dragging);
        QCOMPARE(doc.undoStack()->count(), 5);
        doc.undoStack()->undo();
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Click"));  // the click kept its own step
        doc.undoStack()->redo();
        doc.editTransferFunction(withPoint(doc, 9.8, 0.1f), QStringLiteral("Drag 3"), EditPhase::Dragging);
        doc.editTransferFunction(withPoint(doc, 9.9, 0.1f), QStringLiteral("Drag 3"), EditPhase::Finished);
        QCOMPARE(doc.undoStack()->count(), 5);  // Finished merges into the drag's latest step
        // Single edits never merge.
        doc.editTransferFunction(withPoint(doc, 7.0, 0.1f), QStringLiteral("One"));
        doc.editTransferFunction(withPoint(doc, 8.0, 0.1f), QStringLiteral("Two"));
        QCOMPARE(doc.undoStack()->count(), 7);
    }

    void editThatChangesNothingLeavesNoStep() {
        Document doc;
        doc.setVolume(m_volume, QStringLiteral("sample:24"));
        doc.editTransferFunction(doc.transferFunction().clone(), QStringLiteral("nothing"));
        QCOMPARE(doc.undoStack()->count(), 0);
        // A drag that returns to where it started leaves nothing either.
        const auto start = doc.transferFunction().clone();
        doc.editTransferFunction(withPoint(doc, 1.0, 0.2f), QStringLiteral("wiggle"), EditPhase::Dragging);
        doc.editTransferFunction(start->clone(), QStringLiteral("wiggle"), EditPhase::Finished);
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(doc.transferFunction().equals(*start));
    }

    void clippingPlaneCommands() {
        Document doc;
        doc.setVolume(m_volume, QStringLiteral("sample:24"));
        ClippingPlane c = doc.viewState().clip();
        c.enabled = true;
        doc.editClippingPlane(c, QStringLiteral("Enable"));
        for (int i = 1; i <= 5; ++i) {
            c.offset = float(i);
            doc.editClippingPlane(c, QStringLiteral("Sweep"), EditPhase::Dragging);
        }
        doc.editClippingPlane(c, QStringLiteral("Sweep"), EditPhase::Finished);
        QCOMPARE(doc.undoStack()->count(), 2);
        QCOMPARE(doc.viewState().clip().offset, 5.f);
        doc.undoStack()->undo();
        QCOMPARE(doc.viewState().clip().offset, 0.f);
        QVERIFY(doc.viewState().clip().enabled);
        doc.undoStack()->undo();
        QVERIFY(!doc.viewState().clip().enabled);
    }

    // The cropping box: undoable, a drag one step, normalised (bounds ordered and within the
    // volume), saved in sessions; voxel ranges round-trip through the fractions.
    void cropBoxCommands() {
        Document doc;
        doc.setVolume(m_volume, QStringLiteral("sample:24"));
        CropBox box = doc.viewState().crop;
        QVERIFY(!box.enabled && box.isTrivial());
        box.enabled = true;
        doc.editCropBox(box, QStringLiteral("Show"));
        QVERIFY(doc.viewState().crop.enabled && doc.viewState().crop.isTrivial());
        for (int i = 1; i <= 4; ++i) {
            box.upper.setZ(1.f - 0.1f * float(i));
            doc.editCropBox(box, QStringLiteral("Drag"), EditPhase::Dragging);
        }
        doc.editCropBox(box, QStringLiteral("Drag"), EditPhase::Finished);
        QCOMPARE(doc.undoStack()->count(), 2);
        QVERIFY(std::abs(doc.viewState().crop.upper.z() - 0.6f) < 1e-6f);
        QVERIFY(!doc.viewState().crop.isTrivial());
        doc.undoStack()->undo();
        QCOMPARE(doc.viewState().crop.upper.z(), 1.f);
        doc.undoStack()->redo();
        // Out-of-order and out-of-range bounds are put right.
        CropBox wild = doc.viewState().crop;
        wild.lower = QVector3D(0.8f, -3.f, 0.5f);
        wild.upper = QVector3D(0.2f, 7.f, 0.5f);
        doc.editCropBox(wild, QStringLiteral("Wild"));
        QCOMPARE(doc.viewState().crop.lower, QVector3D(0.2f, 0.f, 0.5f));
        QCOMPARE(doc.viewState().crop.upper, QVector3D(0.8f, 1.f, 0.5f));
        // Voxel ranges: first and last voxel kept, through fractions and back.
        const std::array<int, 3> dims{24, 24, 24};
        const std::array<int, 6> range{3, 20, 0, 23, 10, 10};
        const CropBox fromRange = CropBox::fromVoxelRange(range, dims);
        QCOMPARE(fromRange.voxelRange(dims), range);
        QVERIFY(fromRange.enabled && fromRange.keepInside);
        // What the renderers test: voxel 3's centre is in, voxel 2's is out.
        const QVector3D half(12.f, 12.f, 12.f);  // 24 voxels of 1 mm
        QVERIFY(fromRange.contains(QVector3D(3.5f - 12.f, 0.f, 10.5f - 12.f), half));
        QVERIFY(!fromRange.contains(QVector3D(2.5f - 12.f, 0.f, 10.5f - 12.f), half));
        CropBox scoop = fromRange;
        scoop.keepInside = false;
        QVERIFY(scoop.removes(QVector3D(3.5f - 12.f, 0.f, 10.5f - 12.f), half));
        QVERIFY(!scoop.removes(QVector3D(2.5f - 12.f, 0.f, 10.5f - 12.f), half));
        // JSON: what sessions store.
        QCOMPARE(CropBox::fromJson(scoop.toJson()), scoop);
        ViewState view = doc.viewState();
        view.crop = scoop;
        QCOMPARE(ViewState::fromJson(view.toJson()), view);
        QVERIFY(!ViewState{}.toJson().contains(QStringLiteral("crop")));  // older sessions' shape stays
    }

    // Several clipping planes: editing "the" plane edits the active one; any-removes against
    // all-remove; sessions keep every plane, and a session of one plane keeps its old shape.
    void severalClippingPlanes() {
        Document doc;
        doc.setVolume(m_volume, QStringLiteral("sample:24"));
        ClippingPlanes planes = doc.viewState().clipping;
        QCOMPARE(int(planes.planes.size()), 1);
        ClippingPlane x, y;
        x.enabled = y.enabled = true;
        x.normal = QVector3D(1, 0, 0);
        y.normal = QVector3D(0, 1, 0);
        planes.planes = {x, y};
        planes.active = 1;
        doc.editClippingPlanes(planes, QStringLiteral("two"));
        ClippingPlane moved = doc.viewState().clip();
        QCOMPARE(moved, y);
        moved.offset = 3.f;
        doc.editClippingPlane(moved, QStringLiteral("move the active one"));
        QCOMPARE(doc.viewState().clipping.planes[0], x);
        QCOMPARE(doc.viewState().clipping.planes[1].offset, 3.f);
        // (5, 5, 0) is removed by both planes, (5, -5, 0) by x only, (-5, -5, 0) by neither.
        const ClippingPlanes& now = doc.viewState().clipping;
        QVERIFY(now.removes({5, 5, 0}) && now.removes({5, -5, 0}) && !now.removes({-5, -5, 0}));
        ClippingPlanes wedge = now;
        wedge.combination = ClippingPlanes::Combination::AllRemove;
        QVERIFY(wedge.removes({5, 5, 0}) && !wedge.removes({5, -5, 0}) && !wedge.removes({-5, -5, 0}));
        wedge.planes[0].enabled = false;  // the planes that are on decide
        QVERIFY(wedge.removes({-5, 5, 0}));
        QCOMPARE(x.flipped().flipped(), x);
        QVERIFY(x.flipped().removes({-5, 0, 0}) && !x.flipped().removes({5, 0, 0}));
        // JSON: every plane, the active one, the combination; a lone plane as before ("clip" only).
        ViewState view = doc.viewState();
        view.clipping = wedge;
        QCOMPARE(ViewState::fromJson(view.toJson()), view);
        QVERIFY(!ViewState{}.toJson().contains(QStringLiteral("planes")));
        QJsonObject old = ViewState{}.toJson();
        old.insert(QStringLiteral("clip"), x.toJson());
        QCOMPARE(ViewState::fromJson(old).clip(), x);
        // More than six, or an active index off the list, are put right.
        ClippingPlanes many;
        many.planes.assign(9, x);
        many.active = 12;
        doc.editClippingPlanes(many, QStringLiteral("many"));
        QCOMPARE(int(doc.viewState().clipping.planes.size()), ClippingPlanes::kMaxPlanes);
        QCOMPARE(doc.viewState().clipping.active, ClippingPlanes::kMaxPlanes - 1);
        doc.undoStack()->undo();
        QCOMPARE(int(doc.viewState().clipping.planes.size()), 2);
    }

    void cameraIsNavigationNotAnEdit() {
        Document doc;
        Camera cam;
        cam.azimuth = 90;
        doc.setCamera(cam);
        QCOMPARE(doc.viewState().camera.azimuth, 90.f);
        QCOMPARE(doc.undoStack()->count(), 0);
    }

    void macroGuardGroupsEdits() {
        Document doc;
        doc.setVolume(m_volume, QStringLiteral("sample:24"));
        const auto original = doc.transferFunction().clone();
        {
            UndoMacroGuard guard(doc.undoStack(), QStringLiteral("Compound"));
            doc.editTransferFunction(withPoint(doc, 1.0, 0.1f), QStringLiteral("a"));
            doc.editTransferFunction(withPoint(doc, 2.0, 0.2f), QStringLiteral("b"));
            ClippingPlane c;
            c.enabled = true;
            doc.editClippingPlane(c, QStringLiteral("c"));
        }
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Compound"));
        doc.undoStack()->undo();
        QVERIFY(doc.transferFunction().equals(*original));
        QVERIFY(!doc.viewState().clip().enabled);
    }

    void historyAddRestoreDeleteAreUndoable() {
        Document doc;
        doc.setVolume(m_volume, QStringLiteral("sample:24"));
        const auto tfA = doc.transferFunction().clone();
        const int a = doc.saveToHistory(solid(Qt::red), QStringLiteral("A"));
        doc.editTransferFunction(withPoint(doc, 50.0, 0.9f), QStringLiteral("edit"));
        const auto tfB = doc.transferFunction().clone();
        const int b = doc.saveToHistory(solid(Qt::green), QStringLiteral("B"));
        const int c = doc.saveToHistory(solid(Qt::blue), QStringLiteral("C"));
        const HistoryTree& tree = *doc.history();
        QCOMPARE(tree.size(), 3);
        QCOMPARE(tree.node(b)->parent, a);
        QCOMPARE(tree.node(c)->parent, b);
        QCOMPARE(tree.currentId(), c);

        doc.restoreHistoryNode(a);
        QVERIFY(doc.transferFunction().equals(*tfA));
        QCOMPARE(tree.currentId(), a);
        const int d = doc.saveToHistory(solid(Qt::yellow), QStringLiteral("D"));  // a second branch under A
        QCOMPARE(tree.node(d)->parent, a);
        QCOMPARE(tree.node(a)->children.size(), std::size_t(2));

        doc.deleteHistoryBranch(b);
        QCOMPARE(tree.size(), 2);
        QVERIFY(!tree.node(c));
        doc.undoStack()->undo();  // branch back, in its place
        QCOMPARE(tree.size(), 4);
        QCOMPARE(tree.node(a)->children.front(), b);
        QCOMPARE(tree.node(c)->snapshot.pixelColor(0, 0), QColor(Qt::blue));
        doc.undoStack()->undo();  // save D undone
        QVERIFY(!tree.node(d));
        doc.undoStack()->undo();  // restore of A undone: TF and current node come back
        QVERIFY(doc.transferFunction().equals(*tfB));
        QCOMPARE(tree.currentId(), c);
        doc.undoStack()->redo();
        doc.undoStack()->redo();
        QCOMPARE(tree.node(d)->label, QStringLiteral("D"));  // the same id again after redo
    }

    void historyHoldsAnyTfKindAndRoundTrips() {
        HistoryTree tree;
        const int r = tree.addNode(-1, std::make_shared<TransferFunction1D>(ValueRange{0, 10}), solid(Qt::red), QStringLiteral("root"));
        const int m = tree.addNode(r, std::make_shared<MapTf>(0.25), solid(Qt::cyan), QStringLiteral("map"));
        tree.setCurrent(m);
        QString error;
        HistoryTree back;
        QVERIFY2(back.fromJson(tree.toJson(), &error), qPrintable(error));
        QCOMPARE(back.size(), 2);
        QCOMPARE(back.currentId(), m);
        QCOMPARE(back.node(m)->tf->kind(), QStringLiteral("test-map"));
        QVERIFY(back.node(m)->tf->equals(MapTf(0.25)));
        QCOMPARE(back.node(m)->snapshot.pixelColor(3, 3), QColor(Qt::cyan));
        QCOMPARE(back.node(m)->parent, r);
        // A broken tree is refused and leaves the target untouched.
        QJsonObject broken = tree.toJson();
        broken["nodes"] = QJsonArray{QJsonObject{{"id", 5}, {"parent", 99}, {"tf", TransferFunction1D().toJson()}}};
        QVERIFY(!back.fromJson(broken, &error));
        QVERIFY(error.contains(QStringLiteral("99")));
        QCOMPARE(back.size(), 2);
    }

    void sessionRoundTrip() {
        QTemporaryDir dir;
        Document doc;
        doc.setVolume(m_volume, QStringLiteral("sample:24"));
        doc.editTransferFunction(withPoint(doc, 123.0, 0.4f), QStringLiteral("edit"));
        doc.saveToHistory(solid(Qt::magenta), QStringLiteral("kept"));
        Camera cam;
        cam.azimuth = 75;
        cam.zoom = 2;
        doc.setCamera(cam);
        const QString path = dir.filePath(QStringLiteral("s.tfds"));
        QString error;
        QVERIFY2(Session::save(doc, path, &error), qPrintable(error));

        auto contents = Session::load(path, &error);
        QVERIFY2(contents, qPrintable(error));
        QCOMPARE(contents->volumeSource, QStringLiteral("sample:24"));
        Document other;
        other.setVolume(m_volume, contents->volumeSource);
        QVERIFY2(Session::apply(std::move(*contents), other, &error), qPrintable(error));
        QVERIFY(other.transferFunction().equals(doc.transferFunction()));
        QCOMPARE(other.viewState(), doc.viewState());
        QCOMPARE(other.history()->size(), 1);
        QCOMPARE(other.history()->node(other.history()->roots()[0])->label, QStringLiteral("kept"));
    }

    // Crop to box is one undoable step that keeps the TF; a session saved after it crops its
    // freshly opened source the same way, so the checksum matches and the view applies.
    void cropToBoxAndItsSession() {
        Document doc;
        doc.setVolume(m_volume, QStringLiteral("sample:24"));
        doc.editTransferFunction(withPoint(doc, 123.0, 0.4f), QStringLiteral("edit"));
        ClippingPlane plane;
        plane.enabled = true;
        plane.normal = QVector3D(1, 0, 0);
        plane.offset = 2.f;
        doc.editClippingPlane(plane, QStringLiteral("clip"));
        const std::array<int, 6> range{4, 15, 0, 23, 6, 20};
        const auto tf = doc.transferFunctionShared();
        doc.cropVolume(cropVolume(*m_volume, range), range, QStringLiteral("Crop to box"));
        QCOMPARE(doc.volume()->dimensions(), (Volume::Dimensions{12, 24, 15}));
        QCOMPARE(doc.volume()->primary().value(doc.volume()->index(0, 3, 0)), m_volume->primary().value(m_volume->index(4, 3, 6)));
        const auto& s = m_volume->spacing();
        QCOMPARE(doc.volume()->origin()[0], m_volume->origin()[0] + 4 * s[0]);  // identity direction
        // The plane stays put in the patient: x = 2 mm from the old centre is 2 - (10 - 12) mm from the new one.
        QVERIFY(std::abs(doc.viewState().clip().offset - float(2.0 - (10.0 - 12.0) * s[0])) < 1e-4f);
        QCOMPARE(doc.transferFunctionShared(), tf);
        QCOMPARE(doc.undoStack()->count(), 3);
        QVERIFY(doc.sourceCrop() == std::optional(range));
        // A crop of the crop is in the source's grid.
        const std::array<int, 6> inner{1, 10, 0, 23, 0, 14};
        doc.cropVolume(cropVolume(*doc.volume(), inner), inner, QStringLiteral("again"));
        QVERIFY(doc.sourceCrop() == std::optional(std::array<int, 6>{5, 14, 0, 23, 6, 20}));
        doc.undoStack()->undo();
        QVERIFY(doc.sourceCrop() == std::optional(range));

        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("cropped.tfds"));
        QString error;
        QVERIFY2(Session::save(doc, path, &error), qPrintable(error));
        auto contents = Session::load(path, &error);
        QVERIFY2(contents, qPrintable(error));
        QVERIFY(contents->volumeCrop == std::optional(range));
        Document other;
        other.setVolume(m_volume, contents->volumeSource);
        QVERIFY2(Session::cropAsSaved(*contents, other, &error), qPrintable(error));
        QCOMPARE(other.volumeChecksum(), contents->volumeChecksum);
        QVERIFY2(Session::apply(std::move(*contents), other, &error), qPrintable(error));
        QCOMPARE(other.viewState(), doc.viewState());
        // A crop that does not fit the volume is refused by name.
        auto again = Session::load(path, &error);
        Document small;
        small.setVolume(cropVolume(*m_volume, {0, 9, 0, 9, 0, 9}), QStringLiteral("sample:10"));
        QVERIFY(!Session::cropAsSaved(*again, small, &error));
        QVERIFY2(error.contains(QLatin1String("does not fit")), qPrintable(error));
    }

    void sessionErrorsAreClear() {
        QTemporaryDir dir;
        QString error;
        QVERIFY(!Session::load(dir.filePath(QStringLiteral("missing.tfds")), &error));
        QVERIFY(error.contains(QStringLiteral("missing.tfds")));

        auto write = [&](const QByteArray& bytes) {
            QString p = dir.filePath(QStringLiteral("x.tfds"));
            QFile f(p);
            f.open(QIODevice::WriteOnly);
            f.write(bytes);
            return p;
        };
        QVERIFY(!Session::load(write("not json at all"), &error));
        QVERIFY(error.contains(QStringLiteral("not a TF Designer session")));
        QVERIFY(!Session::load(write(R"({"format":"tfdesigner-session","version":99})"), &error));
        QVERIFY(error.contains(QStringLiteral("newer")));
        QVERIFY(!Session::load(write(R"({"format":"tfdesigner-session","version":1,"transferFunction":{"kind":"tf1d","range":[3,1]}})"), &error));
        QVERIFY(error.contains(QStringLiteral("transfer function")));
    }

    void saveToAnUnwritablePlaceSaysWhere() {
        Document doc;
        doc.setVolume(m_volume, QStringLiteral("sample:24"));
        QString error;
        const QString path = QStringLiteral("/nonexistent-folder/session.tfds");
        QVERIFY(!Session::save(doc, path, &error));
        QVERIFY(error.contains(path));
    }

    // Each change of the displayed TF is classified once: the host (which prepares what a
    // classification waits for) and every view share InteractionState's.
    void theDisplayedTfIsClassifiedOncePerChange() {
        Document doc;
        JobRunner jobs;
        HostContext host(doc, jobs);
        InteractionState& interaction = host.interaction();
        doc.setVolume(m_volume, QStringLiteral("sample:24"));
        g_classified = 0;
        doc.editTransferFunction(std::make_unique<CountingTf>(), QStringLiteral("count"));
        QCOMPARE(g_classified, 1);                                 // the host asked, on the change
        const auto first = interaction.displayedClassification();  // a view asks
        QVERIFY(first && first->drawable());
        QCOMPARE(interaction.displayedClassification(), first);  // another view
        QCOMPARE(g_classified, 1);
        // A preview is its own classification, and the document's comes back after it.
        interaction.setPreviewTransferFunction(std::make_shared<CountingTf>());
        QCOMPARE(g_classified, 2);
        interaction.setPreviewTransferFunction(nullptr);
        QCOMPARE(g_classified, 3);
        QVERIFY(interaction.displayedClassification() != first);
        QCOMPARE(g_classified, 3);
        // New derived data may make a refused classification drawable: classified again once.
        doc.derived().insert(doc.volume(), QStringLiteral("k"),
                             std::make_shared<DerivedField>(m_volume->dimensions(), 1, DerivedField::Storage::Float32));
        QCoreApplication::processEvents();  // the document says so queued
        (void)interaction.displayedClassification();
        QCOMPARE(g_classified, 4);
        (void)interaction.displayedClassification();
        QCOMPARE(g_classified, 4);
        // No volume, nothing to classify.
        doc.setVolume(nullptr, {});
        QVERIFY(!interaction.displayedClassification());
    }
};

QTEST_GUILESS_MAIN(TestDocument)
#include "test_document.moc"
