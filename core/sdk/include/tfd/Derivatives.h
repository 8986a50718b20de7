#pragma once
/// @file
/// The derived fields every designer shares: gradient magnitude g and the second derivative along
/// the gradient h of a field. Boundary emphasis, the SOM's signatures and 2D TFs all read them;
/// computed once per volume, field and kernel, and kept in the document's derived data.
///
/// The field is smoothed by a Gaussian of `kernel` finest-voxel spacings (the same width in
/// millimetres on every axis; 0: no smoothing), then differentiated by central differences over
/// each axis's spacing (one-sided at the faces). Lengths are in units of the finest spacing: g in
/// value per voxel, h in value per voxel squared. Stored as 16-bit fields quantised over [0, gTop]
/// and [-hTop, hTop], where the tops are four times the 99.9th percentile of a sample of 200 000
/// voxels (or the sample's largest value, if larger): a step of a few millionths of the data's
/// range, far below what a histogram bin or a table entry resolves. The rare values beyond clamp.

#include "tfd/DerivedData.h"
#include "tfd/JobRunner.h"
#include "tfd/Volume.h"

#include <functional>
#include <memory>
#include <vector>

namespace tfd::derived {

/// Keys in the document's derived data ("gradient-magnitude:f0:k0.5").
TFCORE_EXPORT QString gradientMagnitudeKey(int field, double kernel);
TFCORE_EXPORT QString secondDerivativeKey(int field, double kernel);

struct Derivatives {
    std::shared_ptr<const DerivedField> gradient;  ///< g, one component
    std::shared_ptr<const DerivedField> second;    ///< h, one component (null when not asked for)
};

/// The derivatives' float values slab by slab, with no whole-volume copy (issue 24: the smoothed
/// field used to be a float volume, 4 bytes a voxel, beside the results). The field is smoothed
/// plane by plane through a ring of planes, so only a few planes per worker are held.
/// `visit(worker, z0, z1, g, h)` receives g (and h when `second`, else null) of the planes [z0, z1),
/// x fastest, from derivativeWorkers() worker threads at once, each over its own contiguous range of
/// planes in order. The values are exactly those computeDerivatives() quantises. `visit` must not
/// throw; cancellable through `control` (throws JobCancelled after the workers stop).
using DerivativeSlabVisitor = std::function<void(int worker, int z0, int z1, const float* g, const float* h)>;
TFCORE_EXPORT int derivativeWorkers();
TFCORE_EXPORT void streamDerivatives(const Volume& volume, int field, double kernel, bool second, const DerivativeSlabVisitor& visit,
                                     const JobControl* control = nullptr);

/// g and |h| (h: when `second`) at a fixed sample of about 200 000 voxels (every k-th voxel, k odd),
/// computed locally from each voxel's neighbourhood: exactly the values the whole computation gives
/// there. Robust tops and percentiles come from it without a pass over the volume.
struct DerivativeSample {
    std::vector<float> g;
    std::vector<float> absH;  ///< empty unless `second`
};
TFCORE_EXPORT DerivativeSample sampleDerivatives(const Volume& volume, int field, double kernel, bool second);

/// Computes g (and h when `second`) of one field. All cores; cancellable through `control`.
TFCORE_EXPORT Derivatives computeDerivatives(const Volume& volume, int field, double kernel, bool second, const JobControl* control = nullptr);

/// The same through a store: taken from it when there, otherwise computed once and stored (a
/// second thread asking meanwhile waits for the first). `store` may be null: computed, not kept.
TFCORE_EXPORT Derivatives derivatives(DerivedData* store, const std::shared_ptr<const Volume>& volume, int field, double kernel, bool second,
                                      const JobControl* control = nullptr);

}  // namespace tfd::derived
