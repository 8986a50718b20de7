// Boundary emphasis and the gallery, measured. (1) Derivatives + histogram volume + p(v) for a
// 256^3 8-bit volume and a 512 x 512 x 400 16-bit CT, against a naive single-threaded
// implementation of the same maths (a direct, non-separable 3D Gaussian per voxel, then the same
// differences and histogram) in the same run. (2) Boundary emphasis to a full gallery of 36
// thumbnails, and one Evolve, through the gallery panel as the app runs it, on the sample and on
// the real scans (ch2, the shared CT).
#include "BenchVolumes.h"
#include "GalleryPanel.h"

#include "BoundaryEmphasis.h"
#include "tfd/HostContext.h"
#include "tfd/SamplePhantom.h"
#include "tfd/VolumeIO.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QTimer>

#include <cmath>
#include <cstdio>

using namespace tfd;
using namespace tfd::boundary;
using namespace tfd::genetic;
using tfd::bench::resampled;

namespace {

// The naive version: one thread, a direct 3D Gaussian (radius 3 sigma) per voxel, the same
// central differences, and the (v, g, h) histogram. Only slices [0, zEnd) are computed.
double naiveSeconds(const Volume& volume, double sigma, int zEnd) {
    QElapsedTimer t;
    t.start();
    const auto& d = volume.dimensions();
    const int r = int(std::ceil(3 * sigma));
    std::vector<float> k(static_cast<std::size_t>(2 * r + 1));
    float sum = 0;
    for (int i = -r; i <= r; ++i) sum += (k[std::size_t(i + r)] = float(std::exp(-0.5 * i * i / (sigma * sigma))));
    for (auto& x : k) x /= sum;
    const int zs = std::min(d[2], zEnd + 2);
    std::vector<float> smooth(static_cast<std::size_t>(d[0]) * std::size_t(d[1]) * std::size_t(zs));
    for (int z = 0; z < zs; ++z)
        for (int y = 0; y < d[1]; ++y)
            for (int x = 0; x < d[0]; ++x) {
                float s = 0;
                for (int c = -r; c <= r; ++c)
                    for (int b = -r; b <= r; ++b)
                        for (int a = -r; a <= r; ++a)
                            s += k[std::size_t(a + r)] * k[std::size_t(b + r)] * k[std::size_t(c + r)] *
                                 float(volume.primary().value(
                                     volume.index(std::clamp(x + a, 0, d[0] - 1), std::clamp(y + b, 0, d[1] - 1), std::clamp(z + c, 0, d[2] - 1))));
                smooth[std::size_t(x) + std::size_t(d[0]) * (std::size_t(y) + std::size_t(d[1]) * z)] = s;
            }
    std::vector<std::uint32_t> hist(256 * 128 * 128);
    const std::size_t sx = 1, sy = std::size_t(d[0]), sz = std::size_t(d[0]) * d[1];
    double acc = 0;
    for (int z = 1; z < std::min(zEnd, zs - 1); ++z)
        for (int y = 1; y < d[1] - 1; ++y)
            for (int x = 1; x < d[0] - 1; ++x) {
                const std::size_t i = std::size_t(x) + sy * y + sz * z;
                const float* f = smooth.data();
                const float gx = 0.5f * (f[i + sx] - f[i - sx]), gy = 0.5f * (f[i + sy] - f[i - sy]), gz = 0.5f * (f[i + sz] - f[i - sz]);
                const float fxx = f[i + sx] - 2 * f[i] + f[i - sx], fyy = f[i + sy] - 2 * f[i] + f[i - sy], fzz = f[i + sz] - 2 * f[i] + f[i - sz];
                const float fxy = 0.25f * (f[i + sx + sy] - f[i + sx - sy] - f[i - sx + sy] + f[i - sx - sy]);
                const float fxz = 0.25f * (f[i + sx + sz] - f[i + sx - sz] - f[i - sx + sz] + f[i - sx - sz]);
                const float fyz = 0.25f * (f[i + sy + sz] - f[i + sy - sz] - f[i - sy + sz] + f[i - sy - sz]);
                const float g2 = gx * gx + gy * gy + gz * gz;
                const float h = g2 > 0 ? (gx * gx * fxx + gy * gy * fyy + gz * gz * fzz + 2 * (gx * gy * fxy + gx * gz * fxz + gy * gz * fyz)) / g2
                                       : 0;
                ++hist[(std::size_t(i % 256) * 128 + std::size_t(std::min(127.f, std::sqrt(g2)))) * 128 +
                       std::size_t(std::clamp(h + 64.f, 0.f, 127.f))];
                acc += h;
            }
    if (acc == 12345.678) std::printf("-");  // keeps the loop from being optimised away
    return double(t.nsecsElapsed()) / 1e9;
}

double fastSeconds(const std::shared_ptr<Volume>& v, int reps = 3) {
    std::vector<double> s;
    for (int i = 0; i < reps; ++i) {
        QElapsedTimer t;
        t.start();
        // Like for like: the naive version filters with sigma 1 voxel too (the default is 0.5).
        BoundaryParameters p;
        p.kernelScale = 1.0;
        const auto a = BoundaryAnalysis::compute(*v, v->primary().range(), p);
        s.push_back(double(t.nsecsElapsed()) / 1e9);
        if (a.binCentres.empty()) std::printf("-");
    }
    std::sort(s.begin(), s.end());
    return s[s.size() / 2];
}

bool waitFor(QObject* sender, const char* signal, int ms) {
    QEventLoop loop;
    QObject::connect(sender, signal, &loop, SLOT(quit()));
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    QElapsedTimer t;
    t.start();
    loop.exec();
    return t.elapsed() < ms;
}

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    const bool quick = argc > 1 && QByteArray(argv[1]) == "--quick";
    auto phantom = SamplePhantom::create(200);

