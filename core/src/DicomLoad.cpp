// Loading one scanned series: DCMTK decodes each slice or frame (uncompressed, JPEG, JPEG-LS,
// RLE, deflate; BitsStored, HighBit and sign handled by its input stage); the rescale is applied
// here per slice or frame; uneven and tilted stacks are resampled onto the grid the scan chose.

#include "DicomHeader.h"
#include "MemoryCheck.h"
#include "Parallel.h"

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

template <class T>
void appendRaw(const void* data, std::size_t count, SliceValues& out, double slope, double intercept) {
    const T* p = static_cast<const T*>(data);
    for (std::size_t i = 0; i < count; ++i) out[i] = double(p[i]) * slope + intercept;
}

class SliceDecoder {
public:
    explicit SliceDecoder(const Series& s) : m_series(s) {}

    // Decodes slice `index` into `out` (rescaled), with colour as four planes (luminance, R, G, B).
    void decode(const Slice& slice, std::vector<SliceValues>& out) {
        const PixelFormat& f = m_series.format;
        const std::size_t count = std::size_t(f.rows) * std::size_t(f.columns);
        const auto decoded = decodeFrame(slice);
        DicomImage& image = *decoded;
        if (f.samplesPerPixel == 1) {
            const DiPixel* inter = monochromePixels(image, slice);
            out.resize(1);
            out[0].resize(count);
            const void* data = inter->getData();
            switch (inter->getRepresentation()) {
            case EPR_Uint8: appendRaw<Uint8>(data, count, out[0], slice.slope, slice.intercept); break;
            case EPR_Sint8: appendRaw<Sint8>(data, count, out[0], slice.slope, slice.intercept); break;
            case EPR_Uint16: appendRaw<Uint16>(data, count, out[0], slice.slope, slice.intercept); break;
            case EPR_Sint16: appendRaw<Sint16>(data, count, out[0], slice.slope, slice.intercept); break;
            case EPR_Uint32: appendRaw<Uint32>(data, count, out[0], slice.slope, slice.intercept); break;
            case EPR_Sint32: appendRaw<Sint32>(data, count, out[0], slice.slope, slice.intercept); break;
            }
            return;
        }
        // Colour: DCMTK converts YBR and palette forms to RGB; ask for the stored bit depth so the
        // values come back unscaled.
        const int bits = std::clamp(f.bitsStored, 1, 32);
        const void* rgb = image.getOutputData(bits, 0, 1 /* planar */);
        if (!rgb) throw LoadFailure{tr("%1: the colour pixels cannot be decoded (%2).").arg(slice.file, QString::fromLatin1(DicomImage::getString(image.getStatus())))};
        out.resize(4);
        for (int c = 0; c < 3; ++c) {
            out[std::size_t(c + 1)].resize(count);
            if (bits <= 8) appendRaw<Uint8>(static_cast<const Uint8*>(rgb) + std::size_t(c) * count, count, out[std::size_t(c + 1)], 1.0, 0.0);
            else if (bits <= 16) appendRaw<Uint16>(static_cast<const Uint16*>(rgb) + std::size_t(c) * count, count, out[std::size_t(c + 1)], 1.0, 0.0);
            else appendRaw<Uint32>(static_cast<const Uint32*>(rgb) + std::size_t(c) * count, count, out[std::size_t(c + 1)], 1.0, 0.0);
        }
        out[0].resize(count);
        for (std::size_t i = 0; i < count; ++i) out[0][i] = std::round(0.299 * out[1][i] + 0.587 * out[2][i] + 0.114 * out[3][i]);  // Rec. 601 luma
    }

