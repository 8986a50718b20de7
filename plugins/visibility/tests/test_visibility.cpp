// Visibility histograms and visibility-driven opacity (Correa and Ma 2011) with the CPU reference,
// and the occlusion spectrum's field (Correa and Ma 2009), on synthetic volumes whose answers are
// known by construction: two nested shells, and a dense core in a cavity beside a thin shell of
// the same value.
#include "Shells.h"
#include "VisibilityDesign.h"

#include "tfd/CpuRenderer.h"
#include "tfd/Occlusion.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace tfd;
using namespace tfd::visibility;
using namespace tfd::test::shells;

namespace {

ViewState frontView() {
    ViewState view;
    view.camera.azimuth = 0.f;
    view.camera.elevation = 0.f;
    view.camera.zoom = 1.f;
    return view;
}

}  // namespace

class TestVisibility : public QObject {
    Q_OBJECT

private slots:
    void theHistogramSumsToTheImagesOpacity() {
        const auto v = nestedShells();
        const TransferFunction1D tf = shellsTf();
        QImage image;
        RenderOptions options;
        options.size = QSize(96, 96);
        const VisibilityHistogram h = measureVisibility(*v, tf.classification({*v, nullptr}), frontView(), options, nullptr, &image);
        QVERIFY(!h.isEmpty());
        QCOMPARE(h.pixels, options.size);
        QVERIFY(h.accumulatedAlpha > 0.1 * 96 * 96);  // the outer shell covers 17 % of the frame
        QVERIFY(std::abs(h.total() - h.accumulatedAlpha) < 1e-6 * h.accumulatedAlpha);
        // The shares of the two ranges (each with a bin's margin: the bins at an end count in
        // proportion) add up to everything.
        const double outer = h.shareOf({68, 132}), inner = h.shareOf({168, 232});
        QVERIFY(std::abs(outer + inner - 1.0) < 1e-6);
        // One ray: the centre pixel's ray crosses the outer shell twice and the inner shell twice.
        const VisibilityHistogram ray = measureVisibility(*v, tf.classification({*v, nullptr}), frontView(), options, nullptr, nullptr,
                                                          QPoint(48, 48));
        QCOMPARE(ray.pixels, options.size);
        QVERIFY(ray.accumulatedAlpha > 0.9 && ray.accumulatedAlpha <= 1.0);
        QVERIFY(std::abs(ray.total() - ray.accumulatedAlpha) < 1e-5);  // the ray composites in float
    }

    // A thin peak the samples step over: pre-integration draws it, and visibility credits it (the
    // slab's extinction-weighted centre), not the values at the samples on either side.
    void aThinPeakBetweenSamplesIsCredited() {
        const auto v = nestedShells();
        TransferFunction1D spike(ValueRange{0, 250});
        spike.setPoints({{48, {1, 1, 1, 0}}, {50, {1, 1, 1, 0.9f}}, {52, {1, 1, 1, 0}}});
        const VisibilityHistogram h = makeVisibilityEvaluator(v, nullptr, frontView(), QSize(96, 96))(spike,
                                                                                                      nullptr);  // pre-integrated, 1+ voxel steps
        QVERIFY(h.total() > 10.0);
        qInfo("thin peak's share: %.4f", h.shareOf({47, 53}));
        QVERIFY(h.shareOf({47, 53}) > 0.95);
    }

