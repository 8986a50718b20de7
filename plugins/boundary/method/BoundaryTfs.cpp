// TFs generated from a boundary analysis (thesis 4.3.3): a triangle of opacity on each chosen
// boundary, two colours per control point (one below, one above) interpolated between points, so
// colour jumps at each boundary.
#include "BoundaryEmphasis.h"
#include "tfd/ColourMaps.h"

#include <QColor>
#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tfd::boundary {

namespace {

struct ControlSite {
    double value;
    double halfWidth;
    float alpha;
    Rgba below, above;
};

Rgba lerp(const Rgba& a, const Rgba& b, float t) { return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t, 0.f}; }

Rgba randomColour(std::mt19937_64& rng) {
    // A random hue, saturated, at one luminance (0.6 to 0.7): colour jumps at the boundaries as the
    // thesis wants, while brightness keeps telling shape (a dark blue beside a bright yellow would
    // hide the structure under it).
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double hue = u(rng), sat = 0.5 + 0.4 * u(rng), target = 0.6 + 0.1 * u(rng);
    const QColor c = QColor::fromHsvF(float(hue), float(sat), 1.f);
    double r = c.redF(), g = c.greenF(), b = c.blueF();
    const double y = 0.299 * r + 0.587 * g + 0.114 * b;
    if (y > target) {
        r *= target / y;
        g *= target / y;
        b *= target / y;
    } else {
        const double t = (target - y) / (1.0 - y);  // towards white
        r += (1 - r) * t;
        g += (1 - g) * t;
        b += (1 - b) * t;
    }
    return {float(r), float(g), float(b), 0.f};
}

// The table from control sites: opacity the maximum of the triangles, colour from the "above"
// colour of the site below to the "below" colour of the site above.
TransferFunction1D tableFromSites(ValueRange range, int field, int tableSize, std::vector<ControlSite> sites) {
    std::sort(sites.begin(), sites.end(), [](const ControlSite& a, const ControlSite& b) { return a.value < b.value; });
    TransferFunction1D tf(range, tableSize);
    tf.setField(field);
    std::vector<Rgba> table(std::size_t(tf.tableSize()));
    for (int i = 0; i < tf.tableSize(); ++i) {
        const double v = tf.binCentre(i);
        Rgba& e = table[std::size_t(i)];
        for (const ControlSite& s : sites) {
            const double t = s.halfWidth > 0 ? 1.0 - std::abs(v - s.value) / s.halfWidth : 0.0;
            e.a = std::max(e.a, float(std::max(0.0, t)) * s.alpha);
        }
        if (sites.empty()) continue;
        auto upper = std::find_if(sites.begin(), sites.end(), [&](const ControlSite& s) { return s.value > v; });
        Rgba c;
        if (upper == sites.begin())
            c = sites.front().below;
        else if (upper == sites.end())
            c = sites.back().above;
        else
            c = lerp((upper - 1)->above, upper->below, float((v - (upper - 1)->value) / (upper->value - (upper - 1)->value)));
        e.r = c.r;
        e.g = c.g;
        e.b = c.b;
    }
    tf.setTable(table);
    return tf;
}

}  // namespace

// A material's colour by its value: the tissue palette, or the colour map over the data range.
static Rgba materialColour(double value, const TfGenerationParameters& params, ValueRange range) {
    if (params.colours == BoundaryColours::Map)
        if (const ColourMap* map = ColourMap::byId(params.colourMap)) {
            const Rgb c = map->at(range.span() > 0 ? (value - range.min) / range.span() : 0.0);
            return {c[0], c[1], c[2], 0.f};
        }
    return tissueColour(value, params.modality, range);
}

bool setPalette(const QString& name, TfGenerationParameters& params) {
    if (name == QLatin1String("random"))
        params.colours = BoundaryColours::Random;
    else if (name == QLatin1String("tissue"))
        params.colours = BoundaryColours::Tissue;
    else if (const ColourMap* map = ColourMap::byId(name)) {
        params.colours = BoundaryColours::Map;
        params.colourMap = map->id;
    } else
        return false;
    return true;
}

