#include "tfd/Illumination.h"
#include "tfd/LabelMap.h"
#include "tfd/Parallel.h"
#include "tfd/RenderSupport.h"

#include <QtGlobal>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace tfd {

namespace {

// Extinction per mm of an opacity defined per `unitMm` of ray (the renderers' opacity is per
// smallest voxel spacing).
float extinctionOf(float alpha, float unitMm) { return alpha <= 0.f ? 0.f : -std::log(1.f - std::min(alpha, 0.9999f)) / unitMm; }

// Every 16-bit word's extinction under a 1D table over an axis whose words span `dataRange` (a
// table entry per word, 256 KB, so a steep TF edge is classified as the renderers classify it).
std::vector<float> wordExtinction(const Table1D& t, const ValueRange& dataRange, float unitMm) {
    const TableMapping m = TableMapping::of(t.axis.range, int(t.table.size()), dataRange);
    std::vector<float> cache(65536);
    const int n = int(t.table.size());
    for (int word = 0; word < 65536; ++word) {
        const float u = std::clamp(float(word) / 65535.f * m.scale + m.offset, 0.f, float(n - 1));
        const int i0 = std::min(int(u), n - 1), i1 = std::min(i0 + 1, n - 1);
        const float f = u - float(i0);
        cache[std::size_t(word)] = extinctionOf(t.table[std::size_t(i0)].a * (1.f - f) + t.table[std::size_t(i1)].a * f, unitMm);
    }
    return cache;
}

// Calls visit(extinction) with extinction(i) the classified extinction of voxel i, as the
// renderers classify it at the voxel's centre; false when the classification draws nothing. The
// functor's type is concrete (no std::function), so the grid's loop inlines it. A 1D table over a
// field reads the field's own values (as the GL renderer uploads them): no normalised copy of a
// clinical scan is made for the grid.
template <class Visit>
bool visitVoxelExtinction(const Volume& volume, const Classification& classification, float unitMm, Visit&& visit) {
    if (const auto* t = classification.as<Table1D>()) {
        if (!t->axis.derived) {
            const ScalarField& field = volume.field(t->axis.field);
            const ValueRange range = field.range();
            const std::vector<float> cache = wordExtinction(*t, range, unitMm);
            const double scale = range.span() > 0.0 ? 65535.0 / range.span() : 0.0;
            visitTyped(field, [&](const auto* data) {
                visit([&, data](std::size_t i) {
                    const double v = double(data[i]);
                    if (!std::isfinite(v)) return 0.f;
                    return cache[std::size_t(std::lround(std::clamp((v - range.min) * scale, 0.0, 65535.0)))];
                });
            });
            return true;
        }
        const AxisTexture axis = AxisTexture::of(volume, t->axis);
        const std::vector<float> cache = wordExtinction(*t, axis.range, unitMm);
        visit([&](std::size_t i) { return cache[axis.data[i]]; });
        return true;
    }
    if (const auto* t = classification.as<Table2D>()) {
        const AxisTexture x = AxisTexture::of(volume, t->x), y = AxisTexture::of(volume, t->y);
        const TableMapping mx = TableMapping::of(t->x.range, t->width, x.range), my = TableMapping::of(t->y.range, t->height, y.range);
        std::vector<float> table(t->table.size());
        for (std::size_t i = 0; i < table.size(); ++i) table[i] = extinctionOf(t->table[i].a, unitMm);
        visit([&](std::size_t i) {
            const int u = std::clamp(int(std::lround(float(x.data[i]) / 65535.f * mx.scale + mx.offset)), 0, t->width - 1);
            const int v = std::clamp(int(std::lround(float(y.data[i]) / 65535.f * my.scale + my.offset)), 0, t->height - 1);
            return table[std::size_t(v) * std::size_t(t->width) + std::size_t(u)];
        });
        return true;
    }
    if (const auto* l = classification.as<CoordinateLookup>()) {
        const std::uint16_t* words = l->coordinates->words();
        visit([&](std::size_t i) {
            const float c[3] = {float(words[3 * i]) / 65535.f, float(words[3 * i + 1]) / 65535.f, float(words[3 * i + 2]) / 65535.f};
            return extinctionOf(l->classify(c).a, unitMm);
        });
        return true;
    }
    if (const auto* v = classification.as<VoxelColours>()) {
        float byAlpha[256];
        for (int a = 0; a < 256; ++a) byAlpha[a] = extinctionOf(float(a) / 255.f, unitMm);
        const auto& rgba = *v->rgba;
        visit([&](std::size_t i) { return byAlpha[rgba[i][3]]; });
        return true;
    }
    if (const auto* l = classification.as<LabelMap>()) {
        // Each voxel's row at its value, faded by its membership, as the renderers sample it at
        // the voxel's centre.
        const AxisTexture axis = AxisTexture::of(volume, l->axis);
        const TableMapping m = TableMapping::of(l->axis.range, l->entries, axis.range);
        const labels::LabelSurface& surface = *l->surface;
        visit([&](std::size_t i) {
            const int row = surface.row(i);
            if (!row) return 0.f;
            const float fade = labels::surfaceFade(float(surface.membership(i)) / 255.f);
            if (fade <= 0.f) return 0.f;
            const float u = std::clamp(float(axis.data[i]) / 65535.f * m.scale + m.offset, 0.f, float(l->entries - 1));
            const int i0 = std::min(int(u), l->entries - 1), i1 = std::min(i0 + 1, l->entries - 1);
            const float f = u - float(i0);
            return extinctionOf((l->at(row, i0).a * (1.f - f) + l->at(row, i1).a * f) * fade, unitMm);
        });
        return true;
    }
    return false;
}

std::vector<float> gaussianKernel(float sigma, int radius) {
    std::vector<float> kernel(std::size_t(2 * radius + 1));
    float total = 0.f;
    for (int k = -radius; k <= radius; ++k) total += kernel[std::size_t(k + radius)] = std::exp(-float(k * k) / (2.f * sigma * sigma));
    for (float& w : kernel) w /= total;
    return kernel;
}

// A separable blur of a grid along one axis, `outside` beyond its faces.
void blurAxis(std::vector<float>& data, const std::array<int, 3>& dims, int axis, const std::vector<float>& kernel, float outside) {
    const int radius = int(kernel.size()) / 2;
    const std::size_t stride = axis == 0 ? 1 : axis == 1 ? std::size_t(dims[0]) : std::size_t(dims[0]) * std::size_t(dims[1]);
    const int n = dims[std::size_t(axis)];
    const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
    const int na = dims[std::size_t(a)], nb = dims[std::size_t(b)];
    const std::size_t strideA = a == 0 ? 1 : std::size_t(dims[0]);
    const std::size_t strideB = b == 1 ? std::size_t(dims[0]) : std::size_t(dims[0]) * std::size_t(dims[1]);
    detail::parallelFor(nb, detail::threadCount(), [&](int b0, int b1) {
        std::vector<float> line(static_cast<std::size_t>(n));
        for (int jb = b0; jb < b1; ++jb)
            for (int ja = 0; ja < na; ++ja) {
                const std::size_t base = std::size_t(ja) * strideA + std::size_t(jb) * strideB;
                for (int i = 0; i < n; ++i) line[std::size_t(i)] = data[base + std::size_t(i) * stride];
                for (int i = 0; i < n; ++i) {
                    float sum = 0.f;
                    for (int k = -radius; k <= radius; ++k) {
                        const int j = i + k;
                        sum += kernel[std::size_t(k + radius)] * (j >= 0 && j < n ? line[std::size_t(j)] : outside);
                    }
                    data[base + std::size_t(i) * stride] = sum;
                }
            }
    });
}

}  // namespace

