#pragma once
// VTK's image formats, as ParaView users have their volumes:
//
//   .vti   VTK XML ImageData: DataArrays inline as ascii or base64 binary, or appended (raw or
//          base64), each with or without vtkZLibDataCompressor blocks, UInt32 or UInt64 headers,
//          little- or big-endian; Int8 to Float64 (64-bit types narrowed to float, with a
//          warning); every point-data array (and every component of a vector) a field; spacing,
//          origin, Direction and extents, one or several pieces.
//   .vtk   legacy STRUCTURED_POINTS, ASCII or BINARY (big-endian): SCALARS and FIELD arrays.
//
// Written: .vti, appended raw, zlib-compressed, UInt64 headers, one DataArray per field.
//
// Hand-written rather than through Debian's libvtk9: the image-data subset is a few hundred lines
// over QXmlStreamReader, Qt's base64 and zlib, while linking VTK would add some 100 MB of
// libraries to the package for one reader, and VTK's readers do not check a header's claims
// against the file before they allocate (this reader does, as the others here do, and is fuzzed).
// ParaView's own readers and writers are the test oracle (tests/data/vtk, written by pvpython).

#include "tfd/JobRunner.h"
#include "tfd/Volume.h"

#include <QString>

#include <memory>

namespace tfd::io {

// `reduce` as the other readers' (ReducedRead.h): one scalar array appended raw streams into a
// reduced copy; other layouts are read whole.
std::shared_ptr<Volume> readVti(const QString& path, JobControl& control, QString* error, int reduce = 0);
std::shared_ptr<Volume> readLegacyVtk(const QString& path, JobControl& control, QString* error);
bool writeVti(const Volume& volume, const QString& path, QString* error);

// In memory, for the fuzz target: `name` stands for the file in messages.
std::shared_ptr<Volume> parseVti(const QByteArray& bytes, const QString& name, JobControl& control, QString* error);
std::shared_ptr<Volume> parseLegacyVtk(const QByteArray& bytes, const QString& name, JobControl& control, QString* error);

}  // namespace tfd::io
