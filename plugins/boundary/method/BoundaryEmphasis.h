#pragma once
#include "tfd_boundary_method_export.h"
// Boundary emphasis after Kindlmann and Durkin (1998), as the thesis uses it (section 4.3.3),
// made to survive real scans.
//
// Per voxel: value v, gradient magnitude g and the second derivative along the gradient h, from
// derivative-of-Gaussian filters in physical units (the volume is smoothed by a Gaussian of
// `kernelScale` finest-voxel spacings, the same width in millimetres on every axis, then
// differentiated by central differences over each axis's spacing), so a 0.45 x 0.45 x 5 mm CT is
// not treated as a cube. Lengths are reported in units of the finest spacing ("voxels") and in mm.
// A histogram volume over (v, g, h) gives per value bin the mean g(v) and h(v). For a boundary
// blurred by a Gaussian of width sigma, p(v) = -sigma^2 h(v) / g(v) is the signed distance to the
// boundary, and sigma = 2 g_max / (sqrt(e) (h_max - h_min)).
//
// What makes it hold on real data:
//   - integer data (8-bit MR, CT in HU) gets value bins a whole number of units wide, so no bin
//     falls between two values that occur and stays empty;
//   - g(v) and h(v) are smoothed along v with count weights (a Nadaraya-Watson kernel of one bin),
//     so sparse bins borrow from their neighbours instead of giving noise;
//   - sigma's extremes come only from bins holding a tenth of the median bin's voxels: a few
//     hundred voxels at a rare value cannot set h_max;
//   - a dominant background (the zeros around an MR head, the air around a CT) is one material,
//     counted like any other, never a reason to drop bins by their share of the total.
// Boundaries are reported as distinct value intervals, not bins: materials are the prominent
// peaks of the value histogram (all voxels, and the low-gradient voxels alone); between two
// neighbouring materials the run of bins with small |p(v)| and a gradient above the threshold is
// one boundary, with its centre, width, strength (peak g) and the two materials it joins.

#include "tfd/Derivatives.h"
#include "tfd/JobRunner.h"
#include "tfd/TransferFunction1D.h"

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

namespace tfd::boundary {

struct BoundaryParameters {
    int field = 0;             // the field analysed (the document's active field)
    double kernelScale = 0.5;  // Gaussian sigma of the derivative filters, finest voxels (0: none)
    int valueBins = 256;       // at most this many bins along v, over `range` (the TF's range)
    int gradientBins = 128;
    int secondBins = 128;
    double gradientThreshold = 0.05;  // fraction of g_max under which p(v) is undefined
    double positionThreshold = 1.0;   // |p(v)| in units of sigma (boundary values lie within)
    double minBinFraction = 1e-6;     // bins with fewer voxels than this fraction (or 8) are ignored
    int maxBoundaries = 8;            // the strongest ones are kept
};

// A material: a value many voxels share (a prominent histogram peak), or an end of the data
// where a boundary runs out of the range without reaching a peak (`implicit`).
struct Material {
    double value = 0.0;
    double prominence = 0.0;  // natural log of the peak over its higher saddle
    double fraction = 0.0;    // of the voxels in range, within the peak
    double spread = 0.0;      // half the peak's width at half its height, data units
    bool implicit = false;
    bool minor = false;  // a thin structure inside a boundary: emphasised, but no boundary ends at it
};

// One boundary between two materials, as a value interval.
struct Boundary {
    double lower = 0.0, upper = 0.0;  // the interval of boundary values (small |p|, strong g)
    double centre = 0.0;              // the materials' mean if inside, else the g- and p-weighted centre
    double strength = 0.0;            // peak g(v) in the interval, data units per voxel
    double below = 0.0, above = 0.0;  // the materials it joins (values)
    std::uint64_t voxels = 0;         // voxels with values in the interval
    double width() const { return upper - lower; }
};

struct TFD_BOUNDARY_METHOD_EXPORT BoundaryAnalysis {
    ValueRange range;                   // asked for (the TF's range): generated TFs span it
    int field = 0;                      // analysed; generated TFs apply to it
    ValueRange binRange;                // of the value bins (whole units wide for integer data)
    std::vector<double> binCentres;     // data units
    std::vector<double> g, h, p;        // per value bin, smoothed along v (NaN where undefined)
    std::vector<std::uint64_t> counts;  // voxels per value bin
    std::vector<double> gSums, hSums;   // per value bin, unsmoothed: what selectBoundaries() starts from
    double voxelSize = 1.0;             // the finest spacing, mm: the unit of the lengths below
    double kernel = 0.0;                // the derivative filters' sigma, voxels
    double sigmaMeasured = 0.0;         // the blur the filters see (data blur and kernel together)
    double sigma = 0.0;                 // the data's own blur: sqrt(measured^2 - kernel^2), voxels
    double gMax = 0.0, hMin = 0.0, hMax = 0.0;
    std::vector<Material> materials;     // by value
    std::vector<Boundary> boundaries;    // by value
    std::vector<double> boundaryValues;  // data units: the bins inside the boundaries
    std::vector<int> boundaryBins;
    // The v-g histogram (the arches), bins x gradientBins, g from 0 to gHistMax.
    std::vector<std::uint32_t> vgHistogram;
    double gHistMax = 0.0;
    int gradientBins = 0;

