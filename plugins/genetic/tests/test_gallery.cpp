// The gallery driven with QTest clicks: boundary emphasis fills it with one tile per look (every
// boundary alone among them), parents are picked and evolved (they survive unchanged, thumbnails
// included), "More Like This" fills it with variations of one tile, a double-click opens level 2
// (an undo step and a history node), an edit there changes no tile, Back returns and Keep as New
// Tile adds the edit as a tile (both undoable), and the same seed and picks give the same gallery.
#include "GalleryPanel.h"

#include "PanelFixture.h"
#include "TestData.h"
#include "TransferFunction2D.h"
#include "tfd/HistoryTree.h"
#include "tfd/Occlusion.h"
#include "tfd/SamplePhantom.h"
#include "tfd/VolumeIO.h"

#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

using namespace tfd;
using namespace tfd::genetic;
using namespace tfd::boundary;
using tfd::genetic::GalleryPanel;

namespace {

struct Setup : test::PanelFixture<GalleryPanel> {
    explicit Setup(std::shared_ptr<Volume> volume, const QString& source = VolumeIO::sampleSource(48))
        : PanelFixture(std::move(volume), source, QSize(700, 600)) {
        panel->setCount(12);
        panel->setThumbnailSize(96);
        panel->show();
    }
    bool press(const char* button) {
        QSignalSpy ready(panel.get(), &GalleryPanel::thumbnailsReady);
        QTest::mouseClick(panel->findChild<QPushButton*>(QLatin1String(button)), Qt::LeftButton);
        return ready.count() > 0 || ready.wait(90000);
    }
    bool generate() { return press("boundaryEmphasisButton"); }
    bool evolve() { return press("evolveButton"); }
    void clickTile(int i) { QTest::mouseClick(panel->grid(), Qt::LeftButton, {}, panel->grid()->tileRect(i).center()); }
    int tiles() const { return int(panel->model().tiles().size()); }
};

}  // namespace

class TestGallery : public QObject {
    Q_OBJECT
    std::shared_ptr<Volume> m_volume = SamplePhantom::create(48);

private slots:
    void boundaryEmphasisGivesOneTilePerLook() {
        Setup s(m_volume);
        QVERIFY(QTest::qWaitForWindowExposed(s.panel.get()));
        QVERIFY(s.generate());
        QVERIFY2(s.tiles() >= 3 && s.tiles() <= 12, qPrintable(QString::number(s.tiles())));
        for (int i = 0; i < s.tiles(); ++i) QVERIFY(s.panel->grid()->hasImage(i));
        // No two tiles look the same, and near-duplicates were folded (counted) rather than shown.
        std::vector<genetic::LookSignature> looks;
        int folded = 0;
        for (const auto& t : s.panel->model().tiles()) {
            looks.push_back(genetic::LookSignature::of(t.thumbnail, QColor(24, 26, 32).rgb()));
            folded += t.count;
        }
        QVERIFY(folded > s.tiles());
        const int singles = int(std::count_if(s.panel->model().tiles().begin(), s.panel->model().tiles().end(), [](const auto& t) {
            return t.emphasis.size() == 1 && t.emphasis[0].kind == Emphasis::Kind::Boundary && t.emphasis[0].part == Emphasis::Part::Whole;
        }));
        QVERIFY(singles >= 1);
        QVERIFY(genetic::distinctLooks(looks) >= s.tiles() - singles);  // only boundaries' own views may repeat a look
    }

