#include "HistoryTreeView.h"
#include "HistoryLayout.h"

#include <QGraphicsPixmapItem>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QMouseEvent>
#include <QWheelEvent>

#include <cmath>

namespace tfd::history {

namespace {
constexpr double kThumbW = 96, kThumbH = 72, kGapX = 24, kGapY = 40;
constexpr int kNodeIdRole = 0;
}  // namespace

HistoryTreeView::HistoryTreeView(Document* document, QWidget* parent) : QGraphicsView(parent), m_doc(document) {
    setObjectName(QStringLiteral("historyTreeView"));
    setScene(new QGraphicsScene(this));
    setDragMode(QGraphicsView::ScrollHandDrag);
    setRenderHint(QPainter::SmoothPixmapTransform);
    setBackgroundBrush(QColor(30, 32, 38));
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    connect(m_doc->history(), &HistoryTree::changed, this, &HistoryTreeView::rebuild);
    connect(m_doc->history(), &HistoryTree::currentChanged, this, &HistoryTreeView::rebuild);
    rebuild();
}

QPointF HistoryTreeView::nodeCentre(int id) const {
    auto it = m_centres.find(id);
    return it == m_centres.end() ? QPointF() : it->second;
}

void HistoryTreeView::rebuild() {
    QGraphicsScene* s = scene();
    s->clear();
    m_centres.clear();
    const HistoryTree& tree = *m_doc->history();
    const auto layout = layoutHistoryTree(tree);
    for (const auto& [id, cell] : layout)
        m_centres[id] = QPointF(cell.x() * (kThumbW + kGapX) + kThumbW / 2, cell.y() * (kThumbH + kGapY) + kThumbH / 2);
    const QPen edgePen(QColor(150, 150, 160), 1.5);
    for (const auto& [id, centre] : m_centres) {
        const HistoryNode* n = tree.node(id);
        if (n->parent != -1) s->addLine(QLineF(m_centres[n->parent] + QPointF(0, kThumbH / 2), centre - QPointF(0, kThumbH / 2)), edgePen);
    }
    for (const auto& [id, centre] : m_centres) {
        const HistoryNode* n = tree.node(id);
        const QRectF box(centre.x() - kThumbW / 2, centre.y() - kThumbH / 2, kThumbW, kThumbH);
        auto* frame = s->addRect(box, QPen(id == tree.currentId() ? QColor(230, 40, 40) : QColor(120, 120, 130), id == tree.currentId() ? 4 : 1),
                                 QColor(15, 15, 18));
        frame->setData(kNodeIdRole, id);
        frame->setToolTip(
            tr("%1\nsaved %2\nClick to restore")
                .arg(n->label.isEmpty() ? tr("Transfer function %1").arg(id) : n->label, n->created.toLocalTime().toString(Qt::TextDate)));
        if (!n->snapshot.isNull()) {
            auto* pix = s->addPixmap(
                QPixmap::fromImage(n->snapshot.scaled(int(kThumbW) - 4, int(kThumbH) - 4, Qt::KeepAspectRatio, Qt::SmoothTransformation)));
            pix->setPos(box.center() - QPointF(pix->boundingRect().width() / 2, pix->boundingRect().height() / 2));
            pix->setData(kNodeIdRole, id);
        }
    }
    s->setSceneRect(s->itemsBoundingRect().adjusted(-20, -20, 20, 20));
}

void HistoryTreeView::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        for (QGraphicsItem* item : items(event->position().toPoint())) {
            const QVariant id = item->data(kNodeIdRole);
            if (id.isValid()) {
                m_doc->restoreHistoryNode(id.toInt());
                return;
            }
        }
    }
    QGraphicsView::mousePressEvent(event);
}

void HistoryTreeView::wheelEvent(QWheelEvent* event) {
    const double factor = std::pow(1.0015, event->angleDelta().y());
    scale(factor, factor);
}

}  // namespace tfd::history
