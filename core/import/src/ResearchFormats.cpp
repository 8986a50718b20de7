#include "ResearchFormats.h"
#include "MemoryCheck.h"
#include "ReaderSupport.h"
#include "ReducedRead.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

namespace tfd::io {

namespace {

void swapBytes(void* data, std::size_t count, std::size_t size) {
    auto* p = static_cast<unsigned char*>(data);
    for (std::size_t i = 0; i < count; ++i, p += size) std::reverse(p, p + size);
}

// Reads `bytes` of voxel data from `file` at its current position, raw or zlib/gzip compressed.
void readPayload(QFile& file, void* out, std::size_t bytes, bool compressed, JobControl& control, const QString& path) {
    if (!compressed) {
        const qint64 remaining = file.size() - file.pos();
        if (remaining < qint64(bytes))
            fail(tr("%1: truncated: the header promises %2 bytes of voxels, the file holds %3.").arg(path).arg(bytes).arg(remaining));
        std::size_t done = 0;
        while (done < bytes) {
            control.throwIfCancelled();
            const qint64 chunk = qint64(std::min<std::size_t>(bytes - done, std::size_t(64) << 20));
            if (file.read(static_cast<char*>(out) + done, chunk) != chunk) fail(tr("%1: read error (%2).").arg(path, file.errorString()));
            done += std::size_t(chunk);
            control.setProgress(double(done) / double(bytes));
        }
        return;
    }
    z_stream z{};
    if (inflateInit2(&z, 15 + 32) != Z_OK) fail(tr("%1: cannot start decompression.").arg(path));  // zlib or gzip
    std::vector<char> in(std::size_t(1) << 20);
    z.next_out = static_cast<Bytef*>(out);
    std::size_t produced = 0;
    int status = Z_OK;
    while (status != Z_STREAM_END && produced < bytes) {
        control.throwIfCancelled();
        if (z.avail_in == 0) {
            const qint64 n = file.read(in.data(), qint64(in.size()));
            if (n <= 0) break;
            z.next_in = reinterpret_cast<Bytef*>(in.data());
            z.avail_in = uInt(n);
        }
        const std::size_t room = std::min<std::size_t>(bytes - produced, std::size_t(1) << 30);
        z.avail_out = uInt(room);
        status = inflate(&z, Z_NO_FLUSH);
        produced = std::size_t(z.next_out - static_cast<Bytef*>(out));
        if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR) {
            inflateEnd(&z);
            fail(tr("%1: the compressed data is corrupt (%2).").arg(path, QString::fromLatin1(z.msg ? z.msg : "zlib error")));
        }
        control.setProgress(double(produced) / double(bytes));
    }
    inflateEnd(&z);
    if (produced < bytes)
        fail(tr("%1: truncated: the compressed data holds %2 of the %3 bytes the header promises.").arg(path).arg(produced).arg(bytes));
}

std::shared_ptr<Volume> makeVolume(const Volume::Dimensions& dims, ScalarType type, const QString& path) {
    try {
        Volume::checkedVoxelCount(dims);  // before any allocation: headers lie
    } catch (const VolumeError& e) {
        fail(tr("%1: %2").arg(path, QString::fromUtf8(e.what())));
    }
    auto v = std::make_shared<Volume>(dims);
    v->addField(QFileInfo(path).completeBaseName(), type);
    return v;
}

// Before any allocation: the data file must be able to hold what the header claims (compressed
// data cannot inflate more than about 1032:1), and the volume must fit in memory.
void checkClaim(QFile& data, const QString& dataPath, const Volume::Dimensions& dims, ScalarType type, int fieldCount, bool compressed, qint64 offset,
                bool wholeInMemory = true) {
    std::uint64_t voxels = 0;
    try {
        voxels = Volume::checkedVoxelCount(dims);
    } catch (const VolumeError& e) {
        fail(tr("%1: %2").arg(dataPath, QString::fromUtf8(e.what())));
    }
    const std::uint64_t bytes = voxels * scalarSize(type) * std::uint64_t(fieldCount);
    const std::uint64_t available = std::uint64_t(std::max<qint64>(data.size() - std::max<qint64>(offset, 0), 0));
    if (!compressed && bytes > available)
        fail(tr("%1: truncated: the header promises %2 bytes of voxels, the file holds %3.").arg(dataPath).arg(bytes).arg(available));
    if (compressed && bytes > available * 1032u + 1024u)
        fail(tr("%1: the header promises %2 bytes of voxels, more than %3 compressed bytes can hold.").arg(dataPath).arg(bytes).arg(available));
    if (!wholeInMemory) return;  // a reduced copy checks its own size
    try {
        checkMemory(std::size_t(bytes) * (fieldCount > 1 ? 2 : 1), dataPath);
    } catch (const MemoryError& e) {
        fail(e.message);
    }
}

// A reduced copy was asked for a volume the streaming reader cannot take.
void refuseReduction(const QString& path, const QString& what) {
    fail(tr("%1: a reduced copy streams one field of 8 to 32-bit integers or float; this volume has %2.").arg(path, what));
}

std::vector<double> numbers(const QString& text) {
    std::vector<double> out;
    static const QRegularExpression sep(QStringLiteral("[\\s,()]+"));
    for (const QString& t : text.split(sep, Qt::SkipEmptyParts)) {
        bool ok = false;
        const double v = t.toDouble(&ok);
        out.push_back(ok ? v : std::nan(""));
    }
    return out;
}

void setGeometry(Volume& v, const std::vector<double>& spacing, const std::vector<double>& origin, const std::vector<double>& direction,
                 const QString& path) {
    if (spacing.size() == 3) {
        try {
            v.setSpacing({spacing[0], spacing[1], spacing[2]});
        } catch (const VolumeError& e) {
            fail(tr("%1: %2").arg(path, QString::fromUtf8(e.what())));
        }
    }
    if (origin.size() == 3) v.setOrigin({origin[0], origin[1], origin[2]});
    if (direction.size() == 9) {
        Volume::Matrix3 m{};
        // Column i of the matrix is the direction of grid axis i.
        for (int axis = 0; axis < 3; ++axis)
            for (int row = 0; row < 3; ++row) m[std::size_t(row * 3 + axis)] = direction[std::size_t(axis * 3 + row)];
        v.setDirection(m);
    }
}

std::optional<ScalarType> nrrdType(QString t) {
    t = t.simplified().toLower();
    static const std::map<QString, ScalarType> types = {{"uchar", ScalarType::UInt8},
                                                        {"unsigned char", ScalarType::UInt8},
                                                        {"uint8", ScalarType::UInt8},
                                                        {"uint8_t", ScalarType::UInt8},
                                                        {"signed char", ScalarType::Int8},
                                                        {"int8", ScalarType::Int8},
                                                        {"int8_t", ScalarType::Int8},
                                                        {"short", ScalarType::Int16},
                                                        {"short int", ScalarType::Int16},
                                                        {"signed short", ScalarType::Int16},
                                                        {"signed short int", ScalarType::Int16},
                                                        {"int16", ScalarType::Int16},
                                                        {"int16_t", ScalarType::Int16},
                                                        {"ushort", ScalarType::UInt16},
                                                        {"unsigned short", ScalarType::UInt16},
                                                        {"unsigned short int", ScalarType::UInt16},
                                                        {"uint16", ScalarType::UInt16},
                                                        {"uint16_t", ScalarType::UInt16},
                                                        {"int", ScalarType::Int32},
                                                        {"signed int", ScalarType::Int32},
                                                        {"int32", ScalarType::Int32},
                                                        {"int32_t", ScalarType::Int32},
                                                        {"uint", ScalarType::UInt32},
                                                        {"unsigned int", ScalarType::UInt32},
                                                        {"uint32", ScalarType::UInt32},
                                                        {"uint32_t", ScalarType::UInt32},
                                                        {"float", ScalarType::Float32}};
    auto it = types.find(t);
    if (it == types.end()) return std::nullopt;
    return it->second;
}

}  // namespace

