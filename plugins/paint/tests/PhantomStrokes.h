#pragma once
// Strokes on the sample phantom as a user paints them, for the paint tests: keep discs on the
// brain inside the bony shell and hide discs on everything around it, on three axial slices.
#include "PaintStrokes.h"

#include "tfd/SamplePhantom.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace tfd::paint::test {

// Normalised coordinates of a voxel of the phantom, as SamplePhantom paints them.
inline double normalised(int i, int size) { return (2.0 * i + 1.0) / size - 1.0; }
inline int voxelOf(double n, int size) { return int(std::lround(((n + 1.0) * size - 1.0) / 2.0)); }

// Keep strokes on the brain inside the bony shell, hide strokes on everything around it, on three
// axial slices, as a user would paint them: a few discs each.
inline StrokeMask phantomStrokes(const Volume& volume, int size) {
    StrokeMask mask(volume.dimensions());
    const double cx = 0.30, cy = 0.12, cz = -0.40;  // the brain's centre
    auto at = [&](double x, double y, double z) { return QVector3D(float(voxelOf(x, size)), float(voxelOf(y, size)), float(voxelOf(z, size))); };
    for (const double dz : {-0.12, 0.0, 0.12}) {
        const double z = cz + dz;
        for (const auto& [dx, dy] : {std::pair{0.0, 0.0}, std::pair{0.12, 0.0}, std::pair{-0.1, 0.08}})
            mask.dab(volume, at(cx + dx, cy + dy, z), 2, 4.0, kKeep, nullptr);
        // The shell, the soft tissue beside it, fat, air, the spine and the vessel.
        for (const auto& [x, y] : {std::pair{cx + 0.28, cy}, std::pair{cx - 0.28, cy}, std::pair{0.0, -0.3}, std::pair{-0.3, 0.4},
                                   std::pair{0.84, 0.0}, std::pair{0.95, 0.9}, std::pair{0.0, 0.46}, std::pair{0.16, -0.26}})
            mask.dab(volume, at(x, y, z), 2, 3.0, kHide, nullptr);
        // Where the body's fat meets its soft tissue the blurred values pass the brain's: the rim a
        // user sees light up and paints away, on the left and at the back.
        const double across = std::sqrt(std::max(0.0, 1.0 - z * z / (0.86 * 0.86)));
        mask.dab(volume, at(-0.80 * across, 0.0, z), 2, 3.0, kHide, nullptr);
        mask.dab(volume, at(0.0, -0.64 * across, z), 2, 3.0, kHide, nullptr);
    }
    return mask;
}

// Keep strokes on the body's soft tissue, hide strokes on everything else (fat, air, the lung, the
// spine, the vessel, the shell and the brain), on three axial slices.
inline StrokeMask phantomSoftTissueStrokes(const Volume& volume, int size) {
    StrokeMask mask(volume.dimensions());
    auto at = [&](double x, double y, double z) { return QVector3D(float(voxelOf(x, size)), float(voxelOf(y, size)), float(voxelOf(z, size))); };
    for (const double z : {-0.4, 0.0, 0.35}) {
        for (const auto& [x, y] : {std::pair{0.0, -0.3}, std::pair{0.55, -0.2}, std::pair{-0.2, 0.35}, std::pair{0.3, 0.45}})
            mask.dab(volume, at(x, y, z), 2, 4.0, kKeep, nullptr);
        for (const auto& [x, y] : {std::pair{0.84, 0.0}, std::pair{0.95, 0.9}, std::pair{0.0, 0.46}, std::pair{0.16, -0.26}, std::pair{-0.36, -0.02},
                                   std::pair{0.30, 0.12}, std::pair{0.58, 0.12}})
            mask.dab(volume, at(x, y, z), 2, 3.0, kHide, nullptr);
    }
    return mask;
}

// A voxel's normalised coordinates, as SamplePhantom paints them.
inline std::array<double, 3> normalisedAt(const Volume& volume, std::size_t i, int size) {
    const auto& d = volume.dimensions();
    const std::size_t nx = std::size_t(d[0]), nxy = nx * std::size_t(d[1]);
    return {normalised(int(i % nx), size), normalised(int((i / nx) % std::size_t(d[1])), size), normalised(int(i / nxy), size)};
}

inline double materialOf(const Volume& volume, std::size_t i, int size) {
    const auto [x, y, z] = normalisedAt(volume, i, size);
    return SamplePhantom::materialAt(x, y, z);
}

// Whether a voxel of the phantom (of `size`^3) is brain by construction.
inline bool isBrain(const Volume& volume, std::size_t i, int size) { return materialOf(volume, i, size) == SamplePhantom::kBrain; }

// Brain not mixed with its neighbours by the blur: within 3 HU of the material before the noise.
inline bool isPureBrain(const Volume& volume, std::size_t i, int size) {
    const auto [x, y, z] = normalisedAt(volume, i, size);
    return SamplePhantom::materialAt(x, y, z) == SamplePhantom::kBrain &&
           std::abs(SamplePhantom::valueAt(x, y, z, size) - SamplePhantom::kBrain) < 3.0;
}

}  // namespace tfd::paint::test
