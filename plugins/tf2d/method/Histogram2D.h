#pragma once
// The joint histogram of two attributes of a volume (the 2D designer's backdrop, Kniss's arches:
// each boundary between two materials is an arch in value x gradient magnitude). Counts over
// width x height bins; the second axis of a derivative spans its robust range (the 99.8th
// percentile), so a few extreme edges do not squeeze every arch into the bottom rows.

#include "TransferFunction2D.h"

#include "tfd/DerivedData.h"
#include "tfd/JobRunner.h"

#include <QImage>

#include <cstdint>
#include <memory>
#include <vector>

namespace tfd::tf2d {

struct Histogram2D {
    int width = 0, height = 0;
    ValueRange x, y;                    // in the TF's units (data units, per mm, per mm^2)
    std::vector<std::uint32_t> counts;  // row j holds y bin j (y grows upwards)
    std::uint32_t maxCount = 0;
    Attribute xAttribute, yAttribute;

    // Of the attributes `tf` reads (its field and pair), computing the derivatives they need
    // through `store` (null: computed, not kept). All cores; cancellable.
    static Histogram2D compute(const std::shared_ptr<const Volume>& volume, DerivedData* store, const TransferFunction2D& tf, int width = 256,
                               int height = 256, const JobControl* control = nullptr);

    std::uint32_t count(int i, int j) const { return counts[std::size_t(j) * std::size_t(width) + std::size_t(i)]; }
    // The bin of (x, y), clamped; the centre of bin (i, j).
    int binX(double v) const;
    int binY(double v) const;
    double centreX(int i) const { return x.min + (i + 0.5) * x.span() / width; }
    double centreY(int j) const { return y.min + (j + 0.5) * y.span() / height; }
    // Grey levels of log(1 + count), bin (0, 0) at the bottom left.
    QImage image() const;
};

}  // namespace tfd::tf2d
