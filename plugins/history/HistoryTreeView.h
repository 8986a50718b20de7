#pragma once
// The history tree drawn in a QGraphicsView: one snapshot per saved TF, edges to children, the
// current node framed in red (as in the source system). Click restores a node; the wheel zooms;
// dragging pans.

#include "tfd/Document.h"

#include <QGraphicsView>

namespace tfd::history {

class HistoryTreeView : public QGraphicsView {
    Q_OBJECT
public:
    explicit HistoryTreeView(Document* document, QWidget* parent = nullptr);
    void rebuild();
    // Scene position of a node's centre, for tests.
    QPointF nodeCentre(int id) const;

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    Document* m_doc;
    std::map<int, QPointF> m_centres;
};

}  // namespace tfd::history
