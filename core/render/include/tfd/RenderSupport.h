#pragma once
#include "tfd/tfrender_export.h"
// What the GL renderers need from a volume and a TF, computed on the CPU without GL so it can be
// tested: the texture the volume is uploaded as (downsampled, with a notice, when the GPU cannot
// hold it), the coarse min/max block grid for empty-space skipping, and the lighting parameters
// the CPU reference and the shaders share.

#include "tfd/Classification.h"
#include "tfd/Volume.h"

#include <QJsonObject>
#include <QMatrix4x4>
#include <QString>
#include <QVector3D>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace tfd {

// One light of the kit (3D Slicer's Lights module, VTK's light kit): where it shines from, how
// bright and how warm. Azimuth and elevation are degrees from the view direction when the kit
// follows the camera (0, 0: from the eye; azimuth to the right, elevation up), or from the
// volume's anterior side when it is fixed to the volume. The head light always shines from the eye.
struct TFRENDER_EXPORT Light {
    bool enabled = false;
    float azimuth = 0.f;
    float elevation = 0.f;
    float intensity = 1.f;  // 0 to 2
    float warmth = 0.5f;    // 0 cool (blue-white), 0.5 white, 1 warm (yellow-white)

    // Intensity times the warmth's colour (0.5: white, (1, 1, 1) at intensity 1).
    QVector3D colour() const;
    bool operator==(const Light&) const = default;
};

enum class LightRole { Key, Fill, Back, Head };
// Default: the head light alone (what TF Designer always drew). Studio: VTK's light kit (key 0.75
// from above right, warm; fill from below left at a third, cool; back lights behind; a head light
// at a third). Flat: an even, matte light from the eye (no highlights, strong ambient).
enum class LightPreset { Default, Studio, Flat };

// Ambient occlusion and shadows from the key light (Illumination.h): each on or off, with a
// strength from 0 (no effect) to 1 (the full term).
struct TFRENDER_EXPORT IlluminationTerms {
    bool occlusion = false;
    float occlusionStrength = 0.7f;
    bool shadows = false;
    float shadowStrength = 0.7f;
    float occlusionAmount() const { return occlusion ? occlusionStrength : 0.f; }
    float shadowAmount() const { return shadows ? shadowStrength : 0.f; }
    bool any() const { return occlusionAmount() > 0.f || shadowAmount() > 0.f; }
    bool operator==(const IlluminationTerms&) const = default;
};

// Blinn-Phong with two-sided gradient normals, summed over the kit's lights: colour * (ambient +
// diffuse * sum(light colour * N.L)) + specular * sum(light colour * (N.H)^shininess).
struct TFRENDER_EXPORT Lighting {
    float ambient = 0.25f;
    float diffuse = 0.75f;
    float specular = 0.3f;
    float shininess = 32.f;
    std::array<Light, 4> lights = defaultLights();  // by LightRole
    bool followsCamera = true;                      // key, fill and back turn with the camera; else fixed to the volume
    IlluminationTerms illumination;                 // not part of a preset: kept when one is chosen

    // A light the renderers apply: unit vector towards it in the volume's frame (none for the eye).
    struct Resolved {
        QVector3D toLight;
        QVector3D colour;
        bool atEye = false;
        bool key = false;  // the key light: the one shadows come from
    };
    // The enabled lights for a camera whose rotation from the volume's frame to the view's is
    // `volumeToView` (Camera::rotationMatrix()).
    std::vector<Resolved> resolve(const QMatrix4x4& volumeToView) const;
    Light& light(LightRole role) { return lights[std::size_t(role)]; }
    const Light& light(LightRole role) const { return lights[std::size_t(role)]; }
    static std::array<Light, 4> defaultLights();
    // The preset's lights and coefficients.
    static Lighting preset(LightPreset preset);
    static QString presetName(LightPreset preset);  // "default", "studio", "flat"
    static std::optional<LightPreset> presetFromName(const QString& name);
    // Which preset this is, if any.
    std::optional<LightPreset> matchingPreset() const;