std::array<int, 3> IlluminationGrid::shapeFor(const Volume& volume, std::size_t maxCells) {
    const auto e = volume.extent();
    const auto& s = volume.spacing();
    const auto& d = volume.dimensions();
    const double cellsWanted = double(std::max<std::size_t>(maxCells, 8));
    double cell = std::cbrt(e[0] * e[1] * e[2] / cellsWanted);
    std::array<int, 3> dims{};
    // Cells no smaller than a voxel along any axis: shrink the cell until the count is reached.
    for (int round = 0; round < 8; ++round) {
        double count = 1.0;
        for (std::size_t i = 0; i < 3; ++i) {
            dims[i] = std::clamp(int(std::ceil(e[i] / std::max(cell, s[i]))), 1, d[i]);
            count *= double(dims[i]);
        }
        if (count >= cellsWanted * 0.7 || round == 7) break;
        cell *= std::cbrt(count / cellsWanted);
    }
    // Never over the budget.
    while (double(dims[0]) * double(dims[1]) * double(dims[2]) > cellsWanted) {
        const auto big = std::size_t(std::max_element(dims.begin(), dims.end()) - dims.begin());
        dims[big] = std::max(1, dims[big] - 1);
    }
    return dims;
}

IlluminationGrid IlluminationGrid::build(const Volume& volume, const Classification& classification, const ViewState& cut, std::size_t maxCells,
                                         const JobControl* control) {
    IlluminationGrid grid;
    const auto& s = volume.spacing();
    const float unitMm = float(std::min({s[0], s[1], s[2]}));
    const auto& vd = volume.dimensions();
    const auto e = volume.extent();
    grid.m_dims = shapeFor(volume, maxCells);
    const auto& gd = grid.m_dims;
    grid.m_cell = QVector3D(float(e[0] / gd[0]), float(e[1] / gd[1]), float(e[2] / gd[2]));
    const QVector3D halfExtent(float(e[0] * 0.5), float(e[1] * 0.5), float(e[2] * 0.5));
    ViewState cuts = cut;
    cuts.crop = cut.crop.normalised();
    grid.m_extinction.assign(std::size_t(gd[0]) * std::size_t(gd[1]) * std::size_t(gd[2]), 0.f);
    // Voxels [first, last) of cell c along an axis, and up to kSamplesPerAxis of them sampled
    // evenly (2: a 1 mm head CT's grid in 108 ms on 2 cores, against 174 ms with 3; the terms are
    // soft, and the coarse grid reads as the same picture).
    constexpr int kSamplesPerAxis = 2;
    auto voxelsOf = [&](int axis, int c, std::array<int, 3>& at) {
        const auto i = std::size_t(axis);
        const int first = std::min(int(double(c) * double(vd[i]) / double(gd[i])), vd[i] - 1);
        const int last = std::max(first + 1, std::min(int(double(c + 1) * double(vd[i]) / double(gd[i])), vd[i]));
        const int span = last - first;
        const int count = std::min(span, kSamplesPerAxis);
        for (int k = 0; k < count; ++k) at[std::size_t(k)] = first + (2 * k + 1) * span / (2 * count);
        return count;
    };
    std::atomic<bool> cancelled{false};
    const bool drawable = visitVoxelExtinction(volume, classification, unitMm, [&](auto&& extinction) {
        detail::parallelFor(gd[2], detail::threadCount(), [&](int z0, int z1) {
            std::array<int, 3> xs{}, ys{}, zs{};
            for (int z = z0; z < z1 && !cancelled; ++z) {
                const int nz = voxelsOf(2, z, zs);
                for (int y = 0; y < gd[1]; ++y) {
                    const int ny = voxelsOf(1, y, ys);
                    for (int x = 0; x < gd[0]; ++x) {
                        const QVector3D centre = QVector3D((float(x) + 0.5f) * grid.m_cell.x(), (float(y) + 0.5f) * grid.m_cell.y(),
                                                           (float(z) + 0.5f) * grid.m_cell.z()) -
                                                 halfExtent;
                        if (cuts.removes(centre, halfExtent)) continue;
                        const int nx = voxelsOf(0, x, xs);
                        float sum = 0.f;
                        for (int k = 0; k < nz; ++k)
                            for (int j = 0; j < ny; ++j)
                                for (int i = 0; i < nx; ++i)
                                    sum += extinction(volume.index(xs[std::size_t(i)], ys[std::size_t(j)], zs[std::size_t(k)]));
                        grid.m_extinction[grid.index(x, y, z)] = sum / float(nx * ny * nz);
                    }
                }
                if (control && control->isCancelled()) cancelled = true;
            }
        });
    });
    if (!drawable) return {};
    if (cancelled) return {};
    grid.computeVisibility();
    return grid;
}

