#pragma once
#include "tfd/tfcore_export.h"
/// \file
/// 3D Slicer's volume property, both of its files: the .vp text (interpolation, shading, scalar
/// opacity, gradient opacity and colour lines) and the .vp.json of Slicer's schema 1.0.0. It is
/// in the SDK, not the host, because two formats read it: the host's, into a 1D TF (the gradient
/// opacity dropped), and a plugin's, into a kind that holds the gradient opacity too (the 2D
/// designer registers one). Written by hand: each is a few lines of text or JSON that Qt's
/// QJsonDocument parses; no Debian library reads them.

#include "tfd/TransferFunction1D.h"

#include <QByteArray>
#include <QCoreApplication>

#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace tfd {

/// 3D Slicer keeps the shading with the TF: on or off, and the Phong coefficients. Ours are render
/// settings, so they travel beside the TF: read from a Slicer file and given when one is written.
struct SlicerShading {
    bool shade = true;
    float ambient = 0.2f, diffuse = 0.9f, specular = 0.3f, power = 10.f;
    bool operator==(const SlicerShading&) const = default;
};

/// (gradient magnitude per mm, opacity) points: 3D Slicer's gradient opacity.
using GradientOpacityCurve = std::vector<std::pair<double, float>>;

class TFCORE_EXPORT SlicerVolumeProperty {
    Q_DECLARE_TR_FUNCTIONS(tfd::SlicerVolumeProperty)

public:
    enum class Layout { Vp, Json };  ///< .vp text or .vp.json

    /// The colour and scalar opacity as a 1D TF (merged at the union of their positions), over
    /// `range` when given (else the points' span, or the JSON's effectiveRange); the gradient
    /// opacity into `gradient` when not null. Null with `error` set when the bytes are not one.
    static std::unique_ptr<TransferFunction1D> read(const QByteArray& bytes, Layout layout, std::optional<ValueRange> range, QString* error,
                                                    GradientOpacityCurve* gradient = nullptr);
    /// `gradient` null or empty: none (0 -> 1). `shading` null: Slicer's usual.
    static QByteArray write(const TransferFunction1D& tf, Layout layout, const GradientOpacityCurve* gradient = nullptr,
                            const SlicerShading* shading = nullptr);
    /// The shading the bytes record; nullopt when they record none.
    static std::optional<SlicerShading> shading(const QByteArray& bytes, Layout layout);
    /// A gradient opacity that changes nothing: every point at full opacity (or none).
    static bool isTrivial(const GradientOpacityCurve& gradient);
};

}  // namespace tfd
