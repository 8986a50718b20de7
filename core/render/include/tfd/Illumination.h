#pragma once
#include "tfd/tfrender_export.h"
/// @file
/// Ambient occlusion and shadows from the key light (issue 25): a coarse grid over the volume
/// box, rebuilt from the classified opacity when the TF or the cut changes, which the CPU
/// reference and both GL back-ends sample trilinearly at every shaded sample.
///
/// Why a grid and not per-sample rays: the classified volume changes with every TF edit, and a
/// ray per sample towards the light (or a few per sample for occlusion) multiplies the frame's
/// cost by the rays' length; a grid of about a million cells costs one pass per TF change
/// (occlusion: a separable blur of the cells' opacity) and one sweep per light direction
/// (shadows), and the frame pays two texture fetches per shaded sample. The grid is coarse, so
/// the terms are soft, which is what both should look like: ambient light comes from everywhere,
/// and the key light is broad.
///
/// - Occlusion: how much of a neighbourhood (a Gaussian of kOcclusionSigma cells) the classified
///   tissue fills (each cell's opacity over the Gaussian's width, so faint tissue fills a little),
///   read kOcclusionSigma cells out along the sample's normal: over a flat opaque face that is
///   the Gaussian's tail (0.16), in a pocket or a fold much more. Visibility is
///   clamp(1 - kOcclusionContrast (filled - 0.16) / (1 - 0.16)): a flat face and open air read
///   1, a pocket half full 0.4, a crevice 0 (without the contrast, the orbits of a head CT
///   darkened by a tenth at full strength, which nobody would see).
/// - Shadows: the light's transmittance through the cells' extinction, swept slice by slice from
///   the light's side of the grid along the axis nearest the light (each cell reads the slice
///   before it where the light ray crosses it, bilinearly), then softened at the edges (a
///   Gaussian of kPenumbraSigma cells that only brightens). It excludes the cell's own
///   extinction, and is read one cell towards the light, so surfaces facing the light are lit.
/// Tissue the planes or the crop box remove neither occludes nor casts shadows.

#include "tfd/Classification.h"
#include "tfd/JobRunner.h"
#include "tfd/ViewState.h"
#include "tfd/Volume.h"

#include <QVector3D>

#include <array>
#include <cstdint>
#include <vector>

namespace tfd {

class TFRENDER_EXPORT IlluminationGrid {
public:
    // Cells of the grid the 3D view and the exports use at rest, and while interacting.
    static constexpr std::size_t kFullCells = std::size_t(1) << 20;
    static constexpr std::size_t kInteractiveCells = std::size_t(1) << 16;
    static constexpr float kOcclusionSigma = 3.f;  // cells
    static constexpr int kOcclusionRadius = 8;     // cells: the blur's kernel reaches this far
    static constexpr float kOcclusionContrast = 2.f;
    static constexpr float kPenumbraSigma = 1.f;  // cells
    static constexpr int kPenumbraRadius = 2;

    // The grid's shape for a volume: cells as near cubic as the spacing allows (never smaller
    // than a voxel), at most `maxCells` of them.
    static std::array<int, 3> shapeFor(const Volume& volume, std::size_t maxCells);
    // Per-cell extinction (per mm) of the classification over the volume, the cut applied, and
    // the occlusion term. Empty (isEmpty()) when the classification cannot be drawn. Cancelled
    // work (JobControl) returns an empty grid.
    static IlluminationGrid build(const Volume& volume, const Classification& classification, const ViewState& cut, std::size_t maxCells,
                                  const JobControl* control = nullptr);

    bool isEmpty() const { return m_extinction.empty(); }
    const std::array<int, 3>& dims() const { return m_dims; }
    const QVector3D& cellSize() const { return m_cell; }
    std::size_t cellCount() const { return m_extinction.size(); }
    const std::vector<float>& extinction() const { return m_extinction; }
    // Occlusion: 1 where a sample is open (a flat face, open air), down to 0 in a closed crevice.
    const std::vector<float>& visibility() const { return m_visibility; }
    // The key light's transmittance to every cell's centre, the light travelling towards
    // -toLight (a unit vector in the volume's frame, towards the light).
    std::vector<float> transmittance(const QVector3D& toLight) const;
    std::size_t index(int x, int y, int z) const {
        return std::size_t(x) + std::size_t(m_dims[0]) * (std::size_t(y) + std::size_t(m_dims[1]) * std::size_t(z));
    }

private:
    void computeVisibility();
    std::array<int, 3> m_dims{0, 0, 0};
    QVector3D m_cell;  // mm
    std::vector<float> m_extinction, m_visibility;
};

// What a shaded sample reads, quantised to 16 bits as the GL renderers upload it (an RG16 3D
// texture: visibility, transmittance), so the CPU reference and the shaders read the same
// numbers. Strengths turn the terms into factors:
//   occlusion factor = 1 - occlusionStrength (1 - visibility at p + n * occlusionOffset),
//   shadow factor    = 1 - shadowStrength (1 - transmittance at p + toLight * shadowOffset),
// the occlusion factor scaling every light but the specular (ambient and diffuse), the shadow
// factor the key light's diffuse and specular. Occlusion is read kOcclusionSigma cells out along
// the (two-sided) normal, transmittance a cell towards the light, so that a surface neither
// occludes nor shadows itself.
struct TFRENDER_EXPORT IlluminationVolume {
    std::array<int, 3> dims{0, 0, 0};
    QVector3D halfExtent;           // of the volume box, mm
    float occlusionOffset = 0.f;    // mm, along the normal
    float shadowOffset = 0.f;       // mm, towards the light
    std::vector<std::uint16_t> rg;  // (visibility, transmittance) per cell, x fastest

    // `transmittance` empty: the key light casts no shadows (all 1).
    static IlluminationVolume make(const IlluminationGrid& grid, const std::vector<float>& transmittance, const QVector3D& halfExtent);
    bool isEmpty() const { return rg.empty(); }
    // Trilinear, clamped to the cells' centres at the faces (GL_LINEAR, CLAMP_TO_EDGE), of a
    // point in the centred physical frame.
    float visibility(const QVector3D& p) const { return sample(p, 0); }
    float transmittance(const QVector3D& p) const { return sample(p, 1); }

private:
    float sample(const QVector3D& p, int channel) const;
};

}  // namespace tfd
