#include "ThumbnailGrid.h"

#include <QApplication>
#include <QMouseEvent>
#include <QPainter>

#include <algorithm>

namespace tfd::plugins {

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

void ThumbnailGrid::setCount(int count, int columns) {
    m_images.assign(std::size_t(std::max(0, count)), QImage());
    m_columns = std::max(1, columns);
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

bool ThumbnailGrid::hasImage(int index) const { return index >= 0 && index < count() && !m_images[std::size_t(index)].isNull(); }

void ThumbnailGrid::setSelection(std::set<int> selection) {
    m_selected = std::move(selection);
    update();
    emit selectionChanged();
}

QRect ThumbnailGrid::tileRect(int index) const {
    const int rows = (count() + m_columns - 1) / m_columns;
    const int side = std::max(16, std::min((width() - kGap * (m_columns + 1)) / m_columns,
                                           rows > 0 ? (height() - kGap * (rows + 1)) / rows : height()));
    const int row = index / m_columns, col = index % m_columns;
    return QRect(kGap + col * (side + kGap), kGap + row * (side + kGap), side, side);
}

int ThumbnailGrid::tileAt(const QPoint& pos) const {
    for (int i = 0; i < count(); ++i)
        if (tileRect(i).contains(pos)) return i;
    return -1;
}

QSize ThumbnailGrid::sizeHint() const { return {m_columns * (128 + kGap) + kGap, heightForWidth(m_columns * (128 + kGap) + kGap)}; }

int ThumbnailGrid::heightForWidth(int w) const {
    const int rows = (count() + m_columns - 1) / m_columns;
    const int side = (w - kGap * (m_columns + 1)) / m_columns;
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
    }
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

}  // namespace tfd::plugins
