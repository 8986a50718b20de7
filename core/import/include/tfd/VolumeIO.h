#pragma once
#include "tfd/tfimport_export.h"
// Opening and writing volumes by "source": a string that names what to open, so that the app (on
// the job runner), the CLI and sessions share one entry point.
//
//   PATH                      a NRRD, MetaImage, NIfTI or raw file (raw: dimensions and type in
//                             its name, e.g. engine_256x256x128_uint8.raw), a DICOM file, a
//                             DICOMDIR or a folder of DICOM files (the largest series)
//   dicom-series:N:PATH       series N of the scan of PATH (as `tfdesigner-cli info` numbers them)
//   raw:WxHxD:TYPE:ENDIAN:SKIP:SXxSYxSZ:PATH
//                             a raw file described in full (the raw dialog writes this)
//   fields:PATH|PATH|...      several files on one grid, opened as one multi-field volume
//   sample: / sample:N        the built-in phantom

#include "tfd/JobRunner.h"
#include "tfd/Volume.h"

#include <QCoreApplication>
#include <QStringList>

#include <array>
#include <memory>
#include <optional>

namespace tfd {

// How to read a headerless file.
struct TFIMPORT_EXPORT RawParameters {
    Volume::Dimensions dimensions{0, 0, 0};
    ScalarType type = ScalarType::UInt8;
    bool bigEndian = false;
    qint64 headerBytes = 0;  // bytes to skip; -1: the voxels are the last bytes of the file
    Volume::Vector3 spacing{1.0, 1.0, 1.0};

    QString toSource(const QString& path) const;
    // Parses a "raw:" source; nullopt when it is not one or is malformed.
    static std::optional<RawParameters> fromSource(const QString& source, QString* path);
    // What a name such as "engine_256x256x128_uint8.raw" or "head-512x512x300-int16-be-0.5x0.5x1mm.raw"
    // tells. *complete is set when the dimensions and type are known and `fileSize` (when > 0)
    // matches them; a missing type is guessed from the size.
    static RawParameters guessFromName(const QString& fileName, qint64 fileSize, bool* complete);
};

struct TFIMPORT_EXPORT VolumeIO {
    Q_DECLARE_TR_FUNCTIONS(tfd::VolumeIO)

public:
    static QString sampleSource(int size = 0);  // "sample:" or "sample:N"
    static bool isSample(const QString& source);
    // Series `series` of a DICOM scan; of a 4D series, only volume `volume` when it is 0 or more.
    static QString dicomSeriesSource(const QString& path, int series, int volume = -1);
    static QString fieldsSource(const QStringList& paths);
    // "reduce:N:SOURCE": a copy with every N^3 block averaged, streamed from the file (raw, NRRD, appended raw .vti,
    // MetaImage). Without it, such files too large for the free memory open reduced by the
    // smallest factor that fits, with a note (Volume::reducedBy).
    static QString reducedSource(const QString& source, int factor);
    // The source without a reduce:N: prefix.
    static QString unreducedSource(const QString& source);
    // "box:x0,x1,y0,y1,z0,z1:SOURCE": only those voxels (indices in the file's grid, inclusive),
    // streamed from a raw, NRRD or MetaImage file at full resolution (reduced only when even the
    // box does not fit the free memory). Crop to Box on a reduced copy reads its box this way.
    static QString boxSource(const QString& source, const std::array<int, 6>& box);
    // Whether `source` (with or without reduce:) is a file a box can be read from.
    static bool canReadBox(const QString& source);
    // The file or folder a source reads (for recent files and messages); empty for the sample.
    static QString pathOf(const QString& source);

    // Returns nullptr and sets *error to a message that names the file and the problem.
    static std::shared_ptr<Volume> open(const QString& source, JobControl& control, QString* error);

private:
    // `reduce`: 0 reduces only what does not fit, 1 never, N by N. openBoxed reads a box: form.
    static std::shared_ptr<Volume> openBoxed(const QString& source, int reduce, JobControl& control, QString* error);
    static std::shared_ptr<Volume> openReduced(const QString& source, int reduce, JobControl& control, QString* error,
                                               const std::optional<std::array<int, 6>>& box = std::nullopt);

public:
    // Writes .nrrd (gzip), .nhdr (+ .raw.gz), .mha, .mhd (+ .raw) or .nii / .nii.gz, with the
    // full geometry; several fields become a 4D NRRD or NIfTI.
    static bool write(const Volume& volume, const QString& path, QString* error);

    // File-dialog filters for what open() reads.
    static QStringList nameFilters();
    static QStringList writeNameFilters();
};

}  // namespace tfd
