#include "WidgetVisibility.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace tfd::tf2d {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("tfd::tf2d::WidgetVisibility", text); }

// The opacities a bin's visibility is shared by: each widget's at (x, y), scaled, and the
// separable part's last.
void layerOpacities(const TransferFunction2D& tf, double x, double y, std::vector<double>& out) {
    out.clear();
    for (const Widget& w : tf.widgets()) out.push_back(double(w.opacityAt(x, y, tf.aspect())));
    if (const auto& s = tf.separable()) out.push_back(double(s->value.evaluate(x).a) * double(s->secondOpacityAt(y)));
}

double peakOf(const TransferFunction2D& tf, int layer) {
    if (layer < int(tf.widgets().size())) return double(tf.widgets()[std::size_t(layer)].colour.a);
    double peak = 0.0;
    for (const ControlPoint& p : tf.separable()->value.points()) peak = std::max(peak, double(p.colour.a));
    return peak;
}

VisibilityHistogram measure(const TransferFunction2D& tf, const VisibilityEvaluator& evaluate, const JobControl* control, int& evaluations) {
    if (control) control->throwIfCancelled();
    ++evaluations;
    return evaluate(tf, control);
}

}  // namespace

std::vector<double> widgetShares(const TransferFunction2D& tf, const VisibilityHistogram& h, ValueRange x, ValueRange y) {
    const std::size_t layers = tf.widgets().size() + (tf.separable() ? 1 : 0);
    std::vector<double> shares(layers, 0.0);
    const double total = h.total();
    if (h.isEmpty() || total <= 0.0 || layers == 0) return shares;
    std::vector<double> opacity;
    for (int j = 0; j < h.height; ++j) {
        // Bin centres, as fractions of the histogram's axes, in the TF's units (the table the
        // renderer bins over spans rangeOf both ways).
        const double yv = y.min + (j + 0.5) / h.height * y.span();
        for (int i = 0; i < h.width; ++i) {
            const double seen = h.bins[std::size_t(j) * std::size_t(h.width) + std::size_t(i)];
            if (seen <= 0.0) continue;
            layerOpacities(tf, x.min + (i + 0.5) / h.width * x.span(), yv, opacity);
            double sum = 0.0;
            for (double a : opacity) sum += a;
            if (sum <= 0.0) continue;
            for (std::size_t k = 0; k < layers; ++k) shares[k] += seen * opacity[k] / sum;
        }
    }
    for (double& s : shares) s /= total;
    return shares;
}

TransferFunction2D scaledWidgets(const TransferFunction2D& tf, const std::vector<double>& factors) {
    TransferFunction2D out = tf;
    std::vector<Widget> widgets = tf.widgets();
    for (std::size_t k = 0; k < widgets.size() && k < factors.size(); ++k)
        widgets[k].colour.a = float(std::clamp(double(widgets[k].colour.a) * factors[k], 0.0, 1.0));
    out.setWidgets(std::move(widgets));
    if (auto s = tf.separable(); s && factors.size() > tf.widgets().size()) {
        const double f = factors[tf.widgets().size()];
        std::vector<ControlPoint> points = s->value.points();
        for (ControlPoint& p : points) p.colour.a = float(std::clamp(double(p.colour.a) * f, 0.0, 1.0));
        s->value.setPoints(std::move(points));
        out.setSeparable(std::move(s));
    }
    return out;
}

