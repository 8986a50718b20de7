#pragma once
#include "tfd/tfcore_export.h"
/// \file
/// Colour maps as ParaView (VTK's vtkColorTransferFunction) defines them, and the library of maps
/// TF Designer offers as presets.
///
/// A ParaView map interpolates between its nodes in one of several colour spaces: RGB, HSV (hue
/// as ParaView does, without wrapping), CIE L*a*b*, "Diverging" (Moreland's Msh interpolation, 2009: through
/// white between two saturated hues) or "Step" (each interval takes its upper node's colour).
/// Its opacity nodes carry a midpoint and a sharpness (vtkPiecewiseFunction). Our 1D TFs are
/// piecewise linear in RGB, so a map comes in as RGB points placed where the curve needs them:
/// linearise() subdivides each interval until the straight segments are within a tolerance of
/// the exact curve (a quarter of 1/255 by default), and jumps stay jumps.

#include "tfd/TransferFunction1D.h"

#include <QCoreApplication>
#include <QImage>
#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace tfd {

using Rgb = std::array<float, 3>;

enum class ColourSpace { RGB, HSV, Lab, Diverging, Step };

/// ParaView's name of a colour space ("RGB", "HSV", "Lab", "Diverging", "Step"); "CIELAB" and
/// "Lab/CIEDE2000" read as Lab. nullopt for others.
TFCORE_EXPORT std::optional<ColourSpace> colourSpaceByName(const QString& name);
TFCORE_EXPORT QString colourSpaceName(ColourSpace space);

struct ColourNode {
    double x = 0.0;
    Rgb rgb{};
};

/// The colour part of a ParaView map: nodes sorted by x, interpolated in `space`.
struct TFCORE_EXPORT ColourRamp {
    ColourSpace space = ColourSpace::RGB;
    bool hsvWrap = false;  // ParaView's default (VTK's is true): hue goes the way the numbers go
    std::vector<ColourNode> nodes;

    /// The colour at x, as vtkColorTransferFunction::GetColor gives it (clamped at the ends).
    Rgb at(double x) const;
};

/// An opacity node: vtkPiecewiseFunction's (x, value, midpoint, sharpness).
struct OpacityNode {
    double x = 0.0;
    float a = 1.f;
    float midpoint = 0.5f, sharpness = 0.f;
};

/// vtkPiecewiseFunction::GetValue over nodes sorted by x (clamped at the ends; 1 when empty).
TFCORE_EXPORT float opacityAt(const std::vector<OpacityNode>& nodes, double x);

/// Piecewise-linear RGBA points within `tolerance` (per channel, 0..1) of the colour ramp and
/// the opacity curve; every node of both is a point, jumps are two points a hair apart.
TFCORE_EXPORT std::vector<ControlPoint> linearise(const ColourRamp& colour, const std::vector<OpacityNode>& opacity, float tolerance = 0.25f / 255.f);

/// A colour map offered as a preset: ParaView's definition over [0, 1], with where it comes from.
struct TFCORE_EXPORT ColourMap {
    Q_DECLARE_TR_FUNCTIONS(tfd::ColourMap)

public:
    QString id;       // stable, lower case: "viridis", "cool-to-warm"
    QString name;     // as ParaView names it: "Viridis (matplotlib)"
    QString creator;  // who made it, where known
    QString source;   // where it was published, where known
    QString licence;  // the licence its author gave it, where ParaView records one
    ColourRamp ramp;  // x in [0, 1]

    Rgb at(double t) const { return ramp.at(t); }

    /// The bundled maps (resources/colourmaps/paraview-5.11.json, taken from ParaView 5.11's
    /// preset library by scripts/make-colourmaps.py).
    static const std::vector<ColourMap>& all();
    static const ColourMap* byId(const QString& id);  // by id, or by ParaView's name
};

/// `tf` with its colours from `map` and its opacity unchanged: points at the map's (linearised)
/// positions and at the TF's own, so neither curve loses a corner. The map spans where the TF is
/// visible (opacity above zero), as ParaView's "rescale to visible range", so the tissue shown
/// gets the whole map; a TF with no opacity anywhere gets it over its whole range.
TFCORE_EXPORT TransferFunction1D recoloured(const TransferFunction1D& tf, const ColourMap& map);
/// The interval where a TF's opacity is above zero (its range when there is none).
TFCORE_EXPORT ValueRange visibleRange(const TransferFunction1D& tf);
/// A horizontal strip of the map, for previews and legends.
TFCORE_EXPORT QImage colourMapStrip(const ColourMap& map, QSize size);

}  // namespace tfd
