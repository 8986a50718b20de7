#include "VolumeView.h"
#include "RenderSettingsCommand.h"

#include <QElapsedTimer>

#include "tfd/Commands.h"
#include "tfd/Probe.h"

#include <QLabel>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QPointer>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace tfd::app {

namespace {

// The cropping box over the GL content: its edges and the six face handles (the dragged or
// hovered one highlighted). A child widget, as the slice inset, so it shows in grabs too; it
// takes no mouse events: the view hit-tests the handles itself.
class CropBoxOverlay : public QWidget {
public:
    CropBoxOverlay(VolumeView* view, const Document* doc) : QWidget(view), m_view(view), m_doc(doc) {
        setObjectName(QStringLiteral("cropBoxOverlay"));
        setAttribute(Qt::WA_TransparentForMouseEvents);
        setAttribute(Qt::WA_NoSystemBackground);
    }

protected:
    void paintEvent(QPaintEvent*) override {
        const auto handles = m_view->cropHandles();
        if (!handles) return;
        QPainter p(this);
        p.setRenderHint(QPainter::Antialiasing);
        const QColor colour(255, 210, 60);
        QPen pen(colour, 1.5);
        if (!m_doc->viewState().crop.keepInside) pen.setStyle(Qt::DashLine);  // a scoop
        p.setPen(pen);
        for (const QLineF& e : handles->edges())
            if (!e.isNull()) p.drawLine(e);
        const auto active = m_view->activeCropFace();
        for (int i = 0; i < 6; ++i) {
            const auto face = CropBoxHandles::faceOf(i);
            const auto at = handles->handle(face);
            if (!at) continue;
            const bool hot = active && *active == face;
            p.setPen(QPen(Qt::black, 1));
            p.setBrush(hot ? QColor(255, 255, 255) : colour);
            p.drawEllipse(*at, hot ? 6.5 : 5.0, hot ? 6.5 : 5.0);
        }
    }

private:
    VolumeView* m_view;
    const Document* m_doc;
};

}  // namespace

VolumeView::VolumeView(Document* document, InteractionState* interaction, JobRunner* jobs, QWidget* parent)
    : QOpenGLWidget(parent), m_doc(document), m_interaction(interaction), m_jobs(jobs) {
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);  // hovering the clipping plane probes voxels
    setToolTip(
        tr("Left drag: rotate · Middle or Shift+left drag: pan · Right drag or wheel: zoom · "
           "Ctrl+left drag: sweep the clipping plane · Ctrl+Shift+left drag: turn it · "
           "drag a crop box handle: move that face · Alt+click: what is this? (the value ranges that make the pixel)"));
    connect(m_doc, &Document::volumeChanged, this, [this] {
        m_volumeDirty = true;
        m_tfDirty = true;
        for (InsetCache& cache : m_insetCache) cache.slice.reset();
        placeInset();
        update();
    });
    connect(m_doc, &Document::viewStateChanged, this, &VolumeView::placeInset);
    connect(m_doc, &Document::transferFunctionChanged, this, [this] {
        m_tfDirty = true;
        update();
    });
    connect(m_interaction, &InteractionState::previewChanged, this, [this] {
        m_tfDirty = true;
        update();
    });
    // A TF waiting for derived data (map coordinates, gradients) classifies once it is there.
    connect(m_doc, &Document::derivedDataChanged, this, [this] {
        m_tfDirty = true;
        update();
    });
    connect(m_interaction, &InteractionState::sliceColouringChanged, this, [this] {
        for (InsetCache& cache : m_insetCache) cache.slice.reset();
        for (QWidget* inset : m_insets)
            if (inset) inset->update();
    });
    connect(m_doc, &Document::viewStateChanged, this, qOverload<>(&VolumeView::update));
    // The full-quality frame once an editor's drag ends.
    connect(m_interaction, &InteractionState::interactionChanged, this, [this] {
        if (m_mapHighQuality) m_tfDirty = true;  // the drag used the fast path; classify again
        update();
    });
    m_visibilityTimer.setSingleShot(true);
    m_visibilityTimer.setInterval(300);
    connect(&m_visibilityTimer, &QTimer::timeout, this, &VolumeView::measureViewVisibility);
    m_pauseTimer.setSingleShot(true);
    m_pauseTimer.setInterval(250);
    connect(&m_pauseTimer, &QTimer::timeout, this, [this] {
        m_paused = true;
        update();
    });
    auto* notice = new QLabel(this);
    notice->setObjectName(QStringLiteral("downsampleNotice"));
    notice->setWordWrap(true);
    notice->setStyleSheet(QStringLiteral("QLabel { background: rgba(120, 80, 0, 200); color: white; padding: 4px; }"));
    notice->hide();
    m_noticeLabel = notice;
    auto* error = new QLabel(this);
    error->setObjectName(QStringLiteral("drawError"));
    error->setWordWrap(true);
    error->setAlignment(Qt::AlignCenter);
    error->setStyleSheet(QStringLiteral("QLabel { background: rgba(110, 30, 30, 210); color: white; padding: 8px; }"));
    error->hide();
    m_errorLabel = error;
    m_cropOverlay = new CropBoxOverlay(this, m_doc);
    auto showCrop = [this] {
        m_cropOverlay->setVisible(m_doc->volume() && m_doc->viewState().crop.enabled);
        m_cropOverlay->update();
    };
    connect(m_doc, &Document::viewStateChanged, this, showCrop);
    connect(m_doc, &Document::volumeChanged, this, showCrop);
    showCrop();
}

