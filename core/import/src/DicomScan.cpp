// Scanning: files -> headers -> series -> sub-series (split with a reason) -> sorted stacks with
// their grid. Everything here works on headers only.

#include "DicomHeader.h"
#include "tfd/Parallel.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QSet>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcobject.h>
#include <dcmtk/dcmdata/dcrledrg.h>
#include <dcmtk/dcmdata/dcvr.h>
#include <dcmtk/dcmjpeg/djdecode.h>
#include <dcmtk/dcmjpls/djdecode.h>
#include <dcmtk/oflog/oflog.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <set>

namespace tfd::dicom {

using namespace internal;

int Series::fileCount() const { return int(files().size()); }

QStringList Series::files() const {
    QStringList out;
    for (const Slice& s : slices) out << s.file;
    for (const SeriesVolume& v : volumes)
        for (const Slice& s : v.slices) out << s.file;
    out.removeDuplicates();  // the frames of one multi-frame file share it
    return out;
}

std::size_t Series::byteSize() const {
    return std::size_t(dimensions[0]) * std::size_t(dimensions[1]) * std::size_t(std::max(dimensions[2], 0)) * scalarSize(outputType) *
           std::size_t(format.samplesPerPixel == 3 ? 4 : 1) * std::size_t(volumeCount());
}

void Importer::registerDecoders() {
    static std::once_flag once;
    std::call_once(once, [] {
        // Our messages name the file and the problem; DCMTK's own log would only repeat them.
        OFLog::configure(OFLogger::FATAL_LOG_LEVEL);
        OFLog::getLogger("dcmtk").setLogLevel(OFLogger::FATAL_LOG_LEVEL);
        // Explicit-VR files re-encoded from implicit ones carry some elements as UN (e.g. an RT
        // dose's DoseGridScaling); read them with their dictionary VR, as other toolkits do.
        dcmEnableUnknownVRConversion.set(OFTrue);
        // Exports whose meta header names another transfer syntax than the dataset uses (explicit
        // said, implicit written): let DCMTK look at the dataset itself, as pydicom does.
        dcmAutoDetectDatasetXfer.set(OFTrue);
        dcmAcceptUnexpectedImplicitEncoding.set(OFTrue);
        DJDecoderRegistration::registerCodecs();
        DJLSDecoderRegistration::registerCodecs();
        DcmRLEDecoderRegistration::registerCodecs();
    });
}

bool Importer::looksLikeDicom(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return false;
    const QByteArray head = file.read(132);
    if (head.size() >= 132 && head.mid(128, 4) == "DICM") return true;
    if (head.size() < 8) return false;
    // No preamble: a dataset starting with a group DICOM datasets start with (meta, identifying,
    // patient), in either byte order, with a plausible element number.
    const auto u16 = [&](int at, bool big) {
        const auto b0 = std::uint8_t(head[at]), b1 = std::uint8_t(head[at + 1]);
        return big ? std::uint16_t(b0 << 8 | b1) : std::uint16_t(b1 << 8 | b0);
    };
    for (bool big : {false, true}) {
        const std::uint16_t group = u16(0, big), element = u16(2, big);
        if ((group == 0x0002 || group == 0x0008 || group == 0x0010) && element < 0x0200) return true;
    }
    return false;
}

bool Importer::canOpen(const QString& path) {
    const QFileInfo info(path);
    if (info.isDir()) return true;
    if (info.fileName().compare(QLatin1String("DICOMDIR"), Qt::CaseInsensitive) == 0) return true;
    return info.isFile() && looksLikeDicom(path);
}

namespace {

using Vec = Volume::Vector3;

Vec cross(const Vec& a, const Vec& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }
Vec normalized(const Vec& a) {
    const double n = norm(a);
    return n > 0 ? Vec{a[0] / n, a[1] / n, a[2] / n} : Vec{0, 0, 1};
}

// One image of a stack before sorting: the header and the frame (or mosaic tile), with what the
// frame's functional groups say of it.
struct Image {
    const FileHeader* header = nullptr;
    int frame = 0;
    int tile = -1;
    std::optional<Vec> position;
    std::optional<Orientation> orientation;
    std::optional<std::array<double, 2>> pixelSpacing;
    double slope = 1.0, intercept = 0.0;
    QString type;  // FrameType of an enhanced frame, else ImageType
    std::optional<int> temporalPosition, acquisitionNumber;
    std::vector<int> dimensionIndex;
    std::optional<Diffusion> diffusion;
    bool flipRows = false;
};

Image imageOf(const FileHeader& h, int frame) {
    Image im;
    im.header = &h;
    im.frame = frame;
    im.position = h.position;
    im.orientation = h.orientation;
    im.pixelSpacing = h.pixelSpacing;
    im.slope = h.slope;
    im.intercept = h.intercept;
    im.type = h.imageType;
    if (h.temporalPosition) im.temporalPosition = h.temporalPosition;
    if (h.acquisitionNumber) im.acquisitionNumber = h.acquisitionNumber;
    im.diffusion = h.diffusion;
    if (frame < int(h.frameGeometry.size())) {
        const FrameGeometry& g = h.frameGeometry[std::size_t(frame)];
        if (g.position) im.position = g.position;
        if (g.orientation) im.orientation = g.orientation;
        if (g.pixelSpacing) im.pixelSpacing = g.pixelSpacing;
        if (g.slope) im.slope = *g.slope;
        if (g.intercept) im.intercept = *g.intercept;
        if (!g.frameType.isEmpty()) im.type = g.frameType;
        if (g.temporalPosition) im.temporalPosition = g.temporalPosition;
        if (g.acquisitionNumber) im.acquisitionNumber = g.acquisitionNumber;
        im.dimensionIndex = g.dimensionIndex;
        if (g.diffusion) im.diffusion = g.diffusion;
    }
    return im;
}

// A Siemens mosaic's tiles: M x M tiles (M = ceil(sqrt(N))) of the montage, N of them images.
// ImagePositionPatient is the montage's corner; the first slice's corner is half the montage's
// surplus further along each in-plane axis, and slice k lies k spacings further along the slice
// normal of the CSA header (whose sign orders the tiles), else along row x column.
struct MosaicLayout {
    int tilesPerRow = 0, tileColumns = 0, tileRows = 0;
};

MosaicLayout mosaicLayout(const FileHeader& h) {
    const int n = h.mosaicImages;
    if (n <= 1) return {};
    const int m = int(std::ceil(std::sqrt(double(n)) - 1e-9));
    if (m <= 0 || h.format.columns % m != 0 || h.format.rows % m != 0) return {};
    return {m, h.format.columns / m, h.format.rows / m};
}

std::vector<Image> mosaicTiles(const FileHeader& h, const MosaicLayout& layout) {
    std::vector<Image> tiles;
    Image base = imageOf(h, 0);
    const Orientation o = h.orientation.value_or(Orientation{1, 0, 0, 0, 1, 0});
    const Vec row = normalized({o[0], o[1], o[2]}), column = normalized({o[3], o[4], o[5]});
    const Vec normal = h.csaSliceNormal ? normalized(*h.csaSliceNormal) : normalized(cross(row, column));
    const std::array<double, 2> px = h.pixelSpacing.value_or(std::array<double, 2>{1.0, 1.0});
    const double along = h.spacingBetweenSlices > 0 ? h.spacingBetweenSlices : h.sliceThickness > 0 ? h.sliceThickness : 1.0;
    const Vec corner = h.position.value_or(Vec{0, 0, 0});
    const double du = 0.5 * (h.format.columns - layout.tileColumns) * px[1], dv = 0.5 * (h.format.rows - layout.tileRows) * px[0];
    for (int k = 0; k < h.mosaicImages; ++k) {
        Image t = base;
        t.tile = k;
        Vec p;
        for (int c = 0; c < 3; ++c)
            p[std::size_t(c)] = corner[std::size_t(c)] + du * row[std::size_t(c)] + dv * column[std::size_t(c)] +
                                double(k) * along * normal[std::size_t(c)];
        t.position = p;
        tiles.push_back(t);
    }
    return tiles;
}

QString orientationKey(const std::optional<Orientation>& o) {
    if (!o) return QStringLiteral("none");
    QStringList parts;
    for (double v : *o) parts << QString::number(std::round(v * 1000.0) / 1000.0 + 0.0, 'f', 3);
    return parts.join(QLatin1Char('\\'));
}

// The first two values of an image type: ORIGINAL or DERIVED, PRIMARY or SECONDARY. Types that
// agree there and only differ further on (GE's "ADD" on the skull-base slices of a head CT) are
// one acquisition when their slices do not share positions.
QString typeClass(const QString& type) { return type.section(QLatin1Char('\\'), 0, 1); }

// What may differ between images of one series that cannot share a volume. The first field that
// differs from the largest group names the split.
struct SplitKey {
    QString orientation, size, echo, imageType, pixels;
    bool operator<(const SplitKey& o) const {
        return std::tie(orientation, size, echo, imageType, pixels) < std::tie(o.orientation, o.size, o.echo, o.imageType, o.pixels);
    }
};

SplitKey splitKeyOf(const Image& im) {
    const PixelFormat& f = im.header->format;
    const MosaicLayout mosaic = im.tile >= 0 ? mosaicLayout(*im.header) : MosaicLayout{};
    return {orientationKey(im.orientation),
            mosaic.tilesPerRow ? QStringLiteral("%1x%2").arg(mosaic.tileColumns).arg(mosaic.tileRows)
                               : QStringLiteral("%1x%2").arg(f.columns).arg(f.rows),
            QString::number(im.header->echoNumber), im.type,
            QStringLiteral("%1 %2 %3 %4").arg(f.samplesPerPixel).arg(f.bitsAllocated).arg(f.isSigned).arg(f.photometric)};
}

QString splitReasonOf(const SplitKey& key, const SplitKey& main) {
    if (key.orientation != main.orientation) return tr("its images have another orientation (%1)").arg(key.orientation);
    if (key.size != main.size) return tr("its images have another size (%1 instead of %2)").arg(key.size, main.size);
    if (key.echo != main.echo) return tr("echo number %1").arg(key.echo);
    if (key.imageType != main.imageType) return tr("image type %1").arg(key.imageType);
    return tr("another pixel format (%1)").arg(key.pixels);
}

bool isLocalizer(const FileHeader& h) { return h.imageType.contains(QLatin1String("LOCALIZER")) || h.imageType.contains(QLatin1String("SCOUT")); }

double offsetOf(const Image& im, const Vec& normal) { return im.position ? dot(*im.position, normal) : 0.0; }

// True when two images of `images` share a position along `normal`.
bool sharesPositions(const std::vector<Image>& images, const Vec& normal, double tolerance) {
    std::vector<double> offsets;
    for (const Image& im : images) offsets.push_back(offsetOf(im, normal));
    std::sort(offsets.begin(), offsets.end());
    for (std::size_t i = 1; i < offsets.size(); ++i)
        if (offsets[i] - offsets[i - 1] <= tolerance) return true;
    return false;
}

// Images that share positions, split into volumes: by the first attribute that makes every
// position unique within each part (time, phase, diffusion, acquisition, dimension index, the
// multi-frame file, and last the order of instance numbers at each position). Each part is named
// by its value and ordered numerically.
struct Part {
    QString name;
    QString attribute;  // what told the parts apart
    double order = 0;
    std::vector<Image> images;
};

std::vector<Part> splitDuplicates(const std::vector<Image>& images, const Vec& normal, double tolerance) {
    // An attribute gives an image its part's name and an order value (equal values: the part's
    // first instance number decides, so diffusion directions keep their acquisition order).
    struct Attribute {
        QString label;
        std::function<std::optional<std::pair<double, QString>>(const Image&)> value;
    };
    std::vector<Attribute> attributes = {
        {tr("temporal position"),
         [](const Image& im) -> std::optional<std::pair<double, QString>> {
             if (!im.temporalPosition) return std::nullopt;
             return std::pair{double(*im.temporalPosition), tr("temporal position %1").arg(*im.temporalPosition)};
         }},
        {tr("trigger time"),
         [](const Image& im) -> std::optional<std::pair<double, QString>> {
             if (!im.header->hasTriggerTime) return std::nullopt;
             return std::pair{im.header->triggerTime, tr("trigger time %1 ms").arg(im.header->triggerTime)};
         }},
        {tr("diffusion (b-value and direction)"),
         [](const Image& im) -> std::optional<std::pair<double, QString>> {
             if (!im.diffusion) return std::nullopt;
             const Diffusion& d = *im.diffusion;
             if (!d.direction) return std::pair{d.bValue, tr("b = %1 s/mm2").arg(d.bValue)};
             const Vec& v = *d.direction;
             return std::pair{
                 d.bValue, tr("b = %1 s/mm2, direction (%2, %3, %4)").arg(d.bValue).arg(v[0], 0, 'f', 3).arg(v[1], 0, 'f', 3).arg(v[2], 0, 'f', 3)};
         }},
        {tr("acquisition number"),
         [](const Image& im) -> std::optional<std::pair<double, QString>> {
             if (!im.acquisitionNumber) return std::nullopt;
             return std::pair{double(*im.acquisitionNumber), tr("acquisition %1").arg(*im.acquisitionNumber)};
         }},
    };
    std::size_t dims = 0;
    for (const Image& im : images) dims = std::max(dims, im.dimensionIndex.size());
    for (std::size_t d = 0; d < dims; ++d)
        attributes.push_back({tr("dimension index %1").arg(d + 1), [d](const Image& im) -> std::optional<std::pair<double, QString>> {
                                  if (d >= im.dimensionIndex.size()) return std::nullopt;
                                  return std::pair{double(im.dimensionIndex[d]), tr("dimension index %1 = %2").arg(d + 1).arg(im.dimensionIndex[d])};
                              }});
    attributes.push_back({tr("file"), [](const Image& im) -> std::optional<std::pair<double, QString>> {
                              if (im.header->frames <= 1) return std::nullopt;
                              return std::pair{double(im.header->instanceNumber), tr("file %1").arg(QFileInfo(im.header->path).fileName())};
                          }});
    for (const Attribute& a : attributes) {
        std::map<QString, Part> parts;
        bool complete = true;
        for (const Image& im : images) {
            const auto v = a.value(im);
            if (!v) {
                complete = false;
                break;
            }
            Part& p = parts[v->second];
            if (p.images.empty()) p = {v->second, a.label, v->first, {}};
            p.images.push_back(im);
        }
        if (!complete || parts.size() < 2) continue;
        if (std::any_of(parts.begin(), parts.end(), [&](const auto& p) { return sharesPositions(p.second.images, normal, tolerance); })) continue;
        std::vector<Part> out;
        for (auto& [name, part] : parts) out.push_back(std::move(part));
        auto firstInstance = [](const Part& p) {
            int lowest = std::numeric_limits<int>::max();
            for (const Image& im : p.images) lowest = std::min(lowest, im.header->instanceNumber);
            return lowest;
        };
        std::stable_sort(out.begin(), out.end(),
                         [&](const Part& x, const Part& y) { return std::pair(x.order, firstInstance(x)) < std::pair(y.order, firstInstance(y)); });
        return out;
    }
    // The k-th instance number at each position is volume k: series whose copies nothing else
    // tells apart (Canon and Toshiba DTI) are written in volume order.
    std::vector<std::size_t> order(images.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
        const double ox = offsetOf(images[x], normal), oy = offsetOf(images[y], normal);
        if (std::abs(ox - oy) > tolerance) return ox < oy;
        return std::tie(images[x].header->instanceNumber, images[x].frame) < std::tie(images[y].header->instanceNumber, images[y].frame);
    });
    std::vector<Part> out;
    std::size_t k = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
        const bool samePosition = i > 0 && std::abs(offsetOf(images[order[i]], normal) - offsetOf(images[order[i - 1]], normal)) <= tolerance;
        // Copies with one instance number tell nothing apart: refused, not guessed.
        if (samePosition && std::tie(images[order[i]].header->instanceNumber, images[order[i]].frame) ==
                                std::tie(images[order[i - 1]].header->instanceNumber, images[order[i - 1]].frame))
            return {};
        k = samePosition ? k + 1 : 0;
        if (k >= out.size()) out.push_back({tr("instance order %1").arg(k + 1), tr("the order of instance numbers"), double(k), {}});
        out[k].images.push_back(images[order[i]]);
    }
    // Only a regular layout (every position as often) is read this way.
    for (const Part& p : out)
        if (p.images.size() != out.front().images.size()) return {};
    return out.size() >= 2 ? out : std::vector<Part>{};
}

