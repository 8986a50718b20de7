#pragma once
// Other tools' files for the 2D TF, registered with the kind (TfFileFormat.h):
//
//   paraview-2d  .pvsm (read)   ParaView 5.11's XML state: the TransferFunction2D proxy's
//                               "Boxes" (x, y, width, height, r, g, b, alpha per box) over value x
//                               gradient magnitude, or value x the second array when the
//                               representation's UseGradientForTransfer2D is off (field 1 here)
//                .py (read, write)  ParaView's Python state lines "<tf>.Boxes = [...]" and
//                               "<tf>.Range = [...]"; written as a script that ParaView's Load
//                               State (Python) or pvpython runs on the active volume
//   slicer-vp    .vp and       3D Slicer's volume property with its gradient opacity, as a
//   slicer-json  .vp.json      separable 2D TF (a 1D TF times an opacity over the gradient
//                               magnitude), read and written; asked before the host's 1D Slicer
//                               formats of the same names, which drop the gradient opacity
//
// ParaView's boxes are flat (one opacity inside), so they read as rectangles without falloff;
// writing refuses widgets a box cannot hold (triangles, Gaussians, falloff, a separable part),
// naming the widget.

#include "TransferFunction2D.h"

#include <QByteArray>

#include <optional>

namespace tfd::tf2d {

std::unique_ptr<TransferFunction2D> readParaViewState(const QByteArray& xml, QString* error);
std::unique_ptr<TransferFunction2D> readParaViewPython(const QByteArray& script, QString* error);
std::optional<QByteArray> writeParaViewPython(const TransferFunction2D& tf, QString* error);

// Registers the formats above (the plugin does in initialize()).
void registerFileFormats();

}  // namespace tfd::tf2d
