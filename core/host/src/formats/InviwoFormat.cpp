#include "BuiltInFormats.h"
#include "tfd/TfFormats.h"

#include <QXmlStreamReader>
#include <QXmlStreamWriter>

// Inviwo's TF (TransferFunction serialised as an "InviwoWorkspace" version 2): points with a
// position and an RGBA colour, positions relative to the data range (type 0) or in data units
// (type 1). Inviwo's older files ("InviwoTreeData", <dataPoints><point><pos x y/>) are read too.

namespace tfd::formats {

namespace {

std::unique_ptr<TransferFunction1D> parseInviwo(const QByteArray& data, const TfReadOptions& options, QString* error) {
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
        const ValueRange target = options.range.value_or(ValueRange{0.0, 1.0});
        for (auto& p : pts) p.value = target.min + p.value * target.span();
    }
    return makeTf(std::move(pts), options.range);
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

TfFileFormat inviwoFormat() {
    OneDimensionalCodec c;
    c.name = QStringLiteral("inviwo");
    c.suffixes = {QStringLiteral(".itf")};
    c.filter = TfFormats::tr("Inviwo (*.itf)");
    c.parse = parseInviwo;
    c.serialise = [](const TransferFunction1D& tf, const TfWriteOptions&) { return writeInviwo(tf); };
    c.losses = [](const TransferFunction1D& tf) {
        return QStringList{
            TfFormats::tr("the data units: positions are stored as fractions of [%1, %2]").arg(fmt(tf.range().min), fmt(tf.range().max))};
    };
    return oneDimensionalFormat(c);
}

}  // namespace tfd::formats
