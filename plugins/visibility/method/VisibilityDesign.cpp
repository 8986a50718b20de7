#include "VisibilityDesign.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace tfd::visibility {

namespace {

constexpr float kOpaque = 1e-3f;  // opacity below this shows nothing a frame resolves

QString tr(const char* text) { return QCoreApplication::translate("tfd::visibility::VisibilityDesign", text); }

bool inside(double v, const ValueRange& r) { return v >= r.min && v <= r.max; }

// The highest opacity of the TF's table over a range.
float peakOpacity(const TransferFunction1D& tf, const ValueRange& range) {
    float peak = 0.f;
    const auto& table = tf.table();
    for (int i = 0; i < int(table.size()); ++i)
        if (inside(tf.binCentre(i), range)) peak = std::max(peak, table[std::size_t(i)].a);
    for (const ControlPoint& p : tf.points())
        if (inside(p.value, range)) peak = std::max(peak, p.colour.a);
    return peak;
}

// The runs of `runs` with `target` taken out (a run across it leaves a part on either side), then
// the target itself last.
std::vector<ValueRange> splitAround(const std::vector<ValueRange>& runs, const ValueRange& target) {
    std::vector<ValueRange> out;
    for (const ValueRange& r : runs) {
        if (r.max < target.min || r.min > target.max) {
            out.push_back(r);
            continue;
        }
        if (r.min < target.min) out.push_back({r.min, target.min});
        if (r.max > target.max) out.push_back({target.max, r.max});
    }
    out.push_back(target);
    return out;
}

struct Measured {
    std::vector<double> factors;
    VisibilityHistogram histogram;
    double score = -1e30;
};

VisibilityHistogram measure(const TransferFunction1D& tf, const VisibilityEvaluator& evaluate, const JobControl* control, int& evaluations) {
    if (control) control->throwIfCancelled();
    ++evaluations;
    return evaluate(tf, control);
}

}  // namespace

TransferFunction1D scaledOpacity(const TransferFunction1D& tf, const std::vector<ValueRange>& ranges, const std::vector<double>& factors) {
    // Each range end gets a point just inside and one just outside (a 4096th of the TF's range
    // apart), so the scaling stops at the end and a ramp across it is cut there.
    const double delta = tf.range().span() / 8192.0;
    auto factorAt = [&](double v) {
        for (std::size_t k = 0; k < ranges.size(); ++k)
            if (inside(v, ranges[k])) return factors[k];
        return 1.0;
    };
    std::vector<ControlPoint> points = tf.points();
    auto has = [&](double v) {
        return std::any_of(points.begin(), points.end(), [&](const ControlPoint& p) { return std::abs(p.value - v) < 1e-9; });
    };
    std::vector<ControlPoint> added;
    for (const ValueRange& r : ranges)
        for (double v : {r.min - delta, r.min + delta, r.max - delta, r.max + delta})
            if (v >= tf.range().min && v <= tf.range().max && !has(v)) added.push_back({v, tf.evaluate(v)});
    points.insert(points.end(), added.begin(), added.end());
    for (ControlPoint& p : points) p.colour.a = float(std::clamp(double(p.colour.a) * factorAt(p.value), 0.0, 1.0));
    TransferFunction1D scaled = tf;
    scaled.setPoints(std::move(points));
    return scaled;
}

