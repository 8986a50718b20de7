// Scanning: files -> headers -> series -> sub-series (split with a reason) -> sorted stacks with
// their grid. Everything here works on headers only.

#include "DicomHeader.h"
#include "Parallel.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcobject.h>
#include <dcmtk/dcmdata/dcvr.h>
#include <dcmtk/dcmdata/dcrledrg.h>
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

namespace tfd::dicom {

using namespace internal;

int Series::fileCount() const { return int(files().size()); }

QStringList Series::files() const {
    QStringList out;
    for (const Slice& s : slices) out << s.file;
    out.removeDuplicates();  // the frames of one multi-frame file share it
    return out;
}

std::size_t Series::byteSize() const {
    return std::size_t(dimensions[0]) * std::size_t(dimensions[1]) * std::size_t(std::max(dimensions[2], 0)) * scalarSize(outputType) *
           std::size_t(format.samplesPerPixel == 3 ? 4 : 1);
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

// One image of a stack before sorting: the header and the frame.
struct Image {
    const FileHeader* header;
    int frame;
    std::optional<Vec> position;
    std::optional<Orientation> orientation;
    std::optional<std::array<double, 2>> pixelSpacing;
    double slope, intercept;
};

Image imageOf(const FileHeader& h, int frame) {
    Image im{&h, frame, h.position, h.orientation, h.pixelSpacing, h.slope, h.intercept};
    if (frame < int(h.frameGeometry.size())) {
        const FrameGeometry& g = h.frameGeometry[std::size_t(frame)];
        if (g.position) im.position = g.position;
        if (g.orientation) im.orientation = g.orientation;
        if (g.pixelSpacing) im.pixelSpacing = g.pixelSpacing;
        if (g.slope) im.slope = *g.slope;
        if (g.intercept) im.intercept = *g.intercept;
    }
    return im;
}

QString orientationKey(const std::optional<Orientation>& o) {
    if (!o) return QStringLiteral("none");
    QStringList parts;
    for (double v : *o) parts << QString::number(std::round(v * 1000.0) / 1000.0 + 0.0, 'f', 3);
    return parts.join(QLatin1Char('\\'));
}

// What may differ between images of one SeriesInstanceUID that cannot share a volume. The
// first field that differs from the largest group names the split.
struct SplitKey {
    QString orientation, size, echo, imageType, pixels;
    bool operator<(const SplitKey& o) const {
        return std::tie(orientation, size, echo, imageType, pixels) < std::tie(o.orientation, o.size, o.echo, o.imageType, o.pixels);
    }
};

SplitKey splitKeyOf(const Image& im) {
    const PixelFormat& f = im.header->format;
    return {orientationKey(im.orientation), QStringLiteral("%1x%2").arg(f.columns).arg(f.rows), QString::number(im.header->echoNumber),
            im.header->imageType,
            QStringLiteral("%1 %2 %3 %4").arg(f.samplesPerPixel).arg(f.bitsAllocated).arg(f.isSigned).arg(f.photometric)};
}

QString splitReasonOf(const SplitKey& key, const SplitKey& main) {
    if (key.orientation != main.orientation) return tr("its images have another orientation (%1)").arg(key.orientation);
    if (key.size != main.size) return tr("its images have another size (%1 instead of %2)").arg(key.size, main.size);
    if (key.echo != main.echo) return tr("echo number %1").arg(key.echo);
    if (key.imageType != main.imageType) return tr("image type %1").arg(key.imageType);
    return tr("another pixel format (%1)").arg(key.pixels);
}

bool isLocalizer(const FileHeader& h) {
    return h.imageType.contains(QLatin1String("LOCALIZER")) || h.imageType.contains(QLatin1String("SCOUT"));
}

// Splits images that share positions by the first attribute that makes every position unique
// within each part (time or phase), or returns an empty list.
std::vector<std::pair<QString, std::vector<Image>>> splitDuplicates(const std::vector<Image>& images, const Vec& normal, double tolerance) {
    struct Attribute {
        QString name;
        std::function<double(const FileHeader&, int frame)> value;
    };
    const std::vector<Attribute> attributes = {
        {tr("temporal position"), [](const FileHeader& h, int) { return double(h.temporalPosition); }},
        {tr("trigger time"), [](const FileHeader& h, int) { return h.hasTriggerTime ? h.triggerTime : 0.0; }},
        {tr("acquisition number"), [](const FileHeader& h, int) { return double(h.acquisitionNumber); }},
    };
    for (const Attribute& a : attributes) {
        std::map<double, std::vector<Image>> parts;
        for (const Image& im : images) parts[a.value(*im.header, im.frame)].push_back(im);
        if (parts.size() < 2) continue;
        bool unique = true;
        for (auto& [value, part] : parts) {
            std::vector<double> offsets;
            for (const Image& im : part) offsets.push_back(im.position ? dot(*im.position, normal) : 0.0);
            std::sort(offsets.begin(), offsets.end());
            for (std::size_t i = 1; i < offsets.size() && unique; ++i) unique = offsets[i] - offsets[i - 1] > tolerance;
        }
        if (!unique) continue;
        std::vector<std::pair<QString, std::vector<Image>>> out;
        for (auto& [value, part] : parts) out.emplace_back(QStringLiteral("%1 %2").arg(a.name).arg(value), std::move(part));
        return out;
    }
    return {};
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

// Sorts a stack along its normal, checks spacing, gaps, duplicates and tilt, and sets the grid.
void buildStack(Series& s, std::vector<Image> images, std::vector<Series>& out, const QString& splitReason);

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
    s.seriesDate = h.seriesDate;
    s.seriesNumber = h.seriesNumber;
    s.splitReason = splitReason;
    s.format = h.format;
    s.windows = h.windows;
    return s;
}

void finishGrid(Series& s, const std::vector<Image>& sorted, const Vec& rowDir, const Vec& colDir, const Vec& normal) {
    const PixelFormat& f = s.format;
    const Image& first = sorted.front();
    const std::array<double, 2> px = first.pixelSpacing.value_or(std::array<double, 2>{1.0, 1.0});
    if (!first.pixelSpacing) s.warnings << tr("no pixel spacing in the header: 1 mm assumed.");
    const int n = int(sorted.size());
    double zSpacing = first.header->sliceThickness > 0 ? first.header->sliceThickness : 1.0;
    if (n > 1) {
        std::vector<double> steps;
        for (int i = 1; i < n; ++i) steps.push_back(sorted[std::size_t(i)].position ? s.slices[std::size_t(i)].offset - s.slices[std::size_t(i - 1)].offset : zSpacing);
        std::vector<double> sortedSteps = steps;
        std::nth_element(sortedSteps.begin(), sortedSteps.begin() + std::ptrdiff_t(sortedSteps.size() / 2), sortedSteps.end());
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
                gaps << tr("%1 mm between slices %2 and %3 (about %4 missing)").arg(step, 0, 'f', 2).arg(i + 1).arg(i + 2).arg(std::lround(ratio) - 1);
        }
        if (uneven) {
            const double length = s.slices.back().offset - s.slices.front().offset;
            const int count = std::max(2, int(std::lround(length / median)) + 1);
            // Interpolating more slices than there are is inventing data: refuse, and say why.
            if (count > 2 * n + 2) {
                s.refusal = tr("its %1 slices are too sparse for an even grid (%2); resampling would invent %3 of %4 slices.")
                                .arg(n).arg(gaps.isEmpty() ? tr("uneven spacing") : gaps.join(QStringLiteral("; "))).arg(count - n).arg(count);
                s.warnings << s.refusal;
            }
            zSpacing = length / double(count - 1);
            s.resampleEvenly = true;
            s.warnings << (gaps.isEmpty() ? tr("uneven slice spacing (median %1 mm)").arg(median, 0, 'f', 3)
                                          : tr("missing slices: %1").arg(gaps.join(QStringLiteral("; "))));
            s.warnings << tr("resampled to an even grid of %1 slices %2 mm apart (linear interpolation along the normal).").arg(count).arg(zSpacing, 0, 'f', 3);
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
                s.warnings << (stated != 0.0 ? tr("gantry tilt of %1 degrees (the header says %2)").arg(s.tiltDegrees, 0, 'f', 2).arg(stated)
                                             : tr("gantry tilt of %1 degrees found in the slice positions").arg(s.tiltDegrees, 0, 'f', 2));
                s.warnings << tr("resampled to an orthogonal grid (each slice shifted in its plane).");
            }
        }
        if (zSpacing <= 0) zSpacing = 1.0;
    }
    if (s.dimensions[2] == 0) s.dimensions = {f.columns, f.rows, n};
    s.spacing = {px[1], px[0], zSpacing};  // PixelSpacing is row spacing (y), then column spacing (x)
    s.origin = first.position.value_or(Vec{0, 0, 0});
    for (int row = 0; row < 3; ++row) {
        s.direction[std::size_t(row * 3 + 0)] = rowDir[std::size_t(row)];
        s.direction[std::size_t(row * 3 + 1)] = colDir[std::size_t(row)];
        s.direction[std::size_t(row * 3 + 2)] = normal[std::size_t(row)];
    }
    s.outputType = outputTypeOf(f, s.slices);
    if (f.photometric == QLatin1String("MONOCHROME1")) s.warnings << tr("MONOCHROME1: low values are white; shown inverted, data kept as stored.");
    if (f.samplesPerPixel == 3) s.warnings << tr("colour (%1): opened as luminance with red, green and blue fields.").arg(f.photometric);
}

