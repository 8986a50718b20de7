#include "ReducedRead.h"
#include "MemoryCheck.h"
#include "ReaderSupport.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace tfd::io {

namespace {

// The stream's messages, at namespace scope: tr() here is the readers' ("tfd::io").
QString truncated(const QString& path) { return tr("%1: truncated: the file ends before the voxels the header promises.").arg(path); }
QString truncatedCompressed(const QString& path) {
    return tr("%1: truncated: the compressed data ends before the voxels the header promises.").arg(path);
}
QString corrupt(const QString& path, const char* why) {
    return tr("%1: the compressed data is corrupt (%2).").arg(path, QString::fromLatin1(why ? why : "zlib error"));
}
QString noInflate(const QString& path) { return tr("%1: cannot start decompression.").arg(path); }

// Bytes in order from the file's current position, raw or inflated (zlib or gzip headers).
class PayloadStream {
public:
    PayloadStream(QFile& file, QString path, bool compressed) : m_file(file), m_path(std::move(path)), m_compressed(compressed) {
        if (m_compressed && inflateInit2(&m_z, 15 + 32) != Z_OK) fail(noInflate(m_path));
        if (m_compressed) m_in.resize(std::size_t(1) << 20);
    }
    ~PayloadStream() {
        if (m_compressed) inflateEnd(&m_z);
    }
    PayloadStream(const PayloadStream&) = delete;
    PayloadStream& operator=(const PayloadStream&) = delete;

    // Past `bytes` of the stream: a seek for raw data, inflated into scratch for compressed data.
    void skip(std::uint64_t bytes) {
        if (!m_compressed) {
            if (!m_file.seek(m_file.pos() + qint64(bytes)) || m_file.pos() > m_file.size()) fail(truncated(m_path));
            return;
        }
        std::vector<char> scratch(std::size_t(1) << 20);
        while (bytes > 0) {
            const std::size_t n = std::size_t(std::min<std::uint64_t>(bytes, scratch.size()));
            read(scratch.data(), n);
            bytes -= n;
        }
    }

    void read(char* out, std::size_t bytes) {
        if (!m_compressed) {
            if (m_file.read(out, qint64(bytes)) != qint64(bytes)) fail(truncated(m_path));
            return;
        }
        m_z.next_out = reinterpret_cast<Bytef*>(out);
        m_z.avail_out = uInt(bytes);
        while (m_z.avail_out > 0) {
            if (m_z.avail_in == 0) {
                const qint64 n = m_file.read(m_in.data(), qint64(m_in.size()));
                if (n <= 0) fail(truncatedCompressed(m_path));
                m_z.next_in = reinterpret_cast<Bytef*>(m_in.data());
                m_z.avail_in = uInt(n);
            }
            const int status = inflate(&m_z, Z_NO_FLUSH);
            if (status == Z_STREAM_END && m_z.avail_out > 0) fail(truncatedCompressed(m_path));
            if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR) fail(corrupt(m_path, m_z.msg));
        }
    }

private:
    QFile& m_file;
    QString m_path;
    bool m_compressed;
    z_stream m_z{};
    std::vector<char> m_in;
};

int reducedSize(int full, int factor) { return (full + factor - 1) / factor; }

// Calls `f` with a value of the C++ type of `type`, for code written once over all of them.
template <class F>
void byType(ScalarType type, F&& f) {
    switch (type) {
        case ScalarType::UInt8: f(std::uint8_t{}); break;
        case ScalarType::Int8: f(std::int8_t{}); break;
        case ScalarType::UInt16: f(std::uint16_t{}); break;
        case ScalarType::Int16: f(std::int16_t{}); break;
        case ScalarType::UInt32: f(std::uint32_t{}); break;
        case ScalarType::Int32: f(std::int32_t{}); break;
        case ScalarType::Float32: f(float{}); break;
    }
}

template <class T>
void accumulate(const char* bytes, std::size_t count, bool swap, int factor, int width, int reducedWidth, int reducedRow, std::vector<double>& sums) {
    for (std::size_t i = 0; i < count; ++i) {
        T v;
        std::memcpy(&v, bytes + i * sizeof(T), sizeof(T));
        if (swap && sizeof(T) > 1) {
            auto* b = reinterpret_cast<unsigned char*>(&v);
            std::reverse(b, b + sizeof(T));
        }
        const int x = int(i % std::size_t(width));
        const double value = double(v);
        sums[std::size_t(reducedRow) * std::size_t(reducedWidth) + std::size_t(x / factor)] += std::isfinite(value) ? value : 0.0;
    }
}

