#pragma once
// The memory check every reader makes before allocating a volume: headers can claim sizes that
// would take the machine down, so the claim is compared with what the system has free.

#include <QString>

#include <cstddef>

namespace tfd::io {

struct MemoryError {
    QString message;
};

// tfd::availableMemory() (MemAvailable, or TFD_MEMORY_LIMIT_MB when set; 0 when unknown).
std::size_t availableMemory();

// Throws MemoryError naming `what`, the bytes needed and the bytes free, when `bytes` will not fit.
void checkMemory(std::size_t bytes, const QString& what);

}  // namespace tfd::io
