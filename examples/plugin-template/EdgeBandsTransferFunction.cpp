#include "EdgeBandsTransferFunction.h"

#include <tfd/Derivatives.h>

#include <QJsonArray>

#include <algorithm>

namespace example {

EdgeBandsTransferFunction::EdgeBandsTransferFunction(BandsTransferFunction bands, EdgeRamp edge) : m_bands(std::move(bands)), m_edge(edge) {
    m_edge.from = std::clamp(m_edge.from, 0.0, 1.0);
    m_edge.to = std::clamp(m_edge.to, m_edge.from, 1.0);
}

QJsonObject EdgeBandsTransferFunction::toJson() const {
    QJsonObject json = m_bands.toJson();
    json["kind"] = kindName();
    json["edge"] = QJsonArray{m_edge.from, m_edge.to};
    return json;
}

std::unique_ptr<EdgeBandsTransferFunction> EdgeBandsTransferFunction::fromJsonEdgeBands(const QJsonObject& json, QString* error) {
    QJsonObject plain = json;
    plain["kind"] = BandsTransferFunction::kindName();
    auto bands = BandsTransferFunction::fromJsonBands(plain, error);
    if (!bands) return nullptr;
    const QJsonArray edge = json.value("edge").toArray();
    if (edge.size() != 2 || !(edge[0].toDouble(-1) >= 0) || !(edge[1].toDouble(-1) >= edge[0].toDouble()) || edge[1].toDouble() > 1) {
        if (error) *error = tr("An edge-bands TF needs \"edge\": [from, to] with 0 <= from <= to <= 1.");
        return nullptr;
    }
    return std::make_unique<EdgeBandsTransferFunction>(*bands, EdgeRamp{edge[0].toDouble(), edge[1].toDouble()});
}

bool EdgeBandsTransferFunction::equals(const tfd::TransferFunction& other) const {
    const auto* o = dynamic_cast<const EdgeBandsTransferFunction*>(&other);
    return o && o->m_bands.equals(m_bands) && o->m_edge == m_edge;
}

tfd::Rgba EdgeBandsTransferFunction::evaluate(double value, double gradientFraction) const {
    tfd::Rgba c = m_bands.evaluate(value);
    const double span = m_edge.to - m_edge.from;
    const double t = span > 0 ? std::clamp((gradientFraction - m_edge.from) / span, 0.0, 1.0) : (gradientFraction >= m_edge.to ? 1.0 : 0.0);
    c.a *= float(t * t * (3.0 - 2.0 * t));  // smoothstep: no visible step at either end
    return c;
}

void EdgeBandsTransferFunction::prepare(const tfd::PrepareContext& context) const {
    // Once per volume: the store keeps it, and a second caller waits for the first.
    if (context.volume) tfd::derived::derivatives(context.derived, context.volume, 0, kKernel, false, context.control);
}

tfd::Classification EdgeBandsTransferFunction::classify(const tfd::ClassifyContext& context) const {
    const auto gradient = context.derived ? context.derived->find<tfd::DerivedField>(tfd::derived::gradientMagnitudeKey(0, kKernel)) : nullptr;
    if (!gradient) return tfd::Classification::refused(tr("the gradient magnitude of the primary field is not computed yet."));
    const double largest = std::max(1e-12, gradient->range(0).max);
    tfd::Table2D t;
    t.width = kValueBins;
    t.height = kGradientBins;
    t.x.field = 0;
    t.x.range = m_bands.range();
    t.y.derived = gradient;
    t.y.range = {0.0, largest};
    t.y.label = tr("gradient magnitude");
    t.table.resize(std::size_t(t.width) * std::size_t(t.height));
    for (int j = 0; j < t.height; ++j)
        for (int i = 0; i < t.width; ++i)
            t.table[std::size_t(j) * std::size_t(t.width) + std::size_t(i)] = evaluate(t.x.range.min + (i + 0.5) * t.x.range.span() / t.width,
                                                                                       (j + 0.5) / t.height);
    return t;
}

}  // namespace example
