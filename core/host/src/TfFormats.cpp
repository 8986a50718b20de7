#include "tfd/TfFormats.h"
#include "tfd/ColourMaps.h"
#include "tfd/KindFileFormats.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QTextStream>
#include <QXmlStreamReader>
#include <QXmlStreamWriter>

#include <algorithm>
#include <cmath>
#include <map>

namespace tfd {

namespace {

// Separate colour and opacity curves, as ParaView, Slicer and Voreen keep them.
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

ValueRange rangeOf(const std::vector<ControlPoint>& pts, std::optional<ValueRange> given) {
    if (given) return *given;
    if (pts.empty()) return {0.0, 1.0};
    return {pts.front().value, pts.back().value};
}

std::unique_ptr<TransferFunction1D> make(std::vector<ControlPoint> pts, std::optional<ValueRange> range, int tableSize = 256) {
    auto tf = std::make_unique<TransferFunction1D>(rangeOf(pts, range), tableSize);
    tf->setPoints(std::move(pts));
    return tf;
}

QString fmt(double v) { return QString::number(v, 'g', 10); }

// --- ParaView -----------------------------------------------------------------------------------

// A ParaView preset file is one map or an array of them; `name` picks one (empty: the first).
std::optional<QJsonObject> paraViewMap(const QJsonDocument& doc, const QString& name, QString* error) {
    if (!doc.isArray()) return doc.object();
    for (const auto& v : doc.array())
        if (v.isObject() && v.toObject().contains("RGBPoints") && (name.isEmpty() || v.toObject().value("Name").toString() == name))
            return v.toObject();
    if (error)
        *error = name.isEmpty() ? TfFormats::tr("ParaView colour maps: the file holds no map with \"RGBPoints\".")
                                : TfFormats::tr("ParaView colour maps: no map named \"%1\" (the file has: %2).")
                                      .arg(name, TfFormats::paraViewMapNames(doc).join(QStringLiteral(", ")));
    return std::nullopt;
}

std::unique_ptr<TransferFunction1D> parseParaView(const QJsonDocument& doc, std::optional<ValueRange> range, QString* error,
                                                  const QString& mapName = {}) {
    const std::optional<QJsonObject> found = paraViewMap(doc, mapName, error);
    if (!found) return nullptr;
    const QJsonObject& map = *found;
    const QJsonArray rgb = map.value("RGBPoints").toArray(), alpha = map.value("Points").toArray();
    if (rgb.isEmpty() || rgb.size() % 4 != 0) {
        if (error) *error = TfFormats::tr("ParaView colour map: \"RGBPoints\" must hold x, r, g, b groups.");
        return nullptr;
    }
    if (alpha.size() % 4 != 0) {
        if (error) *error = TfFormats::tr("ParaView colour map: \"Points\" must hold x, alpha, midpoint, sharpness groups.");
        return nullptr;
    }
    const QString spaceName = map.value("ColorSpace").toString(QStringLiteral("RGB"));
    const std::optional<ColourSpace> space = colourSpaceByName(spaceName);
    if (!space) {
        if (error) *error = TfFormats::tr("ParaView colour map: unknown \"ColorSpace\" \"%1\" (RGB, HSV, Lab, Diverging or Step).").arg(spaceName);
        return nullptr;
    }
    // Interpolated as ParaView does (ColourMaps.h), then laid down as RGB points close enough
    // that nobody can tell: a Lab or diverging map does not come back as an RGB blend.
    ColourRamp ramp;
    ramp.space = *space;
    ramp.hsvWrap = map.value("HSVWrap").toBool(false);  // ParaView's default
    for (qsizetype i = 0; i < rgb.size(); i += 4)
        ramp.nodes.push_back({rgb[i].toDouble(), {float(rgb[i + 1].toDouble()), float(rgb[i + 2].toDouble()), float(rgb[i + 3].toDouble())}});
    std::vector<OpacityNode> opacity;
    for (qsizetype i = 0; i < alpha.size(); i += 4)
        opacity.push_back(
            {alpha[i].toDouble(), float(alpha[i + 1].toDouble()), float(alpha[i + 2].toDouble(0.5)), float(alpha[i + 3].toDouble(0.0))});
    auto byX = [](const auto& a, const auto& b) { return a.x < b.x; };
    std::stable_sort(ramp.nodes.begin(), ramp.nodes.end(), byX);
    std::stable_sort(opacity.begin(), opacity.end(), byX);
    const bool finite = std::all_of(ramp.nodes.begin(), ramp.nodes.end(), [](const auto& n) { return std::isfinite(n.x); }) &&
                        std::all_of(opacity.begin(), opacity.end(), [](const auto& n) { return std::isfinite(n.x); });
    if (!finite) {
        if (error) *error = TfFormats::tr("ParaView colour map: a point is not a finite number.");
        return nullptr;
    }
    return make(linearise(ramp, opacity), range);
}

QByteArray writeParaView(const TransferFunction1D& tf, const QString& name = {}) {
    QJsonArray rgb, alpha;
    for (const auto& p : tf.points()) {
        rgb.append(p.value);
        rgb.append(double(p.colour.r));
        rgb.append(double(p.colour.g));
        rgb.append(double(p.colour.b));
        alpha.append(p.value);
        alpha.append(double(p.colour.a));
        alpha.append(0.5);  // midpoint 0.5 and sharpness 0: plain linear interpolation
        alpha.append(0.0);
    }
    // Our points are linear in RGB, so RGB is the space that says exactly what they mean.
    QJsonObject map{{"ColorSpace", "RGB"}, {"Name", name.isEmpty() ? QStringLiteral("TF Designer") : name}, {"RGBPoints", rgb}, {"Points", alpha}};
    return QJsonDocument(QJsonArray{map}).toJson(QJsonDocument::Indented);
}

// --- Slicer .vp ---------------------------------------------------------------------------------

// Slicer's gradient opacity: (gradient magnitude per mm, opacity) points.
using GradientCurve = GradientOpacityCurve;

bool trivial(const GradientCurve& g) {
    return std::all_of(g.begin(), g.end(), [](const auto& p) { return p.second >= 0.999f; });
}

std::unique_ptr<TransferFunction1D> parseSlicerVp(const QByteArray& data, std::optional<ValueRange> range, QString* error,
                                                  GradientCurve* gradientOut = nullptr) {
    QList<QByteArray> lines;
    for (const QByteArray& l : data.split('\n'))
        if (!l.trimmed().isEmpty()) lines.append(l.trimmed());
    auto fail = [&](const QString& why) -> std::unique_ptr<TransferFunction1D> {
        if (error) *error = TfFormats::tr("Slicer volume property: %1").arg(why);
        return nullptr;
    };
    if (lines.size() < 9) return fail(TfFormats::tr("expected 9 lines, found %1.").arg(lines.size()));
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
    if (!numbers(6, 2, opacity)) return fail(TfFormats::tr("line 7 (scalar opacity) must be a count and value, opacity pairs."));
    if (!numbers(7, 2, gradient)) return fail(TfFormats::tr("line 8 (gradient opacity) must be a count and pairs."));
    if (!numbers(8, 4, colour)) return fail(TfFormats::tr("line 9 (colour) must be a count and value, r, g, b groups."));
    Curves c;
    for (std::size_t i = 0; i < opacity.size(); i += 2) c.opacity.push_back({opacity[i], float(opacity[i + 1])});
    for (std::size_t i = 0; i < colour.size(); i += 4)
        c.colour.push_back({colour[i], {float(colour[i + 1]), float(colour[i + 2]), float(colour[i + 3])}});
    if (gradientOut)
        for (std::size_t i = 0; i + 1 < gradient.size(); i += 2) gradientOut->emplace_back(gradient[i], float(std::clamp(gradient[i + 1], 0.0, 1.0)));
    return make(merge(std::move(c)), range);
}

// Lines 2 to 6 of a .vp: shade, ambient, diffuse, specular, specular power.
std::optional<SlicerShading> shadingOfVp(const QByteArray& data) {
    QList<QByteArray> lines;
    for (const QByteArray& l : data.split('\n'))
        if (!l.trimmed().isEmpty()) lines.append(l.trimmed());
    if (lines.size() < 6) return std::nullopt;
    bool ok[5] = {};
    SlicerShading s;
    s.shade = lines[1].toInt(&ok[0]) != 0;
    s.ambient = lines[2].toFloat(&ok[1]);
    s.diffuse = lines[3].toFloat(&ok[2]);
    s.specular = lines[4].toFloat(&ok[3]);
    s.power = lines[5].toFloat(&ok[4]);
    if (!std::all_of(std::begin(ok), std::end(ok), [](bool b) { return b; })) return std::nullopt;
    return s;
}

std::optional<SlicerShading> shadingOfSlicerJson(const QJsonDocument& doc) {
    const QJsonObject comp = doc.object().value("volumeProperties").toArray().first().toObject().value("components").toArray().first().toObject();
    if (!comp.contains("shade") && !comp.contains("lighting")) return std::nullopt;
    const QJsonObject l = comp.value("lighting").toObject();
    SlicerShading s;
    s.shade = comp.value("shade").toBool(s.shade);
    s.ambient = float(l.value("ambient").toDouble(s.ambient));
    s.diffuse = float(l.value("diffuse").toDouble(s.diffuse));
    s.specular = float(l.value("specular").toDouble(s.specular));
    s.power = float(l.value("specularPower").toDouble(s.power));
    return s;
}

QByteArray writeSlicerVp(const TransferFunction1D& tf, const GradientCurve* gradient = nullptr, const SlicerShading* shading = nullptr) {
    QString opacity, colour;
    for (const auto& p : tf.points()) {
        opacity += QStringLiteral(" %1 %2").arg(fmt(p.value), fmt(p.colour.a));
        colour += QStringLiteral(" %1 %2 %3 %4").arg(fmt(p.value), fmt(p.colour.r), fmt(p.colour.g), fmt(p.colour.b));
    }
    const auto n = tf.points().size();
    QString out;
    QTextStream s(&out);
    // Linear interpolation, the shading given (or Slicer's usual); the gradient opacity given, or
    // none (0 -> 1).
    const SlicerShading sh = shading ? *shading : SlicerShading{};
    QString gradientLine = QStringLiteral("4 0 1 255 1");
    if (gradient && !gradient->empty()) {
        gradientLine = QString::number(2 * gradient->size());
        for (const auto& [g, a] : *gradient) gradientLine += QStringLiteral(" %1 %2").arg(fmt(g), fmt(a));
    }
    s << "1\n"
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

// --- Slicer .vp.json ----------------------------------------------------------------------------

std::unique_ptr<TransferFunction1D> parseSlicerJson(const QJsonDocument& doc, std::optional<ValueRange> range, QString* error,
                                                    GradientCurve* gradientOut = nullptr) {
    const QJsonObject vp = doc.object().value("volumeProperties").toArray().first().toObject();
    const QJsonObject comp = vp.value("components").toArray().first().toObject();
    const QJsonArray op = comp.value("scalarOpacity").toObject().value("points").toArray();
    const QJsonArray col = comp.value("rgbTransferFunction").toObject().value("points").toArray();
    if (op.isEmpty() && col.isEmpty()) {
        if (error) *error = TfFormats::tr("Slicer volume property JSON: no scalarOpacity or rgbTransferFunction points.");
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

QByteArray writeSlicerJson(const TransferFunction1D& tf, const GradientCurve* gradient = nullptr, const SlicerShading* shading = nullptr) {
    const SlicerShading sh = shading ? *shading : SlicerShading{};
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

// --- ImageVis3D .1dt ------------------------------------------------------------------------------

std::unique_ptr<TransferFunction1D> parseImageVis3D(const QByteArray& data, std::optional<ValueRange> range, QString* error) {
    QTextStream s(data);
    long long n = -1;
    s >> n;
    auto fail = [&](const QString& why) -> std::unique_ptr<TransferFunction1D> {
        if (error) *error = TfFormats::tr("ImageVis3D 1D TF: %1").arg(why);
        return nullptr;
    };
    if (s.status() != QTextStream::Ok || n < 2 || n > TransferFunction1D::kMaxTableSize)
        return fail(TfFormats::tr("the first number must be the entry count, from 2 to %1.").arg(TransferFunction1D::kMaxTableSize));
    std::vector<Rgba> table(static_cast<std::size_t>(n));
    for (auto& e : table) {
        s >> e.r >> e.g >> e.b >> e.a;
        if (s.status() != QTextStream::Ok) return fail(TfFormats::tr("the file ends before its %1 entries.").arg(n));
    }
    // Entry i stands for min + i / (n - 1) of the range: the first and last entries sit on its ends.
    const ValueRange r = range.value_or(ValueRange{0.0, double(n - 1)});
    std::vector<ControlPoint> pts;
    for (long long i = 0; i < n; ++i) pts.push_back({r.min + r.span() * double(i) / double(n - 1), table[std::size_t(i)]});
    return make(std::move(pts), r, int(n));
}

QByteArray writeImageVis3D(const TransferFunction1D& tf) {
    // Sampled at n points spanning the range end to end (the layout parseImageVis3D reads). ImageVis3D
    // keeps one entry per data value (4096 for 12-bit CT): use one per unit of the range, up to 4096,
    // so integer-valued points land on entries exactly.
    const int n = int(std::clamp(std::lround(tf.range().span()) + 1, long(tf.tableSize()), 4096L));
    QString out = QString::number(n) + QLatin1Char('\n');
    for (int i = 0; i < n; ++i) {
        const Rgba c = tf.evaluate(tf.range().min + tf.range().span() * i / (n - 1));
        out += QStringLiteral("%1 %2 %3 %4\n").arg(fmt(c.r), fmt(c.g), fmt(c.b), fmt(c.a));
    }
    return out.toUtf8();
}

// --- Voreen .tfi -----------------------------------------------------------------------------------

std::unique_ptr<TransferFunction1D> parseVoreen(const QByteArray& data, std::optional<ValueRange> range, QString* error) {
    QXmlStreamReader xml(data);
    std::vector<ControlPoint> pts;
    double domainLo = 0.0, domainHi = 1.0;
    double intensity = 0.0;
    bool inKey = false, split = false;
    Rgba left, right;
    auto colour = [&] {
        const auto a = xml.attributes();
        return Rgba{a.value("r").toFloat() / 255.f, a.value("g").toFloat() / 255.f, a.value("b").toFloat() / 255.f, a.value("a").toFloat() / 255.f};
    };
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            const auto n = xml.name();
            if (n == QLatin1String("key")) {
                inKey = true;
                split = false;
            } else if (inKey && n == QLatin1String("intensity")) {
                intensity = xml.attributes().value("value").toDouble();
            } else if (inKey && n == QLatin1String("split")) {
                const auto v = xml.attributes().value("value");
                split = v == QLatin1String("true") || v == QLatin1String("1");
            } else if (inKey && n == QLatin1String("colorL")) {
                left = colour();
            } else if (inKey && n == QLatin1String("colorR")) {
                right = colour();
            } else if (n == QLatin1String("domain")) {
                domainLo = xml.attributes().value("x").toDouble();
                domainHi = xml.attributes().value("y").toDouble();
            }
        } else if (xml.isEndElement() && xml.name() == QLatin1String("key")) {
            inKey = false;
            pts.push_back({intensity, left});
            // A split key is a jump: the right colour starts just above the left one.
            if (split) pts.push_back({std::nextafter(intensity, 2.0), right});
        }
    }
    if (xml.hasError() || pts.empty()) {
        if (error)
            *error = xml.hasError() ? TfFormats::tr("Voreen TF: %1 (line %2).").arg(xml.errorString()).arg(xml.lineNumber())
                                    : TfFormats::tr("Voreen TF: no keys.");
        return nullptr;
    }
    // Intensities are fractions of the domain; a normalised domain maps through the data range.
    const bool normalised = domainLo == 0.0 && domainHi == 1.0;
    const ValueRange target = normalised && range ? *range : ValueRange{domainLo, domainHi};
    for (auto& p : pts) p.value = target.min + p.value * target.span();
    return make(std::move(pts), range ? range : std::optional<ValueRange>(target));
}

QByteArray writeVoreen(const TransferFunction1D& tf) {
    QByteArray out;
    QXmlStreamWriter xml(&out);
    xml.setAutoFormatting(true);
    xml.writeStartDocument();
    xml.writeStartElement("VoreenData");
    xml.writeAttribute("version", "1");
    xml.writeStartElement("TransFuncIntensity");
    xml.writeAttribute("type", "TransFuncIntensity");
    xml.writeStartElement("Keys");
    const ValueRange r = tf.range();
    for (const auto& p : tf.points()) {
        xml.writeStartElement("key");
        xml.writeAttribute("type", "TransFuncMappingKey");
        xml.writeEmptyElement("intensity");
        xml.writeAttribute("value", fmt((p.value - r.min) / r.span()));
        xml.writeEmptyElement("split");
        xml.writeAttribute("value", "false");
        xml.writeEmptyElement("colorL");
        for (auto [name, v] : {std::pair{"r", p.colour.r}, {"g", p.colour.g}, {"b", p.colour.b}, {"a", p.colour.a}})
            xml.writeAttribute(name, QString::number(std::lround(v * 255.f)));
        xml.writeEndElement();
    }
    xml.writeEndElement();
    xml.writeEmptyElement("lower");
    xml.writeAttribute("value", "0");
    xml.writeEmptyElement("upper");
    xml.writeAttribute("value", "1");
    xml.writeEmptyElement("domain");
    xml.writeAttribute("x", fmt(r.min));
    xml.writeAttribute("y", fmt(r.max));
    xml.writeEndElement();
    xml.writeEndElement();
    xml.writeEndDocument();
    return out;
}

// --- Inviwo .itf -------------------------------------------------------------------------------

// Inviwo's TF (TransferFunction serialised as an "InviwoWorkspace" version 2): points with a
// position and an RGBA colour, positions relative to the data range (type 0) or in data units
// (type 1). Inviwo's older files ("InviwoTreeData", <dataPoints><point><pos x y/>) are read too.
std::unique_ptr<TransferFunction1D> parseInviwo(const QByteArray& data, std::optional<ValueRange> range, QString* error) {
    QXmlStreamReader xml(data);
    std::vector<ControlPoint> pts;
    bool absolute = false, inPoint = false, rootSeen = false;
    ControlPoint current;
    auto number = [&](const char* attribute) { return xml.attributes().value(QLatin1String(attribute)).toDouble(); };
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            const auto n = xml.name();
            if (!rootSeen) {
                rootSeen = true;
                if (n != QLatin1String("InviwoWorkspace") && n != QLatin1String("InviwoTreeData")) {
                    if (error) *error = TfFormats::tr("Inviwo TF: the document is <%1>, not <InviwoWorkspace>.").arg(n.toString());
                    return nullptr;
                }
            } else if (n == QLatin1String("type")) {
                absolute = xml.attributes().value("content") == QLatin1String("1");
            } else if (n == QLatin1String("Point") || n == QLatin1String("point")) {
                inPoint = true;
                current = {};
            } else if (inPoint && n == QLatin1String("pos")) {
                // Version 2: content="x"; the old layout: x (position) and y (opacity).
                const auto a = xml.attributes();
                current.value = a.hasAttribute("content") ? number("content") : number("x");
            } else if (inPoint && n == QLatin1String("rgba")) {
                current.colour = Rgba{float(number("x")), float(number("y")), float(number("z")), float(number("w"))};
            }
        } else if (xml.isEndElement() && (xml.name() == QLatin1String("Point") || xml.name() == QLatin1String("point"))) {
            inPoint = false;
            pts.push_back(current);
        }
    }
    if (xml.hasError() || pts.empty()) {
        if (error)
            *error = xml.hasError() ? TfFormats::tr("Inviwo TF: %1 (line %2).").arg(xml.errorString()).arg(xml.lineNumber())
                                    : TfFormats::tr("Inviwo TF: no points.");
        return nullptr;
    }
    if (!absolute) {
        const ValueRange target = range.value_or(ValueRange{0.0, 1.0});
        for (auto& p : pts) p.value = target.min + p.value * target.span();
    }
    return make(std::move(pts), range);
}

QByteArray writeInviwo(const TransferFunction1D& tf) {
    QByteArray out;
    QXmlStreamWriter xml(&out);
    xml.setAutoFormatting(true);
    xml.writeStartDocument();
    xml.writeStartElement("InviwoWorkspace");
    xml.writeAttribute("version", "2");
    auto content = [&](const char* element, const QString& value) {
        xml.writeEmptyElement(element);
        xml.writeAttribute("content", value);
    };
    content("maskMin", "0");
    content("maskMax", "1");
    content("type", "0");  // relative positions: what every Inviwo version reads
    xml.writeStartElement("Points");
    const ValueRange r = tf.range();
    for (const auto& p : tf.points()) {
        xml.writeStartElement("Point");
        content("pos", fmt((p.value - r.min) / r.span()));
        xml.writeEmptyElement("rgba");
        for (auto [name, v] : {std::pair{"x", p.colour.r}, {"y", p.colour.g}, {"z", p.colour.b}, {"w", p.colour.a}}) xml.writeAttribute(name, fmt(v));
        xml.writeEndElement();
    }
    xml.writeEndElement();
    xml.writeEndElement();
    xml.writeEndDocument();
    return out;
}

}  // namespace

std::optional<TfFormats::Format> TfFormats::formatForPath(const QString& path) {
    const QString p = path.toLower();
    if (p.endsWith(".vp.json")) return Format::SlicerJson;
    if (p.endsWith(".vp")) return Format::SlicerVp;
    if (p.endsWith(".1dt")) return Format::ImageVis3D;
    if (p.endsWith(".tfi")) return Format::Voreen;
    if (p.endsWith(".itf")) return Format::Inviwo;
    if (p.endsWith(".pv.json") || p.endsWith(".paraview.json")) return Format::ParaView;
    if (p.endsWith(".json")) return Format::Native;
    return std::nullopt;
}

std::optional<TfFormats::Format> TfFormats::formatByName(const QString& n) {
    for (Format f : {Format::Native, Format::ParaView, Format::SlicerVp, Format::SlicerJson, Format::ImageVis3D, Format::Voreen, Format::Inviwo})
        if (name(f) == n) return f;
    return std::nullopt;
}

QString TfFormats::name(Format f) {
    switch (f) {
        case Format::Native: return QStringLiteral("native");
        case Format::ParaView: return QStringLiteral("paraview");
        case Format::SlicerVp: return QStringLiteral("slicer-vp");
        case Format::SlicerJson: return QStringLiteral("slicer-json");
        case Format::ImageVis3D: return QStringLiteral("imagevis3d");
        case Format::Voreen: return QStringLiteral("voreen");
        case Format::Inviwo: return QStringLiteral("inviwo");
    }
    return {};
}

QStringList TfFormats::nameFilters() {
    // The plugins' formats join the list (and "all") while their kinds are registered.
    QString globs = QStringLiteral("*.json *.vp *.1dt *.tfi *.itf");
    QStringList plugins;
    for (const KindFileFormat& f : KindFileFormat::all()) {
        for (const QString& suffix : f.suffixes) globs += QStringLiteral(" *") + suffix;
        plugins << f.filter;
    }
    return QStringList{tr("All transfer functions (%1)").arg(globs),
                       tr("TF Designer (*.json)"),
                       tr("ParaView colour map (*.pv.json *.json)"),
                       tr("3D Slicer volume property (*.vp *.vp.json)"),
                       tr("ImageVis3D (*.1dt)"),
                       tr("Voreen (*.tfi)"),
                       tr("Inviwo (*.itf)")} +
           plugins;
}

std::unique_ptr<TransferFunction1D> TfFormats::parse(const QByteArray& data, Format format, std::optional<ValueRange> range, QString* error) {
    auto json = [&](QJsonDocument& doc) {
        QJsonParseError e;
        doc = QJsonDocument::fromJson(data, &e);
        if (doc.isNull() && error) *error = tr("not valid JSON (%1 at byte %2).").arg(e.errorString()).arg(e.offset);
        return !doc.isNull();
    };
    QJsonDocument doc;
    switch (format) {
        case Format::Native:
        case Format::ParaView: {
            if (!json(doc)) return nullptr;
            // ".json" is both ours and ParaView's: the content decides.
            if (doc.isArray() || doc.object().contains("RGBPoints")) return parseParaView(doc, range, error);
            auto tf = TransferFunction1D::fromJson1D(doc.object(), error);
            if (tf && range) tf->setRange(*range);
            return tf;
        }
        case Format::SlicerVp: return parseSlicerVp(data, range, error);
        case Format::SlicerJson: return json(doc) ? parseSlicerJson(doc, range, error) : nullptr;
        case Format::ImageVis3D: return parseImageVis3D(data, range, error);
        case Format::Voreen: return parseVoreen(data, range, error);
        case Format::Inviwo: return parseInviwo(data, range, error);
    }
    return nullptr;
}

QByteArray TfFormats::serialise(const TransferFunction1D& tf, Format format, const SlicerShading* shading) {
    switch (format) {
        case Format::Native: return QJsonDocument(tf.toJson()).toJson(QJsonDocument::Indented);
        case Format::ParaView: return writeParaView(tf);
        case Format::SlicerVp: return writeSlicerVp(tf, nullptr, shading);
        case Format::SlicerJson: return writeSlicerJson(tf, nullptr, shading);
        case Format::ImageVis3D: return writeImageVis3D(tf);
        case Format::Voreen: return writeVoreen(tf);
        case Format::Inviwo: return writeInviwo(tf);
    }
    return {};
}

// A TF file's bytes, refused (naming the file) when it cannot be opened or is too large to be one.
std::optional<QByteArray> TfFormats::readTfFile(const QString& path, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error) *error = tr("%1: cannot be opened (%2).").arg(path, file.errorString());
        return std::nullopt;
    }
    if (file.size() > 64 * 1024 * 1024) {
        if (error) *error = tr("%1: %2 bytes is too large for a transfer function.").arg(path).arg(file.size());
        return std::nullopt;
    }
    return file.readAll();
}

