#include "LabelMapTransferFunction.h"

#include <QCryptographicHash>
#include <QJsonArray>

#include <algorithm>

namespace tfd::labels {

void registerLabelMapKind() {
    TransferFunction::registerKind(LabelMapTransferFunction::kindName(),
                                   [](const QJsonObject& json, QString* error) -> std::unique_ptr<TransferFunction> {
                                       return LabelMapTransferFunction::fromJsonLabels(json, error);
                                   });
}

bool LabelStyle::operator==(const LabelStyle& o) const {
    const bool sameTf = tf.has_value() == o.tf.has_value() && (!tf || tf->equals(*o.tf));
    return value == o.value && name == o.name && colour == o.colour && opacity == o.opacity && visible == o.visible && sameTf;
}

LabelMapTransferFunction::LabelMapTransferFunction(std::vector<LabelStyle> styles, int field)
    : m_styles(std::move(styles)), m_field(std::max(field, 0)) {}

LabelMapTransferFunction LabelMapTransferFunction::forSegments(const std::vector<Segment>& segments) {
    std::vector<LabelStyle> styles;
    for (const Segment& s : segments) styles.push_back({s.value, s.name, s.colour, 1.0, true, std::nullopt});
    return LabelMapTransferFunction(std::move(styles));
}

std::unique_ptr<TransferFunction> LabelMapTransferFunction::clone() const { return std::make_unique<LabelMapTransferFunction>(*this); }

QJsonObject LabelMapTransferFunction::toJson() const {
    QJsonArray list;
    for (const LabelStyle& s : m_styles) {
        QJsonObject o{{"value", s.value}, {"name", s.name}, {"colour", s.colour.name()}, {"opacity", s.opacity}, {"visible", s.visible}};
        if (s.tf) o.insert("tf", s.tf->toJson());
        list.append(o);
    }
    return {{"kind", kindName()}, {"field", m_field}, {"labels", list}};
}

bool LabelMapTransferFunction::equals(const TransferFunction& other) const {
    const auto* o = dynamic_cast<const LabelMapTransferFunction*>(&other);
    return o && o->m_field == m_field && o->m_styles == m_styles;
}

std::vector<std::uint8_t> LabelMapTransferFunction::rowOfValue() const {
    // A label's row is its place in the list, visible or not, so a surface made for other
    // visible labels still colours every label right while this one's is computed.
    std::vector<std::uint8_t> rows(65536, 0);
    for (std::size_t i = 0; i < m_styles.size() && i + 1 < std::size_t(kMaxRows); ++i) {
        const LabelStyle& s = m_styles[i];
        if (s.visible && s.value > 0 && s.value <= 65535 && !rows[std::size_t(s.value)]) rows[std::size_t(s.value)] = std::uint8_t(i + 1);
    }
    return rows;
}

QString LabelMapTransferFunction::surfaceKey(const DerivedField& labels) const {
    // The label map's identity (its voxels' hash, made once when it was opened) and the visible set.
    QStringList visible;
    for (const LabelStyle& s : m_styles)
        if (s.visible) visible << QString::number(s.value);
    const QByteArray digest = QCryptographicHash::hash(visible.join(QLatin1Char(',')).toUtf8(), QCryptographicHash::Sha1).toHex().left(16);
    return QStringLiteral("label-surface:%1:%2").arg(labels.meta.value(QStringLiteral("id")).toString(), QString::fromLatin1(digest));
}

std::vector<Rgba> LabelMapTransferFunction::rowOf(const LabelStyle& style, const ValueRange& range) const {
    std::vector<Rgba> row(kEntries);
    const float opacity = float(std::clamp(style.opacity, 0.0, 1.0));
    for (int e = 0; e < kEntries; ++e) {
        if (style.tf) {
            const double value = range.min + (double(e) + 0.5) / double(kEntries) * range.span();
            Rgba c = style.tf->evaluate(value);
            c.a *= opacity;
            row[std::size_t(e)] = c;
        } else {
            row[std::size_t(e)] = {float(style.colour.redF()), float(style.colour.greenF()), float(style.colour.blueF()), opacity};
        }
    }
    return row;
}

Classification LabelMapTransferFunction::classify(const ClassifyContext& context) const {
    const auto labels = context.derived ? context.derived->find<DerivedField>(kLabelMapKey) : nullptr;
    if (!labels) return Classification::refused(tr("no label map is open (Labels panel: Open label map)"));
    if (m_field >= context.volume.fieldCount()) return Classification::refused(tr("the volume has no field %1").arg(m_field));
    auto surface = context.derived->find<LabelSurface>(surfaceKey(*labels));
    if (!surface) {
        // While this TF's surface is computed, the one of other visible labels over the same map:
        // hidden labels go at once (their rows are transparent), shown ones come with the surface.
        const QString prefix = QStringLiteral("label-surface:%1:").arg(labels->meta.value(QStringLiteral("id")).toString());
        for (const QString& key : context.derived->keys())
            if (!surface && key.startsWith(prefix)) surface = context.derived->find<LabelSurface>(key);
    }
    if (!surface) return Classification::refused(tr("the label surface is not computed yet"));
    LabelMap map;
    map.surface = surface;
    map.axis.field = m_field;
    map.axis.range = context.volume.field(m_field).range();
    map.entries = kEntries;
    map.rows.assign(std::size_t(kMaxRows) * std::size_t(kEntries), Rgba{});
    const std::vector<std::uint8_t> rows = rowOfValue();
    for (const LabelStyle& s : m_styles) {
        if (!s.visible || s.value <= 0 || s.value > 65535) continue;
        const int r = rows[std::size_t(s.value)];
        if (!r) continue;
        const std::vector<Rgba> row = rowOf(s, map.axis.range);
        std::copy(row.begin(), row.end(), map.rows.begin() + std::ptrdiff_t(r) * kEntries);
    }
    return map;
}

void LabelMapTransferFunction::prepare(const PrepareContext& context) const {
    if (!context.volume || !context.derived) return;
    const auto labels = context.derived->find<DerivedField>(kLabelMapKey);
    if (!labels || labels->dimensions() != context.volume->dimensions()) return;
    const QString key = surfaceKey(*labels);
    const auto rows = rowOfValue();
    context.derived->obtain<LabelSurface>(context.volume, key, std::function<std::shared_ptr<const LabelSurface>()>([&] {
                                              return LabelSurface::build(*labels, context.volume->spacing(), rows, context.control);
                                          }));
    // One surface at a time (6 bytes a voxel): the ones of other visible sets go.
    for (const QString& other : context.derived->keys())
        if (other.startsWith(QLatin1String("label-surface:")) && other != key) context.derived->remove(other);
}

std::unique_ptr<LabelMapTransferFunction> LabelMapTransferFunction::fromJsonLabels(const QJsonObject& json, QString* error) {
    std::vector<LabelStyle> styles;
    for (const auto& v : json.value("labels").toArray()) {
        const QJsonObject o = v.toObject();
        LabelStyle s;
        s.value = o.value("value").toInt(-1);
        if (s.value < 1 || s.value > 65535) {
            if (error) *error = tr("A label-map TF's label has the value %1: labels are 1 to 65535.").arg(o.value("value").toVariant().toString());
            return nullptr;
        }
        s.name = o.value("name").toString(tr("Label %1").arg(s.value));
        s.colour = QColor(o.value("colour").toString());
        if (!s.colour.isValid()) {
            if (error) *error = tr("Label %1's colour \"%2\" is not a colour.").arg(s.value).arg(o.value("colour").toString());
            return nullptr;
        }
        s.opacity = std::clamp(o.value("opacity").toDouble(1.0), 0.0, 1.0);
        s.visible = o.value("visible").toBool(true);
        if (o.contains("tf")) {
            QString why;
            auto tf = TransferFunction1D::fromJson1D(o.value("tf").toObject(), &why);
            if (!tf) {
                if (error) *error = tr("Label %1's TF: %2").arg(s.value).arg(why);
                return nullptr;
            }
            s.tf = std::move(*tf);
        }
        styles.push_back(std::move(s));
    }
    return std::make_unique<LabelMapTransferFunction>(std::move(styles), json.value("field").toInt(0));
}

}  // namespace tfd::labels
