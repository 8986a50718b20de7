#include "VolumeView.h"

#include "tfd/Commands.h"
#include "tfd/Probe.h"
#include "tfd/TransferFunction1D.h"

#include <QMouseEvent>
#include <QPainter>
#include <QSurfaceFormat>
#include <QOpenGLFramebufferObject>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace tfd::app {

VolumeView::VolumeView(Document* document, QWidget* parent) : QOpenGLWidget(parent), m_doc(document) {
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);  // hovering the clipping plane probes voxels
    setToolTip(tr("Left drag: rotate · Middle or Shift+left drag: pan · Right drag or wheel: zoom · "
                  "Ctrl+left drag: sweep the clipping plane"));
    connect(m_doc, &Document::volumeChanged, this, [this] {
        m_volumeDirty = true;
        m_tfDirty = true;
        m_slice.reset();
        placeInset();
        update();
    });
    connect(m_doc, &Document::viewStateChanged, this, &VolumeView::placeInset);
    connect(m_doc, &Document::transferFunctionChanged, this, [this] { m_tfDirty = true; update(); });
    connect(m_doc, &Document::previewChanged, this, [this] { m_tfDirty = true; update(); });
    connect(m_doc, &Document::sliceColouringChanged, this, [this] {
        m_slice.reset();
        if (m_insetWidget) m_insetWidget->update();
    });
    connect(m_doc, &Document::viewStateChanged, this, qOverload<>(&VolumeView::update));
    // The full-quality frame once an editor's drag ends.
    connect(m_doc, &Document::interactionChanged, this, [this] {
        if (m_mapHighQuality) m_tfDirty = true;  // the drag used the fast path; classify again
        update();
    });
}

void VolumeView::requestSurfaceFormat() {
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(0);
    QSurfaceFormat::setDefaultFormat(format);
}

VolumeView::~VolumeView() {
    if (m_glOk) {
        makeCurrent();
        releaseTextures();
        m_program.reset();
        m_vao.reset();
        doneCurrent();
    }
}

void VolumeView::setStepVoxels(float step) {
    m_stepVoxels = std::clamp(step, 0.05f, 8.f);
    update();
}

void VolumeView::setShading(bool on) {
    m_shading = on;
    update();
}

void VolumeView::setPreIntegration(bool on) {
    m_preIntegration = on;
    update();
}

void VolumeView::setMapHighQuality(bool on) {
    m_mapHighQuality = on;
    m_tfDirty = true;
    update();
}

void VolumeView::initializeGL() {
    m_glOk = initializeOpenGLFunctions();
    if (m_glOk) {
        m_program = std::make_unique<QOpenGLShaderProgram>();
        m_glOk = m_program->addShaderFromSourceFile(QOpenGLShader::Vertex, QStringLiteral(":/tfdesigner/shaders/raycast.vert")) &&
                 m_program->addShaderFromSourceFile(QOpenGLShader::Fragment, QStringLiteral(":/tfdesigner/shaders/raycast.frag")) &&
                 m_program->link();
        if (!m_glOk) qWarning("Ray-casting shader failed: %s", qPrintable(m_program->log()));
        m_vao = std::make_unique<QOpenGLVertexArrayObject>();
        m_vao->create();
    }
    m_glDescription = m_glOk ? QStringLiteral("%1 (%2)").arg(reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
                                                              reinterpret_cast<const char*>(glGetString(GL_VERSION)))
                             : tr("OpenGL 3.3 is not available; the view cannot draw");
    emit glReady(m_glOk, m_glDescription);
}

void VolumeView::releaseTextures() {
    if (m_volumeTex) glDeleteTextures(1, &m_volumeTex);
    if (m_tfTex) glDeleteTextures(1, &m_tfTex);
    if (m_cumTex) glDeleteTextures(1, &m_cumTex);
    for (GLuint* t : {&m_coordTex, &m_mapTex, &m_mapCube, &m_rgbaTex})
        if (*t) glDeleteTextures(1, t);
    m_volumeTex = m_tfTex = m_cumTex = m_coordTex = m_mapTex = m_mapCube = m_rgbaTex = 0;
    m_coordId.clear();
}

