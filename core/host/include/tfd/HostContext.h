#pragma once
#include "tfd/tfhost_export.h"
// The PluginContext a host (the shell, the CLI, tests) hands to plugins: the document, its undo
// stack, the job runner, the interaction state and the renderer services. Thumbnails are rendered by the host's GL
// thumbnail renderer when it supplies one (its own offscreen context, so the main view is not
// disturbed), otherwise by the CPU reference renderer on the job runner; the host also supplies
// how to take a snapshot of its main view and how to show a status message.

#include "tfd/InteractionState.h"
#include "tfd/PluginInterface.h"

#include <functional>

namespace tfd {

class Document;
class JobRunner;

class TFHOST_EXPORT HostContext final : public PluginContext, public RenderServices {
public:
    using SnapshotFn = std::function<QImage(QSize)>;
    using StatusFn = std::function<void(const QString&, int)>;
    // Renders one image per TF of the document's volume (GUI thread), or returns an empty vector
    // when it cannot (no GL): the CPU renderer then takes over.
    using ThumbnailFn =
        std::function<std::vector<QImage>(const std::vector<std::shared_ptr<const TransferFunction>>&, const ViewState&, const ThumbnailOptions&)>;
    // Without a snapshot function, snapshots come from the CPU renderer. The displayed TF (the
    // document's, or the interaction state's preview) is prepared on the job runner whenever it
    // changes, so what its classification reads is computed once, in the background.
    HostContext(Document& document, JobRunner& jobs, SnapshotFn snapshot = {}, StatusFn status = {});

    Document& document() override { return m_doc; }
    QUndoStack& undoStack() override;
    JobRunner& jobs() override { return m_jobs; }
    RenderServices& renderer() override { return *this; }
    void showStatusMessage(const QString& message, int timeoutMs) override;
    WorkspaceServices& workspace() override { return m_workspace ? *m_workspace : m_noWindow; }
    InteractionState& interaction() override { return m_interaction; }
    std::shared_ptr<DerivedField> readLabelMap(const QString& path, const Volume& image, JobControl& control, QString* error) override;
    bool writeLabelMap(const DerivedField& labels, const Volume& image, const QString& path, QString* error) override;
    bool writeProbabilitySegmentation(const DerivedField& probability, const Volume& image, const QString& name, const QColor& colour,
                                      const QString& path, QString* error) override;
    // The shell's layout service; without one, layout requests do nothing.
    void setWorkspace(WorkspaceServices* workspace) { m_workspace = workspace; }

    using RenderServices::renderThumbnails;
    int renderThumbnails(std::vector<std::shared_ptr<const TransferFunction>> tfs, const ThumbnailOptions& options,
                         std::function<void(std::vector<QImage>)> done) override;
    QImage snapshot(QSize size) override;
    QColor thumbnailBackground() const override { return m_thumbnailBackground; }
    void setThumbnailBackground(QColor colour) { m_thumbnailBackground = colour; }
    void setThumbnailRenderer(ThumbnailFn renderer) { m_thumbnailRenderer = std::move(renderer); }
    VisibilityEvaluator visibilityEvaluator(const VisibilityOptions& options) override;

private:
    void prepareDisplayed();
    // The CPU reference renderer on the job runner: the service without GL, and its fallback.
    int renderOnCpu(std::vector<std::shared_ptr<const TransferFunction>> tfs, const ViewState& view, const ThumbnailOptions& options,
                    std::function<void(std::vector<QImage>)> done);

    Document& m_doc;
    JobRunner& m_jobs;
    InteractionState m_interaction;
    SnapshotFn m_snapshot;
    StatusFn m_status;
    ThumbnailFn m_thumbnailRenderer;
    struct NoWindow final : WorkspaceServices {
        void focusPanels(const QStringList&, const QStringList&) override {}
        void restoreLayout() override {}
        void showBanner(const QString&, const QList<QAction*>&) override {}
    } m_noWindow;
    WorkspaceServices* m_workspace = nullptr;
    int m_prepareJob = 0;
    QColor m_thumbnailBackground{24, 26, 32};
};

}  // namespace tfd
