#include "tfd/Derivatives.h"

#include "tfd/Parallel.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>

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

// The field as float, smoothed by a separable Gaussian of `sigma[axis]` voxels along each axis,
// with clamped edges. Each pass works on whole x-rows (the y and z passes add shifted rows), so
// memory is read in order and the inner loops vectorise.
std::vector<float> smoothedField(const Volume& volume, int field, const std::array<double, 3>& sigma, int threads) {
    const auto& d = volume.dimensions();
    const std::size_t nx = std::size_t(d[0]), nxy = nx * std::size_t(d[1]), n = volume.voxelCount();
    std::vector<float> a(n);
    visitTyped(volume.field(field), [&](const auto* src) {
        parallelFor(d[2], threads, [&](int z0, int z1) {
            for (std::size_t i = std::size_t(z0) * nxy; i < std::size_t(z1) * nxy; ++i) {
                const float v = float(src[i]);
                a[i] = std::isfinite(v) ? v : 0.f;
            }
        });
    });
    // x: along each row, through a padded copy of the row.
    if (const auto k = gaussianKernel(sigma[0]); k.size() > 1) {
        const int r = int(k.size() / 2);
        parallelFor(d[1] * d[2], threads, [&](int r0, int r1) {
            std::vector<float> line(nx + 2 * std::size_t(r));
            for (int row = r0; row < r1; ++row) {
                float* io = &a[std::size_t(row) * nx];
                for (int i = -r; i < int(nx) + r; ++i) line[std::size_t(i + r)] = io[std::clamp(i, 0, int(nx) - 1)];
                for (std::size_t i = 0; i < nx; ++i) {
                    float acc = 0.f;
                    for (std::size_t j = 0; j < k.size(); ++j) acc += k[j] * line[i + j];
                    io[i] = acc;
                }
            }
        });
    }
    // y, then z: each output row is a weighted sum of whole input rows. The rows of one line
    // along the axis (a z plane's rows for y, a y row's planes for z) depend only on that line, so
    // each is filtered into a scratch line and written back in place: no second volume (4 bytes a
    // voxel less at the peak, issue 24), the same sums in the same order.
    auto rowsPass = [&](std::vector<float>& data, int axis) {
        const auto k = gaussianKernel(sigma[std::size_t(axis)]);
        if (k.size() == 1) return;
        const int r = int(k.size() / 2);
        const int len = d[axis];
        parallelFor(axis == 1 ? d[2] : d[1], threads, [&](int o0, int o1) {
            std::vector<float> scratch(std::size_t(len) * nx);
            auto rowOf = [&](int o, int i) {
                return axis == 1 ? std::size_t(o) * nxy + std::size_t(i) * nx : std::size_t(i) * nxy + std::size_t(o) * nx;
            };
            for (int o = o0; o < o1; ++o) {
                for (int i = 0; i < len; ++i) {
                    float* out_row = &scratch[std::size_t(i) * nx];
                    std::fill(out_row, out_row + nx, 0.f);
                    for (int j = -r; j <= r; ++j) {
                        const float* in_row = &data[rowOf(o, std::clamp(i + j, 0, len - 1))];
                        const float w = k[std::size_t(j + r)];
                        for (std::size_t x = 0; x < nx; ++x) out_row[x] += w * in_row[x];
                    }
                }
                for (int i = 0; i < len; ++i) std::copy_n(&scratch[std::size_t(i) * nx], nx, &data[rowOf(o, i)]);
            }
        });
    };
    rowsPass(a, 1);
    rowsPass(a, 2);
    return a;
}

// g and h at one voxel from the smoothed field, by central differences over each axis's spacing
// (one-sided at faces), per finest voxel: i* = finest spacing / spacing of the axis.
struct Stencil {
    const float* f;
    int nx, ny, nz;
    std::size_t sy, sz;
    float ix, iy, iz;
    void at(int x, int y, int z, bool second, float& g, float& h) const {
        const std::size_t i = std::size_t(x) + sy * std::size_t(y) + sz * std::size_t(z);
        const std::size_t dxm = x > 0 ? 1 : 0, dxp = x + 1 < nx ? 1 : 0;
        const std::size_t dym = y > 0 ? sy : 0, dyp = y + 1 < ny ? sy : 0;
        const std::size_t dzm = z > 0 ? sz : 0, dzp = z + 1 < nz ? sz : 0;
        const float gx = 0.5f * ix * (f[i + dxp] - f[i - dxm]), gy = 0.5f * iy * (f[i + dyp] - f[i - dym]),
                    gz = 0.5f * iz * (f[i + dzp] - f[i - dzm]);
        const float g2 = gx * gx + gy * gy + gz * gz;
        g = std::sqrt(g2);
        if (!second) return;
        const float c = f[i];
        const float fxx = ix * ix * (f[i + dxp] - 2 * c + f[i - dxm]), fyy = iy * iy * (f[i + dyp] - 2 * c + f[i - dym]),
                    fzz = iz * iz * (f[i + dzp] - 2 * c + f[i - dzm]);
        const float fxy = 0.25f * ix * iy * (f[i + dxp + dyp] - f[i + dxp - dym] - f[i - dxm + dyp] + f[i - dxm - dym]);
        const float fxz = 0.25f * ix * iz * (f[i + dxp + dzp] - f[i + dxp - dzm] - f[i - dxm + dzp] + f[i - dxm - dzm]);
        const float fyz = 0.25f * iy * iz * (f[i + dyp + dzp] - f[i + dyp - dzm] - f[i - dym + dzp] + f[i - dym - dzm]);
        h = g2 > 1e-12f ? (gx * gx * fxx + gy * gy * fyy + gz * gz * fzz + 2 * (gx * gy * fxy + gx * gz * fxz + gy * gz * fyz)) / g2 : 0.f;
    }
};

