#pragma once
#include "tfd/tfrender_export.h"
// The dual-domain probe: which voxel of the clipping plane lies under a point of the view.

#include "tfd/InteractionState.h"
#include "tfd/ViewState.h"
#include "tfd/Volume.h"

#include <QImage>
#include <QPointF>
#include <QSize>
#include <QVector3D>

#include <optional>

namespace tfd {

// `pixel` in view pixels (origin top left) of a view of `size`. Returns the nearest voxel where the
// pixel's ray meets the enabled clipping plane inside the volume, or nothing; its value is the
// view's field's.
TFRENDER_EXPORT std::optional<ProbeSample> probeClippingPlane(const Volume& volume, const ViewState& view, QPointF pixel, QSize size);

// The clipping plane's slice as a grey-level image (the thesis's inset): a square of `size`
// pixels centred on the plane's point nearest the volume centre, spanning the bounding sphere.
struct TFRENDER_EXPORT PlaneSlice {
    QImage image;            // grey levels over the data range; black outside the volume
    QVector3D centre, u, v;  // plane frame, physical units centred on the volume
    float halfSize = 0.f;
    int field = 0;  // the field shown and probed

    static PlaneSlice compute(const Volume& volume, const ClippingPlane& clip, int size, int field = 0);
    // The voxel under a point of the image (pixels), or nothing outside the volume.
    std::optional<ProbeSample> probe(const Volume& volume, QPointF pixel) const;
    // Where a voxel lies in the image (pixels), for marking the probe.
    QPointF pixelOf(const Volume& volume, const QVector3D& voxel) const;
};

}  // namespace tfd
