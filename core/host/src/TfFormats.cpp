#include "tfd/TfFormats.h"
#include "formats/BuiltInFormats.h"

#include <QFile>
#include <QSaveFile>

#include <mutex>

namespace tfd {

namespace {

void registerBuiltInFormats() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (TfFileFormat f : {formats::nativeFormat(), formats::paraViewFormat(), formats::slicerVpFormat(), formats::slicerJsonFormat(),
                               formats::imageVis3DFormat(), formats::voreenFormat(), formats::inviwoFormat()})
            TfFileFormat::add(std::move(f));
    });
}

// Of formats claiming one file or name: the first that writes `tf`, else the first that writes at
// all (it says why it cannot), else the first; or, without a TF, the first that reads.
std::optional<TfFileFormat> choose(const std::vector<TfFileFormat>& candidates, const TransferFunction* tf, const ClassifyContext* context) {
    if (candidates.empty()) return std::nullopt;
    if (!tf) {
        for (const TfFileFormat& f : candidates)
            if (f.read) return f;
        return candidates.front();
    }
    for (const TfFileFormat& f : candidates)
        if (f.canWrite(*tf, context)) return f;
    for (const TfFileFormat& f : candidates)
        if (f.write) return f;
    return candidates.front();
}

QString knownSuffixes() {
    QStringList suffixes;
    for (const TfFileFormat& f : TfFileFormat::all())
        for (const QString& s : f.suffixes)
            if (!suffixes.contains(s)) suffixes << s;
    return suffixes.join(QStringLiteral(", "));
}

std::optional<TfFileFormat> resolve(const QString& path, const QString& formatName, const TransferFunction* tf, const ClassifyContext* context,
                                    QString* error) {
    auto format = formatName.isEmpty() ? TfFormats::formatForPath(path, tf, context) : TfFormats::formatByName(formatName, tf, context);
    if (!format && error)
        *error = formatName.isEmpty() ? TfFormats::tr("%1: unknown transfer function format (use %2).").arg(path, knownSuffixes())
                                      : TfFormats::tr("%1: unknown format \"%2\" (%3).").arg(path, formatName, TfFormats::formatNames().join(", "));
    return format;
}

std::unique_ptr<TransferFunction> parseWith(const TfFileFormat& format, const QByteArray& bytes, const TfReadOptions& options, QString* error) {
    if (!format.read) {
        if (error) *error = TfFormats::tr("the %1 format is written only.").arg(format.name);
        return nullptr;
    }
    return format.read(bytes, options, error);
}

std::optional<QByteArray> serialiseWith(const TfFileFormat& format, const TransferFunction& tf, const TfWriteOptions& options, QString* error) {
    if (!format.write) {
        if (error) *error = TfFormats::tr("the %1 format is read only.").arg(format.name);
        return std::nullopt;
    }
    if (!format.holds && tf.kind() != format.kind) {
        if (error)
            *error = TfFormats::tr("the %1 format holds transfer functions of kind \"%2\"; this one is of kind \"%3\".")
                         .arg(format.name, format.kind, tf.kind());
        return std::nullopt;
    }
    return format.write(tf, options, error);
}

}  // namespace

void TfFormats::registerBuiltIns() { registerBuiltInFormats(); }

std::optional<TfFileFormat> TfFormats::formatForPath(const QString& path, const TransferFunction* tf, const ClassifyContext* context) {
    registerBuiltInFormats();
    return choose(TfFileFormat::forPath(path), tf, context);
}

std::optional<TfFileFormat> TfFormats::formatByName(const QString& name, const TransferFunction* tf, const ClassifyContext* context) {
    registerBuiltInFormats();
    return choose(TfFileFormat::byName(name), tf, context);
}

QStringList TfFormats::formatNames() {
    registerBuiltInFormats();
    QStringList names;
    for (const TfFileFormat& f : TfFileFormat::all())
        if (!names.contains(f.name)) names << f.name;
    return names;
}

