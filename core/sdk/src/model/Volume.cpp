#include "tfd/Volume.h"

#include "tfd/Parallel.h"

#include <QCoreApplication>
#include <QFile>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

namespace tfd {

std::size_t availableMemory() {
    bool ok = false;
    const qulonglong limit = qEnvironmentVariable("TFD_MEMORY_LIMIT_MB").toULongLong(&ok);
    if (ok && limit > 0) return std::size_t(limit) << 20;
    QFile meminfo(QStringLiteral("/proc/meminfo"));
    if (!meminfo.open(QIODevice::ReadOnly)) return 0;
    for (const QByteArray& line : meminfo.readAll().split('\n'))
        if (line.startsWith("MemAvailable:")) return std::size_t(line.mid(13).trimmed().split(' ').value(0).toULongLong()) << 10;
    return 0;
}

std::size_t scalarSize(ScalarType type) {
    switch (type) {
        case ScalarType::UInt8:
        case ScalarType::Int8: return 1;
        case ScalarType::UInt16:
        case ScalarType::Int16: return 2;
        case ScalarType::UInt32:
        case ScalarType::Int32:
        case ScalarType::Float32: return 4;
    }
    return 1;
}

QString scalarTypeName(ScalarType type) {
    switch (type) {
        case ScalarType::UInt8: return QStringLiteral("uint8");
        case ScalarType::Int8: return QStringLiteral("int8");
        case ScalarType::UInt16: return QStringLiteral("uint16");
        case ScalarType::Int16: return QStringLiteral("int16");
        case ScalarType::UInt32: return QStringLiteral("uint32");
        case ScalarType::Int32: return QStringLiteral("int32");
        case ScalarType::Float32: return QStringLiteral("float32");
    }
    return {};
}

std::optional<ScalarType> scalarTypeFromName(const QString& name) {
    for (ScalarType t :
         {ScalarType::UInt8, ScalarType::Int8, ScalarType::UInt16, ScalarType::Int16, ScalarType::UInt32, ScalarType::Int32, ScalarType::Float32}) {
        if (scalarTypeName(t) == name.toLower()) return t;
    }
    return std::nullopt;
}

namespace {

// Calls fn(index, value) for every voxel, the field's concrete type resolved once.
template <class F>
void dispatch(const ScalarField& f, F&& fn) {
    visitTyped(f, [&](const auto* p) {
        const std::size_t n = f.voxelCount();
        for (std::size_t i = 0; i < n; ++i) fn(i, static_cast<double>(p[i]));
    });
}

}  // namespace

ScalarField::ScalarField(QString name, ScalarType type, std::size_t voxelCount)
    : m_name(std::move(name)), m_type(type), m_voxelCount(voxelCount), m_bytes(voxelCount * scalarSize(type)) {}

double ScalarField::value(std::size_t i) const {
    switch (m_type) {
        case ScalarType::UInt8: return as<std::uint8_t>()[i];
        case ScalarType::Int8: return as<std::int8_t>()[i];
        case ScalarType::UInt16: return as<std::uint16_t>()[i];
        case ScalarType::Int16: return as<std::int16_t>()[i];
        case ScalarType::UInt32: return as<std::uint32_t>()[i];
        case ScalarType::Int32: return as<std::int32_t>()[i];
        case ScalarType::Float32: return double(as<float>()[i]);
    }
    return 0.0;
}

void ScalarField::invalidateStatistics() {
    std::lock_guard lock(m_cacheMutex);
    m_statsValid = false;
    m_normalised.clear();
    m_normalised.shrink_to_fit();
}

namespace {

// Minimum and maximum of the finite values of p[0, n), in the field's own type: integers need no
// finiteness test, so that loop vectorises (the DICOM scan's `info` computes every series' range,
// and a per-voxel double conversion was a seventh of its time, issue 24).
struct Extremes {
    double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
    bool nonFinite = false;
};

template <class T>
Extremes extremesOf(const T* p, std::size_t n) {
    Extremes e;
    if constexpr (std::is_integral_v<T>) {
        if (n == 0) return e;
        T lo = p[0], hi = p[0];
        for (std::size_t i = 1; i < n; ++i) {
            lo = std::min(lo, p[i]);
            hi = std::max(hi, p[i]);
        }
        e.lo = double(lo), e.hi = double(hi);
    } else {
        T lo = std::numeric_limits<T>::infinity(), hi = -lo;
        for (std::size_t i = 0; i < n; ++i) {
            const T v = p[i];
            if (!std::isfinite(v)) {
                e.nonFinite = true;
                continue;
            }
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        e.lo = double(lo), e.hi = double(hi);
    }
    return e;
}

}  // namespace

void ScalarField::computeStatistics() const {
    // Caller holds m_cacheMutex.
    if (m_statsValid) return;
    Extremes all;
    visitTyped(*this, [&](const auto* p) {
        // Slabs over the cores for large fields; each slab's extremes are merged after.
        constexpr std::size_t kSlab = std::size_t(1) << 22;
        const int slabs = int((m_voxelCount + kSlab - 1) / kSlab);
        std::vector<Extremes> parts(std::size_t(std::max(slabs, 1)));
        detail::parallelFor(slabs, slabs > 1 ? detail::threadCount() : 1, [&](int s0, int s1) {
            for (int s = s0; s < s1; ++s) {
                const std::size_t begin = std::size_t(s) * kSlab;
                parts[std::size_t(s)] = extremesOf(p + begin, std::min(kSlab, m_voxelCount - begin));
            }
        });
        for (const Extremes& e : parts) {
            all.lo = std::min(all.lo, e.lo);
            all.hi = std::max(all.hi, e.hi);
            all.nonFinite = all.nonFinite || e.nonFinite;
        }
    });
    m_range = all.lo <= all.hi ? ValueRange{all.lo, all.hi} : ValueRange{0.0, 0.0};
    m_nonFinite = all.nonFinite;
    m_statsValid = true;
}

ValueRange ScalarField::range() const {
    std::lock_guard lock(m_cacheMutex);
    computeStatistics();
    return m_range;
}

bool ScalarField::hasNonFiniteValues() const {
    std::lock_guard lock(m_cacheMutex);
    computeStatistics();
    return m_nonFinite;
}

std::vector<std::uint64_t> ScalarField::histogram(int bins, ValueRange over) const {
    std::vector<std::uint64_t> counts(std::size_t(std::max(bins, 1)), 0);
    const double span = over.span();
    if (!(span > 0.0)) {
        dispatch(*this, [&](std::size_t, double v) {
            if (v == over.min) ++counts[0];
        });
        return counts;
    }
    const double scale = double(counts.size()) / span;
    const auto last = counts.size() - 1;
    dispatch(*this, [&](std::size_t, double v) {
        if (!(v >= over.min && v <= over.max)) return;  // also rejects NaN
        const auto b = std::min(std::size_t((v - over.min) * scale), last);
        ++counts[b];
    });
    return counts;
}

const std::vector<std::uint16_t>& ScalarField::normalised16() const {
    std::lock_guard lock(m_cacheMutex);
    computeStatistics();
    if (m_normalised.size() == m_voxelCount) return m_normalised;
    m_normalised.resize(m_voxelCount);
    const double span = m_range.span();
    const double scale = span > 0.0 ? 65535.0 / span : 0.0;
    const double lo = m_range.min;
    std::uint16_t* out = m_normalised.data();
    dispatch(*this, [&](std::size_t i, double v) {
        out[i] = std::isfinite(v) ? static_cast<std::uint16_t>(std::lround(std::clamp((v - lo) * scale, 0.0, 65535.0))) : 0;
    });
    return m_normalised;
}

std::size_t ScalarField::cacheBytes() const {
    std::lock_guard lock(m_cacheMutex);
    return m_normalised.capacity() * sizeof(std::uint16_t);
}

std::size_t Volume::checkedVoxelCount(const Dimensions& dims) {
    std::uint64_t n = 1;
    for (int d : dims) {
        if (d <= 0)
            throw VolumeError(QCoreApplication::translate("tfd::Volume", "Invalid volume dimensions %1 x %2 x %3: every dimension must be positive.")
                                  .arg(dims[0])
                                  .arg(dims[1])
                                  .arg(dims[2])
                                  .toStdString());
        n *= std::uint64_t(d);
        if (n > kMaxVoxelCount)
            throw VolumeError(QCoreApplication::translate("tfd::Volume", "Volume dimensions %1 x %2 x %3 exceed the supported maximum of %4 voxels.")
                                  .arg(dims[0])
                                  .arg(dims[1])
                                  .arg(dims[2])
                                  .arg(kMaxVoxelCount)
                                  .toStdString());
    }
    return std::size_t(n);
}

Volume::Volume(Dimensions dims) : m_dims(dims), m_voxelCount(checkedVoxelCount(dims)) {}

void Volume::setSpacing(const Vector3& spacing) {
    for (double s : spacing)
        if (!(s > 0.0) || !std::isfinite(s))
            throw VolumeError(QCoreApplication::translate("tfd::Volume", "Invalid voxel spacing %1 x %2 x %3: spacing must be positive and finite.")
                                  .arg(spacing[0])
                                  .arg(spacing[1])
                                  .arg(spacing[2])
                                  .toStdString());
    m_spacing = spacing;
}

Volume::Vector3 Volume::extent() const { return {m_dims[0] * m_spacing[0], m_dims[1] * m_spacing[1], m_dims[2] * m_spacing[2]}; }

ScalarField& Volume::addField(const QString& name, ScalarType type) {
    m_fields.push_back(std::make_unique<ScalarField>(name, type, m_voxelCount));
    return *m_fields.back();
}

void ScalarField::reinterpret(ScalarType type) {
    if (scalarSize(type) != scalarSize(m_type))
        throw VolumeError(QCoreApplication::translate("tfd::Volume", "%1 cannot be read as %2: the sizes differ.")
                              .arg(scalarTypeName(m_type), scalarTypeName(type))
                              .toStdString());
    m_type = type;
    invalidateStatistics();
}

ScalarField& Volume::adoptField(std::unique_ptr<ScalarField> field) {
    if (!field || field->voxelCount() != m_voxelCount)
        throw VolumeError(QCoreApplication::translate("tfd::Volume", "A field of %1 voxels does not fit a grid of %2.")
                              .arg(field ? field->voxelCount() : 0)
                              .arg(m_voxelCount)
                              .toStdString());
    m_fields.push_back(std::move(field));
    return *m_fields.back();
}

ScalarField& Volume::replaceField(int i, std::unique_ptr<ScalarField> field) {
    if (!field || field->voxelCount() != m_voxelCount)
        throw VolumeError(QCoreApplication::translate("tfd::Volume", "A field of %1 voxels does not fit a grid of %2.")
                              .arg(field ? field->voxelCount() : 0)
                              .arg(m_voxelCount)
                              .toStdString());
    m_fields.at(std::size_t(i)) = std::move(field);
    return *m_fields[std::size_t(i)];
}

std::unique_ptr<ScalarField> Volume::takeField(int i) {
    auto field = std::move(m_fields.at(std::size_t(i)));
    m_fields.erase(m_fields.begin() + i);
    return field;
}

std::unique_ptr<Volume> cropVolume(const Volume& volume, const std::array<int, 6>& range) {
    const auto& d = volume.dimensions();
    std::array<int, 6> r{};
    for (std::size_t a = 0; a < 3; ++a) {
        const int first = std::clamp(std::min(range[2 * a], range[2 * a + 1]), 0, d[a] - 1);
        r[2 * a] = first;
        r[2 * a + 1] = std::clamp(std::max(range[2 * a], range[2 * a + 1]), first, d[a] - 1);
    }
    const Volume::Dimensions dims{r[1] - r[0] + 1, r[3] - r[2] + 1, r[5] - r[4] + 1};
    auto out = std::make_unique<Volume>(dims);
    out->setSpacing(volume.spacing());
    out->setDirection(volume.direction());
    // The first voxel kept, in the patient frame: origin + direction * (index * spacing).
    const auto& o = volume.origin();
    const auto& m = volume.direction();
    const auto& s = volume.spacing();
    Volume::Vector3 origin = o;
    for (std::size_t row = 0; row < 3; ++row)
        for (std::size_t a = 0; a < 3; ++a) origin[row] += m[row * 3 + a] * double(r[2 * a]) * s[a];
    out->setOrigin(origin);
    for (int f = 0; f < volume.fieldCount(); ++f) {
        const ScalarField& from = volume.field(f);
        ScalarField& to = out->addField(from.name(), from.type());
        const std::size_t bytes = scalarSize(from.type());
        const auto* src = static_cast<const std::uint8_t*>(from.data());
        auto* dst = static_cast<std::uint8_t*>(to.data());
        const std::size_t row = std::size_t(dims[0]) * bytes;
        // One row of x at a time: the copy runs at memory speed.
        detail::parallelFor(dims[2], detail::threadCount(), [&](int z0, int z1) {
            for (int z = z0; z < z1; ++z)
                for (int y = 0; y < dims[1]; ++y)
                    std::memcpy(dst + out->index(0, y, z) * bytes, src + volume.index(r[0], r[2] + y, r[4] + z) * bytes, row);
        });
    }
    out->description = volume.description;
    out->modality = volume.modality;
    out->frameOfReference = volume.frameOfReference;
    out->windows = volume.windows;
    out->invertedDisplay = volume.invertedDisplay;
    out->warnings = volume.warnings;
    out->warnings << QCoreApplication::translate("tfd::Volume", "Cropped to voxels %1-%2 x %3-%4 x %5-%6 of %7 x %8 x %9.")
                         .arg(r[0])
                         .arg(r[1])
                         .arg(r[2])
                         .arg(r[3])
                         .arg(r[4])
                         .arg(r[5])
                         .arg(d[0])
                         .arg(d[1])
                         .arg(d[2]);
    // A crop of a reduced copy is not the file's grid: exports write it rather than point at the file.
    out->reducedBy = 1;
    out->fullDimensions = dims;
    return out;
}

}  // namespace tfd