ScalarType outputTypeOf(const PixelFormat& f, const std::vector<Slice>& slices) {
    if (f.samplesPerPixel == 3) return f.bitsAllocated <= 8 ? ScalarType::UInt8 : f.bitsAllocated <= 16 ? ScalarType::UInt16 : ScalarType::UInt32;
    const double storedMin = f.isSigned ? -std::ldexp(1.0, f.bitsStored - 1) : 0.0;
    const double storedMax = f.isSigned ? std::ldexp(1.0, f.bitsStored - 1) - 1.0 : std::ldexp(1.0, f.bitsStored) - 1.0;
    double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
    bool integral = true;
    for (const Slice& s : slices) {
        integral = integral && s.slope == std::round(s.slope) && s.intercept == std::round(s.intercept);
        for (double v : {storedMin * s.slope + s.intercept, storedMax * s.slope + s.intercept}) lo = std::min(lo, v), hi = std::max(hi, v);
    }
    // Fractional rescale (PET, MR maps, dose): float, so no value is rounded.
    if (!integral) return ScalarType::Float32;
    if (lo >= 0 && hi <= 255 && f.bitsAllocated <= 8) return ScalarType::UInt8;
    if (lo >= -128 && hi <= 127 && f.bitsAllocated <= 8) return ScalarType::Int8;
    if (lo >= 0 && hi <= 65535) return ScalarType::UInt16;
    if (lo >= -32768 && hi <= 32767) return ScalarType::Int16;
    if (lo >= 0 && hi <= 4294967295.0) return ScalarType::UInt32;
    if (lo >= -2147483648.0 && hi <= 2147483647.0) return ScalarType::Int32;
    return ScalarType::Float32;
}