std::optional<CropBoxHandles> VolumeView::cropHandles() const {
    const auto& volume = m_doc->volume();
    if (!volume || !m_doc->viewState().crop.enabled) return std::nullopt;
    const VolumeFrame frame(*volume);
    return CropBoxHandles(m_doc->viewState().crop, m_doc->viewState().camera, frame.halfExtent, frame.radius, size());
}

void VolumeView::showDrawError(const QString& error) {
    if (error == m_drawError) return;
    m_drawError = error;
    auto* label = static_cast<QLabel*>(m_errorLabel);
    label->setText(error);
    label->setVisible(!error.isEmpty());
}

void VolumeView::requestSurfaceFormat() {
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(0);
    QSurfaceFormat::setDefaultFormat(format);
}

VolumeView::~VolumeView() {
    if (m_jobs) m_jobs->cancel(m_voxelColoursJob);
    if (m_glOk) {
        makeCurrent();
        m_renderer.release();
        doneCurrent();
    }
}

void VolumeView::setSettings(const gl::RenderSettings& settings) {
    gl::RenderSettings s = settings;
    s.stepVoxels = std::clamp(s.stepVoxels, 0.05f, 8.f);
    if (s == m_settings) return;
    m_settings = s;
    emit settingsChanged();
    update();
}

void VolumeView::editSettings(const gl::RenderSettings& settings, const QString& text) {
    m_doc->undoStack()->push(new SetRenderSettingsCommand(this, m_settings, settings, text));
}

void VolumeView::setStepVoxels(float step) {
    gl::RenderSettings s = m_settings;
    s.stepVoxels = step;
    setSettings(s);
}

void VolumeView::setShading(bool on) {
    gl::RenderSettings s = m_settings;
    s.shading = on;
    setSettings(s);
}

void VolumeView::setPreIntegration(bool on) {
    gl::RenderSettings s = m_settings;
    s.preIntegration = on ? gl::PreIntegrationMode::Full : gl::PreIntegrationMode::Post;
    setSettings(s);
}

void VolumeView::setMapHighQuality(bool on) {
    m_mapHighQuality = on;
    m_tfDirty = true;
    update();
}

gl::RenderSettings VolumeView::frameSettings(bool interactive) const {
    gl::RenderSettings s = m_settings;
    // While the user drags, the share of samples (or slices; pre-integration keeps thin features)
    // and pixels that the measured frame time allows for the target rate; the full frame follows
    // when the drag pauses or ends.
    if (interactive) {
        const gl::LevelOfDetail::Reduction r = m_lod.reduction();
        s.stepVoxels *= r.stepFactor;
        s.resolutionScale = r.resolutionScale;
        s.interactive = true;
    }
    return s;
}

bool VolumeView::interactiveNow() const { return (m_drag != Drag::None && !m_paused) || m_interaction->isInteracting(); }

