#pragma once
// What the gallery holds: its tiles (a TF, what it emphasises, its thumbnail, how many
// near-duplicates it stands for) and its level (1: the gallery; 2: one tile's TF in the large view
// with the editors). The panel draws it; undo commands change its level and add tiles.

#include "BoundaryEmphasis.h"
#include "tfd/Visibility.h"

#include <QImage>
#include <QObject>

#include <optional>
#include <vector>

namespace tfd::genetic {

struct GalleryTile {
    int id = -1;  // stable while the tile lives: what commands refer to
    // Any kind: boundary emphasis and the 1D operators make 1D TFs, the widget operators 2D ones.
    std::shared_ptr<const TransferFunction> tf;
    std::vector<boundary::Emphasis> emphasis;  // empty for a child of the genetic operators
    QString label;                             // what it emphasises, e.g. "1+3" or "2+m1"
    int count = 1;                             // near-duplicates folded into it, itself included
    QImage thumbnail;
    // What its preview made visible (issue 26): the most visible of its TF's opaque ranges (the
    // caption names it) and the least (what "Reveal" brings forward); none without visibility.
    std::optional<VisibleRange> shows, hidden;
};

class GalleryModel : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    const std::vector<GalleryTile>& tiles() const { return m_tiles; }
    int indexOf(int id) const;
    const GalleryTile* tile(int id) const;
    // Replaces every tile (a new gallery); ids are assigned here.
    void setTiles(std::vector<GalleryTile> tiles);
    void setThumbnail(int index, const QImage& image);
    // Inserts a tile at `index` (clamped) and returns its id; `id` reuses one (redo).
    int insertTile(int index, GalleryTile tile, int id = -1);
    void removeTile(int id);

    int level() const { return m_editing < 0 ? 1 : 2; }
    int editing() const { return m_editing; }  // the id of the tile opened at level 2, or -1
    void setEditing(int id);

signals:
    void tilesChanged();
    void thumbnailChanged(int index);
    void levelChanged();

private:
    std::vector<GalleryTile> m_tiles;
    int m_nextId = 1;
    int m_editing = -1;
};

}  // namespace tfd::genetic
