#include "GalleryModel.h"

#include <algorithm>

namespace tfd::genetic {

int GalleryModel::indexOf(int id) const {
    const auto it = std::find_if(m_tiles.begin(), m_tiles.end(), [id](const GalleryTile& t) { return t.id == id; });
    return it == m_tiles.end() ? -1 : int(it - m_tiles.begin());
}

const GalleryTile* GalleryModel::tile(int id) const {
    const int i = indexOf(id);
    return i < 0 ? nullptr : &m_tiles[std::size_t(i)];
}

void GalleryModel::setTiles(std::vector<GalleryTile> tiles) {
    m_tiles = std::move(tiles);
    for (auto& t : m_tiles) t.id = m_nextId++;
    m_editing = -1;
    emit tilesChanged();
    emit levelChanged();
}

void GalleryModel::setThumbnail(int index, const QImage& image) {
    if (index < 0 || index >= int(m_tiles.size())) return;
    m_tiles[std::size_t(index)].thumbnail = image;
    emit thumbnailChanged(index);
}

int GalleryModel::insertTile(int index, GalleryTile tile, int id) {
    tile.id = id >= 0 ? id : m_nextId++;
    m_nextId = std::max(m_nextId, tile.id + 1);
    index = std::clamp(index, 0, int(m_tiles.size()));
    m_tiles.insert(m_tiles.begin() + index, std::move(tile));
    emit tilesChanged();
    return m_tiles[std::size_t(index)].id;
}

void GalleryModel::removeTile(int id) {
    const int i = indexOf(id);
    if (i < 0) return;
    m_tiles.erase(m_tiles.begin() + i);
    if (m_editing == id) {
        m_editing = -1;
        emit levelChanged();
    }
    emit tilesChanged();
}

void GalleryModel::setEditing(int id) {
    if (id >= 0 && indexOf(id) < 0) id = -1;
    if (id == m_editing) return;
    m_editing = id;
    emit levelChanged();
}

}  // namespace tfd::genetic