QString kernelText(double kernel) { return QString::number(kernel, 'g', 4); }

}  // namespace

QString gradientMagnitudeKey(int field, double kernel) { return QStringLiteral("gradient-magnitude:f%1:k%2").arg(field).arg(kernelText(kernel)); }

QString secondDerivativeKey(int field, double kernel) { return QStringLiteral("second-derivative:f%1:k%2").arg(field).arg(kernelText(kernel)); }

Derivatives computeDerivatives(const Volume& volume, int field, double kernel, bool second, const JobControl* control) {
    const int threads = threadCount(0);
    const auto& d = volume.dimensions();
    const auto& sp = volume.spacing();
    const double unit = std::min({sp[0], sp[1], sp[2]});
    kernel = std::max(0.0, kernel);
    // The same physical width on every axis: `kernel` finest voxels.
    const std::array<double, 3> sigma{kernel * unit / sp[0], kernel * unit / sp[1], kernel * unit / sp[2]};
    // The smoothed float copy and the 16-bit results must fit what the system has free: refused
    // with the figures, rather than left to the allocator (or the kernel's OOM killer).
    const std::size_t need = volume.voxelCount() * (sizeof(float) + sizeof(std::uint16_t) * (second ? 2 : 1));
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
    const std::vector<float> smooth = smoothedField(volume, field, sigma, threads);
    if (control) control->throwIfCancelled();
    const Stencil st{
        smooth.data(),      d[0], d[1], d[2], std::size_t(d[0]), std::size_t(d[0]) * std::size_t(d[1]), float(unit / sp[0]), float(unit / sp[1]),
        float(unit / sp[2])};
    // The ranges the words are quantised over, from a sample of about 200 000 voxels: four times
    // the 99.9th percentile of |g| and |h| (or the sample's largest, if larger). The rare values
    // beyond clamp to the ends; consumers bin far inside them (boundary emphasis at the 99.9th
    // percentile, the 2D histogram at the 99.8th). One pass over the volume, not two.
    std::vector<float> gs, hs;
    {
        const std::size_t n = volume.voxelCount(), step = std::max<std::size_t>(1, n / 200000) | 1;
        for (std::size_t i = 0; i < n; i += step) {
            const int x = int(i % std::size_t(d[0])), y = int((i / std::size_t(d[0])) % std::size_t(d[1])), z = int(i / (std::size_t(d[0]) * d[1]));
            float g, h = 0.f;
            st.at(x, y, z, second, g, h);
            gs.push_back(g);
            hs.push_back(std::abs(h));
        }
    }
    auto bound = [](std::vector<float>& v) {
        if (v.empty()) return 1e-6;
        const double largest = *std::max_element(v.begin(), v.end());
        const std::size_t k = std::min(v.size() - 1, std::size_t(double(v.size()) * 0.999));
        std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
        return std::max({4.0 * double(v[k]), largest, 1e-6});
    };
    const double gTop = bound(gs), hTop = second ? bound(hs) : 1.0;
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
    const double gScale = 65535.0 / g->range(0).span();
    const double hLo = h ? h->range(0).min : 0.0, hScale = h ? 65535.0 / h->range(0).span() : 0.0;
    std::uint16_t* gw = g->words();
    std::uint16_t* hw = h ? h->words() : nullptr;
    const float gScaleF = float(gScale);
    parallelFor(d[2], threads, [&](int z0, int z1) {
        for (int z = z0; z < z1; ++z) {
            if (control && control->isCancelled()) return;
            for (int y = 0; y < d[1]; ++y) {
                if (!second && y > 0 && y + 1 < d[1] && z > 0 && z + 1 < d[2] && d[0] > 2) {
                    // An interior row, gradient only (the 2D TF's and the renderers' case): the
                    // stencil without its face tests, which the compiler vectorises.
                    const std::size_t row = st.sy * std::size_t(y) + st.sz * std::size_t(z);
                    const float *c = st.f + row, *ym = c - st.sy, *yp = c + st.sy, *zm = c - st.sz, *zp = c + st.sz;
                    const float hx = 0.5f * st.ix, hy = 0.5f * st.iy, hz = 0.5f * st.iz;
                    std::uint16_t* out = gw + row;
                    for (int x = 1; x + 1 < d[0]; ++x) {
                        const float gx = hx * (c[x + 1] - c[x - 1]), gy = hy * (yp[x] - ym[x]), gz = hz * (zp[x] - zm[x]);
                        out[x] = std::uint16_t(std::min(std::sqrt(gx * gx + gy * gy + gz * gz) * gScaleF + 0.5f, 65535.f));
                    }
                    for (int x : {0, d[0] - 1}) {
                        float gv, hv = 0.f;
                        st.at(x, y, z, false, gv, hv);
                        out[x] = std::uint16_t(std::clamp(double(gv) * gScale + 0.5, 0.0, 65535.0));
                    }
                    continue;
                }
                for (int x = 0; x < d[0]; ++x) {
                    float gv, hv = 0.f;
                    st.at(x, y, z, second, gv, hv);
                    const std::size_t i = volume.index(x, y, z);
                    gw[i] = std::uint16_t(std::clamp(double(gv) * gScale + 0.5, 0.0, 65535.0));
                    if (hw) hw[i] = std::uint16_t(std::clamp((double(hv) - hLo) * hScale + 0.5, 0.0, 65535.0));
                }
            }
        }
    });
    if (control) control->throwIfCancelled();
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
