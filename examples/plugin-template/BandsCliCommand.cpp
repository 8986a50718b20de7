#include "BandsCliCommand.h"
#include "BandsTransferFunction.h"
#include "EdgeBandsTransferFunction.h"

#include <QCommandLineParser>
#include <QFile>
#include <QJsonDocument>

namespace example {

namespace {

bool writeJson(const QJsonObject& json, const QString& path, QTextStream& err) {
    QFile f(path);
    if (f.open(QIODevice::WriteOnly) && f.write(QJsonDocument(json).toJson()) > 0) return true;
    err << QStringLiteral("%1: cannot be written (%2).").arg(path, f.errorString()) << Qt::endl;
    return false;
}

std::optional<Band> parseBand(const QString& text) {
    const QStringList parts = text.split(QLatin1Char(':'));
    if (parts.size() != 4) return std::nullopt;
    bool ok1 = false, ok2 = false, ok3 = false;
    Band b{parts[0].toDouble(&ok1), parts[1].toDouble(&ok2), QColor(parts[2]), parts[3].toFloat(&ok3)};
    if (!ok1 || !ok2 || !ok3 || !(b.width > 0) || !b.colour.isValid() || b.opacity < 0.f || b.opacity > 1.f) return std::nullopt;
    return b;
}

}  // namespace

int BandsCliCommand::run(const QStringList& arguments, tfd::CliContext& context) {
    QCommandLineParser parser;
    const QCommandLineOption volume(QStringLiteral("volume"), QStringLiteral("The volume whose range the TF spans."), QStringLiteral("PATH"));
    const QCommandLineOption range(QStringLiteral("range"), QStringLiteral("The range MIN,MAX."), QStringLiteral("MIN,MAX"));
    const QCommandLineOption band(QStringLiteral("band"), QStringLiteral("A band CENTRE:WIDTH:#RRGGBB:OPACITY (repeatable)."),
                                  QStringLiteral("band"));
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("The bands TF."), QStringLiteral("file"));
    const QCommandLineOption oneD(QStringLiteral("as-1d"), QStringLiteral("Also the same table as a 1D TF."), QStringLiteral("file"));
    const QCommandLineOption edge(QStringLiteral("edge"),
                                  QStringLiteral("Only on boundaries: an edge-bands TF whose opacity ramps up over the gradient magnitude "
                                                 "from FROM to TO (fractions of its largest value)."),
                                  QStringLiteral("FROM:TO"));
    parser.addOptions({volume, range, band, output, oneD, edge});
    if (!parser.parse(QStringList{name()} + arguments) || parser.value(output).isEmpty() || parser.values(band).isEmpty()) {
        context.err() << (parser.errorText().isEmpty() ? QStringLiteral("usage: tfdesigner-cli ") + synopsis() : parser.errorText()) << Qt::endl;
        return 2;
    }
    tfd::ValueRange r;
    if (parser.isSet(range)) {
        const QStringList mm = parser.value(range).split(QLatin1Char(','));
        r = {mm.value(0).toDouble(), mm.value(1).toDouble()};
        if (!(r.span() > 0)) {
            context.err() << QStringLiteral("--range needs MIN,MAX with MIN < MAX.") << Qt::endl;
            return 2;
        }
    } else {
        const auto v = context.openVolume(parser.value(volume));
        if (!v) return 1;
        r = v->primary().range();
    }
    std::vector<Band> bands;
    for (const QString& text : parser.values(band)) {
        const auto b = parseBand(text);
        if (!b) {
            context.err() << QStringLiteral("\"%1\" is not a band CENTRE:WIDTH:#RRGGBB:OPACITY.").arg(text) << Qt::endl;
            return 2;
        }
        bands.push_back(*b);
    }
    const BandsTransferFunction tf(r, std::move(bands));
    if (parser.isSet(edge)) {
        const QStringList ft = parser.value(edge).split(QLatin1Char(':'));
        bool ok1 = false, ok2 = false;
        const EdgeRamp ramp{ft.value(0).toDouble(&ok1), ft.value(1).toDouble(&ok2)};
        if (ft.size() != 2 || !ok1 || !ok2 || ramp.from < 0 || ramp.to < ramp.from || ramp.to > 1) {
            context.err() << QStringLiteral("--edge needs FROM:TO with 0 <= FROM <= TO <= 1.") << Qt::endl;
            return 2;
        }
        if (!writeJson(EdgeBandsTransferFunction(tf, ramp).toJson(), parser.value(output), context.err())) return 1;
    } else if (!writeJson(tf.toJson(), parser.value(output), context.err())) {
        return 1;
    }
    if (parser.isSet(oneD)) {
        // The SDK's 1D kind holding exactly this table: one point per bin centre.
        tfd::TransferFunction1D one(r, BandsTransferFunction::kTableSize);
        one.setTable(tf.table());
        if (!writeJson(one.toJson(), parser.value(oneD), context.err())) return 1;
    }
    context.out() << QStringLiteral("%1: %2 band(s) over [%3, %4]").arg(parser.value(output)).arg(tf.bands().size()).arg(r.min).arg(r.max)
                  << Qt::endl;
    return 0;
}

}  // namespace example
