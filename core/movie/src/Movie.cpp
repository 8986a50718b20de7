#include "tfd/Movie.h"
#include "tfd/ColourLegend.h"
#include "tfd/DerivedData.h"
#include "tfd/MovieWriter.h"
#include "tfd/TransferFunction1D.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace tfd {

namespace {

// Frames handed from the renderer to the encoder: at most two waiting, so memory stays small
// and the renderer never runs far ahead.
class FrameQueue {
public:
    void push(QImage image) {
        std::unique_lock lock(m_mutex);
        m_space.wait(lock, [&] { return m_frames.size() < 2 || m_closed; });
        m_frames.push_back(std::move(image));
        m_ready.notify_one();
    }
    std::optional<QImage> pop() {
        std::unique_lock lock(m_mutex);
        m_ready.wait(lock, [&] { return !m_frames.empty() || m_closed; });
        if (m_frames.empty()) return std::nullopt;
        QImage image = std::move(m_frames.front());
        m_frames.pop_front();
        m_space.notify_one();
        return image;
    }
    void close() {
        std::lock_guard lock(m_mutex);
        m_closed = true;
        m_ready.notify_all();
        m_space.notify_all();
    }

private:
    std::mutex m_mutex;
    std::condition_variable m_ready, m_space;
    std::deque<QImage> m_frames;
    bool m_closed = false;
};

void removeOutput(const QString& path) {
    if (MovieWriter::kindForPath(path, nullptr) != MovieWriter::Kind::PngSequence) QFile::remove(path);
}

}  // namespace

std::optional<MovieMotion> Movie::motionByName(const QString& name) {
    if (name == QLatin1String("azimuth")) return MovieMotion::Azimuth;
    if (name == QLatin1String("elevation")) return MovieMotion::Elevation;
    if (name == QLatin1String("clip")) return MovieMotion::ClipSweep;
    if (name == QLatin1String("crop")) return MovieMotion::CropSweep;
    if (name == QLatin1String("history")) return MovieMotion::HistoryWalk;
    return std::nullopt;
}

std::vector<MovieFrame> Movie::frames(const MovieRequest& q) {
    std::vector<MovieFrame> out;
    const int n = std::max(1, q.frames);
    const float radius = q.volume ? VolumeFrame(*q.volume).radius : 1.f;
    for (int i = 0; i < n; ++i) {
        MovieFrame f{q.start, q.tf};
        // A turn of `degrees` ends where the next frame would be the first again (a loop).
        const double t = double(i) / n, along = n > 1 ? double(i) / (n - 1) : 0.0;
        switch (q.motion) {
            case MovieMotion::Azimuth: f.view.camera.azimuth = float(q.start.camera.azimuth + q.degrees * t); break;
            case MovieMotion::Elevation: f.view.camera.elevation = float(q.start.camera.elevation + q.degrees * t); break;
            case MovieMotion::ClipSweep:
                // From nothing removed to everything removed, along the plane's normal.
                f.view.clip().enabled = true;
                f.view.clip().offset = float(radius * (1.0 - 2.0 * along));
                break;
            case MovieMotion::CropSweep: {
                CropBox& box = f.view.crop;
                if (!box.enabled) box = CropBox{true, true, {0.f, 0.f, 0.f}, {1.f, 1.f, 1.f}};
                box = box.normalised();
                box.keepInside = true;
                box.upper.setZ(float(double(box.upper.z()) - double(box.upper.z() - box.lower.z()) * along));
                break;
            }
            case MovieMotion::HistoryWalk:
                if (!q.walk.empty()) f.tf = q.walk[std::min(q.walk.size() - 1, std::size_t(t * double(q.walk.size())))];
                break;
        }
        out.push_back(std::move(f));
    }
    return out;
}