    QJsonObject toJson() const;
    static Lighting fromJson(const QJsonObject& json);
    bool operator==(const Lighting&) const = default;
};

// The primary field as the GL renderers upload it: normalised to 16 bits over the data range,
// box-filtered by an integer factor per axis when a dimension exceeds `maxDimension` or the voxel
// count exceeds `maxVoxels`. `notice` says so, for the user, when it happened.
struct TFRENDER_EXPORT TextureVolume {
    std::vector<std::uint16_t> data;
    Volume::Dimensions dims{0, 0, 0};
    std::array<int, 3> factor{1, 1, 1};
    QVector3D spacing;  // of the texture's voxels, mm
    QString notice;

    // The texture's shape alone (dims, factor, spacing, notice), with no data: a renderer that
    // uploads the source as it is when nothing is downsampled asks this first.
    static TextureVolume layout(const Volume& volume, int maxDimension, std::uint64_t maxVoxels);
    static TextureVolume make(const Volume& volume, int maxDimension, std::uint64_t maxVoxels);
    // Any 16-bit quantity over the volume's grid (a field, a table axis's derived data).
    static TextureVolume make(const Volume& volume, const std::uint16_t* source, int maxDimension, std::uint64_t maxVoxels);
    // A field, from its own values (downsampled without its normalised16() cache).
    static TextureVolume make(const Volume& volume, const ScalarField& field, int maxDimension, std::uint64_t maxVoxels);
    bool downsampled() const { return factor[0] * factor[1] * factor[2] > 1; }
    std::size_t voxelCount() const { return std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]); }
};

// How the GL renderers upload a field's own voxels, with no normalised copy: 8-bit unsigned,
// 16-bit unsigned and 16-bit signed fields go up as R8, R16 and R16_SNORM texels, which GL
// normalises on sampling; `scale` and `offset` map the sampled texel to the field's normalisation
// over its range (normalised = texel * scale + offset), so the shaders' table lookup takes them in
// its own scale and offset at no cost per sample. Other types (8-bit signed, 32-bit, float) have
// no such format and go up as normalised 16-bit words (Format::None). R16_SNORM reads the one
// value -32768 as -32767: a 1/65535 step of the range at the very bottom, inside any TF entry.
struct TFRENDER_EXPORT NativeTexels {
    enum class Format { None, UNorm8, UNorm16, SNorm16 };
    Format format = Format::None;
    float scale = 1.f, offset = 0.f;
    static NativeTexels of(const ScalarField& field);
};

// The coarse grid for empty-space skipping: the value range of every block of `blockSize`^3
// voxels, apron included (the voxel after each block, since trilinear samples in the block reach
// it), so any sample, and any slab between samples in empty blocks, stays in the union of ranges.
struct TableMapping;

class TFRENDER_EXPORT BlockRanges {
public:
    // 4 voxels: with the distance map, finer blocks cost no more per sample and let rays skip
    // closer to the tissue; against 8, frames measured the same to 5 % faster, and 2 was no
    // faster than 4.
    static constexpr int kBlockSize = 4;
    static BlockRanges compute(const std::uint16_t* data, const Volume::Dimensions& dims, int blockSize = kBlockSize);
    // The same from a field's own values, in the words of its normalisation (normalised16()), the
    // minimum rounded down and the maximum up: no normalised copy is made.
    static BlockRanges compute(const ScalarField& field, const Volume::Dimensions& dims, int blockSize = kBlockSize);

    const std::array<int, 3>& blocks() const { return m_blocks; }
    int blockSize() const { return m_blockSize; }
    std::uint16_t min(std::size_t block) const { return m_min[block]; }
    std::uint16_t max(std::size_t block) const { return m_max[block]; }
    std::size_t blockCount() const { return m_min.size(); }

