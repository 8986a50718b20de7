#include "tfd/BoundaryEmphasis.h"

#include "Parallel.h"

#include <QColor>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>

namespace tfd {

namespace {

using detail::parallelFor;
using detail::threadCount;


std::vector<float> gaussianKernel(double sigma) {
    if (sigma <= 0.0) return {1.f};
    const int radius = std::max(1, int(std::ceil(3.0 * sigma)));
    std::vector<float> k(std::size_t(2 * radius + 1));
    double sum = 0.0;
    for (int i = -radius; i <= radius; ++i) sum += (k[std::size_t(i + radius)] = float(std::exp(-0.5 * i * i / (sigma * sigma))));
    for (auto& v : k) v = float(v / sum);
    return k;
}

// The primary field as float, smoothed by a separable Gaussian with clamped edges. Each pass
// works on whole x-rows (the y and z passes add shifted rows), so memory is read in order and the
// inner loops vectorise.
std::vector<float> smoothedField(const Volume& volume, double sigma, int threads) {
    const auto& d = volume.dimensions();
    const std::size_t nx = std::size_t(d[0]), nxy = nx * std::size_t(d[1]), n = volume.voxelCount();
    std::vector<float> a(n);
    visitTyped(volume.primary(), [&](const auto* src) {
        parallelFor(d[2], threads, [&](int z0, int z1) {
            for (std::size_t i = std::size_t(z0) * nxy; i < std::size_t(z1) * nxy; ++i) {
                const float v = float(src[i]);
                a[i] = std::isfinite(v) ? v : 0.f;
            }
        });
    });
    const auto k = gaussianKernel(sigma);
    if (k.size() == 1) return a;
    const int r = int(k.size() / 2);
    std::vector<float> b(n);
    // x: along each row, through a padded copy of the row.
    parallelFor(d[1] * d[2], threads, [&](int r0, int r1) {
        std::vector<float> line(nx + 2 * std::size_t(r));
        for (int row = r0; row < r1; ++row) {
            const float* in = &a[std::size_t(row) * nx];
            float* out = &b[std::size_t(row) * nx];
            for (int i = -r; i < int(nx) + r; ++i) line[std::size_t(i + r)] = in[std::clamp(i, 0, int(nx) - 1)];
            for (std::size_t i = 0; i < nx; ++i) {
                float acc = 0.f;
                for (std::size_t j = 0; j < k.size(); ++j) acc += k[j] * line[i + j];
                out[i] = acc;
            }
        }
    });
    // y, then z: each output row is a weighted sum of whole input rows.
    auto rowsPass = [&](const std::vector<float>& in, std::vector<float>& out, int axis) {
        const int len = d[axis];
        parallelFor(axis == 1 ? d[2] : d[1], threads, [&](int o0, int o1) {
            for (int o = o0; o < o1; ++o)
                for (int i = 0; i < len; ++i) {
                    const std::size_t dst = axis == 1 ? std::size_t(o) * nxy + std::size_t(i) * nx : std::size_t(i) * nxy + std::size_t(o) * nx;
                    float* out_row = &out[dst];
                    std::fill(out_row, out_row + nx, 0.f);
                    for (int j = -r; j <= r; ++j) {
                        const int src = std::clamp(i + j, 0, len - 1);
                        const std::size_t from = axis == 1 ? std::size_t(o) * nxy + std::size_t(src) * nx : std::size_t(src) * nxy + std::size_t(o) * nx;
                        const float* in_row = &in[from];
                        const float w = k[std::size_t(j + r)];
                        for (std::size_t x = 0; x < nx; ++x) out_row[x] += w * in_row[x];
                    }
                }
        });
    };
    rowsPass(b, a, 1);
    rowsPass(a, b, 2);
    return b;
}

// g and h at one voxel from the smoothed field, by central differences (one-sided at faces).
struct Stencil {
    const float* f;
    int nx, ny, nz;
    std::size_t sy, sz;
    void at(int x, int y, int z, float& g, float& h) const {
        const std::size_t i = std::size_t(x) + sy * std::size_t(y) + sz * std::size_t(z);
        const std::size_t dxm = x > 0 ? 1 : 0, dxp = x + 1 < nx ? 1 : 0;
        const std::size_t dym = y > 0 ? sy : 0, dyp = y + 1 < ny ? sy : 0;
        const std::size_t dzm = z > 0 ? sz : 0, dzp = z + 1 < nz ? sz : 0;
        const float c = f[i];
        const float gx = 0.5f * (f[i + dxp] - f[i - dxm]), gy = 0.5f * (f[i + dyp] - f[i - dym]), gz = 0.5f * (f[i + dzp] - f[i - dzm]);
        const float fxx = f[i + dxp] - 2 * c + f[i - dxm], fyy = f[i + dyp] - 2 * c + f[i - dym], fzz = f[i + dzp] - 2 * c + f[i - dzm];
        const float fxy = 0.25f * (f[i + dxp + dyp] - f[i + dxp - dym] - f[i - dxm + dyp] + f[i - dxm - dym]);
        const float fxz = 0.25f * (f[i + dxp + dzp] - f[i + dxp - dzm] - f[i - dxm + dzp] + f[i - dxm - dzm]);
        const float fyz = 0.25f * (f[i + dyp + dzp] - f[i + dyp - dzm] - f[i - dym + dzp] + f[i - dym - dzm]);
        const float g2 = gx * gx + gy * gy + gz * gz;
        g = std::sqrt(g2);
        h = g2 > 1e-12f ? (gx * gx * fxx + gy * gy * fyy + gz * gz * fzz + 2 * (gx * gy * fxy + gx * gz * fxz + gy * gz * fyz)) / g2 : 0.f;
    }
};

}  // namespace

BoundaryAnalysis BoundaryAnalysis::compute(const Volume& volume, ValueRange range, const BoundaryParameters& params,
                                           const JobControl* control) {
    BoundaryAnalysis a;
    a.range = range;
    const int nv = std::max(2, params.valueBins), ng = std::max(2, params.gradientBins), nh = std::max(2, params.secondBins);
    const int threads = threadCount(0);
    const auto& d = volume.dimensions();
    const std::vector<float> smooth = smoothedField(volume, params.kernelScale, threads);
    if (control) control->throwIfCancelled();
    const Stencil st{smooth.data(), d[0], d[1], d[2], std::size_t(d[0]), std::size_t(d[0]) * d[1]};
    // Bin limits for g and h: robust maxima (the 99.9th percentile of a sample of voxels) keep a
    // few outliers from squeezing the histogram.
    std::vector<float> gs, hs;
    {
        const std::size_t n = volume.voxelCount(), step = std::max<std::size_t>(1, n / 200000) | 1;
        for (std::size_t i = 0; i < n; i += step) {
            const int x = int(i % std::size_t(d[0])), y = int((i / std::size_t(d[0])) % std::size_t(d[1])), z = int(i / (std::size_t(d[0]) * d[1]));
            float g, h;
            st.at(x, y, z, g, h);
            gs.push_back(g);
            hs.push_back(std::abs(h));
        }
    }
    auto percentile = [](std::vector<float>& v) {
        const std::size_t k = std::min(v.size() - 1, std::size_t(double(v.size()) * 0.999));
        std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
        return std::max(1e-6f, v[k]);
    };
    const float gLim = percentile(gs), hLim = percentile(hs);
    const double vScale = nv / range.span();
    // The histogram volume over (v, g, h), per thread, filled in the same pass as the derivatives.
    std::vector<std::vector<std::uint32_t>> partial(static_cast<std::size_t>(threads));
    visitTyped(volume.primary(), [&](const auto* src) {
        parallelFor(threads, threads, [&](int t0, int t1) {
            for (int t = t0; t < t1; ++t) {
                auto& hist = partial[std::size_t(t)];
                hist.assign(std::size_t(nv) * ng * nh, 0);
                const int zBegin = d[2] * t / threads, zEnd = d[2] * (t + 1) / threads;
                const float gScale = float(ng) / gLim, hScale = 0.5f / hLim;
                for (int z = zBegin; z < zEnd; ++z) {
                    if (control && control->isCancelled()) return;
                    for (int y = 0; y < d[1]; ++y)
                        for (int x = 0; x < d[0]; ++x) {
                            const double v = double(src[volume.index(x, y, z)]);
                            if (!(v >= range.min && v <= range.max)) continue;
                            float g, h;
                            st.at(x, y, z, g, h);
                            const int bv = std::min(nv - 1, int((v - range.min) * vScale));
                            const int bg = std::min(ng - 1, int(g * gScale));
                            const int bh = std::clamp(int((h * hScale + 0.5f) * float(nh)), 0, nh - 1);
                            ++hist[(std::size_t(bv) * ng + std::size_t(bg)) * nh + std::size_t(bh)];
                        }
                }
            }
        });
    });
    if (control) control->throwIfCancelled();
    std::vector<std::uint32_t> hist = std::move(partial[0]);
    for (int t = 1; t < threads; ++t)
        for (std::size_t i = 0; i < hist.size(); ++i) hist[i] += partial[std::size_t(t)][i];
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
    a.selectBoundaries(params);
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