    // Copies the stored values of a monochrome slice, unrescaled, into `out` (of `type`, which
    // holds every stored value), and returns their minimum and maximum.
    std::pair<double, double> decodeStored(const Slice& slice, void* out, ScalarType type) {
        const PixelFormat& f = m_series.format;
        const std::size_t count = std::size_t(f.rows) * std::size_t(f.columns);
        const auto decoded = decodeFrame(slice);
        const DiPixel* inter = monochromePixels(*decoded, slice);
        std::pair<double, double> range{0.0, 0.0};
        auto copy = [&](const auto* in) {
            visitTypedMutable(type, out, [&](auto* o) {
                using Out = std::remove_pointer_t<decltype(o)>;
                auto lo = in[0], hi = in[0];
                for (std::size_t i = 0; i < count; ++i) {
                    const auto v = in[i];
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                    o[i] = Out(v);
                }
                range = {double(lo), double(hi)};
            });
        };
        const void* data = inter->getData();
        switch (inter->getRepresentation()) {
        case EPR_Uint8: copy(static_cast<const Uint8*>(data)); break;
        case EPR_Sint8: copy(static_cast<const Sint8*>(data)); break;
        case EPR_Uint16: copy(static_cast<const Uint16*>(data)); break;
        case EPR_Sint16: copy(static_cast<const Sint16*>(data)); break;
        case EPR_Uint32: copy(static_cast<const Uint32*>(data)); break;
        case EPR_Sint32: copy(static_cast<const Sint32*>(data)); break;
        }
        return range;
    }

private:
    // One frame through DCMTK's image stage, checked against the series' size.
    std::unique_ptr<DicomImage> decodeFrame(const Slice& slice) {
        if (slice.file != m_path) open(slice.file);
        const PixelFormat& f = m_series.format;
        auto image = std::make_unique<DicomImage>(m_file.get(), m_file->getDataset()->getOriginalXfer(), m_flags, static_cast<unsigned long>(slice.frame), 1);
        if (image->getStatus() != EIS_Normal)
            throw LoadFailure{tr("%1: the pixels cannot be decoded (%2).").arg(slice.file, QString::fromLatin1(DicomImage::getString(image->getStatus())))};
        if (int(image->getWidth()) != f.columns || int(image->getHeight()) != f.rows)
            throw LoadFailure{tr("%1: the image is %2 x %3, not the %4 x %5 of its series.").arg(slice.file).arg(image->getWidth()).arg(image->getHeight()).arg(f.columns).arg(f.rows)};
        return image;
    }

    const DiPixel* monochromePixels(const DicomImage& image, const Slice& slice) const {
        const DiPixel* inter = image.getInterData();
        if (!inter || inter->getCount() < std::size_t(m_series.format.rows) * std::size_t(m_series.format.columns))
            throw LoadFailure{tr("%1: frame %2 has fewer pixels than its header states (truncated?).").arg(slice.file).arg(slice.frame + 1)};
        return inter;
    }

