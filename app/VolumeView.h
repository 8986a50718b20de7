#pragma once
// The central 3D view: a QOpenGLWidget that ray casts the document's volume with its TF. It reads
// the document (volume, TF, view state) and writes only the camera (navigation) and the clipping
// plane (through undoable commands).

#include "tfd/CpuRenderer.h"
#include "tfd/Document.h"
#include "tfd/MapTransferFunction.h"
#include "tfd/SomReduction.h"
#include "tfd/Probe.h"

#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLWidget>

#include <memory>

class QOpenGLShaderProgram;
class QOpenGLVertexArrayObject;

namespace tfd::app {

class VolumeView : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {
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
    float stepVoxels() const { return m_stepVoxels; }
    void setStepVoxels(float step);
    bool shading() const { return m_shading; }
    void setShading(bool on);
    bool preIntegration() const { return m_preIntegration; }
    void setPreIntegration(bool on);
    // Map TFs: classify every voxel into an RGBA volume (shaded by its opacity gradient) instead of
    // looking the TF up per sample; while the user drags or previews, the lookup path is used.
    bool mapHighQuality() const { return m_mapHighQuality; }
    void setMapHighQuality(bool on);

signals:
    void glReady(bool ok, const QString& description);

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
    void uploadVolume();
    void uploadTransferFunction();
    void uploadMapTransferFunction(const MapTransferFunction& tf);
    void releaseTextures();

    Document* m_doc;
    std::unique_ptr<QOpenGLShaderProgram> m_program;
    std::unique_ptr<QOpenGLVertexArrayObject> m_vao;
    GLuint m_volumeTex = 0, m_tfTex = 0, m_cumTex = 0;
    GLuint m_coordTex = 0, m_mapTex = 0, m_mapCube = 0, m_rgbaTex = 0;
    QString m_coordId;           // the map coordinates in m_coordTex
    int m_classification = 0;    // what the last TF upload set up (shader's classification)
    bool m_volumeDirty = true, m_tfDirty = true;
    bool m_glOk = false;
    QString m_glDescription;
    float m_stepVoxels = 0.5f;
    bool m_shading = true;
    bool m_preIntegration = true;
    bool m_mapHighQuality = false;

    enum class Drag { None, Rotate, Pan, Zoom, Sweep };
    Drag m_drag = Drag::None;
    QPoint m_lastPos;
    QPoint m_pressPos;
    std::optional<PlaneSlice> m_slice;
    ClippingPlane m_sliceClip;
    QWidget* m_insetWidget = nullptr;
};

}  // namespace tfd::app
