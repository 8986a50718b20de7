// Movie export (issue 18): a 360-frame 512 x 512 turntable of the built-in sample, once as its
// frames alone (rendered, then dropped) and once as the movie (rendered and encoded to MP4/H.264
// and to WebM/VP9, the encoder on its own thread one frame behind). The target: the movie in at
// most 1.2x the time of its frames alone. Arguments: [frames] [size].
#include "tfd/CpuRenderer.h"
#include "tfd/Movie.h"
#include "tfd/Presets.h"
#include "tfd/SamplePhantom.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QGuiApplication>

#include <cstdio>

using namespace tfd;

int main(int argc, char** argv) {
    QGuiApplication app(argc, argv);  // fonts, should a legend be asked for
    const int frames = argc > 1 ? std::atoi(argv[1]) : 360;
    const int side = argc > 2 ? std::atoi(argv[2]) : 512;
    MovieRequest q;
    q.volume = SamplePhantom::create();
    q.tf = defaultTransferFunction(*q.volume);
    q.frames = frames;
    q.render.size = QSize(side, side);
    const auto& d = q.volume->dimensions();
    std::printf("movie: %d frames of %d x %d, the sample %d x %d x %d, CPU reference renderer\n", frames, side, side, d[0], d[1], d[2]);

    NullJobControl control;
    QElapsedTimer t;
    t.start();
    for (const MovieFrame& f : Movie::frames(q)) {
        const QImage image = renderVolume(*q.volume, *f.tf, f.view, q.render, &control);
        if (image.isNull()) return 1;
    }
    const double alone = double(t.nsecsElapsed()) * 1e-9;
    std::printf("  frames alone       %7.2f s  (%.1f ms/frame)\n", alone, 1000.0 * alone / frames);
    for (const char* name : {"movie.mp4", "movie.webm"}) {
        q.path = QDir::temp().filePath(QString::fromLatin1(name));
        QString error;
        const auto result = Movie::make(q, control, &error);
        if (!result) {
            std::printf("  %s: %s\n", name, qPrintable(error));
            return 1;
        }
        std::printf("  %-18s %7.2f s  %.3fx the frames alone (target <= 1.2x), %lld KiB\n", name, result->totalSeconds, result->totalSeconds / alone,
                    QFileInfo(q.path).size() / 1024);
        QFile::remove(q.path);
    }
    return 0;
}