Series seriesFrom(const FileHeader& h, const QString& splitReason) {
    Series s;
    s.patientName = h.patientName;
    s.patientId = h.patientId;
    s.studyUid = h.studyUid;
    s.studyDate = h.studyDate;
    s.studyDescription = h.studyDescription;
    s.seriesUid = h.seriesUid;
    s.seriesDescription = h.seriesDescription;
    s.modality = h.modality;
    s.frameOfReferenceUid = h.frameOfReferenceUid;
    s.seriesDate = h.seriesDate;
    s.seriesNumber = h.seriesNumber;
    s.splitReason = splitReason;
    s.format = h.format;
    s.windows = h.windows;
    if (const MosaicLayout m = mosaicLayout(h); m.tilesPerRow) {
        s.mosaic = {h.format.columns, h.format.rows, m.tilesPerRow};
        s.format.columns = m.tileColumns;
        s.format.rows = m.tileRows;
    }
    return s;
}

std::vector<Slice> slicesOf(const std::vector<Image>& images, const Vec& normal, bool positioned) {
    std::vector<Slice> out;
    for (const Image& im : images)
        out.push_back({im.header->path, im.frame, im.tile, im.position.value_or(Vec{0, 0, 0}), positioned ? dot(*im.position, normal) : 0.0, im.slope,
                       im.intercept, im.flipRows});
    return out;
}

