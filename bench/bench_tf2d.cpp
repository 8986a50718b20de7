// The 2D designer's histogram (issue 16): value x gradient magnitude, 256 x 256 bins, of a 256^3
// volume (the sample resampled to 8 bits, and the real ch2 MRI where installed), gradient
// included, against boundary emphasis's analysis of the same volume (which computes the same
// derivatives, then its (v, g, h) histogram and p(v)) in the same run. Medians of three, each
// from an empty derived-data store (nothing cached); and the histogram again with the derivatives
// cached, as the panel redraws it after an attribute change.
#include "BenchVolumes.h"

#include "BoundaryEmphasis.h"
#include "Histogram2D.h"
#include "TransferFunction2D.h"
#include "tfd/SamplePhantom.h"
#include "tfd/VolumeIO.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace tfd;
using namespace tfd::tf2d;
using namespace tfd::boundary;

namespace {

template <class F>
double medianSeconds(F&& f, int reps = 3) {
    std::vector<double> s;
    for (int i = 0; i < reps; ++i) {
        QElapsedTimer t;
        t.start();
        f();
        s.push_back(double(t.nsecsElapsed()) / 1e9);
    }
    std::sort(s.begin(), s.end());
    return s[s.size() / 2];
}

void measure(const char* name, const std::shared_ptr<const Volume>& v) {
    const tf2d::TransferFunction2D tf;
    std::size_t occupied = 0;
    const double histogram = medianSeconds([&] {
        DerivedData store;
        store.reset(v);
        const auto h = tf2d::Histogram2D::compute(v, &store, tf, 256, 256);
        occupied = std::size_t(std::count_if(h.counts.begin(), h.counts.end(), [](std::uint32_t c) { return c > 0; }));
    });
    DerivedData warm;
    warm.reset(v);
    tf2d::Histogram2D::compute(v, &warm, tf, 256, 256);
    const double cached = medianSeconds([&] { tf2d::Histogram2D::compute(v, &warm, tf, 256, 256); });
    const double analysis = medianSeconds([&] {
        const auto a = BoundaryAnalysis::compute(*v, v->primary().range());
        if (a.binCentres.empty()) std::printf("-");
    });
    const auto& d = v->dimensions();
    std::printf(
        "tf2d_histogram %s %dx%dx%d: 256x256 bins %.3f s (gradient included; %zu bins occupied), derivatives cached %.3f s; "
        "boundary analysis %.3f s; histogram / analysis %.2f\n",
        name, d[0], d[1], d[2], histogram, occupied, cached, analysis, histogram / analysis);
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    auto phantom = SamplePhantom::create(200);
    measure("sample-u8", tfd::bench::resampled(*phantom, {256, 256, 256}, ScalarType::UInt8));
    phantom.reset();
    const QString ch2 = QStringLiteral(TFD_CH2);
    if (QFileInfo::exists(ch2)) {
        NullJobControl control;
        QString error;
        std::shared_ptr<const Volume> v(VolumeIO::open(ch2, control, &error));
        if (v)
            measure("ch2", v);
        else
            std::printf("ch2: %s\n", qPrintable(error));
    }
    return 0;
}
