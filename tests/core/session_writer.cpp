// Test helper: saves a large session (200 history snapshots) to argv[1] over and over, printing
// "saved N" after each save, until killed. test_session kills it mid-write.
#include "tfd/SamplePhantom.h"
#include "tfd/Session.h"
#include "tfd/TransferFunction1D.h"
#include "tfd/VolumeIO.h"

#include <QCoreApplication>
#include <QImage>
#include <QRandomGenerator>

#include <cstdio>

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    if (argc < 2) return 2;
    tfd::Document doc;
    doc.setVolume(tfd::SamplePhantom::create(16), tfd::VolumeIO::sampleSource(16));
    QRandomGenerator rng(1);
    for (int i = 0; i < 200; ++i) {
        QImage snapshot(192, 144, QImage::Format_RGB32);
        for (int y = 0; y < snapshot.height(); ++y)
            for (int x = 0; x < snapshot.width(); ++x) snapshot.setPixel(x, y, rng.generate());  // incompressible
        doc.saveToHistory(snapshot, QStringLiteral("node %1").arg(i));
    }
    for (int n = 1;; ++n) {
        QString error;
        if (!tfd::Session::save(doc, QString::fromLocal8Bit(argv[1]), &error)) {
            std::fprintf(stderr, "%s\n", qPrintable(error));
            return 1;
        }
        std::printf("saved %d\n", n);
        std::fflush(stdout);
    }
}
