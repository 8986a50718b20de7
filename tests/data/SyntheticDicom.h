#pragma once
// DICOM series written with DCMTK itself, each one a case a PACS export throws at an importer:
// shuffled names, reverse order, two series in a folder, a localizer, a missing slice, gantry
// tilt, fractional rescale, signed 12-bit with garbage high bits, MONOCHROME1, no meta header,
// every compressed syntax Debian's DCMTK encodes, and an enhanced multi-frame CT whose frames are
// out of order. The voxel values follow storedValue(), so tests know every expected value.

#include <QString>
#include <QStringList>

#include <array>

namespace synthetic {

struct Geometry {
    int columns = 32, rows = 24, slices = 20;
    double columnSpacing = 0.7, rowSpacing = 0.8, sliceStep = 1.5;
    std::array<double, 3> origin{-10.0, -20.0, 30.0};
    std::array<double, 6> orientation{1, 0, 0, 0, 1, 0};  // row cosine, column cosine
};

// The stored (pre-rescale) value at column x, row y of slice z: distinct along every axis.
int storedValue(int x, int y, int z);
// GE epi_pepolar: whether volume `volume` (0-based, in acquisition order) of a series in
// UserData12 mode `mode` has reversed phase-encoding polarity, and so is stored with its rows
// reversed. The rule as the public dcm_qa_polar set states it: 0 fwd, 1 rev, 2 rev-fwd (the 1st,
// 3rd, ... volumes reversed), 3 fwd-rev (the 2nd, 4th, ...).
bool pepolarReversed(int mode, int volume);

struct Case {
    QString name;         // folder name below the output folder
    QString description;  // what it exercises
    Geometry geometry;
    double slope = 1.0, intercept = -1024.0;
    int expectedSeries = 1;
};

// The cases writeAll() writes, in order.
QList<Case> cases();

// Writes every case into `folder`/<case name>/; returns the case names. Throws nothing; returns an
// empty list and sets *error when DCMTK fails.
QStringList writeAll(const QString& folder, QString* error);

// A CT series of `slices` 512 x 512 slices (int16 stored, intercept -1024) for the benchmark.
// With `tiltDegrees`, the slices' positions are sheared as a tilted gantry writes them.
bool writeLargeCt(const QString& folder, int columns, int rows, int slices, QString* error, double tiltDegrees = 0.0);

}  // namespace synthetic
