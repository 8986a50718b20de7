#include "tfd/TransferFunction1D.h"
#include "tfd/Presets.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace tfd {

namespace {

float clamp01(double v) { return std::isfinite(v) ? float(std::clamp(v, 0.0, 1.0)) : 0.f; }

Rgba clamped(const Rgba& c) { return {clamp01(c.r), clamp01(c.g), clamp01(c.b), clamp01(c.a)}; }

Rgba lerp(const Rgba& a, const Rgba& b, float t) {
    return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t, a.a + (b.a - a.a) * t};
}

}  // namespace

TransferFunction1D::TransferFunction1D(ValueRange range, int tableSize)
    : m_range(range), m_tableSize(std::clamp(tableSize, kMinTableSize, kMaxTableSize)) {
    setRange(range);
}

TransferFunction1D TransferFunction1D::defaultFor(const ScalarField& field, const QString& modality, int tableSize) {
    return TfPreset::defaultFor(field, modality).apply(field, tableSize);
}

std::unique_ptr<TransferFunction> TransferFunction1D::clone() const { return std::make_unique<TransferFunction1D>(*this); }

QJsonObject TransferFunction1D::toJson() const {
    QJsonArray pts;
    for (const auto& p : m_points) pts.append(QJsonArray{p.value, double(p.colour.r), double(p.colour.g), double(p.colour.b), double(p.colour.a)});
    QJsonObject json{{QStringLiteral("kind"), kindName()},
                     {QStringLiteral("range"), QJsonArray{m_range.min, m_range.max}},
                     {QStringLiteral("tableSize"), m_tableSize},
                     {QStringLiteral("points"), pts}};
    if (m_field != 0) json.insert(QStringLiteral("field"), m_field);  // TFs of the primary field stay as they were
    return json;
}

