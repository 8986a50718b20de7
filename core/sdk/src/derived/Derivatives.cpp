#include "tfd/Derivatives.h"

#include "tfd/Parallel.h"

#include <QCoreApplication>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace tfd::derived {

namespace {

using detail::parallelFor;
using detail::threadCount;

std::vector<float> gaussianKernel(double sigma) {
    // Below a tenth of a voxel the kernel is one tap: a 5 mm slice axis under a 0.2 mm kernel.
    if (sigma < 0.1) return {1.f};
    const int radius = std::max(1, int(std::ceil(3.0 * sigma)));
    std::vector<float> k(std::size_t(2 * radius + 1));
    double sum = 0.0;
    for (int i = -radius; i <= radius; ++i) sum += (k[std::size_t(i + radius)] = float(std::exp(-0.5 * i * i / (sigma * sigma))));
    for (auto& v : k) v = float(v / sum);
    return k;
}

// The smoothing's three kernels, in voxels of each axis: the same physical width on every axis,
// `kernel` finest voxels.
// With them, the differences' per-axis scale: finest spacing over the axis's spacing.
struct Kernels {
    std::array<std::vector<float>, 3> k;
    std::array<int, 3> r{};
    std::array<float, 3> inv{};
    Kernels(const Volume& volume, double kernel) {
        const auto& sp = volume.spacing();
        const double unit = std::min({sp[0], sp[1], sp[2]});
        kernel = std::max(0.0, kernel);
        for (int a = 0; a < 3; ++a) {
            k[std::size_t(a)] = gaussianKernel(kernel * unit / sp[std::size_t(a)]);
            r[std::size_t(a)] = int(k[std::size_t(a)].size() / 2);
            inv[std::size_t(a)] = float(unit / sp[std::size_t(a)]);
        }
    }
    // Axis a's weighted sum of `at(j)`, j from -r to r, in the passes' order; one tap is `at(0)`.
    template <class At>
    float sum(int a, At&& at) const {
        const auto& w = k[std::size_t(a)];
        if (w.size() == 1) return at(0);
        float acc = 0.f;
        for (int j = -r[std::size_t(a)]; j <= r[std::size_t(a)]; ++j) acc += w[std::size_t(j + r[std::size_t(a)])] * at(j);
        return acc;
    }
};

// g and h at one voxel from three smoothed planes (z - 1, z, z + 1; the neighbours at a face are
// the centre plane itself), by central differences over each axis's spacing (one-sided at faces:
// half the forward difference), per finest voxel: i* = finest spacing / spacing of the axis.
struct Stencil {
    const float *zm, *c0, *zp;  // planes z - 1, z, z + 1 (clamped to the volume)
    int nx, ny;
    std::size_t sy;
    float ix, iy, iz;
    void at(int x, int y, bool second, float& g, float& h) const {
        const std::size_t i = std::size_t(x) + sy * std::size_t(y);
        const std::size_t dxm = x > 0 ? 1 : 0, dxp = x + 1 < nx ? 1 : 0;
        const std::size_t dym = y > 0 ? sy : 0, dyp = y + 1 < ny ? sy : 0;
        const float* f = c0;
        const float gx = 0.5f * ix * (f[i + dxp] - f[i - dxm]), gy = 0.5f * iy * (f[i + dyp] - f[i - dym]), gz = 0.5f * iz * (zp[i] - zm[i]);
        const float g2 = gx * gx + gy * gy + gz * gz;
        g = std::sqrt(g2);
        if (!second) return;
        const float c = f[i];
        const float fxx = ix * ix * (f[i + dxp] - 2 * c + f[i - dxm]), fyy = iy * iy * (f[i + dyp] - 2 * c + f[i - dym]),
                    fzz = iz * iz * (zp[i] - 2 * c + zm[i]);
        const float fxy = 0.25f * ix * iy * (f[i + dxp + dyp] - f[i + dxp - dym] - f[i - dxm + dyp] + f[i - dxm - dym]);
        const float fxz = 0.25f * ix * iz * (zp[i + dxp] - zm[i + dxp] - zp[i - dxm] + zm[i - dxm]);
        const float fyz = 0.25f * iy * iz * (zp[i + dyp] - zm[i + dyp] - zp[i - dym] + zm[i - dym]);
        h = g2 > 1e-12f ? (gx * gx * fxx + gy * gy * fyy + gz * gz * fzz + 2 * (gx * gy * fxy + gx * gz * fxz + gy * gz * fyz)) / g2 : 0.f;
    }
};

// One plane of the field as float (non-finite values as 0), smoothed along x then y in place, with
// clamped edges. Each pass works on whole x-rows (y adds shifted rows), so memory is read in order
// and the inner loops vectorise. `line` and `scratch` are the caller's, reused across planes.
template <class T>
void smoothPlane(const T* src, int nx, int ny, const Kernels& ks, float* out, std::vector<float>& line, std::vector<float>& scratch) {
    const std::size_t n = std::size_t(nx) * std::size_t(ny);
    for (std::size_t i = 0; i < n; ++i) {
        const float v = float(src[i]);
        out[i] = std::isfinite(v) ? v : 0.f;
    }
    if (const auto& k = ks.k[0]; k.size() > 1) {
        const int r = ks.r[0];
        line.resize(std::size_t(nx) + 2 * std::size_t(r));
        for (int row = 0; row < ny; ++row) {
            float* io = out + std::size_t(row) * std::size_t(nx);
            for (int i = -r; i < nx + r; ++i) line[std::size_t(i + r)] = io[std::clamp(i, 0, nx - 1)];
            for (std::size_t i = 0; i < std::size_t(nx); ++i) {
                float acc = 0.f;
                for (std::size_t j = 0; j < k.size(); ++j) acc += k[j] * line[i + j];
                io[i] = acc;
            }
        }
    }
    if (const auto& k = ks.k[1]; k.size() > 1) {
        const int r = ks.r[1];
        scratch.resize(n);
        for (int i = 0; i < ny; ++i) {
            float* outRow = &scratch[std::size_t(i) * std::size_t(nx)];
            std::fill(outRow, outRow + nx, 0.f);
            for (int j = -r; j <= r; ++j) {
                const float* inRow = out + std::size_t(std::clamp(i + j, 0, ny - 1)) * std::size_t(nx);
                const float w = k[std::size_t(j + r)];
                for (int x = 0; x < nx; ++x) outRow[x] += w * inRow[x];
            }
        }
        std::copy_n(scratch.data(), n, out);
    }
}

// The smoothed field at the 27 voxels around (x, y, z), positions clamped to the volume, in the
// same sums and order as the plane-by-plane passes: the local values of one sample voxel.
template <class T>
std::array<float, 27> smoothedNeighbourhood(const T* src, const Volume::Dimensions& d, const Kernels& ks, int x, int y, int z) {
    const int ry = ks.r[1], rz = ks.r[2];
    const int wy = 3 + 2 * ry, wz = 3 + 2 * rz;
    const int yFirst = y - 1 - ry, zFirst = z - 1 - rz;  // the gathered rows' and planes' first indices
    auto clampTo = [](int v, int n) { return std::clamp(v, 0, n - 1); };
    auto raw = [&](int xi, int yi, int zi) {
        const float v = float(
            src[std::size_t(clampTo(xi, d[0])) + std::size_t(d[0]) * (std::size_t(clampTo(yi, d[1])) + std::size_t(d[1]) * std::size_t(zi))]);
        return std::isfinite(v) ? v : 0.f;
    };
    // x: 3 outputs per row of the (wy x wz) rows around the voxel; rows outside the volume in y or z
    // repeat its face rows (clamped), as the passes do. Then y: 3 x 3 per plane; then z: 27.
    std::vector<float> xs(std::size_t(3 * wy * wz)), ys(std::size_t(9 * wz));
    for (int zz = 0; zz < wz; ++zz)
        for (int yy = 0; yy < wy; ++yy)
            for (int ox = 0; ox < 3; ++ox) {
                const int xc = clampTo(x - 1 + ox, d[0]);
                xs[std::size_t((zz * wy + yy) * 3 + ox)] = ks.sum(0, [&](int j) { return raw(xc + j, yFirst + yy, clampTo(zFirst + zz, d[2])); });
            }
    for (int zz = 0; zz < wz; ++zz)
        for (int oy = 0; oy < 3; ++oy)
            for (int ox = 0; ox < 3; ++ox) {
                const int yc = clampTo(y - 1 + oy, d[1]);
                ys[std::size_t((zz * 3 + oy) * 3 + ox)] = ks.sum(
                    1, [&](int j) { return xs[std::size_t((zz * wy + (clampTo(yc + j, d[1]) - yFirst)) * 3 + ox)]; });
            }
    std::array<float, 27> out{};
    for (int oz = 0; oz < 3; ++oz) {
        const int zc = clampTo(z - 1 + oz, d[2]);
        for (int o = 0; o < 9; ++o)
            out[std::size_t(oz * 9 + o)] = ks.sum(2, [&](int j) { return ys[std::size_t((clampTo(zc + j, d[2]) - zFirst) * 9 + o)]; });
    }
    return out;
}

QString kernelText(double kernel) { return QString::number(kernel, 'g', 4); }

// The sample's voxels: every k-th voxel, k odd, about 200 000 of them.
std::size_t sampleStep(std::size_t voxels) { return std::max<std::size_t>(1, voxels / 200000) | 1; }

}  // namespace

