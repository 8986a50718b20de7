// The genetic operators against their definitions: crossover, the four mutations, evolution.
#include "Genetic.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace tfd;
using namespace tfd::genetic;

namespace {
float opacityAt(const std::vector<Rgba>& t, int i) { return t[std::size_t(i)].a; }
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
};

QTEST_GUILESS_MAIN(TestGenetic)
#include "test_genetic.moc"
