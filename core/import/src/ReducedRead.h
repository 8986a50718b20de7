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

#include <memory>

namespace tfd::io {

// 0: reduce only when the full volume does not fit in memory; 1: never; N > 1: by N.
using Reduction = int;

// The factor a request comes to for a volume of `dims` x `type` x `fields`: the smallest that
// fits the free memory for 0 (1 when it fits or the free memory is unknown), the request itself
// otherwise. Fields or types the streaming reader cannot take give 1.
int reductionFactor(Reduction request, const Volume::Dimensions& dims, ScalarType type, int fields);

// Reads one field from `file`'s current position (raw or zlib/gzip) into a volume of the reduced
// dimensions, box-filtered by `factor`; byte order swapped when `bigEndian`. Throws Failure.
std::shared_ptr<Volume> readReduced(QFile& file, const QString& dataPath, const Volume::Dimensions& full, ScalarType type, bool bigEndian,
                                    bool compressed, int factor, const QString& fieldName, JobControl& control);

// After the reader set the full volume's geometry on the copy: spacing and origin of the blocks,
// Volume::reducedBy and fullDimensions, and a note for the user.
void describeReduction(Volume& volume, const Volume::Dimensions& full, int factor, const QString& path);

}  // namespace tfd::io