void VolumeView::initializeGL() {
    QString error;
    m_glOk = m_renderer.initialize(&error);
    if (!m_glOk) qWarning("Volume renderer unavailable: %s", qPrintable(error));
    m_glDescription = m_glOk ? QStringLiteral("%1 (%2)").arg(reinterpret_cast<const char*>(context()->functions()->glGetString(GL_RENDERER)),
                                                             reinterpret_cast<const char*>(context()->functions()->glGetString(GL_VERSION)))
                             : tr("OpenGL 3.3 is not available; the view cannot draw");
    emit glReady(m_glOk, m_glDescription);
}

void VolumeView::drawVolume(QSize pixels, bool interactive) {
    if (!m_glOk) {
        auto* f = context()->functions();
        f->glClearColor(0.1f, 0.1f, 0.12f, 1.f);
        f->glClear(GL_COLOR_BUFFER_BIT);
        return;
    }
    if (m_volumeDirty) {
        m_volumeDirty = false;
        const QString before = m_renderer.notice();
        if (const auto& volume = m_doc->volume())
            m_renderer.uploadVolume(*volume);
        else
            m_renderer.clearVolume();
        if (m_renderer.notice() != before) {
            if (m_noticeLabel) {
                static_cast<QLabel*>(m_noticeLabel)->setText(m_renderer.notice());
                m_noticeLabel->setVisible(!m_renderer.notice().isEmpty());
            }
            QMetaObject::invokeMethod(
                this, [this] { emit noticeChanged(m_renderer.notice()); }, Qt::QueuedConnection);
        }
        m_tfDirty = true;
    }
    if (m_tfDirty) {
        m_tfDirty = false;
        if (const auto& volume = m_doc->volume()) {
            // Classified once per change, shared with the host (InteractionState).
            const auto shown = m_interaction->displayedClassification();
            const bool perVoxel = shown && m_mapHighQuality && !m_interaction->previewTransferFunction() && !m_interaction->isInteracting() &&
                                  shown->drawable() && shown->classification.as<CoordinateLookup>();
            if (m_voxelColoursFrom != shown) m_voxelColours.reset(), m_voxelColoursFrom.reset();  // 4 bytes a voxel, gone
            if (!shown) {
                m_renderer.uploadClassification(*volume, Classification::refused(tr("no transfer function")));
            } else if (perVoxel && m_voxelColours) {
                m_renderer.uploadClassification(*volume, *m_voxelColours);
            } else {
                m_renderer.uploadClassification(*volume, *shown);
                if (perVoxel)
                    QMetaObject::invokeMethod(
                        this, [this, shown] { evaluateVoxelColours(shown); }, Qt::QueuedConnection);
            }
            // Called from paintGL: the label changes after the frame.
            const QString error = m_renderer.canDraw() ? QString() : m_renderer.drawError();
            QMetaObject::invokeMethod(
                this, [this, error] { showDrawError(error); }, Qt::QueuedConnection);
        }
    }
    m_lastSlices = m_renderer.draw(pixels, m_doc->viewState(), frameSettings(interactive));
    // A shader this driver refused draws nothing: say so rather than show an empty view (and take
    // the message back once a frame draws, e.g. with other settings).
    const QString failure = m_renderer.lastDrawFailure();
    if (failure.isEmpty() != m_shaderFailureShown) return;
    m_shaderFailureShown = !failure.isEmpty();
    const QString message = failure.isEmpty() ? QString() : tr("This graphics driver could not compile the renderer's shader: %1").arg(failure);
    QMetaObject::invokeMethod(
        this, [this, message] { showDrawError(message); }, Qt::QueuedConnection);
}