void finishGrid(Series& s, const std::vector<Image>& sorted, const Vec& rowDir, const Vec& colDir, const Vec& normal) {
    const PixelFormat& f = s.format;
    const Image& first = sorted.front();
    const std::array<double, 2> px = first.pixelSpacing.value_or(std::array<double, 2>{1.0, 1.0});
    if (!first.pixelSpacing) s.warnings << tr("no pixel spacing in the header: 1 mm assumed.");
    const int n = int(sorted.size());
    double zSpacing = first.header->sliceThickness > 0 ? first.header->sliceThickness : 1.0;
    s.origin = first.position.value_or(Vec{0, 0, 0});
    if (n > 1) {
        std::vector<double> steps;
        for (int i = 1; i < n; ++i)
            steps.push_back(sorted[std::size_t(i)].position ? s.slices[std::size_t(i)].offset - s.slices[std::size_t(i - 1)].offset : zSpacing);
        std::vector<double> sortedSteps = steps;
        std::sort(sortedSteps.begin(), sortedSteps.end());
        const double median = sortedSteps[sortedSteps.size() / 2];
        zSpacing = median;
        const double tolerance = std::max(1e-3, 0.01 * median);
        QStringList gaps;
        bool uneven = false;
        for (int i = 0; i < n - 1; ++i) {
            const double step = steps[std::size_t(i)];
            if (std::abs(step - median) <= tolerance) continue;
            uneven = true;
            const double ratio = step / median;
            if (ratio > 1.5 && gaps.size() < 5)
                gaps
                    << tr("%1 mm between slices %2 and %3 (about %4 missing)").arg(step, 0, 'f', 2).arg(i + 1).arg(i + 2).arg(std::lround(ratio) - 1);
        }
        if (uneven) {
            // The even grid takes the finest regular step, so no slice's detail is lost: a head CT
            // of 4 mm slices below and 7 mm above is kept at 4 mm. (A missing slice leaves the
            // regular step the finest one.)
            const double finest = std::max(sortedSteps.front(), tolerance);
            const double step = sortedSteps[sortedSteps.size() / 10] > 0.5 * median ? std::min(median, sortedSteps[sortedSteps.size() / 10]) : finest;
            const double length = s.slices.back().offset - s.slices.front().offset;
            const int count = std::max(2, int(std::lround(length / step)) + 1);
            // Interpolating more slices than there are is inventing data: refuse, and say why.
            if (count > 2 * n + 2) {
                s.refusal = tr("its %1 slices are too sparse for an even grid (%2); resampling would invent %3 of %4 slices.")
                                .arg(n)
                                .arg(gaps.isEmpty() ? tr("uneven spacing") : gaps.join(QStringLiteral("; ")))
                                .arg(count - n)
                                .arg(count);
                s.warnings << s.refusal;
            }
            zSpacing = length / double(count - 1);
            s.resampleEvenly = true;
            const QString why =
                gaps.isEmpty() ? tr("uneven slice spacing (from %1 to %2 mm)").arg(sortedSteps.front(), 0, 'f', 3).arg(sortedSteps.back(), 0, 'f', 3)
                               : tr("missing slices: %1").arg(gaps.join(QStringLiteral("; ")));
            const QString what =
                tr("resampled to an even grid of %1 slices %2 mm apart (linear interpolation along the normal).").arg(count).arg(zSpacing, 0, 'f', 3);
            s.warnings << why << what;
            s.addCorrection(QStringLiteral("resampled"), why + QStringLiteral("; ") + what);
            s.dimensions = {f.columns, f.rows, count};
        }
        // Gantry tilt: the slices' origins move sideways as well as along the normal.
        if (first.position && sorted.back().position) {
            const Vec d = sub(*sorted.back().position, *first.position);
            const double along = dot(d, normal);
            const Vec side = sub(d, {along * normal[0], along * normal[1], along * normal[2]});
            if (std::abs(along) > 0 && norm(side) > 1e-3 * std::abs(along) + 1e-4) {
                s.tiltDegrees = std::atan2(norm(side), std::abs(along)) * 180.0 / M_PI;
                const double stated = first.header->gantryTilt;
                const QString tilt = stated != 0.0 ? tr("gantry tilt of %1 degrees (the header says %2)").arg(s.tiltDegrees, 0, 'f', 2).arg(stated)
                                                   : tr("gantry tilt of %1 degrees found in the slice positions").arg(s.tiltDegrees, 0, 'f', 2);
                s.warnings << tilt;
                // Each slice shifts within its plane; the grid grows to hold every shifted slice,
                // so nothing is cut off at its edges.
                double minU = 0, maxU = 0, minV = 0, maxV = 0;
                for (const Slice& sl : s.slices) {
                    const Vec dk = sub(sl.position, *first.position);
                    const double a = dot(dk, normal);
                    const Vec inPlane = sub(dk, {a * normal[0], a * normal[1], a * normal[2]});
                    const double u = dot(inPlane, rowDir) / px[1], v = dot(inPlane, colDir) / px[0];
                    minU = std::min(minU, u), maxU = std::max(maxU, u), minV = std::min(minV, v), maxV = std::max(maxV, v);
                }
                s.leadColumns = int(std::ceil(-minU - 1e-6));
                s.leadRows = int(std::ceil(-minV - 1e-6));
                const int addColumns = s.leadColumns + int(std::ceil(maxU - 1e-6)), addRows = s.leadRows + int(std::ceil(maxV - 1e-6));
                const int depth = s.dimensions[2] > 0 ? s.dimensions[2] : n;
                s.dimensions = {f.columns + addColumns, f.rows + addRows, depth};
                for (int c = 0; c < 3; ++c)
                    s.origin[std::size_t(c)] -= s.leadColumns * px[1] * rowDir[std::size_t(c)] + s.leadRows * px[0] * colDir[std::size_t(c)];
                const QString shear = tr("resampled to an orthogonal grid (each slice shifted in its plane).");
                s.warnings << shear;
                s.addCorrection(QStringLiteral("sheared"), tilt + QStringLiteral("; ") + shear);
                if (addColumns > 0 || addRows > 0) {
                    const QString grown = tr("grid grown by %n row(s)", nullptr, addRows) +
                                          (addColumns > 0 ? tr(" and %n column(s)", nullptr, addColumns) : QString()) +
                                          tr(" to %1 x %2, so no shifted slice is cut off.").arg(s.dimensions[0]).arg(s.dimensions[1]);
                    s.warnings << grown;
                    s.addCorrection(QStringLiteral("grid-grown"), grown);
                }
            }
        }
        if (zSpacing <= 0) zSpacing = 1.0;
    }
    if (s.dimensions[2] == 0) s.dimensions = {f.columns, f.rows, n};
    s.spacing = {px[1], px[0], zSpacing};  // PixelSpacing is row spacing (y), then column spacing (x)
    for (int row = 0; row < 3; ++row) {
        s.direction[std::size_t(row * 3 + 0)] = rowDir[std::size_t(row)];
        s.direction[std::size_t(row * 3 + 1)] = colDir[std::size_t(row)];
        s.direction[std::size_t(row * 3 + 2)] = normal[std::size_t(row)];
    }
    std::vector<Slice> all = s.slices;
    for (const SeriesVolume& v : s.volumes) all.insert(all.end(), v.slices.begin(), v.slices.end());
    s.outputType = outputTypeOf(f, all);
    if (f.photometric == QLatin1String("MONOCHROME1")) s.warnings << tr("MONOCHROME1: low values are white; shown inverted, data kept as stored.");
    if (f.samplesPerPixel == 3) s.warnings << tr("colour (%1): opened as luminance with red, green and blue fields.").arg(f.photometric);
    if (s.mosaic.active()) {
        const QString m = tr("Siemens mosaic: %1 slices of %2 x %3 cut from each %4 x %5 image.")
                              .arg(n)
                              .arg(f.columns)
                              .arg(f.rows)
                              .arg(s.mosaic.montageColumns)
                              .arg(s.mosaic.montageRows);
        s.warnings << m;
        s.addCorrection(QStringLiteral("mosaic"), m);
    }
}

