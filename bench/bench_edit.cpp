// The manual editor's hot path, measured: a freehand drag on a 1024-entry TF (edit + undo
// command merge + table), the GL frame that follows (TF upload + ray casting at 512 x 512), and
// saving a session with 200 snapshots. Prints one line per figure; run under Xvfb for the GL part.
#include "VolumeView.h"
#include "tfd/InteractionState.h"

#include "TfEdits.h"
#include "tfd/JobRunner.h"
#include "tfd/SamplePhantom.h"
#include "tfd/Session.h"
#include "tfd/VolumeIO.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QRandomGenerator>
#include <QTemporaryDir>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace tfd;
using namespace tfd::manual;

namespace {
double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
    app::VolumeView::requestSurfaceFormat();
    QApplication app(argc, argv);
    const int events = argc > 1 ? std::max(10, atoi(argv[1])) : 300;

    Document doc;
    doc.setVolume(SamplePhantom::create(), VolumeIO::sampleSource());
    TransferFunction1D start = *doc.transferFunction1D();
    start.setTableSize(1024);
    doc.restoreState(std::make_unique<TransferFunction1D>(start), doc.viewState());

    // 1. The drag: each mouse event sweeps a few bins, as a fast hand does.
    std::vector<double> editMs;
    QElapsedTimer t;
    const ValueRange r = start.range();
    for (int i = 0; i < events; ++i) {
        t.start();
        const double v0 = r.min + r.span() * (i % 200) / 200.0, v1 = v0 + r.span() / 200.0;
        auto edited = std::make_unique<TransferFunction1D>(
            manual::drawOpacity(*doc.transferFunction1D(), v0, float(i % 7) / 7.f, v1, float((i + 1) % 7) / 7.f));
        doc.editTransferFunction(std::move(edited), QStringLiteral("Draw"), EditPhase::Dragging);
        (void)doc.transferFunction1D()->table();  // what the renderer pulls next
        editMs.push_back(double(t.nsecsElapsed()) / 1e6);
    }
    doc.editTransferFunction(doc.transferFunction().clone(), QStringLiteral("Draw"), EditPhase::Finished);
    std::printf("edit_1024_entries_median_ms %.4f (undo steps after %d events: %d)\n", median(editMs), events, doc.undoStack()->count());

    // 2. The frame after an edit, at 512 x 512.
    InteractionState interaction(doc);
    JobRunner jobs;
    app::VolumeView view(&doc, &interaction, &jobs);
    view.resize(512, 512);
    view.show();
    // Wait until the GL context exists.
    QElapsedTimer wait;
    wait.start();
    while (!view.hasGL() && wait.elapsed() < 10000) app.processEvents();
    for (int i = 0; i < 3; ++i) (void)view.renderImage(QSize(512, 512));
    std::vector<double> frameMs, editToFrameMs;
    for (int i = 0; i < 15; ++i) {
        t.start();
        auto edited = std::make_unique<TransferFunction1D>(
            manual::drawOpacity(*doc.transferFunction1D(), r.min + 10.0 * i, 0.f, r.min + 10.0 * i + 30.0, 0.f));
        doc.editTransferFunction(std::move(edited), QStringLiteral("Draw"), EditPhase::Single);
        // The frame is drawn offscreen and read back: a little more than the on-screen frame costs.
        (void)view.renderImage(QSize(512, 512));
        editToFrameMs.push_back(double(t.nsecsElapsed()) / 1e6);
        t.start();
        (void)view.renderImage(QSize(512, 512));
        frameMs.push_back(double(t.nsecsElapsed()) / 1e6);
    }
    std::printf("gl_frame_512_median_ms %.2f (%s)\n", median(frameMs), qPrintable(view.glDescription()));
    // The preview drawn while a drag is in progress, and the unshaded full frame.
    auto timeFrames = [&](bool interactive) {
        std::vector<double> ms;
        for (int i = 0; i < 7; ++i) {
            t.start();
            (void)view.renderImage(QSize(512, 512), interactive);
            ms.push_back(double(t.nsecsElapsed()) / 1e6);
        }
        return median(ms);
    };
    std::printf("gl_frame_512_dragging_median_ms %.2f\n", timeFrames(true));
    view.setShading(false);
    std::printf("gl_frame_512_unshaded_median_ms %.2f\n", timeFrames(false));
    std::printf("gl_frame_512_unshaded_dragging_median_ms %.2f\n", timeFrames(true));
    view.setShading(true);
    std::printf("edit_to_frame_512_median_ms %.2f\n", median(editToFrameMs));

    // 3. A session with 200 snapshots.
    QRandomGenerator rng(3);
    for (int i = 0; i < 200; ++i) {
        QImage snapshot(192, 144, QImage::Format_RGB32);
        snapshot.fill(QColor::fromRgb(rng.generate()));
        for (int y = 0; y < 144; y += 3) snapshot.setPixel(int(rng.bounded(192)), y, rng.generate());
        doc.saveToHistory(snapshot);
    }
    QTemporaryDir dir;
    std::vector<double> saveMs;
    for (int i = 0; i < 3; ++i) {
        QString error;
        t.start();
        Session::save(doc, dir.filePath(QStringLiteral("s.tfds")), &error);
        saveMs.push_back(double(t.nsecsElapsed()) / 1e6);
    }
    std::printf("session_save_200_snapshots_median_ms %.1f (%lld bytes)\n", median(saveMs), QFileInfo(dir.filePath(QStringLiteral("s.tfds"))).size());
    return 0;
}
