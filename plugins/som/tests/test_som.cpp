// The SOM designer's computation against analytic or independent references: the icosahedral
// sphere (node count, edge-count distances against a Floyd-Warshall oracle), training on
// synthetic clusters (QE falls, clusters own contiguous regions, stage 2 shrinks a dominant
// cluster's share as in the thesis's figure 5.5), RBF reduction (exact at the centres, smooth,
// float vs double, background excluded, whole-volume reduction vs direct evaluation), signatures
// on analytic volumes, background growing, and the map TF's formulas and cube-map addressing.
#include "MapTransferFunction.h"
#include "SomReduction.h"
#include "tfd/CpuRenderer.h"

#include <QJsonArray>
#include <QJsonDocument>
#include "tfd/ColourMaps.h"

#include "tfd/Occlusion.h"

#include <QTest>

#include <cmath>
#include <random>
#include <set>

using namespace tfd;
using namespace tfd::som;

namespace {

// Cases from Gaussian blobs around `centres` with the given shares.
std::vector<float> clusteredCases(const std::vector<std::array<float, 3>>& centres, const std::vector<double>& shares, std::size_t count,
                                  float spread, std::vector<int>* labels, std::uint64_t seed = 3) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<float> noise(0.f, spread);
    std::discrete_distribution<int> which(shares.begin(), shares.end());
    std::vector<float> cases;
    for (std::size_t i = 0; i < count; ++i) {
        const int c = which(rng);
        if (labels) labels->push_back(c);
        for (int a = 0; a < 3; ++a) cases.push_back(std::clamp(centres[std::size_t(c)][std::size_t(a)] + noise(rng), 0.f, 1.f));
    }
    return cases;
}

// Each cell labelled by the nearest true centre to its weights.
std::vector<int> cellLabels(const SomMap& map, const std::vector<std::array<float, 3>>& centres) {
    std::vector<int> labels;
    for (int c = 0; c < map.topology().cellCount(); ++c) {
        int best = 0;
        float bestD = 1e9f;
        for (int k = 0; k < int(centres.size()); ++k) {
            float d = 0;
            for (int a = 0; a < 3; ++a) d += std::pow(map.weight(c, a) - centres[std::size_t(k)][std::size_t(a)], 2.f);
            if (d < bestD) {
                bestD = d;
                best = k;
            }
        }
        labels.push_back(best);
    }
    return labels;
}

// Number of 4-connected components of cells with `label` on a grid.
int components(const std::vector<int>& labels, int w, int h, int label) {
    std::vector<int> seen(labels.size(), 0);
    int count = 0;
    for (int start = 0; start < w * h; ++start) {
        if (labels[std::size_t(start)] != label || seen[std::size_t(start)]) continue;
        ++count;
        std::vector<int> stack{start};
        seen[std::size_t(start)] = 1;
        while (!stack.empty()) {
            const int c = stack.back();
            stack.pop_back();
            const int x = c % w, y = c / w;
            for (auto [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                const int n = ny * w + nx;
                if (labels[std::size_t(n)] == label && !seen[std::size_t(n)]) {
                    seen[std::size_t(n)] = 1;
                    stack.push_back(n);
                }
            }
        }
    }
    return count;
}

const std::vector<std::array<float, 3>> kCentres{{0.15f, 0.2f, 0.8f}, {0.8f, 0.25f, 0.3f}, {0.5f, 0.85f, 0.55f}};

}  // namespace

class TestSom : public QObject {
    Q_OBJECT

private slots:
    // The SOM plugin registers its kind in initialize(); these tests use the method alone.
    void initTestCase() { registerMapKind(); }

    void sphereHasTenFSquaredPlusTwoNodes() {
        for (int f = 1; f <= 10; ++f) {
            auto t = SomTopology::sphere(f);
            QVERIFY(t);
            QCOMPARE(t->cellCount(), 10 * f * f + 2);
            QCOMPARE(int(t->triangles().size()), 20 * f * f);
            for (int c = 0; c < t->cellCount(); ++c) QVERIFY(std::abs(t->position(c).length() - 1.f) < 1e-5f);
        }
        // The icosahedron: every vertex has 5 neighbours at 1 edge, 5 at 2 and its antipode at 3.
        auto ico = SomTopology::sphere(1);
        for (int a = 0; a < 12; ++a) {
            int at[4] = {0, 0, 0, 0};
            for (int b = 0; b < 12; ++b) ++at[int(std::lround(std::sqrt(ico->distanceSquared(a, b))))];
            QCOMPARE(at[0], 1);
            QCOMPARE(at[1], 5);
            QCOMPARE(at[2], 5);
            QCOMPARE(at[3], 1);
        }
    }