// GE's research EPI with reversed phase encoding (PulseSequenceName "epi_pepolar") stores the
// reversed volumes with their rows in reverse order and nothing else changed; UserData12
// (0019,10B3) names the order the polarities were acquired in: 0 fwd, 1 rev, 2 rev-fwd (volumes
// 1, 3, ... reversed, counting from 1), 3 fwd-rev (volumes 2, 4, ...), as the public dcm_qa_polar
// set states and dcm2niix converts it. Those rows are put back, so each volume matches its twin.
void flipPepolar(Series& s, int mode) {
    if (mode < 1 || mode > 3 || s.slices.empty()) return;
    int flipped = 0;
    for (int k = 0; k < s.volumeCount(); ++k) {
        const bool flip = mode == 1 || (mode == 2 && k % 2 == 0) || (mode == 3 && k % 2 == 1);
        if (!flip) continue;
        for (Slice& sl : s.volumes.empty() ? s.slices : s.volumes[std::size_t(k)].slices) sl.flipRows = true;
        ++flipped;
    }
    if (!s.volumes.empty()) s.slices = s.volumes.front().slices;
    if (flipped == 0) return;
    const QString note =
        tr("GE epi_pepolar (UserData12 %1): the rows of %n reversed-polarity volume(s) put back in order.", nullptr, flipped).arg(mode);
    s.warnings << note;
    s.addCorrection(QStringLiteral("rows-flipped"), note);
}

