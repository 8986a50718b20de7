#include "render/GlThumbnailService.h"

#include "tfd/Document.h"

namespace tfd::gl {

GlThumbnailService::GlThumbnailService(const Document& document, std::function<RenderSettings()> viewSettings)
    : m_doc(document), m_viewSettings(std::move(viewSettings)) {}

GlThumbnailService::~GlThumbnailService() = default;

bool GlThumbnailService::ensureRenderer() {
    if (m_gl) return true;
    if (m_failed) return false;
    m_gl = std::make_unique<OffscreenRenderer>();
    QString error;
    if (!m_gl->initialize(&error)) {
        qWarning("GL thumbnails unavailable (%s); the CPU renderer draws them", qPrintable(error));
        m_gl.reset();
        m_failed = true;
        return false;
    }
    // Tiles are at most a few hundred pixels: 2^22 texels (256 x 256 x 64 of a head CT) resolve
    // them, and a clinical scan's second full-resolution copy (its own textures, its own context)
    // is not needed. 2^24 held 68 MiB of the 1 mm head CT; this holds 17.
    m_gl->renderer().setVoxelLimit(std::uint64_t(1) << 22);
    return true;
}

std::vector<QImage> GlThumbnailService::render(const std::vector<std::shared_ptr<const TransferFunction>>& tfs, const ViewState& view,
                                               const ThumbnailOptions& options) {
    const auto& volume = m_doc.volume();
    if (!volume || !ensureRenderer()) return {};
    const QSize size = options.size;
    if (!m_gl->begin(size)) return {};
    GlVolumeRenderer& r = m_gl->renderer();
    if (m_uploaded.lock() != volume || !r.canDraw()) {
        r.uploadVolume(*volume);
        m_uploaded = volume;
    }
    // As the CPU reference draws thumbnails (thumbnailOptions), with the main view's lighting.
    const RenderSettings s = thumbnailSettings(m_viewSettings(), *volume, size, options.shading);
    // Visibility asked for and no storage buffers here: the CPU reference draws and measures.
    if (options.visibility && !r.supportsVisibility()) {
        m_gl->end();
        return {};
    }
    std::vector<QImage> images;
    for (const auto& tf : tfs) {
        if (!tf) {
            images.emplace_back();
            if (options.visibility) options.visibility->emplace_back();
            continue;
        }
        r.uploadClassification(*volume, m_doc.classify(*tf));
        if (!r.canDraw()) {  // the CPU path draws the batch, marking what cannot be drawn
            m_gl->end();
            if (options.visibility) options.visibility->clear();
            return {};
        }
        r.draw(size, view, s);
        images.push_back(m_gl->image());
        if (options.visibility) options.visibility->push_back(r.measureVisibility(size, view, s));  // the same rays, unshaded
    }
    m_gl->end();
    return images;
}

std::vector<GlVolumeRenderer::MemoryUse> GlThumbnailService::textureMemory() const {
    return m_gl ? m_gl->renderer().textureMemory() : std::vector<GlVolumeRenderer::MemoryUse>{};
}

}  // namespace tfd::gl
