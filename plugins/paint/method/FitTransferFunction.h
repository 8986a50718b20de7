#pragma once
// "Make TF": the 1D TF nearest to a probability volume, for users who want a TF they can edit and
// share. Over the primary field's values in `bins` equal bins, with n_b voxels in bin b of which
// k_b are kept (probability above 0.5) and K kept in all, the TF is opaque on a set S of bins and
// clear elsewhere; its agreement with the classification is the IoU
//     IoU(S) = sum_S k_b / (K + sum_S (n_b - k_b)).
// The best S takes bins in falling order of k_b / n_b (the ratio of two sums grows only while the
// next bin's own ratio beats the current IoU), so the prefix of that order with the largest IoU is
// the optimum, found in one sorted pass. The reported IoU is measured again voxel by voxel through
// the TF's own table, as the renderers classify.

#include "tfd/DerivedData.h"
#include "tfd/JobRunner.h"
#include "tfd/TransferFunction1D.h"

#include <QColor>

#include <memory>

namespace tfd::paint {

struct FittedTransferFunction {
    std::unique_ptr<TransferFunction> tf;
    double iou = 0.0;  // of the TF's opaque voxels (opacity at least half its peak) and the kept ones
    int opaqueBins = 0;
    std::size_t keptVoxels = 0;
};

// `bins` 0: one bin per unit of an integer field's values (HU), from 256 to 4,096 bins, or 1,024
// for floats: brain and soft tissue 10 HU apart need bins finer than the usual 256 (7.5 HU on a CT).
// Empty bins between opaque ones are made opaque (no voxel changes side; the renderers' trilinear
// samples between two such values stay inside the structure).
FittedTransferFunction fitTransferFunction1D(const Volume& volume, const DerivedField& probability, const QColor& colour, double opacity,
                                             int bins = 0);

// The nearest TF of either form: the 1D fit, and a 2D fit over value x gradient magnitude (the
// same bin sets under each gradient ceiling, as rectangles from zero gradient to the best ceiling):
// where a blurred edge between two other materials passes the kept values (a 1D TF's false
// boundary), the ceiling leaves it out. The 2D TF is written in the 2D designer's documented
// interchange (docs/TF2D.md, kind "tf2d") and made through the kind registry, so it is taken only
// where that designer is loaded, and only when it agrees better by 0.02 or more. Both IoUs are
// reported; each is measured through its TF's own table.
struct FittedEither {
    FittedTransferFunction best;
    double iou1d = 0.0, iou2d = 0.0;  // iou2d: 0 where no 2D TF could be made
    QString why2d;                    // why not, when not
};
FittedEither fitTransferFunction(const std::shared_ptr<const Volume>& volume, DerivedData* store, const DerivedField& probability,
                                 const QColor& colour, double opacity, const JobControl* control = nullptr);

// The IoU of two voxel sets given as predicates over the voxel index, over every voxel.
template <class A, class B>
double intersectionOverUnion(std::size_t voxels, A&& inA, B&& inB) {
    std::size_t both = 0, either = 0;
    for (std::size_t i = 0; i < voxels; ++i) {
        const bool a = inA(i), b = inB(i);
        both += a && b;
        either += a || b;
    }
    return either ? double(both) / double(either) : 1.0;
}

}  // namespace tfd::paint
