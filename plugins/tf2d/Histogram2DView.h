#pragma once
// The 2D designer's plot: the joint histogram of the TF's two attributes (log-scaled counts,
// axes in the attributes' units) with the TF's widgets drawn over it, filled with their colours.
//   Double-click on empty plot: adds a widget of the current shape there.
//   Left-drag a widget: moves it; drag a handle: resizes it (rectangle corners, the triangle's
//   top corner and its lower edge, the Gaussian's two sigmas); Shift+drag a Gaussian: turns it.
//   Delete: removes the selected widget. Wheel: zoom about the cursor; middle or Alt+left drag: pan.
// Every gesture is one undoable edit of the document's TF (a drag is one command). The probed
// voxel (the clipping-plane inset, the slice views) is marked where its two attributes put it.

#include "Histogram2D.h"
#include "TransferFunction2D.h"

#include "tfd/Document.h"
#include "tfd/InteractionState.h"

#include <QWidget>

#include <memory>
#include <optional>

namespace tfd::tf2d {

class Histogram2DView : public QWidget {
    Q_OBJECT
public:
    Histogram2DView(Document* document, InteractionState* interaction, QWidget* parent = nullptr);

    void setHistogram(std::shared_ptr<const tf2d::Histogram2D> histogram);
    const std::shared_ptr<const tf2d::Histogram2D>& histogram() const { return m_histogram; }
    // The shape double-clicks add.
    void setShape(tf2d::Widget::Shape shape) { m_shape = shape; }
    tf2d::Widget::Shape shape() const { return m_shape; }
    int selected() const { return m_selected; }
    void select(int widget);
    // Adds a widget of the current shape centred at (x, y), as one edit; returns its index.
    int addWidget(double x, double y);
    void removeSelected();
    void fitToHistogram();

    // Geometry, public for tests that drive the widget with real mouse events.
    QRectF plotRect() const;
    QPointF toScreen(double x, double y) const;
    QPointF toPlot(QPointF screen) const;
    // Where the handles of widget `index` are, in widget pixels.
    std::vector<QPointF> handles(int index) const;

    QSize sizeHint() const override { return {520, 360}; }

signals:
    void selectionChanged();
    void hoverChanged(const QString& text);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    enum class Drag { None, Move, Handle, Rotate, Pan };
    const tf2d::TransferFunction2D* tf() const;
    void commit(std::vector<tf2d::Widget> widgets, const QString& text, EditPhase phase);
    int widgetAt(QPointF screen) const;
    int handleAt(QPointF screen) const;
    void dragTo(QPointF screen, EditPhase phase);
    void paintAxes(QPainter& p, const QRectF& r) const;
    void paintVisibility(QPainter& p) const;
    void paintWidgets(QPainter& p) const;
    void paintProbe(QPainter& p) const;

    Document* m_doc;
    InteractionState* m_interaction;
    std::shared_ptr<const tf2d::Histogram2D> m_histogram;
    QImage m_histogramImage;
    ValueRange m_viewX{0, 1}, m_viewY{0, 1};
    tf2d::Widget::Shape m_shape = tf2d::Widget::Shape::Triangle;
    int m_selected = -1;
    Drag m_drag = Drag::None;
    int m_handle = -1;
    QPointF m_pressPlot;  // plot coordinates where the drag began
    QPointF m_lastScreen;
    tf2d::Widget m_pressWidget;  // the widget as it was when the drag began
    ValueRange m_pressViewX, m_pressViewY;
};

}  // namespace tfd::tf2d
