#pragma once
// The facts the importer reads from one DICOM file's header, and the reading itself (DCMTK).
// Kept apart from the series logic so that the grouping and geometry code is plain C++.

#include "tfd/DicomImport.h"

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

class DcmItem;

namespace tfd::dicom::internal {

using Orientation = std::array<double, 6>;  // row cosine, then column cosine

// Diffusion weighting of an image or frame: the b-value (s/mm^2) and the gradient direction.
struct Diffusion {
    double bValue = 0.0;
    std::optional<Volume::Vector3> direction;
};

struct FrameGeometry {
    std::optional<Volume::Vector3> position;
    std::optional<Orientation> orientation;
    std::optional<std::array<double, 2>> pixelSpacing;  // row spacing, column spacing
    std::optional<double> slope, intercept;
    // What tells frames apart (enhanced objects): FrameType, the temporal position, the frame's
    // acquisition number, the dimension index values, diffusion.
    QString frameType;
    std::optional<int> temporalPosition, acquisitionNumber;
    std::vector<int> dimensionIndex;
    std::optional<Diffusion> diffusion;
};

struct FileHeader {
    QString path;
    QString patientName, patientId, studyUid, studyDate, studyDescription;
    QString seriesUid, seriesDescription, modality, seriesDate, imageType, sopClassUid, frameOfReferenceUid;
    int seriesNumber = 0, instanceNumber = 0, echoNumber = 0, acquisitionNumber = 0, temporalPosition = 0;
    double triggerTime = 0.0;
    bool hasTriggerTime = false;

    PixelFormat format;
    int frames = 1;
    bool enhanced = false;  // geometry from the functional groups

    QString manufacturer;
    std::optional<Diffusion> diffusion;  // standard or vendor tags
    // Siemens mosaics: several slices tiled in one image (ImageType MOSAIC, (0019,100A)), with the
    // slice normal of the CSA header (its sign orders the tiles).
    int mosaicImages = 0;
    std::optional<Volume::Vector3> csaSliceNormal;
    // GE research EPI with reversed phase encoding: PulseSequenceName (0019,109C) and
    // UserData12 (0019,10B3), which say which volumes were stored with their rows reversed.
    QString pulseSequenceName;
    int geUserData12 = -1;

    std::optional<Volume::Vector3> position;
    std::optional<Orientation> orientation;
    std::optional<std::array<double, 2>> pixelSpacing;
    double sliceThickness = 0.0;
    double spacingBetweenSlices = 0.0;
    double gantryTilt = 0.0;
    double slope = 1.0, intercept = 0.0;
    std::vector<WindowPreset> windows;
    std::vector<FrameGeometry> frameGeometry;  // per frame: enhanced objects, or GridFrameOffsetVector
};

// Reads the header (large values stay on disk). On failure returns nullopt and sets *reason to
// a message for the user (without the file name, which the caller has).
std::optional<FileHeader> readHeader(const QString& path, QString* reason);

// The image files a DICOMDIR lists, resolved against its folder (case-insensitively, as CD
// exports need). Records that point at another directory file (Philips discs: a STUDY record's
// file is itself a DICOMDIR holding SERIES records, whose files list the images) are followed to
// any depth, told by their content, not their name; cycles and more than 16 levels are refused.
// *missing counts the listed files not found.
struct DicomDirListing {
    QStringList images;
    QStringList directoryFiles;  // the lower directory files followed
    int listed = 0, missing = 0, directories = 0;
    QString error;
};
DicomDirListing readDicomDir(const QString& path);

// The values of a Siemens CSA header (0029,1010 or 0029,1020) by name, for the few the importer
// needs; empty when the element is not a CSA2 header ("SV10").
std::map<QString, QStringList> parseCsaHeader(const std::uint8_t* data, std::size_t size);

// Case-insensitive resolution of a relative path below `base`, one component at a time.
QString resolveCaseInsensitive(const QString& base, const QStringList& components);

QString tr(const char* text);
QString tr(const char* text, const char* disambiguation, int n);

}  // namespace tfd::dicom::internal
