#pragma once
// The central 3D view: a QOpenGLWidget that ray casts the document's volume with its TF. It reads
// the document (volume, TF, view state) and writes only the camera (navigation) and the clipping
// plane (through undoable commands).

#include "tfd/CpuRenderer.h"
#include "tfd/Document.h"
#include "tfd/MapTransferFunction.h"
#include "tfd/SomReduction.h"
#include "tfd/Probe.h"
#include "render/GlVolumeRenderer.h"

#include <QOpenGLWidget>
#include <QTimer>

#include <memory>

namespace tfd::app {

class VolumeView : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit VolumeView(Document* document, QWidget* parent = nullptr);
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
    float stepVoxels() const { return m_settings.stepVoxels; }
    void setStepVoxels(float step);
    bool shading() const { return m_settings.shading; }
    void setShading(bool on);
    bool preIntegration() const { return m_settings.preIntegration != gl::PreIntegrationMode::Post; }
    void setPreIntegration(bool on);  // on: full pre-integration; off: post-classification
    // Shown over the view and in the status bar: the volume had to be downsampled for the GPU.
    QString notice() const { return m_renderer.notice(); }
    // Slices drawn in the last frame by the slicer back-end (0 for the ray caster).
    int lastSliceCount() const { return m_lastSlices; }
    // The settings of a frame: `interactive` (the user drags and has not paused) takes about a
    // quarter of the samples or slices at 0.4 of the resolution.
    gl::RenderSettings frameSettings(bool interactive) const;
    // Map TFs: classify every voxel into an RGBA volume (shaded by its opacity gradient) instead of
    // looking the TF up per sample; while the user drags or previews, the lookup path is used.
    bool mapHighQuality() const { return m_mapHighQuality; }
    void setMapHighQuality(bool on);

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
    QRect insetRect() const;
    const PlaneSlice* inset();  // the clipping plane's slice, recomputed when the plane changes
    void placeInset();
    bool interactiveNow() const;

    Document* m_doc;
    gl::GlVolumeRenderer m_renderer;
    gl::RenderSettings m_settings;
    bool m_volumeDirty = true, m_tfDirty = true;
    bool m_glOk = false;
    QString m_glDescription;
    bool m_mapHighQuality = false;
    int m_lastSlices = 0;
    // While a drag pauses, the full-quality frame is drawn (and the drag goes on reduced).
    QTimer m_pauseTimer;
    bool m_paused = false;
    QWidget* m_noticeLabel = nullptr;

    enum class Drag { None, Rotate, Pan, Zoom, Sweep, TurnPlane };
    Drag m_drag = Drag::None;
    QPoint m_lastPos;
    QPoint m_pressPos;
    std::optional<PlaneSlice> m_slice;
    ClippingPlane m_sliceClip;
    QWidget* m_insetWidget = nullptr;
};

}  // namespace tfd::app
