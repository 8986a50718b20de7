#pragma once
// What the CLI cuts away, shared by render, movie, export-paraview and bench-render:
// --crop x0,x1,y0,y1,z0,z1 (voxel indices, inclusive, as `info` counts them) and --crop-outside;
// --plane x,y,z,nx,ny,nz (repeatable, up to six: a point on the plane in mm from the volume's
// centre, and the normal towards the side removed) and --planes-remove any|all; and the light
// terms beside them, --ao S and --shadows S (strengths from 0 to 1).

#include "tfd/RenderSupport.h"
#include "tfd/ViewState.h"

#include <QString>
#include <QStringList>

#include <array>
#include <optional>

namespace cli {

struct CropRequest {
    std::array<int, 6> range{};
    bool outside = false;  // scoop the box out instead of keeping it
};

// Six whole numbers, or a message naming what is wrong.
std::optional<CropRequest> parseCrop(const QString& value, bool outside, QString* error);
// The box for a volume of `dims`, or a message when a bound lies outside the grid.
std::optional<tfd::CropBox> cropBoxFor(const CropRequest& request, const std::array<int, 3>& dims, QString* error);

// The planes of the --plane values (each enabled, the last active), or a message naming the
// value that is wrong; `remove` is any or all.
std::optional<tfd::ClippingPlanes> parsePlanes(const QStringList& values, const QString& remove, QString* error);

// Ambient occlusion and shadows at the strengths given (an empty value: off), or a message.
std::optional<tfd::IlluminationTerms> parseIllumination(const QString& occlusion, const QString& shadows, QString* error);

}  // namespace cli