    void pickEvolveOpenEditBack() {
        Setup s(m_volume);
        QVERIFY(QTest::qWaitForWindowExposed(s.panel.get()));
        QVERIFY(s.generate());
        const int last = s.tiles() - 1;
        QVERIFY(last >= 2);
        s.clickTile(1);
        s.clickTile(last);
        QCOMPARE(s.panel->grid()->selection(), (std::set<int>{1, last}));
        s.clickTile(last);  // unselect
        s.clickTile(last);  // and select again
        const auto parentA = s.panel->population()[1], parentB = s.panel->population()[std::size_t(last)];
        const QImage thumbA = s.panel->thumbnails()[1];
        QVERIFY(s.evolve());
        QVERIFY(s.panel->population()[0]->equals(*parentA));
        QVERIFY(s.panel->population()[1]->equals(*parentB));
        QCOMPARE(s.panel->thumbnails()[0], thumbA);  // a parent's thumbnail travels with it
        QVERIFY(s.tiles() >= 3);
        for (int i = 2; i < s.tiles(); ++i) QVERIFY(!s.panel->population()[std::size_t(i)]->equals(*parentA));
        QVERIFY(s.panel->grid()->selection().empty());

        // Level 2 on tile 2: one undo step, a history node, the tile's TF in the main view.
        const auto before = s.panel->population();
        const auto tfBefore = s.doc.transferFunctionShared();
        const int undoBefore = s.doc.undoStack()->count();
        QTest::mouseDClick(s.panel->grid(), Qt::LeftButton, {}, s.panel->grid()->tileRect(2).center());
        QCOMPARE(s.panel->level(), 2);
        QCOMPARE(s.panel->editingIndex(), 2);
        QVERIFY(s.doc.transferFunction().equals(*before[2]));
        QCOMPARE(s.doc.undoStack()->count(), undoBefore + 1);
        QCOMPARE(s.doc.history()->size(), 1);
        auto edited = std::make_unique<TransferFunction1D>(*s.doc.transferFunction1D());
        edited->addPoint({0.0, {0, 1, 0, 1}});
        const TransferFunction1D expected = *edited;
        s.doc.editTransferFunction(std::move(edited), QStringLiteral("manual touch"));
        // Back: the tiles are as they were; the refined TF is in the history tree.
        QTest::mouseClick(s.panel->findChild<QPushButton*>(QStringLiteral("backToGalleryButton")), Qt::LeftButton);
        QCOMPARE(s.panel->level(), 1);
        QCOMPARE(s.tiles(), int(before.size()));
        for (int i = 0; i < s.tiles(); ++i) QVERIFY(s.panel->population()[std::size_t(i)]->equals(*before[std::size_t(i)]));
        QCOMPARE(s.doc.history()->size(), 2);
        QVERIFY(s.doc.transferFunction().equals(expected));  // the main view keeps the edit
        // Undo walks back through level 2 to level 1 and the TF before.
        s.doc.undoStack()->undo();
        QCOMPARE(s.panel->level(), 2);
        QCOMPARE(s.doc.history()->size(), 1);
        s.doc.undoStack()->undo();  // the edit
        QVERIFY(s.doc.transferFunction().equals(*before[2]));
        s.doc.undoStack()->undo();  // the opening
        QCOMPARE(s.panel->level(), 1);
        QVERIFY(s.doc.transferFunction().equals(*tfBefore));
        QCOMPARE(s.doc.history()->size(), 0);
        s.doc.undoStack()->redo();
        QCOMPARE(s.panel->level(), 2);

        // Keep as New Tile: the edit joins the gallery after the opened tile, with a thumbnail.
        auto again = std::make_unique<TransferFunction1D>(*s.doc.transferFunction1D());
        again->addPoint({1.0, {1, 0, 1, 1}});
        const TransferFunction1D kept = *again;
        s.doc.editTransferFunction(std::move(again), QStringLiteral("another touch"));
        QSignalSpy ready(s.panel.get(), &GalleryPanel::thumbnailsReady);
        QTest::mouseClick(s.panel->findChild<QPushButton*>(QStringLiteral("keepAsNewTileButton")), Qt::LeftButton);
        QCOMPARE(s.panel->level(), 1);
        QCOMPARE(s.tiles(), int(before.size()) + 1);
        QVERIFY(s.panel->population()[3]->equals(kept));
        QVERIFY(ready.wait(30000));
        QVERIFY(s.panel->grid()->hasImage(3));
        s.doc.undoStack()->undo();
        QCOMPARE(s.tiles(), int(before.size()));
        QCOMPARE(s.panel->level(), 2);

        // Picks go to the history tree, in one undo step.
        s.doc.undoStack()->undo();
        s.doc.undoStack()->undo();
        QCOMPARE(s.panel->level(), 1);
        const int nodes = s.doc.history()->size();
        s.clickTile(0);
        s.clickTile(2);
        s.panel->savePicksToHistory();
        QCOMPARE(s.doc.history()->size(), nodes + 2);
        s.doc.undoStack()->undo();
        QCOMPARE(s.doc.history()->size(), nodes);
    }

    void moreLikeThisFillsWithVariations() {
        Setup s(m_volume);
        QVERIFY(s.generate());
        s.clickTile(1);
        const auto original = s.panel->population()[1];
        const auto emphasis = s.panel->model().tiles()[1].emphasis;
        QVERIFY(s.press("moreLikeThisButton"));
        QVERIFY(s.panel->population()[0]->equals(*original));
        QVERIFY(s.tiles() >= 4);
        // Variations: most emphasise the same structures; none is a copy.
        int same = 0;
        for (int i = 1; i < s.tiles(); ++i) {
            QVERIFY(!s.panel->population()[std::size_t(i)]->equals(*original));
            same += s.panel->model().tiles()[std::size_t(i)].emphasis == emphasis;
        }
        QVERIFY(same >= 1);
    }

