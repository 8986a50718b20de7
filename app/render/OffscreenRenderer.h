#pragma once
// A GL volume renderer with its own offscreen context and framebuffer: for the thumbnail service
// (which must not disturb the main view's context or textures), `tfdesigner-cli bench-render`
// and the GL tests. Create and use it on the GUI thread.

#include "render/GlVolumeRenderer.h"

#include <QImage>

#include <memory>

class QOffscreenSurface;
class QOpenGLContext;
class QOpenGLFramebufferObject;

namespace tfd::gl {

class OffscreenRenderer {
public:
    OffscreenRenderer();
    ~OffscreenRenderer();
    // False, with `error`, when no OpenGL 3.3 core context can be made here.
    bool initialize(QString* error = nullptr);
    GlVolumeRenderer& renderer() { return m_renderer; }

    // Makes the context current, with a framebuffer of `size` bound (reused while the size stays).
    bool begin(QSize size);
    // The framebuffer's content; call after drawing, before end().
    QImage image();
    // Waits for the GPU (timings), without reading back.
    void finish();
    void end();

    // One call: draw the current volume and TF and read the image back.
    QImage render(QSize size, const ViewState& view, const RenderSettings& settings);
    // One call from nothing: upload `volume` and `classification`, draw, read back (tests and
    // benchmarks comparing against the CPU reference). A classification the renderer cannot
    // draw gives the background, and its reason is renderer().drawError().
    QImage render(const Volume& volume, const Classification& classification, const ViewState& view, const RenderSettings& settings, QSize size);
    // The visibility histogram of the uploaded volume and classification (GlVolumeRenderer::
    // measureVisibility) at `size`: the CLI's and the benchmarks'. Empty without GL 4.3.
    VisibilityHistogram measureVisibility(QSize size, const ViewState& view, const RenderSettings& settings);
    QString description() const { return m_description; }

private:
    std::unique_ptr<QOpenGLContext> m_context;
    std::unique_ptr<QOffscreenSurface> m_surface;
    std::unique_ptr<QOpenGLFramebufferObject> m_fbo;
    GlVolumeRenderer m_renderer;
    QString m_description;
};

}  // namespace tfd::gl
