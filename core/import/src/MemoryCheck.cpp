#include "MemoryCheck.h"

#include "tfd/Volume.h"

#include <QCoreApplication>

namespace tfd::io {

namespace {
QString tr(const char* s) { return QCoreApplication::translate("tfd::io", s); }
QString megabytes(std::size_t bytes) { return QString::number(double(bytes) / (1024.0 * 1024.0), 'f', 0); }
}  // namespace

std::size_t availableMemory() { return tfd::availableMemory(); }

void checkMemory(std::size_t bytes, const QString& what) {
    const std::size_t free = availableMemory();
    // Leave a tenth for the renderer's copies and the rest of the system.
    if (free > 0 && bytes > free / 10 * 9)
        throw MemoryError{tr("%1: the volume needs %2 MB, but only %3 MB of memory are free.").arg(what, megabytes(bytes), megabytes(free))};
}

}  // namespace tfd::io