QString gradientMagnitudeKey(int field, double kernel) { return QStringLiteral("gradient-magnitude:f%1:k%2").arg(field).arg(kernelText(kernel)); }

QString secondDerivativeKey(int field, double kernel) { return QStringLiteral("second-derivative:f%1:k%2").arg(field).arg(kernelText(kernel)); }

int derivativeWorkers() { return threadCount(0); }

void streamDerivatives(const Volume& volume, int field, double kernel, bool second, const DerivativeSlabVisitor& visit, const JobControl* control) {
    const auto& d = volume.dimensions();
    if (volume.voxelCount() == 0) return;
    const Kernels ks(volume, kernel);
    const auto& inv = ks.inv;
    const int nx = d[0], ny = d[1], nz = d[2];
    const std::size_t nxy = std::size_t(nx) * std::size_t(ny);
    const int rz = ks.r[2];
    const int workers = derivativeWorkers();
    // Planes handed over at once: about 1 MiB of g per call (one plane of a 512^2 CT), so a worker
    // holds 2 rz + 6 planes (8 MiB on the 1 mm head CT) and the calls stay few.
    const int slab = std::clamp(int((std::size_t(1) << 20) / (nxy * sizeof(float))), 1, 64);
    visitTyped(volume.field(field), [&](const auto* src) {
        parallelFor(workers, workers, [&](int w0, int w1) {
            for (int w = w0; w < w1; ++w) {
                const int zBegin = int(std::int64_t(nz) * w / workers), zEnd = int(std::int64_t(nz) * (w + 1) / workers);
                if (zBegin >= zEnd) continue;
                // Rings: the x-y-smoothed planes [p - rz, p + rz] that smoothed plane p sums along z,
                // and the three smoothed planes each output plane differentiates.
                const int xyRing = 2 * rz + 1;
                std::vector<float> xy(std::size_t(xyRing) * nxy), smooth(3 * nxy);
                std::vector<float> gOut(std::size_t(slab) * nxy), hOut(second ? std::size_t(slab) * nxy : 0);
                std::vector<float> line, scratch;
                int nextXy = std::max(0, zBegin - 1 - rz), nextSmooth = std::max(0, zBegin - 1);
                auto xyPlane = [&](int q) { return &xy[std::size_t(q % xyRing) * nxy]; };
                auto smoothPlaneAt = [&](int p) { return &smooth[std::size_t(p % 3) * nxy]; };
                auto ensureSmoothed = [&](int upTo) {
                    for (; nextSmooth <= upTo; ++nextSmooth) {
                        const int p = nextSmooth;
                        for (; nextXy <= std::min(nz - 1, p + rz); ++nextXy)
                            smoothPlane(src + std::size_t(nextXy) * nxy, nx, ny, ks, xyPlane(nextXy), line, scratch);
                        float* out = smoothPlaneAt(p);
                        const auto& k = ks.k[2];
                        if (k.size() == 1) {
                            std::copy_n(xyPlane(p), nxy, out);
                            continue;
                        }
                        std::fill(out, out + nxy, 0.f);
                        for (int j = -rz; j <= rz; ++j) {
                            const float* in = xyPlane(std::clamp(p + j, 0, nz - 1));
                            const float wgt = k[std::size_t(j + rz)];
                            for (std::size_t i = 0; i < nxy; ++i) out[i] += wgt * in[i];
                        }
                    }
                };
                for (int c0 = zBegin; c0 < zEnd; c0 += slab) {
                    if (control && control->isCancelled()) return;
                    const int c1 = std::min(zEnd, c0 + slab);
                    for (int z = c0; z < c1; ++z) {
                        ensureSmoothed(std::min(nz - 1, z + 1));
                        const Stencil st{smoothPlaneAt(std::max(0, z - 1)),
                                         smoothPlaneAt(z),
                                         smoothPlaneAt(std::min(nz - 1, z + 1)),
                                         nx,
                                         ny,
                                         std::size_t(nx),
                                         inv[0],
                                         inv[1],
                                         inv[2]};
                        float* g = &gOut[std::size_t(z - c0) * nxy];
                        float* h = second ? &hOut[std::size_t(z - c0) * nxy] : nullptr;
                        for (int y = 0; y < ny; ++y) {
                            float* gRow = g + std::size_t(y) * std::size_t(nx);
                            if (!second && y > 0 && y + 1 < ny && nx > 2) {
                                // An interior row, gradient only (the 2D TF's and the renderers' case):
                                // the stencil without its face tests, which the compiler vectorises.
                                const std::size_t row = std::size_t(y) * std::size_t(nx);
                                const float *c = st.c0 + row, *ym = c - nx, *yp = c + nx, *zm = st.zm + row, *zp = st.zp + row;
                                const float hx = 0.5f * st.ix, hy = 0.5f * st.iy, hz = 0.5f * st.iz;
                                for (int x = 1; x + 1 < nx; ++x) {
                                    const float gx = hx * (c[x + 1] - c[x - 1]), gy = hy * (yp[x] - ym[x]), gz = hz * (zp[x] - zm[x]);
                                    gRow[x] = std::sqrt(gx * gx + gy * gy + gz * gz);
                                }
                                float unused = 0.f;
                                st.at(0, y, false, gRow[0], unused);
                                st.at(nx - 1, y, false, gRow[nx - 1], unused);
                                continue;
                            }
                            for (int x = 0; x < nx; ++x) {
                                float hv = 0.f;
                                st.at(x, y, second, gRow[x], hv);
                                if (h) h[std::size_t(y) * std::size_t(nx) + std::size_t(x)] = hv;
                            }
                        }
                    }
                    visit(w, c0, c1, gOut.data(), second ? hOut.data() : nullptr);
                }
            }
        });
    });
    if (control) control->throwIfCancelled();
}

