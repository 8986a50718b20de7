#pragma once
#include "tfd/tfimport_export.h"
// Label maps from files and back (LabelMap.h holds what they become): a NRRD, NIfTI or MetaImage
// volume of integer labels (3D Slicer's .seg.nrrd, TotalSegmentator and nnU-Net outputs), or a
// DICOM Segmentation (binary or fractional, through DCMTK's dcmseg), placed on the image's grid,
// with each label's name and colour where the file carries them (the .seg.nrrd header's
// Segment<i>_Name, _Color, _LabelValue and _Layer keys; a SEG's segment labels and CIELab colours).

#include "tfd/JobRunner.h"
#include "tfd/LabelMap.h"
#include "tfd/Volume.h"

#include <QCoreApplication>

namespace tfd::labels {

struct TFIMPORT_EXPORT LabelMapIO {
    Q_DECLARE_TR_FUNCTIONS(tfd::labels::LabelMapIO)

public:
    // The label map in `path` on `image`'s grid: the file's own values when its grid is the
    // image's (same dimensions), else each image voxel takes the label at its position in the
    // label volume (nearest voxel, by both volumes' origin, spacing and direction), 0 outside it.
    // A layered .seg.nrrd (overlapping segments, one layer per 4th-axis entry) gets a value per
    // segment; a DICOM SEG (a DICOM file) takes each frame's segment number at its frame's plane
    // position. A float volume of integers is read as labels; one of fractions in [0, 1] (a
    // classification's probability, a fractional segmentation) as one label where above 0.5.
    // Returns nullptr with *error naming the file and the problem: no file, not a volume,
    // negative or fractional labels, values past 65535, a grid that does not overlap the image.
    static std::shared_ptr<DerivedField> read(const QString& path, const Volume& image, JobControl& control, QString* error);

    // Writes a label map on `image`'s grid as a NRRD with 3D Slicer's segmentation keys (name,
    // colour, label value of each segment, one layer), which Slicer opens as a segmentation, or
    // (a .dcm path) as a binary DICOM Segmentation positioned by the image's geometry.
    static bool write(const DerivedField& labels, const Volume& image, const QString& path, QString* error);

    // Writes a probability on `image`'s grid (a classification's, [0, 1]) as a fractional DICOM
    // Segmentation of one segment (type PROBABILITY, 8 bits) named `name` in `colour`, positioned
    // and framed as write() does: what a PACS stores beside the scan. `path` ends in .dcm.
    static bool writeProbability(const DerivedField& probability, const Volume& image, const QString& name, const QColor& colour, const QString& path,
                                 QString* error);
};

}  // namespace tfd::labels