std::unique_ptr<TransferFunction1D> TfFormats::read(const QString& path, std::optional<ValueRange> range, QString* error,
                                                    std::optional<Format> format) {
    if (!format) format = formatForPath(path);
    if (!format) {
        if (error) *error = tr("%1: unknown transfer function format (use .json, .vp, .vp.json, .1dt, .tfi or .itf).").arg(path);
        return nullptr;
    }
    const std::optional<QByteArray> bytes = readTfFile(path, error);
    if (!bytes) return nullptr;
    QString why;
    auto tf = parse(*bytes, *format, range, &why);
    if (!tf && error) *error = tr("%1: %2").arg(path, why);
    return tf;
}

bool TfFormats::write(const TransferFunction1D& tf, const QString& path, QString* error, std::optional<Format> format, const SlicerShading* shading) {
    if (!format) format = formatForPath(path);
    if (!format) {
        if (error) *error = tr("%1: unknown transfer function format (use .json, .pv.json, .vp, .vp.json, .1dt, .tfi or .itf).").arg(path);
        return false;
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(serialise(tf, *format, shading)) < 0 || !file.commit()) {
        if (error) *error = tr("%1: cannot be written (%2).").arg(path, file.errorString());
        return false;
    }
    return true;
}

QStringList TfFormats::paraViewMapNames(const QJsonDocument& doc) {
    QStringList names;
    const QJsonArray maps = doc.isArray() ? doc.array() : QJsonArray{doc.object()};
    for (const auto& v : maps)
        if (v.toObject().contains("RGBPoints")) names << v.toObject().value("Name").toString();
    return names;
}

