// Paint (issue 27) without GL: strokes placed as a user places them (discs of 4 mm on a few axial
// slices, keep where a 7 x 7 patch is all in the keep window, hide on bone and air), then the
// features, training, classifying, and a retraining after one more stroke (what the view waits for
// after a stroke), timed; against the gradient magnitude of the same volume in the same run (the
// derived field every designer computes first).
// Usage: tfd_bench_paint VOLUME --keep LO,HI --hide-above H [--slices N]
#include "FitTransferFunction.h"
#include "PaintClassifier.h"
#include "PaintStrokes.h"

#include "tfd/Derivatives.h"
#include "tfd/VolumeIO.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QStringList>

#include <cstdio>

using namespace tfd;
using namespace tfd::paint;

namespace {

double seconds(QElapsedTimer& t) {
    const double s = double(t.nsecsElapsed()) * 1e-9;
    t.restart();
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    const auto option = [&](const char* name, const QString& fallback) {
        const qsizetype i = args.indexOf(QLatin1String(name));
        return i > 0 ? args.value(i + 1) : fallback;
    };
    if (args.size() < 2) {
        std::fprintf(stderr, "usage: tfd_bench_paint VOLUME --keep LO,HI --hide-above H [--slices N]\n");
        return 2;
    }
    const QStringList keepWindow = option("--keep", QStringLiteral("20,60")).split(QLatin1Char(','));
    const double lo = keepWindow.value(0).toDouble(), hi = keepWindow.value(1).toDouble();
    const double bone = option("--hide-above", QStringLiteral("500")).toDouble();
    const int slices = std::max(1, option("--slices", QStringLiteral("3")).toInt());
    NullJobControl control;
    QString error;
    std::shared_ptr<const Volume> volume = VolumeIO::open(args[1], control, &error);
    if (!volume) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 1;
    }
    (void)volume->primary().normalised16();
    const auto& d = volume->dimensions();
    const ScalarField& f = volume->primary();
    StrokeMask strokes(d);
    auto patch = [&](int x, int y, int z, auto&& inside) {
        for (int j = -3; j <= 3; ++j)
            for (int i = -3; i <= 3; ++i)
                if (!inside(f.value(volume->index(x + i, y + j, z)))) return false;
        return true;
    };
    auto paintSlice = [&](int z, StrokeMask& mask, int most) {
        int keeps = 0, hides = 0;
        const int step = std::max(8, d[0] / 20);
        for (int y = 4; y < d[1] - 4; y += step)
            for (int x = 4; x < d[0] - 4; x += step) {
                const QVector3D c{float(x), float(y), float(z)};
                if (keeps < most && patch(x, y, z, [&](double v) { return v >= lo && v <= hi; })) {
                    mask.dab(*volume, c, 2, 4.0, kKeep, nullptr);
                    ++keeps;
                } else if (hides < most && patch(x, y, z, [&](double v) { return v >= bone || v <= -500; })) {
                    mask.dab(*volume, c, 2, 4.0, kHide, nullptr);
                    ++hides;
                }
            }
    };
    for (int s = 0; s < slices; ++s) paintSlice(d[2] * (s + 1) / (slices + 1), strokes, 8);
    std::printf("%s: %d x %d x %d, %zu keep and %zu hide voxels painted on %d slices (%.3f %% of the volume)\n", qPrintable(args[1]), d[0], d[1],
                d[2], strokes.keepCount(), strokes.hideCount(), slices,
                100.0 * double(strokes.keepCount() + strokes.hideCount()) / double(volume->voxelCount()));
    if (strokes.keepCount() == 0 || strokes.hideCount() == 0) {
        std::fprintf(stderr, "no strokes of one class: widen --keep or lower --hide-above\n");
        return 1;
    }
    QElapsedTimer t;
    t.start();
    const auto g = derived::computeDerivatives(*volume, 0, 0.5, false).gradient;
    const double gradientS = seconds(t);
    DerivedData store;
    store.reset(volume);
    const auto set = voxelFeatures(&store, volume, defaultFeatures(*volume, false));
    const double featureS = seconds(t);
    const TrainingResult first = train(*volume, *set, strokes.voxelsOf(kKeep), strokes.voxelsOf(kHide), nullptr);
    const double trainS = seconds(t);
    const auto probability = classify(*set, first.model);
    const double classifyS = seconds(t);
    // One more stroke, on a slice between the others: the update the view waits for.
    StrokeMask more = strokes;
    paintSlice(d[2] / (2 * (slices + 1)) + d[2] / (slices + 1), more, 2);
    t.restart();
    const TrainingResult again = train(*volume, *set, more.voxelsOf(kKeep), more.voxelsOf(kHide), &first.model);
    const auto updated = classify(*set, again.model);
    const double updateS = seconds(t);
    const FittedTransferFunction fit = fitTransferFunction1D(*volume, *updated, QColor(230, 120, 60), 0.8);
    const double fitS = seconds(t);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < updated->voxelCount(); ++i) kept += updated->words()[i] > updated->quantise(0.5f);
    std::printf(
        "gradient magnitude %.2f s; features %.2f s (%.2fx), training %.2f s (%d epochs), classifying %.2f s: "
        "train + classify from scratch %.2f s (with the features %.2f s)\n",
        gradientS, featureS, featureS / gradientS, trainS, first.epochs, classifyS, trainS + classifyS, featureS + trainS + classifyS);
    std::printf("after one more stroke: retrain (%d epochs, warm) + classify %.2f s; kept %.2f %% of the voxels; nearest 1D TF %.2f s, IoU %.3f\n",
                again.epochs, updateS, 100.0 * double(kept) / double(updated->voxelCount()), fitS, fit.iou);
    (void)g;
    (void)probability;
    return 0;
}