template <class T>
void store(const std::vector<double>& sums, const std::vector<int>& counts, T* out) {
    for (std::size_t i = 0; i < sums.size(); ++i) {
        const double mean = counts[i] > 0 ? sums[i] / counts[i] : 0.0;
        if constexpr (std::is_floating_point_v<T>)
            out[i] = T(mean);
        else
            out[i] = T(std::clamp(std::round(mean), double(std::numeric_limits<T>::lowest()), double(std::numeric_limits<T>::max())));
    }
}

}  // namespace

int reductionFactor(Reduction request, const Volume::Dimensions& dims, ScalarType type, int fields) {
    if (request == 1 || fields != 1) return 1;
    if (request > 1) return std::min(request, std::max({dims[0], dims[1], dims[2]}));
    const std::size_t free = availableMemory();
    if (free == 0) return 1;
    // As checkMemory: nine tenths of what is free, for the volume and the renderers' copies.
    const auto bytes = [&](int f) {
        return double(reducedSize(dims[0], f)) * reducedSize(dims[1], f) * reducedSize(dims[2], f) * double(scalarSize(type));
    };
    const double budget = double(free) / 10.0 * 9.0;
    for (int f = 1; f <= 64; ++f)
        if (bytes(f) <= budget) return f;
    return 64;
}

Volume::Dimensions boxDimensions(const VoxelBox& box, const Volume::Dimensions& full, const QString& path) {
    Volume::Dimensions d{};
    for (int a = 0; a < 3; ++a) {
        const int lo = box[std::size_t(2 * a)], hi = box[std::size_t(2 * a + 1)];
        if (lo < 0 || hi < lo || hi >= full[std::size_t(a)])
            fail(tr("%1: the sub-volume %2..%3, %4..%5, %6..%7 does not lie inside its %8 x %9 x %10 voxels.")
                     .arg(path)
                     .arg(box[0])
                     .arg(box[1])
                     .arg(box[2])
                     .arg(box[3])
                     .arg(box[4])
                     .arg(box[5])
                     .arg(full[0])
                     .arg(full[1])
                     .arg(full[2]));
        d[std::size_t(a)] = hi - lo + 1;
    }
    return d;
}

std::shared_ptr<Volume> readReduced(QFile& file, const QString& dataPath, const Volume::Dimensions& full, ScalarType type, bool bigEndian,
                                    bool compressed, int factor, const QString& fieldName, JobControl& control, const std::optional<VoxelBox>& box) {
    const VoxelBox whole{0, full[0] - 1, 0, full[1] - 1, 0, full[2] - 1};
    const VoxelBox b = box.value_or(whole);
    const Volume::Dimensions sub = boxDimensions(b, full, dataPath);
    const Volume::Dimensions reduced{reducedSize(sub[0], factor), reducedSize(sub[1], factor), reducedSize(sub[2], factor)};
    try {
        Volume::checkedVoxelCount(reduced);
    } catch (const VolumeError& e) {
        fail(tr("%1: %2").arg(dataPath, QString::fromUtf8(e.what())));
    }
    const std::size_t size = scalarSize(type);
    checkMemory(std::size_t(reduced[0]) * reduced[1] * reduced[2] * size + std::size_t(full[0]) * full[1] * size * 2, dataPath);
    auto volume = std::make_shared<Volume>(reduced);
    ScalarField& field = volume->addField(fieldName, type);
    PayloadStream stream(file, dataPath, compressed);
    const std::size_t planeVoxels = std::size_t(reduced[0]) * std::size_t(reduced[1]);
    const std::size_t rowBytes = std::size_t(full[0]) * size;
    std::vector<char> row(rowBytes);
    std::vector<double> sums(planeVoxels);
    std::vector<int> counts(planeVoxels);
    const bool swap = bigEndian != (Q_BYTE_ORDER == Q_BIG_ENDIAN);
    // The planes before the box are passed over; those after it are never read.
    stream.skip(std::uint64_t(b[4]) * std::uint64_t(full[1]) * rowBytes);
    for (int rz = 0; rz < reduced[2]; ++rz) {
        control.throwIfCancelled();
        std::fill(sums.begin(), sums.end(), 0.0);
        std::fill(counts.begin(), counts.end(), 0);
        const int slices = std::min(factor, sub[2] - rz * factor);
        for (int s = 0; s < slices; ++s) {
            stream.skip(std::uint64_t(b[2]) * rowBytes);
            for (int y = 0; y < sub[1]; ++y) {
                stream.read(row.data(), row.size());
                const int ry = y / factor;
                byType(type, [&](auto zero) {
                    accumulate<decltype(zero)>(row.data() + std::size_t(b[0]) * size, std::size_t(sub[0]), swap, factor, sub[0], reduced[0], ry,
                                               sums);
                });
            }
            stream.skip(std::uint64_t(full[1] - 1 - b[3]) * rowBytes);
        }
        // How many voxels each block got: blocks at the far faces are partial.
        for (int ry = 0; ry < reduced[1]; ++ry)
            for (int rx = 0; rx < reduced[0]; ++rx)
                counts[std::size_t(ry) * std::size_t(reduced[0]) + std::size_t(rx)] = slices * std::min(factor, sub[1] - ry * factor) *
                                                                                      std::min(factor, sub[0] - rx * factor);
        char* plane = static_cast<char*>(field.data()) + std::size_t(rz) * planeVoxels * size;
        visitTyped(field, [&](auto* p) {
            using T = std::remove_const_t<std::remove_pointer_t<decltype(p)>>;
            store(sums, counts, reinterpret_cast<T*>(plane));
        });
        control.setProgress(double(rz + 1) / double(reduced[2]));
    }
    field.invalidateStatistics();
    return volume;
}

