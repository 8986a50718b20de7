#include "tfd/Visibility.h"

#include "tfd/TransferFunction1D.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tfd {

namespace {

int binOf(double value, ValueRange range, int bins) {
    if (bins <= 0) return 0;
    const double span = range.span();
    const double f = span > 0.0 ? (value - range.min) / span : 0.0;
    return std::clamp(int(std::floor(f * bins)), 0, bins - 1);
}

// The fraction of bin i (of `bins` over `axis`) that lies inside `range`. (Values beyond the axis
// count in its end bins; a range past an end takes the end bin's part inside the axis.)
double overlap(int i, int bins, ValueRange axis, ValueRange range) {
    const double w = axis.span() / bins;
    const double lo = axis.min + i * w, hi = lo + w;
    if (w <= 0.0) return range.min <= lo && lo <= range.max ? 1.0 : 0.0;
    const double a = std::max(lo, range.min), b = std::min(hi, range.max);
    return b > a ? (b - a) / w : 0.0;
}

}  // namespace

VisibilityHistogram VisibilityHistogram::binned(const QString& xLabel, ValueRange x, int width, const QString& yLabel, ValueRange y, int height) {
    VisibilityHistogram h;
    h.xLabel = xLabel;
    h.yLabel = yLabel;
    h.x = x;
    h.y = y;
    h.width = std::max(1, width);
    h.height = std::max(1, height);
    h.bins.assign(std::size_t(h.width) * std::size_t(h.height), 0.0);
    return h;
}

double VisibilityHistogram::total() const { return std::accumulate(bins.begin(), bins.end(), 0.0); }

std::vector<double> VisibilityHistogram::profile() const {
    std::vector<double> p(std::size_t(std::max(width, 0)), 0.0);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) p[std::size_t(i)] += bins[std::size_t(j) * std::size_t(width) + std::size_t(i)];
    return p;
}

int VisibilityHistogram::xBin(double value) const { return binOf(value, x, width); }
int VisibilityHistogram::yBin(double value) const { return binOf(value, y, height); }

ValueRange VisibilityHistogram::xBinRange(int bin) const {
    const double w = x.span() / std::max(width, 1);
    return {x.min + bin * w, x.min + (bin + 1) * w};
}

double VisibilityHistogram::shareOf(ValueRange range) const { return shareOf(range, y); }

double VisibilityHistogram::shareOf(ValueRange xRange, ValueRange yRange) const {
    const double all = total();
    if (all <= 0.0 || bins.empty()) return 0.0;
    double inside = 0.0;
    for (int j = 0; j < height; ++j) {
        const double fy = height == 1 || yRange == y ? 1.0 : overlap(j, height, y, yRange);
        if (fy <= 0.0) continue;
        for (int i = 0; i < width; ++i) {
            const double fx = overlap(i, width, x, xRange);
            if (fx > 0.0) inside += fx * fy * bins[std::size_t(j) * std::size_t(width) + std::size_t(i)];
        }
    }
    return std::clamp(inside / all, 0.0, 1.0);
}

void VisibilityHistogram::add(const VisibilityHistogram& other) {
    if (other.bins.size() != bins.size()) return;
    for (std::size_t i = 0; i < bins.size(); ++i) bins[i] += other.bins[i];
    accumulatedAlpha += other.accumulatedAlpha;
}

QJsonObject VisibilityHistogram::toJson() const {
    auto axis = [](const QString& label, ValueRange r, int n) { return QJsonObject{{"label", label}, {"min", r.min}, {"max", r.max}, {"bins", n}}; };
    QJsonArray values;
    for (double v : bins) values.append(v);
    QJsonObject json{{"x", axis(xLabel, x, width)},
                     {"pixels", QJsonArray{pixels.width(), pixels.height()}},
                     {"accumulatedAlpha", accumulatedAlpha},
                     {"total", total()},
                     {"visibility", values}};
    if (isTwoDimensional()) json.insert("y", axis(yLabel, y, height));
    return json;
}

std::vector<ValueRange> opaqueRanges(const TransferFunction1D& tf) {
    constexpr float kOpaque = 1e-3f;  // below this a frame resolves nothing
    std::vector<ValueRange> runs;
    const auto& table = tf.table();
    const int n = int(table.size());
    const double half = tf.range().span() / (2.0 * std::max(n, 1));
    for (int i = 0; i < n;) {
        if (table[std::size_t(i)].a <= kOpaque) {
            ++i;
            continue;
        }
        int j = i;
        while (j + 1 < n && table[std::size_t(j + 1)].a > kOpaque) ++j;
        runs.push_back({std::max(tf.range().min, tf.binCentre(i) - half), std::min(tf.range().max, tf.binCentre(j) + half)});
        i = j + 1;
    }
    return runs;
}

std::vector<VisibleRange> sharesOf(const VisibilityHistogram& histogram, const std::vector<ValueRange>& ranges) {
    std::vector<VisibleRange> out;
    for (const ValueRange& r : ranges) out.push_back({r, histogram.shareOf(r)});
    return out;
}

std::optional<VisibleRange> mostVisible(const std::vector<VisibleRange>& ranges) {
    const auto best = std::max_element(ranges.begin(), ranges.end(), [](const VisibleRange& a, const VisibleRange& b) { return a.share < b.share; });
    if (best == ranges.end() || best->share <= 0.0) return std::nullopt;
    return *best;
}

}  // namespace tfd