void IlluminationGrid::computeVisibility() {
    // How much of each cell the tissue fills: its opacity over the Gaussian's width, blurred.
    const float length = kOcclusionSigma * (m_cell.x() + m_cell.y() + m_cell.z()) / 3.f;
    m_visibility.resize(m_extinction.size());
    for (std::size_t i = 0; i < m_extinction.size(); ++i) m_visibility[i] = 1.f - std::exp(-m_extinction[i] * length);
    const std::vector<float> kernel = gaussianKernel(kOcclusionSigma, kOcclusionRadius);
    for (int axis = 0; axis < 3; ++axis) blurAxis(m_visibility, m_dims, axis, kernel, 0.f);
    // A Gaussian's tail beyond one sigma along one axis: what a flat opaque face fills, read a
    // sigma out from it.
    constexpr float kFlatFace = 0.1587f;
    for (float& v : m_visibility) v = std::clamp(1.f - kOcclusionContrast * (v - kFlatFace) / (1.f - kFlatFace), 0.f, 1.f);
}

std::vector<float> IlluminationGrid::transmittance(const QVector3D& toLight) const {
    std::vector<float> out(m_extinction.size(), 1.f);
    if (m_extinction.empty() || toLight.lengthSquared() < 1e-12f) return out;
    const QVector3D l = toLight.normalized();
    // Sweep along the axis nearest the light, from the light's side.
    int axis = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(l[i]) > std::abs(l[axis])) axis = i;
    const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;  // the slice's two axes
    const auto ua = std::size_t(a), ub = std::size_t(b), uaxis = std::size_t(axis);
    const int na = m_dims[ua], nb = m_dims[ub], n = m_dims[uaxis];
    const float stepMm = m_cell[axis] / std::abs(l[axis]);  // the ray's length between slices
    // Where the ray towards the light crosses the previous slice, in cells of the slice's axes.
    const float da = l[a] * stepMm / m_cell[a], db = l[b] * stepMm / m_cell[b];
    const bool fromHigh = l[axis] > 0.f;
    auto at = [&](int ia, int ib, int k) {
        std::array<int, 3> c{};
        c[ua] = ia;
        c[ub] = ib;
        c[uaxis] = k;
        return index(c[0], c[1], c[2]);
    };
    // The light leaving the previous slice towards this one (1 outside the grid).
    std::vector<float> leaving(std::size_t(na) * std::size_t(nb), 1.f);
    auto leavingAt = [&](int ia, int ib) {
        if (ia < 0 || ib < 0 || ia >= na || ib >= nb) return 1.f;
        return leaving[std::size_t(ia) + std::size_t(na) * std::size_t(ib)];
    };
    for (int step = 0; step < n; ++step) {
        const int k = fromHigh ? n - 1 - step : step;
        if (step > 0) {
            for (int ib = 0; ib < nb; ++ib)
                for (int ia = 0; ia < na; ++ia) {
                    const float fa = float(ia) + da, fb = float(ib) + db;
                    const int a0 = int(std::floor(fa)), b0 = int(std::floor(fb));
                    const float ta = fa - float(a0), tb = fb - float(b0);
                    const float t0 = leavingAt(a0, b0) + (leavingAt(a0 + 1, b0) - leavingAt(a0, b0)) * ta;
                    const float t1 = leavingAt(a0, b0 + 1) + (leavingAt(a0 + 1, b0 + 1) - leavingAt(a0, b0 + 1)) * ta;
                    out[at(ia, ib, k)] = t0 + (t1 - t0) * tb;
                }
        }
        for (int ib = 0; ib < nb; ++ib)
            for (int ia = 0; ia < na; ++ia) {
                const std::size_t i = at(ia, ib, k);
                leaving[std::size_t(ia) + std::size_t(na) * std::size_t(ib)] = out[i] * std::exp(-m_extinction[i] * stepMm);
            }
    }
    // The penumbra: the shadows' edges softened by a Gaussian of kPenumbraSigma cells across the
    // slices (about across the light), only ever brightening (the larger of the sharp and the
    // blurred), so no lit surface takes in the dark of the tissue behind it (a blur inside the
    // sweep did: faces at 45 degrees to the light lost 2 to 10 % of their light).
    std::vector<float> soft = out;
    const std::vector<float> kernel = gaussianKernel(kPenumbraSigma, kPenumbraRadius);
    for (int k : {a, b}) blurAxis(soft, m_dims, k, kernel, 1.f);  // across the light, not along it
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::max(out[i], soft[i]);
    return out;
}

