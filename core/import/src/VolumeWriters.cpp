// NRRD and MetaImage writers: the few header lines are written here (the readers' counterparts);
// zlib compresses. Geometry is written in full (LPS space directions, origin), so other tools
// (teem's unu, ITK, 3D Slicer) place the volume where we do.

#include "ResearchFormats.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSaveFile>

#include <zlib.h>

#include <memory>

namespace tfd::io {

namespace {

QString tr(const char* s) { return QCoreApplication::translate("tfd::io", s); }

QByteArray number(double v) { return QByteArray::number(v, 'g', 17); }

const char* nrrdTypeName(ScalarType t) {
    switch (t) {
        case ScalarType::UInt8: return "uint8";
        case ScalarType::Int8: return "int8";
        case ScalarType::UInt16: return "uint16";
        case ScalarType::Int16: return "int16";
        case ScalarType::UInt32: return "uint32";
        case ScalarType::Int32: return "int32";
        case ScalarType::Float32: return "float";
    }
    return "float";
}

const char* metaTypeName(ScalarType t) {
    switch (t) {
        case ScalarType::UInt8: return "MET_UCHAR";
        case ScalarType::Int8: return "MET_CHAR";
        case ScalarType::UInt16: return "MET_USHORT";
        case ScalarType::Int16: return "MET_SHORT";
        case ScalarType::UInt32: return "MET_UINT";
        case ScalarType::Int32: return "MET_INT";
        case ScalarType::Float32: return "MET_FLOAT";
    }
    return "MET_FLOAT";
}

enum class Packing { Raw, Zlib, Gzip };  // NRRD's "gzip" is gzip; MetaImage's compression is zlib

// Writes the fields' voxels (contiguous, field after field) to `out`.
bool writeVoxels(QIODevice& out, const Volume& volume, int fields, Packing packing) {
    if (packing == Packing::Raw) {
        for (int i = 0; i < fields; ++i) {
            const auto& f = volume.field(i);
            if (out.write(static_cast<const char*>(f.data()), qint64(f.byteSize())) != qint64(f.byteSize())) return false;
        }
        return true;
    }
    z_stream z{};
    // Level 1: a CT compresses nearly as well as at level 6 in a third of the time.
    if (deflateInit2(&z, 1, Z_DEFLATED, packing == Packing::Gzip ? 15 + 16 : 15, 8, Z_DEFAULT_STRATEGY) != Z_OK) return false;
    std::vector<char> buffer(std::size_t(1) << 20);
    bool ok = true;
    for (int i = 0; i < fields && ok; ++i) {
        const auto& f = volume.field(i);
        const auto* in = static_cast<const unsigned char*>(f.data());
        std::size_t left = f.byteSize();
        while (ok) {
            const std::size_t chunk = std::min<std::size_t>(left, std::size_t(1) << 30);
            z.next_in = const_cast<Bytef*>(in);
            z.avail_in = uInt(chunk);
            in += chunk;
            left -= chunk;
            const int flush = left == 0 && i == fields - 1 ? Z_FINISH : Z_NO_FLUSH;
            int status = Z_OK;
            do {
                z.next_out = reinterpret_cast<Bytef*>(buffer.data());
                z.avail_out = uInt(buffer.size());
                status = deflate(&z, flush);
                const qint64 produced = qint64(buffer.size() - z.avail_out);
                if (produced > 0 && out.write(buffer.data(), produced) != produced) ok = false;
            } while (ok && z.avail_out == 0);
            if (left == 0) break;
            (void)status;
        }
    }
    deflateEnd(&z);
    return ok;
}

bool finish(QSaveFile& file, const QString& path, QString* error) {
    if (!file.commit()) {
        if (error) *error = tr("%1: cannot be written (%2).").arg(path, file.errorString());
        return false;
    }
    return true;
}

bool openForWriting(QSaveFile& file, const QString& path, QString* error) {
    if (file.open(QIODevice::WriteOnly)) return true;
    if (error) *error = tr("%1: cannot be written (%2).").arg(path, file.errorString());
    return false;
}

bool sameTypes(const Volume& v, const QString& path, QString* error) {
    for (int i = 1; i < v.fieldCount(); ++i)
        if (v.field(i).type() != v.primary().type()) {
            if (error) *error = tr("%1: the fields have different data types; write them one by one.").arg(path);
            return false;
        }
    return true;
}

// Writes `header` to `path` and the voxels after it, or into `dataName` beside it when that is
// given (a detached header: .nhdr, .mhd). Each file is committed whole or not at all.
bool writeFiles(const QString& path, const QByteArray& header, const QString& dataName, const Volume& volume, int fields, Packing packing,
                QString* error) {
    QSaveFile headerFile(path);
    if (!openForWriting(headerFile, path, error)) return false;
    headerFile.write(header);
    QSaveFile* voxelFile = &headerFile;
    QString voxelPath = path;
    std::unique_ptr<QSaveFile> dataFile;
    if (!dataName.isEmpty()) {
        voxelPath = QFileInfo(path).dir().filePath(dataName);
        dataFile = std::make_unique<QSaveFile>(voxelPath);
        if (!openForWriting(*dataFile, voxelPath, error)) return false;
        voxelFile = dataFile.get();
    }
    if (!writeVoxels(*voxelFile, volume, fields, packing)) {
        if (error) *error = tr("%1: cannot be written (%2).").arg(voxelPath, voxelFile->errorString());
        return false;
    }
    if (dataFile && !finish(*dataFile, voxelPath, error)) return false;
    return finish(headerFile, path, error);
}

}  // namespace

bool writeNrrd(const Volume& volume, const QString& path, QString* error) {
    if (!sameTypes(volume, path, error)) return false;
    const bool detached = path.endsWith(QLatin1String(".nhdr"), Qt::CaseInsensitive);
    const int fields = volume.fieldCount();
    const auto& d = volume.dimensions();
    const auto& sp = volume.spacing();
    const auto& m = volume.direction();
    const auto& o = volume.origin();
    QByteArray h = "NRRD0005\n# written by TF Designer\n";
    h += QByteArray("type: ") + nrrdTypeName(volume.primary().type()) + "\n";
    h += "dimension: " + QByteArray::number(fields > 1 ? 4 : 3) + "\n";
    h += "space: left-posterior-superior\n";
    h += "sizes: " + QByteArray::number(d[0]) + " " + QByteArray::number(d[1]) + " " + QByteArray::number(d[2]);
    if (fields > 1) h += " " + QByteArray::number(fields);
    h += "\nspace directions:";
    for (int a = 0; a < 3; ++a)
        h += " (" + number(m[std::size_t(a)] * sp[std::size_t(a)]) + "," + number(m[std::size_t(3 + a)] * sp[std::size_t(a)]) + "," +
             number(m[std::size_t(6 + a)] * sp[std::size_t(a)]) + ")";
    if (fields > 1) h += " none";
    h += "\nkinds: domain domain domain";
    if (fields > 1) h += " list";
    h += "\nendian: little\nencoding: gzip\n";
    h += "space origin: (" + number(o[0]) + "," + number(o[1]) + "," + number(o[2]) + ")\n";
    const QString dataName = QFileInfo(path).completeBaseName() + QStringLiteral(".raw.gz");
    if (detached) h += "data file: " + QFile::encodeName(dataName) + "\n";
    h += "\n";
    return writeFiles(path, h, detached ? dataName : QString(), volume, fields, Packing::Gzip, error);
}

bool writeMetaImage(const Volume& volume, const QString& path, QString* error) {
    const bool detached = path.endsWith(QLatin1String(".mhd"), Qt::CaseInsensitive);
    const auto& d = volume.dimensions();
    const auto& sp = volume.spacing();
    const auto& m = volume.direction();
    const auto& o = volume.origin();
    const int channels = volume.fieldCount();
    if (channels > 1) {
        if (error) *error = tr("%1: MetaImage holds one field here; write a .nrrd or .nii.gz for all %2 fields.").arg(path).arg(channels);
        return false;
    }
    QByteArray h = "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n";
    h += "CompressedData = " + QByteArray(detached ? "False" : "True") + "\n";
    h += "TransformMatrix =";
    for (int a = 0; a < 3; ++a)
        for (int row = 0; row < 3; ++row) h += " " + number(m[std::size_t(row * 3 + a)]);  // column by column, as MetaIO stores it
    h += "\nOffset = " + number(o[0]) + " " + number(o[1]) + " " + number(o[2]) + "\n";
    h += "AnatomicalOrientation = RAI\n";
    h += "ElementSpacing = " + number(sp[0]) + " " + number(sp[1]) + " " + number(sp[2]) + "\n";
    h += "DimSize = " + QByteArray::number(d[0]) + " " + QByteArray::number(d[1]) + " " + QByteArray::number(d[2]) + "\n";
    h += QByteArray("ElementType = ") + metaTypeName(volume.primary().type()) + "\n";
    const QString dataName = QFileInfo(path).completeBaseName() + QStringLiteral(".raw");
    h += "ElementDataFile = " + (detached ? QFile::encodeName(dataName) : QByteArray("LOCAL")) + "\n";
    if (detached) return writeFiles(path, h, dataName, volume, 1, Packing::Raw, error);
    // MetaIO's CompressedData is zlib inside the header file, and its readers (ITK, VTK) need the
    // compressed size in the header: compress first, then write both.
    QBuffer packed;
    packed.open(QIODevice::WriteOnly);
    if (!writeVoxels(packed, volume, 1, Packing::Zlib)) {
        if (error) *error = tr("%1: the voxels cannot be compressed.").arg(path);
        return false;
    }
    h.replace("ElementDataFile = LOCAL\n", "CompressedDataSize = " + QByteArray::number(packed.size()) + "\nElementDataFile = LOCAL\n");
    QSaveFile file(path);
    if (!openForWriting(file, path, error)) return false;
    file.write(h);
    if (file.write(packed.data()) != packed.size()) {
        if (error) *error = tr("%1: cannot be written (%2).").arg(path, file.errorString());
        return false;
    }
    return finish(file, path, error);
}

}  // namespace tfd::io
