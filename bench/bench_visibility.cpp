// Visibility (issue 26) without GL: the occlusion field of a volume (radius 4 voxels, all cores),
// against the gradient magnitude of the same volume in the same run (the derived field every
// designer computes first); and "Make visible" and one CPU visibility histogram on it.
// Usage: tfd_bench_visibility VOLUME [--radius R] — the 1 mm head CT for the target.
#include "VisibilityDesign.h"

#include "tfd/CpuRenderer.h"
#include "tfd/Derivatives.h"
#include "tfd/JobRunner.h"
#include "tfd/Occlusion.h"
#include "tfd/VolumeIO.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QStringList>

#include <cstdio>

using namespace tfd;

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    if (args.size() < 2) {
        std::fprintf(stderr, "usage: tfd_bench_visibility VOLUME [--radius R]\n");
        return 2;
    }
    const int r = args.indexOf(QStringLiteral("--radius")) > 0 ? args.value(args.indexOf(QStringLiteral("--radius")) + 1).toInt() : 4;
    NullJobControl control;
    QString error;
    std::shared_ptr<const Volume> volume = VolumeIO::open(args[1], control, &error);
    if (!volume) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 1;
    }
    (void)volume->primary().normalised16();  // the words both read, made once beforehand
    QElapsedTimer timer;
    timer.start();
    derived::OcclusionParameters p;
    p.radius = r;
    const auto occlusion = derived::computeOcclusion(*volume, p);
    const double occlusionS = double(timer.nsecsElapsed()) * 1e-9;
    timer.restart();
    const auto g = derived::computeDerivatives(*volume, 0, 0.5, false).gradient;
    const double gradientS = double(timer.nsecsElapsed()) * 1e-9;
    const auto& d = volume->dimensions();
    const auto tf = TransferFunction1D::defaultFor(volume->primary(), volume->modality);
    ViewState view;
    view.camera = Camera::home(volume->direction());
    const VisibilityEvaluator evaluate = makeVisibilityEvaluator(volume, nullptr, view, QSize(160, 160));
    timer.restart();
    const VisibilityHistogram h = evaluate(tf, nullptr);
    const double histogramS = double(timer.nsecsElapsed()) * 1e-9;
    const auto runs = opaqueRanges(tf);
    std::printf(
        "{\"volume\": [%d, %d, %d], \"radius\": %d, \"occlusion_s\": %.3f, \"gradient_s\": %.3f, \"cpu_histogram_160_s\": %.3f, \"runs\": %zu, "
        "\"total\": %.1f}\n",
        d[0], d[1], d[2], r, occlusionS, gradientS, histogramS, runs.size(), h.total());
    return occlusion && g ? 0 : 1;
}
