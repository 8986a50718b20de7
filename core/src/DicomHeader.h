#pragma once
// The facts the importer reads from one DICOM file's header, and the reading itself (DCMTK).
// Kept apart from the series logic so that the grouping and geometry code is plain C++.

#include "tfd/DicomImport.h"

#include <array>
#include <optional>
#include <vector>

class DcmItem;

namespace tfd::dicom::internal {

using Orientation = std::array<double, 6>;  // row cosine, then column cosine

struct FrameGeometry {
    std::optional<Volume::Vector3> position;
    std::optional<Orientation> orientation;
    std::optional<std::array<double, 2>> pixelSpacing;  // row spacing, column spacing
    std::optional<double> slope, intercept;
};

struct FileHeader {
    QString path;
    QString patientName, patientId, studyUid, studyDate, studyDescription;
    QString seriesUid, seriesDescription, modality, seriesDate, imageType, sopClassUid;
    int seriesNumber = 0, instanceNumber = 0, echoNumber = 0, acquisitionNumber = 0, temporalPosition = 0;
    double triggerTime = 0.0;
    bool hasTriggerTime = false;

    PixelFormat format;
    int frames = 1;
    bool enhanced = false;  // geometry from the functional groups

    std::optional<Volume::Vector3> position;
    std::optional<Orientation> orientation;
    std::optional<std::array<double, 2>> pixelSpacing;
    double sliceThickness = 0.0;
    double gantryTilt = 0.0;
    double slope = 1.0, intercept = 0.0;
    std::vector<WindowPreset> windows;
    std::vector<FrameGeometry> frameGeometry;  // per frame: enhanced objects, or GridFrameOffsetVector
};

// Reads the header (large values stay on disk). On failure returns nullopt and sets *reason to
// a message for the user (without the file name, which the caller has).
std::optional<FileHeader> readHeader(const QString& path, QString* reason);

// The paths a DICOMDIR lists, resolved against its folder (case-insensitively, as CD exports
// need). *missing counts the listed files not found.
QStringList readDicomDir(const QString& path, int* listed, int* missing, QString* error);

// Case-insensitive resolution of a relative path below `base`, one component at a time.
QString resolveCaseInsensitive(const QString& base, const QStringList& components);

QString tr(const char* text);

}  // namespace tfd::dicom::internal
