// Boundary emphasis against the analytic answer: slabs with boundaries blurred by a Gaussian of
// known sigma between known values (8-bit and 16-bit). p(v) must give the true signed distance to
// the boundary within 0.5 voxel over the middle 80 % of each transition, the estimated sigma must
// be within 10 %, and the chosen boundary values must lie inside the true transitions.
#include "BoundaryEmphasis.h"

#include "tfd/ColourMaps.h"

#include "Numeric.h"

#include <QTest>

#include <cmath>

using namespace tfd;
using namespace tfd::boundary;
using tfd::test::phi;

namespace {

struct Slabs {
    double a, b, c;  // materials: x < x0 is a, x0 < x < x1 is b, x > x1 is c (a < b < c)
    double x0, x1, sigma;
};

double profile(const Slabs& s, double x) { return s.a + (s.b - s.a) * phi((x - s.x0) / s.sigma) + (s.c - s.b) * phi((x - s.x1) / s.sigma); }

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
                if (type == ScalarType::UInt8)
                    f.as<std::uint8_t>()[i] = std::uint8_t(value);
                else
                    f.as<std::int16_t>()[i] = std::int16_t(value);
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
            QVERIFY2(std::abs(a.p[i] - expected) <= 0.5, qPrintable(QStringLiteral("p(%1) = %2, true distance %3").arg(v).arg(a.p[i]).arg(expected)));
            ++checked;
        }
    }
    QVERIFY(checked >= 10);
    QVERIFY(!a.boundaryValues.empty());
    bool inFirst = false, inSecond = false;
    for (double v : a.boundaryValues) {
        const bool first = v > s.a && v<s.b, second = v> s.b && v < s.c;
        QVERIFY2(first || second, qPrintable(QStringLiteral("boundary value %1 outside the transitions").arg(v)));
        inFirst = inFirst || first;
        inSecond = inSecond || second;
    }
    QVERIFY(inFirst && inSecond);
}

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

    void colourMapPaletteColoursEachMaterialByItsValue() {
        auto volume = makeSlabs({20, 110, 230, 20, 44, 2.0}, ScalarType::UInt8);
        BoundaryParameters params;
        params.valueBins = 100;
        const BoundaryAnalysis a = BoundaryAnalysis::compute(*volume, volume->primary().range(), params);
        TfGenerationParameters gen;
        QVERIFY(setPalette(QStringLiteral("viridis"), gen));
        QCOMPARE(gen.colours, BoundaryColours::Map);
        QCOMPARE(paletteName(gen), QStringLiteral("viridis"));
        QVERIFY(!setPalette(QStringLiteral("no-such-map"), gen));
        QCOMPARE(paletteName(gen), QStringLiteral("viridis"));  // unchanged
        std::mt19937_64 rng(7);
        const TransferFunction1D tf = generateBoundaryTf(a, gen, rng);
        // Every visible entry's colour lies on viridis (a blend of two nearby map colours at most).
        const ColourMap& viridis = *ColourMap::byId(QStringLiteral("viridis"));
        int visible = 0;
        for (int i = 0; i < tf.tableSize(); ++i) {
            const Rgba c = tf.table()[std::size_t(i)];
            if (c.a < 0.05f) continue;
            ++visible;
            float nearest = 1.f;
            for (int k = 0; k <= 1000; ++k) {
                const Rgb m = viridis.at(k / 1000.0);
                nearest = std::min(nearest, std::max({std::abs(m[0] - c.r), std::abs(m[1] - c.g), std::abs(m[2] - c.b)}));
            }
            QVERIFY2(nearest < 0.08f, qPrintable(QStringLiteral("entry %1 is %2 off viridis").arg(i).arg(nearest)));
        }
        QVERIFY(visible > 0);
        QVERIFY(palettes().size() >= 20);  // random, tissue and the colour maps
        QCOMPARE(palettes()[2].first, ColourMap::all().front().id);
    }
};

QTEST_GUILESS_MAIN(TestBoundary)
#include "test_boundary.moc"
