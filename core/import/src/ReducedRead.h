#pragma once
// Volumes larger than this machine's memory opened as a reduced copy: the voxels are streamed
// from the file (raw or gzip) a slab of `factor` slices at a time and each factor^3 block is
// averaged (box filter; the blocks at the far faces average the voxels they have), so no more
// than the reduced volume and one slab is ever in memory. The copy keeps the full volume's
// extent: spacing times the factor, the origin at the first block's centre.

#include "tfd/JobRunner.h"
#include "tfd/Volume.h"

#include <QFile>
#include <QString>

#include <array>
#include <memory>
#include <optional>

namespace tfd::io {

// 0: reduce only when the full volume does not fit in memory; 1: never; N > 1: by N.
using Reduction = int;

// A sub-volume of the file's grid: voxel indices x0, x1, y0, y1, z0, z1, inclusive (a crop box
// drawn on a reduced copy, read again at full resolution: VolumeIO's "box:" sources).
using VoxelBox = std::array<int, 6>;

// The box's own dimensions; throws Failure naming `path` when it does not lie inside `full`.
Volume::Dimensions boxDimensions(const VoxelBox& box, const Volume::Dimensions& full, const QString& path);

// The factor a request comes to for a volume of `dims` x `type` x `fields`: the smallest that
// fits the free memory for 0 (1 when it fits or the free memory is unknown), the request itself
// otherwise. Fields or types the streaming reader cannot take give 1.
int reductionFactor(Reduction request, const Volume::Dimensions& dims, ScalarType type, int fields);

// Reads one field from `file`'s current position (raw or zlib/gzip) into a volume of the reduced
// dimensions, box-filtered by `factor`; byte order swapped when `bigEndian`. With `box`, only its
// voxels (the planes before it skipped, those after it not read; factor 1 reads them as they are).
// Throws Failure.
std::shared_ptr<Volume> readReduced(QFile& file, const QString& dataPath, const Volume::Dimensions& full, ScalarType type, bool bigEndian,
                                    bool compressed, int factor, const QString& fieldName, JobControl& control,
                                    const std::optional<VoxelBox>& box = std::nullopt);

// After the reader set the full volume's geometry on the copy: spacing and origin of the blocks
// (and of the box's first voxel), Volume::reducedBy and fullDimensions, and a note for the user.
void describeReduction(Volume& volume, const Volume::Dimensions& full, int factor, const QString& path,
                       const std::optional<VoxelBox>& box = std::nullopt);

}  // namespace tfd::io
