#include "BuiltInFormats.h"
#include "tfd/ColourMaps.h"
#include "tfd/TfFileDetails.h"
#include "tfd/TfFormats.h"

#include <QJsonArray>
#include <QJsonObject>

#include <algorithm>
#include <cmath>

// ParaView's colour-map presets: one map or an array of them, each with RGBPoints (x, r, g, b) and
// Points (x, alpha, midpoint, sharpness). Maps are interpolated in their ColorSpace (RGB, HSV, Lab,
// Diverging, Step) with the opacity midpoints and sharpness honoured (ColourMaps.h), and come in
// as RGB points close enough to that curve; a preset file of several maps offers each by name.

namespace tfd::formats {

namespace {

std::optional<QJsonObject> findMap(const QJsonDocument& doc, const QString& name, QString* error) {
    if (!doc.isArray()) return doc.object();
    for (const auto& v : doc.array())
        if (v.isObject() && v.toObject().contains("RGBPoints") && (name.isEmpty() || v.toObject().value("Name").toString() == name))
            return v.toObject();
    if (error)
        *error = name.isEmpty() ? TfFormats::tr("ParaView colour maps: the file holds no map with \"RGBPoints\".")
                                : TfFormats::tr("ParaView colour maps: no map named \"%1\" (the file has: %2).")
                                      .arg(name, paraViewMapNames(doc).join(QStringLiteral(", ")));
    return std::nullopt;
}

QByteArray writeParaView(const TransferFunction1D& tf) {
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
    QJsonObject map{{"ColorSpace", "RGB"}, {"Name", QStringLiteral("TF Designer")}, {"RGBPoints", rgb}, {"Points", alpha}};
    return QJsonDocument(QJsonArray{map}).toJson(QJsonDocument::Indented);
}

}  // namespace

bool holdsParaViewMaps(const QJsonDocument& doc) { return doc.isArray() || doc.object().contains("RGBPoints"); }

std::unique_ptr<TransferFunction1D> readParaViewMap(const QJsonDocument& doc, const TfReadOptions& options, QString* error) {
    const std::optional<QJsonObject> found = findMap(doc, options.mapName, error);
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
    // Interpolated as ParaView does, then laid down as RGB points close enough that nobody can
    // tell: a Lab or diverging map does not come back as an RGB blend.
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
    return makeTf(linearise(ramp, opacity), options.range);
}

TfFileFormat paraViewFormat() {
    OneDimensionalCodec c;
    c.name = QStringLiteral("paraview");
    c.suffixes = {QStringLiteral(".pv.json"), QStringLiteral(".paraview.json")};
    c.filter = TfFormats::tr("ParaView colour map (*.pv.json *.json)");
    c.parse = [](const QByteArray& bytes, const TfReadOptions& options, QString* error) -> std::unique_ptr<TransferFunction1D> {
        QJsonParseError e;
        const QJsonDocument doc = QJsonDocument::fromJson(bytes, &e);
        if (doc.isNull()) {
            if (error) *error = TfFormats::tr("not valid JSON (%1 at byte %2).").arg(e.errorString()).arg(e.offset);
            return nullptr;
        }
        return readParaViewMap(doc, options, error);
    };
    c.serialise = [](const TransferFunction1D& tf, const TfWriteOptions&) { return writeParaView(tf); };
    return oneDimensionalFormat(c);
}

}  // namespace tfd::formats

namespace tfd {

QStringList paraViewMapNames(const QJsonDocument& doc) {
    QStringList names;
    const QJsonArray maps = doc.isArray() ? doc.array() : QJsonArray{doc.object()};
    for (const auto& v : maps)
        if (v.toObject().contains("RGBPoints")) names << v.toObject().value("Name").toString();
    return names;
}

QStringList paraViewMapNames(const QString& path) {
    if (!path.toLower().endsWith(QLatin1String(".json")) || path.toLower().endsWith(QLatin1String(".vp.json"))) return {};
    const std::optional<QByteArray> bytes = TfFormats::readTfFile(path, nullptr);
    if (!bytes) return {};
    const QJsonDocument doc = QJsonDocument::fromJson(*bytes);
    return formats::holdsParaViewMaps(doc) ? paraViewMapNames(doc) : QStringList{};
}

}  // namespace tfd