std::optional<MovieResult> Movie::make(const MovieRequest& q, JobControl& control, QString* error) {
    auto fail = [&](const QString& why) -> std::optional<MovieResult> {
        if (error) *error = why;
        return std::nullopt;
    };
    if (!q.volume) return fail(tr("A movie needs a volume."));
    if (q.frames < 1 || q.frames > 100000) return fail(tr("A movie has 1 to 100000 frames (asked: %1).").arg(q.frames));
    if (q.motion == MovieMotion::HistoryWalk && q.walk.empty())
        return fail(tr("A walk through the history needs saved nodes; the history is empty."));
    if (q.motion != MovieMotion::HistoryWalk && !q.tf) return fail(tr("A movie needs a transfer function."));
    const std::vector<MovieFrame> frames = Movie::frames(q);

    // What the TFs read (a 2D TF's gradient magnitude) is computed once, before the first frame.
    DerivedData derived;
    derived.reset(q.volume);
    try {
        // Once per distinct TF: a turntable has one, a history walk one per node.
        const TransferFunction* last = nullptr;
        for (const MovieFrame& f : frames)
            if (f.tf && f.tf.get() != last) {
                f.tf->prepare({q.volume, &derived, nullptr});
                last = f.tf.get();
            }
    } catch (const std::exception& e) {
        return fail(QString::fromUtf8(e.what()));
    }

    MovieWriter writer;
    QString why;
    if (!writer.open(q.path, q.render.size, q.framesPerSecond, &why)) return fail(why);

    // The encoder on its own thread, one frame behind the renderer.
    FrameQueue queue;
    QString encodeError;
    std::thread encoder([&] {
        while (std::optional<QImage> image = queue.pop())
            if (encodeError.isEmpty() && !writer.write(*image, &encodeError)) queue.close();
    });
    QElapsedTimer total, frameClock;
    total.start();
    MovieResult result;
    QString renderError;
    // Occlusion and shadows: the grid once per TF and cut (a turntable builds it once; only the
    // key light's sweep follows the camera), not once per frame.
    const bool lit = q.render.shading && q.render.blend == BlendMode::Composite && q.render.lighting.illumination.any();
    std::optional<IlluminationGrid> grid;
    const TransferFunction* gridTf = nullptr;
    ViewState gridCut;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        if (control.isCancelled()) break;
        frameClock.start();
        RenderOptions options = q.render;
        if (lit) {
            const ViewState& v = frames[i].view;
            if (!grid || gridTf != frames[i].tf.get() || !(gridCut.crop == v.crop) || !(gridCut.clipping == v.clipping)) {
                grid = IlluminationGrid::build(*q.volume, frames[i].tf->classification({*q.volume, &derived}), v, IlluminationGrid::kFullCells,
                                               &control);
                gridTf = frames[i].tf.get();
                gridCut = v;
            }
            options.illumination = illuminationFor(*grid, *q.volume, v, q.render.lighting);
        }
        QImage image = renderVolume(*q.volume, *frames[i].tf, frames[i].view, options, &control, &derived, &renderError);
        if (image.isNull()) break;
        if (q.legend) paintColourLegend(image, *frames[i].tf, *q.volume);
        result.renderSeconds += double(frameClock.nsecsElapsed()) * 1e-9;
        queue.push(std::move(image));
        control.setProgress(double(i + 1) / double(frames.size()));
    }
    queue.close();
    encoder.join();
    const bool cancelled = control.isCancelled();
    QString finishError;
    const bool finished = writer.finish(&finishError);
    if (cancelled || !renderError.isEmpty() || !encodeError.isEmpty() || !finished) {
        removeOutput(q.path);
        return fail(cancelled                ? tr("Cancelled: %1 was not written.").arg(q.path)
                    : !renderError.isEmpty() ? renderError
                    : !encodeError.isEmpty() ? encodeError
                                             : finishError);
    }
    result.frames = writer.framesWritten();
    result.totalSeconds = double(total.nsecsElapsed()) * 1e-9;
    return result;
}

}  // namespace tfd
