#include "BoundaryEmphasis.h"

#include "tfd/Derivatives.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <optional>

namespace tfd::boundary {

namespace {

// Value bins over `range`: at most `requested`; for integer-valued data a whole number of units
// wide, edges half-way between integers, so every bin holds the same count of possible values.
struct ValueBins {
    double first = 0.0, width = 1.0;
    int count = 1;
};

bool integerValued(const ScalarField& field) {
    if (field.type() != ScalarType::Float32) return true;
    const float* v = field.as<float>();
    const std::size_t n = field.voxelCount(), step = std::max<std::size_t>(1, n / 100000);
    for (std::size_t i = 0; i < n; i += step)
        if (std::isfinite(v[i]) && v[i] != std::round(v[i])) return false;
    return true;
}

ValueBins valueBins(const ScalarField& field, ValueRange range, int requested) {
    requested = std::max(2, requested);
    if (!(range.span() > 0)) range.max = range.min + 1.0;
    if (integerValued(field) && range.span() >= 1.0) {
        const double lo = std::floor(range.min + 0.5) - 0.5, hi = std::floor(range.max + 0.5) + 0.5;
        const double width = std::max(1.0, std::ceil((hi - lo) / requested));
        return {lo, width, std::max(2, int(std::ceil((hi - lo) / width - 1e-9)))};
    }
    return {range.min, range.span() / requested, requested};
}

}  // namespace

bool BoundaryAnalysis::isBackground(int material) const {
    if (material < 0 || material >= int(materials.size())) return false;
    const bool atEnd = material == 0 || material == int(materials.size()) - 1;
    return atEnd && !materials[std::size_t(material)].implicit && materials[std::size_t(material)].fraction >= 0.3;
}

int BoundaryAnalysis::binOf(double value) const {
    const int n = int(binCentres.size());
    if (n < 2) return 0;
    const double width = binCentres[1] - binCentres[0];
    return std::clamp(int(std::floor((value - (binCentres[0] - 0.5 * width)) / width)), 0, n - 1);
}

BoundaryAnalysis BoundaryAnalysis::compute(const Volume& volume, ValueRange range, const BoundaryParameters& params, const JobControl* control) {
    BoundaryAnalysis a;
    a.field = std::clamp(params.field, 0, volume.fieldCount() - 1);
    const ScalarField& field = volume.field(a.field);
    const ValueBins bins = valueBins(field, range, params.valueBins);
    a.range = range;
    a.binRange = {bins.first, bins.first + bins.width * bins.count};
    const int nv = bins.count, ng = std::max(2, params.gradientBins), nh = std::max(2, params.secondBins);
    const auto& d = volume.dimensions();
    const auto& sp = volume.spacing();
    a.voxelSize = std::min({sp[0], sp[1], sp[2]});
    a.kernel = std::max(0.0, params.kernelScale);
    // Bin limits for g and h: robust maxima (the 99.9th percentile of a sample of voxels) keep a
    // few outliers from squeezing the histogram.
    derived::DerivativeSample sample = derived::sampleDerivatives(volume, a.field, a.kernel, true);
    auto percentile = [](std::vector<float>& v) {
        if (v.empty()) return 1e-6f;
        const std::size_t k = std::min(v.size() - 1, std::size_t(double(v.size()) * 0.999));
        std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
        return std::max(1e-6f, v[k]);
    };
    const float gLim = percentile(sample.g), hLim = percentile(sample.absH);
    const double vScale = 1.0 / bins.width;
    // The histogram volume over (v, g, h), per worker, filled from the derivatives as they are
    // computed slab by slab: neither the smoothed field nor g and h are ever held whole (issue 24:
    // on the 1 mm head CT that was 4 + 2 + 2 bytes a voxel, 272 MiB, at the analysis's peak).
    const int workers = derived::derivativeWorkers();
    std::vector<std::vector<std::uint32_t>> partial(static_cast<std::size_t>(workers), std::vector<std::uint32_t>(std::size_t(nv) * ng * nh, 0));
    const std::size_t nxy = std::size_t(d[0]) * std::size_t(d[1]);
    const float gScale = float(ng) / gLim, hScale = 0.5f / hLim;
    visitTyped(field, [&](const auto* src) {
        derived::streamDerivatives(
            volume, a.field, a.kernel, true,
            [&](int worker, int z0, int z1, const float* gs, const float* hs) {
                auto& hist = partial[std::size_t(worker)];
                const std::size_t first = std::size_t(z0) * nxy, count = std::size_t(z1 - z0) * nxy;
                for (std::size_t i = 0; i < count; ++i) {
                    const double v = double(src[first + i]);
                    if (!(v >= a.binRange.min && v < a.binRange.max)) continue;
                    const int bv = std::min(nv - 1, int((v - a.binRange.min) * vScale));
                    const int bg = std::min(ng - 1, int(gs[i] * gScale));
                    const int bh = std::clamp(int((hs[i] * hScale + 0.5f) * float(nh)), 0, nh - 1);
                    ++hist[(std::size_t(bv) * ng + std::size_t(bg)) * nh + std::size_t(bh)];
                }
            },
            control);
    });
    std::vector<std::uint32_t> hist = std::move(partial[0]);
    for (int t = 1; t < workers; ++t)
        for (std::size_t i = 0; i < hist.size(); ++i) hist[i] += partial[std::size_t(t)][i];
    // Per value: the raw mean g and h (bin centres weighted by counts), and the v-g histogram.
    a.binCentres.resize(std::size_t(nv));
    a.gSums.assign(std::size_t(nv), 0.0);
    a.hSums.assign(std::size_t(nv), 0.0);
    a.counts.assign(std::size_t(nv), 0);
    a.vgHistogram.assign(std::size_t(nv) * ng, 0);
    a.gradientBins = ng;
    a.gHistMax = gLim;
    for (int bv = 0; bv < nv; ++bv) {
        a.binCentres[std::size_t(bv)] = bins.first + (bv + 0.5) * bins.width;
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
        a.gSums[std::size_t(bv)] = sg;
        a.hSums[std::size_t(bv)] = sh;
    }
    a.selectBoundaries(params);
    return a;
}

namespace {

// Gaussian smoothing along v, truncated at 3 sigma. Applied to counts and to sums of g and h alike,
// it is count-weighted (Nadaraya-Watson) smoothing of the means: an empty bin between two full
// ones gets their mean, not zero.
std::vector<double> smoothed(const std::vector<double>& x, double sigmaBins) {
    const int n = int(x.size()), r = std::max(1, int(std::ceil(3 * sigmaBins)));
    std::vector<double> out(x.size(), 0.0);
    for (int i = 0; i < n; ++i)
        for (int k = -r; k <= r; ++k)
            if (i + k >= 0 && i + k < n) out[std::size_t(i)] += std::exp(-0.5 * k * k / (sigmaBins * sigmaBins)) * x[std::size_t(i + k)];
    return out;
}

struct Peak {
    int bin = 0;
    double prominence = 0.0, fraction = 0.0;
    double halfWidth = 0.5;  // bins, at half the peak's height
};

// Peaks of log(1 + smoothed counts) with their topographic prominence: the drop to the higher of
// the two saddles towards higher ground (the whole depth for the highest peak). A log scale, so a
// material of 1 % of the voxels beside a background of 60 % is judged by its own shape.
std::vector<Peak> prominentPeaks(const std::vector<double>& counts, double minProminence, double minFraction) {
    const int n = int(counts.size());
    std::vector<double> l = smoothed(counts, 1.5);
    for (double& v : l) v = std::log1p(v);
    const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
    std::vector<Peak> peaks;
    if (total <= 0 || n < 3) return peaks;
    const double floor = *std::min_element(l.begin(), l.end());
    for (int i = 0; i < n; ++i) {
        const bool left = i == 0 || l[std::size_t(i)] >= l[std::size_t(i - 1)], right = i == n - 1 || l[std::size_t(i)] > l[std::size_t(i + 1)];
        if (!left || !right || l[std::size_t(i)] <= 0) continue;
        auto saddle = [&](int step) -> std::optional<double> {
            double low = l[std::size_t(i)];
            for (int j = i + step; j >= 0 && j < n; j += step) {
                low = std::min(low, l[std::size_t(j)]);
                if (l[std::size_t(j)] > l[std::size_t(i)]) return low;
            }
            return std::nullopt;  // no higher ground on this side
        };
        const auto sl = saddle(-1), sr = saddle(+1);
        const double prominence = sl || sr ? l[std::size_t(i)] - std::max(sl.value_or(-1e300), sr.value_or(-1e300)) : l[std::size_t(i)] - floor;
        double mass = 0;
        for (int j = std::max(0, i - 3); j <= std::min(n - 1, i + 3); ++j) mass += counts[std::size_t(j)];
        if (prominence < minProminence || mass / total < minFraction) continue;
        // The spread of the material's values: half the width at half the peak's count.
        const double half = 0.5 * std::expm1(l[std::size_t(i)]);
        int from = i, to = i;
        while (from > 0 && std::expm1(l[std::size_t(from - 1)]) >= half) --from;
        while (to < n - 1 && std::expm1(l[std::size_t(to + 1)]) >= half) ++to;
        peaks.push_back({i, prominence, mass / total, std::max(0.5, 0.5 * (to - from + 1))});
    }
    return peaks;
}

}  // namespace

void BoundaryAnalysis::selectBoundaries(const BoundaryParameters& params) {
    const int nv = int(counts.size());
    g.assign(std::size_t(nv), std::numeric_limits<double>::quiet_NaN());
    h = g;
    p = g;
    materials.clear();
    boundaries.clear();
    boundaryValues.clear();
    boundaryBins.clear();
    gMax = hMin = hMax = sigmaMeasured = sigma = 0.0;
    if (nv < 3) return;

    // Smoothed statistics along v: the per-bin means, weighted by their counts capped at the
    // median bin's, so an empty bin borrows from its neighbours and a dominant one (background,
    // a material's plateau) does not swamp the transitions beside it.
    const double total = double(std::accumulate(counts.begin(), counts.end(), std::uint64_t(0)));
    const double minCount = std::max(8.0, params.minBinFraction * total);
    std::vector<double> nonEmpty;
    for (auto c : counts)
        if (c) nonEmpty.push_back(double(c));
    if (nonEmpty.empty()) return;
    std::nth_element(nonEmpty.begin(), nonEmpty.begin() + std::ptrdiff_t(nonEmpty.size() / 2), nonEmpty.end());
    const double median = nonEmpty[nonEmpty.size() / 2];
    std::vector<double> raw(counts.size()), w(counts.size()), wg(counts.size()), wh(counts.size());
    for (std::size_t i = 0; i < counts.size(); ++i) {
        const double c = double(counts[i]);
        raw[i] = c;
        w[i] = std::min(c, median);
        if (c > 0) {
            wg[i] = w[i] * gSums[i] / c;
            wh[i] = w[i] * hSums[i] / c;
        }
    }
    const std::vector<double> cs = smoothed(raw, 1.0), ws = smoothed(w, 1.0), gs = smoothed(wg, 1.0), hs = smoothed(wh, 1.0);
    // Bins that may set sigma's extremes: a tenth of the median bin at least.
    const double reliableCount = std::max(minCount, 0.1 * median);
    std::vector<bool> defined(counts.size()), reliable(counts.size());
    for (int i = 0; i < nv; ++i) {
        const auto s = std::size_t(i);
        defined[s] = cs[s] >= minCount && ws[s] > 0;
        reliable[s] = cs[s] >= reliableCount;
        if (!defined[s]) continue;
        g[s] = gs[s] / ws[s];
        h[s] = hs[s] / ws[s];
        if (!reliable[s]) continue;
        gMax = std::max(gMax, g[s]);
        hMin = std::min(hMin, h[s]);
        hMax = std::max(hMax, h[s]);
    }
    const double sqrtE = std::sqrt(std::exp(1.0));
    sigmaMeasured = hMax > hMin ? 2.0 * gMax / (sqrtE * (hMax - hMin)) : 0.0;
    // The filters add their own blur: the data's is what remains.
    sigma = std::sqrt(std::max(0.0, sigmaMeasured * sigmaMeasured - kernel * kernel));
    const double gThresh = params.gradientThreshold * gMax;
    for (int i = 0; i < nv; ++i) {
        const auto s = std::size_t(i);
        if (defined[s] && g[s] > gThresh) p[s] = -sigmaMeasured * sigmaMeasured * h[s] / (g[s] - gThresh);
    }
    if (gMax <= 0) return;

    // Materials: prominent peaks of the value histogram, of all voxels and of the low-gradient
    // voxels alone (a thin material such as cortex is a shoulder in one and a peak in the other).
    std::vector<double> all(counts.size()), still(counts.size());
    {
        // Low gradient: under a tenth of the 99th percentile of g, background (the first g bin) aside.
        const int ng = gradientBins;
        std::vector<double> gDist(std::size_t(ng), 0.0);
        for (int v = 0; v < nv; ++v)
            for (int b = 0; b < ng; ++b) gDist[std::size_t(b)] += vgHistogram[std::size_t(v) * ng + b];
        const double moving = std::accumulate(gDist.begin() + 1, gDist.end(), 0.0);
        int b99 = ng - 1;
        for (double acc = 0; b99 > 1; --b99) {
            acc += gDist[std::size_t(b99)];
            if (acc >= 0.01 * moving) break;
        }
        const int lowBins = std::max(1, int(std::lround(0.1 * (b99 + 0.5))));
        for (int v = 0; v < nv; ++v) {
            all[std::size_t(v)] = double(counts[std::size_t(v)]);
            for (int b = 0; b < std::min(lowBins, ng); ++b) still[std::size_t(v)] += vgHistogram[std::size_t(v) * ng + b];
        }
    }
    constexpr double kMinProminence = 0.35, kMinFraction = 2e-3, kMaxStillFraction = 0.5;
    constexpr double kMinorProminence = 0.5, kMinorFraction = 5e-4;
    std::vector<Peak> peaks = prominentPeaks(still, kMinProminence, kMinFraction);
    for (const Peak& q : prominentPeaks(all, kMinProminence, kMinFraction)) {
        // The same material in both: keep the low-gradient peak, whose value is the purer one.
        const bool known = std::any_of(peaks.begin(), peaks.end(), [&](const Peak& k) { return std::abs(k.bin - q.bin) <= std::max(3, nv / 50); });
        if (!known) peaks.push_back(q);
    }
    std::sort(peaks.begin(), peaks.end(), [](const Peak& x, const Peak& y) { return x.bin < y.bin; });
    // The ends of the data close the outer segments: a boundary may run out of the range (fat in
    // a T1 MRI has no plateau of its own) without a peak beyond it.
    int firstBin = 0, lastBin = nv - 1;
    while (firstBin < nv - 1 && !defined[std::size_t(firstBin)]) ++firstBin;
    while (lastBin > 0 && !defined[std::size_t(lastBin)]) --lastBin;
    struct Anchor {
        int bin;
        Material material;
    };
    std::vector<Anchor> anchors;
    const double binWidth = binCentres[1] - binCentres[0];
    if (peaks.empty() || peaks.front().bin > firstBin + 3) anchors.push_back({firstBin, {binCentres[std::size_t(firstBin)], 0, 0, 0, true}});
    for (const Peak& q : peaks) anchors.push_back({q.bin, {binCentres[std::size_t(q.bin)], q.prominence, q.fraction, q.halfWidth * binWidth, false}});
    if (peaks.empty() || peaks.back().bin < lastBin - 3) anchors.push_back({lastBin, {binCentres[std::size_t(lastBin)], 0, 0, 0, true}});

    // Boundaries: between neighbouring anchors, the run of bins with small |p(v)| and a strong
    // gradient (a fifth of g_max: four times the threshold, as Kindlmann and Durkin's examples).
    const double pLimit = params.positionThreshold * sigmaMeasured;
    const double minVoxels = std::max(50.0, 2e-4 * total);
    std::vector<std::vector<int>> runs;
    for (std::size_t m = 0; m + 1 < anchors.size(); ++m) {
        const int lo = anchors[m].bin, hi = anchors[m + 1].bin;
        Boundary b;
        std::vector<int> run;
        double wSum = 0, wvSum = 0;
        for (int i = lo + 1; i < hi; ++i) {
            const auto s = std::size_t(i);
            if (!defined[s]) continue;
            if (!std::isfinite(p[s]) || std::abs(p[s]) > pLimit || g[s] < 4.0 * gThresh) continue;
            // A value most of whose voxels sit still is a material's noise (air around a CT at
            // -850 HU), not a transition: emphasising it fills the box with fog.
            if (still[s] > kMaxStillFraction * all[s]) continue;
            run.push_back(i);
            const double weight = g[s] * std::exp(-0.5 * p[s] * p[s] / (sigmaMeasured * sigmaMeasured));
            wSum += weight;
            wvSum += weight * binCentres[s];
            b.strength = std::max(b.strength, g[s]);
            b.voxels += counts[s];
        }
        if (run.empty() || double(b.voxels) < minVoxels) continue;
        b.lower = binCentres[std::size_t(run.front())];
        b.upper = binCentres[std::size_t(run.back())];
        b.below = anchors[m].material.value;
        b.above = anchors[m + 1].material.value;
        // An ideal blurred step between two materials has their mean value where the boundary
        // is. p(v) = 0 estimates the same place, but is pulled aside wherever the arches of other
        // boundaries share these values (in a CT every surface's arch starts from air), so the
        // materials' mean is the centre when the run holds it. A run that does not is one side of
        // a wider arch: its centre is where g is large and |p| small (KD's emphasis as weight).
        const double mean = 0.5 * (b.below + b.above);
        b.centre = mean >= b.lower && mean <= b.upper ? mean : wvSum / wSum;
        boundaries.push_back(b);
        runs.push_back(run);
    }
    // The strongest ones, if there are too many.
    if (int(boundaries.size()) > params.maxBoundaries) {
        std::vector<std::size_t> order(boundaries.size());
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](auto x, auto y) { return boundaries[x].strength > boundaries[y].strength; });
        order.resize(std::size_t(std::max(0, params.maxBoundaries)));
        std::sort(order.begin(), order.end());
        std::vector<Boundary> kept;
        std::vector<std::vector<int>> keptRuns;
        for (auto i : order) {
            kept.push_back(boundaries[i]);
            keptRuns.push_back(runs[i]);
        }
        boundaries.swap(kept);
        runs.swap(keptRuns);
    }
    for (const Anchor& a : anchors) {
        const bool used = std::any_of(boundaries.begin(), boundaries.end(),
                                      [&](const Boundary& b) { return b.below == a.material.value || b.above == a.material.value; });
        if (!a.material.implicit || used) materials.push_back(a.material);
    }
    // Minor materials: thin structures of their own value inside a boundary's interval (a CT's
    // head-rest cushion at -690 HU): too few voxels to split a boundary, but a look of their own.
    for (const Peak& q : prominentPeaks(still, kMinorProminence, kMinorFraction)) {
        if (q.fraction >= kMinFraction) continue;
        if (std::any_of(peaks.begin(), peaks.end(), [&](const Peak& k) { return std::abs(k.bin - q.bin) <= std::max(3, nv / 50); })) continue;
        Material m{binCentres[std::size_t(q.bin)], q.prominence, q.fraction, q.halfWidth * binWidth, false};
        m.minor = true;
        materials.insert(
            std::upper_bound(materials.begin(), materials.end(), m, [](const Material& x, const Material& y) { return x.value < y.value; }), m);
    }
    for (const auto& run : runs)
        for (int i : run) {
            boundaryBins.push_back(i);
            boundaryValues.push_back(binCentres[std::size_t(i)]);
        }
}