QStringList TfFormats::nameFilters() {
    registerBuiltInFormats();
    // The host's formats first, then the plugins' (while their kinds are registered); a plugin's
    // variant of a host format (Slicer with gradient opacity) shares its filter.
    std::vector<TfFileFormat> formats = TfFileFormat::all();
    std::stable_partition(formats.begin(), formats.end(), [](const TfFileFormat& f) { return f.kind.isEmpty(); });
    QStringList globs, filters, seen;
    for (const TfFileFormat& f : formats) {
        for (const QString& s : f.suffixes)
            if (const QString g = QStringLiteral("*") + s; !globs.contains(g)) globs << g;
        if (!seen.contains(f.name)) seen << f.name, filters << f.filter;
    }
    return QStringList{tr("All transfer functions (%1)").arg(globs.join(QLatin1Char(' ')))} + filters;
}

std::unique_ptr<TransferFunction> TfFormats::read(const QString& path, const TfReadOptions& options, QString* error, const QString& formatName) {
    const auto format = resolve(path, formatName, nullptr, nullptr, error);
    if (!format) return nullptr;
    const std::optional<QByteArray> bytes = readTfFile(path, error);
    if (!bytes) return nullptr;
    QString why;
    auto tf = parseWith(*format, *bytes, options, &why);
    if (!tf && error) *error = tr("%1 (%2): %3").arg(path, format->name, why);
    return tf;
}

bool TfFormats::write(const TransferFunction& tf, const QString& path, const TfWriteOptions& options, QString* error, const QString& formatName) {
    const auto format = resolve(path, formatName, &tf, options.context, error);
    if (!format) return false;
    QString why;
    const std::optional<QByteArray> bytes = serialiseWith(*format, tf, options, &why);
    if (!bytes) {
        if (error) *error = tr("%1 (%2): %3").arg(path, format->name, why);
        return false;
    }
    return writeTfFile(path, *bytes, error);
}

std::unique_ptr<TransferFunction> TfFormats::parse(const QByteArray& bytes, const QString& formatName, const TfReadOptions& options, QString* error) {
    const auto format = formatByName(formatName);
    if (!format) {
        if (error) *error = tr("unknown format \"%1\" (%2).").arg(formatName, formatNames().join(", "));
        return nullptr;
    }
    return parseWith(*format, bytes, options, error);
}

std::optional<QByteArray> TfFormats::serialise(const TransferFunction& tf, const QString& formatName, const TfWriteOptions& options, QString* error) {
    const auto format = formatByName(formatName, &tf, options.context);
    if (!format) {
        if (error) *error = tr("unknown format \"%1\" (%2).").arg(formatName, formatNames().join(", "));
        return std::nullopt;
    }
    return serialiseWith(*format, tf, options, error);
}

QStringList TfFormats::lostIn(const TransferFunction& tf, const TfFileFormat& format, const ClassifyContext* context) {
    return format.cannotHold ? format.cannotHold(tf, context) : QStringList{};
}

QString TfFormats::describe(const TransferFunction& tf) {
    if (const auto one = tf.toOneDimensional(nullptr))  // the 1D kind, without classifying
        return tr("%1 points over [%2, %3]").arg(one->points().size()).arg(one->range().min).arg(one->range().max);
    return tr("kind %1").arg(tf.kind());
}

std::optional<QByteArray> TfFormats::readTfFile(const QString& path, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error) *error = tr("%1: cannot be opened (%2).").arg(path, file.errorString());
        return std::nullopt;
    }
    if (file.size() > kMaxFileBytes) {
        if (error) *error = tr("%1: %2 bytes is too large for a transfer function.").arg(path).arg(file.size());
        return std::nullopt;
    }
    return file.readAll();
}

bool TfFormats::writeTfFile(const QString& path, const QByteArray& bytes, QString* error) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) < 0 || !file.commit()) {
        if (error) *error = tr("%1: cannot be written (%2).").arg(path, file.errorString());
        return false;
    }
    return true;
}

}  // namespace tfd
