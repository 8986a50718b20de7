#include "tfd/HostContext.h"
#include "tfd/LabelMapIO.h"
#include "tfd/TfFormats.h"

#include "tfd/CpuRenderer.h"
#include "tfd/Document.h"
#include "tfd/JobRunner.h"

#include <QCoreApplication>
#include <QDebug>

namespace tfd {

HostContext::HostContext(Document& document, JobRunner& jobs, SnapshotFn snapshot, StatusFn status)
    : m_doc(document), m_jobs(jobs), m_interaction(document), m_snapshot(std::move(snapshot)), m_status(std::move(status)) {
    TfFormats::registerBuiltIns();  // plugins read TF files through the SDK's registry
    QObject::connect(&m_doc, &Document::transferFunctionChanged, &m_interaction, [this] { prepareDisplayed(); });
    QObject::connect(&m_interaction, &InteractionState::previewChanged, &m_interaction, [this] { prepareDisplayed(); });
}

void HostContext::prepareDisplayed() {
    const auto volume = m_doc.volume();
    const auto tf = m_interaction.displayedTransferFunction();
    if (!volume || !tf) return;
    // Nothing to do for most kinds (and nothing again once the data is there). The classification
    // is the one the views upload: made once per change, shared.
    if (m_interaction.displayedClassification()->classification.isDrawable()) return;
    m_jobs.cancel(m_prepareJob);
    DerivedData* derived = &m_doc.derived();
    m_prepareJob = m_jobs.submit(
        QCoreApplication::translate("tfd::HostContext", "Preparing the transfer function"),
        [volume, tf, derived](JobControl& control) {
            tf->prepare({volume, derived, &control});
        },
        [this](const JobOutcome& outcome) {
            if (outcome.status == JobOutcome::Status::Failed) showStatusMessage(outcome.error, 8000);
        });
}

namespace {

// The tile of a TF that cannot be drawn: the background crossed out, so the batch stays aligned
// and the user sees which one failed (the reason goes to the status bar). Plain pixels: no
// painter, fonts or GUI application needed.
QImage refusedTile(QSize size, QColor background) {
    QImage tile(size.expandedTo(QSize(1, 1)), QImage::Format_RGB32);
    tile.fill(background);
    const QRgb mark = qRgb(190, 70, 60);
    const int w = tile.width(), h = tile.height();
    for (int x = 0; x < w; ++x)
        for (int t = -1; t <= 1; ++t) {
            const int y = x * h / w + t;
            if (y >= 0 && y < h) {
                tile.setPixel(x, y, mark);
                tile.setPixel(w - 1 - x, y, mark);
            }
        }
    return tile;
}

}  // namespace

QUndoStack& HostContext::undoStack() { return *m_doc.undoStack(); }

void HostContext::showStatusMessage(const QString& message, int timeoutMs) {
    if (m_status)
        m_status(message, timeoutMs);
    else
        qInfo().noquote() << message;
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
            if (drawn.size() != tfs.size()) {
                if (options.visibility) options.visibility->clear();
                renderOnCpu(std::move(tfs), view, options, std::move(done));
            } else {
                done(std::move(drawn));
            }
        });
}

int HostContext::renderOnCpu(std::vector<std::shared_ptr<const TransferFunction>> tfs, const ViewState& view, const ThumbnailOptions& options,
                             std::function<void(std::vector<QImage>)> done) {
    auto volume = m_doc.volume();
    auto images = std::make_shared<std::vector<QImage>>();
    auto refusals = std::make_shared<QStringList>();
    const int count = int(tfs.size());
    DerivedData* derived = &m_doc.derived();
    return m_jobs.submit(
        QCoreApplication::translate("tfd::HostContext", "Rendering %n thumbnail(s)", nullptr, count),
        [volume, view, tfs = std::move(tfs), options, images, refusals, derived, background = m_thumbnailBackground](JobControl& control) {
            for (std::size_t i = 0; i < tfs.size(); ++i) {
                control.throwIfCancelled();
                if (volume && tfs[i]) {
                    RenderOptions o = thumbnailOptions(*volume, options.size, options.shading);
                    o.background = background;
                    QString why;
                    // The derived data only while it still belongs to this volume.
                    DerivedData* store = derived->isFor(volume) ? derived : nullptr;
                    if (store) tfs[i]->prepare({volume, store, &control});
                    QImage image;
                    if (options.visibility) {
                        // The same rays measure what the thumbnail shows (one pass).
                        const Classification c = tfs[i]->classification({*volume, store});
                        options.visibility->push_back(c.isDrawable() ? measureVisibility(*volume, c, view, o, &control, &image)
                                                                     : VisibilityHistogram());
                        if (!c.isDrawable()) why = c.refusal();
                    } else {
                        image = renderVolume(*volume, *tfs[i], view, o, &control, store, &why);
                    }
                    if (image.isNull()) {
                        image = refusedTile(options.size, o.background);
                        if (!refusals->contains(why)) *refusals << why;
                    }
                    images->push_back(std::move(image));
                } else {
                    // No volume or no TF: a neutral tile keeps the batch aligned.
                    if (options.visibility) options.visibility->emplace_back();
                    QImage blank(options.size, QImage::Format_RGB32);
                    blank.fill(QColor(70, 40, 40));
                    images->push_back(blank);
                }
                control.setProgress(double(i + 1) / double(tfs.size()));
            }
        },
        [this, images, refusals, done = std::move(done)](const JobOutcome& outcome) {
            if (!refusals->isEmpty()) showStatusMessage(refusals->join(QLatin1Char(' ')), 8000);
            if (outcome.status == JobOutcome::Status::Finished && done) done(std::move(*images));
        });
}

VisibilityEvaluator HostContext::visibilityEvaluator(const VisibilityOptions& options) {
    ViewState view = m_doc.viewState();
    if (options.camera) view.camera = *options.camera;
    return makeVisibilityEvaluator(m_doc.volume(), &m_doc.derived(), view, options.size);
}

QImage HostContext::snapshot(QSize size) {
    if (m_snapshot) return m_snapshot(size);
    if (!m_doc.volume()) return {};
    RenderOptions options;
    options.size = size;
    QImage image = renderVolume(*m_doc.volume(), m_doc.transferFunction(), m_doc.viewState(), options, nullptr, &m_doc.derived());
    return image.isNull() ? refusedTile(size, options.background) : image;
}

std::shared_ptr<DerivedField> HostContext::readLabelMap(const QString& path, const Volume& image, JobControl& control, QString* error) {
    return labels::LabelMapIO::read(path, image, control, error);
}

bool HostContext::writeLabelMap(const DerivedField& labels, const Volume& image, const QString& path, QString* error) {
    return labels::LabelMapIO::write(labels, image, path, error);
}

bool HostContext::writeProbabilitySegmentation(const DerivedField& probability, const Volume& image, const QString& name, const QColor& colour,
                                               const QString& path, QString* error) {
    return labels::LabelMapIO::writeProbability(probability, image, name, colour, path, error);
}

}  // namespace tfd