void VolumeView::uploadVolume() {
    m_volumeDirty = false;
    if (m_volumeTex) glDeleteTextures(1, &m_volumeTex);
    m_volumeTex = 0;
    const auto& volume = m_doc->volume();
    if (!volume || volume->fieldCount() == 0) return;
    const auto& dims = volume->dimensions();
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
    if (dims[0] > maxSize || dims[1] > maxSize || dims[2] > maxSize) {
        qWarning("Volume %dx%dx%d exceeds GL_MAX_3D_TEXTURE_SIZE %d", dims[0], dims[1], dims[2], maxSize);
        return;
    }
    glGenTextures(1, &m_volumeTex);
    glBindTexture(GL_TEXTURE_3D, m_volumeTex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_R16, dims[0], dims[1], dims[2], 0, GL_RED, GL_UNSIGNED_SHORT,
                 volume->primary().normalised16().data());
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
}

void VolumeView::uploadMapTransferFunction(const MapTransferFunction& tf) {
    const auto coords = MapCoordinates::find(tf.coordinatesId());
    const auto& volume = m_doc->volume();
    m_classification = 0;
    if (!coords || !volume || coords->dimensions() != volume->dimensions()) return;
    if (m_coordId != coords->id() || !m_coordTex) {
        if (!m_coordTex) glGenTextures(1, &m_coordTex);
        glBindTexture(GL_TEXTURE_3D, m_coordTex);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
        const auto& d = coords->dimensions();
        glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB16, d[0], d[1], d[2], 0, GL_RGB, GL_UNSIGNED_SHORT, coords->data());
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
        m_coordId = coords->id();
    }
    if (m_mapHighQuality && !m_doc->previewTransferFunction() && !m_doc->isInteracting()) {
        const auto rgba = classifyMapVolume(tf, *coords);
        if (!m_rgbaTex) glGenTextures(1, &m_rgbaTex);
        glBindTexture(GL_TEXTURE_3D, m_rgbaTex);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        const auto& d = coords->dimensions();
        glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, d[0], d[1], d[2], 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
        m_classification = 3;
        return;
    }
    const int r = tf.resolution();
    if (tf.mapKind() == SomTopology::Kind::Grid) {
        if (!m_mapTex) glGenTextures(1, &m_mapTex);
        glBindTexture(GL_TEXTURE_2D, m_mapTex);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, r, r, 0, GL_RGBA, GL_FLOAT, tf.texels().data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        m_classification = 1;
    } else {
        if (!m_mapCube) glGenTextures(1, &m_mapCube);
        glBindTexture(GL_TEXTURE_CUBE_MAP, m_mapCube);
        for (int face = 0; face < 6; ++face)
            glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), 0, GL_RGBA32F, r, r, 0, GL_RGBA, GL_FLOAT,
                         tf.texels().data() + std::size_t(face) * std::size_t(r) * std::size_t(r));
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
        m_classification = 2;
    }
}