    // Issue 26 on ch2, with the 2D kind registered as the app has it: a tile shows what lies
    // inside (a buried design, captioned "inside"); a double-click opens it as a 2D TF over value
    // x occlusion at its radius, one undo step and a history node; Evolve on it varies it.
    void buriedTilesOnCh2() {
        TFD_REQUIRE_FILE(test::ch2Path(), "Debian's mricron-data");
        tf2d::registerKind();
        NullJobControl control;
        QString error;
        std::shared_ptr<Volume> ch2 = VolumeIO::open(test::ch2Path(), control, &error);
        QVERIFY2(ch2, qPrintable(error));
        Setup s(ch2, test::ch2Path());
        QVERIFY(QTest::qWaitForWindowExposed(s.panel.get()));
        QVERIFY(s.generate());
        int inside = -1;
        for (int i = 0; i < s.tiles() && inside < 0; ++i)
            if (s.panel->grid()->caption(i).startsWith(QLatin1String("inside"))) inside = i;
        QVERIFY2(inside >= 0, qPrintable(QStringLiteral("%1 tiles, none inside").arg(s.tiles())));
        const GalleryTile& tile = s.panel->model().tiles()[std::size_t(inside)];
        QVERIFY(tile.label.endsWith(QLatin1String(" inside")));
        QVERIFY(!tile.hidden);  // no 1D "Reveal" on it
        QCOMPARE(tile.tf->kind(), QStringLiteral("tf2d"));
        QVERIFY(s.doc.derived().find<DerivedField>(derived::occlusionKey(0, genetic::kBuriedRadius)));
        const int undoBefore = s.doc.undoStack()->count();
        QTest::mouseDClick(s.panel->grid(), Qt::LeftButton, {}, s.panel->grid()->tileRect(inside).center());
        QTRY_COMPARE(s.panel->model().level(), 2);
        QCOMPARE(s.doc.transferFunction().kind(), QStringLiteral("tf2d"));
        QVERIFY(s.doc.transferFunction().equals(*tile.tf));
        QCOMPARE(s.doc.undoStack()->count(), undoBefore + 1);
        QCOMPARE(s.doc.history()->size(), 1);
        s.doc.undoStack()->undo();
        QTRY_COMPARE(s.panel->model().level(), 1);
        // Picked and evolved: children of the buried tile, each still over value x occlusion.
        s.clickTile(inside);
        QVERIFY(s.evolve());
        QVERIFY(s.tiles() >= 2);
        int differ = 0;
        for (const auto& t : s.panel->model().tiles()) {
            QCOMPARE(t.tf->kind(), QStringLiteral("tf2d"));
            differ += !t.tf->equals(*tile.tf);
        }
        QVERIFY(differ >= 1);
        tfd::TransferFunction::unregisterKind(tf2d::TransferFunction2D::kindName());
    }

    void sameSeedSameGallery() {
        Setup a(m_volume), b(m_volume);
        a.panel->setSeed(77);
        b.panel->setSeed(77);
        QVERIFY(a.generate());
        QVERIFY(b.generate());
        QCOMPARE(a.tiles(), b.tiles());
        for (auto* s : {&a, &b}) {
            s->clickTile(0);
            s->clickTile(2);
            QVERIFY(s->evolve());
        }
        QCOMPARE(a.tiles(), b.tiles());
        for (int i = 0; i < a.tiles(); ++i) QVERIFY(a.panel->population()[std::size_t(i)]->equals(*b.panel->population()[std::size_t(i)]));
        Setup c(m_volume);
        c.panel->setSeed(78);
        QVERIFY(c.generate());
        bool differs = c.tiles() != a.tiles();
        for (int i = 0; i < std::min(a.tiles(), c.tiles()); ++i)
            differs = differs || !c.panel->population()[std::size_t(i)]->equals(*a.panel->population()[std::size_t(i)]);
        QVERIFY(differs);
    }

    void stateRoundTrips() {
        Setup a(m_volume);
        QVERIFY(a.generate());
        a.clickTile(1);
        a.panel->setPalette(QStringLiteral("tissue"));
        const QJsonObject state = a.panel->saveState();
        Setup b(m_volume);
        QSignalSpy ready(b.panel.get(), &GalleryPanel::thumbnailsReady);
        b.panel->restoreState(state);
        QCOMPARE(b.panel->grid()->selection(), (std::set<int>{1}));
        QCOMPARE(b.tiles(), a.tiles());
        for (int i = 0; i < a.tiles(); ++i) {
            QVERIFY(a.panel->population()[std::size_t(i)]->equals(*b.panel->population()[std::size_t(i)]));
            QCOMPARE(b.panel->model().tiles()[std::size_t(i)].count, a.panel->model().tiles()[std::size_t(i)].count);
            QCOMPARE(b.panel->model().tiles()[std::size_t(i)].emphasis, a.panel->model().tiles()[std::size_t(i)].emphasis);
        }
        QCOMPARE(b.panel->saveState().value("palette").toString(), QStringLiteral("tissue"));
        QVERIFY(ready.wait(30000));
    }
};

QTEST_MAIN(TestGallery)
#include "test_gallery.moc"
