#include "TfFiles.h"
#include "CliOutput.h"

namespace cli {

std::unique_ptr<tfd::TransferFunction> readTransferFunction(const QString& path, const QString& map, std::optional<tfd::ValueRange> range,
                                                            QString* error) {
    if (map.isEmpty()) {
        const QStringList maps = tfd::TfFormats::paraViewMapNames(path);
        if (maps.size() > 1)
            err() << text("note: %1 holds %2 colour maps; reading the first, \"%3\" (choose one with --map: %4)")
                         .arg(path)
                         .arg(maps.size())
                         .arg(maps.first(), maps.join(QStringLiteral(", ")))
                  << Qt::endl;
    }
    return tfd::TfFormats::readAny(path, range, error, std::nullopt, map);
}

void noteWhatIsLost(const tfd::TransferFunction& tf, const QString& path, std::optional<tfd::TfFormats::Format> format) {
    if (!format) format = tfd::TfFormats::formatForPath(path);
    if (!format) return;
    const QStringList lost = tfd::TfFormats::lostIn(tf, *format);
    if (!lost.isEmpty())
        err() << text("note: %1 (%2) cannot hold %3").arg(path, tfd::TfFormats::name(*format), lost.join(QStringLiteral("; "))) << Qt::endl;
}

}  // namespace cli
