#pragma once
// The user's keep and hide strokes (Tzeng, Lum and Ma, "An intelligent system approach to
// higher-dimensional classification of volume data", IEEE TVCG 11(3), 2005): one byte per voxel of
// the volume's grid, 0 unpainted, 1 keep, 2 hide. A byte per voxel (36 MB on the 1 mm CT) is what
// the slice views draw as an overlay without a conversion; sessions keep it zlib-compressed, where
// a few strokes cost a few kilobytes.

#include "tfd/Volume.h"

#include <QJsonObject>
#include <QVector3D>

#include <cstdint>
#include <memory>
#include <vector>

namespace tfd::paint {

enum StrokeLabel : std::uint8_t { kUnpainted = 0, kKeep = 1, kHide = 2 };

// One voxel's label before and after a dab: what undo puts back.
struct VoxelChange {
    std::size_t voxel;
    std::uint8_t before, after;
};

class StrokeMask {
public:
    StrokeMask() = default;
    explicit StrokeMask(const Volume::Dimensions& dims);

    const Volume::Dimensions& dimensions() const { return m_dims; }
    bool isEmpty() const { return m_keep == 0 && m_hide == 0; }
    std::size_t keepCount() const { return m_keep; }
    std::size_t hideCount() const { return m_hide; }
    // Shared with the slice views' overlay; they only read it, on the GUI thread.
    const std::shared_ptr<std::vector<std::uint8_t>>& labels() const { return m_labels; }

    // Paints `label` (kUnpainted erases) over the disc of radius `radiusMm` on the slice through
    // `centre` (grid coordinates) across `axis`, with the volume's spacing; appends what changed.
    void dab(const Volume& volume, const QVector3D& centre, int axis, double radiusMm, std::uint8_t label, std::vector<VoxelChange>* changes);
    // Dabs along the segment from `from` to `to` (a stroke between two pointer positions), a dab
    // every half radius, so a fast drag leaves no gaps.
    void line(const Volume& volume, const QVector3D& from, const QVector3D& to, int axis, double radiusMm, std::uint8_t label,
              std::vector<VoxelChange>* changes);
    // Puts changes back (undo) or forward (redo).
    void revert(const std::vector<VoxelChange>& changes);
    void reapply(const std::vector<VoxelChange>& changes);
    void clear();

    // The voxels with a label, in index order.
    std::vector<std::size_t> voxelsOf(std::uint8_t label) const;

    // {"dims": [x, y, z], "labels": base64 of zlib} ; fromJson refuses another grid.
    QJsonObject toJson() const;
    static std::optional<StrokeMask> fromJson(const QJsonObject& json, const Volume::Dimensions& dims, QString* error);
    // Masks from label volumes on the volume's grid (non-zero is painted); hide wins where both are.
    static std::optional<StrokeMask> fromVolumes(const Volume& volume, const Volume* keep, const Volume* hide, QString* error);

private:
    void set(std::size_t voxel, std::uint8_t label, std::vector<VoxelChange>* changes);
    void count();
    Volume::Dimensions m_dims{0, 0, 0};
    std::shared_ptr<std::vector<std::uint8_t>> m_labels = std::make_shared<std::vector<std::uint8_t>>();
    std::size_t m_keep = 0, m_hide = 0;
};

}  // namespace tfd::paint
