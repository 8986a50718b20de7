#include "BandsTransferFunction.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace example {

BandsTransferFunction::BandsTransferFunction(tfd::ValueRange range, std::vector<Band> bands) : m_range(range), m_bands(std::move(bands)) {
    if (!(m_range.span() > 0)) m_range.max = m_range.min + 1.0;
}

QJsonObject BandsTransferFunction::toJson() const {
    QJsonArray bands;
    for (const Band& b : m_bands)
        bands.append(QJsonObject{{"centre", b.centre}, {"width", b.width}, {"colour", b.colour.name()}, {"opacity", b.opacity}});
    return {{"kind", kindName()}, {"range", QJsonArray{m_range.min, m_range.max}}, {"bands", bands}};
}

std::unique_ptr<BandsTransferFunction> BandsTransferFunction::fromJsonBands(const QJsonObject& json, QString* error) {
    auto fail = [&](const QString& why) -> std::unique_ptr<BandsTransferFunction> {
        if (error) *error = why;
        return nullptr;
    };
    const QJsonArray range = json.value("range").toArray();
    if (range.size() != 2 || !(range[1].toDouble() > range[0].toDouble())) return fail(tr("A bands TF needs a range [min, max] with min < max."));
    std::vector<Band> bands;
    for (const auto& v : json.value("bands").toArray()) {
        const QJsonObject o = v.toObject();
        Band b{o.value("centre").toDouble(), o.value("width").toDouble(), QColor(o.value("colour").toString()), float(o.value("opacity").toDouble())};
        if (!(b.width > 0) || !b.colour.isValid() || !(b.opacity >= 0.f && b.opacity <= 1.f))
            return fail(tr("Band %1 needs a positive width, a colour and an opacity from 0 to 1.").arg(bands.size()));
        bands.push_back(b);
    }
    return std::make_unique<BandsTransferFunction>(tfd::ValueRange{range[0].toDouble(), range[1].toDouble()}, std::move(bands));
}

bool BandsTransferFunction::equals(const tfd::TransferFunction& other) const {
    const auto* o = dynamic_cast<const BandsTransferFunction*>(&other);
    return o && o->m_range == m_range && o->m_bands == m_bands;
}

tfd::Rgba BandsTransferFunction::evaluate(double value) const {
    tfd::Rgba best;
    for (const Band& b : m_bands) {
        const float a = b.opacity * float(std::max(0.0, 1.0 - std::abs(value - b.centre) / (0.5 * b.width)));
        if (a > best.a) best = {float(b.colour.redF()), float(b.colour.greenF()), float(b.colour.blueF()), a};
    }
    return best;
}

std::vector<tfd::Rgba> BandsTransferFunction::table() const {
    std::vector<tfd::Rgba> t(kTableSize);
    for (int i = 0; i < kTableSize; ++i) t[std::size_t(i)] = evaluate(m_range.min + (i + 0.5) * m_range.span() / kTableSize);
    return t;
}

tfd::Classification BandsTransferFunction::classify(const tfd::ClassifyContext&) const {
    tfd::Table1D t;
    t.table = table();
    t.axis.field = 0;  // the primary field
    t.axis.range = m_range;
    return t;
}

}  // namespace example