    // 255 for every block where the TF has some opacity between the block's minimum and maximum,
    // 0 elsewhere. `tableScale`/`tableOffset` map a normalised sample (0..1) to a table coordinate,
    // as the shaders do.
    std::vector<std::uint8_t> occupancy(const std::vector<Rgba>& table, float tableScale, float tableOffset) const;
    // The same for a 2D table (width x height, row-major): `second` holds the block ranges of the
    // table's second quantity on the same grid; `first` and `other` map normalised samples to
    // table entries along each axis.
    std::vector<std::uint8_t> occupancy2D(const BlockRanges& second, const std::vector<Rgba>& table, int width, int height, const TableMapping& first,
                                          const TableMapping& other) const;
    // What the ray caster skips by: for every block, the chessboard distance in blocks to the
    // nearest block that `occupied` (as occupancy() makes it) marks, 0 for occupied blocks, capped
    // at 255 (also where nothing is occupied). A sample in a block at distance d can move d - 1
    // blocks along every axis, plus its way to its own block's faces, and stay in empty blocks.
    std::vector<std::uint8_t> distanceToOccupied(const std::vector<std::uint8_t>& occupied) const;

private:
    // The grid of blocks over `dims`, every range empty (minimum above maximum).
    static BlockRanges shaped(const Volume::Dimensions& dims, int blockSize);
    std::array<int, 3> m_blocks{0, 0, 0};
    int m_blockSize = kBlockSize;
    std::vector<std::uint16_t> m_min, m_max;
};

// Unit gradient directions of a 16-bit volume by central differences (one-sided at the faces),
// per millimetre of `spacing`, encoded as RGBA8: rgb = n * 0.5 + 0.5, a = 255 where the gradient
// is not zero. The GL shading's precomputed normals: one texture fetch instead of six.
TFRENDER_EXPORT std::vector<std::uint8_t> gradientNormals(const std::uint16_t* data, const Volume::Dimensions& dims, const QVector3D& spacing);
// The same from a field's own values (the directions of its normalisation's gradient).
TFRENDER_EXPORT std::vector<std::uint8_t> gradientNormals(const ScalarField& field, const Volume::Dimensions& dims, const QVector3D& spacing);
// Only slices [z0, z1) of either (the differences still read the slices beside them): a renderer
// uploads the normal texture slab by slab, with no whole-volume staging copy.
TFRENDER_EXPORT std::vector<std::uint8_t> gradientNormals(const std::uint16_t* data, const Volume::Dimensions& dims, const QVector3D& spacing, int z0,
                                                          int z1);
TFRENDER_EXPORT std::vector<std::uint8_t> gradientNormals(const ScalarField& field, const Volume::Dimensions& dims, const QVector3D& spacing, int z0,
                                                          int z1);

// The table mapping both renderers use: normalised sample (0..1) over `dataRange` -> coordinate
// in a table of `entries` entries over `tableRange` (entry centres at integers).
struct TFRENDER_EXPORT TableMapping {
    float scale = 1.f, offset = 0.f;
    static TableMapping of(const ValueRange& tableRange, int entries, const ValueRange& dataRange);
};

// A table axis's per-voxel quantity as the renderers sample it: 16 bits normalised over `range`
// (a field's normalised16(), a UInt16 derived field's words, or a float derived field quantised
// over its range).
struct TFRENDER_EXPORT AxisTexture {
    const std::uint16_t* data = nullptr;
    ValueRange range;
    std::vector<std::uint16_t> owned;  // when the quantity had to be converted; `data` points into it
    static AxisTexture of(const Volume& volume, const TableAxis& axis);
    AxisTexture() = default;
    AxisTexture(AxisTexture&&) = default;  // the vector's buffer moves with it, so `data` stays valid
    AxisTexture(const AxisTexture&) = delete;
    AxisTexture& operator=(const AxisTexture&) = delete;
};

}  // namespace tfd