std::optional<WidgetVisibilityDesign> makeWidgetVisible(const TransferFunction2D& tf, int target, ValueRange x, ValueRange y,
                                                        const VisibilityEvaluator& evaluate, const JobControl* control, QString* error) {
    const int layers = int(tf.widgets().size()) + (tf.separable() ? 1 : 0);
    if (target < 0 || target >= int(tf.widgets().size())) {
        if (error) *error = tr("Select a widget to make visible (this 2D TF has %1).").arg(tf.widgets().size());
        return std::nullopt;
    }
    if (!(x.span() > 0.0) || !(y.span() > 0.0)) {
        if (error) *error = tr("The 2D TF's attributes have no range over this volume.");
        return std::nullopt;
    }
    WidgetVisibilityDesign design{tf, target, 0.0, 0.0, {}, {}, 0};
    const VisibilityHistogram first = measure(tf, evaluate, control, design.evaluations);
    if (first.isEmpty() || first.total() <= 0.0 || !first.isTwoDimensional()) {
        if (error) *error = tr("Nothing is visible with this TF from this view.");
        return std::nullopt;
    }
    design.sharesBefore = widgetShares(tf, first, x, y);
    design.before = design.sharesBefore[std::size_t(target)];
    // Raised only while faint, as the 1D search does: to a peak of kRaisedPeak (or its own, if
    // higher), so a target that also covers an outer layer does not become a shell of its own.
    constexpr double kRaisedPeak = 0.5, kFloor = 0.01, kEnough = 0.9;
    constexpr int kMaxSteps = 14;
    const double raiseLimit = std::max(1.0, kRaisedPeak / std::max(peakOf(tf, target), 1e-3));
    // The logarithm of the target's share, less a small price for every occluder lowered and for
    // each doubling of the target: change only what buys visibility. On the logarithm, as the 1D
    // search does not: a widget hidden under a thick opaque one gains little in absolute share from
    // the first steps (0.02 % -> 0.1 % on ch2), which a price in share units would refuse.
    auto score = [&](const std::vector<double>& f, double share) {
        double change = 0.0;
        for (int k = 0; k < layers; ++k)
            if (k != target) change += 1.0 - f[std::size_t(k)];
        return std::log(std::max(share, 1e-6)) - 0.05 * change - 0.05 * std::log2(f[std::size_t(target)]);
    };
    std::vector<double> factors(std::size_t(layers), 1.0);
    std::vector<double> shares = design.sharesBefore;
    double current = score(factors, shares[std::size_t(target)]);
    for (int step = 0; step < kMaxSteps && shares[std::size_t(target)] < kEnough; ++step) {
        std::vector<double> bestFactors, bestShares;
        double best = -1e30;
        auto tryFactors = [&](std::vector<double> f) {
            const TransferFunction2D candidate = scaledWidgets(tf, f);
            const VisibilityHistogram h = measure(candidate, evaluate, control, design.evaluations);
            if (h.isEmpty()) return;
            std::vector<double> s = widgetShares(candidate, h, x, y);
            const double value = score(f, s[std::size_t(target)]);
            if (value > best) best = value, bestFactors = std::move(f), bestShares = std::move(s);
        };
        // Two candidates per occluder that still shows, lowered a little and a lot (never
        // removed): a thick opaque layer lowered a little still hides all, so a small step alone
        // would show no gain and end the search with the target hidden. One raising the target.
        for (int k = 0; k < layers; ++k) {
            if (k == target || factors[std::size_t(k)] <= kFloor || shares[std::size_t(k)] <= 1e-4) continue;
            for (double by : {0.4, 0.1}) {
                std::vector<double> f = factors;
                f[std::size_t(k)] = std::max(kFloor, f[std::size_t(k)] * by);
                tryFactors(std::move(f));
            }
        }
        if (factors[std::size_t(target)] < raiseLimit) {
            std::vector<double> f = factors;
            f[std::size_t(target)] = std::min(raiseLimit, f[std::size_t(target)] * 2.0);
            tryFactors(std::move(f));
        }
        if (bestFactors.empty() || best <= current + 1e-3) break;
        current = best;
        factors = std::move(bestFactors);
        shares = std::move(bestShares);
    }
    design.tf = scaledWidgets(tf, factors);
    design.sharesAfter = shares;
    design.after = shares[std::size_t(target)];
    return design;
}

}  // namespace tfd::tf2d
