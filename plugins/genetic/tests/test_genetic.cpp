// The genetic operators against their definitions: crossover, the four mutations, evolution;
// and the gallery's grouping rules on looks made by hand.
#include "GalleryDesign.h"
#include "Genetic.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTest>

#include <cmath>
#include <random>

using namespace tfd;
using namespace tfd::genetic;

namespace {
float opacityAt(const std::vector<Rgba>& t, int i) { return t[std::size_t(i)].a; }

// A clean look whose block luminance is `pattern(bx, by)`, every block showing the volume, over
// `visible` of the pixels.
template <class F>
LookSignature look(F pattern, double visible = 0.5) {
    LookSignature l;
    for (int by = 0; by < kLookGrid; ++by)
        for (int bx = 0; bx < kLookGrid; ++bx) {
            l.luminance.push_back(float(pattern(bx, by)));
            l.visible.push_back(1);
        }
    l.visibleFraction = visible;
    return l;
}
}  // namespace

class TestGenetic : public QObject {
    Q_OBJECT
private slots:
    void crossoverTakesTheMiddleFromOneParent() {
        std::vector<Rgba> a(64), b(64);
        for (int i = 0; i < 64; ++i) {
            a[std::size_t(i)] = {1, 0, 0, 0.25f};
            b[std::size_t(i)] = {0, 0, 1, 0.75f};
        }
        const auto child = genetic::crossover(a, b, 40, 10);  // cut order does not matter
        for (int i = 0; i < 64; ++i) QCOMPARE(child[std::size_t(i)], (i >= 10 && i < 40) ? a[std::size_t(i)] : b[std::size_t(i)]);
    }

    void mutations() {
        std::vector<Rgba> g(100, Rgba{0.5f, 0.5f, 0.5f, 0.2f});
        g[80].a = 0.6f;
        genetic::mutateRectangular(g, {10, 19}, 0.7f);
        for (int i = 10; i <= 19; ++i) QCOMPARE(opacityAt(g, i), 0.7f);
        QCOMPARE(opacityAt(g, 9), 0.2f);
        QCOMPARE(opacityAt(g, 20), 0.2f);

        genetic::mutateTriangular(g, {60, 80}, 1.0f);  // ends 0.2 and 0.6, centre 70
        QCOMPARE(opacityAt(g, 70), 1.0f);
        QVERIFY(std::abs(opacityAt(g, 65) - 0.6f) < 1e-6f);  // halfway from 0.2 to 1.0
        QVERIFY(std::abs(opacityAt(g, 75) - 0.8f) < 1e-6f);  // halfway from 1.0 to 0.6
        QVERIFY(std::abs(opacityAt(g, 60) - 0.2f) < 1e-6f);
        // Piecewise linear: constant slope on each side of the centre.
        for (int i = 61; i < 70; ++i) QVERIFY(std::abs((opacityAt(g, i + 1) - opacityAt(g, i)) - 0.08f) < 1e-5f);

        std::mt19937_64 rng(1);
        genetic::mutateRandom(g, {30, 39}, 0.3f, 0.4f, rng);
        for (int i = 30; i <= 39; ++i) QVERIFY(opacityAt(g, i) >= 0.3f && opacityAt(g, i) <= 0.4f);

        const auto before = g;
        genetic::mutateScale(g, 2.0f);
        for (int i = 0; i < 100; ++i) QCOMPARE(opacityAt(g, i), std::min(1.f, 2.f * before[std::size_t(i)].a));
        genetic::mutateScale(g, -3.f);
        for (const auto& e : g) QCOMPARE(e.a, 0.f);  // stays in [0, 1]
    }

    void evolutionKeepsParentsAndStaysInRange() {
        TransferFunction1D p1({0, 255}, 128), p2({0, 255}, 128);
        p1.setPoints({{0, {1, 0, 0, 0}}, {128, {1, 0, 0, 0.8f}}, {255, {1, 0, 0, 0}}});
        p2.setPoints({{0, {0, 0, 1, 0.5f}}, {255, {0, 0, 1, 0.1f}}});
        std::mt19937_64 rng(99), rng2(99);
        const auto next = genetic::evolve({p1, p2}, 36, {}, rng);
        QCOMPARE(int(next.size()), 36);
        QVERIFY(next[0].equals(p1));
        QVERIFY(next[1].equals(p2));
        int distinct = 0;
        for (int i = 2; i < 36; ++i) {
            for (const auto& e : next[std::size_t(i)].table()) {
                QVERIFY(e.a >= 0.f && e.a <= 1.f && e.r >= 0.f && e.r <= 1.f && e.b >= 0.f && e.b <= 1.f);
            }
            distinct += !next[std::size_t(i)].equals(p1) && !next[std::size_t(i)].equals(p2);
        }
        QCOMPARE(distinct, 34);
        const auto same = genetic::evolve({p1, p2}, 36, {}, rng2);
        for (int i = 0; i < 36; ++i) QVERIFY(same[std::size_t(i)].equals(next[std::size_t(i)]));  // reproducible
    }