std::unique_ptr<TransferFunction1D> TransferFunction1D::fromJson1D(const QJsonObject& json, QString* error) {
    auto fail = [&](const QString& why) -> std::unique_ptr<TransferFunction1D> {
        if (error) *error = why;
        return nullptr;
    };
    if (json.value(QStringLiteral("kind")).toString() != kindName())
        return fail(tr("Not a 1D transfer function (kind \"%1\").").arg(json.value(QStringLiteral("kind")).toString()));
    const QJsonArray range = json.value(QStringLiteral("range")).toArray();
    if (range.size() != 2 || !range[0].isDouble() || !range[1].isDouble()) return fail(tr("The transfer function's \"range\" must be two numbers."));
    const double lo = range[0].toDouble(), hi = range[1].toDouble();
    if (!std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return fail(tr("The transfer function's range [%1, %2] is not valid.").arg(lo).arg(hi));
    const int size = json.value(QStringLiteral("tableSize")).toInt(kDefaultTableSize);
    if (size < kMinTableSize || size > kMaxTableSize)
        return fail(tr("The table size %1 is outside [%2, %3].").arg(size).arg(kMinTableSize).arg(kMaxTableSize));
    std::vector<ControlPoint> points;
    const QJsonArray pts = json.value(QStringLiteral("points")).toArray();
    for (qsizetype i = 0; i < pts.size(); ++i) {
        const QJsonArray p = pts[i].toArray();
        if (p.size() != 5) return fail(tr("Control point %1 must be [value, r, g, b, a].").arg(i));
        for (const auto& c : p)
            if (!c.isDouble()) return fail(tr("Control point %1 holds a value that is not a number.").arg(i));
        points.push_back({p[0].toDouble(), {float(p[1].toDouble()), float(p[2].toDouble()), float(p[3].toDouble()), float(p[4].toDouble())}});
    }
    auto tf = std::make_unique<TransferFunction1D>(ValueRange{lo, hi}, size);
    tf->setPoints(std::move(points));
    tf->setField(json.value(QStringLiteral("field")).toInt(0));
    return tf;
}

Classification TransferFunction1D::classify(const ClassifyContext&) const {
    Table1D t;
    t.table = table();
    t.axis.field = m_field;
    t.axis.range = m_range;
    return t;
}

std::unique_ptr<TransferFunction1D> TransferFunction1D::toOneDimensional(const ClassifyContext*) const {
    return std::make_unique<TransferFunction1D>(*this);
}

std::unique_ptr<TransferFunction1D> TransferFunction1D::fromTable(const Table1D& t) {
    auto tf = std::make_unique<TransferFunction1D>(t.axis.range, int(t.table.size()));
    tf->setField(t.axis.field);
    tf->setTable(t.table);  // one point per entry, at its bin centre
    return tf;
}

bool TransferFunction1D::equals(const TransferFunction& other) const {
    const auto* o = dynamic_cast<const TransferFunction1D*>(&other);
    return o && o->m_range == m_range && o->m_field == m_field && o->m_tableSize == m_tableSize && o->m_points == m_points;
}

void TransferFunction1D::setRange(ValueRange range) {
    if (!std::isfinite(range.min) || !std::isfinite(range.max)) range = {0.0, 1.0};
    if (range.max < range.min) std::swap(range.min, range.max);
    // A constant field still needs a non-empty domain for the table.
    if (range.max == range.min) range.max = range.min + 1.0;
    m_range = range;
    m_table.clear();
}

void TransferFunction1D::setTableSize(int size) {
    m_tableSize = std::clamp(size, kMinTableSize, kMaxTableSize);
    m_table.clear();
}

void TransferFunction1D::setPoints(std::vector<ControlPoint> points) {
    std::erase_if(points, [](const ControlPoint& p) { return !std::isfinite(p.value); });
    for (auto& p : points) p.colour = clamped(p.colour);
    std::stable_sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
    m_points = std::move(points);
    m_table.clear();
}

int TransferFunction1D::addPoint(ControlPoint point) {
    if (!std::isfinite(point.value)) return -1;
    point.colour = clamped(point.colour);
    auto it = std::upper_bound(m_points.begin(), m_points.end(), point.value, [](double v, const ControlPoint& p) { return v < p.value; });
    it = m_points.insert(it, point);
    m_table.clear();
    return int(it - m_points.begin());
}

int TransferFunction1D::movePoint(int index, ControlPoint point) {
    if (index < 0 || index >= int(m_points.size())) return -1;
    m_points.erase(m_points.begin() + index);
    return addPoint(point);
}

void TransferFunction1D::removePoint(int index) {
    if (index < 0 || index >= int(m_points.size())) return;
    m_points.erase(m_points.begin() + index);
    m_table.clear();
}

Rgba TransferFunction1D::evaluate(double value) const {
    if (m_points.empty()) return {};
    if (!(value > m_points.front().value)) return m_points.front().colour;
    if (!(value < m_points.back().value)) return m_points.back().colour;
    auto hi = std::upper_bound(m_points.begin(), m_points.end(), value, [](double v, const ControlPoint& p) { return v < p.value; });
    auto lo = hi - 1;
    const double w = hi->value - lo->value;
    const float t = w > 0.0 ? float((value - lo->value) / w) : 1.f;
    return lerp(lo->colour, hi->colour, t);
}

double TransferFunction1D::binCentre(int bin) const { return m_range.min + (bin + 0.5) * m_range.span() / m_tableSize; }

int TransferFunction1D::binOf(double value) const {
    if (!std::isfinite(value)) return 0;
    const double t = (value - m_range.min) / m_range.span();
    return std::clamp(int(std::floor(t * m_tableSize)), 0, m_tableSize - 1);
}

const std::vector<Rgba>& TransferFunction1D::table() const {
    if (int(m_table.size()) != m_tableSize) {
        m_table.resize(std::size_t(m_tableSize));
        for (int i = 0; i < m_tableSize; ++i) m_table[std::size_t(i)] = evaluate(binCentre(i));
    }
    return m_table;
}

void TransferFunction1D::setTable(const std::vector<Rgba>& table) {
    if (table.size() < std::size_t(kMinTableSize) || table.size() > std::size_t(kMaxTableSize)) return;
    m_tableSize = int(table.size());
    std::vector<ControlPoint> points;
    points.reserve(table.size());
    for (int i = 0; i < m_tableSize; ++i) points.push_back({binCentre(i), clamped(table[std::size_t(i)])});
    m_points = std::move(points);
    m_table.clear();
}

}  // namespace tfd
