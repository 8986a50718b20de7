#pragma once
// The 1D TF plot: x is the data value in the volume's units (HU for CT), y the opacity. The data
// histogram (log scale by default) is drawn behind; the area under the opacity curve is painted
// with the TF's own colours. Two modes:
//   Points: click adds a point, drag moves it, right-click removes it.
//   Draw:   left-drag draws the opacity curve through the dragged positions (thesis 4.3.5).
// In both, right-drag on empty plot selects an interval of influence (painted, scaled by keys);
// the wheel zooms about the cursor (the value under it stays put); middle or Alt+left drag pans.
// The probed voxel's value (the renderer's clipping plane) is marked with a white square. Over the
// data histogram, in orange, the view's visibility histogram (what each value adds to the image,
// measured after each full frame), with a toggle; in green, the visibility along one pixel's ray
// after "What is this?" (Alt+click on the 3D view). The selected interval is the interaction
// state's selected range, which "Make visible" acts on.
// Every change is one undoable command; a drag is one command.

#include "TfEdits.h"
#include "tfd/Document.h"
#include "tfd/InteractionState.h"
#include "tfd/TransferFunction1D.h"

#include <QWidget>

#include <optional>
#include <vector>

namespace tfd::manual {

class TransferFunctionPlot : public QWidget {
    Q_OBJECT
public:
    enum class Mode { Points, Draw };
    struct Interval {
        double lo, hi;
    };

    // `interaction` may be null (no probe marks or clicks then).
    TransferFunctionPlot(Document* document, InteractionState* interaction, QWidget* parent = nullptr);

    Mode mode() const { return m_mode; }
    void setMode(Mode mode);
    bool logHistogram() const { return m_logHistogram; }
    void setLogHistogram(bool on);
    bool showsVisibility() const { return m_showVisibility; }
    void setShowVisibility(bool on);
    // The share of the view's visibility in the histogram bin of `value` (nullopt: none measured).
    std::optional<double> visibilityShareAt(double value) const;

    // The visible value window.
    ValueRange viewRange() const { return m_view; }
    void setViewRange(ValueRange range);
    void fitToData();    // the values that hold 99.8 % of the voxels
    void fitToWindow();  // the TF's whole range

    std::optional<Interval> interval() const { return m_interval; }
    void setInterval(std::optional<Interval> interval);
    void paintInterval(const QColor& colour);
    void scaleInterval(float factor);
    // Inserts a shape over the interval (or over the middle third of the view without one).
    void insertShape(manual::Shape shape, float peak);

    int selectedPoint() const { return m_selected; }
    void editSelectedPoint(double value, float opacity, const QColor& colour);

    // Geometry, public for tests that drive the widget with real mouse events.
    QRectF plotRect() const;
    QPointF toScreen(double value, double opacity) const;
    double valueAt(double x) const;
    double opacityAt(double y) const;

    QSize sizeHint() const override { return {560, 230}; }

signals:
    void hoverChanged(const QString& text);
    void selectionChanged();

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    enum class Drag { None, Point, Draw, Interval, Pan };
    const TransferFunction1D* tf() const { return m_doc->transferFunction1D(); }
    int pointNear(const QPointF& pos) const;
    bool pointsVisible() const;
    void recomputeHistogram();
    void resetView();
    void select(int index);
    void commit(TransferFunction1D edited, const QString& text, EditPhase phase = EditPhase::Single);

    Document* m_doc;
    InteractionState* m_interaction;
    int m_histogramField = 0;
    Mode m_mode = Mode::Points;
    bool m_logHistogram = true;
    bool m_showVisibility = true;
    ValueRange m_view{0.0, 1.0};
    std::vector<std::uint64_t> m_counts;  // histogram over m_histogramRange
    ValueRange m_histogramRange;
    std::optional<Interval> m_interval;
    int m_selected = -1;
    Drag m_drag = Drag::None;
    QPointF m_dragLast;
    double m_intervalAnchor = 0.0;
    std::optional<QPointF> m_hover;  // where the value box is drawn
};

}  // namespace tfd::manual