DerivativeSample sampleDerivatives(const Volume& volume, int field, double kernel, bool second) {
    DerivativeSample out;
    const std::size_t n = volume.voxelCount();
    if (n == 0) return out;
    const auto& d = volume.dimensions();
    const Kernels ks(volume, kernel);
    const auto& inv = ks.inv;
    const std::size_t step = sampleStep(n), count = (n + step - 1) / step;
    out.g.resize(count);
    if (second) out.absH.resize(count);
    visitTyped(volume.field(field), [&](const auto* src) {
        parallelFor(int(std::min<std::size_t>(count, 1 << 30)), threadCount(0), [&](int s0, int s1) {
            for (int s = s0; s < s1; ++s) {
                const std::size_t i = std::size_t(s) * step;
                const int x = int(i % std::size_t(d[0])), y = int((i / std::size_t(d[0])) % std::size_t(d[1])),
                          z = int(i / (std::size_t(d[0]) * std::size_t(d[1])));
                const auto b = smoothedNeighbourhood(src, d, ks, x, y, z);
                // The block's 3 x 3 planes, differentiated at their centre as the volume would be
                // (its clamped neighbours repeat the centre at a face, which is the faces' rule).
                const Stencil st{&b[0], &b[9], &b[18], 3, 3, 3, inv[0], inv[1], inv[2]};
                float g, h = 0.f;
                st.at(1, 1, second, g, h);
                out.g[std::size_t(s)] = g;
                if (second) out.absH[std::size_t(s)] = std::abs(h);
            }
        });
    });
    return out;
}