void VolumeView::evaluateVoxelColours(const std::shared_ptr<const ValidatedClassification>& from) {
    if (m_voxelColoursPending == from || (m_voxelColoursFrom == from && m_voxelColours)) return;
    const auto volume = m_doc->volume();
    if (!volume || !m_jobs) return;
    m_jobs->cancel(m_voxelColoursJob);
    m_voxelColoursPending = from;
    auto result = std::make_shared<std::shared_ptr<const ValidatedClassification>>();
    m_voxelColoursJob = m_jobs->submit(
        tr("Colouring every voxel of the map TF"),
        [from, volume, result](JobControl& control) {
            Classification colours(evaluatePerVoxel(*from->classification.as<CoordinateLookup>()));
            control.throwIfCancelled();
            *result = std::make_shared<const ValidatedClassification>(ValidatedClassification::of(std::move(colours), *volume));
        },
        [view = QPointer<VolumeView>(this), from, result](const JobOutcome& outcome) {
            if (!view) return;
            if (view->m_voxelColoursPending == from) view->m_voxelColoursPending.reset();
            // A TF changed meanwhile: the next frame asks again for the new one.
            if (outcome.status != JobOutcome::Status::Finished || view->m_interaction->displayedClassification() != from) return;
            view->m_voxelColoursFrom = from;
            view->m_voxelColours = *result;
            view->m_tfDirty = true;
            view->update();
        });
}

void VolumeView::paintGL() {
    const bool interactive = interactiveNow();
    if (!interactive) {
        drawVolume(size() * devicePixelRatioF(), false);
        m_visibilityTimer.start();
        return;
    }
    m_visibilityTimer.stop();
    if (m_visibilityJob && m_jobs) m_jobs->cancel(m_visibilityJob);  // the user moves: no CPU for a stale view
    // An interactive frame is timed to the end of its drawing (glFinish: GL otherwise returns
    // before the work is done), and the next one adapts to it.
    QElapsedTimer clock;
    clock.start();
    drawVolume(size() * devicePixelRatioF(), true);
    context()->functions()->glFinish();
    m_lod.measured(double(clock.nsecsElapsed()) * 1e-6);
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
    RenderOptions options = gl::referenceOptions(frameSettings(interactive), size);
    options.preClassifyLookups = m_mapHighQuality && !m_interaction->previewTransferFunction();
    return renderVolume(*volume, *m_interaction->displayedTransferFunction(), m_doc->viewState(), options, nullptr, &m_doc->derived());
}

