#pragma once
// Voxel storage for one or several co-registered scalar fields on a regular grid, with the
// geometry (spacing, origin, direction) that rendering and export need.

#include "tfd/tfcore_export.h"

#include <QString>
#include <QStringList>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

namespace tfd {

enum class ScalarType { UInt8, Int8, UInt16, Int16, UInt32, Int32, Float32 };

// Bytes the system can give now: MemAvailable from /proc/meminfo, or TFD_MEMORY_LIMIT_MB when set
// (tests, and users who want a stricter cap); 0 when unknown. What readers check a volume
// against, and what derived copies and textures are budgeted by.
TFCORE_EXPORT std::size_t availableMemory();

TFCORE_EXPORT std::size_t scalarSize(ScalarType type);
TFCORE_EXPORT QString scalarTypeName(ScalarType type);  // "uint8", "int16", "float32", ...
TFCORE_EXPORT std::optional<ScalarType> scalarTypeFromName(const QString& name);

struct ValueRange {
    double min = 0.0;
    double max = 1.0;
    double span() const { return max - min; }
    bool operator==(const ValueRange&) const = default;
};

// Raised for requests that cannot describe a real volume (zero or absurd dimensions, size
// overflow, a field on the wrong grid). The message is meant for the user.
class TFCORE_EXPORT VolumeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// One scalar field: a typed, contiguous block of voxels (x fastest, then y, then z).
class TFCORE_EXPORT ScalarField {
public:
    ScalarField(QString name, ScalarType type, std::size_t voxelCount);

    const QString& name() const { return m_name; }
    ScalarType type() const { return m_type; }
    std::size_t voxelCount() const { return m_voxelCount; }
    std::size_t byteSize() const { return m_bytes.size(); }
    void* data() {
        invalidateStatistics();
        return m_bytes.data();
    }
    const void* data() const { return m_bytes.data(); }
    template <class T>
    T* as() {
        invalidateStatistics();
        return reinterpret_cast<T*>(m_bytes.data());
    }
    template <class T>
    const T* as() const {
        return reinterpret_cast<const T*>(m_bytes.data());
    }

    // Changes how the bytes are read, for in-place conversions between types of one size (a
    // reader rescaling uint16 storage into int16 values); throws VolumeError for another size.
    void reinterpret(ScalarType type);

    double value(std::size_t index) const;

    // Minimum and maximum of the finite values (NaN and infinities are ignored); {0, 0} when
    // there is none. Computed once and cached until the data is written through data()/as().
    ValueRange range() const;
    bool hasNonFiniteValues() const;

    // Voxel counts in `bins` equal bins over `over`; values outside it are not counted.
    std::vector<std::uint64_t> histogram(int bins, ValueRange over) const;

    // The field mapped linearly from range() to [0, 65535] (non-finite values to 0): the form the
    // renderers upload and sample. Cached like range().
    const std::vector<std::uint16_t>& normalised16() const;
    // Bytes the caches hold (normalised16()), for the memory account: 0 until something asks.
    std::size_t cacheBytes() const;

    void invalidateStatistics();

private:
    void computeStatistics() const;

    QString m_name;
    ScalarType m_type;
    std::size_t m_voxelCount;
    std::vector<std::byte> m_bytes;

    mutable std::mutex m_cacheMutex;
    mutable bool m_statsValid = false;
    mutable ValueRange m_range{0.0, 0.0};
    mutable bool m_nonFinite = false;
    mutable std::vector<std::uint16_t> m_normalised;
};

// Calls fn(const T* data) with the field's voxels at their real type, resolved once: the way to
// write a fast loop over any field.
template <class F>
void visitTyped(const ScalarField& field, F&& fn) {
    switch (field.type()) {
        case ScalarType::UInt8: fn(field.as<std::uint8_t>()); break;
        case ScalarType::Int8: fn(field.as<std::int8_t>()); break;
        case ScalarType::UInt16: fn(field.as<std::uint16_t>()); break;
        case ScalarType::Int16: fn(field.as<std::int16_t>()); break;
        case ScalarType::UInt32: fn(field.as<std::uint32_t>()); break;
        case ScalarType::Int32: fn(field.as<std::int32_t>()); break;
        case ScalarType::Float32: fn(field.as<float>()); break;
    }
}

class TFCORE_EXPORT Volume {
public:
    using Dimensions = std::array<int, 3>;
    using Vector3 = std::array<double, 3>;
    using Matrix3 = std::array<double, 9>;  // row-major; column i is the direction of grid axis i