Derivatives computeDerivatives(const Volume& volume, int field, double kernel, bool second, const JobControl* control) {
    const auto& d = volume.dimensions();
    // The 16-bit results must fit what the system has free: refused with the figures, rather than
    // left to the allocator (or the kernel's OOM killer). The smoothing itself holds a few planes.
    const std::size_t need = volume.voxelCount() * sizeof(std::uint16_t) * (second ? 2 : 1);
    if (const std::size_t free = availableMemory(); free > 0 && need > free / 10 * 9)
        throw VolumeError(QCoreApplication::translate("tfd::derived",
                                                      "The derivatives of a %1 x %2 x %3 volume need %4 MB, but only %5 MB of memory are free: "
                                                      "open a reduced copy of the volume, or close other programs.")
                              .arg(d[0])
                              .arg(d[1])
                              .arg(d[2])
                              .arg(need >> 20)
                              .arg(free >> 20)
                              .toStdString());
    // The ranges the words are quantised over, from the sample: four times the 99.9th percentile of
    // |g| and |h| (or the sample's largest, if larger). The rare values beyond clamp to the ends;
    // consumers bin far inside them (boundary emphasis at the 99.9th percentile, the 2D histogram
    // at the 99.8th). The sample is computed locally, so the volume is passed over once.
    DerivativeSample sample = sampleDerivatives(volume, field, kernel, second);
    auto bound = [](std::vector<float>& v) {
        if (v.empty()) return 1e-6;
        const double largest = *std::max_element(v.begin(), v.end());
        const std::size_t k = std::min(v.size() - 1, std::size_t(double(v.size()) * 0.999));
        std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
        return std::max({4.0 * double(v[k]), largest, 1e-6});
    };
    const double gTop = bound(sample.g), hTop = second ? bound(sample.absH) : 1.0;
    auto g = std::make_shared<DerivedField>(d, 1, DerivedField::Storage::UInt16);
    g->setRange(0, {0.0, gTop});
    g->description =
        QCoreApplication::translate("tfd::derived", "gradient magnitude (field %1, kernel %2 voxels)").arg(field).arg(kernelText(kernel));
    std::shared_ptr<DerivedField> h;
    if (second) {
        h = std::make_shared<DerivedField>(d, 1, DerivedField::Storage::UInt16);
        h->setRange(0, {-hTop, hTop});
        h->description = QCoreApplication::translate("tfd::derived", "second derivative along the gradient (field %1, kernel %2 voxels)")
                             .arg(field)
                             .arg(kernelText(kernel));
    }
    // Quantised as before the slabs: in double with h, in float for g alone (its vectorised path).
    const double gScale = 65535.0 / g->range(0).span();
    const float gScaleF = float(gScale);
    const double hLo = h ? h->range(0).min : 0.0, hScale = h ? 65535.0 / h->range(0).span() : 0.0;
    std::uint16_t* gw = g->words();
    std::uint16_t* hw = h ? h->words() : nullptr;
    const std::size_t nxy = std::size_t(d[0]) * std::size_t(d[1]);
    streamDerivatives(
        volume, field, kernel, second,
        [&](int, int z0, int z1, const float* gs, const float* hs) {
            const std::size_t first = std::size_t(z0) * nxy, count = std::size_t(z1 - z0) * nxy;
            if (!hw) {
                for (std::size_t i = 0; i < count; ++i) gw[first + i] = std::uint16_t(std::min(gs[i] * gScaleF + 0.5f, 65535.f));
                return;
            }
            for (std::size_t i = 0; i < count; ++i) {
                gw[first + i] = std::uint16_t(std::clamp(double(gs[i]) * gScale + 0.5, 0.0, 65535.0));
                hw[first + i] = std::uint16_t(std::clamp((double(hs[i]) - hLo) * hScale + 0.5, 0.0, 65535.0));
            }
        },
        control);
    return {std::move(g), std::move(h)};
}

