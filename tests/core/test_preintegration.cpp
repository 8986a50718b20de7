// Pre-integration tables against direct numerical integration of the volume-rendering integral
// (fine Riemann sums along the slab), on smooth and on sharp TFs: the full table within 1e-3;
// the simplified table against its own closed form (trapezoids of extinction and colour).
#include "tfd/CpuRenderer.h"
#include "tfd/PreIntegration.h"
#include "tfd/SamplePhantom.h"

#include <QColor>
#include <QImage>
#include <QTest>

#include <cmath>
#include <random>

using namespace tfd;

namespace {

// The slab from table coordinate sf to sb of length d, integrated front to back in `steps` steps.
Rgba riemann(const std::vector<Rgba>& table, double sf, double sb, double d, int steps = 20000) {
    const int n = int(table.size());
    double r = 0, g = 0, b = 0, t = 1;
    const double dt = d / steps;
    for (int i = 0; i < steps; ++i) {
        const double s = sf + (sb - sf) * (i + 0.5) / steps;
        const int i0 = std::min(int(s), n - 2), i1 = i0 + 1;
        const double f = s - i0;
        auto lerp = [&](float Rgba::*m) { return double(table[std::size_t(i0)].*m) * (1 - f) + double(table[std::size_t(i1)].*m) * f; };
        const double tau0 = -std::log(1.0 - std::min(double(table[std::size_t(i0)].a), 0.99999));
        const double tau1 = -std::log(1.0 - std::min(double(table[std::size_t(i1)].a), 0.99999));
        const double tau = tau0 * (1 - f) + tau1 * f;
        const double alpha = 1.0 - std::exp(-tau * dt);
        r += t * alpha * lerp(&Rgba::r);
        g += t * alpha * lerp(&Rgba::g);
        b += t * alpha * lerp(&Rgba::b);
        t *= 1.0 - alpha;
    }
    return {float(r), float(g), float(b), float(1.0 - t)};
}

std::vector<Rgba> smoothTf(int n) {
    std::vector<Rgba> t(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double x = double(i) / (n - 1);
        t[std::size_t(i)] = {float(0.5 + 0.5 * std::sin(6 * x)), float(x), float(1 - x),
                             float(0.6 * std::exp(-std::pow((x - 0.3) / 0.08, 2)) + 0.9 * std::exp(-std::pow((x - 0.7) / 0.05, 2)))};
    }
    return t;
}

// Thin spikes and steps of opacity up to 0.99, changing colour at each.
std::vector<Rgba> sharpTf(int n) {
    std::vector<Rgba> t(std::size_t(n), Rgba{0.2f, 0.2f, 0.2f, 0.f});
    t[std::size_t(n / 5)] = {1, 0, 0, 0.99f};
    t[std::size_t(n / 2)] = {0, 1, 0, 0.7f};
    for (int i = 3 * n / 4; i < n; ++i) t[std::size_t(i)] = {0, 0, 1, 0.95f};
    return t;
}

double maxError(const Rgba& a, const Rgba& b) {
    return std::max({std::abs(double(a.r) - b.r), std::abs(double(a.g) - b.g), std::abs(double(a.b) - b.b), std::abs(double(a.a) - b.a)});
}

}  // namespace

class TestPreIntegration : public QObject {
    Q_OBJECT

    void checkFullTable(const std::vector<Rgba>& tf, float length) {
        const auto table = FullPreIntegrationTable::build(tf, length);
        const int n = int(tf.size());
        QCOMPARE(table.size(), n);
        std::mt19937 rng(5);
        std::uniform_int_distribution<int> pick(0, n - 1);
        double worst = 0.0;
        int worstFront = 0, worstBack = 0;
        // Every pair near the diagonal (the hard, thick-piece cases) and random pairs elsewhere.
        std::vector<std::pair<int, int>> pairs;
        for (int i = 0; i < n; ++i)
            for (int k = -3; k <= 3; ++k)
                if (i + k >= 0 && i + k < n) pairs.emplace_back(i, i + k);
        for (int i = 0; i < 600; ++i) pairs.emplace_back(pick(rng), pick(rng));
        for (const auto& [f, b] : pairs) {
            const double e = maxError(table.at(f, b), riemann(tf, f, b, length, 4000));
            if (e > worst) worst = e, worstFront = f, worstBack = b;
        }
        qInfo("%d entries, slab %.2f: largest error %.2g at (%d, %d)", n, double(length), worst, worstFront, worstBack);
        QVERIFY2(worst <= 1e-3, qPrintable(QStringLiteral("error %1 at (%2, %3)").arg(worst).arg(worstFront).arg(worstBack)));
    }

private slots:
    void fullTableMatchesTheIntegralOnSmoothTfs() {
        checkFullTable(smoothTf(256), 1.0f);
        checkFullTable(smoothTf(256), 0.5f);
    }

