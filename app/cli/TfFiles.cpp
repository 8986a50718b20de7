#include "TfFiles.h"
#include "CliOutput.h"
#include "tfd/TfFileDetails.h"

#include <QJsonDocument>
#include <QJsonObject>

namespace cli {

std::unique_ptr<tfd::TransferFunction> readTransferFunction(const QString& path, const QString& map, std::optional<tfd::ValueRange> range,
                                                            QString* error, const std::function<QString(const QString&)>& explainMissingKind) {
    if (map.isEmpty()) {
        const QStringList maps = tfd::paraViewMapNames(path);
        if (maps.size() > 1)
            err() << text("note: %1 holds %2 colour maps; reading the first, \"%3\" (choose one with --map: %4)")
                         .arg(path)
                         .arg(maps.size())
                         .arg(maps.first(), maps.join(QStringLiteral(", ")))
                  << Qt::endl;
    }
    auto tf = tfd::TfFormats::read(path, tfd::TfReadOptions{range, map}, error);
    if (!tf && explainMissingKind && error) {
        // A TF Designer file of a kind nobody registered: say which plugin it needs.
        const auto bytes = tfd::TfFormats::readTfFile(path, nullptr);
        const QString kind = bytes ? QJsonDocument::fromJson(*bytes).object().value(QStringLiteral("kind")).toString() : QString();
        if (!kind.isEmpty() && !tfd::TransferFunction::isKindRegistered(kind)) *error = text("%1: %2").arg(path, explainMissingKind(kind));
    }
    return tf;
}

void noteWhatIsLost(const tfd::TransferFunction& tf, const QString& path, const QString& formatName) {
    const auto format = formatName.isEmpty() ? tfd::TfFormats::formatForPath(path, &tf) : tfd::TfFormats::formatByName(formatName, &tf);
    if (!format) return;
    const QStringList lost = tfd::TfFormats::lostIn(tf, *format);
    if (!lost.isEmpty()) err() << text("note: %1 (%2) cannot hold %3").arg(path, format->name, lost.join(QStringLiteral("; "))) << Qt::endl;
}

}  // namespace cli
