#include "TransferFunction2D.h"

#include "tfd/Occlusion.h"

#include "tfd/Derivatives.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace tfd::tf2d {

namespace {

float ramp(double t, float falloff) {
    if (t > 1.0) return 0.f;
    if (falloff <= 0.f) return 1.f;
    return float(std::clamp((1.0 - t) / double(falloff), 0.0, 1.0));
}

QJsonArray pair(double a, double b) { return QJsonArray{a, b}; }

bool readPair(const QJsonObject& o, const char* key, double& a, double& b) {
    const QJsonArray v = o.value(QLatin1String(key)).toArray();
    if (v.size() != 2 || !v[0].isDouble() || !v[1].isDouble()) return false;
    a = v[0].toDouble();
    b = v[1].toDouble();
    return std::isfinite(a) && std::isfinite(b);
}

}  // namespace

QString Attribute::name() const {
    switch (kind) {
        case Kind::Value: return QStringLiteral("value");
        case Kind::GradientMagnitude: return QStringLiteral("gradient-magnitude");
        case Kind::SecondDerivative: return QStringLiteral("second-derivative");
        case Kind::Field: return QStringLiteral("field:%1").arg(field);
        case Kind::Occlusion: return radius > 0 ? QStringLiteral("occlusion:%1").arg(radius) : QStringLiteral("occlusion");
    }
    return {};
}

std::optional<Attribute> Attribute::parse(const QString& name) {
    if (name == QLatin1String("value")) return Attribute{Kind::Value, 0};
    if (name == QLatin1String("gradient-magnitude") || name == QLatin1String("gradient")) return Attribute{Kind::GradientMagnitude, 0};
    if (name == QLatin1String("second-derivative") || name == QLatin1String("d2")) return Attribute{Kind::SecondDerivative, 0};
    if (name == QLatin1String("occlusion")) return Attribute{Kind::Occlusion, 0};
    if (name.startsWith(QLatin1String("occlusion:"))) {
        bool ok = false;
        const int r = name.mid(10).toInt(&ok);
        if (ok && r >= 1 && r <= 32) return Attribute{Kind::Occlusion, 0, r};
    }
    if (name.startsWith(QLatin1String("field:"))) {
        bool ok = false;
        const int k = name.mid(6).toInt(&ok);
        if (ok && k >= 0) return Attribute{Kind::Field, k};
    }
    return std::nullopt;
}

float Widget::opacityAt(double x, double y, double aspect) const {
    switch (shape) {
        case Shape::Rectangle: {
            const double hx = 0.5 * (x1 - x0), hy = 0.5 * (y1 - y0);
            if (hx <= 0 || hy <= 0) return 0.f;
            const double t = std::max(std::abs(x - 0.5 * (x0 + x1)) / hx, std::abs(y - 0.5 * (y0 + y1)) / hy);
            return colour.a * ramp(t, falloff);
        }
        case Shape::Triangle: {
            // Zero wide at y = 0, halfWidth wide at y = y1: a boundary's arch in value x gradient.
            if (y < y0 || y > y1 || y <= 0.0 || y1 <= 0.0) return 0.f;
            const double hw = halfWidth * y / y1;
            if (hw <= 0) return 0.f;
            return colour.a * ramp(std::abs(x - centreX) / hw, falloff);
        }
        case Shape::Gaussian: {
            if (sigmaX <= 0 || sigmaY <= 0 || aspect <= 0) return 0.f;
            // Turned in the plane where y is measured in units of `aspect` (the TF's, so that a turn
            // looks like one on the histogram): there the ellipse's axes are sigmaX and sigmaY / aspect.
            const double a = angleDegrees * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
            const double dx = x - centreX, dy = (y - centreY) / aspect;
            const double u = c * dx + s * dy, v = -s * dx + c * dy;
            const double d2 = (u / sigmaX) * (u / sigmaX) + (v * aspect / sigmaY) * (v * aspect / sigmaY);
            if (d2 > 9.0) return 0.f;
            return colour.a * float(std::exp(-0.5 * d2));
        }
    }
    return 0.f;
}

