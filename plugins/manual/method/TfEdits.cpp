#include "TfEdits.h"

#include <algorithm>
#include <cmath>

namespace tfd::manual {

namespace {

float clamp01(float v) { return std::clamp(v, 0.f, 1.f); }

// Applies fn(bin centre, entry) to the bins whose centres lie in [lo, hi] and stores the table.
template <class F>
TransferFunction1D editBins(const TransferFunction1D& tf, double lo, double hi, F&& fn) {
    if (hi < lo) std::swap(lo, hi);
    TransferFunction1D out = tf;
    std::vector<Rgba> table = tf.table();
    bool changed = false;
    for (int i = 0; i < tf.tableSize(); ++i) {
        const double v = tf.binCentre(i);
        if (v < lo || v > hi) continue;
        Rgba& e = table[std::size_t(i)];
        const Rgba before = e;
        fn(v, e);
        changed = changed || !(e == before);
    }
    if (changed) out.setTable(table);
    return out;
}

}  // namespace

TransferFunction1D drawOpacity(const TransferFunction1D& tf, double v0, float a0, double v1, float a1) {
    if (v1 < v0) {
        std::swap(v0, v1);
        std::swap(a0, a1);
    }
    // A segment narrower than a bin still sets the bin under the cursor.
    const double halfBin = 0.5 * tf.range().span() / tf.tableSize();
    const double lo = v1 - v0 < 2 * halfBin ? std::min(v0, tf.binCentre(tf.binOf(v0))) : v0;
    const double hi = v1 - v0 < 2 * halfBin ? std::max(v1, tf.binCentre(tf.binOf(v1))) : v1;
    return editBins(tf, lo, hi, [&](double v, Rgba& e) {
        const double t = v1 > v0 ? std::clamp((v - v0) / (v1 - v0), 0.0, 1.0) : 1.0;
        e.a = clamp01(float(a0 + (a1 - a0) * t));
    });
}

TransferFunction1D paintInterval(const TransferFunction1D& tf, double lo, double hi, const Rgba& colour) {
    if (hi < lo) std::swap(lo, hi);
    const double centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    return editBins(tf, lo, hi, [&](double v, Rgba& e) {
        const float w = half > 0 ? float(1.0 - std::abs(v - centre) / half) : 1.f;
        e.r = clamp01(e.r + (colour.r - e.r) * w);
        e.g = clamp01(e.g + (colour.g - e.g) * w);
        e.b = clamp01(e.b + (colour.b - e.b) * w);
    });
}

TransferFunction1D scaleOpacity(const TransferFunction1D& tf, double lo, double hi, float factor) {
    return editBins(tf, lo, hi, [&](double, Rgba& e) { e.a = clamp01(e.a * factor); });
}

TransferFunction1D raiseOpacityAt(const TransferFunction1D& tf, double value, float amount, int radiusBins) {
    const int centre = tf.binOf(value);
    const double binWidth = tf.range().span() / tf.tableSize();
    const double lo = tf.binCentre(std::max(0, centre - radiusBins)), hi = tf.binCentre(std::min(tf.tableSize() - 1, centre + radiusBins));
    return editBins(tf, lo, hi, [&](double v, Rgba& e) {
        const double d = std::abs(v - tf.binCentre(centre)) / binWidth;
        e.a = clamp01(e.a + amount * float(std::max(0.0, 1.0 - d / (radiusBins + 1))));
    });
}

TransferFunction1D insertShape(const TransferFunction1D& tf, Shape shape, double lo, double hi, float peak) {
    if (hi < lo) std::swap(lo, hi);
    if (!(hi > lo)) return tf;
    peak = clamp01(peak);
    auto colourAt = [&](double v, float alpha) {
        Rgba c = tf.evaluate(v);
        c.a = alpha;
        return ControlPoint{v, c};
    };
    std::vector<ControlPoint> points;
    const double w = hi - lo;
    if (shape == Shape::Ramp) {
        for (const auto& p : tf.points())
            if (p.value < lo) points.push_back(p);
        points.push_back(colourAt(lo, tf.evaluate(lo).a));
        points.push_back(colourAt(hi, peak));
        if (tf.range().max > hi) points.push_back(colourAt(tf.range().max, peak));
    } else {
        for (const auto& p : tf.points())
            if (p.value < lo || p.value > hi) points.push_back(p);
        points.push_back(colourAt(lo, tf.evaluate(lo).a));
        points.push_back(colourAt(hi, tf.evaluate(hi).a));
        switch (shape) {
            case Shape::Triangle: points.push_back(colourAt(lo + 0.5 * w, peak)); break;
            case Shape::Trapezoid:
                points.push_back(colourAt(lo + 0.25 * w, peak));
                points.push_back(colourAt(hi - 0.25 * w, peak));
                break;
            case Shape::Gaussian:
                // Sigma = w / 6 so the interval holds +-3 sigma; 11 points keep it smooth and editable.
                for (int i = 1; i < 12; ++i) {
                    const double v = lo + w * i / 12.0, z = (v - (lo + 0.5 * w)) / (w / 6.0);
                    points.push_back(colourAt(v, peak * float(std::exp(-0.5 * z * z))));
                }
                break;
            case Shape::Ramp: break;
        }
    }
    TransferFunction1D out = tf;
    out.setPoints(std::move(points));
    return out;
}

}  // namespace tfd::manual
