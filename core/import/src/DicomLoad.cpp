// Loading one scanned series: DCMTK decodes each slice or frame (uncompressed, JPEG, JPEG-LS,
// RLE, deflate; BitsStored, HighBit and sign handled by its input stage); the rescale is applied
// here per slice or frame; uneven and tilted stacks are resampled onto the grid the scan chose.

#include "DicomHeader.h"
#include "MemoryCheck.h"
#include "tfd/Parallel.h"

#include <QFile>
#include <QFileInfo>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcpixel.h>
#include <dcmtk/dcmdata/dcpixseq.h>
#include <dcmtk/dcmdata/dcpxitem.h>
#include <dcmtk/dcmimage/diregist.h>  // colour support for DicomImage
#include <dcmtk/dcmimgle/dcmimage.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>

namespace tfd::dicom {

using namespace internal;

namespace {

template <class F>
void visitTypedMutable(ScalarType type, void* data, F&& fn) {
    switch (type) {
        case ScalarType::UInt8: fn(static_cast<std::uint8_t*>(data)); break;
        case ScalarType::Int8: fn(static_cast<std::int8_t*>(data)); break;
        case ScalarType::UInt16: fn(static_cast<std::uint16_t*>(data)); break;
        case ScalarType::Int16: fn(static_cast<std::int16_t*>(data)); break;
        case ScalarType::UInt32: fn(static_cast<std::uint32_t*>(data)); break;
        case ScalarType::Int32: fn(static_cast<std::int32_t*>(data)); break;
        case ScalarType::Float32: fn(static_cast<float*>(data)); break;
    }
}

struct LoadFailure {
    QString message;
};

// One decoded slice in double: the common form for rescale and resampling. (A 512^2 slice is
// 2 MB; only two threads' worth live at a time.)
using SliceValues = std::vector<double>;

class SliceDecoder {
public:
    explicit SliceDecoder(const Series& s) : m_series(s) {}

    // Decodes a slice into `out` (rescaled), with colour as four planes (luminance, R, G, B): its
    // tile of a mosaic, its rows put back in order when it was stored reversed.
    void decode(const Slice& slice, std::vector<SliceValues>& out) {
        const PixelFormat& f = m_series.format;
        const std::size_t count = std::size_t(f.rows) * std::size_t(f.columns);
        DicomImage& image = frameImage(slice);
        if (f.samplesPerPixel == 1) {
            const DiPixel* inter = monochromePixels(image, slice);
            out.resize(1);
            out[0].resize(count);
            visitRepresentation(inter, [&](const auto* in) { copyRescaled(slice, in, out[0].data(), slice.slope, slice.intercept); });
            return;
        }
        // Colour: DCMTK converts YBR and palette forms to RGB; ask for the stored bit depth so the
        // values come back unscaled.
        const int bits = std::clamp(f.bitsStored, 1, 32);
        const void* rgb = image.getOutputData(bits, 0, 1 /* planar */);
        if (!rgb)
            throw LoadFailure{
                tr("%1: the colour pixels cannot be decoded (%2).").arg(slice.file, QString::fromLatin1(DicomImage::getString(image.getStatus())))};
        const std::size_t planeSize = std::size_t(image.getWidth()) * std::size_t(image.getHeight());
        out.resize(4);
        for (int c = 0; c < 3; ++c) {
            out[std::size_t(c + 1)].resize(count);
            double* dst = out[std::size_t(c + 1)].data();
            if (bits <= 8)
                copyRescaled(slice, static_cast<const Uint8*>(rgb) + std::size_t(c) * planeSize, dst, 1.0, 0.0);
            else if (bits <= 16)
                copyRescaled(slice, static_cast<const Uint16*>(rgb) + std::size_t(c) * planeSize, dst, 1.0, 0.0);
            else
                copyRescaled(slice, static_cast<const Uint32*>(rgb) + std::size_t(c) * planeSize, dst, 1.0, 0.0);
        }
        out[0].resize(count);
        for (std::size_t i = 0; i < count; ++i) out[0][i] = std::round(0.299 * out[1][i] + 0.587 * out[2][i] + 0.114 * out[3][i]);  // Rec. 601 luma
    }