std::shared_ptr<Volume> readNrrd(const QString& path, JobControl& control, QString* error, Reduction reduce, const std::optional<VoxelBox>& box) {
    return guarded(path, error, [&]() -> std::shared_ptr<Volume> {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly)) fail(tr("%1: cannot be opened (%2).").arg(path, file.errorString()));
        const QByteArray magic = file.readLine(64).trimmed();
        if (!magic.startsWith("NRRD000")) fail(tr("%1: not a NRRD file (it does not start with \"NRRD000\").").arg(path));
        std::map<QString, QString> fields;
        for (int lines = 0;; ++lines) {
            if (lines > 10000 || file.atEnd()) fail(tr("%1: the NRRD header never ends (no blank line before the data).").arg(path));
            const QByteArray raw = file.readLine(1 << 16);
            const QString line = QString::fromUtf8(raw).trimmed();
            if (line.isEmpty()) break;
            if (line.startsWith(QLatin1Char('#'))) continue;
            const qsizetype colon = line.indexOf(QStringLiteral(":"));
            if (colon <= 0) continue;
            QString value = line.mid(colon + 1);
            if (value.startsWith(QLatin1Char('='))) continue;  // key:=value pairs carry no geometry
            fields[line.left(colon).trimmed().toLower()] = value.trimmed();
        }
        // double is read and narrowed to float (renderers and TFs work in float; the user is told).
        const QString typeName = fields["type"].simplified().toLower();
        const bool isDouble = typeName == QLatin1String("double");
        const auto type = isDouble ? std::optional<ScalarType>(ScalarType::Float32) : nrrdType(fields["type"]);
        if (!type) fail(tr("%1: NRRD type \"%2\" is not supported (8, 16 or 32-bit integers, float or double).").arg(path, fields["type"]));
        const int dimension = fields["dimension"].toInt();
        if (dimension != 3 && dimension != 4)
            fail(tr("%1: a %2-dimensional NRRD; 3D volumes (or 4D, the last axis as fields) can be opened.").arg(path, fields["dimension"]));
        const auto sizes = numbers(fields["sizes"]);
        if (int(sizes.size()) != dimension ||
            std::any_of(sizes.begin(), sizes.end(), [](double s) { return !(s >= 1) || s > 1e9 || s != std::floor(s); }))
            fail(tr("%1: NRRD \"sizes\" must be %2 positive whole numbers (\"%3\").").arg(path).arg(dimension).arg(fields["sizes"]));
        const int fieldCount = dimension == 4 ? int(sizes[3]) : 1;
        if (fieldCount > 64) fail(tr("%1: a 4D NRRD with %2 entries on its last axis; at most 64 fields can be opened.").arg(path).arg(fieldCount));
        const QString encoding = fields["encoding"].toLower();
        const bool gzip = encoding == QLatin1String("gzip") || encoding == QLatin1String("gz");
        if (!gzip && encoding != QLatin1String("raw"))
            fail(tr("%1: NRRD encoding \"%2\" is not supported (raw or gzip).").arg(path, fields["encoding"]));
        // Detached data ("data file"), relative to the header's folder.
        QFile detached;
        QFile* data = &file;
        QString dataPath = path;
        if (const QString name = fields.count("data file") ? fields["data file"] : fields["datafile"]; !name.isEmpty()) {
            if (name.contains(QLatin1Char('%')) || name.startsWith(QLatin1String("LIST")))
                fail(tr("%1: NRRD data split over several files is not supported.").arg(path));
            dataPath = QFileInfo(name).isAbsolute() ? name : QFileInfo(path).dir().filePath(name);
            detached.setFileName(dataPath);
            if (!detached.open(QIODevice::ReadOnly))
                fail(tr("%1: its data file %2 cannot be opened (%3).").arg(path, dataPath, detached.errorString()));
            data = &detached;
        }
        const long long skip = fields.count("byte skip") ? fields["byte skip"].toLongLong() : 0;
        const Volume::Dimensions nrrdDims{int(sizes[0]), int(sizes[1]), int(sizes[2])};
        const int valuesPerVoxel = fieldCount * (isDouble ? 2 : 1);
        const int factor = reductionFactor(reduce, box ? boxDimensions(*box, nrrdDims, path) : nrrdDims, *type, valuesPerVoxel);
        if ((reduce > 1 || box) && valuesPerVoxel != 1) refuseReduction(path, isDouble ? tr("double values") : tr("%1 fields").arg(fieldCount));
        const bool streamed = factor > 1 || box;
        checkClaim(*data, dataPath, nrrdDims, *type, valuesPerVoxel, gzip, (data == &file ? file.pos() : 0) + (skip > 0 ? skip : 0), !streamed);
        auto volume = !streamed ? makeVolume(nrrdDims, *type, path) : nullptr;
        // Geometry: space directions hold spacing and direction together; LPS is the default frame.
        std::vector<double> spacing = numbers(fields["spacings"]), origin = numbers(fields["space origin"]), direction;
        auto dirs = numbers(fields["space directions"]);
        if (dimension == 4 && dirs.size() == 12 && std::isnan(dirs[9])) dirs.resize(9);  // "none" for the field axis
        if (dimension == 4 && spacing.size() == 4) spacing.resize(3);
        if (dirs.size() == 9) {
            spacing.clear();
            for (int a = 0; a < 3; ++a) {
                const double nx = dirs[std::size_t(3 * a)], ny = dirs[std::size_t(3 * a + 1)], nz = dirs[std::size_t(3 * a + 2)];
                const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
                spacing.push_back(len);
                for (double c : {nx, ny, nz}) direction.push_back(len > 0 ? c / len : 0.0);
            }
        }
        const QString space = fields["space"].toLower();
        if (space.startsWith(QLatin1String("right-anterior")) || space == QLatin1String("ras")) {
            // RAS to LPS: negate x and y of every direction and of the origin.
            for (std::size_t i = 0; i < direction.size(); ++i)
                if (i % 3 != 2) direction[i] = -direction[i];
            if (origin.size() == 3) origin[0] = -origin[0], origin[1] = -origin[1];
        }
        if (streamed) {
            // Streamed (and box-filtered, or only the box): the whole volume never sits in memory.
            if (skip == -1 && !gzip)
                data->seek(data->size() - qint64(Volume::checkedVoxelCount(nrrdDims) * scalarSize(*type)));
            else if (skip > 0)
                data->seek(data->pos() + skip);
            volume = readReduced(*data, dataPath, nrrdDims, *type, fields["endian"].toLower() == QLatin1String("big"), gzip, factor,
                                 QFileInfo(path).completeBaseName(), control, box);
            setGeometry(*volume, spacing, origin, direction, path);
            describeReduction(*volume, nrrdDims, factor, path, box);
            volume->description = QFileInfo(path).fileName();
            return volume;
        }
        setGeometry(*volume, spacing, origin, direction, path);
        for (int i = 1; i < fieldCount; ++i) volume->addField(QStringLiteral("%1[%2]").arg(volume->field(0).name()).arg(i), *type);
        const std::size_t valueSize = isDouble ? sizeof(double) : scalarSize(*type);
        const std::size_t fieldBytes = volume->field(0).voxelCount() * valueSize;
        // One read for all fields: they are contiguous in the file, as in a 4D NRRD's last axis.
        std::vector<char> all;
        const bool staged = fieldCount > 1 || isDouble;
        if (staged) all.resize(fieldBytes * std::size_t(fieldCount));
        void* target = staged ? static_cast<void*>(all.data()) : volume->field(0).data();
        if (skip == -1 && !gzip)
            data->seek(data->size() - qint64(fieldBytes * std::size_t(fieldCount)));
        else if (skip > 0)
            data->seek(data->pos() + skip);
        readPayload(*data, target, fieldBytes * std::size_t(fieldCount), gzip, control, dataPath);
        const bool big = fields["endian"].toLower() == QLatin1String("big");
        if (staged && big && valueSize > 1) swapBytes(all.data(), all.size() / valueSize, valueSize);
        for (int i = 0; i < fieldCount; ++i) {
            ScalarField& f = volume->field(i);
            const char* from = all.data() + std::size_t(i) * fieldBytes;
            if (isDouble) {
                float* to = f.as<float>();
                for (std::size_t v = 0; v < f.voxelCount(); ++v) {
                    double d;
                    std::memcpy(&d, from + v * sizeof(double), sizeof(double));
                    to[v] = float(d);
                }
            } else if (staged) {
                std::memcpy(f.data(), from, fieldBytes);
            } else if (big && valueSize > 1) {
                swapBytes(f.data(), f.voxelCount(), valueSize);
            }
            f.invalidateStatistics();
        }
        if (isDouble) volume->warnings << tr("double-precision data narrowed to float.");
        volume->description = QFileInfo(path).fileName();
        return volume;
    });
}