    void sphereEdgeCountsMatchFloydWarshall() {
        auto t = SomTopology::sphere(3);
        const int n = t->cellCount();
        // Adjacency from the triangles, then all-pairs shortest paths the slow, independent way.
        std::vector<int> d(std::size_t(n * n), 1 << 20);
        for (int i = 0; i < n; ++i) d[std::size_t(i * n + i)] = 0;
        for (const auto& tri : t->triangles())
            for (int e = 0; e < 3; ++e) {
                const int a = tri[std::size_t(e)], b = tri[std::size_t((e + 1) % 3)];
                d[std::size_t(a * n + b)] = d[std::size_t(b * n + a)] = 1;
            }
        for (int k = 0; k < n; ++k)
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j)
                    d[std::size_t(i * n + j)] = std::min(d[std::size_t(i * n + j)], d[std::size_t(i * n + k)] + d[std::size_t(k * n + j)]);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) QCOMPARE(t->distanceSquared(i, j), d[std::size_t(i * n + j)] * d[std::size_t(i * n + j)]);
        // Neighbours come sorted by distance.
        const int* order = t->neighboursByDistance(5);
        for (int k = 1; k < n; ++k) QVERIFY(t->distanceSquared(5, order[k - 1]) <= t->distanceSquared(5, order[k]));
    }

    void gridDistancesAndParsing() {
        auto g = SomTopology::grid(5, 4);
        QCOMPARE(g->cellCount(), 20);
        QCOMPARE(g->distanceSquared(0, 19), 4 * 4 + 3 * 3);
        QCOMPARE(SomTopology::parse(QStringLiteral("grid:32x16"))->text(), QStringLiteral("grid:32x16"));
        QCOMPARE(SomTopology::parse(QStringLiteral("sphere:7"))->cellCount(), 492);
        QVERIFY(!SomTopology::parse(QStringLiteral("grid:1x5")));
        QVERIFY(!SomTopology::parse(QStringLiteral("torus:3")));
        QVERIFY(!SomTopology::parse(QStringLiteral("grid:100x100")));
    }

    void trainingOnClustersConvergesAndOrders() {
        std::vector<int> labels;
        const auto cases = clusteredCases(kCentres, {1, 1, 1}, 30000, 0.03f, &labels);
        SomMap map(SomTopology::grid(16, 16), {1.f, 1.f, 1.f}, 5);
        SomTrainingParameters p;
        p.steps1 = 200000;
        p.steps2 = 100000;
        const SomQuality before = map.quality(cases.data(), labels.size());
        const SomTrainingReport r = map.train(cases.data(), labels.size(), p);
        // QE falls over training (at every tenth of stage 1, against the random start).
        QVERIFY(r.qeCurve.size() >= 10);
        QVERIFY2(r.qeCurve.back() < 0.3 * r.qeCurve.front(), qPrintable(QString::number(r.qeCurve.back())));
        QVERIFY(r.afterStage1.quantizationError < 0.2 * before.quantizationError);
        QVERIFY(r.afterStage1.topographicError < 0.2);
        // Every cluster owns exactly one contiguous region of the map.
        const auto cl = cellLabels(map, kCentres);
        for (int k = 0; k < 3; ++k) QCOMPARE(components(cl, 16, 16, k), 1);
        // The same seed gives the same map.
        SomMap again(SomTopology::grid(16, 16), {1.f, 1.f, 1.f}, 5);
        again.train(cases.data(), labels.size(), p);
        QVERIFY(again.toJson() == map.toJson());
    }

    void stageTwoShrinksADominantCluster() {
        // 80 % of the cases in one cluster: after stage 1 it owns most of the map; stage 2's
        // min(d, 1) factor lets the rare clusters pull harder, so it owns fewer cells afterwards.
        const auto cases = clusteredCases(kCentres, {0.8, 0.1, 0.1}, 40000, 0.02f, nullptr);
        SomMap map(SomTopology::grid(16, 16), {1.f, 1.f, 1.f}, 9);
        SomTrainingParameters p;
        p.steps1 = 200000;
        p.steps2 = 300000;
        map.trainStage(1, cases.data(), 40000, p);
        const auto after1 = cellLabels(map, kCentres);
        const auto share1 = std::count(after1.begin(), after1.end(), 0);
        map.trainStage(2, cases.data(), 40000, p);
        const auto after2 = cellLabels(map, kCentres);
        const auto share2 = std::count(after2.begin(), after2.end(), 0);
        qInfo("dominant cluster: %d cells after stage 1, %d after stage 2 (of 256)", int(share1), int(share2));
        QVERIFY(share2 < share1);
    }

    void sphereTrainingConverges() {
        const auto cases = clusteredCases(kCentres, {1, 1, 1}, 20000, 0.03f, nullptr);
        SomMap map(SomTopology::sphere(4), {1.f, 1.f, 1.f}, 2);
        SomTrainingParameters p;
        p.steps1 = 150000;
        p.steps2 = 50000;
        const double before = map.quality(cases.data(), 20000).quantizationError;
        const auto r = map.train(cases.data(), 20000, p);
        QVERIFY(r.afterStage2.quantizationError < 0.25 * before);
    }

    void trainingCancels() {
        const auto cases = clusteredCases(kCentres, {1, 1, 1}, 1000, 0.03f, nullptr);
        struct Cancelled final : JobControl {
            void setProgress(double) override {}
            bool isCancelled() const override { return true; }
        } cancelled;
        SomMap map(SomTopology::grid(8, 8), {1.f, 1.f, 1.f}, 1);
        bool threw = false;
        try {
            map.trainStage(1, cases.data(), 1000, SomTrainingParameters{}, &cancelled);
        } catch (const JobCancelled&) {
            threw = true;
        }
        QVERIFY(threw);
    }

    void rbfIsExactAtTheCentresAndSmooth() {
        const auto cases = clusteredCases(kCentres, {1, 1, 1}, 20000, 0.12f, nullptr);
        SomMap map(SomTopology::grid(10, 10), {1.f, 1.f, 0.7f}, 4);
        SomTrainingParameters p;
        p.steps1 = 100000;
        p.steps2 = 0;
        map.trainStage(1, cases.data(), 20000, p);
        const RbfMap rbf(map);
        QCOMPARE(rbf.mergedCells(), 0);
        QCOMPARE(rbf.ridge(), 0.0);
        QVERIFY(rbf.shape() > 0.0);
        double worst = 0.0;
        for (int c = 0; c < 100; ++c) {
            double x[3], out[2];
            for (int a = 0; a < 3; ++a) x[a] = double(map.weight(c, a));
            rbf.evaluate(x, out);
            worst = std::max(
                {worst, std::abs(out[0] - double(map.topology().position(c).x())), std::abs(out[1] - double(map.topology().position(c).y()))});
        }
        qInfo("RBF at the centres: max error %.2e (shape %.4f, rcond %.1e)", worst, rbf.shape(), rbf.reciprocalCondition());
        QVERIFY(worst < 1e-6);
        // Smooth between neighbouring centres: along the segment, no overshoot beyond the ends'
        // neighbourhood and small second differences.
        double a[3], b[3], prev2 = 0, prev1 = 0, maxSecond = 0;
        for (int i = 0; i < 3; ++i) {
            a[i] = map.weight(44, i);
            b[i] = map.weight(45, i);
        }
        for (int s = 0; s <= 50; ++s) {
            double x[3], out[2];
            for (int i = 0; i < 3; ++i) x[i] = a[i] + (b[i] - a[i]) * s / 50.0;
            rbf.evaluate(x, out);
            QVERIFY(out[0] > 0.3 && out[0] < 0.7);
            if (s >= 2) maxSecond = std::max(maxSecond, std::abs(out[0] - 2 * prev1 + prev2));
            prev2 = prev1;
            prev1 = out[0];
        }
        QVERIFY2(maxSecond < 2e-3, qPrintable(QString::number(maxSecond)));
        // Float evaluation agrees with double.
        std::mt19937_64 rng(1);
        std::uniform_real_distribution<float> u(0.f, 1.f);
        double floatWorst = 0.0;
        for (int i = 0; i < 2000; ++i) {
            float xf[3];
            double xd[3], od[2];
            float of[2], jac[6];
            for (int k = 0; k < 3; ++k) xd[k] = xf[k] = u(rng);
            rbf.evaluate(xd, od);
            rbf.evaluateFloat(xf, of, jac);
            floatWorst = std::max({floatWorst, std::abs(double(of[0]) - od[0]), std::abs(double(of[1]) - od[1])});
        }
        qInfo("float vs double: max difference %.2e", floatWorst);
        QVERIFY(floatWorst < 1e-3);
    }

    void coincidingCellsAreMerged() {
        SomMap map(SomTopology::grid(4, 4), {1.f, 1.f}, 1);
        const float same[2] = {0.5f, 0.5f};
        map.setCellWeights(3, same);
        map.setCellWeights(7, same);
        const RbfMap rbf(map);
        QCOMPARE(rbf.mergedCells(), 1);
        QCOMPARE(rbf.centreCount(), 15);
        double x[2] = {0.5, 0.5}, out[2];
        rbf.evaluate(x, out);
        // The merged centre interpolates the mean of the two cells' positions.
        const QVector3D mean = (map.topology().position(3) + map.topology().position(7)) / 2.f;
        QVERIFY(std::abs(out[0] - double(mean.x())) < 1e-6 && std::abs(out[1] - double(mean.y())) < 1e-6);
    }

    void reductionMatchesDirectEvaluationAndSkipsBackground() {
        // A sphere of values in an empty box: background grows in from the faces.
        auto volume = std::make_shared<Volume>(Volume::Dimensions{24, 24, 24});
        auto& f = volume->addField(QStringLiteral("v"), ScalarType::Float32);
        for (int z = 0; z < 24; ++z)
            for (int y = 0; y < 24; ++y)
                for (int x = 0; x < 24; ++x) {
                    const double r = std::sqrt(std::pow(x - 11.5, 2) + std::pow(y - 11.5, 2) + std::pow(z - 11.5, 2));
                    f.as<float>()[volume->index(x, y, z)] = float(r < 9 ? 0.3 + 0.7 * std::exp(-r * r / 30.0) : 0.0);
                }
        f.invalidateStatistics();
        SignatureParameters sp;
        sp.removeBackground = true;
        sp.backgroundThreshold = 0.01;
        const Signatures sig = Signatures::compute(*volume, sp);
        // Background = exactly the voxels outside the sphere (all connected to the faces).
        std::size_t outside = 0;
        for (int z = 0; z < 24; ++z)
            for (int y = 0; y < 24; ++y)
                for (int x = 0; x < 24; ++x) outside += std::sqrt(std::pow(x - 11.5, 2) + std::pow(y - 11.5, 2) + std::pow(z - 11.5, 2)) >= 9;
        QCOMPARE(sig.backgroundCount(), outside);
        const auto cases = sig.sampleCases(100000, 1);
        QCOMPARE(cases.size(), (volume->voxelCount() - outside) * 3);
        SomMap map(SomTopology::grid(8, 8), sig.weights(), 3);
        SomTrainingParameters p;
        p.steps1 = 60000;
        p.steps2 = 20000;
        map.train(cases.data(), cases.size() / 3, p);
        const RbfMap rbf(map);
        for (int bits : {16, 10}) {
            auto coords = rbf.reduce(sig, QStringLiteral("test"), nullptr, bits);
            double worst = 0.0;
            for (std::size_t i = 0; i < volume->voxelCount(); ++i) {
                if (sig.isBackground(i)) {
                    QVERIFY(coords->isBackground(i));
                    continue;
                }
                QVERIFY(!coords->isBackground(i));
                double x[3], out[2];
                for (int a = 0; a < 3; ++a) x[a] = double(sig.voxel(i)[a]) / 65535.0;
                rbf.evaluate(x, out);
                for (int m = 0; m < 2; ++m) worst = std::max(worst, std::abs(std::clamp(out[m], 0.0, 1.0) - double(coords->channel(i, m))));
            }
            qInfo("reduction with %d bits: max deviation from direct double evaluation %.2e", bits, worst);
            if (bits == 16) QVERIFY(worst < 1e-4);
        }
    }

    void signaturesOfAnalyticVolumes() {
        // A linear ramp along x: gradient constant, second derivative zero, position x = value.
        auto volume = std::make_shared<Volume>(Volume::Dimensions{20, 6, 6});
        auto& f = volume->addField(QStringLiteral("ramp"), ScalarType::Float32);
        auto& g = volume->addField(QStringLiteral("other"), ScalarType::UInt8);
        for (int z = 0; z < 6; ++z)
            for (int y = 0; y < 6; ++y)
                for (int x = 0; x < 20; ++x) {
                    f.as<float>()[volume->index(x, y, z)] = float(x);
                    g.as<std::uint8_t>()[volume->index(x, y, z)] = std::uint8_t(10 * y);
                }
        f.invalidateStatistics();
        g.invalidateStatistics();
        SignatureParameters sp;
        sp.attributes = {{SomAttribute::Scalar, 0, 1},    {SomAttribute::Gradient, 0, 1}, {SomAttribute::SecondDerivative, 0, 1},
                         {SomAttribute::PositionX, 0, 1}, {SomAttribute::Field, 1, 1},    {SomAttribute::LocalMean, 0, 1}};
        sp.clipPercentile = 0.0;
        const Signatures s = Signatures::compute(*volume, sp);
        // Interior voxel (x = 7): gradient = 1/19 per voxel in normalised units, d2 = 0.
        const std::size_t i = volume->index(7, 3, 3);
        QVERIFY(std::abs(s.value(i, 0) - 7.f / 19.f) < 1e-4f);
        QVERIFY(std::abs(s.value(i, 3) - 7.f / 19.f) < 1e-4f);
        QVERIFY(std::abs(s.ranges()[1].max - 1.0 / 19.0) < 1e-4);  // interior gradient is the maximum
        QVERIFY(std::abs(s.value(i, 1) - 1.f) < 1e-4f);
        QVERIFY(std::abs(s.value(i, 4) - 3.f / 5.f) < 1e-4f);      // field 1, y = 3 of 0..5 tens
        QVERIFY(std::abs(s.value(i, 5) - s.value(i, 0)) < 1e-4f);  // the mean of a ramp is the ramp
        const float d2range = float(s.ranges()[2].span());
        QVERIFY(std::abs(float(s.ranges()[2].min) + s.value(i, 2) * d2range) < 1e-4f);
        // A missing field is refused with the numbers.
        sp.attributes = {{SomAttribute::Field, 5, 1}};
        QVERIFY_THROWS_EXCEPTION(VolumeError, Signatures::compute(*volume, sp));
        QCOMPARE(somAttributeName({SomAttribute::Field, 2, 1}), QStringLiteral("field:2"));
        QCOMPARE(parseSomAttribute(QStringLiteral("d2"))->attribute, SomAttribute::SecondDerivative);
        QVERIFY(!parseSomAttribute(QStringLiteral("velocity")));
        // Occlusion (the occlusion spectrum): the field the SDK computes, over [0, 1], read where it
        // lives; the store keeps it.
        QCOMPARE(parseSomAttribute(QStringLiteral("occlusion"))->attribute, SomAttribute::Occlusion);
        QCOMPARE(somAttributeName({SomAttribute::Occlusion, 0, 1}), QStringLiteral("occlusion"));
        DerivedData store;
        store.reset(volume);
        sp.attributes = {{SomAttribute::Occlusion, 0, 1}};
        const Signatures o = Signatures::compute(volume, &store, sp, {}, nullptr);
        const auto occlusion = store.find<DerivedField>(derived::occlusionKey(0));
        QVERIFY(occlusion);
        QCOMPARE(o.ranges()[0].min, 0.0);
        QCOMPARE(o.ranges()[0].max, 1.0);
        QVERIFY(std::abs(o.value(i, 0) - occlusion->value(i)) < 2e-5f);
    }

    void localStatisticsOfACheckerboard() {
        // Alternating 0/1 voxels: a 0 voxel has 6 face and 8 corner neighbours of 1 (14 of 27), a
        // 1 voxel 13 of 27; the standard deviation is sqrt(m (1 - m)).
        auto volume = std::make_shared<Volume>(Volume::Dimensions{8, 8, 8});
        auto& f = volume->addField(QStringLiteral("c"), ScalarType::UInt8);
        for (int z = 0; z < 8; ++z)
            for (int y = 0; y < 8; ++y)
                for (int x = 0; x < 8; ++x) f.as<std::uint8_t>()[volume->index(x, y, z)] = std::uint8_t((x + y + z) % 2);
        f.invalidateStatistics();
        SignatureParameters sp;
        sp.attributes = {{SomAttribute::LocalMean, 0, 1}, {SomAttribute::LocalStdDev, 0, 1}};
        sp.clipPercentile = 0.0;
        const Signatures s = Signatures::compute(*volume, sp);
        const std::size_t even = volume->index(4, 4, 4);  // value 0: 14 ones around it
        QVERIFY(std::abs(s.value(even, 0) - 14.f / 27.f) < 1e-4f);
        QVERIFY(std::abs(s.value(volume->index(4, 4, 5), 0) - 13.f / 27.f) < 1e-4f);
        const double m = 14.0 / 27.0, sd = std::sqrt(m * (1 - m));
        const double sdNorm = (sd - s.ranges()[1].min) / s.ranges()[1].span();
        QVERIFY(std::abs(double(s.value(even, 1)) - sdNorm) < 1e-3);
    }

    void mapTfFormulas() {
        // Composition: a_new = 1 - (1 - a)(1 - b), colours by opacity.
        const Rgba c = MapTransferFunction::compose({1, 0, 0, 0.5f}, {0, 0, 1, 0.25f});
        QVERIFY(std::abs(c.a - 0.625f) < 1e-6f);
        QVERIFY(std::abs(c.r - 2.f / 3.f) < 1e-6f && std::abs(c.b - 1.f / 3.f) < 1e-6f && c.g == 0.f);
        // Log blending.
        QCOMPARE(MapTransferFunction::blendedAlpha(0.f), 0.f);
        QVERIFY(std::abs(MapTransferFunction::blendedAlpha(1.f) - 1.f) < 1e-6f);
        QVERIFY(std::abs(MapTransferFunction::blendedAlpha(0.1f) - float(std::log(21.0) / std::log(201.0))) < 1e-6f);
        // The Gaussian: k at the centre, k e^-1/2 at sigma.
        MapGaussian g{{0.5f, 0.5f, 0.f}, 0.1f, 0.8f};
        QVERIFY(std::abs(MapTransferFunction::gaussianOpacity(SomTopology::Kind::Grid, g, {0.5f, 0.5f, 0.f}) - 0.8f) < 1e-6f);
        QVERIFY(std::abs(MapTransferFunction::gaussianOpacity(SomTopology::Kind::Grid, g, {0.6f, 0.5f, 0.f}) - 0.8f * std::exp(-0.5f)) < 1e-5f);
        MapGaussian gs{{0.f, 0.f, 1.f}, 0.2f, 1.f};
        const QVector3D atSigma(std::sin(0.2f), 0.f, std::cos(0.2f));
        QVERIFY(std::abs(MapTransferFunction::gaussianOpacity(SomTopology::Kind::Sphere, gs, atSigma) - std::exp(-0.5f)) < 1e-4f);
        // Colour sources.
        MapColouring coords{MapColourSource::MapCoordinates, Qt::white, {0, 1, 2}};
        const Rgba mc = MapTransferFunction::sourceColour(coords, SomTopology::Kind::Grid, {0.25f, 0.75f, 0.f}, nullptr);
        QVERIFY(mc.r == 0.25f && mc.g == 0.75f && std::abs(mc.b - 0.5f) < 1e-6f);
        SomMap map(SomTopology::grid(2, 2), {1.f, 1.f}, 1);
        const float w00[2] = {0.f, 1.f}, w10[2] = {1.f, 1.f}, w01[2] = {0.f, 0.f}, w11[2] = {1.f, 0.f};
        map.setCellWeights(0, w00);
        map.setCellWeights(1, w10);
        map.setCellWeights(2, w01);
        map.setCellWeights(3, w11);
        MapColouring elements{MapColourSource::WeightElements, Qt::white, {1, 0, -1}};
        const Rgba we = MapTransferFunction::sourceColour(elements, SomTopology::Kind::Grid, {0.25f, 0.5f, 0.f}, &map);
        QVERIFY(std::abs(we.r - 0.5f) < 1e-6f && std::abs(we.g - 0.25f) < 1e-6f && we.b == 0.f);
        // A colour map over the red element: element 1 is 0.5 there, so magma's middle colour.
        MapColouring magma{MapColourSource::ColourMap, Qt::white, {1, 0, -1}, QStringLiteral("magma")};
        const Rgba cm = MapTransferFunction::sourceColour(magma, SomTopology::Kind::Grid, {0.25f, 0.5f, 0.f}, &map);
        const Rgb expected = ColourMap::byId(QStringLiteral("magma"))->at(0.5);
        QVERIFY(std::abs(cm.r - expected[0]) < 1e-5f && std::abs(cm.g - expected[1]) < 1e-5f && std::abs(cm.b - expected[2]) < 1e-5f);
        // Committing into a TF, then JSON round trip.
        MapTransferFunction tf(SomTopology::Kind::Grid, QStringLiteral("id"), 32);
        const MapColouring red{MapColourSource::Constant, QColor(255, 0, 0), {0, 1, 2}};
        const MapTransferFunction one = tf.withGaussian(g, red, nullptr);
        const MapTransferFunction two = one.withGaussian(g, red, nullptr);
        const Rgba peak1 = one.lookup({0.5f, 0.5f, 0.f}), peak2 = two.lookup({0.5f, 0.5f, 0.f});
        QVERIFY(peak1.a > 0.75f && peak1.a <= 0.8f);
        QVERIFY(std::abs(peak2.a - (1 - (1 - peak1.a) * (1 - peak1.a))) < 0.02f);
        QString error;
        auto back = TransferFunction::fromJson(two.toJson(), &error);
        QVERIFY2(back, qPrintable(error));
        const auto* map2 = dynamic_cast<const MapTransferFunction*>(back.get());
        QVERIFY(map2 && map2->coordinatesId() == QStringLiteral("id"));
        for (int i = 0; i < two.texelCount(); ++i) QVERIFY(std::abs(map2->texel(i).a - two.texel(i).a) < 2e-5f);
        QJsonObject broken = two.toJson();
        broken["rgba16"] = QStringLiteral("AAAA");
        QVERIFY(!TransferFunction::fromJson(broken, &error));
        QVERIFY(error.contains(QStringLiteral("bytes")));
    }

    void cubeMapLooksUpItsOwnTexels() {
        MapTransferFunction tf(SomTopology::Kind::Sphere, QString(), 8);
        QCOMPARE(tf.texelCount(), 6 * 64);
        for (int i = 0; i < tf.texelCount(); i += 7) {
            MapTransferFunction one = tf;
            one.texel(i) = {1, 1, 1, 1};
            const QVector3D p = tf.texelPosition(i);
            int face;
            float s, t;
            cubeMapAddress(p, face, s, t);
            QCOMPARE(face, i / 64);
            QVERIFY(std::abs(one.lookup(p).a - 1.f) < 1e-5f);
        }
        // The six axis directions land on the six faces in GL's order.
        const QVector3D axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        for (int f = 0; f < 6; ++f) {
            int face;
            float s, t;
            cubeMapAddress(axes[f], face, s, t);
            QCOMPARE(face, f);
            QVERIFY(std::abs(s - 0.5f) < 1e-6f && std::abs(t - 0.5f) < 1e-6f);
        }
    }

    void modelRoundTripsAndRefusesBadFiles() {
        SomModel m;
        m.ranges = {{0, 1}, {0, 0.2}, {-0.1, 0.1}};
        m.map = std::make_shared<SomMap>(SomTopology::grid(4, 3), std::vector<float>{1.3f, 1.f, 0.7f}, 8);
        QString error;
        auto back = SomModel::fromJson(m.toJson(), &error);
        QVERIFY2(back, qPrintable(error));
        QVERIFY(back->map->toJson() == m.map->toJson());
        QCOMPARE(back->id(QStringLiteral("v")), m.id(QStringLiteral("v")));
        QVERIFY(m.id(QStringLiteral("v")) != m.id(QStringLiteral("w")));
        QJsonObject bad = m.toJson();
        QJsonObject mapJson = bad["map"].toObject();
        mapJson["weights"] = QJsonArray({1, 2, 3});
        bad["map"] = mapJson;
        QVERIFY(!SomModel::fromJson(bad, &error));
        QVERIFY(error.contains(QStringLiteral("weights")));
        QVERIFY(!SomModel::fromJson(QJsonObject{{"format", "other"}}, &error));
    }

    // A saved map reduces another scan of the same modality in that scan's units: a CT whose range
    // is wider (one voxel of metal) gives the same signatures on the voxels both share, where the
    // saved ranges as they are would halve the scalar. A map saved without the training range reads
    // every volume with its ranges as they are.
    void aSavedMapReadsAnotherVolumeInItsOwnUnits() {
        auto make = [](int metal) {
            auto v = std::make_shared<Volume>(Volume::Dimensions{24, 20, 16});
            auto* f = v->addField(QStringLiteral("ct"), ScalarType::Int16).as<std::int16_t>();
            for (int z = 0; z < 16; ++z)
                for (int y = 0; y < 20; ++y)
                    for (int x = 0; x < 24; ++x) f[v->index(x, y, z)] = std::int16_t(-1000 + 80 * x + 3 * y * z);
            f[v->index(23, 19, 15)] = std::int16_t(metal);
            v->field(0).invalidateStatistics();
            return v;
        };
        const auto a = make(1000), b = make(3000);
        SignatureParameters sp;
        sp.attributes = {
            {SomAttribute::Scalar, 0, 1.3}, {SomAttribute::Gradient, 0, 1}, {SomAttribute::LocalMean, 0, 1, 1}, {SomAttribute::LocalStdDev, 0, 1, 1}};
        const Signatures onA = Signatures::compute(*a, sp);
        SomModel m;
        m.signature = sp;
        m.ranges = onA.ranges();
        m.primaryRange = a->primary().range();
        m.map = std::make_shared<SomMap>(SomTopology::grid(4, 3), onA.weights(), 8);
        QString error;
        const auto saved = SomModel::fromJson(m.toJson(), &error);
        QVERIFY2(saved && saved->primaryRange == m.primaryRange, qPrintable(error));
        const Signatures onB = Signatures::compute(*b, sp, saved->rangesOver(*b));
        const Signatures asSaved = Signatures::compute(*b, sp, saved->ranges);
        double worst = 0, unrestated = 0;
        for (int z = 2; z < 12; ++z)
            for (int y = 2; y < 16; ++y)
                for (int x = 2; x < 20; ++x) {
                    const std::size_t i = a->index(x, y, z);
                    for (int k = 0; k < onA.dimension(); ++k) {
                        worst = std::max(worst, double(std::abs(onB.value(i, k) - onA.value(i, k))));
                        unrestated = std::max(unrestated, double(std::abs(asSaved.value(i, k) - onA.value(i, k))));
                    }
                }
        qInfo("signatures on the wider scan against the training scan's: %.2g restated, %.2g as saved", worst, unrestated);
        QVERIFY2(worst < 1e-3, qPrintable(QString::number(worst)));  // both scans in 16-bit words, the wider one coarser
        QVERIFY(unrestated > 0.05);
        QJsonObject old = m.toJson();
        old.remove(QStringLiteral("primaryRange"));
        const auto legacy = SomModel::fromJson(old, &error);
        QVERIFY(legacy && !legacy->primaryRange);
        QVERIFY(legacy->rangesOver(*b) == legacy->ranges);
    }

    void mapTfRendersOnlyWhereTheMapSaysSo() {
        // Coordinates: the left half of the volume maps to (0.2, 0.5), the right half to (0.8, 0.5),
        // a border of background. A TF opaque around (0.8, 0.5) shows only the right half.
        auto volume = std::make_shared<Volume>(Volume::Dimensions{16, 16, 16});
        auto& f = volume->addField(QStringLiteral("v"), ScalarType::UInt8);
        std::fill(f.as<std::uint8_t>(), f.as<std::uint8_t>() + volume->voxelCount(), std::uint8_t(100));
        f.invalidateStatistics();
        auto coords = std::make_shared<MapCoordinates>(SomTopology::Kind::Grid, volume->dimensions(), QStringLiteral("halves"));
        for (int z = 0; z < 16; ++z)
            for (int y = 0; y < 16; ++y)
                for (int x = 0; x < 16; ++x) coords->set(volume->index(x, y, z), x < 8 ? 0.2f : 0.8f, 0.5f, 1.f);
        DerivedData derived;
        derived.reset(volume);
        derived.insert(volume, MapCoordinates::derivedKey(coords->id()), coords->field());
        MapTransferFunction tf(SomTopology::Kind::Grid, QStringLiteral("halves"), 32);
        tf = tf.withGaussian({{0.8f, 0.5f, 0.f}, 0.1f, 0.9f}, {MapColourSource::Constant, QColor(255, 255, 255), {0, 1, 2}}, nullptr);
        RenderOptions o;
        o.size = QSize(64, 64);
        o.background = Qt::black;
        const QImage img = renderVolume(*volume, tf, ViewState{}, o, nullptr, &derived);
        // The default camera looks along -z with x to the right.
        QVERIFY(qGray(img.pixel(44, 32)) > 100);
        QVERIFY(qGray(img.pixel(20, 32)) < 10);
        // Without its coordinates in the derived data: refused with the kind and the id named,
        // never an empty box.
        MapTransferFunction orphan(SomTopology::Kind::Grid, QStringLiteral("nowhere"), 16);
        QString error;
        const QImage none = renderVolume(*volume, static_cast<const TransferFunction&>(orphan), ViewState{}, o, nullptr, &derived, &error);
        QVERIFY(none.isNull());
        QVERIFY2(error.contains(QStringLiteral("som-map")) && error.contains(QStringLiteral("nowhere")), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestSom)
#include "test_som.moc"