    // Copies the stored values of a monochrome slice, unrescaled, into `out` (of `type`, which
    // holds every stored value), and returns their minimum and maximum.
    std::pair<double, double> decodeStored(const Slice& slice, void* out, ScalarType type) {
        const DiPixel* inter = monochromePixels(frameImage(slice), slice);
        std::pair<double, double> range{0.0, 0.0};
        visitRepresentation(inter, [&](const auto* in) {
            visitTypedMutable(type, out, [&](auto* o) {
                using Out = std::remove_pointer_t<decltype(o)>;
                auto lo = std::numeric_limits<std::remove_cv_t<std::remove_pointer_t<decltype(in)>>>::max();
                auto hi = std::numeric_limits<std::remove_cv_t<std::remove_pointer_t<decltype(in)>>>::lowest();
                forEachRow(slice, [&](std::size_t dst, std::size_t src, int columns) {
                    for (int x = 0; x < columns; ++x) {
                        const auto v = in[src + std::size_t(x)];
                        lo = std::min(lo, v);
                        hi = std::max(hi, v);
                        o[dst + std::size_t(x)] = Out(
                            v);  // NOLINT(bugprone-signed-char-misuse): signed pixels into a type the range was checked to hold
                    }
                });
                range = {double(lo), double(hi)};
            });
        });
        return range;
    }

private:
    // fn(destination offset, source offset, columns) for each row of the slice: the tile's rows
    // of a mosaic's montage, in stored or reversed order.
    template <class F>
    void forEachRow(const Slice& slice, F&& fn) const {
        const PixelFormat& f = m_series.format;
        const Mosaic& m = m_series.mosaic;
        const std::size_t stride = m.active() ? std::size_t(m.montageColumns) : std::size_t(f.columns);
        const int tx = m.active() && slice.tile >= 0 ? slice.tile % m.tilesPerRow : 0,
                  ty = m.active() && slice.tile >= 0 ? slice.tile / m.tilesPerRow : 0;
        for (int y = 0; y < f.rows; ++y) {
            const int row = slice.flipRows ? f.rows - 1 - y : y;
            fn(std::size_t(y) * std::size_t(f.columns),
               (std::size_t(ty) * std::size_t(f.rows) + std::size_t(row)) * stride + std::size_t(tx) * std::size_t(f.columns), f.columns);
        }
    }

    template <class In>
    void copyRescaled(const Slice& slice, const In* in, double* out, double slope, double intercept) const {
        forEachRow(slice, [&](std::size_t dst, std::size_t src, int columns) {
            for (int x = 0; x < columns; ++x) out[dst + std::size_t(x)] = double(in[src + std::size_t(x)]) * slope + intercept;
        });
    }

    template <class F>
    static void visitRepresentation(const DiPixel* inter, F&& fn) {
        const void* data = inter->getData();
        switch (inter->getRepresentation()) {
            case EPR_Uint8: fn(static_cast<const Uint8*>(data)); break;
            case EPR_Sint8: fn(static_cast<const Sint8*>(data)); break;
            case EPR_Uint16: fn(static_cast<const Uint16*>(data)); break;
            case EPR_Sint16: fn(static_cast<const Sint16*>(data)); break;
            case EPR_Uint32: fn(static_cast<const Uint32*>(data)); break;
            case EPR_Sint32: fn(static_cast<const Sint32*>(data)); break;
        }
    }

