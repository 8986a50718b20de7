#include "BandsFileFormat.h"
#include "BandsTransferFunction.h"

#include <QCoreApplication>

namespace example {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("example::BandsFileFormat", text); }

std::unique_ptr<tfd::TransferFunction> readCsv(const QByteArray& bytes, const tfd::TfReadOptions& /*options*/, QString* error) {
    auto fail = [&](const QString& why) -> std::unique_ptr<tfd::TransferFunction> {
        if (error) *error = why;
        return nullptr;
    };
    std::optional<tfd::ValueRange> range;
    std::vector<Band> bands;
    int lineNumber = 0;
    for (const QByteArray& raw : bytes.split('\n')) {
        ++lineNumber;
        const QString line = QString::fromUtf8(raw).trimmed();
        if (line.isEmpty()) continue;
        if (line.startsWith(QLatin1String("# range"))) {
            const QStringList mm = line.mid(7).split(QLatin1Char(' '), Qt::SkipEmptyParts);
            bool ok1 = false, ok2 = false;
            if (mm.size() == 2) range = tfd::ValueRange{mm[0].toDouble(&ok1), mm[1].toDouble(&ok2)};
            if (!ok1 || !ok2 || !(range->span() > 0)) return fail(tr("line %1: \"# range MIN MAX\" needs MIN < MAX.").arg(lineNumber));
            continue;
        }
        if (line.startsWith(QLatin1Char('#'))) continue;
        const QStringList f = line.split(QLatin1Char(','));
        bool ok[3] = {};
        Band b;
        if (f.size() == 4) b = {f[0].toDouble(&ok[0]), f[1].toDouble(&ok[1]), QColor(f[2].trimmed()), f[3].toFloat(&ok[2])};
        if (f.size() != 4 || !ok[0] || !ok[1] || !ok[2] || !(b.width > 0) || !b.colour.isValid() || !(b.opacity >= 0.f && b.opacity <= 1.f))
            return fail(tr("line %1: a band is \"centre,width,#rrggbb,opacity\" with a positive width and an opacity from 0 to 1.").arg(lineNumber));
        bands.push_back(b);
    }
    if (!range) return fail(tr("no \"# range MIN MAX\" line: not a bands table."));
    return std::make_unique<BandsTransferFunction>(*range, std::move(bands));
}

std::optional<QByteArray> writeCsv(const tfd::TransferFunction& tf, const tfd::TfWriteOptions& /*options*/, QString* error) {
    const auto* bands = dynamic_cast<const BandsTransferFunction*>(&tf);  // the plugin's own kind
    if (!bands) {
        if (error) *error = tr("only a bands TF can be written as a bands table.");
        return std::nullopt;
    }
    QByteArray out = QStringLiteral("# range %1 %2\n").arg(bands->range().min, 0, 'g', 17).arg(bands->range().max, 0, 'g', 17).toUtf8();
    for (const Band& b : bands->bands())
        out += QStringLiteral("%1,%2,%3,%4\n")
                   .arg(b.centre, 0, 'g', 17)
                   .arg(b.width, 0, 'g', 17)
                   .arg(b.colour.name())
                   .arg(double(b.opacity), 0, 'g', 9)
                   .toUtf8();
    return out;
}

}  // namespace

tfd::TfFileFormat bandsCsvFormat() {
    tfd::TfFileFormat f;
    f.name = QStringLiteral("bands-csv");
    f.kind = BandsTransferFunction::kindName();
    f.suffixes = {QStringLiteral(".bands.csv")};
    f.filter = tr("Bands table (*.bands.csv)");
    f.read = readCsv;
    f.write = writeCsv;
    return f;
}

}  // namespace example
