#include "DicomHeader.h"
#include "tfd/Translate.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSet>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dccodec.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcitem.h>
#include <dcmtk/dcmdata/dcsequen.h>
#include <dcmtk/dcmdata/dcxfer.h>
#include <dcmtk/dcmfg/fginterface.h>
#include <dcmtk/dcmfg/fgpixeltransform.h>
#include <dcmtk/dcmfg/fgpixmsr.h>
#include <dcmtk/dcmfg/fgplanor.h>
#include <dcmtk/dcmfg/fgplanpo.h>

#include <cmath>
#include <cstring>

namespace tfd::dicom::internal {

// The helper serves the importer's members and the free functions of tfd::dicom and its
// internal namespace: lupdate files their messages under those three contexts.
QString tr(const char* text) { return translateFirst({"tfd::dicom::Importer", "tfd::dicom", "tfd::dicom::internal"}, text); }
QString tr(const char* text, const char* disambiguation, int n) {
    return translateFirst({"tfd::dicom::Importer", "tfd::dicom", "tfd::dicom::internal"}, text, disambiguation, n);
}

namespace {

QString stringOf(DcmItem& item, const DcmTagKey& tag, bool searchIntoSub = false) {
    OFString value;
    if (item.findAndGetOFStringArray(tag, value, searchIntoSub).good()) return QString::fromUtf8(value.c_str()).trimmed();
    return {};
}

int intOf(DcmItem& item, const DcmTagKey& tag, int fallback = 0) {
    Sint32 value = 0;
    if (item.findAndGetSint32(tag, value).good()) return int(value);
    OFString text;  // IS values that DCMTK cannot convert (padding, signs) still parse as text
    if (item.findAndGetOFString(tag, text).good()) {
        bool ok = false;
        const int v = QString::fromLatin1(text.c_str()).trimmed().toInt(&ok);
        if (ok) return v;
    }
    return fallback;
}

std::optional<double> doubleOf(DcmItem& item, const DcmTagKey& tag, unsigned long pos = 0, bool searchIntoSub = false) {
    Float64 value = 0.0;
    if (item.findAndGetFloat64(tag, value, pos, searchIntoSub).good() && std::isfinite(value)) return value;
    return std::nullopt;
}

template <std::size_t N>
std::optional<std::array<double, N>> doublesOf(DcmItem& item, const DcmTagKey& tag) {
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) {
        const auto v = doubleOf(item, tag, i);
        if (!v) return std::nullopt;
        out[i] = *v;
    }
    return out;
}

std::optional<double> parsed(const OFString& text) {
    bool ok = false;
    const double v = QString::fromLatin1(text.c_str()).trimmed().toDouble(&ok);
    return ok && std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

// A private element by its vendor: the block whose creator (gggg,00xx) contains `creator` holds
// it at (gggg, xx << 8 | low). Real files use block 0x10 almost always; looking the block up
// keeps another vendor's data in the same group from being misread.
// The creators are found in one walk over the item's elements (kept in tag order, so the walk
// stops past the group's creators), not by looking up each of the 240 possible blocks: each
// lookup is a linear search of the item, and for files without the vendor's block those searches
// were the largest part of a folder scan (issue 24).
DcmElement* privateElement(DcmItem& item, Uint16 group, Uint16 low, const char* creator) {
    for (DcmObject* o = item.nextInContainer(nullptr); o; o = item.nextInContainer(o)) {
        const DcmTagKey key = o->getTag();
        if (key.getGroup() < group || (key.getGroup() == group && key.getElement() < 0x10)) continue;
        if (key.getGroup() > group || key.getElement() > 0xFF) break;
        OFString name;
        auto* element = dynamic_cast<DcmElement*>(o);
        if (!element || element->getOFString(name, 0).bad()) continue;
        if (QString::fromLatin1(name.c_str()).contains(QLatin1String(creator), Qt::CaseInsensitive)) {
            DcmElement* e = nullptr;
            return item.findAndGetElement(DcmTagKey(group, Uint16(key.getElement() << 8 | low)), e).good() ? e : nullptr;
        }
    }
    return nullptr;
}

std::optional<double> numberOf(DcmElement* e, unsigned long pos = 0) {
    if (!e) return std::nullopt;
    // Implicit-VR files leave private elements untyped (UN), which DCMTK shows as hex bytes: two
    // bytes are a US, anything else is read as text.
    if (e->getVR() == EVR_UN || e->getVR() == EVR_UNKNOWN || e->getVR() == EVR_UNKNOWN2B || e->getVR() == EVR_OB) {
        Uint8* bytes = nullptr;
        if (pos != 0 || e->getUint8Array(bytes).bad() || !bytes) return std::nullopt;
        const Uint32 length = e->getLength();
        if (length == 2) return double(Uint16(bytes[0] | bytes[1] << 8));
        return parsed(OFString(reinterpret_cast<const char*>(bytes), length));
    }
    Float64 f = 0;
    if (e->getFloat64(f, pos).good() && std::isfinite(f)) return f;
    Float32 g = 0;
    if (e->getFloat32(g, pos).good() && std::isfinite(g)) return double(g);
    Sint32 i = 0;
    if (e->getSint32(i, pos).good()) return double(i);
    Uint16 u = 0;
    if (e->getUint16(u, pos).good()) return double(u);
    OFString text;
    if (e->getOFString(text, pos).good()) return parsed(text);
    return std::nullopt;
}

std::optional<Volume::Vector3> vectorOf(DcmElement* a, DcmElement* b, DcmElement* c) {
    const auto x = numberOf(a), y = numberOf(b), z = numberOf(c);
    if (!x || !y || !z) return std::nullopt;
    return Volume::Vector3{*x, *y, *z};
}

// Diffusion weighting: the standard attributes (searched into sequences, where enhanced objects
// keep them), else the vendors' private ones.
std::optional<Diffusion> diffusionOf(DcmItem& item, bool searchIntoSub) {
    if (auto b = doubleOf(item, DCM_DiffusionBValue, 0, searchIntoSub)) {
        Diffusion d{*b, {}};
        const auto x = doubleOf(item, DCM_DiffusionGradientOrientation, 0, searchIntoSub),
                   y = doubleOf(item, DCM_DiffusionGradientOrientation, 1, searchIntoSub),
                   z = doubleOf(item, DCM_DiffusionGradientOrientation, 2, searchIntoSub);
        if (x && y && z) d.direction = Volume::Vector3{*x, *y, *z};
        return d;
    }
    if (auto* b = privateElement(item, 0x0019, 0x0C, "SIEMENS")) {  // B_value, DiffusionGradientDirection
        if (auto v = numberOf(b)) {
            Diffusion d{*v, {}};
            if (auto* dir = privateElement(item, 0x0019, 0x0E, "SIEMENS")) {
                const auto x = numberOf(dir, 0), y = numberOf(dir, 1), z = numberOf(dir, 2);
                if (x && y && z) d.direction = Volume::Vector3{*x, *y, *z};
            }
            return d;
        }
    }
    if (auto* b = privateElement(item, 0x0043, 0x39, "GEMS_PARM")) {  // slop_int_6: b-value, offset by 1e9 on some versions
        if (auto v = numberOf(b)) {
            Diffusion d{std::fmod(*v, 1e9), {}};
            d.direction = vectorOf(privateElement(item, 0x0019, 0xBB, "GEMS_ACQU"), privateElement(item, 0x0019, 0xBC, "GEMS_ACQU"),
                                   privateElement(item, 0x0019, 0xBD, "GEMS_ACQU"));
            return d;
        }
    }
    if (auto* b = privateElement(item, 0x2001, 0x03, "Philips Imaging")) {
        if (auto v = numberOf(b)) {
            Diffusion d{*v, {}};
            d.direction = vectorOf(privateElement(item, 0x2005, 0xB0, "Philips MR Imaging"), privateElement(item, 0x2005, 0xB1, "Philips MR Imaging"),
                                   privateElement(item, 0x2005, 0xB2, "Philips MR Imaging"));
            return d;
        }
    }
    return std::nullopt;
}

// Enhanced multi-frame objects keep geometry and rescale in functional groups; DCMTK's dcmfg
// reads them, the per-frame group winning over the shared one.
void readFunctionalGroups(DcmItem& dataset, FileHeader& h) {
    if (!dataset.tagExists(DCM_SharedFunctionalGroupsSequence) && !dataset.tagExists(DCM_PerFrameFunctionalGroupsSequence)) return;
    FGInterface groups;
    if (groups.read(dataset).bad()) return;  // no usable groups: the frames stack without positions
    h.enhanced = true;
    h.frameGeometry.assign(std::size_t(std::max(h.frames, 1)), FrameGeometry{});
    for (std::size_t f = 0; f < h.frameGeometry.size(); ++f) {
        FrameGeometry& g = h.frameGeometry[f];
        const auto frame = Uint32(f);
        if (auto* pos = dynamic_cast<FGPlanePosPatient*>(groups.get(frame, DcmFGTypes::EFG_PLANEPOSPATIENT))) {
            Float64 x = 0, y = 0, z = 0;
            if (pos->getImagePositionPatient(x, y, z).good()) g.position = Volume::Vector3{x, y, z};
        }
        if (auto* ori = dynamic_cast<FGPlaneOrientationPatient*>(groups.get(frame, DcmFGTypes::EFG_PLANEORIENTPATIENT))) {
            Float64 rx = 0, ry = 0, rz = 0, cx = 0, cy = 0, cz = 0;
            if (ori->getImageOrientationPatient(rx, ry, rz, cx, cy, cz).good()) g.orientation = Orientation{rx, ry, rz, cx, cy, cz};
        }
        if (auto* px = dynamic_cast<FGPixelMeasures*>(groups.get(frame, DcmFGTypes::EFG_PIXELMEASURES))) {
            Float64 row = 0, column = 0;
            if (px->getPixelSpacing(row, 0).good() && px->getPixelSpacing(column, 1).good() && row > 0 && column > 0)
                g.pixelSpacing = std::array<double, 2>{row, column};
        }
        if (auto* tf = dynamic_cast<FGPixelValueTransformation*>(groups.get(frame, DcmFGTypes::EFG_PIXELVALUETRANSMETA))) {
            OFString slope, intercept;
            if (tf->getRescaleSlope(slope).good()) g.slope = parsed(slope);
            if (tf->getRescaleIntercept(intercept).good()) g.intercept = parsed(intercept);
        }
    }
    // What tells frames apart, read from each frame's functional groups (the shared ones as the
    // fallback): FrameType, FrameContent's temporal position, acquisition number and dimension
    // index values, and diffusion.
    DcmItem* shared = nullptr;
    dataset.findAndGetSequenceItem(DCM_SharedFunctionalGroupsSequence, shared, 0);
    for (std::size_t f = 0; f < h.frameGeometry.size(); ++f) {
        FrameGeometry& g = h.frameGeometry[f];
        DcmItem* own = nullptr;
        dataset.findAndGetSequenceItem(DCM_PerFrameFunctionalGroupsSequence, own, long(f));
        for (DcmItem* item : {own, shared}) {
            if (!item) continue;
            if (g.frameType.isEmpty()) g.frameType = stringOf(*item, DCM_FrameType, true).toUpper();
            Uint32 v = 0;
            if (!g.temporalPosition && item->findAndGetUint32(DCM_TemporalPositionIndex, v, 0, OFTrue).good()) g.temporalPosition = int(v);
            Uint16 a = 0;
            if (!g.acquisitionNumber && item->findAndGetUint16(DCM_FrameAcquisitionNumber, a, 0, OFTrue).good()) g.acquisitionNumber = int(a);
            if (g.dimensionIndex.empty())
                for (unsigned long k = 0; item->findAndGetUint32(DCM_DimensionIndexValues, v, k, OFTrue).good(); ++k)
                    g.dimensionIndex.push_back(int(v));
            if (!g.diffusion) g.diffusion = diffusionOf(*item, true);
        }
    }
}

void readWindows(DcmItem& dataset, FileHeader& h) {
    for (unsigned long i = 0;; ++i) {
        const auto c = doubleOf(dataset, DCM_WindowCenter, i);
        const auto w = doubleOf(dataset, DCM_WindowWidth, i);
        if (!c || !w || *w <= 0) break;
        OFString name;
        QString label;
        if (dataset.findAndGetOFString(DCM_WindowCenterWidthExplanation, name, i).good()) label = QString::fromUtf8(name.c_str()).trimmed();
        if (label.isEmpty()) label = tr("Window %1").arg(i + 1);
        h.windows.push_back({*c, *w, label});
    }
}

}  // namespace

std::optional<FileHeader> readHeader(const QString& path, QString* reason) {
    DcmFileFormat file;
    // Values over 4 KiB stay on disk until loading: the scan of a 1000-file CT reads headers only.
    const OFCondition status = file.loadFile(OFFilename(QFile::encodeName(path).constData()), EXS_Unknown, EGL_noChange, 4096, ERM_autoDetect);
    if (status.bad()) {
        *reason = status == EC_StreamNotifyClient || status == EC_ItemEnd || status == EC_InvalidStream || status == EC_SequEnd
                      ? tr("truncated or corrupt: the file ends inside a data element (%1).").arg(QString::fromLatin1(status.text()))
                      : tr("not readable as DICOM (%1).").arg(QString::fromLatin1(status.text()));
        return std::nullopt;
    }
    DcmDataset& ds = *file.getDataset();
    FileHeader h;
    h.path = path;
    h.sopClassUid = stringOf(ds, DCM_SOPClassUID);
    h.modality = stringOf(ds, DCM_Modality);
    if (ds.tagExists(DCM_DirectoryRecordSequence)) {
        *reason = tr("a directory file (it lists other files, as a DICOMDIR does).");
        return std::nullopt;
    }
    if (!ds.tagExists(DCM_PixelData) && !ds.tagExists(DCM_FloatPixelData) && !ds.tagExists(DCM_DoubleFloatPixelData)) {
        *reason = h.modality.isEmpty() ? tr("no image in it (no pixel data).")
                                       : tr("no image in it (a %1 object without pixel data).").arg(h.modality);
        return std::nullopt;
    }
    if (!ds.tagExists(DCM_PixelData)) {
        *reason = tr("float pixel data (parametric maps) is not supported.");
        return std::nullopt;
    }
    h.patientName = stringOf(ds, DCM_PatientName);
    h.patientId = stringOf(ds, DCM_PatientID);
    h.studyUid = stringOf(ds, DCM_StudyInstanceUID);
    h.studyDate = stringOf(ds, DCM_StudyDate);
    h.studyDescription = stringOf(ds, DCM_StudyDescription);
    h.seriesUid = stringOf(ds, DCM_SeriesInstanceUID);
    h.frameOfReferenceUid = stringOf(ds, DCM_FrameOfReferenceUID);
    h.seriesDescription = stringOf(ds, DCM_SeriesDescription);
    h.seriesDate = stringOf(ds, DCM_SeriesDate);
    h.imageType = stringOf(ds, DCM_ImageType).toUpper();
    h.seriesNumber = intOf(ds, DCM_SeriesNumber);
    h.instanceNumber = intOf(ds, DCM_InstanceNumber);
    h.echoNumber = intOf(ds, DCM_EchoNumbers);
    h.acquisitionNumber = intOf(ds, DCM_AcquisitionNumber);
    h.temporalPosition = intOf(ds, DCM_TemporalPositionIdentifier);
    if (auto t = doubleOf(ds, DCM_TriggerTime)) h.triggerTime = *t, h.hasTriggerTime = true;

    PixelFormat& f = h.format;
    f.rows = intOf(ds, DCM_Rows);
    f.columns = intOf(ds, DCM_Columns);
    f.samplesPerPixel = intOf(ds, DCM_SamplesPerPixel, 1);
    f.bitsAllocated = intOf(ds, DCM_BitsAllocated);
    f.bitsStored = intOf(ds, DCM_BitsStored, f.bitsAllocated);
    f.isSigned = intOf(ds, DCM_PixelRepresentation) == 1;
    f.photometric = stringOf(ds, DCM_PhotometricInterpretation).toUpper();
    const E_TransferSyntax xfer = ds.getOriginalXfer();
    const DcmXfer xferInfo(xfer);
    f.transferSyntax = QString::fromLatin1(xferInfo.getXferID());
    f.transferSyntaxName = QString::fromLatin1(xferInfo.getXferName());
    if (xferInfo.isEncapsulated() && !DcmCodecList::canChangeCoding(xfer, EXS_LittleEndianExplicit)) {
        *reason = tr("compressed as %1 (%2), which this build's DCMTK cannot decode%3.")
                      .arg(f.transferSyntaxName, f.transferSyntax,
                           f.transferSyntaxName.contains(QLatin1String("2000")) ? tr(" (Debian's DCMTK has no JPEG 2000 decoder)") : QString());
        return std::nullopt;
    }
    if (f.rows <= 0 || f.columns <= 0) {
        *reason = tr("the image has no size (Rows %1, Columns %2).").arg(f.rows).arg(f.columns);
        return std::nullopt;
    }
    if (f.rows > 65535 || f.columns > 65535 || f.bitsAllocated <= 0 || f.bitsAllocated > 32 || f.bitsStored <= 0 || f.bitsStored > f.bitsAllocated) {
        *reason = tr("the header is inconsistent (Rows %1, Columns %2, Bits Allocated %3, Bits Stored %4).")
                      .arg(f.rows)
                      .arg(f.columns)
                      .arg(f.bitsAllocated)
                      .arg(f.bitsStored);
        return std::nullopt;
    }
    if (f.samplesPerPixel != 1 && f.samplesPerPixel != 3) {
        *reason = tr("%1 samples per pixel is not supported (1 or 3).").arg(f.samplesPerPixel);
        return std::nullopt;
    }
    h.frames = std::max(1, intOf(ds, DCM_NumberOfFrames, 1));

    if (auto p = doublesOf<3>(ds, DCM_ImagePositionPatient)) h.position = Volume::Vector3{(*p)[0], (*p)[1], (*p)[2]};
    if (auto o = doublesOf<6>(ds, DCM_ImageOrientationPatient)) h.orientation = *o;
    if (auto s = doublesOf<2>(ds, DCM_PixelSpacing))
        h.pixelSpacing = *s;
    else if (auto s2 = doublesOf<2>(ds, DCM_ImagerPixelSpacing))
        h.pixelSpacing = *s2;
    h.sliceThickness = doubleOf(ds, DCM_SliceThickness).value_or(0.0);
    h.spacingBetweenSlices = doubleOf(ds, DCM_SpacingBetweenSlices).value_or(0.0);
    h.manufacturer = stringOf(ds, DCM_Manufacturer);
    h.diffusion = diffusionOf(ds, false);
    if (h.imageType.contains(QLatin1String("MOSAIC"))) {
        if (auto n = numberOf(privateElement(ds, 0x0019, 0x0A, "SIEMENS"))) h.mosaicImages = int(*n);
        for (Uint16 low : {Uint16(0x10), Uint16(0x20)}) {
            DcmElement* csa = privateElement(ds, 0x0029, low, "SIEMENS CSA HEADER");
            Uint8* bytes = nullptr;
            if (!csa || csa->getUint8Array(bytes).bad() || !bytes) continue;
            const auto values = parseCsaHeader(bytes, csa->getLength());
            if (h.mosaicImages <= 0)
                if (auto it = values.find(QStringLiteral("NumberOfImagesInMosaic")); it != values.end() && !it->second.isEmpty())
                    h.mosaicImages = it->second.front().toInt();
            if (auto it = values.find(QStringLiteral("SliceNormalVector")); it != values.end() && it->second.size() >= 3)
                h.csaSliceNormal = Volume::Vector3{it->second[0].toDouble(), it->second[1].toDouble(), it->second[2].toDouble()};
            if (h.csaSliceNormal) break;
        }
    }
    if (auto* name = privateElement(ds, 0x0019, 0x9C, "GEMS_ACQU")) {
        OFString text;
        if (name->getOFStringArray(text).good()) h.pulseSequenceName = QString::fromLatin1(text.c_str()).trimmed();
        if (auto ud = numberOf(privateElement(ds, 0x0019, 0xB3, "GEMS_ACQU"))) h.geUserData12 = int(*ud);
    }
    h.gantryTilt = doubleOf(ds, DCM_GantryDetectorTilt).value_or(0.0);
    h.slope = doubleOf(ds, DCM_RescaleSlope).value_or(1.0);
    h.intercept = doubleOf(ds, DCM_RescaleIntercept).value_or(0.0);
    // RT dose: the stored values times DoseGridScaling are Gy, as a rescale slope would give.
    if (auto dose = doubleOf(ds, DCM_DoseGridScaling); dose && *dose > 0) h.slope *= *dose;
    readWindows(ds, h);
    readFunctionalGroups(ds, h);
    // A classic multi-frame stack (RT dose, NM): frame positions along the normal.
    if (!h.enhanced && h.frames > 1 && h.position && h.orientation) {
        std::vector<double> offsets;
        for (unsigned long i = 0; i < static_cast<unsigned long>(h.frames); ++i) {
            const auto v = doubleOf(ds, DCM_GridFrameOffsetVector, i);
            if (!v) break;
            offsets.push_back(*v);
        }
        if (int(offsets.size()) == h.frames) {
            const Orientation& o = *h.orientation;
            const Volume::Vector3 n{o[1] * o[5] - o[2] * o[4], o[2] * o[3] - o[0] * o[5], o[0] * o[4] - o[1] * o[3]};
            for (double off : offsets) {
                FrameGeometry g;
                g.position = Volume::Vector3{(*h.position)[0] + off * n[0], (*h.position)[1] + off * n[1], (*h.position)[2] + off * n[2]};
                g.orientation = h.orientation;
                h.frameGeometry.push_back(g);
            }
        }
    }
    return h;
}

QString resolveCaseInsensitive(const QString& base, const QStringList& components) {
    QString current = base;
    for (const QString& part : components) {
        const QString direct = QDir(current).filePath(part);
        if (QFileInfo::exists(direct)) {
            current = direct;
            continue;
        }
        const QStringList entries = QDir(current).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden | QDir::System);
        QString match;
        for (const QString& e : entries)
            if (e.compare(part, Qt::CaseInsensitive) == 0 || e.compare(part + QLatin1Char('.'), Qt::CaseInsensitive) == 0) {
                match = e;  // "IM0001." on ISO 9660 exports reads back as "IM0001" elsewhere
                break;
            }
        if (match.isEmpty()) return {};
        current = QDir(current).filePath(match);
    }
    return current;
}