    // One frame through DCMTK's image stage, checked against the series' size; kept while the
    // next slices are tiles of the same mosaic.
    DicomImage& frameImage(const Slice& slice) {
        if (m_image && slice.file == m_path && slice.frame == m_frame) return *m_image;
        if (slice.file != m_path) open(slice.file);
        m_image.reset();
        const PixelFormat& f = m_series.format;
        auto image = std::make_unique<DicomImage>(m_file.get(), m_file->getDataset()->getOriginalXfer(), m_flags,
                                                  static_cast<unsigned long>(slice.frame), 1);
        if (image->getStatus() != EIS_Normal)
            throw LoadFailure{
                tr("%1: the pixels cannot be decoded (%2).").arg(slice.file, QString::fromLatin1(DicomImage::getString(image->getStatus())))};
        const int width = m_series.mosaic.active() ? m_series.mosaic.montageColumns : f.columns;
        const int height = m_series.mosaic.active() ? m_series.mosaic.montageRows : f.rows;
        if (int(image->getWidth()) != width || int(image->getHeight()) != height)
            throw LoadFailure{tr("%1: the image is %2 x %3, not the %4 x %5 of its series.")
                                  .arg(slice.file)
                                  .arg(image->getWidth())
                                  .arg(image->getHeight())
                                  .arg(width)
                                  .arg(height)};
        m_image = std::move(image);
        m_frame = slice.frame;
        return *m_image;
    }

    const DiPixel* monochromePixels(const DicomImage& image, const Slice& slice) const {
        const DiPixel* inter = image.getInterData();
        if (!inter || inter->getCount() < std::size_t(image.getWidth()) * std::size_t(image.getHeight()))
            throw LoadFailure{tr("%1: frame %2 has fewer pixels than its header states (truncated?).").arg(slice.file).arg(slice.frame + 1)};
        return inter;
    }

    void open(const QString& path) {
        m_image.reset();
        m_file = std::make_unique<DcmFileFormat>();
        m_path = path;
        const OFCondition status = m_file->loadFile(OFFilename(QFile::encodeName(path).constData()), EXS_Unknown, EGL_noChange, 4096, ERM_autoDetect);
        if (status.bad()) throw LoadFailure{tr("%1: cannot be read (%2).").arg(path, QString::fromLatin1(status.text()))};
        // Uncompressed pixel data shorter than the image it must hold: a truncated file.
        const PixelFormat& f = m_series.format;
        const std::uint64_t pixelsPerImage = m_series.mosaic.active()
                                                 ? std::uint64_t(m_series.mosaic.montageColumns) * std::uint64_t(m_series.mosaic.montageRows)
                                                 : std::uint64_t(f.rows) * std::uint64_t(f.columns);
        DcmElement* pixels = nullptr;
        if (m_file->getDataset()->findAndGetElement(DCM_PixelData, pixels).good() && pixels &&
            !DcmXfer(m_file->getDataset()->getOriginalXfer()).isEncapsulated()) {
            // YBR_FULL_422 stores two samples per pixel (chroma shared by pixel pairs).
            const std::uint64_t samples = f.photometric == QLatin1String("YBR_FULL_422") ? 2u : std::uint64_t(f.samplesPerPixel);
            const auto expected = pixelsPerImage * samples * std::uint64_t(f.bitsAllocated) / 8u;
            const qint64 onDisk = QFileInfo(path).size();
            const bool deflated = m_file->getDataset()->getOriginalXfer() == EXS_DeflatedLittleEndianExplicit;
            if (std::uint64_t(pixels->getLength()) < expected || (!deflated && std::uint64_t(onDisk) < std::uint64_t(pixels->getLength())))
                throw LoadFailure{tr("%1: truncated: the pixel data holds fewer bytes than the image needs (%2 expected).").arg(path).arg(expected)};
            const OFCondition loaded = pixels->loadAllDataIntoMemory();
            if (loaded.bad()) throw LoadFailure{tr("%1: truncated or unreadable pixel data (%2).").arg(path, QString::fromLatin1(loaded.text()))};
            // Big-endian OW holding 32-bit samples: DCMTK swaps the bytes of each 16-bit word, which
            // leaves the two halves of every sample in the wrong order on this host.
            if (f.bitsAllocated == 32 && pixels->getVR() == EVR_OW && m_file->getDataset()->getOriginalXfer() == EXS_BigEndianExplicit) {
                Uint16* words = nullptr;
                if (pixels->getUint16Array(words).good() && words)
                    for (unsigned long i = 0; i + 1 < pixels->getLength() / 2; i += 2) std::swap(words[i], words[i + 1]);
            }
        }
        if (m_file->getDataset()->getOriginalXfer() == EXS_RLELossless) checkRleFragments(path);
        m_flags = CIF_IgnoreModalityTransformation;
        // Compressed frames are decoded one at a time; uncompressed pixels are already in memory.
        if (DcmXfer(m_file->getDataset()->getOriginalXfer()).isEncapsulated()) m_flags |= CIF_UsePartialAccessToPixelData;
    }

