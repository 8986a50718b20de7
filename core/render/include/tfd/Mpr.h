#pragma once
#include "tfd/tfrender_export.h"
// Multi-planar reconstruction: the three standard slice views of a volume (axial, coronal,
// sagittal) in the radiological convention, from the volume's direction matrix (patient LPS), and
// the DICOM window/level mapping of values to grey. No GL: the views paint these images.

#include "tfd/Volume.h"

#include <QCoreApplication>
#include <QImage>
#include <QPoint>

#include <array>

namespace tfd {

struct TFRENDER_EXPORT Mpr {
    Q_DECLARE_TR_FUNCTIONS(tfd::Mpr)

public:
    enum class Plane { Axial, Coronal, Sagittal };
    using Voxel = std::array<int, 3>;

    // Which grid axes run along the image's x (to the right) and y (down), flipped or not, and
    // which one the slices step along. Axial: patient left to the right of the image, posterior
    // down (seen from the feet); coronal: left to the right, inferior down (seen from the front);
    // sagittal: posterior to the right, inferior down (seen from the patient's left).
    struct Mapping {
        int xAxis = 0, yAxis = 1, sliceAxis = 2;
        bool flipX = false, flipY = false;
    };
    static Mapping mapping(const Volume& volume, Plane plane);
    static QString name(Plane plane);

    static int sliceCount(const Volume& volume, Plane plane);
    static QSize imageSize(const Volume& volume, Plane plane);  // one pixel per voxel
    // Physical width / height of one image pixel, for drawing without distortion.
    static double pixelAspect(const Volume& volume, Plane plane);

    // Slice `slice` of the primary field as grey levels through the window (DICOM PS3.3
    // C.11.2.1.2: linear from centre - 0.5 - (width - 1) / 2 to centre - 0.5 + (width - 1) / 2),
    // inverted for MONOCHROME1 data.
    static QImage render(const Volume& volume, Plane plane, int slice, double centre, double width, int field = 0);

    // A thick slab around the slice: the highest (MIP), lowest (MinIP) or mean value of the slices
    // within half the thickness either side (in mm along the slice axis), per pixel, through the
    // same window. What radiologists read CT angiography (MIP) and lung (MinIP) on.
    enum class SlabMode { Off, Maximum, Minimum, Mean };
    struct Slab {
        SlabMode mode = SlabMode::Off;
        double thicknessMm = 10.0;
    };
    static QImage render(const Volume& volume, Plane plane, int slice, double centre, double width, int field, const Slab& slab);
    // The slices a slab spans around `slice`, clamped to the volume: [first, last].
    static std::pair<int, int> slabSlices(const Volume& volume, Plane plane, int slice, const Slab& slab);
    static int grey(double value, double centre, double width);

    static Voxel voxelAt(const Volume& volume, Plane plane, int slice, QPoint pixel);
    static QPoint pixelOf(const Volume& volume, Plane plane, const Voxel& voxel);
    static int sliceOf(const Volume& volume, Plane plane, const Voxel& voxel);

    // The window a view starts with: the data's first window preset, else the full value range.
    static std::pair<double, double> defaultWindow(const Volume& volume, int field = 0);
};

}  // namespace tfd
