#include "Genetic.h"

#include <QColor>
#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace tfd::genetic {

namespace {

Region clampRegion(Region r, int size) {
    if (r.last < r.first) std::swap(r.first, r.last);
    return {std::clamp(r.first, 0, size - 1), std::clamp(r.last, 0, size - 1)};
}

Region randomRegion(int size, const EvolutionParameters& p, std::mt19937_64& rng) {
    const int minW = std::max(2, int(p.minRegion * size)), maxW = std::max(minW, int(p.maxRegion * size));
    const int width = std::uniform_int_distribution<int>(minW, maxW)(rng);
    const int centre = std::uniform_int_distribution<int>(0, size - 1)(rng);
    return clampRegion({centre - width / 2, centre + width / 2}, size);
}

}  // namespace

std::vector<Rgba> crossover(const std::vector<Rgba>& middle, const std::vector<Rgba>& outer, int cut1, int cut2) {
    if (cut2 < cut1) std::swap(cut1, cut2);
    std::vector<Rgba> child = outer;
    const int n = int(std::min(middle.size(), outer.size()));
    for (int i = std::max(0, cut1); i < std::min(cut2, n); ++i) child[std::size_t(i)] = middle[std::size_t(i)];
    return child;
}

void mutateTriangular(std::vector<Rgba>& genes, Region region, float centreOpacity) {
    region = clampRegion(region, int(genes.size()));
    const float a0 = genes[std::size_t(region.first)].a, a1 = genes[std::size_t(region.last)].a;
    const double centre = 0.5 * (region.first + region.last);
    centreOpacity = std::clamp(centreOpacity, 0.f, 1.f);
    for (int i = region.first; i <= region.last; ++i) {
        float a;
        if (i <= centre)
            a = centre > region.first ? a0 + (centreOpacity - a0) * float((i - region.first) / (centre - region.first)) : centreOpacity;
        else
            a = region.last > centre ? centreOpacity + (a1 - centreOpacity) * float((i - centre) / (region.last - centre)) : centreOpacity;
        genes[std::size_t(i)].a = std::clamp(a, 0.f, 1.f);
    }
}

void mutateRandom(std::vector<Rgba>& genes, Region region, float lo, float hi, std::mt19937_64& rng) {
    region = clampRegion(region, int(genes.size()));
    std::uniform_real_distribution<float> u(std::clamp(std::min(lo, hi), 0.f, 1.f), std::clamp(std::max(lo, hi), 0.f, 1.f));
    for (int i = region.first; i <= region.last; ++i) genes[std::size_t(i)].a = u(rng);
}

void mutateRectangular(std::vector<Rgba>& genes, Region region, float opacity) {
    region = clampRegion(region, int(genes.size()));
    for (int i = region.first; i <= region.last; ++i) genes[std::size_t(i)].a = std::clamp(opacity, 0.f, 1.f);
}

void mutateScale(std::vector<Rgba>& genes, float factor) {
    for (auto& g : genes) g.a = std::clamp(g.a * factor, 0.f, 1.f);
}

void mutateColour(std::vector<Rgba>& genes, Region region, const Rgba& colour) {
    region = clampRegion(region, int(genes.size()));
    const double centre = 0.5 * (region.first + region.last), half = std::max(0.5, 0.5 * (region.last - region.first));
    for (int i = region.first; i <= region.last; ++i) {
        const float w = float(std::max(0.0, 1.0 - std::abs(i - centre) / half));
        Rgba& g = genes[std::size_t(i)];
        g.r += (colour.r - g.r) * w;
        g.g += (colour.g - g.g) * w;
        g.b += (colour.b - g.b) * w;
    }
}