    // DCMTK's RLE decoder trusts each fragment's segment table (found by fuzzing: offsets past the
    // fragment crash it), so the table is checked first: PS3.5 Annex G, a 64-byte header with the
    // segment count (one per byte of each sample) and increasing offsets inside the fragment.
    void checkRleFragments(const QString& path) {
        DcmElement* element = nullptr;
        if (m_file->getDataset()->findAndGetElement(DCM_PixelData, element).bad() || !element) return;
        auto* pixels = dynamic_cast<DcmPixelData*>(element);
        DcmPixelSequence* sequence = nullptr;
        if (!pixels || pixels->getEncapsulatedRepresentation(EXS_RLELossless, nullptr, sequence).bad() || !sequence) return;
        const PixelFormat& f = m_series.format;
        const Uint32 segments = Uint32(f.samplesPerPixel * ((f.bitsAllocated + 7) / 8));
        auto corrupt = [&](const QString& why) { return LoadFailure{tr("%1: corrupt RLE data (%2).").arg(path, why)}; };
        for (unsigned long i = 1; i < sequence->card(); ++i) {
            DcmPixelItem* item = nullptr;
            Uint8* data = nullptr;
            if (sequence->getItem(item, i).bad() || !item || item->getUint8Array(data).bad() || !data)
                throw corrupt(tr("fragment %1 unreadable").arg(i));
            const Uint32 length = item->getLength();
            if (length < 64) throw corrupt(tr("fragment %1 is shorter than its header").arg(i));
            auto word = [&](int k) {
                return Uint32(data[4 * k]) | Uint32(data[4 * k + 1]) << 8 | Uint32(data[4 * k + 2]) << 16 | Uint32(data[4 * k + 3]) << 24;
            };
            const Uint32 count = word(0);
            if (count != segments) throw corrupt(tr("fragment %1 has %2 segments, the image needs %3").arg(i).arg(count).arg(segments));
            Uint32 previous = 63;
            for (Uint32 k = 1; k <= count; ++k) {
                const Uint32 offset = word(int(k));
                if (offset <= previous || offset >= length) throw corrupt(tr("fragment %1: segment %2 starts outside it").arg(i).arg(k));
                previous = offset;
            }
        }
    }

