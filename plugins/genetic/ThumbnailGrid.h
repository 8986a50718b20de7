#pragma once
// A grid of thumbnails: click toggles a tile's selection (parents, framed in red as in the source
// system), double-click opens it, right-click asks for the tile's menu. Tiles without an image yet
// show a placeholder; a tile standing for several near-duplicates shows their count. As many
// columns as the width holds at the preferred tile size.

#include <QElapsedTimer>
#include <QImage>
#include <QWidget>

#include <set>
#include <vector>

namespace tfd::genetic {

class ThumbnailGrid : public QWidget {
    Q_OBJECT
public:
    explicit ThumbnailGrid(QWidget* parent = nullptr);
    void setCount(int count);
    void setImage(int index, const QImage& image);
    // The badge ("x3") and tooltip of a tile.
    // `caption`: a short line drawn at the tile's bottom left (what it makes most visible).
    void setDetails(int index, int folded, const QString& tooltip, const QString& caption = {});
    QString caption(int index) const { return index >= 0 && index < int(m_captions.size()) ? m_captions[std::size_t(index)] : QString(); }
    void setPreferredTileSize(int side);
    int columns() const;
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
    void menuRequested(int index, const QPoint& globalPos);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    bool event(QEvent* event) override;

private:
    std::vector<QImage> m_images;
    std::vector<int> m_folded;
    std::vector<QString> m_tooltips;
    std::vector<QString> m_captions;
    std::set<int> m_selected;
    std::set<int> m_beforeDoubleClick;
    QElapsedTimer m_lastPress;
    int m_preferred = 112;
};

}  // namespace tfd::genetic