QStringList TfFormats::paraViewMapNames(const QString& path) {
    QFile file(path);
    if (formatForPath(path).value_or(Format::Voreen) != Format::Native && formatForPath(path) != Format::ParaView) return {};
    if (!file.open(QIODevice::ReadOnly) || file.size() > 64 * 1024 * 1024) return {};
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll());
    if (!doc.isArray() && !doc.object().contains("RGBPoints")) return {};
    return paraViewMapNames(doc);
}

std::unique_ptr<TransferFunction1D> TfFormats::readParaViewMap(const QString& path, const QString& mapName, std::optional<ValueRange> range,
                                                               QString* error) {
    const std::optional<QByteArray> bytes = readTfFile(path, error);
    if (!bytes) return nullptr;
    QJsonParseError e;
    const QJsonDocument doc = QJsonDocument::fromJson(*bytes, &e);
    QString why = tr("not valid JSON (%1 at byte %2).").arg(e.errorString()).arg(e.offset);
    auto tf = doc.isNull() ? nullptr : parseParaView(doc, range, &why, mapName);
    if (!tf && error) *error = tr("%1: %2").arg(path, why);
    return tf;
}

QStringList TfFormats::lostIn(const TransferFunction& tf, Format format, const ClassifyContext* context) {
    QStringList lost;
    if (format == Format::Native) return lost;
    const std::unique_ptr<TransferFunction1D> converted = tf.toOneDimensional(context);
    const TransferFunction1D* one = converted.get();
    if (!one) return lost;  // writeAny refuses, or a plugin's format says what it cannot hold
    if (tf.kind() != one->kind()) lost << tr("the kind \"%1\": it is written as its 1D table (%2 points)").arg(tf.kind()).arg(one->points().size());
    if (one->field() != 0) lost << tr("which field it colours (field %1): the file applies to the first field").arg(one->field());
    if (one->tableSize() != TransferFunction1D::kDefaultTableSize && format != Format::ImageVis3D)
        lost << tr("the lookup table size (%1 entries)").arg(one->tableSize());
    switch (format) {
        case Format::ImageVis3D:
            lost << tr("the control points: the file holds a table, one entry per data unit up to 4096, without data units");
            break;
        case Format::Voreen: lost << tr("precision: colours and opacities are stored in steps of 1/255"); break;
        case Format::Inviwo:
            lost << tr("the data units: positions are stored as fractions of [%1, %2]").arg(fmt(one->range().min), fmt(one->range().max));
            break;
        default: break;
    }
    return lost;
}