    void makeVisibleShowsTheInnerShell() {
        const auto v = nestedShells();
        const TransferFunction1D tf = shellsTf();
        const ViewState view = frontView();
        const VisibilityEvaluator evaluate = makeVisibilityEvaluator(v, nullptr, view, QSize(96, 96));
        const VisibilityHistogram before = evaluate(tf, nullptr);
        const double innerBefore = before.shareOf({170, 230});
        qInfo("inner shell's share with the outer opaque: %.4f", innerBefore);
        QVERIFY(innerBefore < 0.01);

        QString error;
        const auto design = makeVisible(tf, {170, 230}, evaluate, nullptr, &error);
        QVERIFY2(design, qPrintable(error));
        qInfo("make visible: %.4f -> %.4f in %d evaluations", design->before, design->after, design->evaluations);
        QCOMPARE(design->before, innerBefore);
        QVERIFY(design->after > 0.5);
        QVERIFY(std::abs(evaluate(design->tf, nullptr).shareOf({170, 230}) - design->after) < 1e-9);
        // The shape is kept: the outer shell's peak is lowered, not moved or removed, the colours are
        // the same, and the inner peak is still at 200.
        const Rgba outerPeak = design->tf.evaluate(kOuter), innerPeak = design->tf.evaluate(kInner);
        QVERIFY(outerPeak.a > 0.f && outerPeak.a < 0.9f);
        QVERIFY(std::abs(outerPeak.b - 1.f) < 1e-3f && std::abs(innerPeak.r - 1.f) < 1e-3f);
        QVERIFY(innerPeak.a >= 0.9f - 1e-4f);
        QVERIFY(design->tf.evaluate(150).a < 1e-4f);

        // The picture: the inner shell's silhouette (radius 13 of the box's half-diagonal) shows red
        // after, blue before; the ring between the silhouettes stays blue.
        RenderOptions options;
        options.size = QSize(128, 128);
        options.background = Qt::black;
        const QImage was = renderVolume(*v, tf, view, options), now = renderVolume(*v, design->tf, view, options);
        const VolumeFrame frame(*v);
        const double pixelsPerMm = 64.0 / frame.radius;  // the bounding sphere fills the image at zoom 1
        auto at = [&](const QImage& image, double radiusMm) { return image.pixelColor(64 + int(radiusMm * pixelsPerMm), 64); };
        for (double r : {0.0, 5.0, 9.0}) {
            QVERIFY2(at(was, r).blue() > at(was, r).red(), qPrintable(QString::number(r)));
            QVERIFY2(at(now, r).red() > at(now, r).blue(), qPrintable(QStringLiteral("r %1: %2").arg(r).arg(at(now, r).name())));
        }
        QVERIFY(at(now, 19.0).blue() > at(now, 19.0).red());
    }

    void balanceEvensTheShares() {
        const auto v = nestedShells();
        const VisibilityEvaluator evaluate = makeVisibilityEvaluator(v, nullptr, frontView(), QSize(96, 96));
        QString error;
        const auto design = balance(shellsTf(), evaluate, nullptr, &error);
        QVERIFY2(design, qPrintable(error));
        QCOMPARE(int(design->rangesAfter.size()), 2);
        qInfo("balance: spread %.3f -> %.3f, shares %.3f and %.3f, %d evaluations", design->before, design->after, design->rangesAfter[0].share,
              design->rangesAfter[1].share, design->evaluations);
        QVERIFY(design->before > 0.45);
        QVERIFY(design->after < 0.1);
        for (const VisibleRange& r : design->rangesAfter) QVERIFY(r.share > 0.35 && r.share < 0.65);
        // A TF with one opaque range has nothing to balance.
        TransferFunction1D one(ValueRange{0, 250});
        one.setPoints({{70, {1, 1, 1, 0}}, {100, {1, 1, 1, 0.5f}}, {130, {1, 1, 1, 0}}});
        QVERIFY(!balance(one, evaluate, nullptr, &error));
        QVERIFY(error.contains(QLatin1String("two")));
    }

    void scalingKeepsEverythingOutsideTheRanges() {
        const TransferFunction1D tf = shellsTf();
        const TransferFunction1D scaled = scaledOpacity(tf, {{60, 140}}, {0.5});
        for (double v = 0; v <= 250; v += 2.5) {
            const float a = tf.evaluate(v).a, b = scaled.evaluate(v).a;
            if (v >= 61 && v <= 139)
                QVERIFY2(std::abs(b - 0.5f * a) < 2e-3f, qPrintable(QString::number(v)));
            else if (v <= 59 || v >= 141)
                QVERIFY2(std::abs(b - a) < 1e-6f, qPrintable(QString::number(v)));
        }
        const auto runs = opaqueRanges(tf);
        QCOMPARE(int(runs.size()), 2);
        QVERIFY(runs[0].min > 69 && runs[0].max < 131 && runs[1].min > 169 && runs[1].max < 231);
    }