void describeReduction(Volume& volume, const Volume::Dimensions& full, int factor, const QString& path, const std::optional<VoxelBox>& box) {
    if (factor <= 1 && !box) return;
    const auto s = volume.spacing();
    const auto& d = volume.direction();
    auto origin = volume.origin();
    // The box's first voxel, in the file's own grid.
    if (box)
        for (int axis = 0; axis < 3; ++axis)
            for (int row = 0; row < 3; ++row)
                origin[std::size_t(row)] += d[std::size_t(row * 3 + axis)] * s[std::size_t(axis)] * (*box)[std::size_t(2 * axis)];
    if (factor > 1) {
        // The first block's centre lies (factor - 1) / 2 voxels into the grid along each axis.
        for (int axis = 0; axis < 3; ++axis)
            for (int row = 0; row < 3; ++row) origin[std::size_t(row)] += d[std::size_t(row * 3 + axis)] * s[std::size_t(axis)] * (factor - 1) / 2.0;
        volume.setSpacing({s[0] * factor, s[1] * factor, s[2] * factor});
        volume.reducedBy = factor;
        volume.fullDimensions = full;
    }
    volume.setOrigin(origin);
    if (box) {
        volume.warnings << tr("%1: the sub-volume %2..%3, %4..%5, %6..%7 of its %8 x %9 x %10 voxels, read from the file%11.")
                               .arg(path)
                               .arg((*box)[0])
                               .arg((*box)[1])
                               .arg((*box)[2])
                               .arg((*box)[3])
                               .arg((*box)[4])
                               .arg((*box)[5])
                               .arg(full[0])
                               .arg(full[1])
                               .arg(full[2])
                               .arg(factor > 1 ? tr(", every %1 x %1 x %1 block averaged").arg(factor) : tr(" at full resolution"));
        return;
    }
    volume.warnings << tr("%1 is %2 x %3 x %4 voxels, more than this machine's free memory holds (or a reduced copy was asked for): opened "
                          "as a reduced copy, every %5 x %5 x %5 block averaged (%6 x %7 x %8). Design on it; to see a part at full "
                          "resolution, draw the crop box around it and press Crop to Box: the box is read again from the file. Export "
                          "to ParaView points ParaView at the full-resolution file.")
                           .arg(path)
                           .arg(full[0])
                           .arg(full[1])
                           .arg(full[2])
                           .arg(factor)
                           .arg(volume.dimensions()[0])
                           .arg(volume.dimensions()[1])
                           .arg(volume.dimensions()[2]);
}

}  // namespace tfd::io
