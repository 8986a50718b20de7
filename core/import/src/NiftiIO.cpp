// NIfTI-1 and NIfTI-2 (.nii, .nii.gz, .hdr/.img) through Debian's nifti2 library, which reads
// both versions, either byte order and gzip. Its header reader runs first and the sizes it
// claims are checked against the file (or, for gzip, against the largest size the compressed
// bytes can inflate to) before the library allocates anything.

#include "MemoryCheck.h"
#include "ReaderSupport.h"
#include "ResearchFormats.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

#include <nifti/nifti2_io.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

namespace tfd::io {

namespace {

struct NiftiDeleter {
    void operator()(nifti_image* nim) const { nifti_image_free(nim); }
};
using NiftiPtr = std::unique_ptr<nifti_image, NiftiDeleter>;

std::optional<ScalarType> scalarTypeOf(int datatype) {
    switch (datatype) {
        case DT_UINT8: return ScalarType::UInt8;
        case DT_INT8: return ScalarType::Int8;
        case DT_UINT16: return ScalarType::UInt16;
        case DT_INT16: return ScalarType::Int16;
        case DT_UINT32: return ScalarType::UInt32;
        case DT_INT32: return ScalarType::Int32;
        case DT_FLOAT32: return ScalarType::Float32;
        case DT_FLOAT64: return ScalarType::Float32;  // narrowed: renderers and TFs work in float
        default: return std::nullopt;
    }
}

int datatypeOf(ScalarType type) {
    switch (type) {
        case ScalarType::UInt8: return DT_UINT8;
        case ScalarType::Int8: return DT_INT8;
        case ScalarType::UInt16: return DT_UINT16;
        case ScalarType::Int16: return DT_INT16;
        case ScalarType::UInt32: return DT_UINT32;
        case ScalarType::Int32: return DT_INT32;
        case ScalarType::Float32: return DT_FLOAT32;
    }
    return DT_FLOAT32;
}

template <class T>
void copyScaled(const T* in, ScalarField& out, double slope, double intercept) {
    const std::size_t n = out.voxelCount();
    visitTyped(out, [&](auto* typedConst) {
        using Out = std::remove_const_t<std::remove_pointer_t<decltype(typedConst)>>;
        Out* o = out.as<Out>();
        for (std::size_t i = 0; i < n; ++i) {
            const double v = double(in[i]) * slope + intercept;
            if constexpr (std::numeric_limits<Out>::is_integer)  // saturating: the type was chosen to fit
                o[i] = Out(std::clamp(std::round(v), double(std::numeric_limits<Out>::lowest()), double(std::numeric_limits<Out>::max())));
            else
                o[i] = Out(v);
        }
    });
}

}  // namespace

std::shared_ptr<Volume> readNifti(const QString& path, JobControl& control, QString* error) {
    return guarded(path, error, [&]() -> std::shared_ptr<Volume> {
        nifti_set_debug_level(0);
        const QByteArray name = QFile::encodeName(path);
        NiftiPtr header(nifti_image_read(name.constData(), 0));
        if (!header) fail(tr("%1: not a readable NIfTI file (the header is missing, truncated or inconsistent).").arg(path));
        const nifti_image& h = *header;
        const auto type = scalarTypeOf(h.datatype);
        if (!type)
            fail(tr("%1: NIfTI data type %2 (%3) is not supported (8, 16 or 32-bit integers, float or double).")
                     .arg(path, QString::fromLatin1(nifti_datatype_string(h.datatype)))
                     .arg(h.datatype));
        if (h.dim[0] < 2 || h.dim[0] > 7)
            fail(tr("%1: a %2-dimensional NIfTI image; 3D volumes (or 4D as fields) can be opened.").arg(path).arg(h.dim[0]));
        for (int d = 5; d <= h.dim[0]; ++d)
            if (h.dim[d] > 1) fail(tr("%1: NIfTI dimension %2 has %3 entries; only 3D and 4D images can be opened.").arg(path).arg(d).arg(h.dim[d]));
        const Volume::Dimensions dims{int(std::clamp<int64_t>(h.nx, 0, std::numeric_limits<int>::max())),
                                      int(std::clamp<int64_t>(h.ny, 0, std::numeric_limits<int>::max())),
                                      int(std::clamp<int64_t>(h.dim[0] >= 3 ? h.nz : 1, 0, std::numeric_limits<int>::max()))};
        const int64_t volumes = h.dim[0] >= 4 ? std::max<int64_t>(h.nt, 1) : 1;
        if (volumes > 64) fail(tr("%1: a 4D NIfTI with %2 volumes; at most 64 can be opened as fields.").arg(path).arg(volumes));
        try {
            Volume::checkedVoxelCount(dims);
        } catch (const VolumeError& e) {
            fail(tr("%1: %2").arg(path, QString::fromUtf8(e.what())));
        }
        const std::uint64_t bytes = std::uint64_t(Volume::checkedVoxelCount(dims)) * std::uint64_t(volumes) * std::uint64_t(h.nbyper);
        // The file must be able to hold what the header claims before anything is allocated.
        const QString dataPath = QFile::decodeName(h.iname ? h.iname : name.constData());
        const std::uint64_t onDisk = std::uint64_t(std::max<qint64>(QFileInfo(dataPath).size(), 0));
        const bool gz = dataPath.endsWith(QLatin1String(".gz"), Qt::CaseInsensitive);
        const std::uint64_t offset = std::uint64_t(std::max<int64_t>(h.iname_offset, 0));
        if (!gz && onDisk < offset + bytes)
            fail(tr("%1: truncated: the header promises %2 bytes of voxels after offset %3, the file holds %4 bytes.")
                     .arg(dataPath)
                     .arg(bytes)
                     .arg(offset)
                     .arg(onDisk));
        if (gz && bytes > onDisk * 1032u + 1024u)  // deflate cannot expand more than about 1032:1
            fail(tr("%1: the header promises %2 bytes of voxels, more than its %3 compressed bytes can hold.").arg(dataPath).arg(bytes).arg(onDisk));
        checkMemory(std::size_t(bytes) * 2, path);  // the library's buffer, then ours
        control.setProgress(0.05);
        control.throwIfCancelled();
        if (nifti_image_load(header.get()) != 0 || !h.data) fail(tr("%1: the voxel data cannot be read (truncated or corrupt).").arg(dataPath));
        control.setProgress(0.7);

        auto volume = std::make_shared<Volume>(dims);
        // Scaling: applied, as the values mean slope * stored + intercept.
        double slope = h.scl_slope, intercept = h.scl_inter;
        if (!std::isfinite(slope) || slope == 0.0) slope = 1.0, intercept = 0.0;
        if (!std::isfinite(intercept)) intercept = 0.0;
        const bool scaled = slope != 1.0 || intercept != 0.0;
        const bool integral = slope == std::round(slope) && intercept == std::round(intercept);
        ScalarType outType = *type;
        if (scaled && !integral) outType = ScalarType::Float32;
        if (scaled && integral && outType != ScalarType::Float32) {
            // Integer scaling stays integer when every stored value maps into int32.
            double lo = 0, hi = 0;
            switch (*type) {
                case ScalarType::UInt8: lo = 0, hi = 255; break;
                case ScalarType::Int8: lo = -128, hi = 127; break;
                case ScalarType::UInt16: lo = 0, hi = 65535; break;
                case ScalarType::Int16: lo = -32768, hi = 32767; break;
                case ScalarType::UInt32: lo = 0, hi = 4294967295.0; break;
                default: lo = -2147483648.0, hi = 2147483647.0; break;
            }
            const double a = lo * slope + intercept, b = hi * slope + intercept;
            outType = std::min(a, b) >= -2147483648.0 && std::max(a, b) <= 2147483647.0 ? ScalarType::Int32 : ScalarType::Float32;
        }
        const std::size_t perVolume = Volume::checkedVoxelCount(dims);
        const QString base = QFileInfo(path).completeBaseName().remove(QLatin1String(".nii"));
        for (int64_t t = 0; t < volumes; ++t) {
            ScalarField& field = volume->addField(volumes > 1 ? QStringLiteral("%1[%2]").arg(base).arg(t) : base, outType);
            const auto* src = static_cast<const unsigned char*>(h.data) + std::size_t(t) * perVolume * std::size_t(h.nbyper);
            if (!scaled && h.datatype != DT_FLOAT64) {
                std::memcpy(field.data(), src, field.byteSize());
                continue;
            }
            switch (h.datatype) {
                case DT_UINT8: copyScaled(reinterpret_cast<const std::uint8_t*>(src), field, slope, intercept); break;
                case DT_INT8: copyScaled(reinterpret_cast<const std::int8_t*>(src), field, slope, intercept); break;
                case DT_UINT16: copyScaled(reinterpret_cast<const std::uint16_t*>(src), field, slope, intercept); break;
                case DT_INT16: copyScaled(reinterpret_cast<const std::int16_t*>(src), field, slope, intercept); break;
                case DT_UINT32: copyScaled(reinterpret_cast<const std::uint32_t*>(src), field, slope, intercept); break;
                case DT_INT32: copyScaled(reinterpret_cast<const std::int32_t*>(src), field, slope, intercept); break;
                case DT_FLOAT32: copyScaled(reinterpret_cast<const float*>(src), field, slope, intercept); break;
                case DT_FLOAT64: copyScaled(reinterpret_cast<const double*>(src), field, slope, intercept); break;
                default: break;
            }
            field.invalidateStatistics();
        }
        // Geometry: the sform when set, else the qform, else the voxel sizes; NIfTI's RAS becomes
        // the LPS the rest of the program uses (x and y negated).
        const nifti_dmat44& m = h.sform_code > 0 ? h.sto_xyz : h.qto_xyz;
        const bool hasTransform = h.sform_code > 0 || h.qform_code > 0;
        Volume::Vector3 spacing{std::abs(h.dx) > 0 ? std::abs(h.dx) : 1.0, std::abs(h.dy) > 0 ? std::abs(h.dy) : 1.0,
                                std::abs(h.dz) > 0 ? std::abs(h.dz) : 1.0};
        Volume::Matrix3 direction{1, 0, 0, 0, 1, 0, 0, 0, 1};
        Volume::Vector3 origin{0, 0, 0};
        if (hasTransform) {
            for (int axis = 0; axis < 3; ++axis) {
                const double len = std::sqrt(m.m[0][axis] * m.m[0][axis] + m.m[1][axis] * m.m[1][axis] + m.m[2][axis] * m.m[2][axis]);
                if (!(len > 0) || !std::isfinite(len)) continue;
                spacing[std::size_t(axis)] = len;
                for (int row = 0; row < 3; ++row) direction[std::size_t(row * 3 + axis)] = (row < 2 ? -1.0 : 1.0) * m.m[row][axis] / len;
            }
            origin = {-m.m[0][3], -m.m[1][3], m.m[2][3]};
        }
        volume->setSpacing(spacing);
        volume->setDirection(direction);
        volume->setOrigin(origin);
        volume->description = QFileInfo(path).fileName();
        if (h.datatype == DT_FLOAT64) volume->warnings << tr("double-precision data narrowed to float.");
        control.setProgress(1.0);
        return volume;
    });
}

bool writeNifti(const Volume& volume, const QString& path, QString* error) {
    nifti_set_debug_level(0);
    const int fields = volume.fieldCount();
    const ScalarType type = volume.primary().type();
    for (int i = 1; i < fields; ++i)
        if (volume.field(i).type() != type) {
            if (error)
                *error = tr("%1: NIfTI needs one data type for all fields; %2 is %3, %4 is %5.")
                             .arg(path, volume.primary().name(), scalarTypeName(type), volume.field(i).name(),
                                  scalarTypeName(volume.field(i).type()));
            return false;
        }
    const auto& d = volume.dimensions();
    const int64_t dims[8] = {fields > 1 ? 4 : 3, d[0], d[1], d[2], fields, 1, 1, 1};
    NiftiPtr nim(nifti_make_new_nim(dims, datatypeOf(type), 0));
    if (!nim) {
        if (error) *error = tr("%1: cannot make a NIfTI header.").arg(path);
        return false;
    }
    nim->nifti_type = NIFTI_FTYPE_NIFTI1_1;  // NIfTI-1: what every tool reads
    const auto& sp = volume.spacing();
    const auto& dir = volume.direction();
    const auto& o = volume.origin();
    nifti_dmat44 m{};
    for (int axis = 0; axis < 3; ++axis)
        for (int row = 0; row < 3; ++row) m.m[row][axis] = (row < 2 ? -1.0 : 1.0) * dir[std::size_t(row * 3 + axis)] * sp[std::size_t(axis)];
    m.m[0][3] = -o[0];
    m.m[1][3] = -o[1];
    m.m[2][3] = o[2];
    m.m[3][3] = 1.0;
    nim->sto_xyz = m;
    nim->sform_code = NIFTI_XFORM_SCANNER_ANAT;
    nim->qform_code = NIFTI_XFORM_SCANNER_ANAT;
    double qb, qc, qd, qx, qy, qz, dx, dy, dz, qfac;
    nifti_dmat44_to_quatern(m, &qb, &qc, &qd, &qx, &qy, &qz, &dx, &dy, &dz, &qfac);
    nim->quatern_b = qb, nim->quatern_c = qc, nim->quatern_d = qd;
    nim->qoffset_x = qx, nim->qoffset_y = qy, nim->qoffset_z = qz, nim->qfac = qfac;
    nim->qto_xyz = nifti_quatern_to_dmat44(qb, qc, qd, qx, qy, qz, dx, dy, dz, qfac);
    nim->dx = nim->pixdim[1] = sp[0];
    nim->dy = nim->pixdim[2] = sp[1];
    nim->dz = nim->pixdim[3] = sp[2];
    nim->xyz_units = NIFTI_UNITS_MM;
    nim->scl_slope = 1.0;
    nim->scl_inter = 0.0;
    std::strncpy(nim->descrip, volume.description.left(79).toUtf8().constData(), 79);
    // The fields are contiguous per field, as NIfTI's 4th dimension wants: one copy for several,
    // none for one (the library only reads the buffer; a copy was most of `convert --all`'s
    // time past the scan, issue 24).
    std::vector<char> data;
    if (fields > 1) {
        data.resize(std::size_t(nim->nvox) * std::size_t(nim->nbyper));
        for (int i = 0; i < fields; ++i)
            std::memcpy(data.data() + std::size_t(i) * volume.field(i).byteSize(), volume.field(i).data(), volume.field(i).byteSize());
    }
    const std::size_t bytes = std::size_t(nim->nvox) * std::size_t(nim->nbyper);
    const QByteArray name = QFile::encodeName(path);
    if (nifti_set_filenames(nim.get(), name.constData(), 0, 1) != 0) {
        if (error) *error = tr("%1: not a NIfTI file name (.nii or .nii.gz).").arg(path);
        return false;
    }
    nim->data = fields > 1 ? data.data() : const_cast<void*>(volume.primary().data());
    QFile::remove(path);
    nifti_image_write(nim.get());  // reports nothing: the file's presence tells
    nim->data = nullptr;           // ours, not the library's to free
    const qint64 written = QFileInfo(path).size();
    if (written <= 0 || (!path.endsWith(QLatin1String(".gz"), Qt::CaseInsensitive) && written < 352 + qint64(bytes))) {
        if (error) *error = tr("%1: cannot be written.").arg(path);
        return false;
    }
    return true;
}

}  // namespace tfd::io
