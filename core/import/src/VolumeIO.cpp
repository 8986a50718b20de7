#include "tfd/VolumeIO.h"
#include "tfd/DicomImport.h"
#include "tfd/SamplePhantom.h"

#include "MemoryCheck.h"
#include "ResearchFormats.h"
#include "VtkFormats.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QRegularExpression>

#include <cmath>
#include <map>

namespace tfd {

namespace {
const QString kSamplePrefix = QStringLiteral("sample:");
const QString kDicomSeriesPrefix = QStringLiteral("dicom-series:");
const QString kFieldsPrefix = QStringLiteral("fields:");
const QString kRawPrefix = QStringLiteral("raw:");
const QString kReducePrefix = QStringLiteral("reduce:");

// "reduce:N:SOURCE": the factor (1 or more) and the source; nullopt when it is not that form.
std::optional<std::pair<int, QString>> reducedForm(const QString& source) {
    if (!source.startsWith(kReducePrefix)) return std::nullopt;
    const qsizetype colon = source.indexOf(QLatin1Char(':'), kReducePrefix.size());
    bool ok = false;
    const int factor = colon > 0 ? source.mid(kReducePrefix.size(), colon - kReducePrefix.size()).toInt(&ok) : 0;
    if (!ok || factor < 1) return std::pair<int, QString>{0, QString()};
    return std::pair<int, QString>{factor, source.mid(colon + 1)};
}

const QString kBoxPrefix = QStringLiteral("box:");

// "box:x0,x1,y0,y1,z0,z1:SOURCE": the box and the source; nullopt when it is not that form, an
// empty source when the six numbers are not whole numbers.
std::optional<std::pair<std::array<int, 6>, QString>> boxForm(const QString& source) {
    if (!source.startsWith(kBoxPrefix)) return std::nullopt;
    const qsizetype colon = source.indexOf(QLatin1Char(':'), kBoxPrefix.size());
    const QStringList numbers = source.mid(kBoxPrefix.size(), colon - kBoxPrefix.size()).split(QLatin1Char(','));
    std::array<int, 6> box{};
    if (colon < 0 || numbers.size() != 6) return std::pair<std::array<int, 6>, QString>{box, QString()};
    for (int i = 0; i < 6; ++i) {
        bool ok = false;
        box[std::size_t(i)] = numbers[i].trimmed().toInt(&ok);
        if (!ok) return std::pair<std::array<int, 6>, QString>{box, QString()};
    }
    return std::pair<std::array<int, 6>, QString>{box, source.mid(colon + 1)};
}

bool hasSuffix(const QString& path, std::initializer_list<const char*> suffixes) {
    for (const char* s : suffixes)
        if (path.endsWith(QLatin1String(s), Qt::CaseInsensitive)) return true;
    return false;
}

QString dimsText(const Volume::Dimensions& d) { return QStringLiteral("%1x%2x%3").arg(d[0]).arg(d[1]).arg(d[2]); }

// A scan's series with the most images: what "open this folder" means without a choice.
int largestSeries(const dicom::ScanResult& scan) {
    int best = -1;
    for (int i = 0; i < int(scan.series.size()); ++i) {
        const auto& s = scan.series[std::size_t(i)];
        if (!s.refusal.isEmpty()) continue;
        if (best < 0 || s.slices.size() > scan.series[std::size_t(best)].slices.size()) best = i;
    }
    return best;
}

}  // namespace

QString VolumeIO::sampleSource(int size) { return size > 0 ? kSamplePrefix + QString::number(size) : kSamplePrefix; }

bool VolumeIO::isSample(const QString& source) { return source.startsWith(kSamplePrefix); }

QString VolumeIO::dicomSeriesSource(const QString& path, int series, int volume) {
    return kDicomSeriesPrefix + QString::number(series) + (volume >= 0 ? QStringLiteral(".%1").arg(volume) : QString()) + QLatin1Char(':') + path;
}

QString VolumeIO::fieldsSource(const QStringList& paths) { return kFieldsPrefix + paths.join(QLatin1Char('|')); }

QString VolumeIO::reducedSource(const QString& source, int factor) { return kReducePrefix + QString::number(factor) + QLatin1Char(':') + source; }

QString VolumeIO::unreducedSource(const QString& source) {
    const auto reduced = reducedForm(source);
    return reduced && !reduced->second.isEmpty() ? reduced->second : source;
}

QString VolumeIO::boxSource(const QString& source, const std::array<int, 6>& box) {
    // A reduction asked for applies to the box: reduce:N:box:...:FILE.
    if (const auto reduced = reducedForm(source); reduced && !reduced->second.isEmpty())
        return reducedSource(boxSource(reduced->second, box), reduced->first);
    QStringList numbers;
    for (int v : box) numbers << QString::number(v);
    return kBoxPrefix + numbers.join(QLatin1Char(',')) + QLatin1Char(':') + source;
}

bool VolumeIO::canReadBox(const QString& source) {
    if (const auto reduced = reducedForm(source)) return canReadBox(reduced->second);
    if (source.startsWith(kBoxPrefix)) return false;  // a box of a box: the caller composes the indices
    if (RawParameters::fromSource(source, nullptr)) return true;
    if (isSample(source) || source.startsWith(kFieldsPrefix) || source.startsWith(kDicomSeriesPrefix)) return false;
    const QFileInfo info(source);
    return info.isFile() && hasSuffix(source, {".nrrd", ".nhdr", ".mha", ".mhd", ".raw", ".raw.gz", ".img", ".dat", ".vol"});
}

QString VolumeIO::pathOf(const QString& source) {
    if (const auto reduced = reducedForm(source)) return pathOf(reduced->second);
    if (const auto boxed = boxForm(source)) return pathOf(boxed->second);
    if (isSample(source)) return {};
    if (source.startsWith(kDicomSeriesPrefix)) return source.mid(source.indexOf(QLatin1Char(':'), kDicomSeriesPrefix.size()) + 1);
    if (source.startsWith(kFieldsPrefix)) return source.mid(kFieldsPrefix.size()).split(QLatin1Char('|')).value(0);
    QString path;
    if (RawParameters::fromSource(source, &path)) return path;
    return source;
}

// --- raw parameters ---------------------------------------------------------------------------

QString RawParameters::toSource(const QString& path) const {
    return kRawPrefix +
           QStringLiteral("%1:%2:%3:%4:%5x%6x%7:")
               .arg(dimsText(dimensions), scalarTypeName(type), bigEndian ? QStringLiteral("big") : QStringLiteral("little"))
               .arg(headerBytes)
               .arg(spacing[0], 0, 'g', 17)
               .arg(spacing[1], 0, 'g', 17)
               .arg(spacing[2], 0, 'g', 17) +
           path;
}

std::optional<RawParameters> RawParameters::fromSource(const QString& source, QString* path) {
    if (!source.startsWith(kRawPrefix)) return std::nullopt;
    static const QRegularExpression form(
        QStringLiteral("^raw:(\\d+)x(\\d+)x(\\d+):(\\w+):(big|little):(-?\\d+):([0-9.eE+-]+)x([0-9.eE+-]+)x([0-9.eE+-]+):(.+)\\z"),
        QRegularExpression::DotMatchesEverythingOption);
    const auto m = form.match(source);
    if (!m.hasMatch()) return std::nullopt;
    RawParameters p;
    for (int i = 0; i < 3; ++i) p.dimensions[std::size_t(i)] = m.captured(1 + i).toInt();
    const auto type = scalarTypeFromName(m.captured(4));
    if (!type) return std::nullopt;
    p.type = *type;
    p.bigEndian = m.captured(5) == QLatin1String("big");
    p.headerBytes = m.captured(6).toLongLong();
    for (int i = 0; i < 3; ++i) p.spacing[std::size_t(i)] = m.captured(7 + i).toDouble();
    if (path) *path = m.captured(10);
    return p;
}

RawParameters RawParameters::guessFromName(const QString& fileName, qint64 fileSize, bool* complete) {
    RawParameters p;
    const QString name = QFileInfo(fileName).fileName().toLower();
    static const QRegularExpression dims(QStringLiteral("(\\d+)x(\\d+)x(\\d+)(?!\\.?\\d*mm)"));
    static const QRegularExpression spacing(QStringLiteral("(\\d+(?:\\.\\d+)?)x(\\d+(?:\\.\\d+)?)x(\\d+(?:\\.\\d+)?)mm"));
    static const QRegularExpression token(QStringLiteral("[a-z0-9]+"));
    bool haveDims = false, haveType = false;
    // The dimensions are the first whole-number triple not followed by "mm" (that is a spacing).
    if (const auto m = dims.match(name); m.hasMatch()) {
        // Up to 10^6 per axis (more is not a volume's size; toInt() would also overflow).
        haveDims = true;
        for (int i = 0; i < 3; ++i) {
            const int v = m.captured(1 + i).size() <= 7 ? m.captured(1 + i).toInt() : 0;
            p.dimensions[std::size_t(i)] = v;
            haveDims = haveDims && v >= 1 && v <= 1000000;
        }
        if (!haveDims) p.dimensions = {0, 0, 0};
    }
    if (const auto s = spacing.match(name); s.hasMatch())
        for (int i = 0; i < 3; ++i) p.spacing[std::size_t(i)] = std::max(1e-6, s.captured(1 + i).toDouble());
    static const std::map<QString, ScalarType> types = {
        {"uint8", ScalarType::UInt8},     {"uchar", ScalarType::UInt8}, {"u8", ScalarType::UInt8},      {"8bit", ScalarType::UInt8},
        {"int8", ScalarType::Int8},       {"char", ScalarType::Int8},   {"i8", ScalarType::Int8},       {"uint16", ScalarType::UInt16},
        {"ushort", ScalarType::UInt16},   {"u16", ScalarType::UInt16},  {"16bit", ScalarType::UInt16},  {"int16", ScalarType::Int16},
        {"short", ScalarType::Int16},     {"i16", ScalarType::Int16},   {"uint32", ScalarType::UInt32}, {"u32", ScalarType::UInt32},
        {"int32", ScalarType::Int32},     {"int", ScalarType::Int32},   {"i32", ScalarType::Int32},     {"float", ScalarType::Float32},
        {"float32", ScalarType::Float32}, {"f32", ScalarType::Float32}};
    auto tokens = token.globalMatch(name);
    while (tokens.hasNext()) {
        const QString t = tokens.next().captured(0);
        if (auto found = types.find(t); found != types.end() && !haveType) p.type = found->second, haveType = true;
        if (t == QLatin1String("be") || t == QLatin1String("big") || t == QLatin1String("msb")) p.bigEndian = true;
    }
    // At most 10^18 voxels here, so the product fits (the reader limits real volumes further).
    const qint64 voxels = haveDims ? qint64(p.dimensions[0]) * p.dimensions[1] * p.dimensions[2] : 0;
    if (haveDims && !haveType && fileSize > 0 && voxels > 0 && fileSize % voxels == 0) {
        const qint64 perVoxel = fileSize / voxels;
        if (perVoxel == 1)
            p.type = ScalarType::UInt8, haveType = true;
        else if (perVoxel == 2)
            p.type = ScalarType::UInt16, haveType = false;  // signed or not: ask
        else if (perVoxel == 4)
            p.type = ScalarType::Float32, haveType = false;
    }
    bool sizeMatches = true;
    if (haveDims && haveType && fileSize > 0) {
        const double bytes = double(voxels) * double(scalarSize(p.type));
        sizeMatches = double(fileSize) >= bytes;
        if (double(fileSize) > bytes) p.headerBytes = -1;  // a header before the voxels: skip from the end
    }
    if (complete) *complete = haveDims && haveType && sizeMatches && voxels > 0;
    return p;
}

// --- opening ----------------------------------------------------------------------------------

std::shared_ptr<Volume> VolumeIO::open(const QString& source, JobControl& control, QString* error) {
    if (const auto reduced = reducedForm(source)) {
        if (reduced->first < 1 || reduced->second.isEmpty()) {
            if (error) *error = tr("%1: a reduced copy is asked for as reduce:N:SOURCE, N a whole number from 1.").arg(source);
            return nullptr;
        }
        return openBoxed(reduced->second, reduced->first, control, error);
    }
    return openBoxed(source, 0, control, error);
}

std::shared_ptr<Volume> VolumeIO::openBoxed(const QString& source, int reduce, JobControl& control, QString* error) {
    const auto boxed = boxForm(source);
    if (!boxed) return openReduced(source, reduce, control, error);
    if (boxed->second.isEmpty()) {
        if (error) *error = tr("%1: a sub-volume is asked for as box:x0,x1,y0,y1,z0,z1:SOURCE, six whole numbers.").arg(source);
        return nullptr;
    }
    return openReduced(boxed->second, reduce, control, error, boxed->first);
}

std::shared_ptr<Volume> VolumeIO::openReduced(const QString& source, int reduce, JobControl& control, QString* error,
                                              const std::optional<std::array<int, 6>>& box) {
    auto fail = [&](const QString& why) -> std::shared_ptr<Volume> {
        if (error) *error = why;
        return nullptr;
    };
    if (box && !canReadBox(source))
        return fail(tr("%1: a sub-volume is read from raw, NRRD and MetaImage files; open this one whole and use Crop to Box.").arg(source));
    // Only the raw layouts stream: raw files, NRRD and MetaImage (raw or gzip).
    auto refuse = [&](const QString& path) {
        return fail(tr("%1: a reduced copy is read from raw, NRRD, MetaImage and .vti files; open this one whole.").arg(path));
    };
    try {
        if (isSample(source)) {
            bool ok = true;
            const QString arg = source.mid(kSamplePrefix.size());
            const int size = arg.isEmpty() ? SamplePhantom::kDefaultSize : arg.toInt(&ok);
            if (!ok || size < 8 || size > 1024) return fail(tr("The sample size \"%1\" must be a whole number from 8 to 1024.").arg(arg));
            control.setProgress(0.0);
            auto volume = SamplePhantom::create(size);
            control.setProgress(1.0);
            return volume;
        }
        if (source.startsWith(kFieldsPrefix)) {
            const QStringList paths = source.mid(kFieldsPrefix.size()).split(QLatin1Char('|'), Qt::SkipEmptyParts);
            if (paths.isEmpty()) return fail(tr("No files given for a multi-field volume."));
            std::shared_ptr<Volume> combined;
            for (int i = 0; i < paths.size(); ++i) {
                ScaledJobControl part(control, double(i) / double(paths.size()), double(i + 1) / double(paths.size()));
                auto v = open(paths[i], part, error);
                if (!v) return nullptr;
                if (!combined) {
                    combined = v;
                    combined->description = tr("%1 fields").arg(paths.size());
                    continue;
                }
                if (v->dimensions() != combined->dimensions())
                    return fail(tr("%1 is %2 voxels, but %3 is %4: the fields of one volume must share a grid.")
                                    .arg(paths[i], dimsText(v->dimensions()), paths[0], dimsText(combined->dimensions())));
                for (int a = 0; a < 3; ++a)
                    if (std::abs(v->spacing()[std::size_t(a)] - combined->spacing()[std::size_t(a)]) > 1e-4 * combined->spacing()[std::size_t(a)]) {
                        combined->warnings << tr("%1 has another voxel spacing than %2; the first file's geometry is used.").arg(paths[i], paths[0]);
                        break;
                    }
                while (v->fieldCount() > 0) combined->adoptField(v->takeField(0));
            }
            return combined;
        }
        QString rawPath;
        if (auto raw = RawParameters::fromSource(source, &rawPath)) return io::readRaw(rawPath, *raw, control, error, reduce, box);
        if (reduce > 1 && (isSample(source) || source.startsWith(kFieldsPrefix))) return refuse(source);
        if (source.startsWith(kDicomSeriesPrefix)) {
            if (reduce > 1) return refuse(source);
            const qsizetype colon = source.indexOf(QLatin1Char(':'), kDicomSeriesPrefix.size());
            bool ok = false, okVolume = true;
            const QString number = source.mid(kDicomSeriesPrefix.size(), colon - kDicomSeriesPrefix.size());
            const int index = number.section(QLatin1Char('.'), 0, 0).toInt(&ok);
            const int volumeIndex = number.contains(QLatin1Char('.')) ? number.section(QLatin1Char('.'), 1, 1).toInt(&okVolume) : -1;
            const QString path = source.mid(colon + 1);
            if (colon < 0 || !ok || !okVolume) return fail(tr("%1: not a DICOM series source (dicom-series:N[.V]:PATH).").arg(source));
            ScaledJobControl scanPart(control, 0.0, 0.1);
            const auto scan = dicom::Importer::scan(path, scanPart);
            if (index < 0 || index >= int(scan.series.size()))
                return fail(tr("%1: there is no series %2 (the scan found %3).").arg(path).arg(index).arg(scan.series.size()));
            ScaledJobControl loadPart(control, 0.1, 1.0);
            return dicom::Importer::load(scan.series[std::size_t(index)], loadPart, error, volumeIndex);
        }
        const QFileInfo info(source);
        if (!info.exists()) return fail(tr("%1: no such file or folder.").arg(source));
        if (!info.isReadable()) return fail(tr("%1: the file cannot be read (permission denied).").arg(source));
        if (info.isFile() && info.size() == 0) return fail(tr("%1: the file is empty (0 bytes).").arg(source));
        const QString suffix = info.suffix().toLower();
        if (suffix == QLatin1String("nrrd") || suffix == QLatin1String("nhdr")) return io::readNrrd(source, control, error, reduce, box);
        if (suffix == QLatin1String("mha") || suffix == QLatin1String("mhd")) return io::readMetaImage(source, control, error, reduce, box);
        if (reduce > 1 && !hasSuffix(source, {".raw", ".img", ".dat", ".vol", ".vti"})) return refuse(source);
        if (hasSuffix(source, {".nii", ".nii.gz", ".hdr"})) return io::readNifti(source, control, error);
        if (suffix == QLatin1String("vti")) return io::readVti(source, control, error, reduce);
        if (suffix == QLatin1String("vtk")) return io::readLegacyVtk(source, control, error);
        if (info.isDir() || dicom::Importer::canOpen(source)) {
            ScaledJobControl scanPart(control, 0.0, 0.1);
            const auto scan = dicom::Importer::scan(source, scanPart);
            const int index = largestSeries(scan);
            if (index < 0 && scan.series.empty() && scan.skipped.size() == 1)
                return fail(tr("%1: %2").arg(scan.skipped.front().file, scan.skipped.front().reason));
            if (index < 0) {
                QStringList reasons;
                for (const auto& s : scan.series) reasons << tr("series %1: %2").arg(s.seriesNumber).arg(s.refusal);
                for (const auto& s : scan.skipped) {
                    if (reasons.size() >= 3) break;
                    reasons << tr("%1: %2").arg(QFileInfo(s.file).fileName(), s.reason);
                }
                return fail(scan.skipped.size() + scan.series.size() == 0 ? tr("%1: no files in it.").arg(source)
                                                                          : tr("%1: no DICOM series that can be opened (%2 files skipped). %3")
                                                                                .arg(source)
                                                                                .arg(scan.skipped.size())
                                                                                .arg(reasons.join(QStringLiteral("; "))));
            }
            ScaledJobControl loadPart(control, 0.1, 1.0);
            auto volume = dicom::Importer::load(scan.series[std::size_t(index)], loadPart, error);
            if (volume && scan.series.size() > 1)
                volume->warnings.prepend(tr("%1 series found; opened series %2 (the largest). Choose another in the DICOM browser or with --series.")
                                             .arg(scan.series.size())
                                             .arg(index));
            if (volume && !scan.skipped.empty()) volume->warnings << tr("%1 files skipped (see tfdesigner-cli info).").arg(scan.skipped.size());
            return volume;
        }
        bool complete = false;
        const RawParameters guess = RawParameters::guessFromName(source, info.size(), &complete);
        if (suffix == QLatin1String("raw") || suffix == QLatin1String("img") || suffix == QLatin1String("dat") || suffix == QLatin1String("vol") ||
            complete) {
            if (complete) return io::readRaw(source, guess, control, error, reduce, box);
            return fail(tr("%1: a raw file whose name does not give its dimensions and type (e.g. name_256x256x128_uint8.raw); "
                           "open it with the raw dialog or give --raw WxHxD:TYPE.")
                            .arg(source));
        }
        return fail(tr("%1: not a volume this program reads (NRRD, MetaImage, NIfTI, VTK, DICOM or raw).").arg(source));
    } catch (const VolumeError& e) {
        return fail(tr("%1: %2").arg(source, QString::fromUtf8(e.what())));
    } catch (const io::MemoryError& e) {
        return fail(e.message);
    } catch (const std::bad_alloc&) {
        return fail(tr("%1: not enough memory to hold the volume.").arg(source));
    }
}

bool VolumeIO::write(const Volume& volume, const QString& path, QString* error) {
    if (hasSuffix(path, {".nii", ".nii.gz"})) return io::writeNifti(volume, path, error);
    if (hasSuffix(path, {".nrrd", ".nhdr"})) return io::writeNrrd(volume, path, error);
    if (hasSuffix(path, {".mha", ".mhd"})) return io::writeMetaImage(volume, path, error);
    if (hasSuffix(path, {".vti"})) return io::writeVti(volume, path, error);
    if (error) *error = tr("%1: choose .nrrd, .nhdr, .mha, .mhd, .nii, .nii.gz or .vti.").arg(path);
    return false;
}

QStringList VolumeIO::nameFilters() {
    return {tr("Volumes (*.nrrd *.nhdr *.mha *.mhd *.nii *.nii.gz *.hdr *.vti *.vtk *.dcm *.raw DICOMDIR)"),
            tr("DICOM (*.dcm *.ima DICOMDIR *)"),
            tr("NRRD (*.nrrd *.nhdr)"),
            tr("MetaImage (*.mha *.mhd)"),
            tr("NIfTI (*.nii *.nii.gz *.hdr)"),
            tr("VTK image data (*.vti *.vtk)"),
            tr("Raw (*.raw *.img *.dat *.vol)"),
            tr("All files (*)")};
}

QStringList VolumeIO::writeNameFilters() {
    return {tr("NRRD (*.nrrd)"), tr("NIfTI (*.nii.gz *.nii)"), tr("MetaImage (*.mha)"), tr("VTK image data (*.vti)")};
}

}  // namespace tfd