    double sigmaMm() const { return sigma * voxelSize; }
    // The background: the material at an end of the range that holds 30 % of the voxels or more
    // (air around a CT, zeros around an MRI). Emphasising it fills the box.
    bool isBackground(int material) const;
    int binOf(double value) const;  // clamped

    // Computes everything for params.field over `range`: its g and h are streamed slab by slab into
    // the histogram (derived::streamDerivatives), never held whole.
    static BoundaryAnalysis compute(const Volume& volume, ValueRange range, const BoundaryParameters& params = {},
                                    const JobControl* control = nullptr);
    // Recomputes sigma, p(v), the materials and the boundaries for new thresholds (cheap).
    void selectBoundaries(const BoundaryParameters& params);

    // compute() through the document's derived data: the boundary and gallery designers share one
    // analysis per (volume, range, filter). Its g and h are not kept: 4 bytes a voxel that a 2D TF
    // computes (g alone) when it is asked for.
    // Thresholds are applied on a copy. `store` may be null (computed, not kept). Thread-safe.
    static std::shared_ptr<const BoundaryAnalysis> obtain(DerivedData* store, const std::shared_ptr<const Volume>& volume, ValueRange range,
                                                          const BoundaryParameters& params, const JobControl* control = nullptr);
    static QString derivedKey(ValueRange range, const BoundaryParameters& params);
};

// How generated TFs are coloured.
enum class BoundaryColours {
    Random,  // the thesis: two random colours per control point, so colour jumps at each boundary
    Tissue,  // by modality: CT tissue colours by Hounsfield unit, MR grey to white by value
    Map,     // a colour map (ColourMaps.h) over the data range: each material its map colour
};

struct TfGenerationParameters {
    int minPoints = 1, maxPoints = 4;  // control points per TF
    float minOpacity = 0.2f, maxOpacity = 0.9f;
    double triangleWidth = 0.05;                        // full width of each triangle, fraction of the range
                                                        // (when the analysis found no boundary interval)
    double minWidthFactor = 0.4, maxWidthFactor = 1.0;  // triangle width / boundary width
    BoundaryColours colours = BoundaryColours::Random;
    QString modality;   // for BoundaryColours::Tissue
    QString colourMap;  // a ColourMap id, for BoundaryColours::Map
    int tableSize = TransferFunction1D::kDefaultTableSize;
};

// Generates one TF from an analysis; nothing but the generator's state decides the result.
TFD_BOUNDARY_METHOD_EXPORT TransferFunction1D generateBoundaryTf(const BoundaryAnalysis& analysis, const TfGenerationParameters& params,
                                                                 std::mt19937_64& rng);
// One structure a generated TF emphasises, and the band its opacity is drawn from. A boundary gets
// a triangle inside its interval; a material a narrow triangle on its value (its bulk, behind the
// surfaces of the boundaries around it).
struct Emphasis {
    enum class Kind { Boundary, Material };
    Kind kind = Kind::Boundary;
    int index = 0;  // into analysis.boundaries or analysis.materials
    float minOpacity = 0.2f, maxOpacity = 0.9f;
    // Of a boundary: the whole interval, or its lower or upper half (a wide boundary's two sides
    // are different iso-surfaces: a CT's air side lights the cushion, its tissue side the inserts).
    enum class Part { Whole, Lower, Upper };
    Part part = Part::Whole;
    bool operator==(const Emphasis&) const = default;
};
TFD_BOUNDARY_METHOD_EXPORT TransferFunction1D emphasisTf(const BoundaryAnalysis& analysis, const std::vector<Emphasis>& chosen,
                                                         const TfGenerationParameters& params, std::mt19937_64& rng);
// One TF emphasising exactly the boundaries `chosen` (indices into analysis.boundaries), each
// with an opacity in the parameters' band.
TFD_BOUNDARY_METHOD_EXPORT TransferFunction1D boundaryTf(const BoundaryAnalysis& analysis, const std::vector<int>& chosen,
                                                         const TfGenerationParameters& params, std::mt19937_64& rng);
// The colour the tissue palette gives a value (CT: by HU; otherwise grey to white over `range`).
TFD_BOUNDARY_METHOD_EXPORT Rgba tissueColour(double value, const QString& modality, ValueRange range);

// A palette by name, as panels, sessions and the CLI's --palette say it: "random", "tissue" or a
// colour map's id ("viridis"). Unknown names leave `params` unchanged and return false.
TFD_BOUNDARY_METHOD_EXPORT bool setPalette(const QString& name, TfGenerationParameters& params);
TFD_BOUNDARY_METHOD_EXPORT QString paletteName(const TfGenerationParameters& params);
// Every palette: name and what a user reads ("Random colours", "Viridis (matplotlib)").
TFD_BOUNDARY_METHOD_EXPORT std::vector<std::pair<QString, QString>> palettes();

}  // namespace tfd::boundary