    void open(const QString& path) {
        m_file = std::make_unique<DcmFileFormat>();
        m_path = path;
        const OFCondition status = m_file->loadFile(OFFilename(QFile::encodeName(path).constData()), EXS_Unknown, EGL_noChange, 4096, ERM_autoDetect);
        if (status.bad()) throw LoadFailure{tr("%1: cannot be read (%2).").arg(path, QString::fromLatin1(status.text()))};
        // Uncompressed pixel data shorter than the image it must hold: a truncated file.
        const PixelFormat& f = m_series.format;
        DcmElement* pixels = nullptr;
        if (m_file->getDataset()->findAndGetElement(DCM_PixelData, pixels).good() && pixels && !DcmXfer(m_file->getDataset()->getOriginalXfer()).isEncapsulated()) {
            // YBR_FULL_422 stores two samples per pixel (chroma shared by pixel pairs).
            const std::uint64_t samples = f.photometric == QLatin1String("YBR_FULL_422") ? 2u : std::uint64_t(f.samplesPerPixel);
            const auto expected = std::uint64_t(f.rows) * std::uint64_t(f.columns) * samples * std::uint64_t(f.bitsAllocated) / 8u;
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
            if (sequence->getItem(item, i).bad() || !item || item->getUint8Array(data).bad() || !data) throw corrupt(tr("fragment %1 unreadable").arg(i));
            const Uint32 length = item->getLength();
            if (length < 64) throw corrupt(tr("fragment %1 is shorter than its header").arg(i));
            auto word = [&](int k) { return Uint32(data[4 * k]) | Uint32(data[4 * k + 1]) << 8 | Uint32(data[4 * k + 2]) << 16 | Uint32(data[4 * k + 3]) << 24; };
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

// Gantry tilt: shifts a slice in its plane so that it sits above the first slice's origin.
void shearSlice(SliceValues& values, int columns, int rows, double du, double dv) {
    const SliceValues in = values;
    const double fill = *std::min_element(in.begin(), in.end());
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) {
            const double x = double(i) - du, y = double(j) - dv;
            const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
            const double fx = x - x0, fy = y - y0;
            double sum = 0.0, weight = 0.0;
            for (int b = 0; b < 2; ++b)
                for (int a = 0; a < 2; ++a) {
                    const int xi = x0 + a, yi = y0 + b;
                    const double w = (a ? fx : 1 - fx) * (b ? fy : 1 - fy);
                    if (w <= 0) continue;
                    if (xi < 0 || yi < 0 || xi >= columns || yi >= rows) sum += w * fill;
                    else sum += w * in[std::size_t(yi) * std::size_t(columns) + std::size_t(xi)];
                    weight += w;
                }
            values[std::size_t(j) * std::size_t(columns) + std::size_t(i)] = weight > 0 ? sum / weight : fill;
        }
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

// Applies each slice's rescale to stored values and settles the field's type from the real range:
// the stored type when it holds the result, its same-size sibling (in place), else 32 bits.
void rescaleInPlace(Volume& volume, const Series& s, const std::vector<std::pair<double, double>>& storedRanges) {
    const ScalarType stored = volume.primary().type();
    double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
    bool identity = true;
    for (std::size_t k = 0; k < s.slices.size(); ++k) {
        const Slice& slice = s.slices[k];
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
    const std::size_t sliceVoxels = std::size_t(s.format.rows) * std::size_t(s.format.columns);
    const bool inPlace = scalarSize(target) == size;
    ScalarField& source = volume.field(0);
    ScalarField& dest = inPlace ? source : volume.addField(source.name(), target);
    visitTypedMutable(stored, source.data(), [&](auto* in) {
        visitTypedMutable(target, dest.data(), [&](auto* out) {
            using Out = std::remove_pointer_t<decltype(out)>;
            tfd::detail::parallelFor(int(s.slices.size()), tfd::detail::threadCount(), [&](int begin, int end) {
                for (int k = begin; k < end; ++k) {
                    const double slope = s.slices[std::size_t(k)].slope, intercept = s.slices[std::size_t(k)].intercept;
                    const std::size_t at = std::size_t(k) * sliceVoxels;
                    // Reads element i before writing it: safe in place, as both types have one size.
                    for (std::size_t i = at; i < at + sliceVoxels; ++i) out[i] = Out(std::round(double(in[i]) * slope + intercept));
                }
            });
        });
    });
    if (inPlace) source.reinterpret(target);
    else volume.takeField(0);
}

QString seriesLabel(const Series& s) {
    QString label = tr("series %1").arg(s.seriesNumber);
    if (!s.seriesDescription.isEmpty()) label += QStringLiteral(" (%1)").arg(s.seriesDescription);
    return label;
}

}  // namespace

std::shared_ptr<Volume> Importer::load(const Series& s, JobControl& control, QString* error) {
    registerDecoders();
    const QString firstFile = s.slices.empty() ? QString() : s.slices.front().file;
    auto fail = [&](const QString& message) -> std::shared_ptr<Volume> {
        if (error) *error = message;
        return nullptr;
    };
    if (!s.refusal.isEmpty()) return fail(tr("%1, %2: cannot be opened: %3").arg(firstFile, seriesLabel(s), s.refusal));
    if (s.slices.empty()) return fail(tr("%1 has no images.").arg(seriesLabel(s)));
    try {
        // Resampled series hold their input slices as well as the output: count both.
        const std::size_t planeCount = s.format.samplesPerPixel == 3 ? 4 : 1;  // colour: luminance, red, green, blue
        const std::size_t inputBytes =
            s.resampleEvenly ? std::size_t(s.format.rows) * std::size_t(s.format.columns) * s.slices.size() * sizeof(float) * planeCount : 0;
        // Headers lie: the files must be able to hold the pixels they claim before anything is
        // allocated (compressed data cannot inflate more than about 1032:1).
        {
            std::uint64_t onDisk = 0;
            for (const QString& f : s.files()) onDisk += std::uint64_t(std::max<qint64>(QFileInfo(f).size(), 0));
            const std::uint64_t claimed = std::uint64_t(s.format.rows) * std::uint64_t(s.format.columns) * std::uint64_t(s.format.samplesPerPixel) *
                                          std::uint64_t(s.format.bitsAllocated) / 8u * std::uint64_t(s.slices.size());
            const bool packed = s.format.transferSyntax != QLatin1String("1.2.840.10008.1.2") && s.format.transferSyntax != QLatin1String("1.2.840.10008.1.2.1") &&
                                s.format.transferSyntax != QLatin1String("1.2.840.10008.1.2.2");
            if (claimed > (packed ? onDisk * 1032u + 4096u : onDisk + 4096u) && !(s.format.photometric == QLatin1String("YBR_FULL_422") && claimed <= onDisk * 3 / 2 + 4096u))
                return fail(tr("%1, %2: the headers claim %3 bytes of pixels, more than its %4 files hold (%5 bytes): truncated or lying headers.")
                                .arg(firstFile, seriesLabel(s)).arg(claimed).arg(s.fileCount()).arg(onDisk));
        }
        io::checkMemory(s.byteSize() + inputBytes, tr("%1, %2").arg(firstFile, seriesLabel(s)));
        Volume::checkedVoxelCount(s.dimensions);
        auto volume = std::make_shared<Volume>(s.dimensions);
        const bool colour = s.format.samplesPerPixel == 3;
        const QStringList names = colour ? QStringList{tr("luminance"), tr("red"), tr("green"), tr("blue")} : QStringList{s.modality.isEmpty() ? tr("intensity") : s.modality};
        // Integer data that is not resampled is stored as read and rescaled in place afterwards,
        // into the narrowest type its real values fit: a CT whose header allows 16 signed bits
        // with intercept -1024 stays int16 when its values do, and memory stays at one volume.
        const bool storedPath = !colour && !s.resampleEvenly && s.tiltDegrees == 0 && s.outputType != ScalarType::Float32;
        const ScalarType storedType = storedTypeOf(s.format);
        for (const QString& name : names) volume->addField(name, storedPath ? storedType : s.outputType);
        std::vector<std::pair<double, double>> storedRanges(storedPath ? s.slices.size() : 0);
        volume->setSpacing(s.spacing);
        volume->setOrigin(s.origin);
        volume->setDirection(s.direction);
        volume->modality = s.modality;
        volume->description = s.seriesDescription.isEmpty() ? tr("Series %1").arg(s.seriesNumber) : s.seriesDescription;
        volume->invertedDisplay = s.format.photometric == QLatin1String("MONOCHROME1");
        for (const WindowPreset& w : s.windows) volume->windows.push_back({w.centre, w.width, w.name});
        volume->warnings = s.warnings;

        const int n = int(s.slices.size());
        const std::size_t sliceVoxels = std::size_t(s.format.rows) * std::size_t(s.format.columns);
        // Input slices go straight into the volume unless the stack is resampled along its normal.
        std::vector<std::vector<float>> resampleInput(s.resampleEvenly ? std::size_t(n) * names.size() : 0);
        const Volume::Vector3 rowDir{s.direction[0], s.direction[3], s.direction[6]};
        const Volume::Vector3 colDir{s.direction[1], s.direction[4], s.direction[7]};
        const Volume::Vector3 normal{s.direction[2], s.direction[5], s.direction[8]};
        std::atomic<int> done{0};
        std::atomic<bool> stop{false};
        QString failure;
        std::mutex failureMutex;
        tfd::detail::parallelFor(n, tfd::detail::threadCount(), [&](int begin, int end) {
            SliceDecoder decoder(s);
            std::vector<SliceValues> planes;
            for (int k = begin; k < end && !stop; ++k) {
                try {
                    const Slice& slice = s.slices[std::size_t(k)];
                    if (storedPath) {
                        ScalarField& field = volume->field(0);
                        storedRanges[std::size_t(k)] = decoder.decodeStored(
                            slice, static_cast<char*>(field.data()) + std::size_t(k) * sliceVoxels * scalarSize(storedType), storedType);
                        const int finished = ++done;
                        if (begin == 0) {
                            control.setProgress(0.95 * double(finished) / double(n));
                            if (control.isCancelled()) stop = true;
                        }
                        continue;
                    }
                    decoder.decode(slice, planes);
                    if (s.tiltDegrees > 0) {
                        const Volume::Vector3& p0 = s.slices.front().position;
                        Volume::Vector3 d{slice.position[0] - p0[0], slice.position[1] - p0[1], slice.position[2] - p0[2]};
                        const double along = d[0] * normal[0] + d[1] * normal[1] + d[2] * normal[2];
                        for (int c = 0; c < 3; ++c) d[std::size_t(c)] -= along * normal[std::size_t(c)];
                        const double du = (d[0] * rowDir[0] + d[1] * rowDir[1] + d[2] * rowDir[2]) / s.spacing[0];
                        const double dv = (d[0] * colDir[0] + d[1] * colDir[1] + d[2] * colDir[2]) / s.spacing[1];
                        for (SliceValues& plane : planes) shearSlice(plane, s.format.columns, s.format.rows, du, dv);
                    }
                    for (std::size_t c = 0; c < planes.size(); ++c) {
                        if (s.resampleEvenly) resampleInput[std::size_t(k) * names.size() + c].assign(planes[c].begin(), planes[c].end());
                        else store(volume->field(int(c)), std::size_t(k) * sliceVoxels, planes[c]);
                    }
                } catch (const LoadFailure& e) {
                    std::lock_guard lock(failureMutex);
                    if (failure.isEmpty()) failure = e.message;
                    stop = true;
                }
                const int finished = ++done;
                if (begin == 0) {
                    control.setProgress(0.95 * double(finished) / double(n));
                    if (control.isCancelled()) stop = true;
                }
            }
        });
        control.throwIfCancelled();
        if (!failure.isEmpty()) return fail(failure);
        if (storedPath) rescaleInPlace(*volume, s, storedRanges);
        if (s.resampleEvenly) {
            // Linear interpolation along the normal between the two input slices around each
            // output slice.
            const double first = s.slices.front().offset;
            SliceValues out(sliceVoxels);
            int below = 0;
            for (int k = 0; k < s.dimensions[2]; ++k) {
                const double at = first + double(k) * s.spacing[2];
                while (below < n - 2 && s.slices[std::size_t(below + 1)].offset <= at) ++below;
                const double o0 = s.slices[std::size_t(below)].offset, o1 = s.slices[std::size_t(below + 1)].offset;
                const double t = std::clamp(o1 > o0 ? (at - o0) / (o1 - o0) : 0.0, 0.0, 1.0);
                for (std::size_t c = 0; c < std::size_t(names.size()); ++c) {
                    const auto& a = resampleInput[std::size_t(below) * names.size() + c];
                    const auto& b = resampleInput[std::size_t(below + 1) * names.size() + c];
                    for (std::size_t i = 0; i < sliceVoxels; ++i) out[i] = (1.0 - t) * a[i] + t * b[i];
                    store(volume->field(int(c)), std::size_t(k) * sliceVoxels, out);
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
