#pragma once
// The 1D TF plot: x is the data value in the volume's units, y the opacity. The data histogram
// (log scale) is drawn behind, the area under the opacity curve is painted with the TF's own
// colours, and the control points can be added, dragged, recoloured and removed. Every change is
// one undoable command; a drag is one command.

#include "tfd/Document.h"
#include "tfd/TransferFunction1D.h"

#include <QWidget>

#include <vector>

namespace tfd::plugins {

class TransferFunctionPlot : public QWidget {
    Q_OBJECT
public:
    explicit TransferFunctionPlot(Document* document, QWidget* parent = nullptr);

    // Geometry, public for tests that drive the widget with real mouse events.
    QRectF plotRect() const;
    QPointF toScreen(double value, double opacity) const;
    double valueAt(double x) const;
    double opacityAt(double y) const;
    int selectedPoint() const { return m_selected; }

    QSize sizeHint() const override { return {520, 220}; }

signals:
    void hoverChanged(const QString& text);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    const TransferFunction1D* tf() const { return m_doc->transferFunction1D(); }
    int pointNear(const QPointF& pos) const;
    void recomputeHistogram();
    void commitPoint(int index, ControlPoint point, EditPhase phase, const QString& text);

    Document* m_doc;
    std::vector<double> m_logHistogram;  // normalised to [0, 1]
    int m_selected = -1;
    bool m_dragging = false;
};

}  // namespace tfd::plugins
