#include "tfd/SlicerVolumeProperty.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QList>
#include <QTextStream>

#include <algorithm>
#include <array>
#include <cmath>

namespace tfd {

namespace {

QString fmt(double v) { return QString::number(v, 'g', 10); }

// Slicer keeps colour and opacity as separate curves.
struct Curves {
    std::vector<std::pair<double, std::array<float, 3>>> colour;
    std::vector<std::pair<double, float>> opacity;
};

template <class T, class F>
auto interpolate(const std::vector<std::pair<double, T>>& pts, double v, F lerp) {
    if (v <= pts.front().first) return pts.front().second;
    if (v >= pts.back().first) return pts.back().second;
    auto hi = std::upper_bound(pts.begin(), pts.end(), v, [](double x, const auto& p) { return x < p.first; });
    auto lo = hi - 1;
    const double t = hi->first > lo->first ? (v - lo->first) / (hi->first - lo->first) : 1.0;
    return lerp(lo->second, hi->second, float(t));
}

// Merges the curves into RGBA points at the union of their positions.
std::vector<ControlPoint> merge(Curves c) {
    auto byX = [](const auto& a, const auto& b) { return a.first < b.first; };
    std::stable_sort(c.colour.begin(), c.colour.end(), byX);
    std::stable_sort(c.opacity.begin(), c.opacity.end(), byX);
    if (c.colour.empty()) c.colour.push_back({0.0, {1.f, 1.f, 1.f}});
    if (c.opacity.empty()) c.opacity.push_back({0.0, 1.f});
    std::vector<double> xs;
    for (const auto& p : c.colour) xs.push_back(p.first);
    for (const auto& p : c.opacity) xs.push_back(p.first);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    std::vector<ControlPoint> out;
    for (double x : xs) {
        const auto rgb = interpolate(c.colour, x, [](const std::array<float, 3>& a, const std::array<float, 3>& b, float t) {
            return std::array<float, 3>{a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
        });
        const float alpha = interpolate(c.opacity, x, [](float a, float b, float t) { return a + (b - a) * t; });
        out.push_back({x, {rgb[0], rgb[1], rgb[2], alpha}});
    }
    return out;
}

std::unique_ptr<TransferFunction1D> make(std::vector<ControlPoint> pts, std::optional<ValueRange> range) {
    const ValueRange r = range ? *range : pts.empty() ? ValueRange{0.0, 1.0} : ValueRange{pts.front().value, pts.back().value};
    auto tf = std::make_unique<TransferFunction1D>(r);
    tf->setPoints(std::move(pts));
    return tf;
}

QList<QByteArray> nonEmptyLines(const QByteArray& data) {
    QList<QByteArray> lines;
    for (const QByteArray& l : data.split('\n'))
        if (!l.trimmed().isEmpty()) lines.append(l.trimmed());
    return lines;
}

std::unique_ptr<TransferFunction1D> readVp(const QByteArray& data, std::optional<ValueRange> range, QString* error,
                                           GradientOpacityCurve* gradientOut) {
    const QList<QByteArray> lines = nonEmptyLines(data);
    auto fail = [&](const QString& why) -> std::unique_ptr<TransferFunction1D> {
        if (error) *error = SlicerVolumeProperty::tr("Slicer volume property: %1").arg(why);
        return nullptr;
    };
    if (lines.size() < 9) return fail(SlicerVolumeProperty::tr("expected 9 lines, found %1.").arg(lines.size()));
    auto numbers = [&](int line, int tupleSize, std::vector<double>& out) {
        const QList<QByteArray> f = lines[line].split(' ');
        bool ok = !f.isEmpty();
        const int count = ok ? f[0].toInt(&ok) : 0;
        if (!ok || count != f.size() - 1 || count % tupleSize != 0) return false;
        for (int i = 1; i < f.size(); ++i) {
            out.push_back(f[i].toDouble(&ok));
            if (!ok || !std::isfinite(out.back())) return false;
        }
        return true;
    };
    std::vector<double> opacity, colour, gradient;
    if (!numbers(6, 2, opacity)) return fail(SlicerVolumeProperty::tr("line 7 (scalar opacity) must be a count and value, opacity pairs."));
    if (!numbers(7, 2, gradient)) return fail(SlicerVolumeProperty::tr("line 8 (gradient opacity) must be a count and pairs."));
    if (!numbers(8, 4, colour)) return fail(SlicerVolumeProperty::tr("line 9 (colour) must be a count and value, r, g, b groups."));
    Curves c;
    for (std::size_t i = 0; i < opacity.size(); i += 2) c.opacity.push_back({opacity[i], float(opacity[i + 1])});
    for (std::size_t i = 0; i < colour.size(); i += 4)
        c.colour.push_back({colour[i], {float(colour[i + 1]), float(colour[i + 2]), float(colour[i + 3])}});
    if (gradientOut)
        for (std::size_t i = 0; i + 1 < gradient.size(); i += 2) gradientOut->emplace_back(gradient[i], float(std::clamp(gradient[i + 1], 0.0, 1.0)));
    return make(merge(std::move(c)), range);
}

// The first volume property's first component: all TF Designer reads of a .vp.json.
QJsonObject firstComponent(const QJsonDocument& doc) {
    return doc.object().value("volumeProperties").toArray().first().toObject().value("components").toArray().first().toObject();
}

std::unique_ptr<TransferFunction1D> readJson(const QByteArray& data, std::optional<ValueRange> range, QString* error,
                                             GradientOpacityCurve* gradientOut) {
    QJsonParseError e;
    const QJsonDocument doc = QJsonDocument::fromJson(data, &e);
    if (doc.isNull()) {
        if (error)
            *error = SlicerVolumeProperty::tr("Slicer volume property JSON: not valid JSON (%1 at byte %2).").arg(e.errorString()).arg(e.offset);
        return nullptr;
    }
    const QJsonObject vp = doc.object().value("volumeProperties").toArray().first().toObject();
    const QJsonObject comp = firstComponent(doc);
    const QJsonArray op = comp.value("scalarOpacity").toObject().value("points").toArray();
    const QJsonArray col = comp.value("rgbTransferFunction").toObject().value("points").toArray();
    if (op.isEmpty() && col.isEmpty()) {
        if (error) *error = SlicerVolumeProperty::tr("Slicer volume property JSON: no scalarOpacity or rgbTransferFunction points.");
        return nullptr;
    }
    Curves c;
    for (const auto& v : op) c.opacity.push_back({v.toObject().value("x").toDouble(), float(v.toObject().value("y").toDouble())});
    for (const auto& v : col) {
        const QJsonArray rgb = v.toObject().value("color").toArray();
        c.colour.push_back({v.toObject().value("x").toDouble(), {float(rgb[0].toDouble()), float(rgb[1].toDouble()), float(rgb[2].toDouble())}});
    }
    if (gradientOut && !comp.value("disableGradientOpacity").toBool(false))
        for (const auto& v : comp.value("gradientOpacity").toObject().value("points").toArray())
            gradientOut->emplace_back(v.toObject().value("x").toDouble(), float(std::clamp(v.toObject().value("y").toDouble(1.0), 0.0, 1.0)));
    if (!range) {
        const QJsonArray r = vp.value("effectiveRange").toArray();
        if (r.size() == 2 && r[1].toDouble() > r[0].toDouble()) range = ValueRange{r[0].toDouble(), r[1].toDouble()};
    }
    return make(merge(std::move(c)), range);
}

QByteArray writeVp(const TransferFunction1D& tf, const GradientOpacityCurve* gradient, const SlicerShading& sh) {
    QString opacity, colour;
    for (const auto& p : tf.points()) {
        opacity += QStringLiteral(" %1 %2").arg(fmt(p.value), fmt(p.colour.a));
        colour += QStringLiteral(" %1 %2 %3 %4").arg(fmt(p.value), fmt(p.colour.r), fmt(p.colour.g), fmt(p.colour.b));
    }
    const auto n = tf.points().size();
    QString gradientLine = QStringLiteral("4 0 1 255 1");  // none: 0 -> 1
    if (gradient && !gradient->empty()) {
        gradientLine = QString::number(2 * gradient->size());
        for (const auto& [g, a] : *gradient) gradientLine += QStringLiteral(" %1 %2").arg(fmt(g), fmt(a));
    }
    QString out;
    QTextStream s(&out);
    s << "1\n"  // linear interpolation
      << (sh.shade ? 1 : 0) << "\n"
      << fmt(sh.ambient) << "\n"
      << fmt(sh.diffuse) << "\n"
      << fmt(sh.specular) << "\n"
      << fmt(sh.power) << "\n"
      << 2 * n << opacity << "\n"
      << gradientLine << "\n"
      << 4 * n << colour << "\n";
    return out.toUtf8();
}

QByteArray writeJson(const TransferFunction1D& tf, const GradientOpacityCurve* gradient, const SlicerShading& sh) {
    QJsonArray op, col, grad;
    if (gradient)
        for (const auto& [g, a] : *gradient) grad.append(QJsonObject{{"x", g}, {"y", double(a)}, {"midpoint", 0.5}, {"sharpness", 0.0}});
    for (const auto& p : tf.points()) {
        op.append(QJsonObject{{"x", p.value}, {"y", double(p.colour.a)}, {"midpoint", 0.5}, {"sharpness", 0.0}});
        col.append(QJsonObject{{"x", p.value},
                               {"color", QJsonArray{double(p.colour.r), double(p.colour.g), double(p.colour.b)}},
                               {"midpoint", 0.5},
                               {"sharpness", 0.0}});
    }
    const QJsonObject component{
        {"componentWeight", 1.0},
        {"shade", sh.shade},
        {"lighting", QJsonObject{{"ambient", double(sh.ambient)},
                                 {"diffuse", double(sh.diffuse)},
                                 {"specular", double(sh.specular)},
                                 {"specularPower", double(sh.power)}}},
        {"disableGradientOpacity", grad.isEmpty()},
        {"scalarOpacityUnitDistance", 1.0},
        {"scalarOpacity", QJsonObject{{"points", op}}},
        {"rgbTransferFunction", QJsonObject{{"points", col}}},
        {"gradientOpacity", QJsonObject{{"points", grad.isEmpty() ? QJsonArray{QJsonObject{{"x", 0.0}, {"y", 1.0}}} : grad}}}};
    const QJsonObject vp{{"effectiveRange", QJsonArray{tf.range().min, tf.range().max}},
                         {"interpolationType", "linear"},
                         {"independentComponents", true},
                         {"components", QJsonArray{component}}};
    return QJsonDocument(QJsonObject{{"@schema",
                                      "https://raw.githubusercontent.com/Slicer/Slicer/main/Modules/Loadable/"
                                      "VolumeRendering/Resources/Schema/volume-property-schema-v1.0.0.json#"},
                                     {"volumeProperties", QJsonArray{vp}}})
        .toJson(QJsonDocument::Indented);
}

}  // namespace

std::unique_ptr<TransferFunction1D> SlicerVolumeProperty::read(const QByteArray& bytes, Layout layout, std::optional<ValueRange> range,
                                                               QString* error, GradientOpacityCurve* gradient) {
    return layout == Layout::Vp ? readVp(bytes, range, error, gradient) : readJson(bytes, range, error, gradient);
}

QByteArray SlicerVolumeProperty::write(const TransferFunction1D& tf, Layout layout, const GradientOpacityCurve* gradient,
                                       const SlicerShading* shading) {
    const SlicerShading sh = shading ? *shading : SlicerShading{};
    return layout == Layout::Vp ? writeVp(tf, gradient, sh) : writeJson(tf, gradient, sh);
}

std::optional<SlicerShading> SlicerVolumeProperty::shading(const QByteArray& bytes, Layout layout) {
    SlicerShading s;
    if (layout == Layout::Vp) {
        // Lines 2 to 6: shade, ambient, diffuse, specular, specular power.
        const QList<QByteArray> lines = nonEmptyLines(bytes);
        if (lines.size() < 6) return std::nullopt;
        bool ok[5] = {};
        s.shade = lines[1].toInt(&ok[0]) != 0;
        s.ambient = lines[2].toFloat(&ok[1]);
        s.diffuse = lines[3].toFloat(&ok[2]);
        s.specular = lines[4].toFloat(&ok[3]);
        s.power = lines[5].toFloat(&ok[4]);
        if (!std::all_of(std::begin(ok), std::end(ok), [](bool b) { return b; })) return std::nullopt;
        return s;
    }
    const QJsonObject comp = firstComponent(QJsonDocument::fromJson(bytes));
    if (!comp.contains("shade") && !comp.contains("lighting")) return std::nullopt;
    const QJsonObject l = comp.value("lighting").toObject();
    s.shade = comp.value("shade").toBool(s.shade);
    s.ambient = float(l.value("ambient").toDouble(s.ambient));
    s.diffuse = float(l.value("diffuse").toDouble(s.diffuse));
    s.specular = float(l.value("specular").toDouble(s.specular));
    s.power = float(l.value("specularPower").toDouble(s.power));
    return s;
}

bool SlicerVolumeProperty::isTrivial(const GradientOpacityCurve& gradient) {
    return std::all_of(gradient.begin(), gradient.end(), [](const auto& p) { return p.second >= 0.999f; });
}

}  // namespace tfd