    // A 2D TF that is only a separable part (a buried gallery design): its children differ from
    // it in the 1D TF or in where the curve over the second attribute starts, and stay valid.
    void separablePartsEvolve() {
        TransferFunction1D one({0.0, 255.0}, 256);
        one.setPoints({{0, {1, 1, 1, 0}}, {100, {1, 0.8f, 0.6f, 0.7f}}, {130, {1, 0.8f, 0.6f, 0.7f}}, {255, {1, 1, 1, 0}}});
        const QJsonObject parent{
            {"kind", "tf2d"},
            {"attributes", QJsonArray{"value", "occlusion:12"}},
            {"widgets", QJsonArray{}},
            {"separable", QJsonObject{{"value", one.toJson()}, {"secondOpacity", QJsonArray{QJsonArray{0.3, 0}, QJsonArray{0.33, 1}}}}}};
        std::mt19937_64 rng(5);
        const auto next = evolveWidgets({parent}, 12, rng);
        QCOMPARE(int(next.size()), 12);
        QCOMPARE(next.front(), parent);
        int moved = 0, retabled = 0;
        for (std::size_t i = 1; i < next.size(); ++i) {
            const QJsonObject sep = next[i].value("separable").toObject();
            QVERIFY(next[i].value("widgets").toArray().isEmpty());
            const QJsonArray curve = sep.value("secondOpacity").toArray();
            QCOMPARE(curve.size(), 2);
            const double from = curve.at(0).toArray().at(0).toDouble(), to = curve.at(1).toArray().at(0).toDouble();
            QVERIFY(from > 0.3 / 1.16 && from < 0.3 * 1.16 && to > from);
            moved += std::abs(from - 0.3) > 1e-9;
            const auto child = TransferFunction1D::fromJson1D(sep.value("value").toObject(), nullptr);
            QVERIFY(child);
            retabled += !child->equals(one);
        }
        QVERIFY(moved >= 3);
        QVERIFY(retabled >= 3);
    }

    // Buried designs (GalleryDesign.h) in the grouping: one that looks like its source joins the
    // source's group; one that does not is the inside's view, a tile placed right after the
    // boundaries' single views, grouped with other buried designs and never with a 1D design that
    // looks the same.
    void buriedDesignsAreTilesOfTheirOwn() {
        const auto across = look([](int x, int) { return x / double(kLookGrid); });
        const auto down = look([](int, int y) { return y / double(kLookGrid); }, 0.25);
        const auto checks = look([](int x, int y) { return double((x / 3 + y / 3) % 2); });
        auto nearly = [](LookSignature l) {
            for (std::size_t i = 0; i < l.luminance.size(); ++i) l.luminance[i] += 0.02f * float(i % 3);
            return l;
        };
        const TransferFunction1D tf({0.0, 100.0}, 64);
        std::vector<Design> candidates(6, Design{tf, {}});
        candidates[0].emphasis = {Emphasis{Emphasis::Kind::Boundary, 0}};
        candidates[1].emphasis = {Emphasis{Emphasis::Kind::Material, 1}};
        for (int i : {2, 3, 5}) candidates[std::size_t(i)].buriedFrom = 0.3f;
        // 0: the boundary alone; 1: a material; 2: 1 buried, the same look; 3: 1 buried, another
        // look over half the pixels; 4: a 1D design with 3's look; 5: 0 buried, nearly 3's look.
        const std::vector<LookSignature> looks{checks, across, nearly(across), down, down, nearly(down)};
        const std::vector<int> variantOf{-1, -1, 1, 1, -1, 0};
        const Selection s = selectTiles(candidates, looks, 1, SelectionRules{}, {}, variantOf);
        QCOMPARE(int(s.tiles.size()), 4);
        QCOMPARE(s.tiles[0].members, (std::vector<int>{0}));
        QCOMPARE(s.tiles[1].members, (std::vector<int>{3, 5}));
        QCOMPARE(s.tiles[2].members, (std::vector<int>{1, 2}));
        QCOMPARE(s.tiles[3].members, (std::vector<int>{4}));
        QVERIFY(s.rejected.empty());
        // A buried design that hides little of its source (keeps 90 % of its pixels) is a copy too.
        std::vector<LookSignature> keeping = looks;
        keeping[3].visibleFraction = 0.46;
        const Selection k = selectTiles(candidates, keeping, 1, SelectionRules{}, {}, variantOf);
        QCOMPARE(k.tiles[1].members, (std::vector<int>{5}));
        QCOMPARE(k.tiles[2].members, (std::vector<int>{1, 2, 3}));
        // Without the variants' sources, 3, 4 and 5 look the same and are one tile.
        const Selection plain = selectTiles(candidates, looks, 1, SelectionRules{});
        QCOMPARE(int(plain.tiles.size()), 3);
        // A buried design is labelled so; without the 2D kind it cannot be drawn, and none are made.
        QCOMPARE(candidates[3].label(), QStringLiteral("- inside"));
        QVERIFY(!buriedDesignsAvailable());
        QVERIFY(!candidates[3].drawn());
        QVERIFY(candidates[1].drawn() && candidates[1].drawn()->kind() == QLatin1String("tf1d"));
    }
};

QTEST_GUILESS_MAIN(TestGenetic)
#include "test_genetic.moc"
