#include "tfd/MovieWriter.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace tfd {

namespace {

QString averror(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return QString::fromUtf8(text);
}

// "%d", "%04d" and the like: the frame number goes there.
const QRegularExpression& framePattern() {
    static const QRegularExpression re(QStringLiteral("%0?(\\d*)d"));
    return re;
}

}  // namespace

struct MovieWriter::Impl {
    Kind kind = Kind::Mp4;
    QString path;
    QSize size;
    int frames = 0;
    // PNG sequences: the pattern, with %0Nd for the number.
    QString pattern;
    // FFmpeg
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVStream* stream = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* scale = nullptr;
    bool headerWritten = false;

    ~Impl() { release(); }
    void release() {
        sws_freeContext(scale);
        scale = nullptr;
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&codec);
        if (format) {
            if (format->pb) avio_closep(&format->pb);
            avformat_free_context(format);
            format = nullptr;
        }
    }

    // Moves every packet the encoder has ready into the file.
    bool drain(QString* error) {
        for (;;) {
            const int r = avcodec_receive_packet(codec, packet);
            if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return true;
            if (r < 0) {
                if (error) *error = MovieWriter::tr("%1: the encoder failed (%2).").arg(path, averror(r));
                return false;
            }
            // Every frame lasts one tick of the codec's 1/fps clock. FFmpeg 5.1's encoders leave the
            // duration 0, and MP4's edit list then cuts the last frame off.
            if (packet->duration <= 0) packet->duration = 1;
            av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            const int w = av_interleaved_write_frame(format, packet);
            if (w < 0) {
                if (error) *error = MovieWriter::tr("%1: cannot be written (%2).").arg(path, averror(w));
                return false;
            }
        }
    }
};

std::optional<MovieWriter::Kind> MovieWriter::kindForPath(const QString& path, QString* error) {
    const QString p = path.toLower();
    if (p.endsWith(QLatin1String(".mp4"))) return Kind::Mp4;
    if (p.endsWith(QLatin1String(".webm"))) return Kind::WebM;
    if (p.contains(framePattern()) || QFileInfo(path).isDir() || QFileInfo(path).suffix().isEmpty()) return Kind::PngSequence;
    if (error) *error = tr("%1: a movie is .mp4 (H.264), .webm (VP9), or PNG frames (a folder, or a name with %04d).").arg(path);
    return std::nullopt;
}

MovieWriter::MovieWriter() : d(std::make_unique<Impl>()) {}
MovieWriter::~MovieWriter() = default;
QSize MovieWriter::size() const { return d->size; }
int MovieWriter::framesWritten() const { return d->frames; }