void Widget::bounds(double& left, double& right, double& bottom, double& top, double aspect) const {
    switch (shape) {
        case Shape::Rectangle: left = x0, right = x1, bottom = y0, top = y1; return;
        case Shape::Triangle: left = centreX - halfWidth, right = centreX + halfWidth, bottom = std::max(0.0, y0), top = y1; return;
        case Shape::Gaussian: {
            // Three sigmas of the longer axis, in any direction (the turn is in the aspect's plane).
            const double r = 3.0 * std::max(sigmaX, sigmaY / std::max(aspect, 1e-300));
            left = centreX - r, right = centreX + r, bottom = centreY - r * aspect, top = centreY + r * aspect;
            return;
        }
    }
}

Rgba compose(const std::vector<std::pair<Rgba, float>>& layers) {
    double keep = 1.0, r = 0, g = 0, b = 0, sum = 0;
    for (const auto& [colour, a] : layers) {
        if (a <= 0.f) continue;
        keep *= 1.0 - double(a);
        r += double(a) * colour.r, g += double(a) * colour.g, b += double(a) * colour.b, sum += double(a);
    }
    if (sum <= 0) return {};
    return {float(r / sum), float(g / sum), float(b / sum), float(1.0 - keep)};
}

float TransferFunction2D::Separable::secondOpacityAt(double y) const {
    if (secondOpacity.empty()) return 1.f;
    if (y <= secondOpacity.front().first) return secondOpacity.front().second;
    if (y >= secondOpacity.back().first) return secondOpacity.back().second;
    auto hi = std::upper_bound(secondOpacity.begin(), secondOpacity.end(), y, [](double v, const auto& p) { return v < p.first; });
    auto lo = hi - 1;
    const double t = (y - lo->first) / std::max(1e-300, hi->first - lo->first);
    return float(lo->second + (hi->second - lo->second) * t);
}

Rgba TransferFunction2D::evaluate(double x, double y) const {
    std::vector<std::pair<Rgba, float>> layers;
    layers.reserve(m_widgets.size() + 1);
    if (m_separable) {
        const Rgba c = m_separable->value.evaluate(x);
        layers.emplace_back(c, c.a * m_separable->secondOpacityAt(y));
    }
    for (const Widget& w : m_widgets) layers.emplace_back(w.colour, w.opacityAt(x, y, m_aspect));
    return compose(layers);
}

QString TransferFunction2D::derivedKey(const Attribute& a) const {
    if (a.kind == Attribute::Kind::GradientMagnitude) return derived::gradientMagnitudeKey(m_field, m_kernel);
    if (a.kind == Attribute::Kind::SecondDerivative) return derived::secondDerivativeKey(m_field, m_kernel);
    if (a.kind == Attribute::Kind::Occlusion) return a.radius > 0 ? derived::occlusionKey(m_field, a.radius) : derived::occlusionKey(m_field);
    return {};
}

double TransferFunction2D::unitScale(const Attribute& a, const Volume& volume) {
    const auto& s = volume.spacing();
    const double voxel = std::min({s[0], s[1], s[2]});
    if (a.kind == Attribute::Kind::GradientMagnitude) return 1.0 / voxel;
    if (a.kind == Attribute::Kind::SecondDerivative) return 1.0 / (voxel * voxel);
    return 1.0;
}

std::optional<ValueRange> TransferFunction2D::rangeOf(const Attribute& a, const Volume& volume, const DerivedData* derived) const {
    if (a.kind == Attribute::Kind::Value || a.kind == Attribute::Kind::Field) {
        const int f = a.kind == Attribute::Kind::Value ? m_field : a.field;
        if (f >= volume.fieldCount()) return std::nullopt;
        return volume.field(f).range();
    }
    const auto field = derived ? derived->find<DerivedField>(derivedKey(a)) : nullptr;
    if (!field) return std::nullopt;
    const double scale = unitScale(a, volume);
    const ValueRange raw = field->range(0);
    if (a.kind == Attribute::Kind::Occlusion) return ValueRange{0.0, 1.0};
    if (a.kind == Attribute::Kind::GradientMagnitude) return ValueRange{0.0, std::max(1e-9, raw.max * scale)};
    const double m = std::max({std::abs(raw.min), std::abs(raw.max), 1e-9}) * scale;
    return ValueRange{-m, m};
}

