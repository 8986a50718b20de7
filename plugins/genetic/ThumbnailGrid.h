#pragma once
// A grid of thumbnails: click toggles a tile's selection (parents, framed in red as in the source
// system), double-click opens it. Tiles without an image yet show a placeholder.

#include <QElapsedTimer>
#include <QImage>
#include <QWidget>

#include <set>
#include <vector>

namespace tfd::plugins {

class ThumbnailGrid : public QWidget {
    Q_OBJECT
public:
    explicit ThumbnailGrid(QWidget* parent = nullptr);
    void setCount(int count, int columns);
    void setImage(int index, const QImage& image);
    void clearImages();
    const std::set<int>& selection() const { return m_selected; }
    void setSelection(std::set<int> selection);
    int count() const { return int(m_images.size()); }
    bool hasImage(int index) const;
    QRect tileRect(int index) const;
    int tileAt(const QPoint& pos) const;
    QSize sizeHint() const override;
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override;

signals:
    void selectionChanged();
    void activated(int index);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
    std::vector<QImage> m_images;
    std::set<int> m_selected;
    std::set<int> m_beforeDoubleClick;
    QElapsedTimer m_lastPress;
    int m_columns = 6;
};

}  // namespace tfd::plugins
