#pragma once
#include "tfd/tfrender_export.h"
// The colour legend (a scalar bar in data units) painted onto exported images and movie frames:
// the TF's colours over the range where it is visible, its opacity as a white curve across the
// bar, ticks at round values and a title naming the field and its unit.

#include "tfd/TransferFunction1D.h"
#include "tfd/Volume.h"

#include <QImage>
#include <QString>

#include <vector>

namespace tfd {

// "CT (HU)" for CT's first field; otherwise the field's name.
TFRENDER_EXPORT QString legendTitle(const Volume& volume, int field);
// Round tick values (1, 2 or 5 times a power of ten apart) across [lo, hi], about `count` of them.
TFRENDER_EXPORT std::vector<double> legendTicks(double lo, double hi, int count = 5);
// Paints the legend at the image's right edge, sized to the image. Only a 1D TF has one colour
// per value; `tf` null paints nothing and returns false.
TFRENDER_EXPORT bool paintColourLegend(QImage& image, const TransferFunction1D* tf, const QString& title);
// The same for any TF over `volume`, titled by the field it colours: false (nothing painted) for
// kinds without one colour per value.
TFRENDER_EXPORT bool paintColourLegend(QImage& image, const TransferFunction& tf, const Volume& volume);

}  // namespace tfd