Derivatives derivatives(DerivedData* store, const std::shared_ptr<const Volume>& volume, int field, double kernel, bool second,
                        const JobControl* control) {
    if (!store) return computeDerivatives(*volume, field, kernel, second, control);
    const QString gKey = gradientMagnitudeKey(field, kernel), hKey = secondDerivativeKey(field, kernel);
    Derivatives out{store->find<DerivedField>(gKey), second ? store->find<DerivedField>(hKey) : nullptr};
    if (out.gradient && (!second || out.second)) return out;
    // Both come from one computation: the second key is filled as a side effect of the first.
    std::shared_ptr<const DerivedField> computedSecond;
    out.gradient = store->obtain<DerivedField>(volume, gKey, std::function<std::shared_ptr<const DerivedField>()>([&] {
                                                   Derivatives d = computeDerivatives(*volume, field, kernel, second, control);
                                                   computedSecond = d.second;
                                                   return d.gradient;
                                               }));
    if (second) {
        out.second = store->obtain<DerivedField>(volume, hKey, std::function<std::shared_ptr<const DerivedField>()>([&] {
                                                     if (computedSecond) return computedSecond;
                                                     return computeDerivatives(*volume, field, kernel, true, control).second;
                                                 }));
    }
    return out;
}

}  // namespace tfd::derived
