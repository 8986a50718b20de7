#pragma once
#include "tfd/tfrender_export.h"
/// @file
/// The CPU reference renderer: front-to-back ray casting of the volume-rendering integral over
/// any classification of the render contract (Classification.h), with opacity corrected for the
/// sample distance. Multi-threaded, no GL: it is the oracle for the GL renderers' tests, the
/// thumbnail renderer when no GL context exists, and the CLI's renderer.

#include "tfd/Classification.h"
#include "tfd/Illumination.h"
#include "tfd/JobRunner.h"
#include "tfd/RenderSupport.h"
#include "tfd/ViewState.h"
#include "tfd/Visibility.h"
#include "tfd/Volume.h"

#include <QColor>
#include <QImage>
#include <QPoint>

#include <memory>
#include <optional>

namespace tfd {

class TransferFunction;

// How samples along a ray become a pixel. Composite is direct volume rendering (front to back,
// with opacity). The projections find one value along the ray, the highest (MIP), the lowest
// (MinIP) or the mean, and apply the TF's colour and opacity to it over the background, as 3D
// Slicer's and VTK's mappers do; they need a value table (a 1D TF): other classifications are
// composited. Shading does not apply to them.
enum class BlendMode { Composite = 0, Maximum = 1, Minimum = 2, Average = 3 };
TFRENDER_EXPORT QString blendModeName(BlendMode mode);  // "composite", "mip", "minip", "average"
TFRENDER_EXPORT std::optional<BlendMode> blendModeFromName(const QString& name);

struct RenderOptions {
    QSize size{256, 256};
    float stepVoxels = 0.5f;  // sample distance, in units of the smallest voxel spacing
    bool shading = false;     // Blinn-Phong with gradient normals
    Lighting lighting;        // its coefficients and light
    QColor background{24, 26, 32};
    int threads = 0;  // 0: all cores
    // Simplified pre-integration (Engel et al. 2001, no attenuation inside a slab): each step
    // integrates the TF between the values at its two ends, so thin TF features are not missed
    // between samples. The thesis uses it for the gallery, where many TFs change at once.
    bool preIntegrated = false;
    // With preIntegrated: full pre-integration (self-attenuation inside each slab, the
    // FullPreIntegrationTable) instead of the simplified tables.
    bool fullPreIntegration = false;
    // Coordinate lookups (map TFs) only: evaluate the lookup at every voxel into an RGBA volume
    // first and shade with the negated gradient of its opacity (the thesis's high-quality option)
    // instead of looking up at interpolated coordinates.
    bool preClassifyLookups = false;
    BlendMode blend = BlendMode::Composite;
    // Ambient occlusion and shadows (lighting.illumination, with shading): the grid they read.
    // renderVolume builds it (IlluminationGrid::kFullCells) when it is not given; a caller that
    // draws many frames of one TF gives it once.
    std::shared_ptr<const IlluminationVolume> illumination;
};

// The occlusion and shadow grid a frame of `view` reads: the cut from the view, the key light's
// direction from its camera; null when the lighting asks for neither or the classification
// cannot be drawn.
TFRENDER_EXPORT std::shared_ptr<const IlluminationVolume> illuminationFor(const Volume& volume, const Classification& classification,
                                                                          const ViewState& view, const Lighting& lighting,
                                                                          std::size_t maxCells = IlluminationGrid::kFullCells,
                                                                          const JobControl* control = nullptr);
// The same from a grid already built for the classification and the view's cut: only the key
// light's sweep (a turntable's frames, whose kit turns with the camera).
TFRENDER_EXPORT std::shared_ptr<const IlluminationVolume> illuminationFor(const IlluminationGrid& grid, const Volume& volume, const ViewState& view,
                                                                          const Lighting& lighting);

// The geometry every renderer shares: the volume box centred on the origin, in millimetres.
struct TFRENDER_EXPORT VolumeFrame {
    explicit VolumeFrame(const Volume& volume);
    QVector3D halfExtent;
    float radius;  // of the bounding sphere
    float minSpacing;
};

// The running integrals of extinction tau = -ln(1 - alpha) and of tau * colour over a TF table
// (trapezoids between entries): what simplified pre-integration looks up, on the CPU and in GL.
// Entry i holds {int r, int g, int b, int tau} from entry 0 to entry i.
TFRENDER_EXPORT std::vector<Rgba> preIntegrationTable(const std::vector<Rgba>& table);
// The running integral of u * tau over the same entries (u = (i + 0.5) / n, the entry's place in
// the table's range), in .a: with preIntegrationTable's tau it gives the extinction-weighted centre
// of a slab, where a pre-integrated slab's opacity comes from. Visibility bins a slab there, so a
// thin peak between two samples is credited with what it adds (CPU and GL alike).
TFRENDER_EXPORT std::vector<Rgba> centroidTable(const std::vector<Rgba>& table);

// The options every thumbnail is drawn with (the gallery's, the CLI's contact sheet, the service
// without GL): simplified pre-integration, shaded (unless `shading` is off), and a sample distance
// of half a pixel's footprint (at least one voxel): with pre-integration, finer steps than the
// pixels resolve change nothing a thumbnail shows, and a 512 x 512 CT costs a fifth of the time.
TFRENDER_EXPORT RenderOptions thumbnailOptions(const Volume& volume, QSize size, bool shading = true);
// The sample distance those options use, in units of the finest spacing.
TFRENDER_EXPORT float thumbnailStep(const Volume& volume, QSize size);

/// Draws a classification. A null image, with `error` set, when it cannot be drawn over this
/// volume (Classification::validate) or is a refusal.
TFRENDER_EXPORT QImage renderVolume(const Volume& volume, const Classification& classification, const ViewState& view, const RenderOptions& options,
                                    const JobControl* control = nullptr, QString* error = nullptr);
/// Classifies the TF (with the document's derived data, when given) and draws it; a null image
/// with `error` naming the kind and the reason when it cannot be drawn.
TFRENDER_EXPORT QImage renderVolume(const Volume& volume, const TransferFunction& tf, const ViewState& view, const RenderOptions& options,
                                    const JobControl* control = nullptr, const DerivedData* derived = nullptr, QString* error = nullptr);

/// The visibility histogram's bins for a classification (Visibility.h): a 1D table's axis over
/// its range (at most 256 bins, no more than its entries), a 2D table's two axes (at most 128 bins
/// each), and for other classifications the primary field's value over its range (256 bins). The
/// GL renderer bins the same way. Empty when the classification cannot be drawn.
TFRENDER_EXPORT VisibilityHistogram visibilityBinning(const Volume& volume, const Classification& classification);
/// Casts the frame's rays (composited, whatever the options' blend) and bins each sample's
/// visibility by the quantity the classification reads; the frame's image in `image` when given.
/// `pixel`: only that pixel's ray (what makes that pixel: the 3D view's "What is this?"). Empty
/// when the classification cannot be drawn.
TFRENDER_EXPORT VisibilityHistogram measureVisibility(const Volume& volume, const Classification& classification, const ViewState& view,
                                                      const RenderOptions& options, const JobControl* control = nullptr, QImage* image = nullptr,
                                                      std::optional<QPoint> pixel = std::nullopt);

/// A VisibilityEvaluator (Visibility.h) over `volume` seen by `view` at `size`: each call prepares
/// the TF (with `derived` while it still belongs to the volume), classifies it and measures it
/// with the thumbnail settings, unshaded (shading changes colour, not visibility). Thread-safe.
TFRENDER_EXPORT VisibilityEvaluator makeVisibilityEvaluator(std::shared_ptr<const Volume> volume, DerivedData* derived, const ViewState& view,
                                                            QSize size);

}  // namespace tfd
