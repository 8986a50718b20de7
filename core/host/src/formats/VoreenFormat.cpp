#include "BuiltInFormats.h"
#include "tfd/TfFormats.h"

#include <QXmlStreamReader>
#include <QXmlStreamWriter>

#include <cmath>

// Voreen's .tfi: XML keys with intensities in [0, 1] of the domain and 8-bit colours; a split key
// is a jump. A normalised domain maps through the data range given on import.

namespace tfd::formats {

namespace {

std::unique_ptr<TransferFunction1D> parseVoreen(const QByteArray& data, const TfReadOptions& options, QString* error) {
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
    const bool normalised = domainLo == 0.0 && domainHi == 1.0;
    const ValueRange target = normalised && options.range ? *options.range : ValueRange{domainLo, domainHi};
    for (auto& p : pts) p.value = target.min + p.value * target.span();
    return makeTf(std::move(pts), options.range ? options.range : std::optional<ValueRange>(target));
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

}  // namespace

TfFileFormat voreenFormat() {
    OneDimensionalCodec c;
    c.name = QStringLiteral("voreen");
    c.suffixes = {QStringLiteral(".tfi")};
    c.filter = TfFormats::tr("Voreen (*.tfi)");
    c.parse = parseVoreen;
    c.serialise = [](const TransferFunction1D& tf, const TfWriteOptions&) { return writeVoreen(tf); };
    c.losses = [](const TransferFunction1D&) { return QStringList{TfFormats::tr("precision: colours and opacities are stored in steps of 1/255")}; };
    return oneDimensionalFormat(c);
}

}  // namespace tfd::formats