// Sorts images along their normal, splits copies at the same positions into volumes, checks
// spacing, gaps and tilt, and sets the grid. A stack of volumes with one layout is one 4D series;
// volumes with different layouts are series of their own.
void buildStack(const Series& base, std::vector<Image> images, std::vector<Series>& out, const QString& splitReason, double splitOrder,
                const std::vector<Correction>& corrections) {
    Series s = base;
    s.splitReason = splitReason;
    s.splitOrder = splitOrder;
    s.corrections.insert(s.corrections.end(), corrections.begin(), corrections.end());
    const Image& first = images.front();
    Vec rowDir{1, 0, 0}, colDir{0, 1, 0};
    const bool positioned = std::all_of(images.begin(), images.end(), [](const Image& im) { return im.position && im.orientation; });
    if (first.orientation) {
        const Orientation& o = *first.orientation;
        rowDir = normalized({o[0], o[1], o[2]});
        colDir = normalized({o[3], o[4], o[5]});
    }
    const Vec normal = normalized(cross(rowDir, colDir));
    auto sortImages = [&](std::vector<Image>& list) {
        if (positioned) {
            std::stable_sort(list.begin(), list.end(),
                             [&](const Image& a, const Image& b) { return dot(*a.position, normal) < dot(*b.position, normal); });
        } else {
            std::stable_sort(list.begin(), list.end(), [](const Image& a, const Image& b) {
                return std::tie(a.header->instanceNumber, a.frame, a.tile) < std::tie(b.header->instanceNumber, b.frame, b.tile);
            });
        }
    };
    sortImages(images);
    if (!positioned && images.size() > 1) s.warnings << tr("no slice positions: stacked by instance number and frame.");
    int pepolar = 0;
    for (const Image& im : images)
        if (im.header->pulseSequenceName.contains(QLatin1String("epi_pepolar"), Qt::CaseInsensitive)) pepolar = im.header->geUserData12;
    if (positioned && images.size() > 1) {
        const double extent = dot(*images.back().position, normal) - dot(*images.front().position, normal);
        const double tolerance = std::max(1e-4, 1e-4 * std::abs(extent));
        if (sharesPositions(images, normal, tolerance)) {
            std::vector<Part> parts = splitDuplicates(images, normal, tolerance);
            if (parts.empty()) {
                int duplicates = 0;
                s.slices = slicesOf(images, normal, positioned);
                for (std::size_t i = 1; i < s.slices.size(); ++i) duplicates += s.slices[i].offset - s.slices[i - 1].offset <= tolerance;
                s.refusal = tr("%1 of its %2 images share a position with another, and nothing tells them apart (time, trigger, diffusion, "
                               "acquisition, dimension index, instance order).")
                                .arg(duplicates)
                                .arg(s.slices.size());
                s.warnings << s.refusal;
                s.dimensions = {s.format.columns, s.format.rows, int(s.slices.size())};
                out.push_back(std::move(s));
                return;
            }
            for (Part& p : parts) sortImages(p.images);
            // One layout for every volume: a 4D series. Else each is a series of its own.
            auto layoutOf = [&](const Part& p) {
                std::vector<double> o;
                for (const Image& im : p.images) o.push_back(offsetOf(im, normal));
                return o;
            };
            const std::vector<double> reference = layoutOf(parts.front());
            const bool oneLayout = std::all_of(parts.begin(), parts.end(), [&](const Part& p) {
                const auto o = layoutOf(p);
                if (o.size() != reference.size()) return false;
                for (std::size_t i = 0; i < o.size(); ++i)
                    if (std::abs(o[i] - reference[i]) > std::max(tolerance, 1e-3)) return false;
                return true;
            });
            if (!oneLayout) {
                for (Part& p : parts)
                    buildStack(base, std::move(p.images), out, splitReason.isEmpty() ? p.name : splitReason + QStringLiteral(", ") + p.name,
                               splitOrder * 1e6 + p.order, corrections);
                return;
            }
            for (const Part& p : parts) s.volumes.push_back({p.name, slicesOf(p.images, normal, positioned)});
            s.slices = s.volumes.front().slices;
            QStringList names;
            for (const Part& p : parts) names << p.name;
            const QString fourD = tr("%1 volumes at the same %2 positions, told apart by %3: opened as one field each (%4).")
                                      .arg(parts.size())
                                      .arg(reference.size())
                                      .arg(parts.front().attribute)
                                      .arg(names.size() <= 4 ? names.join(QStringLiteral("; "))
                                                             : names.mid(0, 3).join(QStringLiteral("; ")) + QStringLiteral("; ..."));
            s.warnings << fourD;
            s.addCorrection(QStringLiteral("4d"), fourD);
            flipPepolar(s, pepolar);
            finishGrid(s, parts.front().images, rowDir, colDir, normal);
            out.push_back(std::move(s));
            return;
        }
    }
    s.slices = slicesOf(images, normal, positioned);
    flipPepolar(s, pepolar);
    finishGrid(s, images, rowDir, colDir, normal);
    out.push_back(std::move(s));
}

