#pragma once
// The PluginContext a host (the shell, the CLI, tests) hands to plugins: the document, its undo
// stack, the job runner and the renderer services. Thumbnails are rendered by the CPU reference
// renderer on the job runner, so they never disturb the main view and work without GL; the host
// supplies how to take a snapshot of its main view and how to show a status message.

#include "tfd/PluginInterface.h"

#include <functional>

namespace tfd {

class Document;
class JobRunner;

class TFCORE_EXPORT HostContext final : public PluginContext, public RenderServices {
public:
    using SnapshotFn = std::function<QImage(QSize)>;
    using StatusFn = std::function<void(const QString&, int)>;
    // Without a snapshot function, snapshots come from the CPU renderer.
    HostContext(Document& document, JobRunner& jobs, SnapshotFn snapshot = {}, StatusFn status = {});

    Document& document() override { return m_doc; }
    QUndoStack& undoStack() override;
    JobRunner& jobs() override { return m_jobs; }
    RenderServices& renderer() override { return *this; }
    void showStatusMessage(const QString& message, int timeoutMs) override;

    int renderThumbnails(std::vector<std::shared_ptr<const TransferFunction>> tfs, QSize size,
                         std::function<void(std::vector<QImage>)> done) override;
    QImage snapshot(QSize size) override;

private:
    Document& m_doc;
    JobRunner& m_jobs;
    SnapshotFn m_snapshot;
    StatusFn m_status;
};

}  // namespace tfd