std::unique_ptr<TransferFunction> TfFormats::readAny(const QString& path, std::optional<ValueRange> range, QString* error,
                                                     std::optional<Format> format, const QString& paraViewMap) {
    if (!paraViewMap.isEmpty()) return readParaViewMap(path, paraViewMap, range, error);
    if (!format)
        if (const auto kindFormat = KindFileFormat::forPath(path)) return readWith(*kindFormat, path, error);
    if (!format) format = formatForPath(path);
    if (format == Format::Native) {
        QFile file(path);
        if (file.open(QIODevice::ReadOnly) && file.size() <= 64 * 1024 * 1024) {
            const QJsonDocument doc = QJsonDocument::fromJson(file.readAll());
            const QString kind = doc.object().value("kind").toString();
            if (doc.isObject() && !kind.isEmpty() && kind != TransferFunction1D::kindName()) {
                QString why;
                auto tf = TransferFunction::fromJson(doc.object(), &why);
                if (!tf && error)
                    *error = TransferFunction::isKindRegistered(kind)
                                 ? tr("%1: %2").arg(path, why)
                                 : tr("%1: the transfer function kind \"%2\" is provided by a plugin that is not loaded.").arg(path, kind);
                return tf;
            }
        }
    }
    const auto separable = SeparableGradientKind::current();
    if ((format == Format::SlicerVp || format == Format::SlicerJson) && separable) {
        // Slicer's gradient opacity, when it does something, makes the TF separable: a 1D TF
        // over the value times an opacity over the gradient magnitude, in the kind a plugin
        // registered for that. Without one it is dropped, as Slicer's own 1D export would.
        QFile file(path);
        if (file.open(QIODevice::ReadOnly) && file.size() <= 64 * 1024 * 1024) {
            const QByteArray data = file.readAll();
            GradientCurve gradient;
            QString why;
            std::unique_ptr<TransferFunction1D> one = format == Format::SlicerVp
                                                          ? parseSlicerVp(data, range, &why, &gradient)
                                                          : parseSlicerJson(QJsonDocument::fromJson(data), range, &why, &gradient);
            if (!one) {
                if (error) *error = tr("%1: %2").arg(path, why);
                return nullptr;
            }
            if (trivial(gradient)) return one;
            return separable->make(*one, gradient);
        }
    }
    return read(path, range, error, format);
}