std::vector<TransferFunction1D> evolve(const std::vector<TransferFunction1D>& parents, int size, const EvolutionParameters& p, std::mt19937_64& rng) {
    std::vector<TransferFunction1D> next(parents.begin(), parents.end());
    if (parents.empty()) return next;
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const int n = parents.front().tableSize();
    while (int(next.size()) < size) {
        const auto& a = parents[std::uniform_int_distribution<std::size_t>(0, parents.size() - 1)(rng)];
        std::vector<Rgba> genes = a.table();
        bool changed = false;
        if (parents.size() >= 2 && u01(rng) < p.crossoverProbability) {
            std::size_t j = std::uniform_int_distribution<std::size_t>(0, parents.size() - 2)(rng);
            const auto& b = parents[j >= std::size_t(&a - parents.data()) ? j + 1 : j];
            if (b.tableSize() == n) {
                const int c1 = std::uniform_int_distribution<int>(0, n - 1)(rng), c2 = std::uniform_int_distribution<int>(0, n - 1)(rng);
                genes = crossover(b.table(), a.table(), c1, c2);
                changed = true;
            }
        }
        // A child that neither crossed over nor mutated would copy its parent: always mutate then.
        if (!changed || u01(rng) < p.mutationProbability) {
            const int count = std::uniform_int_distribution<int>(1, std::max(1, p.maxMutations))(rng);
            for (int m = 0; m < count; ++m) {
                const Region region = randomRegion(n, p, rng);
                switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
                    case 0: mutateTriangular(genes, region, float(u01(rng)) * p.maxOpacity); break;
                    case 1: {
                        const float centre = float(u01(rng)) * p.maxOpacity;
                        mutateRandom(genes, region, std::max(0.f, centre - 0.15f), std::min(1.f, centre + 0.15f), rng);
                        break;
                    }
                    case 2: mutateRectangular(genes, region, float(u01(rng)) * p.maxOpacity); break;
                    case 3: mutateScale(genes, float(p.minScale + (p.maxScale - p.minScale) * u01(rng))); break;
                }
                if (u01(rng) < p.colourProbability) {
                    const QColor c = QColor::fromHsvF(float(u01(rng)), float(0.5 + 0.5 * u01(rng)), float(0.7 + 0.3 * u01(rng)));
                    mutateColour(genes, region, {float(c.redF()), float(c.greenF()), float(c.blueF()), 0.f});
                }
            }
        }
        TransferFunction1D child = a;
        child.setTable(genes);
        next.push_back(std::move(child));
    }
    return next;
}

namespace {

double number(const QJsonObject& o, const char* key, double fallback = 0.0) { return o.value(QLatin1String(key)).toDouble(fallback); }

QJsonArray scaledPair(const QJsonArray& a, double centreShift, double scale) {
    const double lo = a.at(0).toDouble(), hi = a.at(1).toDouble(), c = 0.5 * (lo + hi) + centreShift, h = 0.5 * (hi - lo) * scale;
    return QJsonArray{c - h, c + h};
}

// One widget, mutated: position, size, opacity, colour, turn, each with its probability.
QJsonObject mutateWidget(QJsonObject w, const WidgetEvolutionParameters& p, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
    const QString shape = w.value("shape").toString();
    const bool move = unit(rng) < p.moveProbability, size = unit(rng) < p.sizeProbability;
    const double scale = size ? std::pow(1.6, sym(rng)) : 1.0;
    if (shape == QLatin1String("rectangle")) {
        const QJsonArray v = w.value("value").toArray(), g = w.value("gradient").toArray();
        const double sv = v.at(1).toDouble() - v.at(0).toDouble(), sg = g.at(1).toDouble() - g.at(0).toDouble();
        w["value"] = scaledPair(v, move ? sym(rng) * sv / 3 : 0.0, scale);
        QJsonArray ng = scaledPair(g, move ? sym(rng) * sg / 3 : 0.0, scale);
        if (ng.at(0).toDouble() < 0 && g.at(0).toDouble() >= 0) ng = QJsonArray{0.0, ng.at(1).toDouble() - ng.at(0).toDouble()};
        w["gradient"] = ng;
    } else if (shape == QLatin1String("triangle")) {
        const double hw = number(w, "halfWidth", 1.0);
        if (move) w["value"] = number(w, "value") + sym(rng) * hw / 3;
        w["halfWidth"] = hw * scale;
        const QJsonArray g = w.value("gradient").toArray();
        const double lo = g.at(0).toDouble(), hi = g.at(1).toDouble();
        const double top = std::max(hi * (size ? std::pow(1.6, sym(rng)) : 1.0), lo + 1e-9);
        w["gradient"] = QJsonArray{lo, top};
    } else if (shape == QLatin1String("gaussian")) {
        const QJsonArray c = w.value("centre").toArray(), s = w.value("sigma").toArray();
        const double sx = s.at(0).toDouble(), sy = s.at(1).toDouble();
        if (move) w["centre"] = QJsonArray{c.at(0).toDouble() + sym(rng) * sx / 3, c.at(1).toDouble() + sym(rng) * sy / 3};
        w["sigma"] = QJsonArray{sx * scale, sy * scale};
        if (unit(rng) < p.turnProbability) w["angle"] = number(w, "angle") + 40.0 * sym(rng);
    }
    if (unit(rng) < p.opacityProbability) w["opacity"] = std::clamp(number(w, "opacity", 0.5) * std::pow(1.5, sym(rng)), 0.05, 1.0);
    if (unit(rng) < p.colourProbability) {
        const QJsonArray rgb = w.value("color").toArray();
        QColor c = QColor::fromRgbF(float(rgb.at(0).toDouble()), float(rgb.at(1).toDouble()), float(rgb.at(2).toDouble()));
        float h, sat, val;
        c.getHsvF(&h, &sat, &val);
        h = std::fmod((h < 0 ? 0.f : h) + float(0.15 * sym(rng)) + 1.f, 1.f);
        c = QColor::fromHsvF(h, sat, val);
        w["color"] = QJsonArray{c.redF(), c.greenF(), c.blueF()};
    }
    return w;
}

}  // namespace