QString paletteName(const TfGenerationParameters& params) {
    switch (params.colours) {
        case BoundaryColours::Random: return QStringLiteral("random");
        case BoundaryColours::Tissue: return QStringLiteral("tissue");
        case BoundaryColours::Map: return params.colourMap;
    }
    return {};
}

std::vector<std::pair<QString, QString>> palettes() {
    std::vector<std::pair<QString, QString>> out{{QStringLiteral("random"), QCoreApplication::translate("tfd::BoundaryPalette", "Random colours")},
                                                 {QStringLiteral("tissue"), QCoreApplication::translate("tfd::BoundaryPalette", "Tissue colours")}};
    for (const ColourMap& m : ColourMap::all()) out.emplace_back(m.id, m.name);
    return out;
}

Rgba tissueColour(double value, const QString& modality, ValueRange range) {
    if (modality.compare(QLatin1String("CT"), Qt::CaseInsensitive) == 0) {
        // By Hounsfield unit: air, lung, fat, soft tissue, cancellous bone, cortical bone.
        struct Stop {
            double hu;
            Rgba c;
        };
        static const Stop stops[] = {{-1000, {0.45f, 0.55f, 0.75f, 0}}, {-500, {0.85f, 0.55f, 0.55f, 0}}, {-100, {0.95f, 0.85f, 0.45f, 0}},
                                     {40, {0.85f, 0.30f, 0.28f, 0}},    {200, {0.95f, 0.65f, 0.45f, 0}},  {500, {0.98f, 0.92f, 0.82f, 0}},
                                     {1500, {1.0f, 1.0f, 0.97f, 0}}};
        if (value <= stops[0].hu) return stops[0].c;
        for (std::size_t i = 1; i < std::size(stops); ++i)
            if (value <= stops[i].hu) return lerp(stops[i - 1].c, stops[i].c, float((value - stops[i - 1].hu) / (stops[i].hu - stops[i - 1].hu)));
        return std::end(stops)[-1].c;
    }
    // MR and anything else: grey to a warm white over the range, so grey and white matter read as
    // they do on the scanner's console.
    const float t = range.span() > 0 ? float(std::clamp((value - range.min) / range.span(), 0.0, 1.0)) : 0.5f;
    return {0.30f + 0.70f * t, 0.28f + 0.70f * t, 0.26f + 0.66f * t, 0.f};
}

TransferFunction1D emphasisTf(const BoundaryAnalysis& a, const std::vector<Emphasis>& chosen, const TfGenerationParameters& params,
                              std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double span = a.range.span();
    // Never narrower than two table entries or 1.5 % of the range: thinner triangles speckle.
    const double minHalf = std::max(1.0 / std::max(2, params.tableSize), 0.0075) * span;
    const double bin = a.binRange.span() / double(std::max<std::size_t>(1, a.binCentres.size()));
    std::vector<ControlSite> sites;
    for (const Emphasis& e : chosen) {
        double lower, centre, upper, below, above;
        if (e.kind == Emphasis::Kind::Boundary) {
            if (e.index < 0 || e.index >= int(a.boundaries.size())) continue;
            const Boundary& b = a.boundaries[std::size_t(e.index)];
            lower = b.lower;
            centre = b.centre;
            upper = b.upper;
            if (e.part == Emphasis::Part::Lower) {
                upper = centre;
                centre = 0.5 * (lower + upper);
            } else if (e.part == Emphasis::Part::Upper) {
                lower = centre;
                centre = 0.5 * (lower + upper);
            }
            below = b.below;
            above = b.above;
        } else {
            if (e.index < 0 || e.index >= int(a.materials.size())) continue;
            // The material's bulk: its values' spread (half the histogram peak's width at half
            // its height), at most a third of the way to its neighbours. Steep rims of other
            // boundaries cross so narrow a band in a fraction of a voxel and barely show.
            const auto m = std::size_t(e.index);
            centre = below = above = a.materials[m].value;
            const double left = m > 0 ? a.materials[m - 1].value : a.range.min,
                         right = m + 1 < a.materials.size() ? a.materials[m + 1].value : a.range.max;
            const double half = std::clamp(2.0 * a.materials[m].spread, bin, std::max(bin, 0.3 * std::min(centre - left, right - centre)));
            lower = centre - half;
            upper = centre + half;
        }
        const double width = upper - lower;
        // Somewhere on the interval, nearer its centre.
        const double value = std::clamp(centre + (u(rng) - 0.5) * 0.5 * width, lower, upper);
        const double factor = params.minWidthFactor + (params.maxWidthFactor - params.minWidthFactor) * u(rng);
        // Inside the interval: a triangle reaching into a material's values lights its noise
        // (the air around a CT, filling the box with fog).
        const double room = std::min(value - lower, upper - value) + 0.5 * bin;
        const double half = std::max(minHalf, std::min(room, 0.5 * factor * width));
        const float alpha = float(e.minOpacity + (e.maxOpacity - e.minOpacity) * u(rng));
        Rgba colourBelow, colourAbove;
        if (params.colours == BoundaryColours::Random) {
            colourBelow = randomColour(rng);
            colourAbove = randomColour(rng);
        } else {
            colourBelow = materialColour(below, params, a.range);
            colourAbove = materialColour(above, params, a.range);
        }
        sites.push_back({value, half, alpha, colourBelow, colourAbove});
    }
    return tableFromSites(a.range, a.field, params.tableSize, std::move(sites));
}

