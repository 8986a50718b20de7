#include "tfd/Mpr.h"

#include <algorithm>
#include <cmath>

namespace tfd {

namespace {

using Vec = std::array<double, 3>;

// The grid axis whose direction is closest to `lps` (patient axis), and whether it runs along it.
std::pair<int, bool> axisAlong(const Volume& v, const Vec& lps, int exclude = -1, int exclude2 = -1) {
    int best = -1;
    double bestDot = 0.0;
    for (int a = 0; a < 3; ++a) {
        if (a == exclude || a == exclude2) continue;
        const auto& m = v.direction();
        const double d = m[std::size_t(a)] * lps[0] + m[std::size_t(3 + a)] * lps[1] + m[std::size_t(6 + a)] * lps[2];
        if (best < 0 || std::abs(d) > std::abs(bestDot)) best = a, bestDot = d;
    }
    return {best, bestDot >= 0.0};
}

}  // namespace

Mpr::Mapping Mpr::mapping(const Volume& volume, Plane plane) {
    // Image right and image down, in LPS (x: left, y: posterior, z: superior).
    Vec right{1, 0, 0}, down{0, 1, 0};
    if (plane == Plane::Coronal) right = {1, 0, 0}, down = {0, 0, -1};
    if (plane == Plane::Sagittal) right = {0, 1, 0}, down = {0, 0, -1};
    const auto [xAxis, xAlong] = axisAlong(volume, right);
    const auto [yAxis, yAlong] = axisAlong(volume, down, xAxis);
    Mapping m;
    m.xAxis = xAxis;
    m.yAxis = yAxis;
    m.sliceAxis = 3 - xAxis - yAxis;
    m.flipX = !xAlong;
    m.flipY = !yAlong;
    return m;
}

QString Mpr::name(Plane plane) {
    switch (plane) {
        case Plane::Axial: return tr("Axial");
        case Plane::Coronal: return tr("Coronal");
        case Plane::Sagittal: return tr("Sagittal");
    }
    return {};
}

int Mpr::sliceCount(const Volume& volume, Plane plane) { return volume.dimensions()[std::size_t(mapping(volume, plane).sliceAxis)]; }

QSize Mpr::imageSize(const Volume& volume, Plane plane) {
    const Mapping m = mapping(volume, plane);
    return {volume.dimensions()[std::size_t(m.xAxis)], volume.dimensions()[std::size_t(m.yAxis)]};
}

double Mpr::pixelAspect(const Volume& volume, Plane plane) {
    const Mapping m = mapping(volume, plane);
    return volume.spacing()[std::size_t(m.xAxis)] / volume.spacing()[std::size_t(m.yAxis)];
}

int Mpr::grey(double value, double centre, double width) {
    if (!std::isfinite(value)) return 0;
    width = std::max(width, 1.0);
    const double lo = centre - 0.5 - (width - 1.0) / 2.0, hi = centre - 0.5 + (width - 1.0) / 2.0;
    if (value <= lo) return 0;
    if (value > hi) return 255;
    return int(std::lround(((value - (centre - 0.5)) / (width - 1.0) + 0.5) * 255.0));
}

Mpr::Voxel Mpr::voxelAt(const Volume& volume, Plane plane, int slice, QPoint pixel) {
    const Mapping m = mapping(volume, plane);
    const auto& d = volume.dimensions();
    Voxel v{0, 0, 0};
    const int nx = d[std::size_t(m.xAxis)], ny = d[std::size_t(m.yAxis)];
    const int x = std::clamp(pixel.x(), 0, nx - 1), y = std::clamp(pixel.y(), 0, ny - 1);
    v[std::size_t(m.xAxis)] = m.flipX ? nx - 1 - x : x;
    v[std::size_t(m.yAxis)] = m.flipY ? ny - 1 - y : y;
    v[std::size_t(m.sliceAxis)] = std::clamp(slice, 0, d[std::size_t(m.sliceAxis)] - 1);
    return v;
}

QPoint Mpr::pixelOf(const Volume& volume, Plane plane, const Voxel& voxel) {
    const Mapping m = mapping(volume, plane);
    const auto& d = volume.dimensions();
    const int nx = d[std::size_t(m.xAxis)], ny = d[std::size_t(m.yAxis)];
    const int x = voxel[std::size_t(m.xAxis)], y = voxel[std::size_t(m.yAxis)];
    return {m.flipX ? nx - 1 - x : x, m.flipY ? ny - 1 - y : y};
}

int Mpr::sliceOf(const Volume& volume, Plane plane, const Voxel& voxel) { return voxel[std::size_t(mapping(volume, plane).sliceAxis)]; }

QImage Mpr::render(const Volume& volume, Plane plane, int slice, double centre, double width, int field) {
    return render(volume, plane, slice, centre, width, field, Slab{});
}

std::pair<int, int> Mpr::slabSlices(const Volume& volume, Plane plane, int slice, const Slab& slab) {
    if (slab.mode == SlabMode::Off) return {slice, slice};
    const int axis = mapping(volume, plane).sliceAxis;
    const double spacing = volume.spacing()[std::size_t(axis)];
    const int half = spacing > 0 ? int(std::floor(std::max(0.0, slab.thicknessMm) / 2.0 / spacing + 1e-9)) : 0;
    const int count = sliceCount(volume, plane);
    return {std::clamp(slice - half, 0, count - 1), std::clamp(slice + half, 0, count - 1)};
}

QImage Mpr::render(const Volume& volume, Plane plane, int slice, double centre, double width, int field, const Slab& slab) {
    // The mapping once per image, then a stride walk: this runs on every crosshair move.
    const Mapping m = mapping(volume, plane);
    const auto& d = volume.dimensions();
    const int nx = d[std::size_t(m.xAxis)], ny = d[std::size_t(m.yAxis)];
    const std::array<std::ptrdiff_t, 3> stride{1, d[0], std::ptrdiff_t(d[0]) * d[1]};
    const std::ptrdiff_t sx = m.flipX ? -stride[std::size_t(m.xAxis)] : stride[std::size_t(m.xAxis)];
    const std::ptrdiff_t sy = m.flipY ? -stride[std::size_t(m.yAxis)] : stride[std::size_t(m.yAxis)];
    const Voxel corner = voxelAt(volume, plane, slice, {0, 0});
    const std::ptrdiff_t start = std::ptrdiff_t(volume.index(corner[0], corner[1], corner[2]));
    QImage image(nx, ny, QImage::Format_Grayscale8);
    const ScalarField& values = volume.field(std::clamp(field, 0, volume.fieldCount() - 1));
    // The slab's slices relative to this one (0 and 0 without a slab), along the grid's slice axis.
    const auto [first, last] = slabSlices(volume, plane, slice, slab);
    const std::ptrdiff_t sz = stride[std::size_t(m.sliceAxis)];
    const int from = first - slice, to = last - slice;
    for (int y = 0; y < ny; ++y) {
        uchar* line = image.scanLine(y);
        for (int x = 0; x < nx; ++x) {
            const std::ptrdiff_t at = start + y * sy + x * sx;
            double v = values.value(std::size_t(at + from * sz));
            for (int k = from + 1; k <= to; ++k) {
                const double w = values.value(std::size_t(at + k * sz));
                v = slab.mode == SlabMode::Maximum ? std::max(v, w) : slab.mode == SlabMode::Minimum ? std::min(v, w) : v + w;
            }
            if (slab.mode == SlabMode::Mean) v /= double(to - from + 1);
            const int g = grey(v, centre, width);
            line[x] = uchar(volume.invertedDisplay ? 255 - g : g);
        }
    }
    return image;
}

std::pair<double, double> Mpr::defaultWindow(const Volume& volume, int field) {
    // The data's window presets are the primary field's (DICOM's); other fields show their range.
    if (field == 0 && !volume.windows.empty()) return {volume.windows.front().centre, volume.windows.front().width};
    const ValueRange r = volume.field(std::clamp(field, 0, volume.fieldCount() - 1)).range();
    return {(r.min + r.max) / 2.0 + 0.5, std::max(1.0, r.span() + 1.0)};
}

}  // namespace tfd