void VolumeView::uploadTransferFunction() {
    m_tfDirty = false;
    if (const auto* map = dynamic_cast<const MapTransferFunction*>(&m_doc->displayedTransferFunction())) {
        uploadMapTransferFunction(*map);
        return;
    }
    m_classification = 0;
    const auto* tf = dynamic_cast<const TransferFunction1D*>(&m_doc->displayedTransferFunction());
    if (!tf) return;
    const auto& table = tf->table();
    // The table and its integrals for pre-integration (RGBA32F: the integrals exceed 1).
    const std::vector<Rgba> cum = preIntegrationTable(table);
    for (auto [texture, entries] : {std::pair{&m_tfTex, &table}, std::pair{&m_cumTex, &cum}}) {
        if (!*texture) glGenTextures(1, texture);
        glBindTexture(GL_TEXTURE_2D, *texture);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, GLsizei(entries->size()), 1, 0, GL_RGBA, GL_FLOAT, entries->data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
}

void VolumeView::drawVolume(QSize pixels, bool interactive) {
    const QColor bg(24, 26, 32);
    glViewport(0, 0, pixels.width(), pixels.height());
    glClearColor(float(bg.redF()), float(bg.greenF()), float(bg.blueF()), 1.f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!m_glOk) return;
    if (m_volumeDirty) uploadVolume();
    if (m_tfDirty) uploadTransferFunction();
    const auto& volume = m_doc->volume();
    const auto* tf = dynamic_cast<const TransferFunction1D*>(&m_doc->displayedTransferFunction());
    const bool map = m_classification != 0;
    if (!volume || !m_volumeTex || (!map && (!tf || !m_tfTex))) return;

    const VolumeFrame frame(*volume);
    const ViewState& view = m_doc->viewState();
    const float aspect = float(pixels.width()) / float(std::max(1, pixels.height()));
    const QMatrix4x4 inv = (view.camera.projectionMatrix(frame.radius, aspect) * view.camera.viewMatrix(frame.radius)).inverted();
    const ValueRange dataRange = volume->primary().range();
    const int n = tf ? tf->tableSize() : 2;
    const ValueRange tfRange = tf ? tf->range() : dataRange;
    // Fewer samples while the user drags keeps the view interactive on software GL.
    const float step = interactive ? std::max(m_stepVoxels * 3.f, 1.5f) : m_stepVoxels;
    const auto& s = volume->spacing();

    m_program->bind();
    m_program->setUniformValue("invViewProj", inv);
    m_program->setUniformValue("halfExtent", frame.halfExtent);
    m_program->setUniformValue("spacing", QVector3D(float(s[0]), float(s[1]), float(s[2])));
    m_program->setUniformValue("tableScale", float(dataRange.span() / tfRange.span() * n));
    m_program->setUniformValue("tableOffset", float((dataRange.min - tfRange.min) / tfRange.span() * n) - 0.5f);
    m_program->setUniformValue("tableSize", float(n));
    m_program->setUniformValue("stepMm", step * frame.minSpacing);
    m_program->setUniformValue("alphaExponent", step);
    m_program->setUniformValue("background", QVector3D(float(bg.redF()), float(bg.greenF()), float(bg.blueF())));
    m_program->setUniformValue("clipEnabled", view.clip.enabled);
    m_program->setUniformValue("clipNormal", view.clip.normal);
    m_program->setUniformValue("clipOffset", view.clip.offset);
    m_program->setUniformValue("shading", m_shading);
    m_program->setUniformValue("preIntegrated", m_preIntegration);
    m_program->setUniformValue("classification", m_classification);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_3D, m_volumeTex);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, m_tfTex);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, m_cumTex);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_3D, m_coordTex);
    glActiveTexture(GL_TEXTURE4);
    glBindTexture(GL_TEXTURE_2D, m_mapTex);
    glActiveTexture(GL_TEXTURE5);
    glBindTexture(GL_TEXTURE_CUBE_MAP, m_mapCube);
    glActiveTexture(GL_TEXTURE6);
    glBindTexture(GL_TEXTURE_3D, m_rgbaTex);
    glActiveTexture(GL_TEXTURE0);
    m_program->setUniformValue("rgbaTex", 6);
    m_program->setUniformValue("coordTex", 3);
    m_program->setUniformValue("mapTex", 4);
    m_program->setUniformValue("mapCube", 5);
    m_program->setUniformValue("volumeTex", 0);
    m_program->setUniformValue("tfTex", 1);
    m_program->setUniformValue("cumTex", 2);
    m_vao->bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    m_vao->release();
    m_program->release();
}

void VolumeView::paintGL() {
    drawVolume(size() * devicePixelRatioF(), m_drag != Drag::None || m_doc->isInteracting());
}

QImage VolumeView::renderImage(QSize size, bool interactive) {
    size = size.boundedTo(QSize(16384, 16384)).expandedTo(QSize(1, 1));
    if (m_glOk && context()) {
        makeCurrent();
        QOpenGLFramebufferObject fbo(size);
        if (fbo.isValid() && fbo.bind()) {
            drawVolume(size, interactive);
            QImage image = fbo.toImage().convertToFormat(QImage::Format_RGB32);
            fbo.release();
            doneCurrent();
            return image;
        }
        doneCurrent();
    }
    const auto& volume = m_doc->volume();
    if (!volume) return {};
    RenderOptions options;
    options.size = size;
    options.stepVoxels = m_stepVoxels;
    options.shading = m_shading;
    options.preIntegrated = m_preIntegration;
    options.mapPreClassified = m_mapHighQuality && !m_doc->previewTransferFunction();
    return renderVolume(*volume, m_doc->displayedTransferFunction(), m_doc->viewState(), options);
}

