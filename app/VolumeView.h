#pragma once
// The central 3D view: a QOpenGLWidget that ray casts the document's volume with the
// classification of the displayed TF (the interaction state's preview, else the document's TF).
// It reads the document (volume, TF, view state, derived data) and writes only the camera
// (navigation), the clipping plane and the cropping box (through undoable commands: Ctrl+drags
// and the box's face handles) and the probe. A TF that cannot be
// drawn is named over the view with the reason.

#include "CropBoxHandles.h"
#include "render/GlVolumeRenderer.h"
#include "render/LevelOfDetail.h"
#include "tfd/CpuRenderer.h"
#include "tfd/Document.h"
#include "tfd/InteractionState.h"
#include "tfd/JobRunner.h"
#include "tfd/Probe.h"

#include <QOpenGLWidget>
#include <QPointer>
#include <QTimer>

#include <memory>

namespace tfd::app {

class VolumeView : public QOpenGLWidget {
    Q_OBJECT
public:
    // `jobs` evaluates the high-quality map colours (every voxel's) in the background.
    VolumeView(Document* document, InteractionState* interaction, JobRunner* jobs, QWidget* parent = nullptr);
    ~VolumeView() override;

    // The ray caster needs OpenGL 3.3 core: call before the QApplication makes any context.
    static void requestSurfaceFormat();

    // Renders the current view offscreen at any size (export, snapshots). Falls back to the CPU
    // renderer when no GL context could be made.
    QImage renderImage(QSize size, bool interactive = false);
    bool hasGL() const { return m_glOk; }
    QString glDescription() const { return m_glDescription; }
    // Back-end, sample distance, pre-integration, shading and lighting of the main view.
    const gl::RenderSettings& settings() const { return m_settings; }
    void setSettings(const gl::RenderSettings& settings);
    // The same as one undo step on the document's stack, named `text` (the dock's and the View
    // menu's edits).
    void editSettings(const gl::RenderSettings& settings, const QString& text);
    float stepVoxels() const { return m_settings.stepVoxels; }
    void setStepVoxels(float step);
    bool shading() const { return m_settings.shading; }
    void setShading(bool on);
    bool preIntegration() const { return m_settings.preIntegration != gl::PreIntegrationMode::Post; }
    void setPreIntegration(bool on);  // on: full pre-integration; off: post-classification
    // Shown over the view and in the status bar: the volume had to be downsampled for the GPU.
    QString notice() const { return m_renderer.notice(); }
    // The textures and copies the view's renderer holds (Help > Memory).
    std::vector<gl::GlVolumeRenderer::MemoryUse> textureMemory() const { return m_renderer.textureMemory(); }
    // Slices drawn in the last frame by the slicer back-end (0 for the ray caster).
    int lastSliceCount() const { return m_lastSlices; }
    // The settings of a frame: `interactive` (the user drags and has not paused) takes the share
    // of samples and pixels the level of detail chose from the last frames' measured times.
    gl::RenderSettings frameSettings(bool interactive) const;
    gl::LevelOfDetail& levelOfDetail() { return m_lod; }
    // Coordinate lookups (map TFs): evaluate the lookup at every voxel into an RGBA volume (shaded
    // by its opacity gradient) instead of per sample; while the user drags or previews, the
    // per-sample path is used.
    bool mapHighQuality() const { return m_mapHighQuality; }
    // With high-quality map TFs: whether every voxel's colour of the displayed TF is evaluated (the
    // next frame draws them; until then the lookup is drawn).
    bool voxelColoursReady() const { return m_voxelColours && m_voxelColoursFrom == m_interaction->displayedClassification(); }
    void setMapHighQuality(bool on);
    // Why the displayed TF cannot be drawn (empty when it can); shown over the view.
    QString drawError() const { return m_drawError; }
    // The cropping box's edges and face handles in this view (nullopt: no box is on).
    std::optional<CropBoxHandles> cropHandles() const;
    // The face handle under the pointer or being dragged.
    std::optional<CropBoxHandles::Face> activeCropFace() const { return m_cropFace; }
    // The view's visibility histogram (issue 26), measured once the view has been still for a
    // moment after a full frame, at kVisibilityScale of the frame's resolution per axis (a quarter
    // of the rays): by the GL ray caster on a GPU, by the CPU reference on the job runner under a
    // software rasteriser or without storage buffers (never on the GUI thread there); published to
    // the interaction state. Now, for tests.
    void measureViewVisibility();
    static constexpr float kVisibilityScale = 0.5f;
    // "What is this?" (Alt+click): the visibility along the ray of the pixel at `pos` (widget
    // coordinates), published as the interaction state's ray visibility.
    void whatIsThis(QPointF pos);

signals:
    void glReady(bool ok, const QString& description);
    void noticeChanged(const QString& notice);
    void settingsChanged();

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void drawVolume(QSize pixels, bool interactive);
    friend class SliceInset;
    QRect insetRect(int row, int rows) const;
    const PlaneSlice* inset(int plane);  // a clipping plane's slice, recomputed when the plane changes
    void placeInset();
    bool interactiveNow() const;

    void showDrawError(const QString& error);
    // The high-quality path of map TFs (thesis 5.5): every voxel's colour, evaluated on the job
    // runner from one displayed classification and uploaded by the frame after it is done; the
    // lookup is drawn meanwhile. Never in paintGL: at 37 M voxels it takes seconds.
    void evaluateVoxelColours(const std::shared_ptr<const ValidatedClassification>& from);
    Document* m_doc;
    InteractionState* m_interaction;
    QPointer<JobRunner> m_jobs;  // the window's: it may go before the view
    std::shared_ptr<const ValidatedClassification> m_voxelColoursFrom, m_voxelColours, m_voxelColoursPending;
    int m_voxelColoursJob = 0;
    gl::GlVolumeRenderer m_renderer;
    gl::RenderSettings m_settings;
    gl::LevelOfDetail m_lod;
    bool m_volumeDirty = true, m_tfDirty = true;
    bool m_glOk = false;
    QString m_glDescription;
    bool m_mapHighQuality = false;
    int m_lastSlices = 0;
    // While a drag pauses, the full-quality frame is drawn (and the drag goes on reduced).
    QTimer m_pauseTimer;
    // Restarted by every full frame: the visibility histogram waits until the view is still.
    QTimer m_visibilityTimer;
    int m_visibilityJob = 0;
    bool m_paused = false;
    QWidget* m_noticeLabel = nullptr;
    QWidget* m_errorLabel = nullptr;
    bool m_shaderFailureShown = false;  // the view's error is the renderer's shader failure
    QString m_drawError;

    enum class Drag { None, Rotate, Pan, Zoom, Sweep, TurnPlane, CropFace };
    Drag m_drag = Drag::None;
    std::optional<CropBoxHandles::Face> m_cropFace;
    QWidget* m_cropOverlay = nullptr;
    QPoint m_lastPos;
    QPoint m_pressPos;
    struct InsetCache {
        std::optional<PlaneSlice> slice;
        ClippingPlane plane;
        int field = 0;
    };
    std::array<InsetCache, ClippingPlanes::kMaxPlanes> m_insetCache;
    std::array<QWidget*, ClippingPlanes::kMaxPlanes> m_insets{};
};

}  // namespace tfd::app
