#pragma once
#include "tfd/tfrender_export.h"
// The colour legend (a scalar bar in data units) painted onto exported images and movie frames:
// the TF's colours over the range where it is visible, its opacity as a white curve across the
// bar, ticks at round values and a title naming the field and its unit.

#include "tfd/TransferFunction1D.h"
#include "tfd/Volume.h"

#include <QImage>
#include <QString>

#include <memory>
#include <vector>

namespace tfd {

// "CT (HU)" for CT's first field; otherwise the field's name.
TFRENDER_EXPORT QString legendTitle(const Volume& volume, int field);
// Round tick values (1, 2 or 5 times a power of ten apart) across [lo, hi], about `count` of them.
TFRENDER_EXPORT std::vector<double> legendTicks(double lo, double hi, int count = 5);
// What a legend draws for `tf` over `volume`: the TF as a 1D TF (TransferFunction::toOneDimensional:
// the 1D kind exactly, any other kind that classifies to a 1D table over a field, a plugin's too, as
// that table); null for kinds without one colour per value (2D tables, map lookups, per-voxel
// colours, refusals).
TFRENDER_EXPORT std::unique_ptr<TransferFunction1D> legendTransferFunction(const TransferFunction& tf, const Volume& volume,
                                                                           const DerivedData* derived = nullptr);
// Paints the legend at the image's right edge, sized to the image, titled by the field the TF
// colours; false (nothing painted) when legendTransferFunction() has none.
TFRENDER_EXPORT bool paintColourLegend(QImage& image, const TransferFunction& tf, const Volume& volume, const DerivedData* derived = nullptr);
// The same for a 1D TF, with its title.
TFRENDER_EXPORT bool paintColourLegend(QImage& image, const TransferFunction1D& tf, const QString& title);

}  // namespace tfd