std::shared_ptr<Volume> readMetaImage(const QString& path, JobControl& control, QString* error, Reduction reduce,
                                      const std::optional<VoxelBox>& box) {
    return guarded(path, error, [&]() -> std::shared_ptr<Volume> {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly)) fail(tr("%1: cannot be opened (%2).").arg(path, file.errorString()));
        std::map<QString, QString> fields;
        for (int lines = 0;; ++lines) {
            if (lines > 1000 || file.atEnd()) fail(tr("%1: not a MetaImage header (no ElementDataFile line).").arg(path));
            const QString line = QString::fromUtf8(file.readLine(1 << 16)).trimmed();
            const qsizetype eq = line.indexOf(QLatin1Char('='));
            if (eq <= 0) continue;
            const QString key = line.left(eq).trimmed().toLower();
            fields[key] = line.mid(eq + 1).trimmed();
            if (key == QLatin1String("elementdatafile")) break;
        }
        if (fields["ndims"].toInt() != 3) fail(tr("%1: a %2-dimensional MetaImage; only 3D volumes can be opened.").arg(path, fields["ndims"]));
        static const std::map<QString, ScalarType> types = {
            {"MET_UCHAR", ScalarType::UInt8}, {"MET_CHAR", ScalarType::Int8}, {"MET_USHORT", ScalarType::UInt16}, {"MET_SHORT", ScalarType::Int16},
            {"MET_UINT", ScalarType::UInt32}, {"MET_INT", ScalarType::Int32}, {"MET_FLOAT", ScalarType::Float32}};
        const auto t = types.find(fields["elementtype"].toUpper());
        if (t == types.end()) fail(tr("%1: MetaImage element type \"%2\" is not supported.").arg(path, fields["elementtype"]));
        if (fields.count("elementnumberofchannels") && fields["elementnumberofchannels"].toInt() != 1)
            fail(tr("%1: MetaImage with %2 channels; only scalar volumes can be opened.").arg(path, fields["elementnumberofchannels"]));
        const auto dims = numbers(fields["dimsize"]);
        if (dims.size() != 3 || std::any_of(dims.begin(), dims.end(), [](double s) { return !(s >= 1) || s > 1e9 || s != std::floor(s); }))
            fail(tr("%1: MetaImage DimSize must be three positive whole numbers (\"%2\").").arg(path, fields["dimsize"]));
        const bool compressed = fields["compresseddata"].toLower() == QLatin1String("true");
        const bool msb = fields["binarydatabyteordermsb"].toLower() == QLatin1String("true") ||
                         fields["elementbyteordermsb"].toLower() == QLatin1String("true");
        QFile detached;
        QFile* data = &file;
        QString dataPath = path;
        const QString name = fields["elementdatafile"];
        if (name.compare(QLatin1String("LOCAL"), Qt::CaseInsensitive) != 0) {
            if (name.contains(QLatin1Char('%')) || name.startsWith(QLatin1String("LIST"), Qt::CaseInsensitive))
                fail(tr("%1: MetaImage data split over several files is not supported.").arg(path));
            dataPath = QFileInfo(name).isAbsolute() ? name : QFileInfo(path).dir().filePath(name);
            detached.setFileName(dataPath);
            if (!detached.open(QIODevice::ReadOnly))
                fail(tr("%1: its data file %2 cannot be opened (%3).").arg(path, dataPath, detached.errorString()));
            data = &detached;
        }
        const Volume::Dimensions mhaDims{int(dims[0]), int(dims[1]), int(dims[2])};
        const int factor = reductionFactor(reduce, box ? boxDimensions(*box, mhaDims, path) : mhaDims, t->second, 1);
        const bool streamed = factor > 1 || box;
        checkClaim(*data, dataPath, mhaDims, t->second, 1, compressed, data == &file ? file.pos() : 0, !streamed);
        auto volume = !streamed ? makeVolume(mhaDims, t->second, path)
                                : readReduced(*data, dataPath, mhaDims, t->second, msb, compressed, factor, QFileInfo(path).completeBaseName(),
                                              control, box);
        std::vector<double> spacing = numbers(fields.count("elementspacing") ? fields["elementspacing"] : fields["elementsize"]);
        std::vector<double> origin = numbers(fields.count("offset")   ? fields["offset"]
                                             : fields.count("origin") ? fields["origin"]
                                                                      : fields["position"]);
        std::vector<double> direction = numbers(fields.count("transformmatrix") ? fields["transformmatrix"]
                                                : fields.count("orientation")   ? fields["orientation"]
                                                                                : fields["rotation"]);
        setGeometry(*volume, spacing, origin, direction, path);
        if (streamed) {
            describeReduction(*volume, mhaDims, factor, path, box);
        } else {
            ScalarField& f = volume->field(0);
            readPayload(*data, f.data(), f.byteSize(), compressed, control, dataPath);
            if (msb && scalarSize(t->second) > 1) swapBytes(f.data(), f.voxelCount(), scalarSize(t->second));
            f.invalidateStatistics();
        }
        volume->description = QFileInfo(path).fileName();
        volume->modality = fields.count("modality") && fields["modality"].contains(QLatin1String("CT")) ? QStringLiteral("CT") : QString();
        return volume;
    });
}

