#pragma once
// DICOM Segmentation objects (binary and fractional) through DCMTK's dcmseg: read onto an image's
// grid by each frame's plane position, and written from a label map (LabelMapIO routes .dcm
// files here).

#include "tfd/DerivedData.h"
#include "tfd/JobRunner.h"
#include "tfd/Volume.h"

#include <QColor>
#include <QString>

#include <memory>

namespace tfd::labels::detail {

// A DICOM Part 10 file ("DICM" at byte 128).
bool isDicomFile(const QString& path);
// Each frame's pixels placed at their patient positions (Image Position and Orientation, Pixel
// Spacing) in the image's grid (nearest voxel); a binary frame's set pixels, a fractional frame's
// above half the Maximum Fractional Value, take the frame's segment number. Segment labels and
// recommended display colours become the segments.
std::shared_ptr<DerivedField> readDicomSegmentation(const QString& path, const Volume& image, QString* error);
// A binary segmentation: a frame per label and slice that holds it, positioned by the image's
// geometry.
bool writeDicomSegmentation(const DerivedField& labels, const Volume& image, const QString& path, QString* error);
// A fractional segmentation of one segment (type PROBABILITY, 8 bits: kMaximumFraction is 100 %):
// a frame per slice where the probability is above 0 anywhere.
inline constexpr int kMaximumFraction = 255;
bool writeFractionalDicomSegmentation(const DerivedField& probability, const Volume& image, const QString& name, const QColor& colour,
                                      const QString& path, QString* error);

}  // namespace tfd::labels::detail
