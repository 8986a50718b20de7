// The gallery driven with QTest clicks: boundary emphasis fills it, parents are picked and
// evolved (they survive unchanged, thumbnails included), a double-click opens level 2, an edit
// there changes that tile only, and the same seed and picks give the same gallery.
#include "GalleryPanel.h"

#include "tfd/HostContext.h"
#include "tfd/SamplePhantom.h"
#include "tfd/VolumeIO.h"

#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

using namespace tfd;
using tfd::plugins::GalleryPanel;

namespace {

struct Setup {
    Document doc;
    JobRunner jobs;
    HostContext context{doc, jobs};
    std::unique_ptr<GalleryPanel> panel;
    explicit Setup(std::shared_ptr<Volume> volume) {
        doc.setVolume(std::move(volume), VolumeIO::sampleSource(48));
        panel = std::make_unique<GalleryPanel>(context);
        panel->setCount(12);
        panel->resize(700, 600);
        panel->show();
    }
    bool generate() {
        QSignalSpy ready(panel.get(), &GalleryPanel::thumbnailsReady);
        QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("boundaryEmphasisButton")), Qt::LeftButton);
        return ready.wait(60000);
    }
    void clickTile(int i) { QTest::mouseClick(panel->grid(), Qt::LeftButton, {}, panel->grid()->tileRect(i).center()); }
    bool evolve() {
        QSignalSpy ready(panel.get(), &GalleryPanel::thumbnailsReady);
        QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("evolveButton")), Qt::LeftButton);
        return ready.count() > 0 || ready.wait(60000);
    }
};

}  // namespace

class TestGallery : public QObject {
    Q_OBJECT
    std::shared_ptr<Volume> m_volume = SamplePhantom::create(48);

private slots:
    void pickEvolveOpenEditBack() {
        Setup s(m_volume);
        QVERIFY(QTest::qWaitForWindowExposed(s.panel.get()));
        QVERIFY(s.generate());
        QCOMPARE(int(s.panel->population().size()), 12);
        for (int i = 0; i < 12; ++i) QVERIFY(s.panel->grid()->hasImage(i));
        // The TFs differ from each other: the gallery is a choice.
        QVERIFY(!s.panel->population()[0].equals(s.panel->population()[1]));

        s.clickTile(2);
        s.clickTile(7);
        QCOMPARE(s.panel->grid()->selection(), (std::set<int>{2, 7}));
        s.clickTile(7);  // unselect
        s.clickTile(7);  // and select again
        const auto parentA = s.panel->population()[2], parentB = s.panel->population()[7];
        const QImage thumbA = s.panel->thumbnails()[2];
        QVERIFY(s.evolve());
        QVERIFY(s.panel->population()[0].equals(parentA));
        QVERIFY(s.panel->population()[1].equals(parentB));
        QCOMPARE(s.panel->thumbnails()[0], thumbA);  // a parent's thumbnail travels with it
        for (int i = 2; i < 12; ++i) QVERIFY(!s.panel->population()[std::size_t(i)].equals(parentA));
        QVERIFY(s.panel->grid()->selection().empty());

        // Level 2 on tile 5, an edit there, back to the gallery.
        const auto before = s.panel->population();
        QTest::mouseDClick(s.panel->grid(), Qt::LeftButton, {}, s.panel->grid()->tileRect(5).center());
        QCOMPARE(s.panel->level(), 2);
        QCOMPARE(s.panel->editingIndex(), 5);
        QVERIFY(s.doc.transferFunction().equals(before[5]));
        auto edited = std::make_unique<TransferFunction1D>(*s.doc.transferFunction1D());
        edited->addPoint({0.0, {0, 1, 0, 1}});
        const TransferFunction1D expected = *edited;
        s.doc.editTransferFunction(std::move(edited), QStringLiteral("manual touch"));
        for (int i = 0; i < 12; ++i) QVERIFY(s.panel->population()[std::size_t(i)].equals(before[std::size_t(i)]));  // untouched so far
        QSignalSpy ready(s.panel.get(), &GalleryPanel::thumbnailsReady);
        QTest::mouseClick(s.panel->findChild<QPushButton*>(QStringLiteral("backToGalleryButton")), Qt::LeftButton);
        QCOMPARE(s.panel->level(), 1);
        QVERIFY(s.panel->population()[5].equals(expected));
        for (int i = 0; i < 12; ++i)
            if (i != 5) QVERIFY(s.panel->population()[std::size_t(i)].equals(before[std::size_t(i)]));
        QVERIFY(ready.wait(30000));

        // Picks go to the history tree, in one undo step.
        s.clickTile(0);
        s.clickTile(5);
        s.panel->savePicksToHistory();
        QCOMPARE(s.doc.history()->size(), 2);
        QVERIFY(!s.doc.history()->node(s.doc.history()->roots()[0])->snapshot.isNull());
        s.doc.undoStack()->undo();
        QCOMPARE(s.doc.history()->size(), 0);
    }

    void sameSeedSameGallery() {
        Setup a(m_volume), b(m_volume);
        a.panel->setSeed(77);
        b.panel->setSeed(77);
        QVERIFY(a.generate());
        QVERIFY(b.generate());
        for (auto* s : {&a, &b}) {
            s->clickTile(1);
            s->clickTile(4);
            QVERIFY(s->evolve());
        }
        for (int i = 0; i < 12; ++i) QVERIFY(a.panel->population()[std::size_t(i)].equals(b.panel->population()[std::size_t(i)]));
        Setup c(m_volume);
        c.panel->setSeed(78);
        QVERIFY(c.generate());
        bool differs = false;
        for (int i = 0; i < 12; ++i) differs = differs || !c.panel->population()[std::size_t(i)].equals(a.panel->population()[std::size_t(i)]);
        QVERIFY(differs);
    }

    void stateRoundTrips() {
        Setup a(m_volume);
        QVERIFY(a.generate());
        a.clickTile(3);
        const QJsonObject state = a.panel->saveState();
        Setup b(m_volume);
        QSignalSpy ready(b.panel.get(), &GalleryPanel::thumbnailsReady);
        b.panel->restoreState(state);
        QCOMPARE(b.panel->grid()->selection(), (std::set<int>{3}));
        for (int i = 0; i < 12; ++i) QVERIFY(a.panel->population()[std::size_t(i)].equals(b.panel->population()[std::size_t(i)]));
        QVERIFY(ready.wait(30000));
    }
};

QTEST_MAIN(TestGallery)
#include "test_gallery.moc"
