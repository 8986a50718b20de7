#pragma once
// The slice views hospital users expect beside the 3D view: axial, coronal and sagittal (MPR),
// one window/level for all three (right-drag, or the data's DICOM presets), the wheel steps
// through slices, a click moves the crosshair that links the three views, hovering probes the
// voxel for the TF editors (as the clipping plane does), and a double-click puts the clipping
// plane on that slice. The 3D view's cropping box is outlined where it cuts each slice. With a
// designer's brush set (InteractionState::brush), a left drag paints instead of moving the
// crosshair and Ctrl+wheel resizes the brush; labels (strokes, label maps) are drawn over the grey.

#include "tfd/Document.h"
#include "tfd/InteractionState.h"
#include "tfd/Mpr.h"

#include <QJsonObject>
#include <QWidget>

#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPainter;

namespace tfd::app {

class SliceView;

class MprPanel : public QWidget {
    Q_OBJECT
public:
    MprPanel(Document* document, InteractionState* interaction, QWidget* parent = nullptr);
    InteractionState* interaction() const { return m_interaction; }
    // The field shown (the document's active field).
    int field() const { return m_field; }

    const Mpr::Voxel& cursor() const { return m_cursor; }
    void setCursor(const Mpr::Voxel& voxel);
    double windowCentre() const { return m_centre; }
    double windowWidth() const { return m_width; }
    void setWindow(double centre, double width);
    // The thick slab every view shows (Off: the slice itself).
    const Mpr::Slab& slab() const { return m_slab; }
    void setSlab(const Mpr::Slab& slab);
    // What a session keeps of the slab: {"mode": off|mip|minip|mean, "thickness": mm}.
    QJsonObject slabToJson() const;
    void slabFromJson(const QJsonObject& json);
    SliceView* view(Mpr::Plane plane) const;

signals:
    void cursorChanged();
    void windowChanged();

private:
    void volumeChanged();
    void fillPresets();
    void updateLabel();

    Document* m_doc;
    InteractionState* m_interaction;
    int m_field = 0;
    Mpr::Voxel m_cursor{0, 0, 0};
    double m_centre = 0.5, m_width = 1.0;
    SliceView* m_views[3] = {};
    QComboBox* m_presets = nullptr;
    QLabel* m_label = nullptr;
    Mpr::Slab m_slab;
    QComboBox* m_slabMode = nullptr;
    QDoubleSpinBox* m_slabThickness = nullptr;
};

// One plane: the slice at the cursor, scaled to the widget with the voxels' true proportions.
class SliceView : public QWidget {
    Q_OBJECT
public:
    SliceView(Document* document, MprPanel* panel, Mpr::Plane plane, QWidget* parent = nullptr);
    Mpr::Plane plane() const { return m_plane; }
    int slice() const;
    // Where image pixel (voxel column, row) lands in the widget, and back.
    QRectF imageRect() const;
    QPointF widgetPointOf(QPoint pixel) const;
    QPoint pixelAt(QPointF widgetPoint) const;
    const QImage& image() const { return m_image; }

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void leaveEvent(QEvent*) override;

private:
    void refresh();
    void probeAt(QPointF at);
    void paintCropOutline(QPainter& painter) const;
    void paintLabels(QPainter& painter) const;
    void paintLabelLayer(QPainter& painter, const LabelOverlay& layer) const;
    void paintBrush(QPainter& painter) const;
    // Reports a dab of the interaction state's brush at a widget point (false: not on the image).
    bool dabAt(QPointF at, int phase);

    Document* m_doc;
    MprPanel* m_panel;
    Mpr::Plane m_plane;
    QImage m_image;
    QPoint m_dragStart;
    bool m_painting = false;
    std::optional<QPointF> m_pointer;  // for the brush outline
    double m_dragCentre = 0, m_dragWidth = 1;
};

}  // namespace tfd::app