// The clipping plane's slice as a grey-level inset at the view's top right, with the probed voxel
// marked (thesis 4.3.5). A child widget, so it composes over the GL content everywhere (screen,
// grabs) and takes its own mouse events: hovering probes, clicking raises the opacity.
class SliceInset : public QWidget {
public:
    SliceInset(VolumeView* view, Document* doc) : QWidget(view), m_view(view), m_doc(doc) {
        setObjectName(QStringLiteral("clippingPlaneInset"));
        setMouseTracking(true);
        setCursor(Qt::CrossCursor);
        setToolTip(VolumeView::tr("The clipping plane's slice: hover to probe a voxel, click to raise its opacity"));
        connect(m_doc, &Document::probeChanged, this, qOverload<>(&QWidget::update));
    }

protected:
    void paintEvent(QPaintEvent*) override {
        const PlaneSlice* slice = m_view->inset();
        if (!slice) return;
        QPainter p(this);
        const QRect r(0, 0, width(), width());
        p.drawImage(r, slice->image);
        p.setPen(QColor(200, 200, 210));
        p.drawRect(r.adjusted(0, 0, -1, -1));
        if (const auto& probe = m_doc->probe()) {
            const QPointF at = slice->pixelOf(*m_doc->volume(), probe->voxel);
            const QPointF c(at.x() * r.width() / slice->image.width(), at.y() * r.height() / slice->image.height());
            p.setPen(QPen(QColor(80, 160, 255), 2));
            p.drawRect(QRectF(c.x() - 4, c.y() - 4, 8, 8));
            p.fillRect(QRect(0, r.bottom() + 1, width(), height() - r.height()), QColor(0, 0, 0, 140));
            p.setPen(Qt::white);
            p.drawText(QRect(0, r.bottom() + 1, width() - 4, height() - r.height()), Qt::AlignRight | Qt::AlignVCenter,
                       VolumeView::tr("value %1").arg(probe->value));
        }
    }
    void mouseMoveEvent(QMouseEvent* event) override {
        const PlaneSlice* slice = m_view->inset();
        if (!slice || !m_doc->volume() || event->position().y() >= width()) return;
        m_doc->setProbe(slice->probe(*m_doc->volume(), event->position() * double(slice->image.width()) / width()));
    }
    void mouseReleaseEvent(QMouseEvent* event) override {
        if (event->button() == Qt::LeftButton && m_doc->probe()) m_doc->clickProbe(*m_doc->probe());
    }
    void leaveEvent(QEvent*) override { m_doc->setProbe(std::nullopt); }

private:
    VolumeView* m_view;
    Document* m_doc;
};

void VolumeView::placeInset() {
    if (!m_insetWidget) m_insetWidget = new SliceInset(this, m_doc);
    const QRect r = insetRect();
    m_insetWidget->setGeometry(r.x(), r.y(), r.width(), r.height() + 18);
    m_insetWidget->setVisible(m_doc->volume() && m_doc->viewState().clip.enabled);
    m_insetWidget->update();
}

void VolumeView::resizeEvent(QResizeEvent* event) {
    QOpenGLWidget::resizeEvent(event);
    placeInset();
}

QRect VolumeView::insetRect() const {
    const int side = std::clamp(std::min(width(), height()) / 4, 96, 240);
    return QRect(width() - side - 8, 8, side, side);
}

const PlaneSlice* VolumeView::inset() {
    const auto& volume = m_doc->volume();
    const ClippingPlane& clip = m_doc->viewState().clip;
    if (!volume || !clip.enabled) return nullptr;
    if (!m_slice || !(clip == m_sliceClip)) {
        m_slice = PlaneSlice::compute(*volume, clip, 192);
        m_sliceClip = clip;
        // A designer's colouring of the slice (the SOM designer's map coordinates), over the grey.
        if (const auto& colouring = m_doc->sliceColouring()) {
            const float op = m_doc->sliceColouringOpacity();
            QImage& img = m_slice->image;
            img = img.convertToFormat(QImage::Format_RGB32);
            for (int y = 0; y < img.height(); ++y) {
                auto* line = reinterpret_cast<QRgb*>(img.scanLine(y));
                for (int x = 0; x < img.width(); ++x) {
                    const auto voxel = m_slice->probe(*volume, QPointF(x + 0.5, y + 0.5));
                    if (!voxel) continue;
                    const auto c = colouring(voxel->voxel);
                    if (!c) continue;
                    const QRgb g = line[x];
                    auto mix = [op](int a, int b) { return int(std::lround(float(a) * (1.f - op) + float(b) * op)); };
                    line[x] = qRgb(mix(qRed(g), c->red()), mix(qGreen(g), c->green()), mix(qBlue(g), c->blue()));
                }
            }
        }
    }
    return &*m_slice;
}

