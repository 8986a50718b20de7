#pragma once
// Boundary emphasis after Kindlmann and Durkin (1998), as the thesis uses it (section 4.3.3).
//
// Per voxel: value v, gradient magnitude g and the second derivative along the gradient h, from
// derivative-of-Gaussian filters: the volume is smoothed by a Gaussian of `kernelScale` voxels
// (separable, all cores), then differentiated by central differences. A histogram volume over
// (v, g, h) gives per value bin the mean g(v) and h(v). For a boundary blurred by a Gaussian of
// width sigma, p(v) = -sigma^2 h(v) / g(v) is the signed distance (in voxels) to the boundary, and
//   sigma = 2 g_max / (sqrt(e) (h_max - h_min)).
// Values with small |p(v)| and large g(v) are boundary values; random subsets of them become the
// control points of generated TFs: a triangle of opacity around each, and two random colours per
// point (below, above), interpolated between points so the colour jumps at the boundaries.

#include "tfd/JobRunner.h"
#include "tfd/TransferFunction1D.h"

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

namespace tfd {

struct BoundaryParameters {
    double kernelScale = 1.0;          // Gaussian sigma of the derivative filters, voxels (0: none)
    int valueBins = 256;               // histogram bins along v, over `range` (the TF's range)
    int gradientBins = 128;
    int secondBins = 128;
    double gradientThreshold = 0.05;   // fraction of g_max under which p(v) is undefined
    double positionThreshold = 1.0;    // |p(v)| in units of sigma (boundary values lie within)
    double minBinFraction = 1e-5;      // bins with fewer voxels than this fraction are ignored
};

struct TFCORE_EXPORT BoundaryAnalysis {
    ValueRange range;                  // of the value bins
    std::vector<double> binCentres;    // data units
    std::vector<double> g, h, p;       // per value bin (p is NaN where undefined)
    std::vector<std::uint64_t> counts; // voxels per value bin
    double sigmaMeasured = 0.0;        // the blur the filters see (data blur and kernel together)
    double sigma = 0.0;                // the data's own blur: sqrt(measured^2 - kernel^2), voxels
    double gMax = 0.0, hMin = 0.0, hMax = 0.0;
    std::vector<double> boundaryValues;  // data units
    std::vector<int> boundaryBins;
    // The v-g histogram (the arches), valueBins x gradientBins, g from 0 to gHistMax.
    std::vector<std::uint32_t> vgHistogram;
    double gHistMax = 0.0;
    int gradientBins = 0;

    // Computes everything for the volume's primary field over `range`.
    static BoundaryAnalysis compute(const Volume& volume, ValueRange range, const BoundaryParameters& params = {},
                                    const JobControl* control = nullptr);
    // Recomputes p(v) and the boundary values for new thresholds (cheap).
    void selectBoundaries(const BoundaryParameters& params);

    // compute(), remembered for the last few (volume, range, filter) requests: the boundary and
    // gallery designers share one analysis per volume. Thread-safe.
    static std::shared_ptr<const BoundaryAnalysis> cached(const std::shared_ptr<const Volume>& volume, ValueRange range,
                                                          const BoundaryParameters& params, const JobControl* control = nullptr);
};

struct TfGenerationParameters {
    int minPoints = 1, maxPoints = 4;      // control points per TF
    float minOpacity = 0.2f, maxOpacity = 0.9f;
    double triangleWidth = 0.05;           // full width of each triangle, fraction of the range
    int tableSize = TransferFunction1D::kDefaultTableSize;
};

// Generates one TF from an analysis; nothing but the generator's state decides the result.
TFCORE_EXPORT TransferFunction1D generateBoundaryTf(const BoundaryAnalysis& analysis, const TfGenerationParameters& params,
                                                    std::mt19937_64& rng);

}  // namespace tfd