// A TF's separable parts for Slicer (a 1D TF and a gradient opacity), through the kind that
// holds them; nullopt, with the reason, when it has more than Slicer can hold.
std::optional<std::pair<TransferFunction1D, GradientCurve>> slicerPartsOf(const TransferFunction& tf, QString& why) {
    const auto separable = SeparableGradientKind::current();
    if (separable && separable->kind == tf.kind())
        if (auto parts = separable->split(tf, &why)) return parts;
    why = TfFormats::tr(
              "3D Slicer holds a 1D TF with a gradient opacity; this TF of kind \"%1\" is more than that "
              "(save it as TF Designer .json).")
              .arg(tf.kind());
    return std::nullopt;
}

std::optional<SlicerShading> TfFormats::slicerShading(const QString& path) {
    const auto format = formatForPath(path);
    if (format != Format::SlicerVp && format != Format::SlicerJson) return std::nullopt;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly) || file.size() > 64 * 1024 * 1024) return std::nullopt;
    const QByteArray data = file.readAll();
    return format == Format::SlicerVp ? shadingOfVp(data) : shadingOfSlicerJson(QJsonDocument::fromJson(data));
}

bool TfFormats::writeAny(const TransferFunction& tf, const QString& path, QString* error, std::optional<Format> format, const SlicerShading* shading,
                         const ClassifyContext* context) {
    if (!format)
        if (const auto kindFormat = KindFileFormat::forPath(path)) return writeWith(*kindFormat, tf, path, error);
    if (!format) format = formatForPath(path);
    // The native format keeps every kind as it is; other tools' take a 1D TF (or its table).
    if (format != Format::Native)
        if (const auto one = tf.toOneDimensional(context)) return write(*one, path, error, format, shading);
    if (format == Format::SlicerVp || format == Format::SlicerJson) {
        QString why;
        const auto parts = slicerPartsOf(tf, why);
        if (!parts) {
            if (error) *error = tr("%1: %2").arg(path, why);
            return false;
        }
        QSaveFile file(path);
        const QByteArray bytes = format == Format::SlicerVp ? writeSlicerVp(parts->first, &parts->second, shading)
                                                            : writeSlicerJson(parts->first, &parts->second, shading);
        if (!file.open(QIODevice::WriteOnly) || file.write(bytes) < 0 || !file.commit()) {
            if (error) *error = tr("%1: cannot be written (%2).").arg(path, file.errorString());
            return false;
        }
        return true;
    }
    if (format != Format::Native) {
        if (error)
            *error = tr("%1: only one-dimensional transfer functions can be written for other tools; this one is of kind \"%2\" "
                        "(save it as TF Designer .json).")
                         .arg(path, tf.kind());
        return false;
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(QJsonDocument(tf.toJson()).toJson(QJsonDocument::Indented)) < 0 || !file.commit()) {
        if (error) *error = tr("%1: cannot be written (%2).").arg(path, file.errorString());
        return false;
    }
    return true;
}