    // The occlusion field against the definition summed voxel by voxel (zero outside the grid).
    void occlusionMatchesTheBruteForceSum() {
        const Volume::Dimensions d{19, 16, 13};
        Volume v(d);
        auto* data = v.addField(QStringLiteral("noise"), ScalarType::Float32).as<float>();
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> u(-3.f, 5.f);
        for (std::size_t i = 0; i < v.voxelCount(); ++i) data[i] = u(rng);
        const ValueRange range = v.primary().range();
        for (int r : {1, 3, 5}) {
            derived::OcclusionParameters p;
            p.radius = r;
            const auto field = derived::computeOcclusion(v, p);
            QVERIFY(field->persistent);
            double worst = 0.0;
            const auto& words = v.primary().normalised16();
            for (int z = 0; z < d[2]; ++z)
                for (int y = 0; y < d[1]; ++y)
                    for (int x = 0; x < d[0]; ++x) {
                        double sum = 0.0;
                        int cells = 0;
                        for (int dz = -r; dz <= r; ++dz)
                            for (int dy = -r; dy <= r; ++dy)
                                for (int dx = -r; dx <= r; ++dx) {
                                    if (dx * dx + dy * dy + dz * dz > r * r) continue;
                                    ++cells;
                                    const int xx = x + dx, yy = y + dy, zz = z + dz;
                                    if (xx < 0 || yy < 0 || zz < 0 || xx >= d[0] || yy >= d[1] || zz >= d[2]) continue;
                                    sum += words[v.index(xx, yy, zz)] / 65535.0;
                                }
                        worst = std::max(worst, std::abs(double(field->value(v.index(x, y, z))) - sum / cells));
                    }
            qInfo("radius %d: worst error %.2e (one 16-bit step is %.2e)", r, worst, 1.0 / 65535.0);
            QVERIFY(worst <= 0.5 / 65535.0 + 1e-7);
        }
        Q_UNUSED(range);
        // Another occupancy: a table over the normalised words (the TF's opacity).
        derived::OcclusionParameters p;
        p.radius = 2;
        p.occupancy.assign(65536, 0.f);
        for (std::size_t i = 40000; i < 65536; ++i) p.occupancy[i] = 1.f;
        p.occupancyName = QStringLiteral("opacity");
        const auto thresholded = derived::computeOcclusion(v, p);
        QVERIFY(thresholded->meta.value("occupancy").toString() == QLatin1String("opacity"));
        QVERIFY(thresholded->description.contains(QLatin1String("opacity")));
    }

    // A dense core inside a cavity, and a thin shell of the same value: one value, so a value range
    // cannot tell them apart, and both have strong gradients at their surfaces; occlusion can.
    void valueByOcclusionSeparatesACoreFromAThinShell() {
        const int n = 48;
        Volume v(Volume::Dimensions{n, n, n});
        auto* data = v.addField(QStringLiteral("value"), ScalarType::Int16).as<std::int16_t>();
        std::vector<int> label(v.voxelCount(), 0);  // 1 core, 2 shell
        for (int z = 0; z < n; ++z)
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) {
                    const double core = std::sqrt(std::pow(x - 12, 2) + std::pow(y - 24, 2) + std::pow(z - 24, 2));
                    const double shell = std::sqrt(std::pow(x - 36, 2) + std::pow(y - 24, 2) + std::pow(z - 24, 2));
                    const std::size_t i = v.index(x, y, z);
                    if (core <= 8.5) label[i] = 1;
                    if (shell >= 8.0 && shell <= 9.5) label[i] = 2;
                    data[i] = std::int16_t(label[i] ? 1000 : 0);
                }
        derived::OcclusionParameters p;
        p.radius = 4;
        const auto occ = derived::computeOcclusion(v, p);
        // The rectangle value in [900, 1100] x occlusion in [0.4, 1]: the core's surface voxels see
        // about half their sphere filled, the shell's at most a third.
        int core = 0, coreIn = 0, shell = 0, shellIn = 0;
        for (std::size_t i = 0; i < v.voxelCount(); ++i) {
            const bool in = v.primary().value(i) >= 900 && occ->value(i) >= 0.4f;
            if (label[i] == 1) ++core, coreIn += in;
            if (label[i] == 2) ++shell, shellIn += in;
        }
        qInfo("value x occlusion rectangle: %d of %d core voxels, %d of %d shell voxels", coreIn, core, shellIn, shell);
        QVERIFY(coreIn >= 0.9 * core);
        QVERIFY(shellIn <= 0.02 * shell);
    }
};

QTEST_GUILESS_MAIN(TestVisibility)
#include "test_visibility.moc"