QStringList listFiles(const QString& folder) {
    QStringList files;
    QDirIterator it(folder, QDir::Files | QDir::Hidden | QDir::System, QDirIterator::Subdirectories);
    while (it.hasNext()) files << it.next();
    files.sort();
    return files;
}

}  // namespace

ScanResult Importer::scan(const QString& path, JobControl& control) {
    registerDecoders();
    ScanResult result;
    const QFileInfo info(path);
    QStringList files;
    auto isDicomDirName = [](const QString& f) { return QFileInfo(f).fileName().compare(QLatin1String("DICOMDIR"), Qt::CaseInsensitive) == 0; };
    auto scanFolder = [&](const QString& folder) {
        QStringList all = listFiles(folder);
        all.erase(std::remove_if(all.begin(), all.end(), isDicomDirName), all.end());
        return all;
    };
    QString dicomDir;
    if (info.isDir()) {
        const QString candidate = resolveCaseInsensitive(path, {QStringLiteral("DICOMDIR")});
        if (!candidate.isEmpty() && QFileInfo(candidate).isFile())
            dicomDir = candidate;
        else
            files = scanFolder(path);
    } else if (isDicomDirName(path)) {
        dicomDir = path;
    } else if (info.isFile()) {
        files << path;
    } else {
        result.skipped.push_back({path, tr("no such file or folder.")});
        return result;
    }
    if (!dicomDir.isEmpty()) {
        const DicomDirListing listing = readDicomDir(dicomDir);
        // The folder's DICOM files, directory files aside: a DICOMDIR that lists fewer images is
        // partial (or misread), and the files themselves are trusted instead.
        const QString folder = QFileInfo(dicomDir).absolutePath();
        QStringList onDisk = scanFolder(folder);
        QSet<QString> directories;
        for (const QString& d : listing.directoryFiles) directories.insert(QFileInfo(d).canonicalFilePath());
        // Not counted: directory files, DICOMDIR variants (DICOMDIR.BAK, ...), and the files of
        // another file set nested below (a subfolder with a DICOMDIR of its own).
        QStringList otherSets;
        for (const QString& f : listFiles(folder))
            if (isDicomDirName(f) && QFileInfo(f).absolutePath() != QFileInfo(dicomDir).absolutePath())
                otherSets << QFileInfo(f).absolutePath() + QLatin1Char('/');
        int dicomFiles = 0;
        for (const QString& f : onDisk) {
            const QFileInfo fi(f);
            if (directories.contains(fi.canonicalFilePath()) || fi.fileName().startsWith(QLatin1String("DICOMDIR"), Qt::CaseInsensitive)) continue;
            if (std::any_of(otherSets.begin(), otherSets.end(), [&](const QString& set) { return fi.absoluteFilePath().startsWith(set); })) continue;
            dicomFiles += looksLikeDicom(f);
        }
        const int listed = int(listing.images.size());
        const QString nested = listing.directories > 0 ? tr(" through %n directory file(s)", nullptr, listing.directories) : QString();
        if (!listing.error.isEmpty() || listed == 0 || listing.missing > 0 || listed < dicomFiles) {
            result.notes << (!listing.error.isEmpty() ? tr("%1: %2 Scanned the folder instead.").arg(dicomDir, listing.error)
                             : listed == 0            ? tr("%1 lists no images%2; scanned the folder instead.").arg(dicomDir, nested)
                             : listing.missing > 0    ? tr("%1 lists %2 files%3, %4 of them missing; scanned the folder instead.")
                                                         .arg(dicomDir)
                                                         .arg(listing.listed)
                                                         .arg(nested)
                                                         .arg(listing.missing)
                                                   : tr("%1 lists %2 images%3 but the folder holds %4 DICOM files; scanned the folder instead.")
                                                         .arg(dicomDir)
                                                         .arg(listed)
                                                         .arg(nested)
                                                         .arg(dicomFiles));
            files = onDisk;
        } else {
            result.notes << tr("%1 lists %2 images%3.").arg(dicomDir).arg(listed).arg(nested);
            files = listing.images;
        }
    }

    // Headers, read on every core (DCMTK datasets are independent; its dictionary is shared
    // read-only).
    std::vector<std::optional<FileHeader>> headers(std::size_t(files.size()));
    std::vector<QString> reasons(std::size_t(files.size()));
    std::atomic<int> done{0};
    std::atomic<bool> cancelled{false};
    tfd::detail::parallelFor(int(files.size()), tfd::detail::threadCount(), [&](int begin, int end) {
        for (int i = begin; i < end && !cancelled; ++i) {
            const QString& file = files[i];
            const QFileInfo fi(file);
            QString& reason = reasons[std::size_t(i)];
            if (fi.size() == 0)
                reason = tr("empty file (0 bytes).");
            else if (!looksLikeDicom(file))
                reason = tr("not a DICOM file.");
            else
                headers[std::size_t(i)] = readHeader(file, &reason);
            const int n = ++done;
            if (begin == 0) {
                control.setProgress(double(n) / double(files.size()));
                cancelled = control.isCancelled();
            }
        }
    });
    control.throwIfCancelled();

    // Group by study, series UID and series number (exports that give many series one UID keep
    // their numbers apart); localizers and undecodable files are listed, not used.
    struct GroupKey {
        QString study, uid;
        int number;
        bool operator<(const GroupKey& o) const { return std::tie(study, uid, number) < std::tie(o.study, o.uid, o.number); }
    };
    std::map<GroupKey, std::vector<const FileHeader*>> groups;
    std::map<std::pair<QString, QString>, std::set<int>> numbersOfUid;
    for (std::size_t i = 0; i < headers.size(); ++i) {
        if (!headers[i]) {
            result.skipped.push_back({files[qsizetype(i)], reasons[i]});
            continue;
        }
        const FileHeader& h = *headers[i];
        const QString uid = h.seriesUid.isEmpty() ? QStringLiteral("no-uid:") + h.path : h.seriesUid;
        groups[{h.studyUid, uid, h.seriesNumber}].push_back(&h);
        numbersOfUid[{h.studyUid, uid}].insert(h.seriesNumber);
    }
    for (auto& [key, members] : groups) {
        std::vector<Correction> corrections;
        if (const auto& numbers = numbersOfUid[{key.study, key.uid}]; numbers.size() > 1) {
            QStringList list;
            for (int n : numbers) list << QString::number(n);
            corrections.push_back(
                {QStringLiteral("split"),
                 tr("its SeriesInstanceUID is shared by series numbers %1: split by series number.").arg(list.join(QStringLiteral(", ")))});
        }
        const bool allLocalizers = std::all_of(members.begin(), members.end(), [](const FileHeader* h) { return isLocalizer(*h); });
        std::vector<Image> images;
        for (const FileHeader* h : members) {
            if (!allLocalizers && isLocalizer(*h)) {
                result.skipped.push_back({h->path, tr("localizer image (%1) of series %2, left out.").arg(h->imageType).arg(h->seriesNumber)});
                continue;
            }
            if (const MosaicLayout m = mosaicLayout(*h); m.tilesPerRow && h->frames == 1) {
                auto tiles = mosaicTiles(*h, m);
                images.insert(images.end(), tiles.begin(), tiles.end());
            } else {
                for (int f = 0; f < h->frames; ++f) images.push_back(imageOf(*h, f));
            }
        }
        if (images.empty()) continue;
        // What cannot share a volume splits; types of one class on slices that do not share
        // positions (one acquisition, its slices typed by region) merge again.
        std::map<SplitKey, std::vector<Image>> parts;
        for (const Image& im : images) parts[splitKeyOf(im)].push_back(im);
        std::vector<std::pair<SplitKey, std::vector<Image>>> merged;
        for (auto& part : parts) {
            // Named references, not a structured binding: clang 14 cannot capture bindings.
            const SplitKey& splitKey = part.first;
            std::vector<Image>& list = part.second;
            auto same = std::find_if(merged.begin(), merged.end(), [&](const auto& m) {
                const SplitKey& k = m.first;
                if (k.orientation != splitKey.orientation || k.size != splitKey.size || k.echo != splitKey.echo || k.pixels != splitKey.pixels ||
                    typeClass(k.imageType) != typeClass(splitKey.imageType))
                    return false;
                std::vector<Image> both = m.second;
                both.insert(both.end(), list.begin(), list.end());
                const Orientation o = list.front().orientation.value_or(Orientation{1, 0, 0, 0, 1, 0});
                return !sharesPositions(both, normalized(cross(Vec{o[0], o[1], o[2]}, Vec{o[3], o[4], o[5]})), 1e-3);
            });
            if (same == merged.end()) {
                merged.emplace_back(splitKey, std::move(list));
                continue;
            }
            corrections.push_back(
                {QStringLiteral("merged"), tr("image types %1 and %2 on slices that do not overlap: one acquisition, kept together.")
                                               .arg(same->first.imageType, splitKey.imageType)});
            same->second.insert(same->second.end(), list.begin(), list.end());
        }
        const auto largest = std::max_element(merged.begin(), merged.end(),
                                              [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); });
        const SplitKey mainKey = largest->first;
        const std::size_t mainCount = largest->second.size();
        for (std::size_t p = 0; p < merged.size(); ++p) {
            auto& [splitKey, list] = merged[p];
            const bool isMain = &merged[p] == &*largest;
            // A handful of images at another orientation beside a long stack: scouts without
            // the LOCALIZER image type. They are listed, not opened as a series of their own.
            if (!isMain && splitKey.orientation != mainKey.orientation && list.size() <= 3 && mainCount >= 10) {
                for (const Image& im : list)
                    result.skipped.push_back(
                        {im.header->path,
                         tr("image with another orientation than the rest of series %1 (a localizer?), left out.").arg(im.header->seriesNumber)});
                continue;
            }
            Series base = seriesFrom(*list.front().header, {});
            const QString reason = merged.size() > 1 && !isMain ? splitReasonOf(splitKey, mainKey) : QString();
            std::vector<Series> stacks;
            buildStack(base, std::move(list), stacks, reason, double(p), corrections);
            for (Series& s : stacks) result.series.push_back(std::move(s));
        }
    }
    std::stable_sort(result.series.begin(), result.series.end(), [](const Series& a, const Series& b) {
        return std::tie(a.patientId, a.studyDate, a.studyUid, a.seriesNumber, a.seriesUid, a.splitOrder, a.splitReason) <
               std::tie(b.patientId, b.studyDate, b.studyUid, b.seriesNumber, b.seriesUid, b.splitOrder, b.splitReason);
    });
    for (Series& s : result.series)
        if (!s.splitReason.isEmpty()) {
            const QString split = tr("split from series %1: %2.").arg(s.seriesNumber).arg(s.splitReason);
            s.warnings.prepend(split);
            s.corrections.insert(s.corrections.begin(), {QStringLiteral("split"), split});
        }
    control.setProgress(1.0);
    return result;
}

}  // namespace tfd::dicom
