// libFuzzer target for the raw-file name parser and the "raw:" source parser: any text in, a
// parameter set or a refusal out, never a crash.

#include "tfd/VolumeIO.h"

#include <QString>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QString text = QString::fromUtf8(reinterpret_cast<const char*>(data), qsizetype(size));
    bool complete = false;
    const auto guess = tfd::RawParameters::guessFromName(text, qint64(size) * 977, &complete);
    QString path;
    if (auto parsed = tfd::RawParameters::fromSource(guess.toSource(text), &path)) {
        if (parsed->dimensions != guess.dimensions || path != text) __builtin_trap();  // the source form must round-trip
    }
    tfd::RawParameters::fromSource(QStringLiteral("raw:") + text, &path);
    return 0;
}
