#pragma once
// Readers for NRRD (.nrrd, .nhdr + detached data; raw or gzip; either endianness) and MetaImage
// (.mha, .mhd + .raw/.zraw; zlib-compressed or not). Both headers are a few lines of "key: value"
// text. They are parsed here by hand, because Debian's teem and ITK libraries would bring large C
// and C++ stacks for those few lines; zlib does the decompression. Every size a header claims is
// checked against the file before anything is allocated. NIfTI goes through Debian's nifti2
// library (NiftiIO.cpp); raw files need only the parameters the user or the file name gives.

#include "tfd/JobRunner.h"
#include "tfd/Volume.h"
#include "tfd/VolumeIO.h"

#include <QString>

#include <array>
#include <memory>
#include <optional>

namespace tfd::io {

// `reduce` (ReducedRead.h): 0 opens a reduced copy only when the volume does not fit in memory,
// 1 never, N by N. `box`: only that sub-volume of the file's grid (streamed; one field).
std::shared_ptr<Volume> readNrrd(const QString& path, JobControl& control, QString* error, int reduce = 0,
                                 const std::optional<std::array<int, 6>>& box = std::nullopt);
std::shared_ptr<Volume> readMetaImage(const QString& path, JobControl& control, QString* error, int reduce = 0,
                                      const std::optional<std::array<int, 6>>& box = std::nullopt);
std::shared_ptr<Volume> readNifti(const QString& path, JobControl& control, QString* error);
std::shared_ptr<Volume> readRaw(const QString& path, const RawParameters& parameters, JobControl& control, QString* error, int reduce = 0,
                                const std::optional<std::array<int, 6>>& box = std::nullopt);

bool writeNrrd(const Volume& volume, const QString& path, QString* error);
bool writeMetaImage(const Volume& volume, const QString& path, QString* error);
bool writeNifti(const Volume& volume, const QString& path, QString* error);

}  // namespace tfd::io