    const Series& m_series;
    std::unique_ptr<DcmFileFormat> m_file;
    QString m_path;
    std::unique_ptr<DicomImage> m_image;
    int m_frame = -1;
    unsigned long m_flags = CIF_IgnoreModalityTransformation;
};

template <class T>
void storeSlice(ScalarField& field, std::size_t offset, const SliceValues& values) {
    T* out = field.as<T>() + offset;
    constexpr bool integral = std::numeric_limits<T>::is_integer;
    const double lo = double(std::numeric_limits<T>::lowest()), hi = double(std::numeric_limits<T>::max());
    for (std::size_t i = 0; i < values.size(); ++i) {
        double v = values[i];
        if constexpr (integral) v = std::clamp(std::round(v), lo, hi);
        out[i] = T(v);
    }
}

void store(ScalarField& field, std::size_t offset, const SliceValues& values) {
    switch (field.type()) {
        case ScalarType::UInt8: storeSlice<std::uint8_t>(field, offset, values); break;
        case ScalarType::Int8: storeSlice<std::int8_t>(field, offset, values); break;
        case ScalarType::UInt16: storeSlice<std::uint16_t>(field, offset, values); break;
        case ScalarType::Int16: storeSlice<std::int16_t>(field, offset, values); break;
        case ScalarType::UInt32: storeSlice<std::uint32_t>(field, offset, values); break;
        case ScalarType::Int32: storeSlice<std::int32_t>(field, offset, values); break;
        case ScalarType::Float32: storeSlice<float>(field, offset, values); break;
    }
}

// Gantry tilt: shifts a slice in its plane so that it sits above the first slice's origin, into
// the grown grid (`lead` columns and rows before the input's origin). Bilinear weights sum to one,
// so a shift keeps the slice's sum; what the input does not cover takes the slice's minimum.
SliceValues shearSlice(const SliceValues& in, int columns, int rows, int outColumns, int outRows, double du, double dv, int leadColumns,
                       int leadRows) {
    SliceValues out(std::size_t(outColumns) * std::size_t(outRows));
    const double fill = *std::min_element(in.begin(), in.end());
    for (int j = 0; j < outRows; ++j)
        for (int i = 0; i < outColumns; ++i) {
            const double x = double(i - leadColumns) - du, y = double(j - leadRows) - dv;
            const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
            const double fx = x - x0, fy = y - y0;
            double sum = 0.0;
            for (int b = 0; b < 2; ++b)
                for (int a = 0; a < 2; ++a) {
                    const int xi = x0 + a, yi = y0 + b;
                    const double w = (a ? fx : 1 - fx) * (b ? fy : 1 - fy);
                    if (w <= 0) continue;
                    sum += w *
                           (xi < 0 || yi < 0 || xi >= columns || yi >= rows ? fill : in[std::size_t(yi) * std::size_t(columns) + std::size_t(xi)]);
                }
            out[std::size_t(j) * std::size_t(outColumns) + std::size_t(i)] = sum;
        }
    return out;
}

ScalarType storedTypeOf(const PixelFormat& f) {
    if (f.bitsStored <= 8) return f.isSigned ? ScalarType::Int8 : ScalarType::UInt8;
    if (f.bitsStored <= 16) return f.isSigned ? ScalarType::Int16 : ScalarType::UInt16;
    return f.isSigned ? ScalarType::Int32 : ScalarType::UInt32;
}

bool fits(ScalarType t, double lo, double hi) {
    switch (t) {
        case ScalarType::UInt8: return lo >= 0 && hi <= 255;
        case ScalarType::Int8: return lo >= -128 && hi <= 127;
        case ScalarType::UInt16: return lo >= 0 && hi <= 65535;
        case ScalarType::Int16: return lo >= -32768 && hi <= 32767;
        case ScalarType::UInt32: return lo >= 0 && hi <= 4294967295.0;
        case ScalarType::Int32: return lo >= -2147483648.0 && hi <= 2147483647.0;
        case ScalarType::Float32: return true;
    }
    return false;
}

// Applies each slice's rescale to the stored values of field `index` and settles its type from
// the real range: the stored type when it holds the result, its same-size sibling (in place),
// else 32 bits.
void rescaleInPlace(Volume& volume, int index, const std::vector<Slice>& slices, const std::vector<std::pair<double, double>>& storedRanges) {
    ScalarField& source = volume.field(index);
    const ScalarType stored = source.type();
    double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
    bool identity = true;
    for (std::size_t k = 0; k < slices.size(); ++k) {
        const Slice& slice = slices[k];
        identity = identity && slice.slope == 1.0 && slice.intercept == 0.0;
        for (double v : {storedRanges[k].first, storedRanges[k].second}) {
            const double r = v * slice.slope + slice.intercept;
            lo = std::min(lo, r), hi = std::max(hi, r);
        }
    }
    if (identity) return;
    const std::size_t size = scalarSize(stored);
    ScalarType target = ScalarType::Float32;
    for (ScalarType t : {stored, ScalarType::Int16, ScalarType::UInt16, ScalarType::Int8, ScalarType::UInt8, ScalarType::Int32, ScalarType::UInt32})
        if (scalarSize(t) == size && fits(t, lo, hi)) {
            target = t;
            break;
        }
    if (target == ScalarType::Float32)
        for (ScalarType t : {ScalarType::Int32, ScalarType::UInt32})
            if (fits(t, lo, hi)) {
                target = t;
                break;
            }
    const std::size_t sliceVoxels = volume.voxelCount() / std::max<std::size_t>(1, slices.size());
    const bool inPlace = scalarSize(target) == size;
    std::unique_ptr<ScalarField> wider = inPlace ? nullptr : std::make_unique<ScalarField>(source.name(), target, volume.voxelCount());
    ScalarField& dest = inPlace ? source : *wider;
    visitTypedMutable(stored, source.data(), [&](auto* in) {
        visitTypedMutable(target, dest.data(), [&](auto* out) {
            using Out = std::remove_pointer_t<decltype(out)>;
            tfd::detail::parallelFor(int(slices.size()), tfd::detail::threadCount(), [&](int begin, int end) {
                for (int k = begin; k < end; ++k) {
                    const double slope = slices[std::size_t(k)].slope, intercept = slices[std::size_t(k)].intercept;
                    const std::size_t at = std::size_t(k) * sliceVoxels;
                    // Reads element i before writing it: safe in place, as both types have one size.
                    for (std::size_t i = at; i < at + sliceVoxels; ++i) out[i] = Out(std::round(double(in[i]) * slope + intercept));
                }
            });
        });
    });
    if (inPlace)
        source.reinterpret(target);
    else
        volume.replaceField(index, std::move(wider));
}

QString seriesLabel(const Series& s) {
    QString label = tr("series %1").arg(s.seriesNumber);
    if (!s.seriesDescription.isEmpty()) label += QStringLiteral(" (%1)").arg(s.seriesDescription);
    return label;
}

}  // namespace

std::shared_ptr<Volume> Importer::load(const Series& s, JobControl& control, QString* error, int volumeIndex) {
    registerDecoders();
    const QString firstFile = s.slices.empty() ? QString() : s.slices.front().file;
    auto fail = [&](const QString& message) -> std::shared_ptr<Volume> {
        if (error) *error = message;
        return nullptr;
    };
    if (!s.refusal.isEmpty()) return fail(tr("%1, %2: cannot be opened: %3").arg(firstFile, seriesLabel(s), s.refusal));
    if (s.slices.empty()) return fail(tr("%1 has no images.").arg(seriesLabel(s)));
    if (volumeIndex >= s.volumeCount())
        return fail(tr("%1, %2: there is no volume %3 (it has %4).").arg(firstFile, seriesLabel(s)).arg(volumeIndex).arg(s.volumeCount()));
    const bool colour = s.format.samplesPerPixel == 3;
    // The volumes to read: one field each (a 4D series), or the one asked for.
    struct Wanted {
        QString name;
        const std::vector<Slice>* slices;
    };
    std::vector<Wanted> wanted;
    if (s.volumes.empty())
        wanted.push_back({{}, &s.slices});
    else if (volumeIndex >= 0)
        wanted.push_back({s.volumes[std::size_t(volumeIndex)].name, &s.volumes[std::size_t(volumeIndex)].slices});
    else
        for (const SeriesVolume& v : s.volumes) wanted.push_back({v.name, &v.slices});
    if (colour && wanted.size() > 1)
        return fail(tr("%1, %2: a colour series of %3 volumes; open one volume at a time.").arg(firstFile, seriesLabel(s)).arg(wanted.size()));
    try {
        const std::size_t planeCount = colour ? 4 : 1;  // colour: luminance, red, green, blue
        const std::size_t inputVoxels = std::size_t(s.format.rows) * std::size_t(s.format.columns);
        const std::size_t outputVoxels = std::size_t(s.dimensions[0]) * std::size_t(s.dimensions[1]);
        // Resampled series hold one volume's input slices as well as the output: count both.
        const std::size_t inputBytes = s.resampleEvenly ? outputVoxels * s.slices.size() * sizeof(float) * planeCount : 0;
        // Headers lie: the files must be able to hold the pixels they claim before anything is
        // allocated (compressed data cannot inflate more than about 1032:1).
        {
            std::uint64_t onDisk = 0;
            for (const QString& f : s.files()) onDisk += std::uint64_t(std::max<qint64>(QFileInfo(f).size(), 0));
            std::uint64_t images = 0;
            for (const Wanted& w : wanted) images += w.slices->size();
            // A mosaic's tiles share their montage: count the montages' pixels once.
            const std::uint64_t claimed = std::uint64_t(inputVoxels) * std::uint64_t(s.format.samplesPerPixel) *
                                          std::uint64_t(s.format.bitsAllocated) / 8u * images;
            const bool packed = s.format.transferSyntax != QLatin1String("1.2.840.10008.1.2") &&
                                s.format.transferSyntax != QLatin1String("1.2.840.10008.1.2.1") &&
                                s.format.transferSyntax != QLatin1String("1.2.840.10008.1.2.2");
            if (claimed > (packed ? onDisk * 1032u + 4096u : onDisk + 4096u) &&
                !(s.format.photometric == QLatin1String("YBR_FULL_422") && claimed <= onDisk * 3 / 2 + 4096u))
                return fail(tr("%1, %2: the headers claim %3 bytes of pixels, more than its %4 files hold (%5 bytes): truncated or lying headers.")
                                .arg(firstFile, seriesLabel(s))
                                .arg(claimed)
                                .arg(s.fileCount())
                                .arg(onDisk));
        }
        io::checkMemory(s.byteSize() / std::size_t(s.volumeCount()) * wanted.size() + inputBytes, tr("%1, %2").arg(firstFile, seriesLabel(s)));
        Volume::checkedVoxelCount(s.dimensions);
        auto volume = std::make_shared<Volume>(s.dimensions);
        QStringList names;
        if (colour)
            names = {tr("luminance"), tr("red"), tr("green"), tr("blue")};
        else if (wanted.size() == 1 && wanted.front().name.isEmpty())
            names = {s.modality.isEmpty() ? tr("intensity") : s.modality};
        else
            for (const Wanted& w : wanted) names << w.name;
        // Integer data that is not resampled is stored as read and rescaled in place afterwards,
        // into the narrowest type its real values fit: a CT whose header allows 16 signed bits
        // with intercept -1024 stays int16 when its values do, and memory stays at one volume.
        const bool storedPath = !colour && !s.resampleEvenly && s.tiltDegrees == 0 && s.outputType != ScalarType::Float32;
        const ScalarType storedType = storedTypeOf(s.format);
        for (const QString& name : names) volume->addField(name, storedPath ? storedType : s.outputType);
        volume->setSpacing(s.spacing);
        volume->setOrigin(s.origin);
        volume->setDirection(s.direction);
        volume->modality = s.modality;
        volume->frameOfReference = s.frameOfReferenceUid;
        volume->description = s.seriesDescription.isEmpty() ? tr("Series %1").arg(s.seriesNumber) : s.seriesDescription;
        if (wanted.size() == 1 && !wanted.front().name.isEmpty()) volume->description += QStringLiteral(", ") + wanted.front().name;
        volume->invertedDisplay = s.format.photometric == QLatin1String("MONOCHROME1");
        for (const WindowPreset& w : s.windows) volume->windows.push_back({w.centre, w.width, w.name});
        volume->warnings = s.warnings;

        const Volume::Vector3 rowDir{s.direction[0], s.direction[3], s.direction[6]};
        const Volume::Vector3 colDir{s.direction[1], s.direction[4], s.direction[7]};
        const Volume::Vector3 normal{s.direction[2], s.direction[5], s.direction[8]};
        const std::size_t total = wanted.size() * s.slices.size();
        std::atomic<std::size_t> done{0};
        for (std::size_t v = 0; v < wanted.size(); ++v) {
            const std::vector<Slice>& slices = *wanted[v].slices;
            const int n = int(slices.size());
            // The fields this volume fills: its own, or the four colour planes.
            auto fieldOf = [&](std::size_t plane) -> ScalarField& { return volume->field(int(colour ? plane : v)); };
            std::vector<std::pair<double, double>> storedRanges(storedPath ? slices.size() : 0);
            // Input slices go straight into the volume unless the stack is resampled along its normal.
            std::vector<std::vector<float>> resampleInput(s.resampleEvenly ? std::size_t(n) * planeCount : 0);
            std::atomic<bool> stop{false};
            QString failure;
            std::mutex failureMutex;
            tfd::detail::parallelFor(n, tfd::detail::threadCount(), [&](int begin, int end) {
                SliceDecoder decoder(s);
                std::vector<SliceValues> planes;
                for (int k = begin; k < end && !stop; ++k) {
                    try {
                        const Slice& slice = slices[std::size_t(k)];
                        if (storedPath) {
                            storedRanges[std::size_t(k)] = decoder.decodeStored(
                                slice, static_cast<char*>(fieldOf(0).data()) + std::size_t(k) * inputVoxels * scalarSize(storedType), storedType);
                        } else {
                            decoder.decode(slice, planes);
                            if (s.tiltDegrees > 0) {
                                const Volume::Vector3& p0 = slices.front().position;
                                Volume::Vector3 d{slice.position[0] - p0[0], slice.position[1] - p0[1], slice.position[2] - p0[2]};
                                const double along = d[0] * normal[0] + d[1] * normal[1] + d[2] * normal[2];
                                for (int c = 0; c < 3; ++c) d[std::size_t(c)] -= along * normal[std::size_t(c)];
                                const double du = (d[0] * rowDir[0] + d[1] * rowDir[1] + d[2] * rowDir[2]) / s.spacing[0];
                                const double dv = (d[0] * colDir[0] + d[1] * colDir[1] + d[2] * colDir[2]) / s.spacing[1];
                                for (SliceValues& plane : planes)
                                    plane = shearSlice(plane, s.format.columns, s.format.rows, s.dimensions[0], s.dimensions[1], du, dv,
                                                       s.leadColumns, s.leadRows);
                            }
                            for (std::size_t c = 0; c < planes.size(); ++c) {
                                if (s.resampleEvenly)
                                    resampleInput[std::size_t(k) * planeCount + c].assign(planes[c].begin(), planes[c].end());
                                else
                                    store(fieldOf(c), std::size_t(k) * outputVoxels, planes[c]);
                            }
                        }
                    } catch (const LoadFailure& e) {
                        std::lock_guard lock(failureMutex);
                        if (failure.isEmpty()) failure = e.message;
                        stop = true;
                    }
                    const std::size_t finished = ++done;
                    if (begin == 0) {
                        control.setProgress(0.95 * double(finished) / double(total));
                        if (control.isCancelled()) stop = true;
                    }
                }
            });
            control.throwIfCancelled();
            if (!failure.isEmpty()) return fail(failure);
            if (storedPath) rescaleInPlace(*volume, int(v), slices, storedRanges);
            if (s.resampleEvenly) {
                // Linear interpolation along the normal between the two input slices around each
                // output slice.
                const double first = slices.front().offset;
                SliceValues out(outputVoxels);
                int below = 0;
                for (int k = 0; k < s.dimensions[2]; ++k) {
                    const double at = first + double(k) * s.spacing[2];
                    while (below < n - 2 && slices[std::size_t(below + 1)].offset <= at) ++below;
                    const double o0 = slices[std::size_t(below)].offset, o1 = slices[std::size_t(below + 1)].offset;
                    const double t = std::clamp(o1 > o0 ? (at - o0) / (o1 - o0) : 0.0, 0.0, 1.0);
                    for (std::size_t c = 0; c < planeCount; ++c) {
                        const auto& a = resampleInput[std::size_t(below) * planeCount + c];
                        const auto& b = resampleInput[std::size_t(below + 1) * planeCount + c];
                        for (std::size_t i = 0; i < outputVoxels; ++i) out[i] = (1.0 - t) * a[i] + t * b[i];
                        store(fieldOf(c), std::size_t(k) * outputVoxels, out);
                    }
                }
            }
        }
        for (int c = 0; c < volume->fieldCount(); ++c) volume->field(c).invalidateStatistics();
        control.setProgress(1.0);
        return volume;
    } catch (const VolumeError& e) {
        return fail(tr("%1: %2").arg(firstFile, QString::fromUtf8(e.what())));
    } catch (const io::MemoryError& e) {
        return fail(e.message);
    } catch (const std::bad_alloc&) {
        return fail(tr("%1, %2: not enough memory to hold the volume.").arg(firstFile, seriesLabel(s)));
    }
}

}  // namespace tfd::dicom