std::shared_ptr<Volume> readRaw(const QString& path, const RawParameters& p, JobControl& control, QString* error, Reduction reduce,
                                const std::optional<VoxelBox>& box) {
    return guarded(path, error, [&]() -> std::shared_ptr<Volume> {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly)) fail(tr("%1: cannot be opened (%2).").arg(path, file.errorString()));
        const bool gz = path.endsWith(QLatin1String(".gz"), Qt::CaseInsensitive);
        if (gz && p.headerBytes != 0) fail(tr("%1: a header inside gzip data is not supported; give a header size of 0.").arg(path));
        if (p.headerBytes < -1) fail(tr("%1: the header size must be 0 or more bytes (or -1: the voxels end the file).").arg(path));
        std::uint64_t voxels = 0;
        try {
            voxels = Volume::checkedVoxelCount(p.dimensions);
        } catch (const VolumeError& e) {
            fail(tr("%1: %2").arg(path, QString::fromUtf8(e.what())));
        }
        const std::uint64_t bytes = voxels * scalarSize(p.type);
        const qint64 offset = p.headerBytes == -1 && !gz ? file.size() - qint64(bytes) : std::max<qint64>(p.headerBytes, 0);
        if (offset < 0 || (!gz && std::uint64_t(file.size() - offset) < bytes))
            fail(tr("%1: the file holds %2 bytes, but %3 x %4 x %5 voxels of %6 after a %7-byte header need %8.")
                     .arg(path)
                     .arg(file.size())
                     .arg(p.dimensions[0])
                     .arg(p.dimensions[1])
                     .arg(p.dimensions[2])
                     .arg(scalarTypeName(p.type))
                     .arg(std::max<qint64>(offset, 0))
                     .arg(std::max<qint64>(offset, 0) + qint64(bytes)));
        const int factor = reductionFactor(reduce, box ? boxDimensions(*box, p.dimensions, path) : p.dimensions, p.type, 1);
        const bool streamed = factor > 1 || box;
        checkClaim(file, path, p.dimensions, p.type, 1, gz, offset, !streamed);
        if (!gz) file.seek(offset);
        auto volume = !streamed
                          ? makeVolume(p.dimensions, p.type, path)
                          : readReduced(file, path, p.dimensions, p.type, p.bigEndian, gz, factor, QFileInfo(path).completeBaseName(), control, box);
        try {
            volume->setSpacing(p.spacing);
        } catch (const VolumeError& e) {
            fail(tr("%1: %2").arg(path, QString::fromUtf8(e.what())));
        }
        if (streamed) {
            describeReduction(*volume, p.dimensions, factor, path, box);
        } else {
            ScalarField& f = volume->field(0);
            readPayload(file, f.data(), f.byteSize(), gz, control, path);
            if (p.bigEndian && scalarSize(p.type) > 1) swapBytes(f.data(), f.voxelCount(), scalarSize(p.type));
            f.invalidateStatistics();
        }
        volume->description = QFileInfo(path).fileName();
        return volume;
    });
}

}  // namespace tfd::io