    // Largest voxel count we accept (2^34 voxels, 16 GiB of 8-bit data): larger requests are
    // lying headers far more often than real data.
    static constexpr std::uint64_t kMaxVoxelCount = std::uint64_t(1) << 34;

    // Throws VolumeError for non-positive dimensions or a voxel count above kMaxVoxelCount.
    static std::size_t checkedVoxelCount(const Dimensions& dims);

    explicit Volume(Dimensions dims);

    const Dimensions& dimensions() const { return m_dims; }
    std::size_t voxelCount() const { return m_voxelCount; }
    std::size_t index(int x, int y, int z) const {
        return std::size_t(x) + std::size_t(m_dims[0]) * (std::size_t(y) + std::size_t(m_dims[1]) * std::size_t(z));
    }

    const Vector3& spacing() const { return m_spacing; }
    void setSpacing(const Vector3& spacing);  // throws VolumeError for non-positive spacing
    const Vector3& origin() const { return m_origin; }
    void setOrigin(const Vector3& origin) { m_origin = origin; }
    const Matrix3& direction() const { return m_direction; }
    void setDirection(const Matrix3& direction) { m_direction = direction; }
    // Physical size of the grid (dims * spacing), in millimetres where the data says so.
    Vector3 extent() const;

    // Adds a field allocated on this grid and returns it for filling.
    ScalarField& addField(const QString& name, ScalarType type);
    // Moves a field between volumes on the same grid (multi-file volumes); adoptField throws
    // VolumeError for a field of another voxel count.
    ScalarField& adoptField(std::unique_ptr<ScalarField> field);
    std::unique_ptr<ScalarField> takeField(int i);
    // Puts `field` in place of field i (a reader that retyped it); throws VolumeError as adoptField.
    ScalarField& replaceField(int i, std::unique_ptr<ScalarField> field);
    int fieldCount() const { return int(m_fields.size()); }
    const ScalarField& field(int i) const { return *m_fields.at(std::size_t(i)); }
    ScalarField& field(int i) { return *m_fields.at(std::size_t(i)); }
    const ScalarField& primary() const { return field(0); }

    // Free-text facts for the user (source, modality, description).
    QString description;
    QString modality;
    // DICOM's FrameOfReferenceUID: the patient coordinate system the geometry is in. A DICOM
    // segmentation must name the same one to be placed over this image; empty when the file
    // format has none (NRRD, NIfTI, ...), where no check is possible.
    QString frameOfReference;

    // Display facts the data carries (DICOM): window presets, MONOCHROME1 (low values are white:
    // grey-level views invert, the data stays as stored), and what the reader had to do or could
    // not do (resampling, left-out images), for the user to read.
    struct DisplayWindow {
        double centre = 0.0;
        double width = 1.0;
        QString name;
    };
    std::vector<DisplayWindow> windows;
    bool invertedDisplay = false;
    QStringList warnings;
    // A reduced copy of a volume too large to open whole (each reducedBy^3 block averaged while
    // streaming the file): the file's own dimensions, for exports that point at the original.
    int reducedBy = 1;
    Dimensions fullDimensions{0, 0, 0};

private:
    Dimensions m_dims;
    std::size_t m_voxelCount;
    Vector3 m_spacing{1.0, 1.0, 1.0};
    Vector3 m_origin{0.0, 0.0, 0.0};
    Matrix3 m_direction{1, 0, 0, 0, 1, 0, 0, 0, 1};
    std::vector<std::unique_ptr<ScalarField>> m_fields;
};

// The voxels x0..x1, y0..y1, z0..z1 (range = {x0, x1, y0, y1, z0, z1}, inclusive, clamped to the
// grid) of every field, on the same spacing and direction, the origin moved to the first voxel
// kept; the display facts stay, with a warning saying what was kept. "Crop to box".
TFCORE_EXPORT std::unique_ptr<Volume> cropVolume(const Volume& volume, const std::array<int, 6>& range);

}  // namespace tfd
