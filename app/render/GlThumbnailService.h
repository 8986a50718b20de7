#pragma once
// The thumbnail service's GL path: gallery tiles and other batches of TFs drawn with the GL
// renderer in its own offscreen context, so the main view's context and textures are never
// disturbed. Built on first use; when no context can be made it says so once and returns nothing
// from then on, and the CPU reference draws the batch.

#include "render/OffscreenRenderer.h"
#include "tfd/PluginInterface.h"

#include <functional>
#include <memory>
#include <vector>

namespace tfd {
class Document;
}

namespace tfd::gl {

class GlThumbnailService {
public:
    // `viewSettings` gives the main view's current settings (its lighting and background).
    GlThumbnailService(const Document& document, std::function<RenderSettings()> viewSettings);
    ~GlThumbnailService();

    // One image per TF (a null image for a null TF), or none at all when the GL path cannot draw
    // this batch: the caller then draws it on the CPU.
    std::vector<QImage> render(const std::vector<std::shared_ptr<const TransferFunction>>& tfs, const ViewState& view,
                               const ThumbnailOptions& options);
    // What its textures hold now (empty before the first batch).
    std::vector<GlVolumeRenderer::MemoryUse> textureMemory() const;

private:
    bool ensureRenderer();

    const Document& m_doc;
    std::function<RenderSettings()> m_viewSettings;
    std::unique_ptr<OffscreenRenderer> m_gl;
    std::weak_ptr<const Volume> m_uploaded;
    bool m_failed = false;
};

}  // namespace tfd::gl