bool MovieWriter::open(const QString& path, QSize size, int framesPerSecond, QString* error) {
    const auto kind = kindForPath(path, error);
    if (!kind) return false;
    d->release();
    // FFmpeg's encoders report statistics on stderr at their default level; errors come back as
    // return codes and messages here.
    av_log_set_level(AV_LOG_ERROR);
    d->kind = *kind;
    d->path = path;
    d->frames = 0;
    d->headerWritten = false;
    if (size.width() < 2 || size.height() < 2 || framesPerSecond < 1 || framesPerSecond > 240) {
        if (error) *error = tr("%1: a movie needs at least 2 x 2 pixels and 1 to 240 frames per second.").arg(path);
        return false;
    }
    if (d->kind == Kind::PngSequence) {
        d->size = size;
        if (path.contains(framePattern())) {
            d->pattern = path;
        } else {
            if (!QDir().mkpath(path)) {
                if (error) *error = tr("%1: the folder cannot be made.").arg(path);
                return false;
            }
            d->pattern = QDir(path).filePath(QStringLiteral("frame-%04d.png"));
        }
        QDir().mkpath(QFileInfo(d->pattern).absolutePath());
        return true;
    }
    // 4:2:0 chroma needs even dimensions.
    d->size = QSize(size.width() & ~1, size.height() & ~1);
    const QByteArray file = QFile::encodeName(path);
    int r = avformat_alloc_output_context2(&d->format, nullptr, d->kind == Kind::Mp4 ? "mp4" : "webm", file.constData());
    const AVCodec* encoder = avcodec_find_encoder_by_name(d->kind == Kind::Mp4 ? "libx264" : "libvpx-vp9");
    if (r < 0 || !d->format || !encoder) {
        if (error)
            *error = !encoder ? tr("%1: this FFmpeg has no %2 encoder.")
                                    .arg(path, d->kind == Kind::Mp4 ? QStringLiteral("H.264 (libx264)") : QStringLiteral("VP9 (libvpx)"))
                              : tr("%1: %2").arg(path, averror(r));
        d->release();
        return false;
    }
    d->stream = avformat_new_stream(d->format, nullptr);
    d->codec = avcodec_alloc_context3(encoder);
    d->codec->width = d->size.width();
    d->codec->height = d->size.height();
    d->codec->time_base = AVRational{1, framesPerSecond};
    d->codec->framerate = AVRational{framesPerSecond, 1};
    d->codec->pix_fmt = AV_PIX_FMT_YUV420P;
    d->codec->gop_size = framesPerSecond;
    if (d->kind == Kind::Mp4) {
        // Visually lossless for renderings, fast enough to hide behind the renderer.
        av_opt_set(d->codec->priv_data, "preset", "veryfast", 0);
        av_opt_set(d->codec->priv_data, "crf", "18", 0);
    } else {
        av_opt_set(d->codec->priv_data, "deadline", "realtime", 0);
        av_opt_set(d->codec->priv_data, "cpu-used", "8", 0);
        av_opt_set(d->codec->priv_data, "crf", "30", 0);
        d->codec->bit_rate = 0;
    }
    if (d->format->oformat->flags & AVFMT_GLOBALHEADER) d->codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    r = avcodec_open2(d->codec, encoder, nullptr);
    if (r >= 0) r = avcodec_parameters_from_context(d->stream->codecpar, d->codec);
    d->stream->time_base = d->codec->time_base;
    if (r >= 0) r = avio_open(&d->format->pb, file.constData(), AVIO_FLAG_WRITE);
    if (r >= 0) r = avformat_write_header(d->format, nullptr);
    if (r < 0) {
        if (error) *error = tr("%1: cannot be written (%2).").arg(path, averror(r));
        d->release();
        return false;
    }
    d->headerWritten = true;
    d->frame = av_frame_alloc();
    d->frame->format = d->codec->pix_fmt;
    d->frame->width = d->size.width();
    d->frame->height = d->size.height();
    d->packet = av_packet_alloc();
    // QImage's RGB32 is B, G, R, A in memory on little-endian machines.
    d->scale = sws_getContext(d->size.width(), d->size.height(), Q_BYTE_ORDER == Q_LITTLE_ENDIAN ? AV_PIX_FMT_BGRA : AV_PIX_FMT_ARGB, d->size.width(),
                              d->size.height(), AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr, nullptr, nullptr);
    if (av_frame_get_buffer(d->frame, 0) < 0 || !d->scale) {
        if (error) *error = tr("%1: out of memory for the frame buffers.").arg(path);
        d->release();
        return false;
    }
    return true;
}

bool MovieWriter::write(const QImage& input, QString* error) {
    const QImage image = (input.size() == d->size ? input : input.scaled(d->size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation))
                             .convertToFormat(QImage::Format_RGB32);
    if (d->kind == Kind::PngSequence) {
        const auto m = framePattern().match(d->pattern);
        const int width = m.captured(1).isEmpty() ? 0 : m.captured(1).toInt();
        QString name = d->pattern;
        name.replace(m.capturedStart(), m.capturedLength(), QStringLiteral("%1").arg(d->frames, width, 10, QLatin1Char('0')));
        if (!image.save(name, "png")) {
            if (error) *error = tr("%1: cannot be written.").arg(name);
            return false;
        }
        ++d->frames;
        return true;
    }
    if (!d->codec) {
        if (error) *error = tr("%1: the movie is not open.").arg(d->path);
        return false;
    }
    if (av_frame_make_writable(d->frame) < 0) {
        if (error) *error = tr("%1: out of memory for a frame.").arg(d->path);
        return false;
    }
    const uint8_t* src[1] = {image.constBits()};
    const int stride[1] = {int(image.bytesPerLine())};
    sws_scale(d->scale, src, stride, 0, d->size.height(), d->frame->data, d->frame->linesize);
    d->frame->pts = d->frames;
    const int r = avcodec_send_frame(d->codec, d->frame);
    if (r < 0) {
        if (error) *error = tr("%1: the encoder refused a frame (%2).").arg(d->path, averror(r));
        return false;
    }
    ++d->frames;
    return d->drain(error);
}

bool MovieWriter::finish(QString* error) {
    if (d->kind == Kind::PngSequence) return true;
    if (!d->codec) return false;
    bool ok = avcodec_send_frame(d->codec, nullptr) >= 0 && d->drain(error);
    if (d->headerWritten) {
        const int r = av_write_trailer(d->format);
        if (r < 0 && ok) {
            if (error) *error = tr("%1: cannot be finished (%2).").arg(d->path, averror(r));
            ok = false;
        }
    }
    d->release();
    return ok;
}

}  // namespace tfd
