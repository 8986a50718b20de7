#include "FitTransferFunction.h"

#include "tfd/Derivatives.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tfd::paint {

namespace {

int automaticBins(const ScalarField& field, int bins) {
    if (bins <= 0) {
        const bool integer = field.type() != ScalarType::Float32;
        bins = integer ? int(std::clamp(std::lround(field.range().span()) + 1, 256L, 4096L)) : 1024;
    }
    return std::clamp(bins, 2, 4096);
}

// The bins of the best set (see the header): taken in falling order of k / n while the IoU grows;
// then runs of empty bins between opaque ones closed. Returns the IoU of the bin counts.
double bestBins(const std::vector<std::size_t>& n, const std::vector<std::size_t>& k, std::size_t kept, std::vector<bool>& opaque, int& count) {
    const int bins = int(n.size());
    std::vector<int> order(static_cast<std::size_t>(bins));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        // k_a / n_a > k_b / n_b without dividing; empty bins last (as a ratio they would equal
        // every bin, which is no order at all).
        const auto ua = std::size_t(a), ub = std::size_t(b);
        if (n[ua] == 0 || n[ub] == 0) return n[ua] != 0 && n[ub] == 0;
        return k[ua] * n[ub] > k[ub] * n[ua];
    });
    opaque.assign(std::size_t(bins), false);
    double best = 0.0;
    std::size_t bestCount = 0, inter = 0, extra = 0;
    for (std::size_t c = 0; c < order.size(); ++c) {
        const auto b = std::size_t(order[c]);
        if (k[b] == 0) break;
        inter += k[b];
        extra += n[b] - k[b];
        const double iou = double(inter) / double(kept + extra);
        if (iou > best) {
            best = iou;
            bestCount = c + 1;
        }
    }
    for (std::size_t c = 0; c < bestCount; ++c) opaque[std::size_t(order[c])] = true;
    for (int b = 1, last = -1; b < bins; ++b) {
        if (!opaque[std::size_t(b)]) continue;
        if (last >= 0 && last < b - 1) {
            bool empty = true;
            for (int e = last + 1; e < b && empty; ++e) empty = n[std::size_t(e)] == 0;
            if (empty)
                for (int e = last + 1; e < b; ++e) opaque[std::size_t(e)] = true;
        }
        last = b;
    }
    count = int(bestCount);
    return best;
}

// Runs of opaque bins as [first, last] pairs.
std::vector<std::pair<int, int>> runsOf(const std::vector<bool>& opaque) {
    std::vector<std::pair<int, int>> runs;
    for (int b = 0; b < int(opaque.size()); ++b) {
        if (!opaque[std::size_t(b)]) continue;
        if (!runs.empty() && runs.back().second == b - 1)
            runs.back().second = b;
        else
            runs.push_back({b, b});
    }
    return runs;
}

}  // namespace

