#include "tfd/HostContext.h"

#include "tfd/CpuRenderer.h"
#include "tfd/Document.h"
#include "tfd/JobRunner.h"

#include <QCoreApplication>
#include <QDebug>

namespace tfd {

HostContext::HostContext(Document& document, JobRunner& jobs, SnapshotFn snapshot, StatusFn status)
    : m_doc(document), m_jobs(jobs), m_snapshot(std::move(snapshot)), m_status(std::move(status)) {}

QUndoStack& HostContext::undoStack() { return *m_doc.undoStack(); }

void HostContext::showStatusMessage(const QString& message, int timeoutMs) {
    if (m_status) m_status(message, timeoutMs);
    else qInfo().noquote() << message;
}

int HostContext::renderThumbnails(std::vector<std::shared_ptr<const TransferFunction>> tfs, const ThumbnailOptions& options,
                                  std::function<void(std::vector<QImage>)> done) {
    ViewState view = m_doc.viewState();
    if (options.camera) view.camera = *options.camera;
    if (!m_thumbnailRenderer || !m_doc.volume()) return renderOnCpu(std::move(tfs), view, options, std::move(done));
    const auto volume = m_doc.volume();
    const int count = int(tfs.size());
    // GL: drawn when the (empty) job finishes, on the GUI thread where the context lives, so the
    // request keeps its id, its place in the job list and its cancellation.
    return m_jobs.submit(
        QCoreApplication::translate("tfd::HostContext", "Rendering %n thumbnail(s)", nullptr, count), [](JobControl&) {},
        [this, volume, view, options, tfs = std::move(tfs), done = std::move(done)](const JobOutcome& outcome) mutable {
            if (outcome.status != JobOutcome::Status::Finished || !done) return;
            std::vector<QImage> drawn = m_doc.volume() == volume ? m_thumbnailRenderer(tfs, view, options) : std::vector<QImage>();
            // No GL after all, or the volume changed meanwhile: the CPU renderer, in the background.
            if (drawn.size() != tfs.size()) renderOnCpu(std::move(tfs), view, options, std::move(done));
            else done(std::move(drawn));
        });
}

int HostContext::renderOnCpu(std::vector<std::shared_ptr<const TransferFunction>> tfs, const ViewState& view,
                             const ThumbnailOptions& options, std::function<void(std::vector<QImage>)> done) {
    auto volume = m_doc.volume();
    auto images = std::make_shared<std::vector<QImage>>();
    const int count = int(tfs.size());
    return m_jobs.submit(
        QCoreApplication::translate("tfd::HostContext", "Rendering %n thumbnail(s)", nullptr, count),
        [volume, view, tfs = std::move(tfs), options, images](JobControl& control) {
            for (std::size_t i = 0; i < tfs.size(); ++i) {
                control.throwIfCancelled();
                if (volume && tfs[i]) {
                    // Any kind the CPU renderer knows (1D, maps); others give the empty box.
                    images->push_back(renderVolume(*volume, *tfs[i], view, thumbnailOptions(*volume, options.size, options.shading), &control));
                } else {
                    // No volume or no TF: a neutral tile keeps the batch aligned.
                    QImage blank(options.size, QImage::Format_RGB32);
                    blank.fill(QColor(70, 40, 40));
                    images->push_back(blank);
                }
                control.setProgress(double(i + 1) / double(tfs.size()));
            }
        },
        [images, done = std::move(done)](const JobOutcome& outcome) {
            if (outcome.status == JobOutcome::Status::Finished && done) done(std::move(*images));
        });
}

QImage HostContext::snapshot(QSize size) {
    if (m_snapshot) return m_snapshot(size);
    if (!m_doc.volume()) return {};
    RenderOptions options;
    options.size = size;
    return renderVolume(*m_doc.volume(), m_doc.transferFunction(), m_doc.viewState(), options);
}

}  // namespace tfd
