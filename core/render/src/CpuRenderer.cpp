#include "tfd/CpuRenderer.h"
#include "tfd/LabelMap.h"
#include "tfd/PreIntegration.h"
#include "tfd/TransferFunction.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

namespace tfd {

VolumeFrame::VolumeFrame(const Volume& volume) {
    const auto e = volume.extent();
    halfExtent = QVector3D(float(e[0]), float(e[1]), float(e[2])) * 0.5f;
    radius = halfExtent.length();
    const auto& s = volume.spacing();
    minSpacing = float(std::min({s[0], s[1], s[2]}));
}

QString blendModeName(BlendMode mode) {
    switch (mode) {
        case BlendMode::Composite: return QStringLiteral("composite");
        case BlendMode::Maximum: return QStringLiteral("mip");
        case BlendMode::Minimum: return QStringLiteral("minip");
        case BlendMode::Average: return QStringLiteral("average");
    }
    return {};
}

std::optional<BlendMode> blendModeFromName(const QString& name) {
    for (BlendMode m : {BlendMode::Composite, BlendMode::Maximum, BlendMode::Minimum, BlendMode::Average})
        if (blendModeName(m) == name) return m;
    return std::nullopt;
}

float thumbnailStep(const Volume& volume, QSize size) {
    constexpr float kThumbnailStepPerPixel = 0.35f;
    // The bounding sphere fills the image at zoom 1: a pixel spans its diameter over the width.
    const VolumeFrame frame(volume);
    const float pixel = 2.f * frame.radius / float(std::max(1, std::min(size.width(), size.height())));
    return std::max(1.f, kThumbnailStepPerPixel * pixel / frame.minSpacing);
}

RenderOptions thumbnailOptions(const Volume& volume, QSize size, bool shading) {
    RenderOptions options;
    options.size = size;
    options.stepVoxels = thumbnailStep(volume, size);
    options.preIntegrated = true;  // many TFs at once, with thin features: the gallery's case
    options.shading = shading;
    return options;
}

namespace {

struct Sampler {
    const std::uint16_t* data;
    int nx, ny, nz;
    QVector3D halfExtent, spacing;

    // Trilinear sample of the normalised field at a point of the centred physical frame, in [0, 1].
    float sample(const QVector3D& p) const {
        const float fx = std::clamp((p.x() + halfExtent.x()) / spacing.x() - 0.5f, 0.f, float(nx - 1));
        const float fy = std::clamp((p.y() + halfExtent.y()) / spacing.y() - 0.5f, 0.f, float(ny - 1));
        const float fz = std::clamp((p.z() + halfExtent.z()) / spacing.z() - 0.5f, 0.f, float(nz - 1));
        const int x0 = std::min(int(fx), nx - 2 < 0 ? 0 : nx - 2), y0 = std::min(int(fy), ny - 2 < 0 ? 0 : ny - 2),
                  z0 = std::min(int(fz), nz - 2 < 0 ? 0 : nz - 2);
        const int x1 = std::min(x0 + 1, nx - 1), y1 = std::min(y0 + 1, ny - 1), z1 = std::min(z0 + 1, nz - 1);
        const float tx = fx - float(x0), ty = fy - float(y0), tz = fz - float(z0);
        auto at = [&](int x, int y, int z) {
            return float(data[std::size_t(x) + std::size_t(nx) * (std::size_t(y) + std::size_t(ny) * std::size_t(z))]);
        };
        const float c00 = at(x0, y0, z0) + (at(x1, y0, z0) - at(x0, y0, z0)) * tx;
        const float c10 = at(x0, y1, z0) + (at(x1, y1, z0) - at(x0, y1, z0)) * tx;
        const float c01 = at(x0, y0, z1) + (at(x1, y0, z1) - at(x0, y0, z1)) * tx;
        const float c11 = at(x0, y1, z1) + (at(x1, y1, z1) - at(x0, y1, z1)) * tx;
        const float c0 = c00 + (c10 - c00) * ty, c1 = c01 + (c11 - c01) * ty;
        return (c0 + (c1 - c0) * tz) * (1.f / 65535.f);
    }

    QVector3D gradient(const QVector3D& p) const {
        const float hx = spacing.x(), hy = spacing.y(), hz = spacing.z();
        return QVector3D((sample(p + QVector3D(hx, 0, 0)) - sample(p - QVector3D(hx, 0, 0))) / (2 * hx),
                         (sample(p + QVector3D(0, hy, 0)) - sample(p - QVector3D(0, hy, 0))) / (2 * hy),
                         (sample(p + QVector3D(0, 0, hz)) - sample(p - QVector3D(0, 0, hz))) / (2 * hz));
    }
};

// Blinn-Phong with a two-sided normal, as the shaders do (volume_common.glsl: shade), with the
// occlusion and shadow factors of Illumination.h when `illumination` is given.
struct Shading {
    const Lighting& lighting;
    const std::vector<Lighting::Resolved>& lights;
    const IlluminationVolume* illumination = nullptr;
    float occlusion = 0.f, shadow = 0.f;  // strengths