Classification TransferFunction2D::classify(const ClassifyContext& context) const {
    const Volume& volume = context.volume;
    if (m_field >= volume.fieldCount()) return Classification::refused(tr("it reads field %1, which the volume does not have.").arg(m_field));
    Table2D t;
    t.width = m_width;
    t.height = m_height;
    std::optional<ValueRange> ranges[2];
    const Attribute* attrs[2] = {&m_x, &m_y};
    TableAxis* axes[2] = {&t.x, &t.y};
    for (int k = 0; k < 2; ++k) {
        const Attribute& a = *attrs[k];
        ranges[k] = rangeOf(a, volume, context.derived);
        if (!ranges[k]) {
            if (a.kind == Attribute::Kind::Field)
                return Classification::refused(tr("it reads field %1, which the volume does not have.").arg(a.field));
            if (a.kind == Attribute::Kind::Occlusion)
                return Classification::refused(a.radius > 0
                                                   ? tr("the occlusion of field %1 at radius %2 is not computed yet.").arg(m_field).arg(a.radius)
                                                   : tr("the occlusion of field %1 is not computed yet.").arg(m_field));
            return Classification::refused(tr("the %1 of field %2 (kernel %3 voxels) is not computed yet.")
                                               .arg(a.kind == Attribute::Kind::GradientMagnitude ? tr("gradient magnitude") : tr("second derivative"))
                                               .arg(m_field)
                                               .arg(m_kernel));
        }
        TableAxis& axis = *axes[k];
        axis.label = a.name();
        if (a.isDerived()) {
            axis.derived = context.derived->find<DerivedField>(derivedKey(a));
            const double scale = unitScale(a, volume);
            axis.range = {ranges[k]->min / scale, ranges[k]->max / scale};  // the derived field's units
        } else {
            axis.field = a.kind == Attribute::Kind::Value ? m_field : a.field;
            axis.range = *ranges[k];
        }
    }
    // The table at entry centres, in the TF's units.
    t.table.resize(std::size_t(t.width) * std::size_t(t.height));
    for (int j = 0; j < t.height; ++j) {
        const double y = ranges[1]->min + (j + 0.5) * ranges[1]->span() / t.height;
        for (int i = 0; i < t.width; ++i) {
            const double x = ranges[0]->min + (i + 0.5) * ranges[0]->span() / t.width;
            t.table[std::size_t(j) * std::size_t(t.width) + std::size_t(i)] = evaluate(x, y);
        }
    }
    return t;
}

void TransferFunction2D::prepare(const PrepareContext& context) const {
    if (!context.volume || !context.derived || m_field >= context.volume->fieldCount()) return;
    const bool second = m_x.kind == Attribute::Kind::SecondDerivative || m_y.kind == Attribute::Kind::SecondDerivative;
    const bool gradient = m_x.kind == Attribute::Kind::GradientMagnitude || m_y.kind == Attribute::Kind::GradientMagnitude;
    if (gradient || second) derived::derivatives(context.derived, context.volume, m_field, m_kernel, second, context.control);
    for (const Attribute* a : {&m_x, &m_y})
        if (a->kind == Attribute::Kind::Occlusion) occlusionOf(*a, m_field, context.derived, context.volume, context.control);
}

std::shared_ptr<const DerivedField> occlusionOf(const Attribute& a, int field, DerivedData* store, const std::shared_ptr<const Volume>& volume,
                                                const JobControl* control) {
    // Preparation hands a read-only control (cancel only): the field reports no progress then.
    auto* c = const_cast<JobControl*>(control);
    return a.radius > 0 ? derived::occlusionAtRadius(store, volume, field, a.radius, c) : derived::anyOcclusion(store, volume, field, c);
}

