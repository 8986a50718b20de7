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
        ClippingPlane c = doc.viewState().clip;
        c.enabled = true;
        doc.editClippingPlane(c, QStringLiteral("Enable"));
        for (int i = 1; i <= 5; ++i) {
            c.offset = float(i);
            doc.editClippingPlane(c, QStringLiteral("Sweep"), EditPhase::Dragging);
        }
        doc.editClippingPlane(c, QStringLiteral("Sweep"), EditPhase::Finished);
        QCOMPARE(doc.undoStack()->count(), 2);
        QCOMPARE(doc.viewState().clip.offset, 5.f);
        doc.undoStack()->undo();
        QCOMPARE(doc.viewState().clip.offset, 0.f);
        QVERIFY(doc.viewState().clip.enabled);
        doc.undoStack()->undo();
        QVERIFY(!doc.viewState().clip.enabled);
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
        QVERIFY(!doc.viewState().clip.enabled);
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