namespace {

// The analysis as an item of the document's derived data, shared by the boundary and gallery
// designers.
struct AnalysisItem final : DerivedItem {
    explicit AnalysisItem(BoundaryAnalysis a) : analysis(std::move(a)) {}
    BoundaryAnalysis analysis;
    std::size_t byteSize() const override { return analysis.vgHistogram.size() * sizeof(std::uint32_t); }
};

}  // namespace

QString BoundaryAnalysis::derivedKey(ValueRange range, const BoundaryParameters& p) {
    return QStringLiteral("boundary-analysis:f%7:%1:%2:k%3:%4x%5x%6")
        .arg(range.min, 0, 'g', 10)
        .arg(range.max, 0, 'g', 10)
        .arg(p.kernelScale, 0, 'g', 4)
        .arg(p.valueBins)
        .arg(p.gradientBins)
        .arg(p.secondBins)
        .arg(p.field);
}

std::shared_ptr<const BoundaryAnalysis> BoundaryAnalysis::obtain(DerivedData* store, const std::shared_ptr<const Volume>& volume, ValueRange range,
                                                                 const BoundaryParameters& params, const JobControl* control) {
    if (!store) return std::make_shared<BoundaryAnalysis>(compute(*volume, range, params, control));
    const auto item = store->obtain<AnalysisItem>(volume, derivedKey(range, params), std::function<std::shared_ptr<const AnalysisItem>()>([&] {
                                                      return std::make_shared<const AnalysisItem>(compute(*volume, range, params, control));
                                                  }));
    // Thresholds are cheap: this request's are applied on a copy.
    auto copy = std::make_shared<BoundaryAnalysis>(item->analysis);
    copy->selectBoundaries(params);
    return copy;
}

}  // namespace tfd::boundary
