#include "MemoryCheck.h"

#include <QCoreApplication>
#include <QFile>

namespace tfd::io {

namespace {
QString tr(const char* s) { return QCoreApplication::translate("tfd::io", s); }
QString megabytes(std::size_t bytes) { return QString::number(double(bytes) / (1024.0 * 1024.0), 'f', 0); }
}  // namespace

std::size_t availableMemory() {
    bool ok = false;
    const qulonglong limit = qEnvironmentVariable("TFD_MEMORY_LIMIT_MB").toULongLong(&ok);
    if (ok && limit > 0) return std::size_t(limit) << 20;
    QFile meminfo(QStringLiteral("/proc/meminfo"));
    if (!meminfo.open(QIODevice::ReadOnly)) return 0;
    for (const QByteArray& line : meminfo.readAll().split('\n'))
        if (line.startsWith("MemAvailable:")) return std::size_t(line.mid(13).trimmed().split(' ').value(0).toULongLong()) << 10;
    return 0;
}

void checkMemory(std::size_t bytes, const QString& what) {
    const std::size_t free = availableMemory();
    // Leave a tenth for the renderer's copies and the rest of the system.
    if (free > 0 && bytes > free / 10 * 9)
        throw MemoryError{tr("%1: the volume needs %2 MB, but only %3 MB of memory are free.").arg(what, megabytes(bytes), megabytes(free))};
}

}  // namespace tfd::io