FittedTransferFunction fitTransferFunction1D(const Volume& volume, const DerivedField& probability, const QColor& colour, double opacity, int bins) {
    const ScalarField& field = volume.primary();
    bins = automaticBins(field, bins);
    const std::vector<std::uint16_t>& words = field.normalised16();
    const std::uint16_t half = probability.quantise(0.5f);
    auto binOf = [bins](std::uint16_t w) { return std::min(bins - 1, int(std::size_t(w) * std::size_t(bins) / 65536)); };
    std::vector<std::size_t> n(std::size_t(bins), 0), k(std::size_t(bins), 0);
    std::size_t kept = 0;
    const std::uint16_t* p = probability.words();
    for (std::size_t i = 0; i < words.size(); ++i) {
        const int b = binOf(words[i]);
        ++n[std::size_t(b)];
        if (p[i] > half) {
            ++k[std::size_t(b)];
            ++kept;
        }
    }
    std::vector<bool> opaque;
    int bestCount = 0;
    bestBins(n, k, kept, opaque, bestCount);

    // Points at the edges of each run of opaque bins, a hundredth of a bin inside, so the table
    // (at bin centres, as many entries as bins) is opaque exactly on the run.
    const ValueRange range = field.range();
    const double width = range.span() / bins;
    const Rgba on{float(colour.redF()), float(colour.greenF()), float(colour.blueF()), float(opacity)};
    Rgba off = on;
    off.a = 0.f;
    std::vector<ControlPoint> points{{range.min, opaque[0] ? on : off}};
    for (int b = 1; b < bins; ++b) {
        if (opaque[std::size_t(b)] == opaque[std::size_t(b - 1)]) continue;
        const double edge = range.min + b * width;
        points.push_back({edge - 0.01 * width, opaque[std::size_t(b - 1)] ? on : off});
        points.push_back({edge + 0.01 * width, opaque[std::size_t(b)] ? on : off});
    }
    points.push_back({range.max, opaque[std::size_t(bins - 1)] ? on : off});

    FittedTransferFunction fit;
    auto tf = std::make_unique<TransferFunction1D>(range, bins);
    tf->setPoints(std::move(points));
    fit.opaqueBins = bestCount;
    fit.keptVoxels = kept;
    // Measured through the TF's own table, as the renderers classify each voxel's value.
    const Classification c = tf->classify({volume, nullptr});
    fit.tf = std::move(tf);
    const Table1D& t = *c.as<Table1D>();
    const float threshold = 0.5f * float(opacity);
    const int entries = int(t.table.size());
    fit.iou = intersectionOverUnion(
        words.size(),
        [&](std::size_t i) {
            return t.table[std::size_t(std::min(entries - 1, int(std::size_t(words[i]) * std::size_t(entries) / 65536)))].a >= threshold;
        },
        [&](std::size_t i) { return p[i] > half; });
    return fit;
}