namespace {

// A separable part ({"value": a 1D TF, "secondOpacity": [[y, opacity], ...]}, a buried gallery
// design's whole TF): the 1D TF mutated a little as "More like this" does, the curve over the
// second attribute moved along it by up to 15 % (for a buried design: how deep it starts).
QJsonObject mutateSeparable(QJsonObject separable, const WidgetEvolutionParameters& p, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
    if (auto one = TransferFunction1D::fromJson1D(separable.value("value").toObject(), nullptr)) {
        EvolutionParameters small;
        small.crossoverProbability = 0.0;
        small.maxMutations = 1;
        small.maxRegion = 0.08;
        small.minScale = 0.8f;
        small.maxScale = 1.25f;
        separable["value"] = evolve({*one}, 2, small, rng).back().toJson();
    }
    if (unit(rng) < p.moveProbability) {
        const double factor = std::pow(1.15, sym(rng));
        QJsonArray curve;
        for (const auto& point : separable.value("secondOpacity").toArray()) {
            const QJsonArray yo = point.toArray();
            curve.append(QJsonArray{std::clamp(yo.at(0).toDouble() * factor, 0.0, 1.0e9), yo.at(1).toDouble()});
        }
        separable["secondOpacity"] = curve;
    }
    return separable;
}

}  // namespace

std::vector<QJsonObject> evolveWidgets(const std::vector<QJsonObject>& parents, int size, std::mt19937_64& rng, const WidgetEvolutionParameters& p) {
    std::vector<QJsonObject> next(parents.begin(), parents.end());
    if (parents.empty()) return next;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::uniform_int_distribution<std::size_t> pick(0, parents.size() - 1);
    while (int(next.size()) < size) {
        QJsonObject child = parents[pick(rng)];
        QJsonArray widgets = child.value("widgets").toArray();
        if (parents.size() > 1 && unit(rng) < p.crossoverProbability) {
            // Each place from one parent or the other; the longer parent's extra widgets, by chance.
            const QJsonArray other = parents[pick(rng)].value("widgets").toArray();
            QJsonArray mixed;
            for (qsizetype i = 0; i < std::max(widgets.size(), other.size()); ++i) {
                const bool fromOther = unit(rng) < 0.5;
                if (fromOther && i < other.size())
                    mixed.append(other[i]);
                else if (!fromOther && i < widgets.size())
                    mixed.append(widgets[i]);
            }
            if (!mixed.isEmpty()) widgets = mixed;
        }
        QJsonArray mutated;
        for (const auto& w : widgets) mutated.append(mutateWidget(w.toObject(), p, rng));
        child["widgets"] = mutated;
        if (child.value("separable").isObject()) child["separable"] = mutateSeparable(child.value("separable").toObject(), p, rng);
        next.push_back(child);
    }
    return next;
}

}  // namespace tfd::genetic
