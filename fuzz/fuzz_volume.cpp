// libFuzzer target for the volume readers: the input becomes a file with the suffix this target
// was built for (TFD_FUZZ_SUFFIX), opened through VolumeIO::open as a user's file would be. Any
// outcome but a crash, a sanitizer report or a huge allocation (-malloc_limit_mb) is fine: bad
// input must come back as an error message.

#include "tfd/VolumeIO.h"

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QString>

#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const QString folder = QDir::temp().filePath(QStringLiteral("tfd-fuzz-%1").arg(getpid()));
    static const bool made = QDir().mkpath(folder);
    (void)made;
    const QString path = QDir(folder).filePath(QStringLiteral("input") + QStringLiteral(TFD_FUZZ_SUFFIX));
    {
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly)) return 0;
        file.write(reinterpret_cast<const char*>(data), qint64(size));
    }
    tfd::NullJobControl control;
    QString error;
    auto volume = tfd::VolumeIO::open(path, control, &error);
    if (!volume && error.isEmpty()) __builtin_trap();  // a refusal must say why
    return 0;
}