bool TransferFunction2D::equals(const TransferFunction& other) const {
    const auto* o = dynamic_cast<const TransferFunction2D*>(&other);
    return o && o->m_field == m_field && o->m_x == m_x && o->m_y == m_y && o->m_kernel == m_kernel && o->m_width == m_width &&
           o->m_height == m_height && o->m_aspect == m_aspect && o->m_widgets == m_widgets && o->m_separable == m_separable;
}

QJsonObject TransferFunction2D::toJson() const {
    QJsonArray widgets;
    for (const Widget& w : m_widgets) {
        QJsonObject o{{"color", QJsonArray{w.colour.r, w.colour.g, w.colour.b}}, {"opacity", w.colour.a}};
        switch (w.shape) {
            case Widget::Shape::Rectangle:
                o.insert("shape", "rectangle");
                o.insert("value", pair(w.x0, w.x1));
                o.insert("gradient", pair(w.y0, w.y1));
                o.insert("falloff", w.falloff);
                break;
            case Widget::Shape::Triangle:
                o.insert("shape", "triangle");
                o.insert("value", w.centreX);
                o.insert("halfWidth", w.halfWidth);
                o.insert("gradient", pair(w.y0, w.y1));
                o.insert("falloff", w.falloff);
                break;
            case Widget::Shape::Gaussian:
                o.insert("shape", "gaussian");
                o.insert("centre", pair(w.centreX, w.centreY));
                o.insert("sigma", pair(w.sigmaX, w.sigmaY));
                o.insert("angle", w.angleDegrees);
                break;
        }
        widgets.append(o);
    }
    QJsonObject json{{"kind", kindName()}, {"attributes", QJsonArray{m_x.name(), m_y.name()}}, {"field", m_field},
                     {"kernel", m_kernel}, {"resolution", QJsonArray{m_width, m_height}},      {"aspect", m_aspect},
                     {"widgets", widgets}};
    if (m_separable) {
        QJsonArray second;
        for (const auto& [y, a] : m_separable->secondOpacity) second.append(QJsonArray{y, a});
        json.insert("separable", QJsonObject{{"value", m_separable->value.toJson()}, {"secondOpacity", second}});
    }
    return json;
}

