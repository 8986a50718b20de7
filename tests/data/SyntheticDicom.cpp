#include "SyntheticDicom.h"

#include <QDir>
#include <QFile>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcmetinf.h>
#include <dcmtk/dcmdata/dcrleerg.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmdata/dcvrds.h>
#include <dcmtk/dcmdata/dcvrfd.h>
#include <dcmtk/dcmdata/dcvrlo.h>
#include <dcmtk/dcmdata/dcvrss.h>
#include <dcmtk/dcmjpeg/djencode.h>
#include <dcmtk/dcmjpeg/djrplol.h>
#include <dcmtk/dcmjpls/djencode.h>
#include <dcmtk/dcmjpls/djrparam.h>
#include <dcmtk/oflog/oflog.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <mutex>
#include <random>
#include <vector>

namespace synthetic {

int storedValue(int x, int y, int z) { return (x * 7 + y * 13 + z * 29) % 1500 + 100; }

bool pepolarReversed(int mode, int volume) { return mode == 1 || (mode == 2 && volume % 2 == 0) || (mode == 3 && volume % 2 == 1); }

namespace {

struct SliceSpec {
    QString studyUid, seriesUid, description = QStringLiteral("Synthetic CT");
    int seriesNumber = 1, instanceNumber = 1;
    std::array<double, 3> position{0, 0, 0};
    std::array<double, 6> orientation{1, 0, 0, 0, 1, 0};
    int columns = 32, rows = 24;
    double columnSpacing = 0.7, rowSpacing = 0.8, thickness = 1.5;
    double slope = 1.0, intercept = -1024.0;
    int bitsStored = 12;
    bool isSigned = false;
    bool garbageHighBits = false;
    QString photometric = QStringLiteral("MONOCHROME2");
    QString imageType = QStringLiteral("ORIGINAL\\PRIMARY\\AXIAL");
    double gantryTilt = 0.0;
    double triggerTime = -1.0;  // written when >= 0
    QString modality = QStringLiteral("CT");
    int temporalPosition = -1;  // written when >= 0
    double bValue = -1.0;       // DiffusionBValue, written when >= 0, with the direction when it has one
    std::array<double, 3> bDirection{0, 0, 0};
    bool hasDirection = false;
    QString pulseSequence;  // GE: PulseSequenceName (0019,109C) and UserData12 (0019,10B3)
    int userData12 = -1;
    int locationsInAcquisition = 0;  // GE: slices a volume (0021,104F)
    E_TransferSyntax xfer = EXS_LittleEndianExplicit;
    bool noMeta = false;
    std::vector<Uint16> pixels;
};

QString numbers(std::initializer_list<double> values) {
    QStringList parts;
    for (double v : values) parts << QString::number(v, 'g', 10);
    return parts.join(QLatin1Char('\\'));
}

void registerEncoders() {
    static std::once_flag once;
    std::call_once(once, [] {
        OFLog::configure(OFLogger::FATAL_LOG_LEVEL);
        DJEncoderRegistration::registerCodecs();
        DJLSEncoderRegistration::registerCodecs();
        DcmRLEEncoderRegistration::registerCodecs();
    });
}

void put(DcmItem& item, const DcmTagKey& tag, const QString& value) { item.putAndInsertString(tag, value.toLatin1().constData()); }

void fillCommon(DcmDataset& ds, const SliceSpec& s, const char* sopClass) {
    char uid[100];
    put(ds, DCM_SOPClassUID, QString::fromLatin1(sopClass));
    put(ds, DCM_SOPInstanceUID, QString::fromLatin1(dcmGenerateUniqueIdentifier(uid, SITE_INSTANCE_UID_ROOT)));
    put(ds, DCM_StudyInstanceUID, s.studyUid);
    put(ds, DCM_SeriesInstanceUID, s.seriesUid);
    put(ds, DCM_Modality, s.modality);
    put(ds, DCM_PatientName, QStringLiteral("Synthetic^Phantom"));
    put(ds, DCM_PatientID, QStringLiteral("TFD0001"));
    put(ds, DCM_StudyDate, QStringLiteral("20261213"));
    put(ds, DCM_StudyDescription, QStringLiteral("TF Designer import tests"));
    put(ds, DCM_SeriesDescription, s.description);
    put(ds, DCM_SeriesNumber, QString::number(s.seriesNumber));
    put(ds, DCM_InstanceNumber, QString::number(s.instanceNumber));
    put(ds, DCM_FrameOfReferenceUID, s.studyUid + QStringLiteral(".9"));
    put(ds, DCM_ImageType, s.imageType);
    ds.putAndInsertUint16(DCM_SamplesPerPixel, 1);
    put(ds, DCM_PhotometricInterpretation, s.photometric);
    ds.putAndInsertUint16(DCM_Rows, Uint16(s.rows));
    ds.putAndInsertUint16(DCM_Columns, Uint16(s.columns));
    ds.putAndInsertUint16(DCM_BitsAllocated, 16);
    ds.putAndInsertUint16(DCM_BitsStored, Uint16(s.bitsStored));
    ds.putAndInsertUint16(DCM_HighBit, Uint16(s.bitsStored - 1));
    ds.putAndInsertUint16(DCM_PixelRepresentation, s.isSigned ? 1 : 0);
    put(ds, DCM_WindowCenter, QStringLiteral("40\\400"));
    put(ds, DCM_WindowWidth, QStringLiteral("400\\2000"));
    put(ds, DCM_WindowCenterWidthExplanation, QStringLiteral("SOFT TISSUE\\BONE"));
}

bool save(DcmFileFormat& file, const QString& path, const SliceSpec& s, QString* error) {
    DcmDataset& ds = *file.getDataset();
    ds.putAndInsertUint16Array(DCM_PixelData, s.pixels.data(), static_cast<unsigned long>(s.pixels.size()));
    E_TransferSyntax writeXfer = s.xfer;
    if (DcmXfer(s.xfer).isEncapsulated()) {
        registerEncoders();
        DJ_RPLossless jpegParams(6, 0);
        DJLSRepresentationParameter lsParams(0, OFTrue);
        const DcmRepresentationParameter* params = nullptr;
        if (s.xfer == EXS_JPEGProcess14SV1)
            params = &jpegParams;
        else if (s.xfer == EXS_JPEGLSLossless)
            params = &lsParams;
        if (ds.chooseRepresentation(s.xfer, params).bad() || !ds.canWriteXfer(s.xfer)) {
            if (error) *error = QStringLiteral("DCMTK cannot encode %1").arg(QString::fromLatin1(DcmXfer(s.xfer).getXferName()));
            return false;
        }
    }
    const OFCondition status = s.noMeta ? file.saveFile(OFFilename(QFile::encodeName(path).constData()), writeXfer, EET_ExplicitLength, EGL_recalcGL,
                                                        EPD_noChange, 0, 0, EWM_dataset)
                                        : file.saveFile(OFFilename(QFile::encodeName(path).constData()), writeXfer);
    if (status.bad()) {
        if (error) *error = QStringLiteral("%1: %2").arg(path, QString::fromLatin1(status.text()));
        return false;
    }
    return true;
}

bool writeSlice(const QString& path, const SliceSpec& s, QString* error) {
    DcmFileFormat file;
    DcmDataset& ds = *file.getDataset();
    fillCommon(ds, s, UID_CTImageStorage);
    put(ds, DCM_ImagePositionPatient, numbers({s.position[0], s.position[1], s.position[2]}));
    put(ds, DCM_ImageOrientationPatient,
        numbers({s.orientation[0], s.orientation[1], s.orientation[2], s.orientation[3], s.orientation[4], s.orientation[5]}));
    put(ds, DCM_PixelSpacing, numbers({s.rowSpacing, s.columnSpacing}));
    put(ds, DCM_SliceThickness, QString::number(s.thickness));
    if (s.gantryTilt != 0.0) put(ds, DCM_GantryDetectorTilt, QString::number(s.gantryTilt));
    if (s.triggerTime >= 0.0) put(ds, DCM_TriggerTime, QString::number(s.triggerTime));
    if (s.temporalPosition >= 0) put(ds, DCM_TemporalPositionIdentifier, QString::number(s.temporalPosition));
    if (s.bValue >= 0.0) {
        ds.putAndInsertFloat64(DCM_DiffusionBValue, s.bValue);
        if (s.hasDirection) {
            auto* direction = new DcmFloatingPointDouble(DCM_DiffusionGradientOrientation);
            direction->putFloat64Array(s.bDirection.data(), 3);
            ds.insert(direction, true);
        }
    }
    if (!s.pulseSequence.isEmpty()) {
        // GE's private acquisition block (creator GEMS_ACQU_01 at 0019,0010).
        put(ds, DCM_Manufacturer, QStringLiteral("GE MEDICAL SYSTEMS"));
        put(ds, DcmTag(0x0019, 0x0010, EVR_LO), QStringLiteral("GEMS_ACQU_01"));
        auto* name = new DcmLongString(DcmTag(0x0019, 0x109C, EVR_LO));
        name->putString(s.pulseSequence.toLatin1().constData());
        ds.insert(name, true);
        // UserData12 as GE writes it (a decimal string), and the slices of one volume in
        // LocationsInAcquisition (0021,104F; creator GEMS_RELA_01), which dcm2niix counts the
        // volumes by.
        auto* userData = new DcmDecimalString(DcmTag(0x0019, 0x10B3, EVR_DS));
        userData->putString(QByteArray::number(s.userData12).constData());
        ds.insert(userData, true);
        if (s.locationsInAcquisition > 0) {
            put(ds, DcmTag(0x0021, 0x0010, EVR_LO), QStringLiteral("GEMS_RELA_01"));
            auto* locations = new DcmSignedShort(DcmTag(0x0021, 0x104F, EVR_SS));
            locations->putSint16(Sint16(s.locationsInAcquisition));
            ds.insert(locations, true);
        }
    }
    put(ds, DCM_RescaleSlope, QString::number(s.slope, 'g', 10));
    put(ds, DCM_RescaleIntercept, QString::number(s.intercept, 'g', 10));
    return save(file, path, s, error);
}

std::vector<Uint16> slicePixels(const Geometry& g, int z, bool isSigned, bool garbage) {
    std::vector<Uint16> px(std::size_t(g.columns) * std::size_t(g.rows));
    for (int y = 0; y < g.rows; ++y)
        for (int x = 0; x < g.columns; ++x) {
            int v = storedValue(x, y, z);
            if (isSigned) v -= 800;  // negative values too
            Uint16 word = Uint16(v & 0x0FFF);
            if (garbage) word = Uint16(word | ((x + y) % 16) << 12);  // overlay bits above BitsStored
            px[std::size_t(y) * std::size_t(g.columns) + std::size_t(x)] = word;
        }
    return px;
}

std::array<double, 3> slicePosition(const Geometry& g, double z) {
    const auto& o = g.orientation;
    const std::array<double, 3> n{o[1] * o[5] - o[2] * o[4], o[2] * o[3] - o[0] * o[5], o[0] * o[4] - o[1] * o[3]};
    return {g.origin[0] + z * g.sliceStep * n[0], g.origin[1] + z * g.sliceStep * n[1], g.origin[2] + z * g.sliceStep * n[2]};
}

QString newUid() {
    char uid[100];
    return QString::fromLatin1(dcmGenerateUniqueIdentifier(uid, SITE_SERIES_UID_ROOT));
}

struct SeriesOptions {
    QString folder, prefix = QStringLiteral("IM");
    // Per-slice overrides: the offset along the normal (else z x step), the image type, the
    // stored value at (x, y) of slice z (else storedValue).
    std::vector<double> offsets;
    std::function<QString(int z)> imageType;
    std::function<int(int x, int y, int z)> value;
    int instanceBase = 0;
    QString modality = QStringLiteral("CT");
    int temporalPosition = -1;
    double bValue = -1.0;
    std::array<double, 3> bDirection{0, 0, 0};
    bool hasDirection = false;
    QString pulseSequence;
    int userData12 = -1;
    int locationsInAcquisition = 0;
    bool noExtension = false;
    Geometry g;
    double slope = 1.0, intercept = -1024.0;
    bool shuffleNames = false, reverse = false, isSigned = false, garbage = false;
    QString photometric = QStringLiteral("MONOCHROME2");
    E_TransferSyntax xfer = EXS_LittleEndianExplicit;
    bool noMeta = false;
    int skipSlice = -1;
    double tiltDegrees = 0.0;
    double triggerTime = -1.0;
    QString studyUid, seriesUid;
    int seriesNumber = 1;
    QString description = QStringLiteral("Synthetic CT");
};

bool writeSeries(const SeriesOptions& o, QString* error) {
    QDir().mkpath(o.folder);
    std::vector<int> order(std::size_t(o.g.slices));
    for (int i = 0; i < o.g.slices; ++i) order[std::size_t(i)] = i;
    std::mt19937 rng(7);
    if (o.shuffleNames) std::shuffle(order.begin(), order.end(), rng);
    const QString studyUid = o.studyUid.isEmpty() ? newUid() : o.studyUid;
    const QString seriesUid = o.seriesUid.isEmpty() ? newUid() : o.seriesUid;
    for (int i = 0; i < o.g.slices; ++i) {
        const int z = order[std::size_t(i)];
        if (z == o.skipSlice) continue;
        SliceSpec s;
        s.studyUid = studyUid;
        s.seriesUid = seriesUid;
        s.seriesNumber = o.seriesNumber;
        s.description = o.description;
        // Instance numbers follow the file names, not the positions: sorting must use positions.
        s.instanceNumber = o.instanceBase + i + 1;
        s.position = o.offsets.empty() ? slicePosition(o.g, o.reverse ? double(o.g.slices - 1 - z) : double(z))
                                       : slicePosition(o.g, o.offsets[std::size_t(z)] / o.g.sliceStep);
        if (o.tiltDegrees != 0.0) s.position[1] += double(z) * o.g.sliceStep * std::tan(o.tiltDegrees * M_PI / 180.0);
        s.orientation = o.g.orientation;
        s.columns = o.g.columns, s.rows = o.g.rows;
        s.columnSpacing = o.g.columnSpacing, s.rowSpacing = o.g.rowSpacing, s.thickness = o.g.sliceStep;
        s.slope = o.slope, s.intercept = o.intercept;
        s.isSigned = o.isSigned, s.garbageHighBits = o.garbage;
        s.photometric = o.photometric;
        s.xfer = o.xfer, s.noMeta = o.noMeta;
        s.gantryTilt = o.tiltDegrees;
        s.triggerTime = o.triggerTime;
        s.modality = o.modality;
        s.temporalPosition = o.temporalPosition;
        s.bValue = o.bValue, s.bDirection = o.bDirection, s.hasDirection = o.hasDirection;
        s.pulseSequence = o.pulseSequence, s.userData12 = o.userData12, s.locationsInAcquisition = o.locationsInAcquisition;
        if (o.imageType) s.imageType = o.imageType(z);
        s.pixels = slicePixels(o.g, o.reverse ? o.g.slices - 1 - z : z, o.isSigned, o.garbage);
        if (o.value)
            for (int y = 0; y < o.g.rows; ++y)
                for (int x = 0; x < o.g.columns; ++x) s.pixels[std::size_t(y) * std::size_t(o.g.columns) + std::size_t(x)] = Uint16(o.value(x, y, z));
        // Names in an order other than the slices' (37 is prime to any power of ten, so i * 37 mod
        // `span` visits every name once: a 1500-slice series has 1500 files, not 1000 with gaps).
        const int span = o.g.slices <= 1000 ? 1000 : o.g.slices <= 10000 ? 10000 : 100000;
        const QString name = QStringLiteral("%1%2%3").arg(o.prefix).arg(i * 37 % span + span).arg(o.noExtension ? QString() : QStringLiteral(".dcm"));
        if (!writeSlice(QDir(o.folder).filePath(name), s, error)) return false;
    }
    return true;
}

// Enhanced CT: one file, frames in shuffled order, geometry and rescale in functional groups.
bool writeEnhanced(const QString& folder, const Geometry& g, QString* error) {
    QDir().mkpath(folder);
    DcmFileFormat file;
    DcmDataset& ds = *file.getDataset();
    SliceSpec s;
    s.studyUid = newUid();
    s.seriesUid = newUid();
    s.description = QStringLiteral("Enhanced CT");
    s.columns = g.columns, s.rows = g.rows;
    fillCommon(ds, s, UID_EnhancedCTImageStorage);
    put(ds, DCM_NumberOfFrames, QString::number(g.slices));
    DcmItem* shared = nullptr;
    ds.findOrCreateSequenceItem(DCM_SharedFunctionalGroupsSequence, shared, 0);
    DcmItem* measures = nullptr;
    shared->findOrCreateSequenceItem(DCM_PixelMeasuresSequence, measures, 0);
    put(*measures, DCM_PixelSpacing, numbers({g.rowSpacing, g.columnSpacing}));
    put(*measures, DCM_SliceThickness, QString::number(g.sliceStep));
    DcmItem* orientation = nullptr;
    shared->findOrCreateSequenceItem(DCM_PlaneOrientationSequence, orientation, 0);
    const auto& o = g.orientation;
    put(*orientation, DCM_ImageOrientationPatient, numbers({o[0], o[1], o[2], o[3], o[4], o[5]}));
    std::vector<int> order(std::size_t(g.slices));
    for (int i = 0; i < g.slices; ++i) order[std::size_t(i)] = i;
    std::mt19937 rng(11);
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<Uint16> pixels;
    for (int f = 0; f < g.slices; ++f) {
        const int z = order[std::size_t(f)];
        DcmItem* frame = nullptr;
        ds.findOrCreateSequenceItem(DCM_PerFrameFunctionalGroupsSequence, frame, f);
        DcmItem* position = nullptr;
        frame->findOrCreateSequenceItem(DCM_PlanePositionSequence, position, 0);
        const auto p = slicePosition(g, double(z));
        put(*position, DCM_ImagePositionPatient, numbers({p[0], p[1], p[2]}));
        DcmItem* transform = nullptr;
        frame->findOrCreateSequenceItem(DCM_PixelValueTransformationSequence, transform, 0);
        // Per-frame rescale: even frames by slice index use intercept -1024, odd ones -1000.
        put(*transform, DCM_RescaleSlope, QStringLiteral("1"));
        put(*transform, DCM_RescaleIntercept, z % 2 == 0 ? QStringLiteral("-1024") : QStringLiteral("-1000"));
        put(*transform, DCM_RescaleType, QStringLiteral("HU"));
        const auto px = slicePixels(g, z, false, false);
        pixels.insert(pixels.end(), px.begin(), px.end());
    }
    s.pixels = std::move(pixels);
    return save(file, QDir(folder).filePath(QStringLiteral("enhanced.dcm")), s, error);
}

// A directory file (a DICOMDIR, or Philips' lower-level DIRFILEs): one record of `recordType` per
// file ID (relative to the file set's root, '\\'-separated).
bool writeDirectoryFile(const QString& path, const QString& recordType, const QStringList& fileIds, QString* error) {
    DcmFileFormat file;
    DcmMetaInfo& meta = *file.getMetaInfo();
    put(meta, DCM_MediaStorageSOPClassUID, QString::fromLatin1(UID_MediaStorageDirectoryStorage));
    put(meta, DCM_MediaStorageSOPInstanceUID, newUid());
    DcmDataset& ds = *file.getDataset();
    put(ds, DCM_FileSetID, QStringLiteral("TFD"));
    for (const QString& id : fileIds) {
        DcmItem* record = nullptr;
        ds.findOrCreateSequenceItem(DCM_DirectoryRecordSequence, record, -2);
        put(*record, DCM_DirectoryRecordType, recordType);
        put(*record, DCM_ReferencedFileID, id);
    }
    const OFCondition status = file.saveFile(OFFilename(QFile::encodeName(path).constData()), EXS_LittleEndianExplicit);
    if (status.bad()) {
        if (error) *error = QStringLiteral("%1: %2").arg(path, QString::fromLatin1(status.text()));
        return false;
    }
    return true;
}

// A Philips CD/DVD export: DICOMDIR -> STUDY -> S0001\DIRFILE -> SERIES -> S0001\SE01\DIRFILE ->
// IMAGE records; the images have no extension. With `cycle`, the series' directory file refers
// back to the study's instead of listing images.
bool writeNestedDicomDir(const QString& folder, const Geometry& g, bool cycle, QString* error) {
    SeriesOptions o;
    o.folder = QDir(folder).filePath(QStringLiteral("S0001/SE01"));
    o.g = g;
    o.g.slices = 10;
    o.noExtension = true;
    if (!writeSeries(o, error)) return false;
    QStringList images;
    for (const QString& f : QDir(o.folder).entryList(QDir::Files, QDir::Name)) images << QStringLiteral("S0001\\SE01\\") + f;
    return writeDirectoryFile(QDir(folder).filePath(QStringLiteral("DICOMDIR")), QStringLiteral("STUDY"), {QStringLiteral("S0001\\DIRFILE")},
                              error) &&
           writeDirectoryFile(QDir(folder).filePath(QStringLiteral("S0001/DIRFILE")), QStringLiteral("SERIES"),
                              {QStringLiteral("S0001\\SE01\\DIRFILE")}, error) &&
           writeDirectoryFile(QDir(folder).filePath(QStringLiteral("S0001/SE01/DIRFILE")), cycle ? QStringLiteral("SERIES") : QStringLiteral("IMAGE"),
                              cycle ? QStringList{QStringLiteral("S0001\\DIRFILE")} : images, error);
}

}  // namespace

QList<Case> cases() {
    Geometry axial;
    Geometry oblique;
    const double c = std::cos(M_PI / 6), sn = std::sin(M_PI / 6);
    oblique.orientation = {c, sn, 0, 0, 0, -1};  // a coronal-ish plane rotated 30 degrees about z
    QList<Case> list = {
        {QStringLiteral("shuffled"), QStringLiteral("file names and instance numbers in random order"), axial},
        {QStringLiteral("reverse"), QStringLiteral("positions decreasing with the instance number"), axial},
        {QStringLiteral("two_series"), QStringLiteral("two series in one folder"), axial, 1.0, -1024.0, 2},
        {QStringLiteral("localizer"), QStringLiteral("a localizer inside the series"), axial},
        {QStringLiteral("missing_slice"), QStringLiteral("slice 7 missing"), axial},
        {QStringLiteral("tilt"), QStringLiteral("gantry tilt of 15 degrees"), axial},
        {QStringLiteral("fractional"), QStringLiteral("rescale slope 0.5, intercept -3.25"), axial, 0.5, -3.25},
        {QStringLiteral("signed12"), QStringLiteral("signed 12-bit with garbage in the high bits"), axial, 1.0, 0.0},
        {QStringLiteral("monochrome1"), QStringLiteral("MONOCHROME1"), axial},
        {QStringLiteral("no_meta"), QStringLiteral("no meta header (implicit little endian)"), axial},
        {QStringLiteral("big_endian"), QStringLiteral("explicit big endian"), axial},
        {QStringLiteral("jpeg_lossless"), QStringLiteral("JPEG lossless (process 14, SV1)"), axial},
        {QStringLiteral("jpeg_ls"), QStringLiteral("JPEG-LS lossless"), axial},
        {QStringLiteral("rle"), QStringLiteral("RLE lossless"), axial},
        {QStringLiteral("deflate"), QStringLiteral("deflated explicit little endian"), axial},
        {QStringLiteral("oblique"), QStringLiteral("an oblique orientation"), oblique},
        {QStringLiteral("two_phases"), QStringLiteral("two cardiac phases at the same positions, told apart by TriggerTime"), axial, 1.0, -1024.0, 2},
        {QStringLiteral("duplicates"), QStringLiteral("every position twice, nothing to tell the copies apart"), axial},
        {QStringLiteral("enhanced"), QStringLiteral("enhanced multi-frame CT, frames out of order, per-frame rescale"), axial},
        {QStringLiteral("nested_dicomdir"), QStringLiteral("a Philips disc: DICOMDIR -> DIRFILE -> DIRFILE -> images"), axial},
        {QStringLiteral("dicomdir_cycle"), QStringLiteral("directory files that refer back to each other"), axial},
        {QStringLiteral("mixed_thickness"), QStringLiteral("one acquisition: 14 slices at 4 mm (type ...\\ADD), then 14 at 7 mm"), axial},
        {QStringLiteral("tilt_edge"), QStringLiteral("gantry tilt of 20 degrees, content up to the grid's top and bottom rows"), axial},
        {QStringLiteral("dti"), QStringLiteral("three diffusion volumes at the same positions (b-value and direction)"), axial},
        {QStringLiteral("instance_order"), QStringLiteral("three volumes at the same positions, only instance numbers tell them apart"), axial},
        {QStringLiteral("series_numbers"), QStringLiteral("two series numbers sharing one SeriesInstanceUID"), axial, 1.0, -1024.0, 2},
        {QStringLiteral("ge_pepolar_0"), QStringLiteral("GE epi_pepolar, UserData12 0 (fwd): no volume reversed"), axial},
        {QStringLiteral("ge_pepolar_1"), QStringLiteral("GE epi_pepolar, UserData12 1 (rev): every volume stored with its rows reversed"), axial},
        {QStringLiteral("ge_pepolar_2"), QStringLiteral("GE epi_pepolar, UserData12 2 (rev-fwd): volumes 1 and 3 reversed"), axial},
        {QStringLiteral("ge_pepolar_3"), QStringLiteral("GE epi_pepolar, UserData12 3 (fwd-rev): volumes 2 and 4 reversed"), axial},
    };
    return list;
}

QStringList writeAll(const QString& folder, QString* error) {
    QStringList names;
    for (const Case& c : cases()) {
        SeriesOptions o;
        o.folder = QDir(folder).filePath(c.name);
        o.g = c.geometry;
        o.slope = c.slope;
        o.intercept = c.intercept;
        bool ok = true;
        if (c.name == QLatin1String("shuffled"))
            o.shuffleNames = true;
        else if (c.name == QLatin1String("reverse"))
            o.reverse = true;
        else if (c.name == QLatin1String("missing_slice"))
            o.skipSlice = 7;
        else if (c.name == QLatin1String("tilt"))
            o.tiltDegrees = 15.0;
        else if (c.name == QLatin1String("signed12"))
            o.isSigned = true, o.garbage = true;
        else if (c.name == QLatin1String("monochrome1"))
            o.photometric = QStringLiteral("MONOCHROME1");
        else if (c.name == QLatin1String("no_meta"))
            o.noMeta = true, o.xfer = EXS_LittleEndianImplicit;
        else if (c.name == QLatin1String("big_endian"))
            o.xfer = EXS_BigEndianExplicit;
        else if (c.name == QLatin1String("jpeg_lossless"))
            o.xfer = EXS_JPEGProcess14SV1;
        else if (c.name == QLatin1String("jpeg_ls"))
            o.xfer = EXS_JPEGLSLossless;
        else if (c.name == QLatin1String("rle"))
            o.xfer = EXS_RLELossless;
        else if (c.name == QLatin1String("deflate"))
            o.xfer = EXS_DeflatedLittleEndianExplicit;
        if (c.name == QLatin1String("enhanced")) {
            ok = writeEnhanced(o.folder, c.geometry, error);
        } else if (c.name == QLatin1String("nested_dicomdir") || c.name == QLatin1String("dicomdir_cycle")) {
            ok = writeNestedDicomDir(o.folder, c.geometry, c.name == QLatin1String("dicomdir_cycle"), error);
        } else if (c.name == QLatin1String("mixed_thickness")) {
            o.g.slices = 28;
            for (int z = 0; z < 28; ++z) o.offsets.push_back(z < 14 ? 4.0 * z : 4.0 * 13 + 7.0 * (z - 13));
            o.imageType = [](int z) { return z < 14 ? QStringLiteral("ORIGINAL\\PRIMARY\\AXIAL\\ADD") : QStringLiteral("ORIGINAL\\PRIMARY\\AXIAL"); };
            ok = writeSeries(o, error);
        } else if (c.name == QLatin1String("tilt_edge")) {
            // A band of bone-bright values over every row, columns 6 to 25: any row shifted out
            // of a cropped grid would take bone with it.
            o.tiltDegrees = 20.0;
            o.value = [](int x, int y, int z) { return x >= 6 && x <= 25 ? 1500 + ((x + 2 * y + 3 * z) % 40) : 0; };
            ok = writeSeries(o, error);
        } else if (c.name == QLatin1String("dti") || c.name == QLatin1String("instance_order") || c.name.startsWith(QLatin1String("ge_pepolar_"))) {
            // Volumes at the same 10 positions, each with its own values: stored + 100 x volume
            // (ge_pepolar_M: the reversed-polarity ones of mode M stored upside down, as the
            // scanner writes them).
            o.studyUid = newUid();
            o.seriesUid = newUid();
            o.g.slices = 10;
            o.modality = QStringLiteral("MR");
            o.intercept = 0.0;
            const bool pepolar = c.name.startsWith(QLatin1String("ge_pepolar_"));
            const int pepolarMode = pepolar ? c.name.right(1).toInt() : -1;
            const int volumes = pepolar ? 4 : 3;
            for (int v = 0; v < volumes && ok; ++v) {
                SeriesOptions part = o;
                part.prefix = QStringLiteral("V%1_").arg(v);
                part.instanceBase = v * o.g.slices;
                const int rows = o.g.rows;
                const bool upsideDown = pepolar && pepolarReversed(pepolarMode, v);
                part.value = [v, rows, upsideDown](int x, int y, int z) { return storedValue(x, upsideDown ? rows - 1 - y : y, z) + 100 * v; };
                if (c.name == QLatin1String("dti")) {
                    part.bValue = v == 0 ? 0.0 : 1000.0;
                    part.hasDirection = v > 0;
                    part.bDirection = v == 1 ? std::array<double, 3>{1, 0, 0} : std::array<double, 3>{0, 1, 0};
                } else if (pepolar) {
                    part.temporalPosition = v + 1;
                    part.pulseSequence = QStringLiteral("research/ABCD/epi_pepolar");
                    part.userData12 = pepolarMode;
                    part.locationsInAcquisition = o.g.slices;
                }
                ok = writeSeries(part, error);
            }
        } else if (c.name == QLatin1String("series_numbers")) {
            o.studyUid = newUid();
            o.seriesUid = newUid();
            o.g.slices = 10;
            o.seriesNumber = 3;
            ok = writeSeries(o, error);
            SeriesOptions second = o;
            second.prefix = QStringLiteral("B");
            second.seriesNumber = 4;
            second.value = [](int x, int y, int z) { return storedValue(x, y, z) + 50; };
            ok = ok && writeSeries(second, error);
        } else if (c.name == QLatin1String("two_series")) {
            ok = writeSeries(o, error);
            SeriesOptions second = o;
            second.g.columns = 20, second.g.rows = 20, second.g.slices = 8;
            second.prefix = QStringLiteral("B");
            second.seriesNumber = 2;
            second.description = QStringLiteral("Second series");
            ok = ok && writeSeries(second, error);
        } else if (c.name == QLatin1String("two_phases") || c.name == QLatin1String("duplicates")) {
            o.studyUid = newUid();
            o.seriesUid = newUid();
            o.g.slices = 10;
            const bool phases = c.name == QLatin1String("two_phases");
            o.triggerTime = phases ? 0.0 : -1.0;
            ok = writeSeries(o, error);
            SeriesOptions second = o;
            second.prefix = QStringLiteral("B");
            second.triggerTime = phases ? 400.0 : -1.0;
            ok = ok && writeSeries(second, error);
        } else if (c.name == QLatin1String("localizer")) {
            ok = writeSeries(o, error);
            SliceSpec scout;
            scout.studyUid = newUid();
            // The localizer shares the series UID of the stack: read it back from a slice.
            DcmFileFormat probe;
            const QString first = QDir(o.folder).entryList({QStringLiteral("*.dcm")}, QDir::Files, QDir::Name).value(0);
            probe.loadFile(OFFilename(QFile::encodeName(QDir(o.folder).filePath(first)).constData()));
            OFString seriesUid, studyUid;
            probe.getDataset()->findAndGetOFString(DCM_SeriesInstanceUID, seriesUid);
            probe.getDataset()->findAndGetOFString(DCM_StudyInstanceUID, studyUid);
            scout.seriesUid = QString::fromLatin1(seriesUid.c_str());
            scout.studyUid = QString::fromLatin1(studyUid.c_str());
            scout.imageType = QStringLiteral("ORIGINAL\\PRIMARY\\LOCALIZER");
            scout.orientation = {0, 1, 0, 0, 0, -1};
            scout.position = {0, -20, 60};
            scout.instanceNumber = 99;
            scout.columns = o.g.columns, scout.rows = o.g.rows;
            scout.pixels = slicePixels(o.g, 0, false, false);
            ok = ok && writeSlice(QDir(o.folder).filePath(QStringLiteral("SCOUT.dcm")), scout, error);
        } else {
            ok = writeSeries(o, error);
        }
        if (!ok) return {};
        names << c.name;
    }
    // A non-DICOM file and an empty file in the shuffled folder: skipped and counted.
    QFile text(QDir(folder).filePath(QStringLiteral("shuffled/README.txt")));
    if (text.open(QIODevice::WriteOnly)) text.write("Exported by a PACS viewer.\n");
    QFile empty(QDir(folder).filePath(QStringLiteral("shuffled/EMPTY")));
    if (empty.open(QIODevice::WriteOnly)) empty.close();
    return names;
}

bool writeLargeCt(const QString& folder, int columns, int rows, int slices, QString* error, double tiltDegrees) {
    SeriesOptions o;
    o.folder = folder;
    o.g.columns = columns, o.g.rows = rows, o.g.slices = slices;
    o.g.columnSpacing = o.g.rowSpacing = 0.7;
    o.g.sliceStep = 0.625;
    o.shuffleNames = true;
    o.tiltDegrees = tiltDegrees;
    o.description = QStringLiteral("Benchmark CT");
    return writeSeries(o, error);
}

}  // namespace synthetic
