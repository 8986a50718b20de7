#include "tfd/Session.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QSaveFile>
#include <QStandardPaths>

namespace tfd {

QJsonObject Session::toJson(const Document& doc, const QJsonObject& pluginStates, const QJsonObject& render) {
    QJsonObject volume{{"source", doc.volumeSource()}};
    if (const auto& v = doc.volume()) {
        const auto& d = v->dimensions();
        volume.insert("dimensions", QJsonArray{d[0], d[1], d[2]});
        if (v->fieldCount() > 0) volume.insert("type", scalarTypeName(v->primary().type()));
        volume.insert("checksum", doc.volumeChecksum());
    }
    if (const auto& crop = doc.sourceCrop()) {
        QJsonArray range;
        for (int i : *crop) range.append(i);
        volume.insert("crop", range);
    }
    QJsonObject json{{"format", kFormatName},
                     {"version", kFormatVersion},
                     {"volume", volume},
                     {"transferFunction", doc.transferFunction().toJson()},
                     {"view", doc.viewState().toJson()},
                     {"history", doc.history()->toJson()},
                     {"derived", doc.derived().persistentToJson()},
                     {"plugins", pluginStates}};
    if (!render.isEmpty()) json.insert("render", render);
    return json;
}

bool Session::save(const Document& doc, const QString& path, QString* error, const QJsonObject& pluginStates, const QJsonObject& render) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error) *error = tr("%1: cannot be written (%2).").arg(path, file.errorString());
        return false;
    }
    file.write(QJsonDocument(toJson(doc, pluginStates, render)).toJson(QJsonDocument::Compact));
    if (!file.commit()) {
        if (error) *error = tr("%1: saving failed (%2); the previous file is unchanged.").arg(path, file.errorString());
        return false;
    }
    return true;
}

std::optional<Session::Contents> Session::load(const QString& path, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error) *error = tr("%1: cannot be opened (%2).").arg(path, file.errorString());
        return std::nullopt;
    }
    QJsonParseError parseError;
    const QJsonDocument json = QJsonDocument::fromJson(file.readAll(), &parseError);
    if (!json.isObject()) {
        if (error) *error = tr("%1: not a TF Designer session (%2 at byte %3).").arg(path, parseError.errorString()).arg(parseError.offset);
        return std::nullopt;
    }
    QString why;
    auto contents = fromJson(json.object(), &why);
    if (!contents && error) *error = tr("%1: %2").arg(path, why);
    return contents;
}

std::optional<Session::Contents> Session::fromJson(const QJsonObject& json, QString* error) {
    auto fail = [&](const QString& why) -> std::optional<Contents> {
        if (error) *error = why;
        return std::nullopt;
    };
    if (json.value("format").toString() != QLatin1String(kFormatName)) return fail(tr("not a TF Designer session file."));
    const int version = json.value("version").toInt(0);
    if (version < 1) return fail(tr("the session has no valid format version."));
    if (version > kFormatVersion)
        return fail(tr("the session was written by a newer TF Designer (format %1; this version reads up to %2).").arg(version).arg(kFormatVersion));
    Contents c;
    c.volumeSource = json.value("volume").toObject().value("source").toString();
    c.volumeChecksum = json.value("volume").toObject().value("checksum").toString();
    if (json.value("volume").toObject().contains("crop")) {
        const QJsonArray range = json.value("volume").toObject().value("crop").toArray();
        std::array<int, 6> r{};
        bool ok = range.size() == 6;
        for (int i = 0; ok && i < 6; ++i) {
            ok = range[i].isDouble() && range[i].toInt(-1) >= 0;
            r[std::size_t(i)] = range[i].toInt();
        }
        if (!ok) return fail(tr("its volume crop is not six voxel indices."));
        c.volumeCrop = r;
    }
    QString why, note;
    c.tf = TransferFunction::fromJsonKeepingUnknown(json.value("transferFunction").toObject(), &why, &note);
    if (!c.tf) return fail(tr("its transfer function is broken: %1").arg(why));
    if (!note.isEmpty()) c.notes << note;
    c.view = ViewState::fromJson(json.value("view").toObject());
    c.history = json.value("history").toObject();
    // Check the history now, so that nothing is applied from a broken file.
    HistoryTree probe;
    if (!probe.fromJson(c.history, &why, &c.notes)) return fail(tr("its history tree is broken: %1").arg(why));
    c.derived = json.value("derived").toObject();
    c.plugins = json.value("plugins").toObject();
    c.render = json.value("render").toObject();
    return c;
}

QString Session::recoveryPath() {
    QString dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
    QDir().mkpath(dir);
    return dir + QStringLiteral("/recovery-%1.tfds").arg(QCoreApplication::applicationPid());
}

QStringList Session::orphanedRecoveryFiles() {
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
    QStringList out;
    static const QRegularExpression re(QStringLiteral("^recovery-(\\d+)\\.tfds$"));
    for (const QFileInfo& f : QDir(dir).entryInfoList({QStringLiteral("recovery-*.tfds")}, QDir::Files, QDir::Time)) {
        const auto m = re.match(f.fileName());
        if (!m.hasMatch()) continue;
        const qint64 pid = m.captured(1).toLongLong();
        // Linux: a live process has /proc/<pid>. Ours is never orphaned.
        if (pid == QCoreApplication::applicationPid() || QFileInfo::exists(QStringLiteral("/proc/%1").arg(pid))) continue;
        out << f.absoluteFilePath();
    }
    return out;
}

bool Session::cropAsSaved(const Contents& contents, Document& document, QString* error) {
    if (contents.volumeCrop == document.sourceCrop() || !document.volume()) return true;
    if (document.sourceCrop() || !contents.volumeCrop) {
        if (error) *error = tr("the open volume is cropped differently from the session's: open %1 again first.").arg(document.volumeSource());
        return false;
    }
    const auto& r = *contents.volumeCrop;
    const auto& d = document.volume()->dimensions();
    if (r[1] >= d[0] || r[3] >= d[1] || r[5] >= d[2] || r[0] > r[1] || r[2] > r[3] || r[4] > r[5]) {
        if (error) *error = tr("its volume crop does not fit %1 (%2 x %3 x %4 voxels).").arg(document.volumeSource()).arg(d[0]).arg(d[1]).arg(d[2]);
        return false;
    }
    document.cropVolume(tfd::cropVolume(*document.volume(), r), r, tr("Crop to box"));
    return true;
}

bool Session::apply(Contents contents, Document& document, QString* error, QStringList* notes) {
    QString why;
    if (!document.restoreState(std::move(contents.tf), contents.view, contents.history, contents.derived, &why, nullptr)) {
        if (error) *error = tr("the session cannot be applied: %1").arg(why);
        return false;
    }
    if (notes) *notes << contents.notes;
    return true;
}

}  // namespace tfd
