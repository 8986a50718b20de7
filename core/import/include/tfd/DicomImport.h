#pragma once
#include "tfd/tfimport_export.h"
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

// One 2D image of a series: a file, one frame of a multi-frame file, or one tile of a mosaic.
struct Slice {
    QString file;
    int frame = 0;                            // 0-based frame within the file
    int tile = -1;                            // a Siemens mosaic's tile (row-major), or -1
    Volume::Vector3 position{0.0, 0.0, 0.0};  // ImagePositionPatient of its first pixel (LPS, mm)
    double offset = 0.0;                      // position projected on the slice normal
    double slope = 1.0;
    double intercept = 0.0;
    bool flipRows = false;  // stored with its rows reversed (GE epi_pepolar)
};

// A Siemens mosaic: the slices of a volume tiled in one image. Slices' tiles are cut from a
// montage of this size, tilesPerRow tiles of the series' format size across.
struct Mosaic {
    int montageColumns = 0, montageRows = 0, tilesPerRow = 0;
    bool active() const { return tilesPerRow > 0; }
};

// One volume of a 4D series (several volumes at the same positions: time points, b-values,
// phases, echoes of one file), named by what tells it apart.
struct SeriesVolume {
    QString name;
    std::vector<Slice> slices;  // sorted by offset, as the series' slices
};

// What the importer did to the data, named for the user and for scripts (`info --json`).
struct Correction {
    QString kind;    // "resampled", "sheared", "grid-grown", "split", "merged", "mosaic", "4d", "rows-flipped"
    QString detail;  // in words
};

// How the pixels are stored: the same for every slice of a series (a difference splits it).
struct PixelFormat {
    int rows = 0;
    int columns = 0;
    int samplesPerPixel = 1;
    int bitsAllocated = 16;
    int bitsStored = 16;
    bool isSigned = false;
    QString photometric;         // MONOCHROME2, MONOCHROME1, RGB, YBR_FULL, ...
    QString transferSyntax;      // UID
    QString transferSyntaxName;  // as DCMTK names it
};

struct TFIMPORT_EXPORT Series {
    // Browser facts.
    QString patientName, patientId, studyUid, studyDate, studyDescription;
    QString seriesUid, seriesDescription, modality, seriesDate;
    QString frameOfReferenceUid;  // of its first image
    int seriesNumber = 0;
    QString splitReason;    // why this stack was split from the others of its SeriesInstanceUID
    double splitOrder = 0;  // the value it was split by, for a numeric order (acquisition 2 before 10)

    PixelFormat format;                 // of each slice (a mosaic's tile)
    std::vector<Slice> slices;          // sorted by offset along the normal (a 4D series: its first volume's)
    std::vector<SeriesVolume> volumes;  // a 4D series: every volume (more than one); else empty
    Mosaic mosaic;

    // The grid the loaded volume will have (after any resampling).
    Volume::Dimensions dimensions{0, 0, 0};
    Volume::Vector3 spacing{1.0, 1.0, 1.0};
    Volume::Vector3 origin{0.0, 0.0, 0.0};
    Volume::Matrix3 direction{1, 0, 0, 0, 1, 0, 0, 0, 1};
    ScalarType outputType = ScalarType::Int16;

    bool resampleEvenly = false;  // uneven spacing or missing slices: interpolate along the normal
    double tiltDegrees = 0.0;     // gantry tilt found in the positions: shear back in the plane
    // The tilt's shear moves slices within the plane: the grid grows to hold every shifted
    // slice, with this many columns and rows before the first slice's origin.
    int leadColumns = 0, leadRows = 0;
    QString refusal;       // non-empty: the series cannot be loaded, and this says why
    QStringList warnings;  // what the user should know (gaps, tilt, left-out images, ...)
    std::vector<Correction> corrections;
    std::vector<WindowPreset> windows;

    int fileCount() const;
    QStringList files() const;
    int volumeCount() const { return volumes.empty() ? 1 : int(volumes.size()); }
    std::size_t byteSize() const;  // of the loaded volume (every volume of a 4D series), for the memory check
    void addCorrection(const QString& kind, const QString& detail) { corrections.push_back({kind, detail}); }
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

class TFIMPORT_EXPORT Importer {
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

    // Loads series `index` of a scan: a 4D series as one field per volume (named), or only
    // `volume` of it. Returns nullptr and sets *error (naming the file and the problem) on
    // failure, on cancel, or when the volume would not fit in memory.
    static std::shared_ptr<Volume> load(const Series& series, JobControl& control, QString* error, int volume = -1);
};

}  // namespace tfd::dicom
