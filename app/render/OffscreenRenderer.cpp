#include "render/OffscreenRenderer.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>

namespace tfd::gl {

OffscreenRenderer::OffscreenRenderer() = default;

OffscreenRenderer::~OffscreenRenderer() {
    if (m_context && m_surface && m_context->makeCurrent(m_surface.get())) {
        m_fbo.reset();
        m_renderer.release();
        m_context->doneCurrent();
    }
}

bool OffscreenRenderer::initialize(QString* error) {
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(0);
    m_context = std::make_unique<QOpenGLContext>();
    m_context->setFormat(format);
    m_surface = std::make_unique<QOffscreenSurface>();
    if (!m_context->create()) {
        if (error) *error = QStringLiteral("no OpenGL context can be created");
        return false;
    }
    m_surface->setFormat(m_context->format());
    m_surface->create();
    if (!m_context->makeCurrent(m_surface.get())) {
        if (error) *error = QStringLiteral("the OpenGL context cannot be made current");
        return false;
    }
    const bool ok = m_renderer.initialize(error);
    auto* f = m_context->functions();
    m_description = QStringLiteral("%1 (%2)").arg(reinterpret_cast<const char*>(f->glGetString(GL_RENDERER)),
                                                  reinterpret_cast<const char*>(f->glGetString(GL_VERSION)));
    m_context->doneCurrent();
    return ok;
}

bool OffscreenRenderer::begin(QSize size) {
    if (!m_context || !m_context->makeCurrent(m_surface.get())) return false;
    if (!m_fbo || m_fbo->size() != size) m_fbo = std::make_unique<QOpenGLFramebufferObject>(size);
    return m_fbo->isValid() && m_fbo->bind();
}

QImage OffscreenRenderer::image() { return m_fbo ? m_fbo->toImage().convertToFormat(QImage::Format_RGB32) : QImage(); }

void OffscreenRenderer::finish() { m_context->functions()->glFinish(); }

void OffscreenRenderer::end() {
    if (m_fbo) m_fbo->release();
    m_context->doneCurrent();
}

QImage OffscreenRenderer::render(const Volume& volume, const Classification& classification, const ViewState& view, const RenderSettings& settings,
                                 QSize size) {
    if (!begin(size)) return {};
    m_renderer.uploadVolume(volume);
    m_renderer.uploadClassification(volume, classification);
    m_renderer.draw(size, view, settings);
    QImage result = image();
    end();
    return result;
}

VisibilityHistogram OffscreenRenderer::measureVisibility(QSize size, const ViewState& view, const RenderSettings& settings) {
    if (!begin(size)) return {};
    VisibilityHistogram histogram = m_renderer.measureVisibility(size, view, settings);
    end();
    return histogram;
}

QImage OffscreenRenderer::render(QSize size, const ViewState& view, const RenderSettings& settings) {
    if (!begin(size)) return {};
    m_renderer.draw(size, view, settings);
    QImage result = image();
    end();
    return result;
}

}  // namespace tfd::gl