namespace {

// A file holding directory records is a directory file, whatever its name.
bool isDirectoryFile(DcmFileFormat& file) {
    DcmSequenceOfItems* records = nullptr;
    return file.getDataset()->findAndGetSequence(DCM_DirectoryRecordSequence, records).good() && records &&
           !file.getDataset()->tagExists(DCM_PixelData);
}

// Lists the records of one directory file. File IDs are relative to the file set's root (the
// folder of the DICOMDIR the chain started from); a lower directory file's IDs are tried against
// its own folder as well, as some exports write them so.
void listDirectory(const QString& root, const QString& here, DcmFileFormat& file, DicomDirListing& out, QSet<QString>& visited, int depth) {
    DcmSequenceOfItems* records = nullptr;
    file.getDataset()->findAndGetSequence(DCM_DirectoryRecordSequence, records);
    for (unsigned long i = 0; records && i < records->card(); ++i) {
        DcmItem* record = records->getItem(i);
        OFString fileId;
        if (!record || record->findAndGetOFStringArray(DCM_ReferencedFileID, fileId).bad() || fileId.empty()) continue;
        const QStringList parts =
            QString::fromLatin1(fileId.c_str()).trimmed().split(QRegularExpression(QStringLiteral("[\\\\/]")), Qt::SkipEmptyParts);
        QString resolved = resolveCaseInsensitive(root, parts);
        if (resolved.isEmpty() && here != root) resolved = resolveCaseInsensitive(here, parts);
        if (resolved.isEmpty()) {
            ++out.listed;
            ++out.missing;
            continue;
        }
        const QString canonical = QFileInfo(resolved).canonicalFilePath();
        DcmFileFormat referenced;
        const bool readable = referenced.loadFile(OFFilename(QFile::encodeName(resolved).constData()), EXS_Unknown, EGL_noChange, 256).good();
        if (readable && isDirectoryFile(referenced)) {
            ++out.directories;
            out.directoryFiles << resolved;
            if (visited.contains(canonical)) {
                out.error = tr("the directory file %1 refers back to itself or an upper one.").arg(resolved);
                continue;
            }
            if (depth >= 16) {
                out.error = tr("directory files nested more than 16 deep (at %1).").arg(resolved);
                continue;
            }
            visited.insert(canonical);
            DcmFileFormat lower;
            if (lower.loadFile(OFFilename(QFile::encodeName(resolved).constData())).good())
                listDirectory(root, QFileInfo(resolved).absolutePath(), lower, out, visited, depth + 1);
            continue;
        }
        ++out.listed;
        out.images << resolved;
    }
}

}  // namespace

