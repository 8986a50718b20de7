#include "tfd/BoundaryEmphasis.h"

#include <QColor>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>
#include <thread>

namespace tfd {

namespace {

int threadCount(int requested) {
    return requested > 0 ? requested : int(std::clamp(std::thread::hardware_concurrency(), 1u, 64u));
}

template <class F>
void parallelFor(int n, int threads, F&& fn) {
    threads = std::min(threads, std::max(1, n));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back([&, t] { fn(n * t / threads, n * (t + 1) / threads); });
    fn(0, n / threads);
    for (auto& th : pool) th.join();
}

std::vector<float> gaussianKernel(double sigma) {
    if (sigma <= 0.0) return {1.f};
    const int radius = std::max(1, int(std::ceil(3.0 * sigma)));
    std::vector<float> k(std::size_t(2 * radius + 1));
    double sum = 0.0;
    for (int i = -radius; i <= radius; ++i) sum += (k[std::size_t(i + radius)] = float(std::exp(-0.5 * i * i / (sigma * sigma))));
    for (auto& v : k) v = float(v / sum);
    return k;
}

// Separable convolution along one axis with clamped edges, in place through a line buffer.
void convolveAxis(std::vector<float>& data, const Volume::Dimensions& d, int axis, const std::vector<float>& k, int threads) {
    if (k.size() == 1) return;
    const int r = int(k.size() / 2);
    const std::size_t stride = axis == 0 ? 1 : axis == 1 ? std::size_t(d[0]) : std::size_t(d[0]) * std::size_t(d[1]);
    const int len = d[axis];
    const int a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
    const int outer = d[a1] * d[a2];
    parallelFor(outer, threads, [&](int begin, int end) {
        std::vector<float> line(std::size_t(len) + 2 * std::size_t(r));
        for (int o = begin; o < end; ++o) {
            const int i1 = o % d[a1], i2 = o / d[a1];
            std::size_t base = 0;
            auto coord = [&](int axisIndex, int v) { return std::size_t(v) * (axisIndex == 0 ? 1 : axisIndex == 1 ? std::size_t(d[0]) : std::size_t(d[0]) * d[1]); };
            base = coord(a1, i1) + coord(a2, i2);
            for (int i = -r; i < len + r; ++i) line[std::size_t(i + r)] = data[base + std::size_t(std::clamp(i, 0, len - 1)) * stride];
            for (int i = 0; i < len; ++i) {
                float s = 0.f;
                const float* src = &line[std::size_t(i)];
                for (std::size_t j = 0; j < k.size(); ++j) s += k[j] * src[j];
                data[base + std::size_t(i) * stride] = s;
            }
        }
    });
}

}  // namespace

VoxelDerivatives VoxelDerivatives::compute(const Volume& volume, double kernelScale, int threads) {
    threads = threadCount(threads);
    const auto& d = volume.dimensions();
    const std::size_t n = volume.voxelCount();
    const ScalarField& field = volume.primary();
    VoxelDerivatives out;
    out.value.resize(n);
    {
        std::vector<float>& v = out.value;
        parallelFor(int(d[2]), threads, [&](int z0, int z1) {
            const std::size_t begin = std::size_t(z0) * d[0] * d[1], end = std::size_t(z1) * d[0] * d[1];
            for (std::size_t i = begin; i < end; ++i) {
                const double x = field.value(i);
                v[i] = std::isfinite(x) ? float(x) : 0.f;
            }
        });
    }
    std::vector<float> smooth = out.value;
    const auto k = gaussianKernel(kernelScale);
    for (int axis = 0; axis < 3; ++axis) convolveAxis(smooth, d, axis, k, threads);
    out.g.resize(n);
    out.h.resize(n);
    const std::size_t sx = 1, sy = std::size_t(d[0]), sz = std::size_t(d[0]) * d[1];
    const auto& spacing = volume.spacing();
    (void)spacing;  // derivatives are per voxel: sigma and p(v) are reported in voxels
    parallelFor(d[2], threads, [&](int z0, int z1) {
        for (int z = z0; z < z1; ++z)
            for (int y = 0; y < d[1]; ++y)
                for (int x = 0; x < d[0]; ++x) {
                    const std::size_t i = volume.index(x, y, z);
                    // Clamped neighbours: one-sided at the faces.
                    const std::size_t xm = x > 0 ? i - sx : i, xp = x + 1 < d[0] ? i + sx : i;
                    const std::size_t ym = y > 0 ? i - sy : i, yp = y + 1 < d[1] ? i + sy : i;
                    const std::size_t zm = z > 0 ? i - sz : i, zp = z + 1 < d[2] ? i + sz : i;
                    const float* f = smooth.data();
                    const float c = f[i];
                    const float gx = 0.5f * (f[xp] - f[xm]), gy = 0.5f * (f[yp] - f[ym]), gz = 0.5f * (f[zp] - f[zm]);
                    const float fxx = f[xp] - 2 * c + f[xm], fyy = f[yp] - 2 * c + f[ym], fzz = f[zp] - 2 * c + f[zm];
                    const std::size_t dxm = x > 0 ? sx : 0, dxp = x + 1 < d[0] ? sx : 0;
                    const std::size_t dym = y > 0 ? sy : 0, dyp = y + 1 < d[1] ? sy : 0;
                    const std::size_t dzm = z > 0 ? sz : 0, dzp = z + 1 < d[2] ? sz : 0;
                    const float fxy = 0.25f * (f[i + dxp + dyp] - f[i + dxp - dym] - f[i - dxm + dyp] + f[i - dxm - dym]);
                    const float fxz = 0.25f * (f[i + dxp + dzp] - f[i + dxp - dzm] - f[i - dxm + dzp] + f[i - dxm - dzm]);
                    const float fyz = 0.25f * (f[i + dyp + dzp] - f[i + dyp - dzm] - f[i - dym + dzp] + f[i - dym - dzm]);
                    const float g2 = gx * gx + gy * gy + gz * gz;
                    out.g[i] = std::sqrt(g2);
                    out.h[i] = g2 > 1e-12f ? (gx * gx * fxx + gy * gy * fyy + gz * gz * fzz + 2 * (gx * gy * fxy + gx * gz * fxz + gy * gz * fyz)) / g2 : 0.f;
                }
    });
    return out;
}

BoundaryAnalysis BoundaryAnalysis::compute(const Volume& volume, ValueRange range, const BoundaryParameters& params,
                                           const JobControl* control) {
    BoundaryAnalysis a;
    a.range = range;
    const int nv = std::max(2, params.valueBins), ng = std::max(2, params.gradientBins), nh = std::max(2, params.secondBins);
    const VoxelDerivatives d = VoxelDerivatives::compute(volume, params.kernelScale);
    if (control) control->throwIfCancelled();
    const std::size_t n = d.value.size();
    // Bin limits for g and h: robust maxima (the 99.9th percentile by sampling) keep a few
    // outliers from squeezing the histogram.
    auto robustMax = [&](const std::vector<float>& x, bool absolute) {
        std::vector<float> sample;
        const std::size_t step = std::max<std::size_t>(1, n / 200000);
        for (std::size_t i = 0; i < n; i += step) sample.push_back(absolute ? std::abs(x[i]) : x[i]);
        const std::size_t k = std::min(sample.size() - 1, std::size_t(double(sample.size()) * 0.999));
        std::nth_element(sample.begin(), sample.begin() + std::ptrdiff_t(k), sample.end());
        return std::max(1e-6f, sample[k]);
    };
    const float gLim = robustMax(d.g, false), hLim = robustMax(d.h, true);
    const double vScale = nv / range.span();
    // The histogram volume over (v, g, h), accumulated per thread and reduced.
    const int threads = threadCount(0);
    std::vector<std::vector<std::uint32_t>> partial(static_cast<std::size_t>(threads));
    parallelFor(threads, threads, [&](int t0, int t1) {
        for (int t = t0; t < t1; ++t) {
            auto& hist = partial[std::size_t(t)];
            hist.assign(std::size_t(nv) * ng * nh, 0);
            const std::size_t begin = n * std::size_t(t) / threads, end = n * std::size_t(t + 1) / threads;
            for (std::size_t i = begin; i < end; ++i) {
                const double v = d.value[i];
                if (!(v >= range.min && v <= range.max)) continue;
                const int bv = std::min(nv - 1, int((v - range.min) * vScale));
                const int bg = std::min(ng - 1, int(d.g[i] / gLim * float(ng)));
                const int bh = std::clamp(int((d.h[i] / hLim * 0.5f + 0.5f) * float(nh)), 0, nh - 1);
                ++hist[(std::size_t(bv) * ng + std::size_t(bg)) * nh + std::size_t(bh)];
            }
        }
    });
    std::vector<std::uint32_t> hist = std::move(partial[0]);
    for (int t = 1; t < threads; ++t)
        for (std::size_t i = 0; i < hist.size(); ++i) hist[i] += partial[std::size_t(t)][i];
    if (control) control->throwIfCancelled();
    // Per value: mean g and h (bin centres weighted by counts), and the v-g histogram.
    a.binCentres.resize(std::size_t(nv));
    a.g.assign(std::size_t(nv), 0.0);
    a.h.assign(std::size_t(nv), 0.0);
    a.counts.assign(std::size_t(nv), 0);
    a.vgHistogram.assign(std::size_t(nv) * ng, 0);
    a.gradientBins = ng;
    a.gHistMax = gLim;
    for (int bv = 0; bv < nv; ++bv) {
        a.binCentres[std::size_t(bv)] = range.min + (bv + 0.5) * range.span() / nv;
        double sg = 0, sh = 0;
        std::uint64_t c = 0;
        for (int bg = 0; bg < ng; ++bg) {
            std::uint64_t cg = 0;
            for (int bh = 0; bh < nh; ++bh) {
                const std::uint32_t k = hist[(std::size_t(bv) * ng + std::size_t(bg)) * nh + std::size_t(bh)];
                if (!k) continue;
                cg += k;
                sg += double(k) * (bg + 0.5) / ng * gLim;
                sh += double(k) * (((bh + 0.5) / nh - 0.5) * 2.0 * hLim);
            }
            a.vgHistogram[std::size_t(bv) * ng + std::size_t(bg)] = std::uint32_t(std::min<std::uint64_t>(cg, UINT32_MAX));
            c += cg;
        }
        a.counts[std::size_t(bv)] = c;
        if (c) {
            a.g[std::size_t(bv)] = sg / double(c);
            a.h[std::size_t(bv)] = sh / double(c);
        }
    }
    const double kernel = params.kernelScale;
    a.selectBoundaries(params);
    (void)kernel;
    return a;
}

void BoundaryAnalysis::selectBoundaries(const BoundaryParameters& params) {
    const std::size_t nv = g.size();
    std::uint64_t total = 0;
    for (auto c : counts) total += c;
    const double minCount = std::max(1.0, params.minBinFraction * double(total));
    gMax = 0.0;
    hMin = 0.0;
    hMax = 0.0;
    for (std::size_t i = 0; i < nv; ++i) {
        if (double(counts[i]) < minCount) continue;
        gMax = std::max(gMax, g[i]);
        hMin = std::min(hMin, h[i]);
        hMax = std::max(hMax, h[i]);
    }
    sigmaMeasured = hMax > hMin ? 2.0 * gMax / (std::sqrt(std::exp(1.0)) * (hMax - hMin)) : 0.0;
    // The filters add their own blur: the data's is what remains.
    sigma = std::sqrt(std::max(0.0, sigmaMeasured * sigmaMeasured - params.kernelScale * params.kernelScale));
    const double gThresh = params.gradientThreshold * gMax;
    p.assign(nv, std::numeric_limits<double>::quiet_NaN());
    boundaryValues.clear();
    boundaryBins.clear();
    for (std::size_t i = 0; i < nv; ++i) {
        if (double(counts[i]) < minCount) continue;
        const double denom = std::max(g[i] - gThresh, 0.0);
        if (denom <= 0.0) continue;
        p[i] = -sigmaMeasured * sigmaMeasured * h[i] / denom;
        if (std::abs(p[i]) <= params.positionThreshold * sigmaMeasured && g[i] > 4.0 * gThresh) {
            boundaryValues.push_back(binCentres[i]);
            boundaryBins.push_back(int(i));
        }
    }
}

std::shared_ptr<const BoundaryAnalysis> BoundaryAnalysis::cached(const std::shared_ptr<const Volume>& volume, ValueRange range,
                                                                 const BoundaryParameters& params, const JobControl* control) {
    struct Entry {
        std::weak_ptr<const Volume> volume;
        ValueRange range;
        double kernel;
        int v, g, h;
        std::shared_ptr<BoundaryAnalysis> analysis;
    };
    static std::mutex mutex;
    static std::vector<Entry> entries;
    {
        std::lock_guard lock(mutex);
        std::erase_if(entries, [](const Entry& e) { return e.volume.expired(); });
        for (const Entry& e : entries) {
            if (e.volume.lock() == volume && e.range == range && e.kernel == params.kernelScale && e.v == params.valueBins &&
                e.g == params.gradientBins && e.h == params.secondBins) {
                // Thresholds are cheap: apply this request's on a copy.
                auto copy = std::make_shared<BoundaryAnalysis>(*e.analysis);
                copy->selectBoundaries(params);
                return copy;
            }
        }
    }
    auto analysis = std::make_shared<BoundaryAnalysis>(compute(*volume, range, params, control));
    std::lock_guard lock(mutex);
    entries.push_back({volume, range, params.kernelScale, params.valueBins, params.gradientBins, params.secondBins, analysis});
    if (entries.size() > 4) entries.erase(entries.begin());
    return analysis;
}

TransferFunction1D generateBoundaryTf(const BoundaryAnalysis& a, const TfGenerationParameters& params, std::mt19937_64& rng) {
    TransferFunction1D tf(a.range, params.tableSize);
    std::vector<Rgba> table(std::size_t(tf.tableSize()));
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    auto randomColour = [&] {
        // Saturated colours read better on black than uniform RGB: random hue, high value.
        const QColor c = QColor::fromHsvF(float(uniform(0.0, 1.0)), float(uniform(0.55, 1.0)), float(uniform(0.75, 1.0)));
        return Rgba{float(c.redF()), float(c.greenF()), float(c.blueF()), 0.f};
    };
    std::vector<double> candidates = a.boundaryValues;
    if (candidates.empty()) {
        // No boundary found (a constant or very noisy volume): fall back to the value bins with
        // the largest g(v), so the gallery is still varied.
        std::vector<std::size_t> order(a.g.size());
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](auto x, auto y) { return a.g[x] > a.g[y]; });
        for (std::size_t i = 0; i < std::min<std::size_t>(8, order.size()); ++i) candidates.push_back(a.binCentres[order[i]]);
    }
    const int count = std::clamp(int(std::uniform_int_distribution<int>(params.minPoints, std::max(params.minPoints, params.maxPoints))(rng)),
                                 1, int(candidates.size()));
    std::shuffle(candidates.begin(), candidates.end(), rng);
    candidates.resize(std::size_t(count));
    std::sort(candidates.begin(), candidates.end());
    struct Cp { double v; float alpha; Rgba below, above; };
    std::vector<Cp> cps;
    for (double v : candidates) cps.push_back({v, float(uniform(params.minOpacity, params.maxOpacity)), randomColour(), randomColour()});
    const double halfWidth = 0.5 * params.triangleWidth * a.range.span();
    for (int i = 0; i < tf.tableSize(); ++i) {
        const double v = tf.binCentre(i);
        Rgba& e = table[std::size_t(i)];
        for (const Cp& cp : cps) {
            const double t = halfWidth > 0 ? 1.0 - std::abs(v - cp.v) / halfWidth : 0.0;
            e.a = std::max(e.a, float(std::max(0.0, t)) * cp.alpha);
        }
        // Colour: the "above" colour of the point below interpolated to the "below" colour of the
        // point above, so the colour jumps at each control point.
        auto upper = std::find_if(cps.begin(), cps.end(), [&](const Cp& cp) { return cp.v > v; });
        Rgba c;
        if (upper == cps.begin()) c = cps.front().below;
        else if (upper == cps.end()) c = cps.back().above;
        else {
            const Cp& lo = *(upper - 1);
            const float t = float((v - lo.v) / (upper->v - lo.v));
            c = {lo.above.r + (upper->below.r - lo.above.r) * t, lo.above.g + (upper->below.g - lo.above.g) * t,
                 lo.above.b + (upper->below.b - lo.above.b) * t, 0.f};
        }
        e.r = c.r;
        e.g = c.g;
        e.b = c.b;
    }
    tf.setTable(table);
    return tf;
}

}  // namespace tfd