IlluminationVolume IlluminationVolume::make(const IlluminationGrid& grid, const std::vector<float>& transmittance, const QVector3D& halfExtent) {
    IlluminationVolume v;
    if (grid.isEmpty()) return v;
    v.dims = grid.dims();
    v.halfExtent = halfExtent;
    const QVector3D c = grid.cellSize();
    const float cell = (c.x() + c.y() + c.z()) / 3.f;
    v.occlusionOffset = IlluminationGrid::kOcclusionSigma * cell;
    v.shadowOffset = cell;
    const std::size_t n = grid.cellCount();
    v.rg.resize(2 * n);
    auto word = [](float f) { return std::uint16_t(std::lround(std::clamp(f, 0.f, 1.f) * 65535.f)); };
    for (std::size_t i = 0; i < n; ++i) {
        v.rg[2 * i] = word(grid.visibility()[i]);
        v.rg[2 * i + 1] = transmittance.empty() ? 65535 : word(transmittance[i]);
    }
    return v;
}

float IlluminationVolume::sample(const QVector3D& p, int channel) const {
    if (rg.empty()) return 1.f;
    float f[3];
    int i0[3], i1[3];
    for (int i = 0; i < 3; ++i) {
        const int n = dims[std::size_t(i)];
        const float x = std::clamp((p[i] + halfExtent[i]) / (2.f * halfExtent[i]) * float(n) - 0.5f, 0.f, float(n - 1));
        i0[i] = std::min(int(x), std::max(0, n - 2));
        i1[i] = std::min(i0[i] + 1, n - 1);
        f[i] = x - float(i0[i]);
    }
    auto at = [&](int x, int y, int z) {
        return float(
            rg[2 * (std::size_t(x) + std::size_t(dims[0]) * (std::size_t(y) + std::size_t(dims[1]) * std::size_t(z))) + std::size_t(channel)]);
    };
    const float c00 = at(i0[0], i0[1], i0[2]) + (at(i1[0], i0[1], i0[2]) - at(i0[0], i0[1], i0[2])) * f[0];
    const float c10 = at(i0[0], i1[1], i0[2]) + (at(i1[0], i1[1], i0[2]) - at(i0[0], i1[1], i0[2])) * f[0];
    const float c01 = at(i0[0], i0[1], i1[2]) + (at(i1[0], i0[1], i1[2]) - at(i0[0], i0[1], i1[2])) * f[0];
    const float c11 = at(i0[0], i1[1], i1[2]) + (at(i1[0], i1[1], i1[2]) - at(i0[0], i1[1], i1[2])) * f[0];
    const float c0 = c00 + (c10 - c00) * f[1], c1 = c01 + (c11 - c01) * f[1];
    return (c0 + (c1 - c0) * f[2]) * (1.f / 65535.f);
}

}  // namespace tfd
