#pragma once
// Readers for NRRD (.nrrd, .nhdr + detached data; raw or gzip; either endianness) and MetaImage
// (.mha, .mhd + .raw/.zraw; zlib-compressed or not). Both headers are a few lines of "key: value"
// text. They are parsed here by hand, because Debian's teem and ITK libraries would bring large C
// and C++ stacks for those few lines; zlib does the decompression. Every size a header claims is
// checked against the file before anything is allocated.

#include "tfd/JobRunner.h"
#include "tfd/Volume.h"

#include <QString>

#include <memory>

namespace tfd::io {

std::shared_ptr<Volume> readNrrd(const QString& path, JobControl& control, QString* error);
std::shared_ptr<Volume> readMetaImage(const QString& path, JobControl& control, QString* error);

}  // namespace tfd::io