// A clipping plane's slice as a grey-level inset at the view's top right, with the probed voxel
// marked (thesis 4.3.5); one per plane that is on with its inset, the active plane's framed. A
// child widget, so it composes over the GL content everywhere (screen, grabs) and takes its own
// mouse events: hovering probes, clicking raises the opacity.
class SliceInset : public QWidget {
public:
    SliceInset(VolumeView* view, Document* doc, InteractionState* interaction, int plane)
        : QWidget(view), m_view(view), m_doc(doc), m_interaction(interaction), m_plane(plane) {
        // The first keeps the name it has always had (tests, scripts).
        setObjectName(plane == 0 ? QStringLiteral("clippingPlaneInset") : QStringLiteral("clippingPlaneInset%1").arg(plane + 1));
        setMouseTracking(true);
        setCursor(Qt::CrossCursor);
        setToolTip(VolumeView::tr("Clipping plane %1's slice: hover to probe a voxel, click to raise its opacity").arg(plane + 1));
        connect(m_interaction, &InteractionState::probeChanged, this, qOverload<>(&QWidget::update));
    }

protected:
    void paintEvent(QPaintEvent*) override {
        const PlaneSlice* slice = m_view->inset(m_plane);
        if (!slice) return;
        QPainter p(this);
        const QRect r(0, 0, width(), width());
        p.drawImage(r, slice->image);
        const bool active = m_doc->viewState().clipping.active == m_plane;
        p.setPen(QPen(active ? QColor(255, 210, 60) : QColor(200, 200, 210), active ? 2 : 1));
        p.drawRect(r.adjusted(0, 0, -1, -1));
        if (m_doc->viewState().clipping.planes.size() > 1) {
            p.setPen(Qt::white);
            p.drawText(r.adjusted(4, 2, -4, -2), Qt::AlignLeft | Qt::AlignTop, QString::number(m_plane + 1));
        }
        if (const auto& probe = m_interaction->probe()) {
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
        const PlaneSlice* slice = m_view->inset(m_plane);
        if (!slice || !m_doc->volume() || event->position().y() >= width()) return;
        m_interaction->setProbe(slice->probe(*m_doc->volume(), event->position() * double(slice->image.width()) / width()));
    }
    void mouseReleaseEvent(QMouseEvent* event) override {
        if (event->button() == Qt::LeftButton && m_interaction->probe()) m_interaction->clickProbe(*m_interaction->probe());
    }
    void leaveEvent(QEvent*) override { m_interaction->setProbe(std::nullopt); }

private:
    VolumeView* m_view;
    Document* m_doc;
    InteractionState* m_interaction;
    int m_plane;
};

void VolumeView::placeInset() {
    const auto& planes = m_doc->viewState().clipping.planes;
    int shown = 0;
    for (std::size_t i = 0; i < planes.size(); ++i) shown += planes[i].enabled && planes[i].inset;
    for (int i = 0; i < ClippingPlanes::kMaxPlanes; ++i) {
        if (!m_insets[std::size_t(i)]) m_insets[std::size_t(i)] = new SliceInset(this, m_doc, m_interaction, i);
        m_insets[std::size_t(i)]->hide();
    }
    // Stacked down the right edge, smaller as there are more.
    int row = 0;
    for (std::size_t i = 0; i < planes.size() && m_doc->volume(); ++i) {
        if (!planes[i].enabled || !planes[i].inset) continue;
        const QRect r = insetRect(row++, shown);
        m_insets[i]->setGeometry(r.x(), r.y(), r.width(), r.height() + 18);
        m_insets[i]->show();
        m_insets[i]->update();
    }
}

void VolumeView::resizeEvent(QResizeEvent* event) {
    QOpenGLWidget::resizeEvent(event);
    placeInset();
    m_noticeLabel->setGeometry(8, height() - 52, std::max(100, width() - 16), 44);
    m_cropOverlay->setGeometry(rect());
    m_cropOverlay->lower();  // under the inset and the labels
    m_errorLabel->setGeometry(16, height() / 2 - 40, std::max(100, width() - 32), 80);
}

QRect VolumeView::insetRect(int row, int rows) const {
    int side = std::clamp(std::min(width(), height()) / 4, 96, 240);
    side = std::max(48, std::min(side, (height() - 16) / std::max(1, rows) - 26));
    return QRect(width() - side - 8, 8 + row * (side + 26), side, side);
}

const PlaneSlice* VolumeView::inset(int plane) {
    const auto& volume = m_doc->volume();
    const auto& planes = m_doc->viewState().clipping.planes;
    if (!volume || plane < 0 || plane >= int(planes.size()) || !planes[std::size_t(plane)].enabled) return nullptr;
    const ClippingPlane& clip = planes[std::size_t(plane)];
    InsetCache& cache = m_insetCache[std::size_t(plane)];
    if (!cache.slice || !(clip == cache.plane) || cache.field != m_doc->activeField()) {
        cache.slice = PlaneSlice::compute(*volume, clip, 192, m_doc->activeField());
        cache.plane = clip;
        cache.field = m_doc->activeField();
        // A designer's colouring of the slice (map coordinates, say), over the grey.
        if (const auto& colouring = m_interaction->sliceColouring()) {
            const float op = m_interaction->sliceColouringOpacity();
            QImage& img = cache.slice->image;
            img = img.convertToFormat(QImage::Format_RGB32);
            for (int y = 0; y < img.height(); ++y) {
                auto* line = reinterpret_cast<QRgb*>(img.scanLine(y));
                for (int x = 0; x < img.width(); ++x) {
                    const auto voxel = cache.slice->probe(*volume, QPointF(x + 0.5, y + 0.5));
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
    return &*cache.slice;
}

void VolumeView::measureViewVisibility() {
    const auto& volume = m_doc->volume();
    const auto shown = m_interaction->displayedClassification();
    if (!volume || !shown || !shown->drawable() || interactiveNow()) return;
    const QSize frame = size() * devicePixelRatioF();
    const QSize pixels(std::max(8, int(float(frame.width()) * kVisibilityScale)), std::max(8, int(float(frame.height()) * kVisibilityScale)));
    const gl::RenderSettings settings = frameSettings(false);
    // On a GPU the GL pass takes a millisecond or two. Under a software rasteriser the "GPU" is
    // these cores, and the pass would hold the GUI thread for half a frame: the CPU reference
    // measures on the job runner instead, and never blocks the window.
    if (m_glOk && context() && !m_renderer.isSoftwareRasteriser()) {
        makeCurrent();
        VisibilityHistogram histogram = m_renderer.measureVisibility(pixels, m_doc->viewState(), settings);
        doneCurrent();
        if (!histogram.isEmpty()) {
            m_interaction->setViewVisibility(std::make_shared<const VisibilityHistogram>(std::move(histogram)));
            return;
        }
    }
    // No storage buffers, or a software rasteriser: the CPU reference, in the background, at the
    // same rays (and a sample distance no finer than half a pixel's footprint: with pre-integration
    // a finer one changes nothing a quarter of the rays resolve).
    if (!m_jobs) return;
    if (m_visibilityJob) m_jobs->cancel(m_visibilityJob);
    auto result = std::make_shared<VisibilityHistogram>();
    const ViewState view = m_doc->viewState();
    RenderOptions options = gl::referenceOptions(settings, pixels);
    options.shading = false;  // colour only: visibility is opacity
    if (options.preIntegrated) options.stepVoxels = std::max(options.stepVoxels, thumbnailStep(*volume, pixels));
    // One core: the window and its frames keep the others (two here, where llvmpipe draws on both).
    options.threads = 1;
    m_visibilityJob = m_jobs->submit(
        tr("Visibility histogram"),
        [volume, shown, view, options, result](JobControl& control) {
            *result = measureVisibility(*volume, shown->classification, view, options, &control);
        },
        [self = QPointer<VolumeView>(this), volume, result](const JobOutcome& outcome) {
            if (!self) return;
            self->m_visibilityJob = 0;
            if (outcome.status != JobOutcome::Status::Finished || self->m_doc->volume() != volume || result->isEmpty()) return;
            self->m_interaction->setViewVisibility(std::make_shared<const VisibilityHistogram>(std::move(*result)));
        });
}

void VolumeView::whatIsThis(QPointF pos) {
    const auto& volume = m_doc->volume();
    const auto shown = m_interaction->displayedClassification();
    if (!volume || !shown || !shown->drawable()) return;
    RenderOptions options = gl::referenceOptions(frameSettings(false), size());
    options.shading = false;
    VisibilityHistogram ray = measureVisibility(*volume, shown->classification, m_doc->viewState(), options, nullptr, nullptr, pos.toPoint());
    m_interaction->setRayVisibility(ray.isEmpty() || ray.total() <= 0.0 ? nullptr : std::make_shared<const VisibilityHistogram>(std::move(ray)));
}

void VolumeView::mousePressEvent(QMouseEvent* event) {
    m_lastPos = m_pressPos = event->position().toPoint();
    if (event->button() == Qt::LeftButton && (event->modifiers() & Qt::AltModifier)) {
        whatIsThis(event->position());
        return;
    }
    const bool shift = event->modifiers() & Qt::ShiftModifier, ctrl = event->modifiers() & Qt::ControlModifier;
    const auto handles = cropHandles();
    const auto face = handles && !ctrl && !shift ? handles->faceAt(event->position()) : std::nullopt;
    if (event->button() == Qt::LeftButton && face) {
        m_drag = Drag::CropFace;
        m_cropFace = face;
    } else if (event->button() == Qt::LeftButton)
        m_drag = ctrl && shift ? Drag::TurnPlane : ctrl ? Drag::Sweep : shift ? Drag::Pan : Drag::Rotate;
    else if (event->button() == Qt::MiddleButton)
        m_drag = Drag::Pan;
    else if (event->button() == Qt::RightButton)
        m_drag = Drag::Zoom;
    if ((m_drag == Drag::Sweep || m_drag == Drag::TurnPlane) && !m_doc->viewState().clip().enabled) {
        ClippingPlane clip = m_doc->viewState().clip();
        clip.enabled = true;
        m_doc->editClippingPlane(clip, tr("Sweep clipping plane"), EditPhase::Dragging);
    }
}

void VolumeView::mouseMoveEvent(QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    const QPoint d = pos - m_lastPos;
    m_lastPos = pos;
    if (m_drag != Drag::None) {
        m_paused = false;
        m_pauseTimer.start();
    }
    Camera cam = m_doc->viewState().camera;
    switch (m_drag) {
        case Drag::None: {
            // Hovering the clipping plane, or its slice in the inset, probes the voxel under the pointer.
            if (const auto& volume = m_doc->volume()) {
                m_interaction->setProbe(probeClippingPlane(*volume, m_doc->viewState(), event->position(), size()));
            }
            // A crop box face handle under the pointer is highlighted: a press drags it.
            const auto handles = cropHandles();
            const auto face = handles ? handles->faceAt(event->position()) : std::nullopt;
            if (face != m_cropFace) {
                m_cropFace = face;
                setCursor(face ? Qt::SizeAllCursor : Qt::ArrowCursor);
                m_cropOverlay->update();
            }
            return;
        }
        case Drag::CropFace: {
            const auto handles = cropHandles();
            if (!handles || !m_cropFace) return;
            const CropBox box = handles->dragged(*m_cropFace, QPointF(pos - d), QPointF(pos), m_doc->volume()->dimensions());
            m_doc->editCropBox(box, tr("Move a face of the crop box"), EditPhase::Dragging);
            return;
        }
        case Drag::Rotate: {
            // Trackball: the drag turns the volume about the view axis perpendicular to it, half a
            // degree a pixel, whatever the current orientation.
            const float length = std::hypot(float(d.x()), float(d.y()));
            if (length <= 0.f) return;
            cam.rotateInView(QQuaternion::fromAxisAndAngle(QVector3D(float(d.y()), float(d.x()), 0.f) / length, 0.5f * length));
            break;
        }
        case Drag::Pan: cam.pan += QVector2D(float(d.x()), float(-d.y())) * (2.f / float(std::max(1, height())) / cam.zoom); break;
        case Drag::Zoom: cam.zoom = std::clamp(cam.zoom * std::exp(-0.01f * float(d.y())), 0.1f, 20.f); break;
        case Drag::TurnPlane: {
            // The plane's normal turns like the trackball turns the volume: about the view axis
            // perpendicular to the drag, half a degree a pixel; the plane keeps its offset.
            const float length = std::hypot(float(d.x()), float(d.y()));
            if (length <= 0.f) return;
            ClippingPlane clip = m_doc->viewState().clip();
            const QMatrix4x4 toView = cam.rotationMatrix();
            QMatrix4x4 turn;
            turn.rotate(QQuaternion::fromAxisAndAngle(QVector3D(float(d.y()), float(d.x()), 0.f) / length, 0.5f * length));
            clip.normal = (toView.inverted() * turn * toView).mapVector(clip.normal).normalized();
            m_doc->editClippingPlane(clip, tr("Turn clipping plane"), EditPhase::Dragging);
            return;
        }
        case Drag::Sweep: {
            ClippingPlane clip = m_doc->viewState().clip();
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
        if (auto probe = probeClippingPlane(*m_doc->volume(), m_doc->viewState(), event->position(), size())) m_interaction->clickProbe(*probe);
    }
    if (m_drag == Drag::Sweep) m_doc->editClippingPlane(m_doc->viewState().clip(), tr("Sweep clipping plane"), EditPhase::Finished);
    if (m_drag == Drag::TurnPlane) m_doc->editClippingPlane(m_doc->viewState().clip(), tr("Turn clipping plane"), EditPhase::Finished);
    if (m_drag == Drag::CropFace) m_doc->editCropBox(m_doc->viewState().crop, tr("Move a face of the crop box"), EditPhase::Finished);
    m_drag = Drag::None;
    m_pauseTimer.stop();
    m_paused = false;
    update();  // the full-quality frame
}

void VolumeView::leaveEvent(QEvent*) { m_interaction->setProbe(std::nullopt); }

void VolumeView::wheelEvent(QWheelEvent* event) {
    Camera cam = m_doc->viewState().camera;
    cam.zoom = std::clamp(cam.zoom * std::pow(1.0015f, float(event->angleDelta().y())), 0.1f, 20.f);
    m_doc->setCamera(cam);
}

}  // namespace tfd::app
