#pragma once
// The CPU reference renderer: front-to-back ray casting of the volume-rendering integral with
// post-classified 1D TF lookups and opacity corrected for the sample distance. Multi-threaded,
// no GL: it is the oracle for the GL renderers' tests, the thumbnail renderer when no GL context
// exists, and the CLI's renderer.

#include "tfd/JobRunner.h"
#include "tfd/MapTransferFunction.h"
#include "tfd/RenderSupport.h"
#include "tfd/TransferFunction1D.h"
#include "tfd/ViewState.h"
#include "tfd/Volume.h"

#include <QColor>
#include <QImage>

namespace tfd {

class MapCoordinates;

struct RenderOptions {
    QSize size{256, 256};
    float stepVoxels = 0.5f;  // sample distance, in units of the smallest voxel spacing
    bool shading = false;     // Blinn-Phong with gradient normals
    Lighting lighting;        // its coefficients and light
    QColor background{24, 26, 32};
    int threads = 0;          // 0: all cores
    // Simplified pre-integration (Engel et al. 2001, no attenuation inside a slab): each step
    // integrates the TF between the values at its two ends, so thin TF features are not missed
    // between samples. The thesis uses it for the gallery, where many TFs change at once.
    bool preIntegrated = false;
    // With preIntegrated: full pre-integration (self-attenuation inside each slab, the
    // FullPreIntegrationTable) instead of the simplified tables.
    bool fullPreIntegration = false;
    // Map TFs only: classify every voxel into an RGBA volume first and shade with the negated
    // gradient of its opacity (the thesis's high-quality option) instead of looking the TF up at
    // interpolated map coordinates.
    bool mapPreClassified = false;
};

// The geometry every renderer shares: the volume box centred on the origin, in millimetres.
struct TFCORE_EXPORT VolumeFrame {
    explicit VolumeFrame(const Volume& volume);
    QVector3D halfExtent;
    float radius;        // of the bounding sphere
    float minSpacing;
};

// The running integrals of extinction tau = -ln(1 - alpha) and of tau * colour over a TF table
// (trapezoids between entries): what simplified pre-integration looks up, on the CPU and in GL.
// Entry i holds {int r, int g, int b, int tau} from entry 0 to entry i.
TFCORE_EXPORT std::vector<Rgba> preIntegrationTable(const std::vector<Rgba>& table);

// The options every thumbnail is drawn with (the gallery's, the CLI's contact sheet, the service
// without GL): simplified pre-integration, shaded (unless `shading` is off), and a sample distance
// of half a pixel's footprint (at least one voxel): with pre-integration, finer steps than the
// pixels resolve change nothing a thumbnail shows, and a 512 x 512 CT costs a fifth of the time.
TFCORE_EXPORT RenderOptions thumbnailOptions(const Volume& volume, QSize size, bool shading = true);
// The sample distance those options use, in units of the finest spacing.
TFCORE_EXPORT float thumbnailStep(const Volume& volume, QSize size);

TFCORE_EXPORT QImage renderVolume(const Volume& volume, const TransferFunction1D& tf, const ViewState& view,
                                  const RenderOptions& options, const JobControl* control = nullptr);
// A map TF, classified through the voxels' map coordinates (post-classification: pre-integration
// does not apply to map space). Background fades by a smooth step of the flag or vector norm.
TFCORE_EXPORT QImage renderVolume(const Volume& volume, const MapTransferFunction& tf, const MapCoordinates& coordinates,
                                  const ViewState& view, const RenderOptions& options, const JobControl* control = nullptr);
// Any TF kind this renderer knows (1D, or a map whose coordinates are published); other kinds
// give the empty box.
TFCORE_EXPORT QImage renderVolume(const Volume& volume, const TransferFunction& tf, const ViewState& view,
                                  const RenderOptions& options, const JobControl* control = nullptr);

}  // namespace tfd
