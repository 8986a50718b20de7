#pragma once
#include "tfd/tfmovie_export.h"
// Frames into a movie file, chosen by the file name: ".mp4" H.264 (libx264, yuv420p) in MP4,
// ".webm" VP9 (libvpx) in WebM, or a pattern with "%d" / "%04d" (or a folder) for numbered PNGs.
// FFmpeg's libraries do the encoding and the container; nothing is hand-written there.

#include <QCoreApplication>
#include <QImage>
#include <QString>

#include <memory>

namespace tfd {

class TFMOVIE_EXPORT MovieWriter {
    Q_DECLARE_TR_FUNCTIONS(tfd::MovieWriter)

public:
    enum class Kind { Mp4, WebM, PngSequence };
    // The kind a path asks for; nullopt (with a message naming the path) for others.
    static std::optional<Kind> kindForPath(const QString& path, QString* error);

    MovieWriter();
    ~MovieWriter();
    MovieWriter(const MovieWriter&) = delete;
    MovieWriter& operator=(const MovieWriter&) = delete;

    // Width and height are rounded down to even numbers for the video codecs' 4:2:0 chroma.
    bool open(const QString& path, QSize size, int framesPerSecond, QString* error);
    bool write(const QImage& frame, QString* error);  // scaled to the size when it differs
    bool finish(QString* error);                      // flushes the encoder, writes the trailer
    QSize size() const;
    int framesWritten() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

}  // namespace tfd