    auto u8 = resampled(*phantom, {256, 256, 256}, ScalarType::UInt8);
    const double fast8 = fastSeconds(u8);
    const int naiveSlices8 = quick ? 16 : 256;
    const double naive8 = naiveSeconds(*u8, 1.0, naiveSlices8) * 256.0 / naiveSlices8;
    std::printf("boundary_256cube_u8_s %.3f naive_single_thread_s %.2f%s ratio %.1f\n", fast8, naive8, naiveSlices8 < 256 ? " (extrapolated)" : "",
                naive8 / fast8);

    auto ct = resampled(*phantom, {512, 512, 400}, ScalarType::Int16);
    const double fastCt = fastSeconds(ct, quick ? 1 : 3);
    const int naiveSlicesCt = quick ? 4 : 40;
    const double naiveCt = naiveSeconds(*ct, 1.0, naiveSlicesCt) * 400.0 / naiveSlicesCt;
    std::printf("boundary_512x512x400_i16_s %.3f naive_single_thread_s %.1f (extrapolated from %d slices) ratio %.1f\n", fastCt, naiveCt,
                naiveSlicesCt, naiveCt / fastCt);
    ct.reset();
    u8.reset();

    // The gallery as the app runs it (the panel on the CPU thumbnail service, 36 tiles at most,
    // 128 x 128): the sample phantom, then the real scans when they are here.
    for (const QString& source : {VolumeIO::sampleSource(), QStringLiteral(TFD_CH2), QStringLiteral(TFD_REAL_DATA "/ct-philips-head-5mm")}) {
        NullJobControl control;
        QString error;
        auto volume = VolumeIO::open(source, control, &error);
        if (!volume) {
            std::printf("gallery %s: not here (%s)\n", qPrintable(source), qPrintable(error));
            continue;
        }
        Document doc;
        JobRunner jobs;
        HostContext context(doc, jobs);
        genetic::GalleryPanel panel(context);
        panel.resize(900, 900);
        panel.show();
        QElapsedTimer t;
        t.start();
        doc.setVolume(std::move(volume), source);  // the panel fills itself, as in the app
        waitFor(&panel, SIGNAL(thumbnailsReady()), 300000);
        const double galleryMs = double(t.elapsed());
        const int tiles = int(panel.model().tiles().size());
        panel.grid()->setSelection({0, std::min(5, tiles - 1), std::min(11, tiles - 1)});
        const int parents = int(panel.grid()->selection().size());
        t.start();
        panel.evolve();
        if (panel.isBusy()) waitFor(&panel, SIGNAL(thumbnailsReady()), 300000);
        const double evolveMs = double(t.elapsed());
        std::printf("gallery %s: from opening to %d tiles %.0f ms (analysis included); one Evolve (%d parents) %.0f ms\n",
                    qPrintable(QFileInfo(source).fileName()), tiles, galleryMs, parents, evolveMs);
    }
    return 0;
}