    void fullTableMatchesTheIntegralOnSharpTfs() {
        checkFullTable(sharpTf(256), 1.0f);
        checkFullTable(sharpTf(64), 2.0f);
    }

    void selfAttenuationMatters() {
        // An opaque red front and a green back: the red entry hides the green one when met first.
        std::vector<Rgba> tf = {{1, 0, 0, 0.95f}, {0, 1, 0, 0.95f}};
        const auto table = FullPreIntegrationTable::build(tf, 1.0f);
        QVERIFY(table.at(0, 1).r > table.at(0, 1).g);
        QVERIFY(table.at(1, 0).g > table.at(1, 0).r);
        QVERIFY(std::abs(table.at(0, 1).a - table.at(1, 0).a) < 1e-6);  // opacity does not depend on the direction
    }

    void simplifiedTableIsItsClosedForm() {
        const auto tf = smoothTf(128);
        const auto cum = preIntegrationTable(tf);
        // Entry i holds the trapezoid integrals of tau and tau * colour from 0 to i.
        double tau = 0, red = 0;
        for (std::size_t i = 1; i < tf.size(); ++i) {
            const double t0 = -std::log(1.0 - std::min(double(tf[i - 1].a), 0.9999)), t1 = -std::log(1.0 - std::min(double(tf[i].a), 0.9999));
            tau += 0.5 * (t0 + t1);
            red += 0.5 * (t0 * tf[i - 1].r + t1 * tf[i].r);
            QVERIFY(std::abs(cum[i].a - tau) <= 1e-4 * std::max(1.0, tau));
            QVERIFY(std::abs(cum[i].r - red) <= 1e-4 * std::max(1.0, red));
        }
    }

    void preIntegrationBeatsPostClassificationAtFewSamples() {
        // A thin, high-frequency TF on the phantom: at 2-voxel steps post-classification misses
        // the spikes between samples; both pre-integrations stay close to a 1/8-voxel reference.
        auto volume = SamplePhantom::create(48);
        const ValueRange r = volume->primary().range();
        TransferFunction1D tf(r, 1024);
        std::vector<ControlPoint> points{{r.min, {0, 0, 0, 0}}};
        for (int i = 1; i < 12; ++i) {
            const double v = r.min + r.span() * i / 12.0;
            points.push_back({v - r.span() * 0.004, {0, 0, 0, 0}});
            points.push_back({v, {float(i % 3 == 0), float(i % 3 == 1), float(i % 3 == 2), 0.8f}});
            points.push_back({v + r.span() * 0.004, {0, 0, 0, 0}});
        }
        points.push_back({r.max, {0, 0, 0, 0}});
        tf.setPoints(points);
        RenderOptions o;
        o.size = QSize(96, 96);
        o.stepVoxels = 0.125f;
        const QImage reference = renderVolume(*volume, tf, ViewState{}, o);
        o.stepVoxels = 2.0f;
        const QImage post = renderVolume(*volume, tf, ViewState{}, o);
        o.preIntegrated = true;
        const QImage simplified = renderVolume(*volume, tf, ViewState{}, o);
        o.fullPreIntegration = true;
        const QImage full = renderVolume(*volume, tf, ViewState{}, o);
        auto rms = [&](const QImage& image) {
            double sum = 0;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x) {
                    const QColor a = image.pixelColor(x, y), b = reference.pixelColor(x, y);
                    sum += std::pow(a.red() - b.red(), 2) + std::pow(a.green() - b.green(), 2) + std::pow(a.blue() - b.blue(), 2);
                }
            return std::sqrt(sum / (3.0 * image.width() * image.height()));
        };
        const double ePost = rms(post), eSimplified = rms(simplified), eFull = rms(full);
        qInfo("RMS against 1/8-voxel steps, at 2-voxel steps: post-classified %.2f, simplified %.2f, full %.2f", ePost, eSimplified, eFull);
        QVERIFY(eSimplified < ePost);
        QVERIFY(eFull < ePost);
        QVERIFY(eFull <= eSimplified * 1.05);  // self-attenuation inside the slab is the better model
    }
};

QTEST_GUILESS_MAIN(TestPreIntegration)
#include "test_preintegration.moc"