void VolumeView::mousePressEvent(QMouseEvent* event) {
    m_lastPos = m_pressPos = event->position().toPoint();
    const bool shift = event->modifiers() & Qt::ShiftModifier, ctrl = event->modifiers() & Qt::ControlModifier;
    if (event->button() == Qt::LeftButton) m_drag = ctrl ? Drag::Sweep : shift ? Drag::Pan : Drag::Rotate;
    else if (event->button() == Qt::MiddleButton) m_drag = Drag::Pan;
    else if (event->button() == Qt::RightButton) m_drag = Drag::Zoom;
    if (m_drag == Drag::Sweep && !m_doc->viewState().clip.enabled) {
        ClippingPlane clip = m_doc->viewState().clip;
        clip.enabled = true;
        m_doc->editClippingPlane(clip, tr("Sweep clipping plane"), EditPhase::Dragging);
    }
}

void VolumeView::mouseMoveEvent(QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    const QPoint d = pos - m_lastPos;
    m_lastPos = pos;
    Camera cam = m_doc->viewState().camera;
    switch (m_drag) {
    case Drag::None:
        // Hovering the clipping plane, or its slice in the inset, probes the voxel under the pointer.
        if (const auto& volume = m_doc->volume()) {
            m_doc->setProbe(probeClippingPlane(*volume, m_doc->viewState(), event->position(), size()));
        }
        return;
    case Drag::Rotate:
        cam.azimuth = std::fmod(cam.azimuth - 0.5f * float(d.x()), 360.f);
        cam.elevation = std::clamp(cam.elevation + 0.5f * float(d.y()), -89.f, 89.f);
        break;
    case Drag::Pan:
        cam.pan += QVector2D(float(d.x()), float(-d.y())) * (2.f / float(std::max(1, height())) / cam.zoom);
        break;
    case Drag::Zoom:
        cam.zoom = std::clamp(cam.zoom * std::exp(-0.01f * float(d.y())), 0.1f, 20.f);
        break;
    case Drag::Sweep: {
        ClippingPlane clip = m_doc->viewState().clip;
        const auto& volume = m_doc->volume();
        const float radius = volume ? VolumeFrame(*volume).radius : 1.f;
        clip.offset = std::clamp(clip.offset - float(d.y()) * radius / float(std::max(1, height())) * 2.f, -radius, radius);
        m_doc->editClippingPlane(clip, tr("Sweep clipping plane"), EditPhase::Dragging);
        return;
    }
    }
    m_doc->setCamera(cam);
}

void VolumeView::mouseReleaseEvent(QMouseEvent* event) {
    // A click (no drag) on the clipping plane asks the editors to act on the probed value.
    const bool click = (event->position().toPoint() - m_pressPos).manhattanLength() < 4;
    if (m_drag == Drag::Rotate && click && m_doc->volume()) {
        if (auto probe = probeClippingPlane(*m_doc->volume(), m_doc->viewState(), event->position(), size())) m_doc->clickProbe(*probe);
    }
    if (m_drag == Drag::Sweep) m_doc->editClippingPlane(m_doc->viewState().clip, tr("Sweep clipping plane"), EditPhase::Finished);
    m_drag = Drag::None;
    update();  // the full-quality frame
}

void VolumeView::leaveEvent(QEvent*) { m_doc->setProbe(std::nullopt); }

void VolumeView::wheelEvent(QWheelEvent* event) {
    Camera cam = m_doc->viewState().camera;
    cam.zoom = std::clamp(cam.zoom * std::pow(1.0015f, float(event->angleDelta().y())), 0.1f, 20.f);
    m_doc->setCamera(cam);
}

}  // namespace tfd::app