void buildStack(Series& base, std::vector<Image> images, std::vector<Series>& out, const QString& splitReason) {
    Series s = base;
    s.splitReason = splitReason;
    const Image& first = images.front();
    Vec rowDir{1, 0, 0}, colDir{0, 1, 0};
    const bool positioned = std::all_of(images.begin(), images.end(), [](const Image& im) { return im.position && im.orientation; });
    if (first.orientation) {
        const Orientation& o = *first.orientation;
        rowDir = normalized({o[0], o[1], o[2]});
        colDir = normalized({o[3], o[4], o[5]});
    }
    const Vec normal = normalized(cross(rowDir, colDir));
    if (positioned) {
        std::stable_sort(images.begin(), images.end(), [&](const Image& a, const Image& b) { return dot(*a.position, normal) < dot(*b.position, normal); });
    } else {
        std::stable_sort(images.begin(), images.end(), [](const Image& a, const Image& b) {
            return std::tie(a.header->instanceNumber, a.frame) < std::tie(b.header->instanceNumber, b.frame);
        });
        if (images.size() > 1) s.warnings << tr("no slice positions: stacked by instance number and frame.");
    }
    for (const Image& im : images)
        s.slices.push_back({im.header->path, im.frame, im.position.value_or(Vec{0, 0, 0}), positioned ? dot(*im.position, normal) : 0.0, im.slope, im.intercept});
    if (positioned && images.size() > 1) {
        // Duplicate positions: time or phase series, split by the attribute that tells them apart.
        const double extent = s.slices.back().offset - s.slices.front().offset;
        const double tolerance = std::max(1e-4, 1e-4 * std::abs(extent));
        int duplicates = 0;
        for (std::size_t i = 1; i < s.slices.size(); ++i) duplicates += s.slices[i].offset - s.slices[i - 1].offset <= tolerance;
        if (duplicates > 0) {
            auto parts = splitDuplicates(images, normal, tolerance);
            if (!parts.empty()) {
                for (auto& [reason, part] : parts)
                    buildStack(base, std::move(part), out, splitReason.isEmpty() ? reason : splitReason + QStringLiteral(", ") + reason);
                return;
            }
            s.refusal = tr("%1 of its %2 images share a position with another, and no time, trigger or acquisition attribute tells them apart.")
                            .arg(duplicates).arg(s.slices.size());
            s.warnings << s.refusal;
            s.dimensions = {s.format.columns, s.format.rows, int(s.slices.size())};
            out.push_back(std::move(s));
            return;
        }
    }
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
    auto scanFolder = [&](const QString& folder) {
        QStringList all = listFiles(folder);
        all.erase(std::remove_if(all.begin(), all.end(), [](const QString& f) { return QFileInfo(f).fileName().compare(QLatin1String("DICOMDIR"), Qt::CaseInsensitive) == 0; }),
                  all.end());
        return all;
    };
    QString dicomDir;
    if (info.isDir()) {
        const QString candidate = resolveCaseInsensitive(path, {QStringLiteral("DICOMDIR")});
        if (!candidate.isEmpty() && QFileInfo(candidate).isFile()) dicomDir = candidate;
        else files = scanFolder(path);
    } else if (info.fileName().compare(QLatin1String("DICOMDIR"), Qt::CaseInsensitive) == 0) {
        dicomDir = path;
    } else if (info.isFile()) {
        files << path;
    } else {
        result.skipped.push_back({path, tr("no such file or folder.")});
        return result;
    }
    if (!dicomDir.isEmpty()) {
        int listed = 0, missing = 0;
        QString error;
        files = readDicomDir(dicomDir, &listed, &missing, &error);
        if (!error.isEmpty() || listed == 0 || missing > 0) {
            // Broken or partial DICOMDIRs are common on CD exports: trust the files instead.
            result.notes << (!error.isEmpty() ? tr("%1: %2 Scanned the folder instead.").arg(dicomDir, error)
                             : listed == 0   ? tr("%1 lists no images; scanned the folder instead.").arg(dicomDir)
                                             : tr("%1 lists %2 files, %3 of them missing; scanned the folder instead.").arg(dicomDir).arg(listed).arg(missing));
            files = scanFolder(QFileInfo(dicomDir).absolutePath());
        } else {
            result.notes << tr("%1 lists %2 images.").arg(dicomDir).arg(listed);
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
            if (fi.size() == 0) reason = tr("empty file (0 bytes).");
            else if (!looksLikeDicom(file)) reason = tr("not a DICOM file.");
            else headers[std::size_t(i)] = readHeader(file, &reason);
            const int n = ++done;
            if (begin == 0) {
                control.setProgress(double(n) / double(files.size()));
                cancelled = control.isCancelled();
            }
        }
    });
    control.throwIfCancelled();

    // Group by study and series UID; localizers and undecodable files are listed, not used.
    std::map<std::pair<QString, QString>, std::vector<const FileHeader*>> groups;
    for (std::size_t i = 0; i < headers.size(); ++i) {
        if (!headers[i]) {
            result.skipped.push_back({files[qsizetype(i)], reasons[i]});
            continue;
        }
        const FileHeader& h = *headers[i];
        const QString uid = h.seriesUid.isEmpty() ? QStringLiteral("no-uid:") + h.path : h.seriesUid;
        groups[{h.studyUid, uid}].push_back(&h);
    }
    for (auto& [key, members] : groups) {
        const bool allLocalizers = std::all_of(members.begin(), members.end(), [](const FileHeader* h) { return isLocalizer(*h); });
        std::vector<Image> singles;
        std::vector<const FileHeader*> multiFrame;
        for (const FileHeader* h : members) {
            if (!allLocalizers && isLocalizer(*h)) {
                result.skipped.push_back({h->path, tr("localizer image (%1) of series %2, left out.").arg(h->imageType).arg(h->seriesNumber)});
                continue;
            }
            if (h->frames > 1) multiFrame.push_back(h);
            else singles.push_back(imageOf(*h, 0));
        }
        for (const FileHeader* h : multiFrame) {
            Series base = seriesFrom(*h, {});
            std::vector<Image> frames;
            for (int f = 0; f < h->frames; ++f) frames.push_back(imageOf(*h, f));
            std::vector<Series> stacks;
            buildStack(base, std::move(frames), stacks, multiFrame.size() + (singles.empty() ? 0 : 1) > 1 ? tr("multi-frame file %1").arg(QFileInfo(h->path).fileName()) : QString());
            for (Series& s : stacks) result.series.push_back(std::move(s));
        }
        if (singles.empty()) continue;
        std::map<SplitKey, std::vector<Image>> parts;
        for (const Image& im : singles) parts[splitKeyOf(im)].push_back(im);
        const auto largest = std::max_element(parts.begin(), parts.end(), [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); });
        const SplitKey mainKey = largest->first;
        const std::size_t mainCount = largest->second.size();
        for (auto& [splitKey, images] : parts) {
            const bool isMain = splitKey.orientation == mainKey.orientation && !(mainKey < splitKey) && !(splitKey < mainKey);
            // A handful of images at another orientation beside a long stack: scouts without
            // the LOCALIZER image type. They are listed, not opened as a series of their own.
            if (!isMain && splitKey.orientation != mainKey.orientation && images.size() <= 3 && mainCount >= 10) {
                for (const Image& im : images)
                    result.skipped.push_back({im.header->path, tr("image with another orientation than the rest of series %1 (a localizer?), left out.").arg(im.header->seriesNumber)});
                continue;
            }
            Series base = seriesFrom(*images.front().header, {});
            const QString reason = parts.size() > 1 && !isMain ? splitReasonOf(splitKey, mainKey) : QString();
            std::vector<Series> stacks;
            buildStack(base, std::move(images), stacks, reason);
            for (Series& s : stacks) result.series.push_back(std::move(s));
        }
    }
    std::stable_sort(result.series.begin(), result.series.end(), [](const Series& a, const Series& b) {
        return std::tie(a.patientId, a.studyDate, a.studyUid, a.seriesNumber, a.seriesUid, a.splitReason) <
               std::tie(b.patientId, b.studyDate, b.studyUid, b.seriesNumber, b.seriesUid, b.splitReason);
    });
    for (Series& s : result.series)
        if (!s.splitReason.isEmpty()) s.warnings.prepend(tr("split from series %1: %2.").arg(s.seriesNumber).arg(s.splitReason));
    control.setProgress(1.0);
    return result;
}

}  // namespace tfd::dicom