FittedEither fitTransferFunction(const std::shared_ptr<const Volume>& volume, DerivedData* store, const DerivedField& probability,
                                 const QColor& colour, double opacity, const JobControl* control) {
    FittedEither out;
    out.best = fitTransferFunction1D(*volume, probability, colour, opacity);
    out.iou1d = out.best.iou;
    if (!TransferFunction::isKindRegistered(QStringLiteral("tf2d"))) {
        out.why2d = QCoreApplication::translate("tfd::paint", "the 2D designer is not loaded");
        return out;
    }
    // The 2D designer's default gradient: kernel 0.5, per millimetre of the finest spacing.
    constexpr double kKernel = 0.5;
    // Ceilings on a quadratic scale of the gradient's range: a tissue's own gradient (its noise) is
    // a few hundredths of the range, where its blurred edges begin.
    constexpr int kCeilings = 256;
    auto ceilingOf = [](std::uint16_t word) { return std::min(kCeilings - 1, int(std::sqrt(double(word) / 65535.0) * kCeilings)); };
    auto ceilingTop = [](int c) { return double(c + 1) * double(c + 1) / double(kCeilings * kCeilings); };
    const derived::Derivatives d = derived::derivatives(store, volume, 0, kKernel, false, control);
    const DerivedField& g = *d.gradient;
    const ScalarField& field = volume->primary();
    const int bins = std::min(1024, automaticBins(field, 0));
    const std::vector<std::uint16_t>& words = field.normalised16();
    const std::uint16_t half = probability.quantise(0.5f);
    const std::uint16_t* p = probability.words();
    // Counts per (value bin, gradient ceiling bin), then accumulated over the ceilings.
    std::vector<std::size_t> n(std::size_t(bins) * kCeilings, 0), k(n.size(), 0);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < words.size(); ++i) {
        const int vb = std::min(bins - 1, int(std::size_t(words[i]) * std::size_t(bins) / 65536));
        const int gb = ceilingOf(g.words()[i]);
        const std::size_t cell = std::size_t(gb) * std::size_t(bins) + std::size_t(vb);
        ++n[cell];
        if (p[i] > half) {
            ++k[cell];
            ++kept;
        }
    }
    std::vector<std::size_t> nc(std::size_t(bins), 0), kc(std::size_t(bins), 0);
    double best = 0.0;
    int bestCeiling = kCeilings - 1;
    std::vector<bool> bestOpaque;
    for (int c = 0; c < kCeilings; ++c) {
        for (int b = 0; b < bins; ++b) {
            nc[std::size_t(b)] += n[std::size_t(c) * std::size_t(bins) + std::size_t(b)];
            kc[std::size_t(b)] += k[std::size_t(c) * std::size_t(bins) + std::size_t(b)];
        }
        std::vector<bool> opaque;
        int count = 0;
        const double iou = bestBins(nc, kc, kept, opaque, count);
        if (iou > best) {
            best = iou;
            bestCeiling = c;
            bestOpaque = std::move(opaque);
        }
    }
    std::vector<std::pair<int, int>> runs = runsOf(bestOpaque);
    // At most eight rectangles, the ones holding most kept voxels, so the result stays editable.
    if (runs.size() > 8) {
        auto keptIn = [&](const std::pair<int, int>& r) {
            std::size_t sum = 0;
            for (int b = r.first; b <= r.second; ++b) sum += kc[std::size_t(b)];
            return sum;
        };
        std::sort(runs.begin(), runs.end(), [&](const auto& a, const auto& b) { return keptIn(a) > keptIn(b); });
        runs.resize(8);
    }
    const auto& sp = volume->spacing();
    const double perMm = 1.0 / std::min({sp[0], sp[1], sp[2]});
    const ValueRange range = field.range();
    const double width = range.span() / bins;
    const double top = ceilingTop(bestCeiling);
    const double ceiling = top * g.range(0).max * perMm;
    // Table rows fine enough that the ceiling falls within a few percent of a row.
    const int rows = top < 1.0 / 32 ? 1024 : 256;
    QJsonArray widgets;
    for (const auto& [first, last] : runs)
        widgets.append(QJsonObject{{"shape", "rectangle"},
                                   {"value", QJsonArray{range.min + first * width, range.min + (last + 1) * width}},
                                   {"gradient", QJsonArray{0.0, ceiling}},
                                   {"color", QJsonArray{colour.redF(), colour.greenF(), colour.blueF()}},
                                   {"opacity", opacity},
                                   {"falloff", 0.0}});
    const QJsonObject json{{"kind", "tf2d"},
                           {"attributes", QJsonArray{"value", "gradient-magnitude"}},
                           {"kernel", kKernel},
                           {"resolution", QJsonArray{bins, rows}},
                           {"widgets", widgets}};
    QString why;
    std::unique_ptr<TransferFunction> tf2 = TransferFunction::fromJson(json, &why);
    if (!tf2) {
        out.why2d = why;
        return out;
    }
    const Classification c = tf2->classify({*volume, store});
    const Table2D* t = c.as<Table2D>();
    if (!t) {
        out.why2d = c.refusal();
        return out;
    }
    const float threshold = 0.5f * float(opacity);
    auto entry = [](double v, const ValueRange& r, int count) {
        return std::clamp(int((v - r.min) / (r.span() > 0 ? r.span() : 1.0) * count), 0, count - 1);
    };
    out.iou2d = intersectionOverUnion(
        words.size(),
        [&](std::size_t i) {
            return t->at(entry(t->x.valueAt(*volume, i), t->x.range, t->width), entry(t->y.valueAt(*volume, i), t->y.range, t->height)).a >=
                   threshold;
        },
        [&](std::size_t i) { return p[i] > half; });
    if (out.iou2d >= out.iou1d + 0.02) {
        out.best.tf = std::move(tf2);
        out.best.iou = out.iou2d;
        out.best.opaqueBins = int(std::count(bestOpaque.begin(), bestOpaque.end(), true));
    }
    return out;
}

}  // namespace tfd::paint