    void operator()(const QVector3D& p, QVector3D n, const QVector3D& toEye, float& r, float& g, float& b) const {
        const float len = n.length();
        if (len <= 1e-6f) return;
        n /= len;
        if (QVector3D::dotProduct(n, toEye) < 0.f) n = -n;
        float ao = 1.f;
        if (illumination && occlusion > 0.f) ao = 1.f - occlusion * (1.f - illumination->visibility(p + n * illumination->occlusionOffset));
        QVector3D diffuse, specular;  // summed over the lights, per channel
        for (const Lighting::Resolved& light : lights) {
            const QVector3D toLight = light.atEye ? toEye : light.toLight;
            const QVector3D half = (toLight + toEye).normalized();
            float shadowed = 1.f;
            if (light.key && illumination && shadow > 0.f)
                shadowed = 1.f - shadow * (1.f - illumination->transmittance(p + toLight * illumination->shadowOffset));
            diffuse += light.colour * (shadowed * std::max(QVector3D::dotProduct(n, toLight), 0.f));
            specular += light.colour * (shadowed * std::pow(std::max(QVector3D::dotProduct(n, half), 0.f), lighting.shininess));
        }
        const Lighting& l = lighting;
        r = r * ao * (l.ambient + l.diffuse * diffuse.x()) + l.specular * specular.x();
        g = g * ao * (l.ambient + l.diffuse * diffuse.y()) + l.specular * specular.y();
        b = b * ao * (l.ambient + l.diffuse * diffuse.z()) + l.specular * specular.z();
    }
};

// Slab test of a ray against the box [-h, h]; returns false when it misses.
bool intersectBox(const QVector3D& o, const QVector3D& d, const QVector3D& h, float& t0, float& t1) {
    t0 = 0.f;
    t1 = std::numeric_limits<float>::max();
    for (int i = 0; i < 3; ++i) {
        if (std::abs(d[i]) < 1e-12f) {
            if (o[i] < -h[i] || o[i] > h[i]) return false;
            continue;
        }
        float a = (-h[i] - o[i]) / d[i], b = (h[i] - o[i]) / d[i];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
    }
    return t0 < t1;
}

}  // namespace

std::vector<Rgba> preIntegrationTable(const std::vector<Rgba>& table) {
    std::vector<Rgba> cum(table.size());
    auto tau = [&](std::size_t i) { return -std::log(1.f - std::min(table[i].a, 0.9999f)); };
    for (std::size_t i = 1; i < table.size(); ++i) {
        const float t0 = tau(i - 1), t1 = tau(i);
        const Rgba &c0 = table[i - 1], &c1 = table[i];
        cum[i] = {cum[i - 1].r + 0.5f * (t0 * c0.r + t1 * c1.r), cum[i - 1].g + 0.5f * (t0 * c0.g + t1 * c1.g),
                  cum[i - 1].b + 0.5f * (t0 * c0.b + t1 * c1.b), cum[i - 1].a + 0.5f * (t0 + t1)};
    }
    return cum;
}

std::vector<Rgba> centroidTable(const std::vector<Rgba>& table) {
    std::vector<Rgba> cum(table.size());
    const float n = float(std::max<std::size_t>(table.size(), 1));
    auto tau = [&](std::size_t i) { return -std::log(1.f - std::min(table[i].a, 0.9999f)); };
    for (std::size_t i = 1; i < table.size(); ++i) {
        const float u0 = (float(i - 1) + 0.5f) / n, u1 = (float(i) + 0.5f) / n;
        cum[i].a = cum[i - 1].a + 0.5f * (u0 * tau(i - 1) + u1 * tau(i));
    }
    return cum;
}

namespace {

// A worker's partial sums of a visibility histogram, in fixed point: integer sums do not depend on
// their order, so rows can go to whichever worker is free and the histogram is still the same every
// run (the gallery groups by it: the same seed must give the same gallery). Handing rows out in a
// fixed order instead made measured frames twice as slow as plain ones on this 2-core VM (a worker
// waiting on the other).
struct alignas(64) PartialTally {
    static constexpr double kOne = 1099511627776.0;  // 2^40: a weight to 1e-12; a 2048^2 frame's sum stays below 2^63
    int width = 0, height = 1;
    std::vector<std::int64_t> bins;
    std::int64_t accumulatedAlpha = 0;
    void add(int i, int j, float weight) { bins[std::size_t(j) * std::size_t(width) + std::size_t(i)] += std::llround(double(weight) * kOne); }
};

// What a frame measures besides its image: the visibility histogram (Visibility.h), one partial
// histogram per worker, and optionally only one pixel's ray (a probe of what makes that pixel).
struct RayTally {
    VisibilityHistogram* histogram = nullptr;
    std::optional<QPoint> pixel;
    std::vector<PartialTally> perWorker;
};

// One ray per pixel of the image (eye ray through the pixel centre, in the centred physical
// frame), on all cores a row at a time: `pixel(pNear, dir, worker)` gives its colour. Rows a
// cancelled render never reaches show the background. With a tally for one pixel, only its ray.
template <class Pixel>
QImage forEachRay(const Volume& volume, const ViewState& view, const RenderOptions& options, const JobControl* control, Pixel&& pixel,
                  RayTally* tally = nullptr) {
    const int w = std::max(1, options.size.width()), h = std::max(1, options.size.height());
    QImage image(w, h, QImage::Format_RGB32);
    image.fill(options.background);
    const VolumeFrame frame(volume);
    const QMatrix4x4 viewM = view.camera.viewMatrix(frame.radius);
    const QMatrix4x4 inv = (view.camera.projectionMatrix(frame.radius, float(w) / float(h)) * viewM).inverted();
    auto cast = [&](int x, int y, int worker) {
        const float ndcX = (2.f * (float(x) + 0.5f) / float(w)) - 1.f;
        const float ndcY = 1.f - (2.f * (float(y) + 0.5f) / float(h));
        const QVector3D pNear = inv.map(QVector3D(ndcX, ndcY, -1.f));
        const QVector3D pFar = inv.map(QVector3D(ndcX, ndcY, 1.f));
        return pixel(pNear, (pFar - pNear).normalized(), worker);
    };
    const int threads = options.threads > 0 ? options.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    if (tally && tally->histogram) {
        PartialTally empty;
        empty.width = tally->histogram->width;
        empty.height = tally->histogram->height;
        empty.bins.assign(tally->histogram->bins.size(), 0);
        tally->perWorker.assign(std::size_t(threads), empty);
    }
    if (tally && tally->pixel) {
        const QPoint at = *tally->pixel;
        if (at.x() >= 0 && at.y() >= 0 && at.x() < w && at.y() < h) reinterpret_cast<QRgb*>(image.scanLine(at.y()))[at.x()] = cast(at.x(), at.y(), 0);
    } else {
        // Rows are handed out as they finish (measured frames too: PartialTally).
        std::atomic<int> nextRow{0};
        auto worker = [&](int index) {
            for (;;) {
                const int y = nextRow.fetch_add(1);
                if (y >= h) return;
                if (control && control->isCancelled()) return;
                auto* line = reinterpret_cast<QRgb*>(image.scanLine(y));
                for (int x = 0; x < w; ++x) line[x] = cast(x, y, index);
            }
        };
        std::vector<std::thread> pool;
        for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
        worker(0);
        for (auto& th : pool) th.join();
    }
    if (tally && tally->histogram) {
        std::vector<std::int64_t> sums(tally->histogram->bins.size(), 0);
        std::int64_t alpha = 0;
        for (const PartialTally& part : tally->perWorker) {
            for (std::size_t k = 0; k < sums.size(); ++k) sums[k] += part.bins[k];
            alpha += part.accumulatedAlpha;
        }
        for (std::size_t k = 0; k < sums.size(); ++k) tally->histogram->bins[k] += double(sums[k]) / PartialTally::kOne;
        tally->histogram->accumulatedAlpha += double(alpha) / PartialTally::kOne;
        tally->histogram->pixels = QSize(w, h);
    }
    return image;
}

int to8(float v) { return int(std::lround(std::clamp(v, 0.f, 1.f) * 255.f)); }

// Casts one ray per pixel through the box and composites front to back what `classify` gives:
// classify(p, reset, alpha, r, g, b, binX, binY) -> false for nothing at p, otherwise sets alpha
// (already corrected for the step) and colour, and, when `tally` measures visibility, where the
// sample falls on the histogram's axes (fractions of each). `reset` is true at the first sample
// after a gap (clipping).
template <class Classify, class Normal>
QImage castRays(const Volume& volume, const ViewState& view, const RenderOptions& options, const JobControl* control, Classify&& classify,
                Normal&& gradientAt, RayTally* tally = nullptr) {
    const VolumeFrame frame(volume);
    const float step = options.stepVoxels * frame.minSpacing;
    const QColor bg = options.background;
    const float bgR = float(bg.redF()), bgG = float(bg.greenF()), bgB = float(bg.blueF());
    ViewState cut = view;  // the planes and the box, normalised once
    cut.crop = view.crop.normalised();
    const Lighting& lighting = options.lighting;
    const std::vector<Lighting::Resolved> lights = lighting.resolve(view.camera.rotationMatrix());
    const Shading shade{lighting, lights, options.illumination.get(), lighting.illumination.occlusionAmount(), lighting.illumination.shadowAmount()};
    const bool tallying = tally && tally->histogram;
    return forEachRay(
        volume, view, options, control,
        [&](const QVector3D& pNear, const QVector3D& dir, int worker) {
            float r = 0.f, g = 0.f, b = 0.f, a = 0.f;
            PartialTally* seen = tallying ? &tally->perWorker[std::size_t(worker)] : nullptr;
            float t0, t1;
            if (intersectBox(pNear, dir, frame.halfExtent, t0, t1)) {
                bool reset = true;
                for (float t = t0 + 0.5f * step; t < t1 && a < 0.995f; t += step) {
                    const QVector3D p = pNear + dir * t;
                    if (cut.removes(p, frame.halfExtent)) {
                        reset = true;
                        continue;
                    }
                    float alpha, cr, cg, cb, binX = 0.f, binY = 0.f;
                    const bool contributes = classify(p, reset, alpha, cr, cg, cb, binX, binY);
                    reset = false;
                    if (!contributes) continue;
                    if (options.shading) shade(p, gradientAt(p), -dir, cr, cg, cb);
                    const float weight = (1.f - a) * alpha;
                    if (seen) {
                        const int i = std::clamp(int(binX * float(seen->width)), 0, seen->width - 1);
                        const int j = std::clamp(int(binY * float(seen->height)), 0, seen->height - 1);
                        seen->add(i, j, weight);
                    }
                    r += weight * cr;
                    g += weight * cg;
                    b += weight * cb;
                    a += weight;
                }
            }
            if (seen) seen->accumulatedAlpha += std::llround(double(a) * PartialTally::kOne);
            return qRgb(to8(r + (1.f - a) * bgR), to8(g + (1.f - a) * bgG), to8(b + (1.f - a) * bgB));
        },
        tally);
}

// A projection (MIP, MinIP, average) of a 1D table's value along each ray: the highest, lowest or
// mean table coordinate of the samples the composite rays would take, then the table's colour and
// opacity (not corrected for the step: one value, not a path) over the background.
QImage projectTable1D(const Volume& volume, const Sampler& sampler, const std::vector<Rgba>& table, float tableScale, float tableOffset,
                      const ViewState& view, const RenderOptions& options, const JobControl* control) {
    const VolumeFrame frame(volume);
    const float step = options.stepVoxels * frame.minSpacing;
    const int n = int(table.size());
    const QColor bg = options.background;
    const float bgR = float(bg.redF()), bgG = float(bg.greenF()), bgB = float(bg.blueF());
    ViewState cut = view;
    cut.crop = view.crop.normalised();
    const BlendMode mode = options.blend;
    return forEachRay(volume, view, options, control, [&](const QVector3D& pNear, const QVector3D& dir, int) {
        float t0, t1;
        float best = mode == BlendMode::Maximum ? -1.f : mode == BlendMode::Minimum ? float(n) : 0.f;
        int taken = 0;
        if (intersectBox(pNear, dir, frame.halfExtent, t0, t1)) {
            for (float t = t0 + 0.5f * step; t < t1; t += step) {
                const QVector3D p = pNear + dir * t;
                if (cut.removes(p, frame.halfExtent)) continue;
                const float u = std::clamp(sampler.sample(p) * tableScale + tableOffset, 0.f, float(n - 1));
                best = mode == BlendMode::Maximum ? std::max(best, u) : mode == BlendMode::Minimum ? std::min(best, u) : best + u;
                ++taken;
            }
        }
        if (taken == 0) return qRgb(to8(bgR), to8(bgG), to8(bgB));
        const float u = mode == BlendMode::Average ? best / float(taken) : best;
        const int i0 = std::min(int(u), n - 1), i1 = std::min(i0 + 1, n - 1);
        const float f = u - float(i0);
        const Rgba &c0 = table[std::size_t(i0)], &c1 = table[std::size_t(i1)];
        const float a = c0.a + (c1.a - c0.a) * f;
        const float r = c0.r + (c1.r - c0.r) * f, g = c0.g + (c1.g - c0.g) * f, b = c0.b + (c1.b - c0.b) * f;
        return qRgb(to8(r * a + (1.f - a) * bgR), to8(g * a + (1.f - a) * bgG), to8(b * a + (1.f - a) * bgB));
    });
}

// A sampler over any 16-bit per-voxel quantity of the volume's grid.
Sampler samplerOf(const Volume& volume, const std::uint16_t* data) {
    const VolumeFrame frame(volume);
    const auto& s = volume.spacing();
    const auto& dims = volume.dimensions();
    return Sampler{data, dims[0], dims[1], dims[2], frame.halfExtent, QVector3D(float(s[0]), float(s[1]), float(s[2]))};
}

// The eight voxels around a point of the centred physical frame and their weights: the trilinear
// interpolation GL applies to a 3D texture, for any per-voxel quantity.
struct TrilinearCell {
    std::size_t corner[8];  // x fastest: (0,0,0), (1,0,0), (0,1,0), (1,1,0), then z + 1
    float tx, ty, tz;
    TrilinearCell(const Volume& volume, const VolumeFrame& frame, const QVector3D& p) {
        const auto& s = volume.spacing();
        const auto& d = volume.dimensions();
        const float fx = std::clamp((p.x() + frame.halfExtent.x()) / float(s[0]) - 0.5f, 0.f, float(d[0] - 1));
        const float fy = std::clamp((p.y() + frame.halfExtent.y()) / float(s[1]) - 0.5f, 0.f, float(d[1] - 1));
        const float fz = std::clamp((p.z() + frame.halfExtent.z()) / float(s[2]) - 0.5f, 0.f, float(d[2] - 1));
        const int x0 = std::min(int(fx), std::max(0, d[0] - 2)), y0 = std::min(int(fy), std::max(0, d[1] - 2)),
                  z0 = std::min(int(fz), std::max(0, d[2] - 2));
        const int x1 = std::min(x0 + 1, d[0] - 1), y1 = std::min(y0 + 1, d[1] - 1), z1 = std::min(z0 + 1, d[2] - 1);
        tx = fx - float(x0);
        ty = fy - float(y0);
        tz = fz - float(z0);
        int k = 0;
        for (int z : {z0, z1})
            for (int y : {y0, y1})
                for (int x : {x0, x1}) corner[k++] = volume.index(x, y, z);
    }
    template <class F>
    float mix(F value) const {
        const float c00 = value(corner[0]) + (value(corner[1]) - value(corner[0])) * tx;
        const float c10 = value(corner[2]) + (value(corner[3]) - value(corner[2])) * tx;
        const float c01 = value(corner[4]) + (value(corner[5]) - value(corner[4])) * tx;
        const float c11 = value(corner[6]) + (value(corner[7]) - value(corner[6])) * tx;
        const float c0 = c00 + (c10 - c00) * ty, c1 = c01 + (c11 - c01) * ty;
        return c0 + (c1 - c0) * tz;
    }
};

// A 1D table over one field: post-classification, or simplified or full pre-integration.
QImage renderTable1D(const Volume& volume, const Table1D& t, const ViewState& view, const RenderOptions& options, const JobControl* control,
                     RayTally* tally) {
    const AxisTexture axis = AxisTexture::of(volume, t.axis);
    const Sampler sampler = samplerOf(volume, axis.data);
    const std::vector<Rgba>& table = t.table;
    const int n = int(table.size());
    if (options.blend != BlendMode::Composite) {
        const TableMapping m = TableMapping::of(t.axis.range, n, axis.range);
        return projectTable1D(volume, sampler, table, m.scale, m.offset, view, options, control);
    }
    // For pre-integration: extinction per voxel length, tau = -ln(1 - alpha), and the running
    // integrals of tau and tau * colour over the table (trapezoids between entries); measuring
    // visibility, also of u * tau, for where each slab's opacity comes from.
    const bool centroids = tally && tally->histogram && options.preIntegrated;
    const std::vector<Rgba> cum = options.preIntegrated && (!options.fullPreIntegration || centroids) ? preIntegrationTable(table)
                                                                                                      : std::vector<Rgba>();
    const std::vector<Rgba> cumU = centroids ? centroidTable(table) : std::vector<Rgba>();
    const FullPreIntegrationTable full = options.preIntegrated && options.fullPreIntegration
                                             ? FullPreIntegrationTable::build(table, options.stepVoxels)
                                             : FullPreIntegrationTable{};
    auto interpolate = [&](const std::vector<Rgba>& integrals, float u) {
        const int i0 = std::min(int(u), n - 2 < 0 ? 0 : n - 2);
        const int i1 = std::min(i0 + 1, n - 1);
        const float f = u - float(i0);
        const Rgba &a0 = integrals[std::size_t(i0)], &a1 = integrals[std::size_t(i1)];
        return Rgba{a0.r + (a1.r - a0.r) * f, a0.g + (a1.g - a0.g) * f, a0.b + (a1.b - a0.b) * f, a0.a + (a1.a - a0.a) * f};
    };
    auto cumAt = [&](float u) { return interpolate(cum, u); };
    auto alphaAt = [&](const std::vector<Rgba>& integrals, float u) {
        const int i0 = std::min(int(u), n - 2 < 0 ? 0 : n - 2);
        const int i1 = std::min(i0 + 1, n - 1);
        const float a0 = integrals[std::size_t(i0)].a;
        return a0 + (integrals[std::size_t(i1)].a - a0) * (u - float(i0));
    };
    // The slab [front, back]'s extinction-weighted centre, as a fraction of the table's range.
    // Only for samples that contribute: most lie where the TF is transparent.
    auto slabCentre = [&](float front, float back) {
        const float dt = alphaAt(cum, back) - alphaAt(cum, front);
        if (std::abs(back - front) <= 1e-3f || std::abs(dt) < 1e-12f) return (back + 0.5f) / float(n);
        const float lo = (std::min(front, back) + 0.5f) / float(n), hi = (std::max(front, back) + 0.5f) / float(n);
        return std::clamp((alphaAt(cumU, back) - alphaAt(cumU, front)) / dt, lo, hi);
    };
    const TableMapping mapping = TableMapping::of(t.axis.range, n, axis.range);
    const float tableScale = mapping.scale, tableOffset = mapping.offset;
    const float alphaExponent = options.stepVoxels;  // opacity is defined per voxel-length of ray
    // The table coordinate at the ray's previous sample; each thread casts one ray at a time and
    // every ray starts with reset.
    thread_local float previous = -1.f;
    return castRays(
        volume, view, options, control,
        [&](const QVector3D& p, bool reset, float& alpha, float& cr, float& cg, float& cb, float& binX, float&) {
            if (reset) previous = -1.f;
            const float tc = std::clamp(sampler.sample(p) * tableScale + tableOffset, 0.f, float(n - 1));
            binX = (tc + 0.5f) / float(n);  // the entry's place in the table's range
            const float before = previous;
            auto bin = [&] {
                if (centroids && before >= 0.f) binX = slabCentre(before, tc);
            };
            if (full.size() > 0 && previous >= 0.f) {
                // The slab from the previous sample to this one, attenuation inside it included.
                const Rgba slab = full.lookup(previous, tc);
                previous = tc;
                if (slab.a <= 0.f) return false;
                bin();
                alpha = slab.a;
                cr = slab.r / slab.a;
                cg = slab.g / slab.a;
                cb = slab.b / slab.a;
                return true;
            }
            if (options.preIntegrated && !options.fullPreIntegration && previous >= 0.f && std::abs(tc - previous) > 1e-3f) {
                // The slab from the previous sample to this one: mean extinction and
                // extinction-weighted colour between the two table coordinates.
                const float du = tc - previous;
                const Rgba back = cumAt(tc), front = cumAt(previous);
                previous = tc;
                const float meanTau = (back.a - front.a) / du;
                if (meanTau <= 0.f) return false;
                bin();
                alpha = 1.f - std::exp(-meanTau * alphaExponent);
                cr = (back.r - front.r) / du / meanTau;
                cg = (back.g - front.g) / du / meanTau;
                cb = (back.b - front.b) / du / meanTau;
                return true;
            }
            previous = tc;
            const int i0 = std::min(int(tc), n - 1), i1 = std::min(i0 + 1, n - 1);
            const float f = tc - float(i0);
            const Rgba& c0 = table[std::size_t(i0)];
            const Rgba& c1 = table[std::size_t(i1)];
            const float alpha0 = c0.a + (c1.a - c0.a) * f;
            if (alpha0 <= 0.f) return false;
            bin();
            alpha = 1.f - std::pow(1.f - std::min(alpha0, 0.9999f), alphaExponent);
            cr = c0.r + (c1.r - c0.r) * f;
            cg = c0.g + (c1.g - c0.g) * f;
            cb = c0.b + (c1.b - c0.b) * f;
            return true;
        },
        [&](const QVector3D& p) { return sampler.gradient(p); }, tally);
}

// A 2D table over two per-voxel quantities, post-classified: both sampled trilinearly (as GL
// samples their R16 textures), the table bilinearly, the opacity corrected for the step.
QImage renderTable2D(const Volume& volume, const Table2D& t, const ViewState& view, const RenderOptions& options, const JobControl* control,
                     RayTally* tally) {
    const AxisTexture xAxis = AxisTexture::of(volume, t.x), yAxis = AxisTexture::of(volume, t.y);
    const Sampler xs = samplerOf(volume, xAxis.data), ys = samplerOf(volume, yAxis.data);
    const TableMapping mx = TableMapping::of(t.x.range, t.width, xAxis.range), my = TableMapping::of(t.y.range, t.height, yAxis.range);
    const float alphaExponent = options.stepVoxels;
    // Columns transparent at every y: a sample between two of them is transparent whatever its y,
    // so the second quantity is not sampled there (air, and what a TF leaves out by value).
    std::vector<std::uint8_t> columnShows(std::size_t(std::max(1, t.width)), 0);
    for (int j = 0; j < t.height; ++j)
        for (int i = 0; i < t.width; ++i) columnShows[std::size_t(i)] |= t.at(i, j).a > 0.f;
    return castRays(
        volume, view, options, control,
        [&](const QVector3D& p, bool, float& alpha, float& cr, float& cg, float& cb, float& binX, float& binY) {
            const float u = std::clamp(xs.sample(p) * mx.scale + mx.offset, 0.f, float(t.width - 1));
            const int column = std::min(int(u), t.width - 2);
            if (column >= 0 && !columnShows[std::size_t(column)] && !columnShows[std::size_t(column + 1)]) return false;
            const float v = std::clamp(ys.sample(p) * my.scale + my.offset, 0.f, float(t.height - 1));
            binX = (u + 0.5f) / float(t.width);
            binY = (v + 0.5f) / float(t.height);
            const int i0 = std::min(int(u), t.width - 2), j0 = std::min(int(v), t.height - 2);
            const float fu = u - float(i0), fv = v - float(j0);
            auto mix = [&](const Rgba& a, const Rgba& b, float f) {
                return Rgba{a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f, a.a + (b.a - a.a) * f};
            };
            const Rgba c = mix(mix(t.at(i0, j0), t.at(i0 + 1, j0), fu), mix(t.at(i0, j0 + 1), t.at(i0 + 1, j0 + 1), fu), fv);
            if (c.a <= 0.f) return false;
            alpha = 1.f - std::pow(1.f - std::min(c.a, 0.9999f), alphaExponent);
            cr = c.r;
            cg = c.g;
            cb = c.b;
            return true;
        },
        [&](const QVector3D& p) { return xs.gradient(p); }, tally);
}

// Per-voxel colours, sampled trilinearly (as GL samples an RGBA8 3D texture); normals from the
// negated opacity gradient.
QImage renderVoxelColours(const Volume& volume, const VoxelColours& colours, const ViewState& view, const RenderOptions& options,
                          const JobControl* control, RayTally* tally) {
    const VolumeFrame frame(volume);
    const auto& s = volume.spacing();
    const auto& rgba = *colours.rgba;
    const float alphaExponent = options.stepVoxels;
    auto channelAt = [&](const QVector3D& p, int ch) {
        return TrilinearCell(volume, frame, p).mix([&](std::size_t i) { return float(rgba[i][std::size_t(ch)]); }) * (1.f / 255.f);
    };
    const QVector3D sp{static_cast<float>(s[0]), static_cast<float>(s[1]), static_cast<float>(s[2])};
    // Visibility of per-voxel colours is binned by the primary field's value.
    const std::optional<Sampler> values = tally && tally->histogram
                                              ? std::optional<Sampler>(samplerOf(volume, volume.primary().normalised16().data()))
                                              : std::nullopt;
    return castRays(
        volume, view, options, control,
        [&](const QVector3D& p, bool, float& alpha, float& cr, float& cg, float& cb, float& binX, float&) {
            const float a0 = channelAt(p, 3);
            if (a0 <= 0.f) return false;
            if (values) binX = values->sample(p);
            alpha = 1.f - std::pow(1.f - std::min(a0, 0.9999f), alphaExponent);
            cr = channelAt(p, 0);
            cg = channelAt(p, 1);
            cb = channelAt(p, 2);
            return true;
        },
        [&](const QVector3D& p) {
            return -QVector3D((channelAt(p + QVector3D(sp.x(), 0, 0), 3) - channelAt(p - QVector3D(sp.x(), 0, 0), 3)) / (2 * sp.x()),
                              (channelAt(p + QVector3D(0, sp.y(), 0), 3) - channelAt(p - QVector3D(0, sp.y(), 0), 3)) / (2 * sp.y()),
                              (channelAt(p + QVector3D(0, 0, sp.z()), 3) - channelAt(p - QVector3D(0, 0, sp.z()), 3)) / (2 * sp.z()));
        },
        tally);
}

// A label map (Classification.h, LabelMap): the row of the nearest voxel, its entry at the
// field's value (trilinear, then linear in the table), the opacity faded by the trilinear
// membership; shaded by the surface's normal where it is trusted and the field's gradient elsewhere.
QImage renderLabelMap(const Volume& volume, const LabelMap& l, const ViewState& view, const RenderOptions& options, const JobControl* control,
                      RayTally* tally) {
    const AxisTexture axis = AxisTexture::of(volume, l.axis);
    const Sampler sampler = samplerOf(volume, axis.data);
    const TableMapping mapping = TableMapping::of(l.axis.range, l.entries, axis.range);
    const VolumeFrame frame(volume);
    const labels::LabelSurface& surface = *l.surface;
    const auto& rm = surface.rowAndMembership();
    const auto& meeting = surface.meeting();
    const auto& normals = surface.normals();
    const int n = l.entries;
    const float alphaExponent = options.stepVoxels;
    return castRays(
        volume, view, options, control,
        [&](const QVector3D& p, bool, float& alpha, float& cr, float& cg, float& cb, float& binX, float&) {
            const TrilinearCell cell(volume, frame, p);
            // The nearest of the eight voxels: the corner on each axis's nearer side.
            const int nearest = (cell.tx >= 0.5f ? 1 : 0) + (cell.ty >= 0.5f ? 2 : 0) + (cell.tz >= 0.5f ? 4 : 0);
            const std::uint8_t row = rm[cell.corner[nearest]][0];
            if (!row) return false;
            const float fade = labels::surfaceFade(cell.mix([&](std::size_t i) { return float(rm[i][1]); }) * (1.f / 255.f));
            if (fade <= 0.f) return false;
            const float tc = std::clamp(sampler.sample(p) * mapping.scale + mapping.offset, 0.f, float(n - 1));
            binX = (tc + 0.5f) / float(n);
            const int i0 = std::min(int(tc), n - 1), i1 = std::min(i0 + 1, n - 1);
            const float f = tc - float(i0);
            auto entry = [&](int r) {
                const Rgba &c0 = l.at(r, i0), &c1 = l.at(r, i1);
                return Rgba{c0.r + (c1.r - c0.r) * f, c0.g + (c1.g - c0.g) * f, c0.b + (c1.b - c0.b) * f, c0.a + (c1.a - c0.a) * f};
            };
            Rgba c = entry(row);
            if (const std::uint8_t other = meeting.empty() ? 0 : meeting[cell.corner[nearest]][0]) {
                // Where labels meet: the two rows' entries, premultiplied, blended by the fade of
                // this row's share (LabelSurface), so they meet on a smooth line, not on the
                // voxels' faces. As the shaders do.
                const float lower = cell.mix([&](std::size_t i) { return float(meeting[i][1]); }) * (1.f / 255.f);
                const float t = labels::surfaceFade(labels::shareOfRow(row, other, lower));
                const Rgba o = entry(other);
                const float a = t * c.a + (1.f - t) * o.a;
                c = a > 0.f ? Rgba{(t * c.a * c.r + (1.f - t) * o.a * o.r) / a, (t * c.a * c.g + (1.f - t) * o.a * o.g) / a,
                                   (t * c.a * c.b + (1.f - t) * o.a * o.b) / a, a}
                            : Rgba{};
            }
            if (c.a <= 0.f) return false;
            // Corrected for the step, then faded (the surface's coverage), as the shaders do.
            alpha = (1.f - std::pow(1.f - std::min(c.a, 0.9999f), alphaExponent)) * fade;
            cr = c.r;
            cg = c.g;
            cb = c.b;
            return true;
        },
        [&](const QVector3D& p) {
            const TrilinearCell cell(volume, frame, p);
            float s[4];
            for (std::size_t ch = 0; ch < 4; ++ch) s[ch] = cell.mix([&](std::size_t i) { return float(normals[i][ch]); }) * (1.f / 255.f);
            const QVector3D onSurface(s[0] * 2.f - 1.f, s[1] * 2.f - 1.f, s[2] * 2.f - 1.f);
            QVector3D image = sampler.gradient(p);
            const float len = image.length();
            image = len > 1e-6f ? image / len : QVector3D();
            if (QVector3D::dotProduct(image, onSurface) < 0.f) image = -image;  // shading is two-sided: agree before mixing
            return image + (onSurface - image) * s[3];
        },
        tally);
}

// A lookup through per-voxel coordinates, post-classified: the coordinates interpolated
// trilinearly (as GL samples their RGB16 texture), then looked up; shaded with the field's gradient.
QImage renderLookup(const Volume& volume, const CoordinateLookup& lookup, const ViewState& view, const RenderOptions& options,
                    const JobControl* control, RayTally* tally) {
    const Sampler sampler = samplerOf(volume, volume.primary().normalised16().data());
    const VolumeFrame frame(volume);
    const std::uint16_t* words = lookup.coordinates->words();
    const float alphaExponent = options.stepVoxels;
    return castRays(
        volume, view, options, control,
        [&](const QVector3D& p, bool, float& alpha, float& cr, float& cg, float& cb, float& binX, float&) {
            const TrilinearCell cell(volume, frame, p);
            float c[3];
            for (int ch = 0; ch < 3; ++ch) c[ch] = cell.mix([&](std::size_t i) { return float(words[i * 3 + std::size_t(ch)]); }) * (1.f / 65535.f);
            const Rgba rgba = lookup.classify(c);
            if (rgba.a <= 0.f) return false;
            if (tally) binX = sampler.sample(p);  // binned by the field's value
            alpha = 1.f - std::pow(1.f - std::min(rgba.a, 0.9999f), alphaExponent);
            cr = rgba.r;
            cg = rgba.g;
            cb = rgba.b;
            return true;
        },
        [&](const QVector3D& p) { return sampler.gradient(p); }, tally);
}

}  // namespace

std::shared_ptr<const IlluminationVolume> illuminationFor(const Volume& volume, const Classification& classification, const ViewState& view,
                                                          const Lighting& lighting, std::size_t maxCells, const JobControl* control) {
    if (!lighting.illumination.any()) return nullptr;
    return illuminationFor(IlluminationGrid::build(volume, classification, view, maxCells, control), volume, view, lighting);
}

std::shared_ptr<const IlluminationVolume> illuminationFor(const IlluminationGrid& grid, const Volume& volume, const ViewState& view,
                                                          const Lighting& lighting) {
    if (!lighting.illumination.any() || grid.isEmpty()) return nullptr;
    std::vector<float> transmittance;
    if (lighting.illumination.shadowAmount() > 0.f)
        for (const Lighting::Resolved& light : lighting.resolve(view.camera.rotationMatrix()))
            if (light.key) transmittance = grid.transmittance(light.toLight);
    return std::make_shared<const IlluminationVolume>(IlluminationVolume::make(grid, transmittance, VolumeFrame(volume).halfExtent));
}

namespace {

// Every classification's frame, measured by `tally` when given (composited, whatever the blend).
QImage renderMeasured(const Volume& volume, const Classification& classification, const ViewState& view, const RenderOptions& options,
                      const JobControl* control, QString* error, RayTally* tally) {
    if (const QString why = classification.validate(volume); !why.isEmpty()) {
        if (error) *error = why;
        return {};
    }
    RenderOptions lit = options;
    if (tally) lit.blend = BlendMode::Composite;
    // Occlusion and shadows shade composited frames: every frame but a 1D table's projection.
    const bool composites = lit.blend == BlendMode::Composite || !classification.as<Table1D>();
    if (options.shading && composites && !options.illumination)
        lit.illumination = illuminationFor(volume, classification, view, options.lighting, IlluminationGrid::kFullCells, control);
    if (const auto* t = classification.as<Table1D>()) return renderTable1D(volume, *t, view, lit, control, tally);
    if (const auto* t = classification.as<Table2D>()) return renderTable2D(volume, *t, view, lit, control, tally);
    if (const auto* l = classification.as<CoordinateLookup>()) {
        if (options.preClassifyLookups) return renderVoxelColours(volume, evaluatePerVoxel(*l), view, lit, control, tally);
        return renderLookup(volume, *l, view, lit, control, tally);
    }
    if (const auto* v = classification.as<VoxelColours>()) return renderVoxelColours(volume, *v, view, lit, control, tally);
    if (const auto* l = classification.as<LabelMap>()) return renderLabelMap(volume, *l, view, lit, control, tally);
    if (error) *error = classification.refusal();
    return {};
}

}  // namespace

QImage renderVolume(const Volume& volume, const Classification& classification, const ViewState& view, const RenderOptions& options,
                    const JobControl* control, QString* error) {
    return renderMeasured(volume, classification, view, options, control, error, nullptr);
}

VisibilityHistogram visibilityBinning(const Volume& volume, const Classification& classification) {
    constexpr int kMaxBins1D = 256, kMaxBins2D = 128;
    auto labelOf = [&](const TableAxis& axis) {
        return !axis.label.isEmpty() ? axis.label : axis.derived ? axis.derived->description : volume.field(axis.field).name();
    };
    if (const auto* t = classification.as<Table1D>())
        return VisibilityHistogram::binned(labelOf(t->axis), t->axis.range, std::min(kMaxBins1D, int(t->table.size())));
    if (const auto* t = classification.as<Table2D>())
        return VisibilityHistogram::binned(labelOf(t->x), t->x.range, std::min(kMaxBins2D, t->width), labelOf(t->y), t->y.range,
                                           std::min(kMaxBins2D, t->height));
    if (const auto* l = classification.as<LabelMap>())
        return VisibilityHistogram::binned(labelOf(l->axis), l->axis.range, std::min(kMaxBins1D, l->entries));
    if (!classification.isDrawable()) return {};
    return VisibilityHistogram::binned(volume.primary().name(), volume.primary().range(), kMaxBins1D);
}

VisibilityHistogram measureVisibility(const Volume& volume, const Classification& classification, const ViewState& view, const RenderOptions& options,
                                      const JobControl* control, QImage* image, std::optional<QPoint> pixel) {
    VisibilityHistogram histogram = visibilityBinning(volume, classification);
    if (histogram.isEmpty()) return {};
    RayTally tally{&histogram, pixel, {}};
    QImage drawn = renderMeasured(volume, classification, view, options, control, nullptr, &tally);
    if (drawn.isNull()) return {};
    if (image) *image = std::move(drawn);
    return histogram;
}

QImage renderVolume(const Volume& volume, const TransferFunction& tf, const ViewState& view, const RenderOptions& options, const JobControl* control,
                    const DerivedData* derived, QString* error) {
    const Classification classification = tf.classification({volume, derived});
    if (!classification.isDrawable()) {
        if (error) *error = classification.refusal();
        return {};
    }
    return renderVolume(volume, classification, view, options, control, error);
}

VisibilityEvaluator makeVisibilityEvaluator(std::shared_ptr<const Volume> volume, DerivedData* derived, const ViewState& view, QSize size) {
    return [volume = std::move(volume), derived, view, size](const TransferFunction& tf, const JobControl* control) -> VisibilityHistogram {
        if (!volume) return {};
        DerivedData* store = derived && derived->isFor(volume) ? derived : nullptr;
        tf.prepare({volume, store, control});
        const Classification classification = tf.classification({*volume, store});
        if (!classification.isDrawable()) return {};
        return measureVisibility(*volume, classification, view, thumbnailOptions(*volume, size, false), control);
    };
}

}  // namespace tfd