TransferFunction1D boundaryTf(const BoundaryAnalysis& a, const std::vector<int>& chosen, const TfGenerationParameters& params, std::mt19937_64& rng) {
    std::vector<Emphasis> e;
    for (int b : chosen) e.push_back({Emphasis::Kind::Boundary, b, params.minOpacity, params.maxOpacity});
    return emphasisTf(a, e, params, rng);
}

TransferFunction1D generateBoundaryTf(const BoundaryAnalysis& a, const TfGenerationParameters& params, std::mt19937_64& rng) {
    if (!a.boundaries.empty()) {
        // A random subset of the boundaries, as the thesis picks random subsets of boundary values.
        std::vector<int> all(a.boundaries.size());
        std::iota(all.begin(), all.end(), 0);
        std::shuffle(all.begin(), all.end(), rng);
        const int most = std::max(params.minPoints, params.maxPoints);
        const int count = std::clamp(std::uniform_int_distribution<int>(params.minPoints, most)(rng), 1, int(all.size()));
        all.resize(std::size_t(count));
        std::sort(all.begin(), all.end());
        return boundaryTf(a, all, params, rng);
    }
    // No boundary found (a constant or very noisy volume): triangles on the value bins with the
    // largest g(v), so the gallery still shows something.
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < a.g.size(); ++i)
        if (std::isfinite(a.g[i])) order.push_back(i);
    std::sort(order.begin(), order.end(), [&](auto x, auto y) { return a.g[x] > a.g[y]; });
    order.resize(std::min<std::size_t>(8, order.size()));
    std::shuffle(order.begin(), order.end(), rng);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int count = std::clamp(std::uniform_int_distribution<int>(params.minPoints, std::max(params.minPoints, params.maxPoints))(rng), 0,
                                 int(order.size()));
    std::vector<ControlSite> sites;
    for (int i = 0; i < count; ++i) {
        const double value = a.binCentres[order[std::size_t(i)]];
        const float alpha = float(params.minOpacity + (params.maxOpacity - params.minOpacity) * u(rng));
        Rgba below = params.colours == BoundaryColours::Random ? randomColour(rng) : materialColour(value, params, a.range);
        Rgba above = params.colours == BoundaryColours::Random ? randomColour(rng) : below;
        sites.push_back({value, 0.5 * params.triangleWidth * a.range.span(), alpha, below, above});
    }
    return tableFromSites(a.range, a.field, params.tableSize, std::move(sites));
}

}  // namespace tfd::boundary
