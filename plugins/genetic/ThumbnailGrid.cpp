#include "ThumbnailGrid.h"

#include <QApplication>
#include <QContextMenuEvent>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include <algorithm>

namespace tfd::genetic {

namespace {
constexpr int kGap = 6;
}

ThumbnailGrid::ThumbnailGrid(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("thumbnailGrid"));
    setMinimumSize(200, 160);
    QSizePolicy policy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    policy.setHeightForWidth(true);
    setSizePolicy(policy);
}

void ThumbnailGrid::setCount(int count) {
    m_images.assign(std::size_t(std::max(0, count)), QImage());
    m_folded.assign(m_images.size(), 1);
    m_tooltips.assign(m_images.size(), QString());
    m_captions.assign(m_images.size(), QString());
    m_selected.clear();
    updateGeometry();
    update();
    emit selectionChanged();
}

void ThumbnailGrid::setImage(int index, const QImage& image) {
    if (index < 0 || index >= count()) return;
    m_images[std::size_t(index)] = image;
    update(tileRect(index));
}

void ThumbnailGrid::clearImages() {
    for (auto& i : m_images) i = QImage();
    update();
}

void ThumbnailGrid::setDetails(int index, int folded, const QString& tooltip, const QString& caption) {
    if (index < 0 || index >= count()) return;
    m_folded[std::size_t(index)] = folded;
    m_tooltips[std::size_t(index)] = tooltip;
    m_captions[std::size_t(index)] = caption;
    update(tileRect(index));
}

void ThumbnailGrid::setPreferredTileSize(int side) {
    m_preferred = std::max(48, side);
    updateGeometry();
    update();
}

int ThumbnailGrid::columns() const { return std::max(1, (width() - kGap) / (m_preferred + kGap)); }

bool ThumbnailGrid::hasImage(int index) const { return index >= 0 && index < count() && !m_images[std::size_t(index)].isNull(); }

void ThumbnailGrid::setSelection(std::set<int> selection) {
    m_selected = std::move(selection);
    update();
    emit selectionChanged();
}

QRect ThumbnailGrid::tileRect(int index) const {
    const int cols = columns();
    const int side = std::max(16, (width() - kGap * (cols + 1)) / cols);
    const int row = index / cols, col = index % cols;
    return QRect(kGap + col * (side + kGap), kGap + row * (side + kGap), side, side);
}

int ThumbnailGrid::tileAt(const QPoint& pos) const {
    for (int i = 0; i < count(); ++i)
        if (tileRect(i).contains(pos)) return i;
    return -1;
}

QSize ThumbnailGrid::sizeHint() const {
    const int w = 3 * (m_preferred + kGap) + kGap;
    return {w, heightForWidth(w)};
}

int ThumbnailGrid::heightForWidth(int w) const {
    const int cols = std::max(1, (w - kGap) / (m_preferred + kGap));
    const int rows = (count() + cols - 1) / cols;
    const int side = (w - kGap * (cols + 1)) / cols;
    return rows * (side + kGap) + kGap;
}

void ThumbnailGrid::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(30, 32, 38));
    for (int i = 0; i < count(); ++i) {
        const QRect r = tileRect(i);
        const bool selected = m_selected.count(i) > 0;
        if (selected) p.fillRect(r.adjusted(-4, -4, 4, 4), QColor(210, 30, 30));
        if (hasImage(i)) {
            p.drawImage(r, m_images[std::size_t(i)]);
        } else {
            p.fillRect(r, QColor(45, 48, 56));
            p.setPen(QColor(120, 120, 130));
            p.drawText(r, Qt::AlignCenter, tr("rendering..."));
        }
        p.setPen(selected ? Qt::white : QColor(170, 170, 180));
        p.drawText(r.adjusted(4, 2, -4, -2), Qt::AlignLeft | Qt::AlignTop, QString::number(i + 1));
        if (const QString& caption = m_captions[std::size_t(i)]; !caption.isEmpty()) {
            QFont small = p.font();
            small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
            p.save();
            p.setFont(small);
            const QString text = p.fontMetrics().elidedText(caption, Qt::ElideRight, r.width() - 40);
            const QRect b = p.fontMetrics().boundingRect(text).adjusted(-3, -1, 3, 1);
            const QRect at(r.left() + 3, r.bottom() - b.height() - 3, b.width(), b.height());
            p.fillRect(at, QColor(0, 0, 0, 170));
            p.setPen(QColor(255, 200, 140));
            p.drawText(at, Qt::AlignCenter, text);
            p.restore();
        }
        if (const int folded = m_folded[std::size_t(i)]; folded > 1) {
            // Near-duplicates folded into this tile: "More like this" shows their kind.
            const QString badge = tr("x%1").arg(folded);
            const QRect b = p.fontMetrics().boundingRect(badge).adjusted(-4, -1, 4, 1);
            const QRect at(r.right() - b.width() - 3, r.bottom() - b.height() - 3, b.width(), b.height());
            p.fillRect(at, QColor(0, 0, 0, 170));
            p.setPen(QColor(235, 235, 240));
            p.drawText(at, Qt::AlignCenter, badge);
        }
    }
}

void ThumbnailGrid::contextMenuEvent(QContextMenuEvent* event) {
    const int i = tileAt(event->pos());
    if (i >= 0) emit menuRequested(i, event->globalPos());
}

bool ThumbnailGrid::event(QEvent* event) {
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        const int i = tileAt(help->pos());
        if (i >= 0 && !m_tooltips[std::size_t(i)].isEmpty())
            QToolTip::showText(help->globalPos(), m_tooltips[std::size_t(i)], this);
        else
            QToolTip::hideText();
        return true;
    }
    return QWidget::event(event);
}

void ThumbnailGrid::mousePressEvent(QMouseEvent* event) {
    const int i = tileAt(event->position().toPoint());
    if (i < 0 || event->button() != Qt::LeftButton) return;
    // Remember the selection before a possible double click, which must not change it.
    if (!m_lastPress.isValid() || m_lastPress.elapsed() > QApplication::doubleClickInterval()) m_beforeDoubleClick = m_selected;
    m_lastPress.restart();
    if (!m_selected.erase(i)) m_selected.insert(i);
    update();
    emit selectionChanged();
}

void ThumbnailGrid::mouseDoubleClickEvent(QMouseEvent* event) {
    const int i = tileAt(event->position().toPoint());
    if (i < 0) return;
    // The presses of the double click toggled the tile: undo that, opening is not selecting.
    m_selected = m_beforeDoubleClick;
    update();
    emit selectionChanged();
    emit activated(i);
}

}  // namespace tfd::genetic
