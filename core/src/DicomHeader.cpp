#include "DicomHeader.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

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

namespace tfd::dicom::internal {

QString tr(const char* text) { return QCoreApplication::translate("tfd::dicom::Importer", text); }

namespace {

QString stringOf(DcmItem& item, const DcmTagKey& tag) {
    OFString value;
    if (item.findAndGetOFStringArray(tag, value).good()) return QString::fromUtf8(value.c_str()).trimmed();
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
    if (!ds.tagExists(DCM_PixelData) && !ds.tagExists(DCM_FloatPixelData) && !ds.tagExists(DCM_DoubleFloatPixelData)) {
        *reason = h.modality.isEmpty() ? tr("no image in it (no pixel data).") : tr("no image in it (a %1 object without pixel data).").arg(h.modality);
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
                      .arg(f.rows).arg(f.columns).arg(f.bitsAllocated).arg(f.bitsStored);
        return std::nullopt;
    }
    if (f.samplesPerPixel != 1 && f.samplesPerPixel != 3) {
        *reason = tr("%1 samples per pixel is not supported (1 or 3).").arg(f.samplesPerPixel);
        return std::nullopt;
    }
    h.frames = std::max(1, intOf(ds, DCM_NumberOfFrames, 1));

    if (auto p = doublesOf<3>(ds, DCM_ImagePositionPatient)) h.position = Volume::Vector3{(*p)[0], (*p)[1], (*p)[2]};
    if (auto o = doublesOf<6>(ds, DCM_ImageOrientationPatient)) h.orientation = *o;
    if (auto s = doublesOf<2>(ds, DCM_PixelSpacing)) h.pixelSpacing = *s;
    else if (auto s2 = doublesOf<2>(ds, DCM_ImagerPixelSpacing)) h.pixelSpacing = *s2;
    h.sliceThickness = doubleOf(ds, DCM_SliceThickness).value_or(0.0);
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

QStringList readDicomDir(const QString& path, int* listed, int* missing, QString* error) {
    *listed = 0;
    *missing = 0;
    DcmFileFormat file;
    const OFCondition status = file.loadFile(OFFilename(QFile::encodeName(path).constData()));
    if (status.bad()) {
        *error = tr("the DICOMDIR cannot be read (%1).").arg(QString::fromLatin1(status.text()));
        return {};
    }
    DcmSequenceOfItems* records = nullptr;
    if (file.getDataset()->findAndGetSequence(DCM_DirectoryRecordSequence, records).bad() || !records) {
        *error = tr("the DICOMDIR has no directory records.");
        return {};
    }
    const QString base = QFileInfo(path).absolutePath();
    QStringList out;
    for (unsigned long i = 0; i < records->card(); ++i) {
        DcmItem* record = records->getItem(i);
        OFString fileId;
        if (!record || record->findAndGetOFStringArray(DCM_ReferencedFileID, fileId).bad() || fileId.empty()) continue;
        ++*listed;
        const QStringList parts = QString::fromLatin1(fileId.c_str()).trimmed().split(QRegularExpression(QStringLiteral("[\\\\/]")), Qt::SkipEmptyParts);
        const QString resolved = resolveCaseInsensitive(base, parts);
        if (resolved.isEmpty()) ++*missing;
        else out << resolved;
    }
    return out;
}

}  // namespace tfd::dicom::internal
