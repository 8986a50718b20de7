#pragma once
// The manual editor's operations on a 1D TF, as pure functions (the editor wraps each in one
// undoable command). Operations that act on a range of values edit the lookup table itself, bin by
// bin, so their effect is exact whatever the TF's points were; shapes insert control points, so
// they stay editable as points.

#include "tfd/TransferFunction1D.h"

namespace tfd::manual {

// Freehand: sets the opacity of every bin whose centre lies between v0 and v1 by linear
// interpolation from a0 to a1 (the segment a mouse drag swept since its last event).
TransferFunction1D drawOpacity(const TransferFunction1D& tf, double v0, float a0, double v1, float a1);

// Paints [lo, hi] with `colour`: full colour at the centre, fading linearly to nothing at the
// ends, blended with the existing colours. Opacity is unchanged.
TransferFunction1D paintInterval(const TransferFunction1D& tf, double lo, double hi, const Rgba& colour);

// Multiplies the opacities of the bins in [lo, hi] by `factor` (clamped to [0, 1]).
TransferFunction1D scaleOpacity(const TransferFunction1D& tf, double lo, double hi, float factor);

// Raises the opacity at `value` by `amount`, tapering to nothing `radiusBins` bins away (the
// dual-domain click on the clipping plane).
TransferFunction1D raiseOpacityAt(const TransferFunction1D& tf, double value, float amount, int radiusBins = 3);

enum class Shape { Triangle, Trapezoid, Ramp, Gaussian };

// Inserts a shape's control points over [lo, hi] with the given peak opacity. Inside the interval
// the shape replaces the opacity; colours come from the TF as it was. Triangle, trapezoid and
// Gaussian return to the old TF at both ends; a ramp rises from the old opacity at lo to the
// peak at hi and keeps the peak above hi.
TransferFunction1D insertShape(const TransferFunction1D& tf, Shape shape, double lo, double hi, float peak);

}  // namespace tfd::manual