DicomDirListing readDicomDir(const QString& path) {
    DicomDirListing out;
    DcmFileFormat file;
    const OFCondition status = file.loadFile(OFFilename(QFile::encodeName(path).constData()));
    if (status.bad()) {
        out.error = tr("the DICOMDIR cannot be read (%1).").arg(QString::fromLatin1(status.text()));
        return out;
    }
    if (!isDirectoryFile(file)) {
        out.error = tr("the DICOMDIR has no directory records.");
        return out;
    }
    QSet<QString> visited{QFileInfo(path).canonicalFilePath()};
    const QString root = QFileInfo(path).absolutePath();
    listDirectory(root, root, file, out, visited, 1);
    out.images.removeDuplicates();
    return out;
}

std::map<QString, QStringList> parseCsaHeader(const std::uint8_t* data, std::size_t size) {
    // CSA2 (Siemens syngo): "SV10", 4 unused bytes, the tag count, one unused word; per tag a
    // 64-byte name, VM, VR, syngo type, the item count and one word; per item four words (the
    // second its length) and the value, padded to 4 bytes. Every length is checked against the
    // buffer: a private blob may hold anything.
    std::map<QString, QStringList> out;
    std::size_t at = 0;
    auto u32 = [&](std::size_t pos) {
        return std::uint32_t(data[pos]) | std::uint32_t(data[pos + 1]) << 8 | std::uint32_t(data[pos + 2]) << 16 | std::uint32_t(data[pos + 3]) << 24;
    };
    if (size < 16 || std::memcmp(data, "SV10", 4) != 0) return out;
    const std::uint32_t tags = u32(8);
    at = 16;
    for (std::uint32_t t = 0; t < tags && t < 1000; ++t) {
        if (at + 84 > size) return out;
        const QString name = QString::fromLatin1(reinterpret_cast<const char*>(data + at),
                                                 int(strnlen(reinterpret_cast<const char*>(data + at), 64)));
        const std::uint32_t items = u32(at + 76);
        at += 84;
        QStringList values;
        for (std::uint32_t i = 0; i < items && i < 10000; ++i) {
            if (at + 16 > size) return out;
            const std::uint32_t length = u32(at + 4);
            at += 16;
            if (length > size - at) return out;
            if (length > 0)
                values << QString::fromLatin1(reinterpret_cast<const char*>(data + at),
                                              int(strnlen(reinterpret_cast<const char*>(data + at), length)))
                              .trimmed();
            at += (length + 3u) & ~3u;
        }
        out[name] = values;
    }
    return out;
}

}  // namespace tfd::dicom::internal
