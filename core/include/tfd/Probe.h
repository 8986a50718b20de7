#pragma once
// The dual-domain probe: which voxel of the clipping plane lies under a point of the view.

#include "tfd/Document.h"

#include <QPointF>
#include <QSize>

#include <optional>

namespace tfd {

// `pixel` in view pixels (origin top left) of a view of `size`. Returns the nearest voxel where the
// pixel's ray meets the enabled clipping plane inside the volume, or nothing.
TFCORE_EXPORT std::optional<ProbeSample> probeClippingPlane(const Volume& volume, const ViewState& view, QPointF pixel, QSize size);

}  // namespace tfd
