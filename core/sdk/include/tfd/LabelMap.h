#pragma once
/// @file
/// Label maps: an integer label per voxel beside the image (3D Slicer's segmentations,
/// TotalSegmentator and nnU-Net outputs, a painted classification), each label with a name and a
/// colour, and the surface the renderers draw visible labels with.
///
/// The document holds at most one label map, in its derived data under kLabelMapKey: a persistent
/// DerivedField on the image's grid (so the session keeps it) of 16-bit words holding each voxel's
/// label value (0: no label), its segments in the field's meta. A TF kind that colours labels
/// reads it from there and hands the renderers a LabelMap classification (Classification.h).

#include "tfd/DerivedData.h"
#include "tfd/JobRunner.h"
#include "tfd/tfcore_export.h"

#include <QColor>
#include <QString>

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace tfd::labels {

/// Where the document's label map lives in its derived data.
inline const QString kLabelMapKey = QStringLiteral("label-map");
/// The most labels a label map shows at once: each gets a row of the renderers' 8-bit row index
/// (row 0 is "no visible label").
inline constexpr int kMaxRows = 256;

/// One label of a label map: the value its voxels hold, and how the file names and colours it.
struct TFCORE_EXPORT Segment {
    int value = 0;
    QString name;
    QColor colour;
    bool operator==(const Segment&) const = default;
};

/// A label map on `dims`: words are label values, the segments in the meta.
TFCORE_EXPORT std::shared_ptr<DerivedField> makeLabelField(const Volume::Dimensions& dims, const std::vector<std::uint16_t>& values,
                                                           const std::vector<Segment>& segments, const QString& source);
/// The segments a label map lists (its meta), by value.
TFCORE_EXPORT std::vector<Segment> segmentsOf(const DerivedField& labels);
/// The file a label map came from (its meta), for the user.
TFCORE_EXPORT QString sourceOf(const DerivedField& labels);
/// A distinct colour for the i-th label of a file that names none (golden-angle hues).
TFCORE_EXPORT QColor defaultColour(int index);
/// The number of voxels of each label value present (value -> count), for the panel.
TFCORE_EXPORT std::vector<std::pair<int, std::size_t>> voxelCounts(const DerivedField& labels);

/// The label map prepared for drawing one choice of visible labels (computed by the TF kind in
/// prepare(), kept in the derived data, shared by both renderers so they draw the same surface).
/// Per voxel:
///   - row: the visible label to colour the voxel with (its row in the classification's tables;
///     0: none). A voxel of no visible label next to one takes the most frequent visible label
///     within two voxels, so the smooth surface below never shows the background's row;
///   - membership: the indicator "in a visible label" blurred by the binomial kernel 1 4 6 4 1
///     along each axis (sigma 1 voxel), 0 to 255, but at least 153 (0.6) in a visible label's
///     voxels and at most 102 (0.4) elsewhere, so no label is too thin to show. Its level 127.5,
///     interpolated trilinearly, is the surface the renderers draw: smooth, where the voxels' own
///     faces are a staircase;
///   - normal: the unit gradient of the membership (rgb = n * 0.5 + 0.5) and how much to trust it
///     (a: 255 where the membership changes by a tenth or more per voxel, less where it is flat),
///     so labels shade by their surface where the image has no edge there;
///   - where two visible labels meet (a labelled voxel with another visible row within two voxels):
///     that other row (the one weighing most there; named only where it is among the voxel's 26
///     neighbours, so a cell whose nearest voxel names it may have corners of both rows) and the
///     share of the lower-numbered of the two
///     rows, each row's indicator weighed by the same binomial kernel (0 to 255). Stored for the
///     lower row, the share interpolates trilinearly between voxels of either row (GL filters it
///     with the membership); its level 127.5 is the smooth line the two labels meet on, and both
///     renderers blend the two rows' entries by smoothstep(kFadeLow, kFadeHigh) of it. Empty when
///     no two visible labels come that near (a single label costs nothing more).
class TFCORE_EXPORT LabelSurface final : public DerivedItem {
public:
    /// `rowOfValue[v]`: the row of label value v (0: hidden), 65536 entries. Cancellable.
    static std::shared_ptr<LabelSurface> build(const DerivedField& labels, const Volume::Vector3& spacing,
                                               const std::vector<std::uint8_t>& rowOfValue, const JobControl* control = nullptr);

    const Volume::Dimensions& dimensions() const { return m_dims; }
    std::size_t voxelCount() const { return m_rowAndMembership.size(); }
    /// Interleaved (row, membership) per voxel: what GL uploads as an RG8 texture.
    const std::vector<std::array<std::uint8_t, 2>>& rowAndMembership() const { return m_rowAndMembership; }
    /// RGBA8 normals per voxel.
    const std::vector<std::array<std::uint8_t, 4>>& normals() const { return m_normals; }
    std::uint8_t row(std::size_t voxel) const { return m_rowAndMembership[voxel][0]; }
    std::uint8_t membership(std::size_t voxel) const { return m_rowAndMembership[voxel][1]; }
    /// Interleaved (other row, the lower row's share) per voxel where labels meet ({0, 255}
    /// elsewhere): GL interleaves it with rowAndMembership() into one RGBA8 texture. Empty when no
    /// two visible labels come within two voxels of each other.
    const std::vector<std::array<std::uint8_t, 2>>& meeting() const { return m_meeting; }
    bool labelsMeet() const { return !m_meeting.empty(); }
    std::size_t byteSize() const override { return voxelCount() * 6 + m_meeting.size() * 2; }

    /// How opacity fades across the surface: smoothstep(kFadeLow, kFadeHigh, membership / 255),
    /// as both renderers apply it.
    static constexpr float kFadeLow = 0.45f, kFadeHigh = 0.55f;

private:
    static void findWhereLabelsMeet(LabelSurface& surface, const JobControl* control);

    Volume::Dimensions m_dims{0, 0, 0};
    std::vector<std::array<std::uint8_t, 2>> m_rowAndMembership;
    std::vector<std::array<std::uint8_t, 4>> m_normals;
    std::vector<std::array<std::uint8_t, 2>> m_meeting;
};

/// Where labels meet, how much of a sample is row `row` (which meets `other` there): from
/// `lowerShare`, the trilinear mix of the corners' shares of the lower of the two rows.
inline float shareOfRow(std::uint8_t row, std::uint8_t other, float lowerShare) { return row < other ? lowerShare : 1.f - lowerShare; }

/// The rows' opacity fade at a membership in [0, 1] (LabelSurface::kFadeLow/High).
inline float surfaceFade(float membership) {
    const float t = std::clamp((membership - LabelSurface::kFadeLow) / (LabelSurface::kFadeHigh - LabelSurface::kFadeLow), 0.f, 1.f);
    return t * t * (3.f - 2.f * t);
}

}  // namespace tfd::labels
