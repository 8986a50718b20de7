// Movies: what MovieWriter writes is read back by FFmpeg's own demuxer and decoder (frame count,
// codec, size, a decoded pixel), PNG sequences by QImage; Movie::frames against the motions'
// definitions; Movie::make end to end on the sample, cancelled part-way (nothing left behind),
// and with its errors named.
#include "tfd/Movie.h"
#include "tfd/MovieWriter.h"
#include "tfd/Presets.h"
#include "tfd/SamplePhantom.h"
#include "tfd/TransferFunction1D.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
}

using namespace tfd;

namespace {

struct Decoded {
    QString codec;
    int width = 0, height = 0, frames = 0;
    int y = -1;            // luma at the centre of the first frame
    long long stored = 0;  // the container's frame count
};

// Reads a movie back with FFmpeg's demuxer and decoder: an independent check of the container
// and the stream, not of our writer's own bookkeeping.
Decoded decode(const QString& path) {
    Decoded out;
    AVFormatContext* format = nullptr;
    if (avformat_open_input(&format, QFile::encodeName(path).constData(), nullptr, nullptr) < 0) return out;
    avformat_find_stream_info(format, nullptr);
    const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (index < 0) {
        avformat_close_input(&format);
        return out;
    }
    const AVCodecParameters* par = format->streams[index]->codecpar;
    const AVCodec* codec = avcodec_find_decoder(par->codec_id);
    out.codec = QString::fromUtf8(avcodec_get_name(par->codec_id));
    out.stored = format->streams[index]->nb_frames;
    out.width = par->width;
    out.height = par->height;
    AVCodecContext* ctx = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(ctx, par);
    ctx->thread_count = 1;
    avcodec_open2(ctx, codec, nullptr);
    AVPacket* packet = av_packet_alloc();
    AVFrame* frame = av_frame_alloc();
    auto receive = [&] {
        while (avcodec_receive_frame(ctx, frame) == 0) {
            if (out.frames == 0) out.y = frame->data[0][(frame->height / 2) * frame->linesize[0] + frame->width / 2];
            ++out.frames;
        }
    };
    while (av_read_frame(format, packet) >= 0) {
        if (packet->stream_index == index) {
            // A full decoder answers EAGAIN: take its frames, then give the packet again.
            while (avcodec_send_packet(ctx, packet) == AVERROR(EAGAIN)) receive();
            receive();
        }
        av_packet_unref(packet);
    }
    avcodec_send_packet(ctx, nullptr);
    receive();
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&ctx);
    avformat_close_input(&format);
    return out;
}

QImage solid(QSize size, QColor colour) {
    QImage image(size, QImage::Format_RGB32);
    image.fill(colour);
    return image;
}

class CancelAfter final : public JobControl {
public:
    explicit CancelAfter(double fraction) : m_at(fraction) {}
    void setProgress(double f) override { m_cancelled = m_cancelled || f >= m_at; }
    bool isCancelled() const override { return m_cancelled; }

private:
    double m_at;
    std::atomic<bool> m_cancelled{false};
};

MovieRequest sampleRequest(const QString& path) {
    MovieRequest q;
    auto volume = SamplePhantom::create(40);
    q.volume = volume;
    q.tf = defaultTransferFunction(*volume);
    q.frames = 12;
    q.render.size = QSize(96, 64);
    q.path = path;
    return q;
}

}  // namespace

