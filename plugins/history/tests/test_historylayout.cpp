// The history tree's layout for the graph view: 200 nodes, no two in one place, parents centred
// over their children, one row per depth.
#include "HistoryLayout.h"
#include "tfd/TransferFunction1D.h"

#include <QRandomGenerator>
#include <QTest>

#include <map>
#include <set>

using namespace tfd;
using namespace tfd::history;

class TestHistoryLayout : public QObject {
    Q_OBJECT
private slots:
    void historyLayoutHas200NodesWithoutOverlap() {
        HistoryTree tree;
        QRandomGenerator rng(7);
        std::vector<int> ids{tree.addNode(-1, std::make_shared<TransferFunction1D>(), {}, {})};
        while (tree.size() < 200) ids.push_back(tree.addNode(ids[rng.bounded(int(ids.size()))], std::make_shared<TransferFunction1D>(), {}, {}));
        const auto pos = layoutHistoryTree(tree);
        QCOMPARE(int(pos.size()), 200);
        std::set<std::pair<double, double>> seen;
        for (const auto& [id, p] : pos) {
            QVERIFY2(seen.insert({p.x(), p.y()}).second, "two nodes share a place");
            QCOMPARE(p.y(), double(tree.depth(id)));
            const HistoryNode* n = tree.node(id);
            if (!n->children.empty()) {
                // Centred over its children, which lie in order, one row down.
                const double first = pos.at(n->children.front()).x(), last = pos.at(n->children.back()).x();
                QCOMPARE(p.x(), 0.5 * (first + last));
            }
        }
        // On each row, cells are at least one column apart.
        std::map<double, std::vector<double>> rows;
        for (const auto& [id, p] : pos) rows[p.y()].push_back(p.x());
        for (auto& [y, xs] : rows) {
            std::sort(xs.begin(), xs.end());
            for (std::size_t i = 1; i < xs.size(); ++i) QVERIFY(xs[i] - xs[i - 1] >= 1.0 - 1e-9);
        }
    }
};

QTEST_GUILESS_MAIN(TestHistoryLayout)
#include "test_historylayout.moc"
