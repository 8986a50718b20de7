#pragma once
// DICOM import with DCMTK: a single file, a folder (recursive) or a DICOMDIR becomes a list of
// series, each one a stack of slices (or frames) sorted by position, with its geometry checked
// and every file that could not be used listed with the reason.
//
// Scanning reads only the headers (large values stay on disk); loading decodes the pixels of one
// series, applies the rescale per slice or frame, and resamples uneven or tilted stacks to an
// even, orthogonal grid. Both run on a job runner's worker with progress and cancel.

#include "tfd/JobRunner.h"
#include "tfd/Volume.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <memory>
#include <vector>

namespace tfd::dicom {

struct WindowPreset {
    double centre = 0.0;
    double width = 1.0;
    QString name;  // WindowCenterWidthExplanation, or "Window N"
};

// One 2D image of a series: a file, or one frame of a multi-frame file.
struct Slice {
    QString file;
    int frame = 0;                              // 0-based frame within the file
    Volume::Vector3 position{0.0, 0.0, 0.0};    // ImagePositionPatient of its first pixel (LPS, mm)
    double offset = 0.0;                        // position projected on the slice normal
    double slope = 1.0;
    double intercept = 0.0;
};

// How the pixels are stored: the same for every slice of a series (a difference splits it).
struct PixelFormat {
    int rows = 0;
    int columns = 0;
    int samplesPerPixel = 1;
    int bitsAllocated = 16;
    int bitsStored = 16;
    bool isSigned = false;
    QString photometric;        // MONOCHROME2, MONOCHROME1, RGB, YBR_FULL, ...
    QString transferSyntax;     // UID
    QString transferSyntaxName; // as DCMTK names it
};

struct TFCORE_EXPORT Series {
    // Browser facts.
    QString patientName, patientId, studyUid, studyDate, studyDescription;
    QString seriesUid, seriesDescription, modality, seriesDate;
    int seriesNumber = 0;
    QString splitReason;  // why this stack was split from the others of its SeriesInstanceUID

    PixelFormat format;
    std::vector<Slice> slices;  // sorted by offset along the normal

    // The grid the loaded volume will have (after any resampling).
    Volume::Dimensions dimensions{0, 0, 0};
    Volume::Vector3 spacing{1.0, 1.0, 1.0};
    Volume::Vector3 origin{0.0, 0.0, 0.0};
    Volume::Matrix3 direction{1, 0, 0, 0, 1, 0, 0, 0, 1};
    ScalarType outputType = ScalarType::Int16;

    bool resampleEvenly = false;  // uneven spacing or missing slices: interpolate along the normal
    double tiltDegrees = 0.0;     // gantry tilt found in the positions: shear back in the plane
    QString refusal;              // non-empty: the series cannot be loaded, and this says why
    QStringList warnings;         // what the user should know (gaps, tilt, left-out images, ...)
    std::vector<WindowPreset> windows;

    int fileCount() const;
    QStringList files() const;
    std::size_t byteSize() const;  // of the loaded volume, for the memory check
};

struct Skipped {
    QString file;
    QString reason;
};

struct ScanResult {
    std::vector<Series> series;  // in a stable order: patient, study, series number, split
    std::vector<Skipped> skipped;
    QStringList notes;  // facts about the scan itself (e.g. the DICOMDIR fallback)
};

class TFCORE_EXPORT Importer {
    Q_DECLARE_TR_FUNCTIONS(tfd::dicom::Importer)

public:
    // Registers DCMTK's JPEG, JPEG-LS, RLE and deflate decoders (once, thread-safe).
    static void registerDecoders();

    // True when the file looks like DICOM: "DICM" after the preamble, or a dataset without meta
    // header that starts with a plausible group. Cheap: reads 132 bytes.
    static bool looksLikeDicom(const QString& path);
    // A folder, a DICOMDIR, or a file that looks like DICOM.
    static bool canOpen(const QString& path);

    // Throws nothing; a path that is neither gives one skipped entry.
    static ScanResult scan(const QString& path, JobControl& control);

    // Loads series `index` of a scan. Returns nullptr and sets *error (naming the file and the
    // problem) on failure, on cancel, or when the volume would not fit in memory.
    static std::shared_ptr<Volume> load(const Series& series, JobControl& control, QString* error);
};

}  // namespace tfd::dicom