class TestMovie : public QObject {
    Q_OBJECT
private slots:
    void mp4IsH264ThatFfmpegDecodes() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("grey.mp4"));
        MovieWriter w;
        QString error;
        QVERIFY2(w.open(path, QSize(65, 48), 25, &error), qPrintable(error));
        QCOMPARE(w.size(), QSize(64, 48));  // even, for 4:2:0
        for (int i = 0; i < 20; ++i) QVERIFY2(w.write(solid(QSize(65, 48), QColor(200, 200, 200)), &error), qPrintable(error));
        QVERIFY2(w.finish(&error), qPrintable(error));
        const Decoded d = decode(path);
        QCOMPARE(d.codec, QStringLiteral("h264"));
        QCOMPARE(d.width, 64);
        QCOMPARE(d.height, 48);
        QCOMPARE(d.stored, 20LL);
        QCOMPARE(d.frames, 20);  // the last frame too (MP4's edit list once cut it: frame durations)
        // Grey 200 is luma 16 + 219 * 200 / 255 = 188 in limited range.
        QVERIFY2(std::abs(d.y - 188) <= 3, qPrintable(QString::number(d.y)));
    }

    void webmIsVp9() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("dark.webm"));
        MovieWriter w;
        QString error;
        QVERIFY2(w.open(path, QSize(64, 64), 30, &error), qPrintable(error));
        for (int i = 0; i < 8; ++i) QVERIFY(w.write(solid(QSize(64, 64), QColor(30, 30, 30)), &error));
        QVERIFY2(w.finish(&error), qPrintable(error));
        const Decoded d = decode(path);
        QCOMPARE(d.codec, QStringLiteral("vp9"));
        QCOMPARE(d.frames, 8);
    }

    void pngSequencesByPatternOrFolder() {
        QTemporaryDir dir;
        MovieWriter w;
        QString error;
        QVERIFY(w.open(dir.filePath(QStringLiteral("shot-%03d.png")), QSize(20, 10), 30, &error));
        for (int i = 0; i < 3; ++i) QVERIFY(w.write(solid(QSize(20, 10), QColor(10 * i, 0, 0)), &error));
        QVERIFY(w.finish(&error));
        QCOMPARE(QImage(dir.filePath(QStringLiteral("shot-002.png"))).pixelColor(5, 5).red(), 20);
        MovieWriter f;
        QVERIFY(f.open(dir.filePath(QStringLiteral("frames")), QSize(20, 10), 30, &error));
        QVERIFY(f.write(solid(QSize(20, 10), Qt::blue), &error));
        QVERIFY(QFile::exists(dir.filePath(QStringLiteral("frames/frame-0000.png"))));
        QVERIFY(!MovieWriter::kindForPath(QStringLiteral("/tmp/out.avi"), &error));
        QVERIFY2(error.contains(QLatin1String("out.avi")) && error.contains(QLatin1String(".mp4")), qPrintable(error));
    }

    // A turntable with occlusion and shadows builds the grid once and sweeps it per frame: each
    // PNG frame is the single render of its view (the kit turning with the camera).
    void occlusionAndShadowsFollowEachFrame() {
        QTemporaryDir dir;
        MovieRequest q = sampleRequest(dir.filePath(QStringLiteral("frames")));
        q.frames = 3;
        q.render.shading = true;
        q.render.lighting = Lighting::preset(LightPreset::Studio);
        q.render.lighting.illumination = IlluminationTerms{true, 1.f, true, 1.f};
        NullJobControl control;
        QString error;
        QVERIFY2(Movie::make(q, control, &error), qPrintable(error));
        const std::vector<MovieFrame> frames = Movie::frames(q);
        RenderOptions plain = q.render;
        plain.lighting.illumination = IlluminationTerms{};
        for (int i = 0; i < 3; ++i) {
            const QImage frame(dir.filePath(QStringLiteral("frames/frame-%1.png").arg(i, 4, 10, QLatin1Char('0'))));
            const QImage single = renderVolume(*q.volume, *frames[std::size_t(i)].tf, frames[std::size_t(i)].view, q.render);
            QCOMPARE(frame.convertToFormat(QImage::Format_RGB32), single.convertToFormat(QImage::Format_RGB32));
            QVERIFY(single != renderVolume(*q.volume, *frames[std::size_t(i)].tf, frames[std::size_t(i)].view, plain));
        }
    }

    void framesFollowTheMotion() {
        MovieRequest q = sampleRequest({});
        q.start.camera.azimuth = 10.f;
        q.frames = 4;
        std::vector<MovieFrame> f = Movie::frames(q);
        QCOMPARE(f.size(), std::size_t(4));
        for (int i = 0; i < 4; ++i) QCOMPARE(f[std::size_t(i)].view.camera.azimuth, 10.f + 90.f * float(i));  // a loop: 360 is frame 0 again
        q.motion = MovieMotion::Elevation;
        q.degrees = 40;
        QCOMPARE(Movie::frames(q)[2].view.camera.elevation, q.start.camera.elevation + 20.f);
        q.motion = MovieMotion::ClipSweep;
        f = Movie::frames(q);
        QVERIFY(f.front().view.clip().enabled);
        QVERIFY(f.front().view.clip().offset > 0.f && f.back().view.clip().offset < 0.f);
        QCOMPARE(f.front().view.clip().offset, -f.back().view.clip().offset);
        // The crop sweep: the box's top face from where the box has it down to its bottom face,
        // the other faces kept; no box on: the whole volume's.
        q.motion = MovieMotion::CropSweep;
        q.start.crop = CropBox::fromVoxelRange({2, 20, 3, 21, 4, 16}, {24, 24, 24});
        f = Movie::frames(q);
        QCOMPARE(f.front().view.crop, q.start.crop);
        QCOMPARE(f.back().view.crop.upper.z(), q.start.crop.lower.z());
        QCOMPARE(f.back().view.crop.lower, q.start.crop.lower);
        QVERIFY(f[1].view.crop.upper.z() < f[0].view.crop.upper.z());
        q.start.crop = CropBox{};
        f = Movie::frames(q);
        QVERIFY(f.front().view.crop.enabled);
        QCOMPARE(f.front().view.crop.upper.z(), 1.f);
        QCOMPARE(f.back().view.crop.upper.z(), 0.f);
        QCOMPARE(Movie::motionByName(QStringLiteral("crop")), std::optional<MovieMotion>(MovieMotion::CropSweep));
        q.start = ViewState{};
        q.motion = MovieMotion::HistoryWalk;
        q.frames = 6;
        q.walk = {q.tf, std::make_shared<TransferFunction1D>(), q.tf};
        f = Movie::frames(q);
        QCOMPARE(f[0].tf, q.walk[0]);
        QCOMPARE(f[2].tf, q.walk[1]);
        QCOMPARE(f[5].tf, q.walk[2]);
    }

    void makesATurntableAndCancelsCleanly() {
        QTemporaryDir dir;
        MovieRequest q = sampleRequest(dir.filePath(QStringLiteral("turn.mp4")));
        q.legend = true;
        NullJobControl control;
        QString error;
        const auto result = Movie::make(q, control, &error);
        QVERIFY2(result, qPrintable(error));
        QCOMPARE(result->frames, 12);
        QVERIFY(result->renderSeconds > 0 && result->totalSeconds >= result->renderSeconds * 0.5);
        const Decoded d = decode(q.path);
        QCOMPARE(d.frames, 12);
        QCOMPARE(d.width, 96);

        q.path = dir.filePath(QStringLiteral("cancelled.mp4"));
        CancelAfter cancel(0.3);
        QVERIFY(!Movie::make(q, cancel, &error));
        QVERIFY2(error.contains(QLatin1String("Cancelled")), qPrintable(error));
        QVERIFY(!QFile::exists(q.path));  // nothing half-written left behind

        q.motion = MovieMotion::HistoryWalk;
        QVERIFY(!Movie::make(q, control, &error));
        QVERIFY2(error.contains(QLatin1String("history")), qPrintable(error));
    }
};

QTEST_MAIN(TestMovie)
#include "test_movie.moc"