std::unique_ptr<TransferFunction2D> TransferFunction2D::fromJson2D(const QJsonObject& json, QString* error) {
    auto fail = [&](const QString& why) -> std::unique_ptr<TransferFunction2D> {
        if (error) *error = why;
        return nullptr;
    };
    auto tf = std::make_unique<TransferFunction2D>();
    if (json.contains("attributes")) {
        const QJsonArray a = json.value("attributes").toArray();
        const auto x = Attribute::parse(a.at(0).toString()), y = Attribute::parse(a.at(1).toString());
        if (a.size() != 2 || !x || !y) return fail(tr("A 2D TF's \"attributes\" are two of value, gradient-magnitude, second-derivative, field:K."));
        tf->m_x = *x;
        tf->m_y = *y;
    }
    tf->m_field = std::max(0, json.value("field").toInt(0));
    tf->m_kernel = std::clamp(json.value("kernel").toDouble(kDefaultKernel), 0.0, 8.0);
    tf->m_aspect = json.value("aspect").toDouble(1.0);
    if (!(tf->m_aspect > 0) || !std::isfinite(tf->m_aspect)) return fail(tr("A 2D TF's \"aspect\" must be a positive number."));
    const QJsonArray res = json.value("resolution").toArray();
    tf->m_width = std::clamp(res.at(0).toInt(kDefaultWidth), 2, 1024);
    tf->m_height = std::clamp(res.at(1).toInt(kDefaultHeight), 2, 1024);
    const QJsonArray widgets = json.value("widgets").toArray();
    for (qsizetype i = 0; i < widgets.size(); ++i) {
        // Numbered from 1 in messages, as a user counts them in the file.
        const qsizetype n = i + 1;
        if (!widgets[i].isObject()) return fail(tr("Widget %1 is not a JSON object.").arg(n));
        const QJsonObject o = widgets[i].toObject();
        Widget w;
        const QString shape = o.value("shape").toString();
        if (shape != QLatin1String("rectangle") && shape != QLatin1String("triangle") && shape != QLatin1String("gaussian"))
            return fail(tr("Widget %1 has the unknown shape \"%2\" (rectangle, triangle or gaussian).").arg(n).arg(shape));
        // Colour: white when absent; three numbers from 0 to 1 when given.
        const QJsonValue colour = o.contains("color") ? o.value("color") : o.value("colour");
        const QJsonArray c = colour.isUndefined() ? QJsonArray{1.0, 1.0, 1.0} : colour.toArray();
        if (c.size() != 3 || !c[0].isDouble() || !c[1].isDouble() || !c[2].isDouble())
            return fail(tr("Widget %1 needs \"color\": [r, g, b] from 0 to 1.").arg(n));
        w.colour = {float(std::clamp(c[0].toDouble(), 0.0, 1.0)), float(std::clamp(c[1].toDouble(), 0.0, 1.0)),
                    float(std::clamp(c[2].toDouble(), 0.0, 1.0)), float(std::clamp(o.value("opacity").toDouble(-1), -1.0, 1.0))};
        if (w.colour.a < 0.f) return fail(tr("Widget %1 needs an \"opacity\" from 0 to 1.").arg(n));
        w.falloff = float(std::clamp(o.value("falloff").toDouble(0.0), 0.0, 1.0));
        bool ok = true;
        if (shape == QLatin1String("rectangle")) {
            w.shape = Widget::Shape::Rectangle;
            ok = readPair(o, "value", w.x0, w.x1) && readPair(o, "gradient", w.y0, w.y1) && w.x1 > w.x0 && w.y1 > w.y0;
        } else if (shape == QLatin1String("triangle")) {
            w.shape = Widget::Shape::Triangle;
            w.centreX = o.value("value").toDouble(std::nan(""));
            w.halfWidth = o.value("halfWidth").toDouble(-1);
            ok = std::isfinite(w.centreX) && w.halfWidth > 0 && readPair(o, "gradient", w.y0, w.y1) && w.y1 > w.y0 && w.y1 > 0;
        } else {
            w.shape = Widget::Shape::Gaussian;
            w.angleDegrees = o.value("angle").toDouble(0.0);
            ok = readPair(o, "centre", w.centreX, w.centreY) && readPair(o, "sigma", w.sigmaX, w.sigmaY) && w.sigmaX > 0 && w.sigmaY > 0 &&
                 std::isfinite(w.angleDegrees);
        }
        if (!ok) return fail(tr("Widget %1 (%2) has missing or invalid extents.").arg(n).arg(shape));
        tf->m_widgets.push_back(w);
    }
    if (json.contains("separable")) {
        const QJsonObject s = json.value("separable").toObject();
        QString why;
        auto value = TransferFunction1D::fromJson1D(s.value("value").toObject(), &why);
        if (!value) return fail(tr("The separable part: %1").arg(why));
        Separable sep{*value, {}};
        for (const auto& p : s.value("secondOpacity").toArray()) {
            const QJsonArray a = p.toArray();
            if (a.size() != 2) return fail(tr("The separable part's \"secondOpacity\" holds pairs [value, opacity]."));
            sep.secondOpacity.emplace_back(a[0].toDouble(), float(std::clamp(a[1].toDouble(), 0.0, 1.0)));
        }
        std::sort(sep.secondOpacity.begin(), sep.secondOpacity.end());
        tf->m_separable = std::move(sep);
    }
    return tf;
}

void registerKind() {
    TransferFunction::registerKind(TransferFunction2D::kindName(), [](const QJsonObject& json, QString* error) {
        return std::unique_ptr<TransferFunction>(TransferFunction2D::fromJson2D(json, error));
    });
}

}  // namespace tfd::tf2d
