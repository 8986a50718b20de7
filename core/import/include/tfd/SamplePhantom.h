#pragma once
#include "tfd/tfimport_export.h"
// The built-in sample: a deterministic procedural CT-like phantom in Hounsfield units, so the
// first start shows a rendered volume and every designer has real structure to work on: fat and
// soft tissue with blurred boundaries, an air-filled cavity (lung-like), a thin bony shell, a
// spine-like bone column and a contrast-filled vessel, with a little deterministic noise.

#include "tfd/Volume.h"

#include <memory>

namespace tfd {

struct SamplePhantom {
    // Materials, in HU, as painted.
    static constexpr double kAir = -1000, kLung = -850, kFat = -100, kSoftTissue = 40, kBrain = 30, kVessel = 300, kSpine = 700, kShell = 900;
    static constexpr int kDefaultSize = 160;
    // Boundary blur, Gaussian sigma in voxels.
    static constexpr double kBlurVoxels = 1.2;

    // size^3 int16 voxels, 1 mm spacing, centred on the origin.
    TFIMPORT_EXPORT static std::shared_ptr<Volume> create(int size = kDefaultSize);
    // The noise-free value at normalised coordinates p in [-1, 1]^3, for tests.
    TFIMPORT_EXPORT static double valueAt(double x, double y, double z, int size = kDefaultSize);
    // The material painted at p (normalised coordinates) before the blur: the truth classifiers
    // are measured against.
    TFIMPORT_EXPORT static double materialAt(double x, double y, double z);
};

}  // namespace tfd
