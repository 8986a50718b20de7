#pragma once
/// @file
/// The render contract. Every TF kind turns itself into one of a small, closed set of
/// render-ready classifications; the renderers (GL ray caster and slicer, the CPU reference) and
/// the thumbnail service draw these and nothing else, so a plugin's own kind renders without any
/// renderer knowing it:
///   - Table1D: a table over one field of the volume (pre-integration applies);
///   - Table2D: a table over two per-voxel quantities (a field and a derived attribute such as
///     gradient magnitude, or two fields), post-classified with the sample-distance correction;
///   - CoordinateLookup: per-voxel coordinates (a derived field) into a small 2D or cube texture;
///   - VoxelColours: colour and opacity per voxel (classifiers, pre-classified lookups);
///   - LabelMap: a label per voxel (LabelMap.h), each label with its own 1D table over one field,
///     drawn with nearest-label lookup and a smooth surface.
/// A TF that cannot classify (its data is not computed yet, its plugin is missing) gives a
/// refusal with the reason, which renderers show instead of drawing an empty box.

#include "tfd/DerivedData.h"
#include "tfd/Volume.h"
#include "tfd/tfcore_export.h"

#include <QString>
#include <QVector3D>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <variant>
#include <vector>

namespace tfd {

/// Colour and opacity, each in [0, 1]; colour not premultiplied.
struct Rgba {
    float r = 0.f, g = 0.f, b = 0.f, a = 0.f;
    bool operator==(const Rgba&) const = default;
};

/// One axis of a lookup table: the per-voxel quantity it reads and the range its N entries
/// span (entry i at the centre of the i-th of N equal bins).
struct TFCORE_EXPORT TableAxis {
    int field = 0;                                // a field of the volume, unless `derived` is set
    std::shared_ptr<const DerivedField> derived;  // a derived per-voxel quantity (component 0)
    ValueRange range{0.0, 1.0};
    QString label;  // for the user ("gradient magnitude")

    /// The quantity's own range over the volume (the field's, or the derived field's).
    ValueRange dataRange(const Volume& volume) const;
    /// The quantity at a voxel.
    double valueAt(const Volume& volume, std::size_t voxel) const;
};

/// A 1D table over one field.
struct TFCORE_EXPORT Table1D {
    std::vector<Rgba> table;
    TableAxis axis;
};

/// A width x height table, row-major (row j holds y bin j), x along the first axis.
struct TFCORE_EXPORT Table2D {
    std::vector<Rgba> table;
    int width = 0, height = 0;
    TableAxis x, y;
    const Rgba& at(int i, int j) const { return table[std::size_t(j) * std::size_t(width) + std::size_t(i)]; }
};

/// A lookup through per-voxel coordinates (3 components in [0, 1]) into a small texture.
/// Plane: a resolution^2 texture addressed by (c0, c1); c2 is the voxel's foreground weight.
/// Sphere: a cube map (6 faces of resolution^2, in OpenGL's face order and addressing) addressed
/// by the direction 2c - 1; its length is the foreground weight. Background fades by
/// smoothstep(0.25, 0.75, weight).
struct TFCORE_EXPORT CoordinateLookup {
    enum class Space { Plane, Sphere };
    Space space = Space::Plane;
    std::shared_ptr<const DerivedField> coordinates;
    int resolution = 0;
    std::vector<Rgba> texels;

    /// Bilinear lookup (Plane: x, y in [0, 1]; Sphere: any non-zero direction), as GL filters.
    Rgba lookup(const QVector3D& at) const;
    /// The colour and faded opacity at coordinates c (each in [0, 1]).
    Rgba classify(const float c[3]) const;
};

/// Colour and opacity per voxel, 8 bits per channel, straight.
struct TFCORE_EXPORT VoxelColours {
    std::shared_ptr<const std::vector<std::array<std::uint8_t, 4>>> rgba;
};

namespace labels {
class LabelSurface;
}

/// Labels per voxel, each with its own 1D table over one field (VTK 9.3's label maps, Slicer's
/// segments): `rows` holds labels::kMaxRows tables of `entries` entries (row r: the voxels whose
/// surface row is r; row 0 is drawn transparent). A sample takes the row of its nearest voxel and
/// that row's entry at the field's value (linearly, as a Table1D), its opacity faded across the
/// label surface by labels::surfaceFade of the trilinear membership; it is shaded by the
/// surface's normal where the membership changes and by the field's gradient elsewhere.
struct TFCORE_EXPORT LabelMap {
    std::shared_ptr<const labels::LabelSurface> surface;
    TableAxis axis;
    int entries = 256;
    std::vector<Rgba> rows;
    const Rgba& at(int row, int entry) const { return rows[std::size_t(row) * std::size_t(entries) + std::size_t(entry)]; }
};

/// What a TF gives the renderers: one of the five, or a refusal with its reason.
class TFCORE_EXPORT Classification {
public:
    enum class Kind { Table1D, Table2D, CoordinateLookup, VoxelColours, LabelMap, Refused };

    Classification(Table1D table) : m_value(std::move(table)) {}
    Classification(Table2D table) : m_value(std::move(table)) {}
    Classification(CoordinateLookup lookup) : m_value(std::move(lookup)) {}
    Classification(VoxelColours colours) : m_value(std::move(colours)) {}
    Classification(LabelMap labels) : m_value(std::move(labels)) {}
    static Classification refused(const QString& reason);

    Kind kind() const;
    bool isDrawable() const { return m_value.has_value(); }
    const QString& refusal() const { return m_refusal; }
    template <class T>
    const T* as() const {
        return m_value ? std::get_if<T>(&*m_value) : nullptr;
    }
    /// "1D table", "2D table", ... for messages.
    static QString kindName(Kind kind);
    /// Checks the classification against the volume it is to be drawn over (table sizes, grids of
    /// derived fields, fields that exist); returns the problem, or an empty string.
    QString validate(const Volume& volume) const;

private:
    Classification() = default;
    std::optional<std::variant<Table1D, Table2D, CoordinateLookup, VoxelColours, LabelMap>> m_value;
    QString m_refusal;
};

/// A classification checked against the volume it is drawn over, once: `problem` is the
/// refusal, or what validate() found, or empty when it can be drawn.
struct TFCORE_EXPORT ValidatedClassification {
    Classification classification;
    QString problem;
    bool drawable() const { return problem.isEmpty() && classification.isDrawable(); }
    static ValidatedClassification of(Classification classification, const Volume& volume);
};

/// What a TF may consult while classifying: the volume and the document's derived data.
struct ClassifyContext {
    const Volume& volume;
    const DerivedData* derived = nullptr;
};

/// Bilinear lookup in a plane texture (resolution^2, p.x and p.y in [0, 1]) or a cube map (6
/// faces, any non-zero direction p), texel centres at (i + 0.5) / resolution, clamped to the edge
/// as GL_CLAMP_TO_EDGE does.
TFCORE_EXPORT Rgba lookupTexels(const std::vector<Rgba>& texels, int resolution, CoordinateLookup::Space space, const QVector3D& p);

/// Cube-map addressing as OpenGL defines it: the face of a direction and its (s, t) in [0, 1].
TFCORE_EXPORT void cubeMapAddress(const QVector3D& direction, int& face, float& s, float& t);

/// The per-voxel evaluation of a lookup (the high-quality path of map TFs, thesis 5.5): colour
/// and faded opacity at every voxel's coordinates. All cores.
TFCORE_EXPORT VoxelColours evaluatePerVoxel(const CoordinateLookup& lookup);

}  // namespace tfd
