#include "BuiltInFormats.h"
#include "tfd/TfFormats.h"

#include <QJsonObject>

namespace tfd::formats {

namespace {

QString notValidJson(const QJsonParseError& e) { return TfFormats::tr("not valid JSON (%1 at byte %2).").arg(e.errorString()).arg(e.offset); }

std::unique_ptr<TransferFunction> readNative(const QByteArray& bytes, const TfReadOptions& options, QString* error) {
    QJsonParseError e;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &e);
    if (doc.isNull()) {
        if (error) *error = notValidJson(e);
        return nullptr;
    }
    // ".json" is both ours and ParaView's: the content decides.
    if (holdsParaViewMaps(doc)) return readParaViewMap(doc, options, error);
    const QString kind = doc.object().value("kind").toString();
    if (!kind.isEmpty() && kind != TransferFunction1D::kindName()) {
        // A plugin's kind, read through its factory.
        if (!TransferFunction::isKindRegistered(kind)) {
            if (error) *error = TfFormats::tr("the transfer function kind \"%1\" is provided by a plugin that is not loaded.").arg(kind);
            return nullptr;
        }
        return TransferFunction::fromJson(doc.object(), error);
    }
    auto tf = TransferFunction1D::fromJson1D(doc.object(), error);
    if (tf && options.range) tf->setRange(*options.range);
    return tf;
}

}  // namespace

TfFileFormat nativeFormat() {
    TfFileFormat f;
    f.name = QStringLiteral("native");
    f.suffixes = {QStringLiteral(".json")};
    f.filter = TfFormats::tr("TF Designer (*.json)");
    f.read = readNative;
    f.holds = [](const TransferFunction&, const ClassifyContext*) { return true; };  // every kind, as it is
    f.write = [](const TransferFunction& tf, const TfWriteOptions&, QString*) -> std::optional<QByteArray> {
        return QJsonDocument(tf.toJson()).toJson(QJsonDocument::Indented);
    };
    return f;
}

}  // namespace tfd::formats