std::unique_ptr<TransferFunction> TfFormats::readWith(const KindFileFormat& format, const QString& path, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error) *error = tr("%1: cannot be read (%2).").arg(path, file.errorString());
        return nullptr;
    }
    if (file.size() > 256 * 1024 * 1024) {
        if (error) *error = tr("%1: %2 MiB is too large for a %3 file.").arg(path).arg(file.size() >> 20).arg(format.name);
        return nullptr;
    }
    QString why;
    auto tf = format.read ? format.read(file.readAll(), &why) : nullptr;
    if (!tf && error) *error = tr("%1 (%2): %3").arg(path, format.name, format.read ? why : tr("the format is written only"));
    return tf;
}

bool TfFormats::writeWith(const KindFileFormat& format, const TransferFunction& tf, const QString& path, QString* error) {
    if (tf.kind() != format.kind || !format.write) {
        if (error)
            *error = !format.write ? tr("%1: the %2 format is read only.").arg(path, format.name)
                                   : tr("%1: the %2 format holds transfer functions of kind \"%3\"; this one is of kind \"%4\".")
                                         .arg(path, format.name, format.kind, tf.kind());
        return false;
    }
    QString why;
    const std::optional<QByteArray> bytes = format.write(tf, &why);
    if (!bytes) {
        if (error) *error = tr("%1 (%2): %3").arg(path, format.name, why);
        return false;
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(*bytes) < 0 || !file.commit()) {
        if (error) *error = tr("%1: cannot be written (%2).").arg(path, file.errorString());
        return false;
    }
    return true;
}

QString TfFormats::describe(const TransferFunction& tf) {
    if (const auto one = tf.toOneDimensional(nullptr))  // the 1D kind, without classifying
        return tr("%1 points over [%2, %3]").arg(one->points().size()).arg(one->range().min).arg(one->range().max);
    return tr("kind %1").arg(tf.kind());
}

}  // namespace tfd
