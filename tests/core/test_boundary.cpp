// Boundary emphasis against the analytic answer: slabs with boundaries blurred by a Gaussian of
// known sigma between known values (8-bit and 16-bit). p(v) must give the true signed distance to
// the boundary within 0.5 voxel over the middle 80 % of each transition, the estimated sigma must
// be within 10 %, and the chosen boundary values must lie inside the true transitions. Then the
// genetic operators, against their definitions.
#include "tfd/BoundaryEmphasis.h"
#include "tfd/Genetic.h"

#include <QTest>

#include <cmath>

using namespace tfd;

namespace {

struct Slabs {
    double a, b, c;      // materials: x < x0 is a, x0 < x < x1 is b, x > x1 is c (a < b < c)
    double x0, x1, sigma;
};

double phi(double t) { return 0.5 * std::erfc(-t / std::sqrt(2.0)); }

double profile(const Slabs& s, double x) {
    return s.a + (s.b - s.a) * phi((x - s.x0) / s.sigma) + (s.c - s.b) * phi((x - s.x1) / s.sigma);
}

std::shared_ptr<Volume> makeSlabs(const Slabs& s, ScalarType type, int n = 64) {
    auto v = std::make_shared<Volume>(Volume::Dimensions{n, 24, 24});
    auto& f = v->addField(QStringLiteral("slabs"), type);
    for (int z = 0; z < 24; ++z)
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < n; ++x) {
                // Oblique boundaries: every voxel sits at its own distance, so every value occurs.
                const double d = ((x + 0.5) + 0.37 * (y + 0.5) + 0.21 * (z + 0.5)) / std::sqrt(1.0 + 0.37 * 0.37 + 0.21 * 0.21);
                const double value = std::round(profile(s, d));
                const std::size_t i = v->index(x, y, z);
                if (type == ScalarType::UInt8) f.as<std::uint8_t>()[i] = std::uint8_t(value);
                else f.as<std::int16_t>()[i] = std::int16_t(value);
            }
    f.invalidateStatistics();
    return v;
}

// Inverse of the first or second transition: the true signed distance of value v.
double trueDistance(double v, double lo, double hi, double sigma) {
    const double t = (v - lo) / (hi - lo);
    // Bisection on phi: no inverse erf in the standard library.
    double a = -10, b = 10;
    for (int i = 0; i < 80; ++i) {
        const double m = 0.5 * (a + b);
        (phi(m) < t ? a : b) = m;
    }
    return sigma * 0.5 * (a + b);
}

void checkAnalysis(const Slabs& s, ScalarType type, int bins) {
    auto volume = makeSlabs(s, type);
    BoundaryParameters params;
    params.valueBins = bins;
    params.kernelScale = 0.7;
    const BoundaryAnalysis a = BoundaryAnalysis::compute(*volume, volume->primary().range(), params);
    QVERIFY2(std::abs(a.sigma - s.sigma) <= 0.1 * s.sigma,
             qPrintable(QStringLiteral("sigma %1 (measured %2), true %3").arg(a.sigma).arg(a.sigmaMeasured).arg(s.sigma)));
    int checked = 0;
    for (std::size_t i = 0; i < a.binCentres.size(); ++i) {
        const double v = a.binCentres[i];
        for (auto [lo, hi] : {std::pair{s.a, s.b}, std::pair{s.b, s.c}}) {
            const double t = (v - lo) / (hi - lo);
            if (t < 0.1 || t > 0.9 || a.counts[i] == 0) continue;
            QVERIFY2(std::isfinite(a.p[i]), qPrintable(QStringLiteral("p undefined at %1").arg(v)));
            const double expected = trueDistance(v, lo, hi, s.sigma);
            QVERIFY2(std::abs(a.p[i] - expected) <= 0.5,
                     qPrintable(QStringLiteral("p(%1) = %2, true distance %3").arg(v).arg(a.p[i]).arg(expected)));
            ++checked;
        }
    }
    QVERIFY(checked >= 10);
    QVERIFY(!a.boundaryValues.empty());
    bool inFirst = false, inSecond = false;
    for (double v : a.boundaryValues) {
        const bool first = v > s.a && v < s.b, second = v > s.b && v < s.c;
        QVERIFY2(first || second, qPrintable(QStringLiteral("boundary value %1 outside the transitions").arg(v)));
        inFirst = inFirst || first;
        inSecond = inSecond || second;
    }
    QVERIFY(inFirst && inSecond);
}

float opacityAt(const std::vector<Rgba>& t, int i) { return t[std::size_t(i)].a; }

}  // namespace

class TestBoundary : public QObject {
    Q_OBJECT
private slots:
    void analytic8Bit() { checkAnalysis({20, 110, 230, 20, 44, 2.0}, ScalarType::UInt8, 100); }
    void analytic16BitHounsfield() { checkAnalysis({-1000, 40, 1000, 22, 42, 1.5}, ScalarType::Int16, 256); }

    void generatedTfsPutTrianglesOnBoundaries() {
        auto volume = makeSlabs({20, 110, 230, 20, 44, 2.0}, ScalarType::UInt8);
        BoundaryParameters params;
        params.valueBins = 100;
        const BoundaryAnalysis a = BoundaryAnalysis::compute(*volume, volume->primary().range(), params);
        std::mt19937_64 rng(5), again(5);
        TfGenerationParameters gen;
        const TransferFunction1D tf = generateBoundaryTf(a, gen, rng);
        QVERIFY(tf.equals(generateBoundaryTf(a, gen, again)));  // the seed decides everything
        float peak = 0.f;
        double peakValue = 0.0;
        for (int i = 0; i < tf.tableSize(); ++i)
            if (tf.table()[std::size_t(i)].a > peak) {
                peak = tf.table()[std::size_t(i)].a;
                peakValue = tf.binCentre(i);
            }
        QVERIFY(peak >= gen.minOpacity - 0.05f && peak <= gen.maxOpacity + 1e-6f);
        bool nearBoundary = false;
        for (double v : a.boundaryValues) nearBoundary = nearBoundary || std::abs(v - peakValue) <= 0.5 * gen.triangleWidth * 210 + 3;
        QVERIFY(nearBoundary);
    }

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

QTEST_GUILESS_MAIN(TestBoundary)
#include "test_boundary.moc"