std::optional<VisibilityDesign> makeVisible(const TransferFunction1D& original, ValueRange target, const VisibilityEvaluator& evaluate,
                                            const JobControl* control, QString* error) {
    if (target.max < target.min) std::swap(target.min, target.max);
    VisibilityDesign design{original, 0.0, 0.0, {}, {}, 0};
    TransferFunction1D tf = original;
    // Raised if needed: a target the TF leaves transparent gets a tent of opacity in its own
    // colours, which the search then weighs against what hides it.
    if (peakOpacity(tf, target) <= kOpaque) {
        std::vector<ControlPoint> points;
        for (const ControlPoint& p : tf.points())
            if (!inside(p.value, target)) points.push_back(p);
        const double mid = 0.5 * (target.min + target.max);
        for (double v : {target.min, mid, target.max}) {
            Rgba c = tf.evaluate(v);
            c.a = v == mid ? 0.4f : 0.f;
            points.push_back({v, c});
        }
        tf.setPoints(std::move(points));
    }
    const std::vector<ValueRange> ranges = splitAround(opaqueRanges(tf), target);
    const std::size_t targetIndex = ranges.size() - 1;
    // Raised only while faint: to a peak of kRaisedPeak at most (or its own, if higher). A target
    // whose values also make an outer layer (MRI's scalp and brain share values) would otherwise
    // become an opaque shell of its own: its share high, and nothing behind it seen.
    constexpr double kRaisedPeak = 0.2;
    const double peak = std::max(double(peakOpacity(tf, target)), 1e-3);
    const double raiseLimit = std::max(1.0, kRaisedPeak / peak);
    const VisibilityHistogram first = measure(original, evaluate, control, design.evaluations);
    if (first.isEmpty() || first.total() <= 0.0) {
        if (error) *error = tr("Nothing is visible with this TF from this view.");
        return std::nullopt;
    }
    design.before = first.shareOf(target);
    design.rangesBefore = sharesOf(first, opaqueRanges(original));
    // Objective: the target's share, less a small price for every occluder lowered and for each
    // doubling of the target (the TF's shape is the user's: change only what buys visibility).
    auto score = [&](const std::vector<double>& f, const VisibilityHistogram& h) {
        double change = 0.0;
        for (std::size_t k = 0; k < targetIndex; ++k) change += 1.0 - f[k];
        return h.shareOf(target) - 0.02 * change - 0.02 * std::log2(f[targetIndex]);
    };
    Measured current;
    current.factors.assign(ranges.size(), 1.0);
    current.histogram = tf.points() == original.points() ? first : measure(tf, evaluate, control, design.evaluations);
    current.score = score(current.factors, current.histogram);
    constexpr int kMaxSteps = 14;
    constexpr double kFloor = 0.01, kEnough = 0.9;
    for (int step = 0; step < kMaxSteps && current.histogram.shareOf(target) < kEnough; ++step) {
        Measured best;
        auto tryFactors = [&](std::vector<double> f) {
            const VisibilityHistogram h = measure(scaledOpacity(tf, ranges, f), evaluate, control, design.evaluations);
            if (h.isEmpty()) return;
            const double s = score(f, h);
            if (s > best.score) best = {std::move(f), h, s};
        };
        // One candidate per occluder that still shows (lowered, to a floor of 1/100: lowered,
        // never removed), one raising the target.
        const std::vector<VisibleRange> shares = sharesOf(current.histogram, ranges);
        for (std::size_t k = 0; k < targetIndex; ++k) {
            if (current.factors[k] <= kFloor || shares[k].share <= 1e-4) continue;
            std::vector<double> f = current.factors;
            f[k] = std::max(kFloor, f[k] * 0.4);
            tryFactors(std::move(f));
        }
        if (current.factors[targetIndex] < raiseLimit) {
            std::vector<double> f = current.factors;
            f[targetIndex] = std::min(raiseLimit, f[targetIndex] * 2.0);
            tryFactors(std::move(f));
        }
        if (best.score <= current.score + 1e-3) break;
        current = std::move(best);
    }
    design.tf = scaledOpacity(tf, ranges, current.factors);
    design.after = current.histogram.shareOf(target);
    design.rangesAfter = sharesOf(current.histogram, opaqueRanges(design.tf));
    return design;
}

std::optional<VisibilityDesign> balance(const TransferFunction1D& tf, const VisibilityEvaluator& evaluate, const JobControl* control,
                                        QString* error) {
    const std::vector<ValueRange> runs = opaqueRanges(tf);
    if (runs.size() < 2) {
        if (error) *error = tr("Balance needs at least two ranges with opacity; this TF has %1.").arg(runs.size());
        return std::nullopt;
    }
    VisibilityDesign design{tf, 0.0, 0.0, {}, {}, 0};
    const double even = 1.0 / double(runs.size());
    auto spread = [&](const std::vector<VisibleRange>& shares) {
        double sum = 0.0, gap = 0.0;
        for (const VisibleRange& r : shares) sum += r.share;
        for (const VisibleRange& r : shares) gap += std::abs((sum > 0.0 ? r.share / sum : 0.0) - even);
        return 0.5 * gap;
    };
    std::vector<double> limits;
    for (const ValueRange& r : runs) limits.push_back(1.0 / std::max(double(peakOpacity(tf, r)), 1e-3));
    std::vector<double> factors(runs.size(), 1.0);
    VisibilityHistogram h = measure(tf, evaluate, control, design.evaluations);
    if (h.isEmpty() || h.total() <= 0.0) {
        if (error) *error = tr("Nothing is visible with this TF from this view.");
        return std::nullopt;
    }
    design.rangesBefore = sharesOf(h, runs);
    design.before = spread(design.rangesBefore);
    double bestSpread = design.before;
    std::vector<double> bestFactors = factors;
    std::vector<VisibleRange> bestShares = design.rangesBefore;
    std::vector<VisibleRange> shares = design.rangesBefore;
    int worse = 0;
    for (int step = 0; step < 16 && bestSpread > 0.02 && worse < 3; ++step) {
        double sum = 0.0;
        for (const VisibleRange& r : shares) sum += r.share;
        for (std::size_t k = 0; k < runs.size(); ++k) {
            const double s = sum > 0.0 ? shares[k].share / sum : 0.0;
            factors[k] = std::clamp(factors[k] * std::pow(even / std::max(s, 1e-4), 0.8), 1.0 / 256.0, limits[k]);
        }
        h = measure(scaledOpacity(tf, runs, factors), evaluate, control, design.evaluations);
        if (h.isEmpty()) break;
        shares = sharesOf(h, runs);
        const double sp = spread(shares);
        if (sp < bestSpread - 1e-4) {
            bestSpread = sp;
            bestFactors = factors;
            bestShares = shares;
            worse = 0;
        } else {
            ++worse;
        }
    }
    design.tf = scaledOpacity(tf, runs, bestFactors);
    design.after = bestSpread;
    design.rangesAfter = bestShares;
    return design;
}

}  // namespace tfd::visibility
