#include "tfd/RenderSupport.h"

#include "tfd/Parallel.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QtMath>

#include <algorithm>
#include <cmath>

namespace tfd {

QVector3D Light::colour() const {
    // Cool to warm through white: a blue-white at 0, white at 0.5, a yellow-white at 1.
    static const QVector3D cool(0.75f, 0.85f, 1.f), white(1.f, 1.f, 1.f), warm(1.f, 0.86f, 0.66f);
    const float w = std::clamp(warmth, 0.f, 1.f);
    const QVector3D tint = w < 0.5f ? cool + (white - cool) * (2.f * w) : white + (warm - white) * (2.f * w - 1.f);
    return tint * std::clamp(intensity, 0.f, 2.f);
}

std::array<Light, 4> Lighting::defaultLights() {
    // The key, fill and back lights where the Studio preset has them, off; the head light on.
    std::array<Light, 4> l;
    l[std::size_t(LightRole::Key)] = {false, 10.f, 50.f, 0.75f, 0.6f};
    l[std::size_t(LightRole::Fill)] = {false, -10.f, -75.f, 0.25f, 0.4f};
    l[std::size_t(LightRole::Back)] = {false, 110.f, 0.f, 0.21f, 0.5f};
    l[std::size_t(LightRole::Head)] = {true, 0.f, 0.f, 1.f, 0.5f};
    return l;
}

Lighting Lighting::preset(LightPreset preset) {
    Lighting l;
    switch (preset) {
        case LightPreset::Default: break;
        case LightPreset::Studio:
            // VTK's vtkLightKit: key intensity 0.75, key-to-fill 3, key-to-back 3.5, key-to-head 3.
            for (LightRole r : {LightRole::Key, LightRole::Fill, LightRole::Back, LightRole::Head}) l.light(r).enabled = true;
            l.light(LightRole::Head).intensity = 0.25f;
            l.ambient = 0.2f;
            break;
        case LightPreset::Flat:
            l.ambient = 0.6f;
            l.diffuse = 0.4f;
            l.specular = 0.f;
            break;
    }
    return l;
}

QString Lighting::presetName(LightPreset preset) {
    switch (preset) {
        case LightPreset::Default: return QStringLiteral("default");
        case LightPreset::Studio: return QStringLiteral("studio");
        case LightPreset::Flat: return QStringLiteral("flat");
    }
    return {};
}

std::optional<LightPreset> Lighting::presetFromName(const QString& name) {
    for (LightPreset p : {LightPreset::Default, LightPreset::Studio, LightPreset::Flat})
        if (name == presetName(p)) return p;
    return std::nullopt;
}

std::optional<LightPreset> Lighting::matchingPreset() const {
    for (LightPreset p : {LightPreset::Default, LightPreset::Studio, LightPreset::Flat}) {
        Lighting candidate = preset(p);
        candidate.shininess = shininess;  // the material's own; not part of a kit
        candidate.followsCamera = followsCamera;
        candidate.illumination = illumination;
        if (candidate == *this) return p;
    }
    return std::nullopt;
}

std::vector<Lighting::Resolved> Lighting::resolve(const QMatrix4x4& volumeToView) const {
    std::vector<Resolved> out;
    const QMatrix4x4 viewToVolume = volumeToView.inverted();
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const Light& l = lights[i];
        if (!l.enabled || l.intensity <= 0.f) continue;
        if (LightRole(i) == LightRole::Head) {
            out.push_back({QVector3D(), l.colour(), true, false});
            continue;
        }
        const float a = qDegreesToRadians(l.azimuth), e = qDegreesToRadians(l.elevation);
        QVector3D toLight;
        if (followsCamera) {
            // The view frame: x right, y up, z towards the viewer.
            toLight = viewToVolume.mapVector(QVector3D(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)));
        } else {
            // The volume frame (x left, y posterior, z superior in LPS): from the anterior side.
            toLight = QVector3D(std::cos(e) * std::sin(a), -std::cos(e) * std::cos(a), std::sin(e));
        }
        out.push_back({toLight.normalized(), l.colour(), false, LightRole(i) == LightRole::Key});
    }
    return out;
}

QJsonObject Lighting::toJson() const {
    QJsonArray kit;
    for (const Light& l : lights)
        kit.append(QJsonObject{
            {"enabled", l.enabled}, {"azimuth", l.azimuth}, {"elevation", l.elevation}, {"intensity", l.intensity}, {"warmth", l.warmth}});
    return {{"ambient", ambient},
            {"diffuse", diffuse},
            {"specular", specular},
            {"shininess", shininess},
            {"lights", kit},
            {"followsCamera", followsCamera},
            {"ambientOcclusion", QJsonObject{{"enabled", illumination.occlusion}, {"strength", illumination.occlusionStrength}}},
            {"shadows", QJsonObject{{"enabled", illumination.shadows}, {"strength", illumination.shadowStrength}}}};
}

Lighting Lighting::fromJson(const QJsonObject& j) {
    Lighting l;
    auto coefficient = [&](const QJsonObject& o, const char* key, float fallback, float lo, float hi) {
        const double v = o.value(QLatin1String(key)).toDouble(fallback);
        return std::isfinite(v) ? std::clamp(float(v), lo, hi) : fallback;
    };
    l.ambient = coefficient(j, "ambient", l.ambient, 0.f, 1.f);
    l.diffuse = coefficient(j, "diffuse", l.diffuse, 0.f, 1.f);
    l.specular = coefficient(j, "specular", l.specular, 0.f, 1.f);
    l.shininess = coefficient(j, "shininess", l.shininess, 1.f, 512.f);
    l.followsCamera = j.value("followsCamera").toBool(true);
    const QJsonObject occlusion = j.value("ambientOcclusion").toObject(), shadows = j.value("shadows").toObject();
    l.illumination.occlusion = occlusion.value("enabled").toBool(false);
    l.illumination.occlusionStrength = coefficient(occlusion, "strength", l.illumination.occlusionStrength, 0.f, 1.f);
    l.illumination.shadows = shadows.value("enabled").toBool(false);
    l.illumination.shadowStrength = coefficient(shadows, "strength", l.illumination.shadowStrength, 0.f, 1.f);
    const QJsonArray kit = j.value("lights").toArray();
    if (kit.size() == int(l.lights.size())) {
        for (int i = 0; i < kit.size(); ++i) {
            const QJsonObject o = kit[i].toObject();
            Light& light = l.lights[std::size_t(i)];
            light.enabled = o.value("enabled").toBool(light.enabled);
            light.azimuth = coefficient(o, "azimuth", light.azimuth, -360.f, 360.f);
            light.elevation = coefficient(o, "elevation", light.elevation, -90.f, 90.f);
            light.intensity = coefficient(o, "intensity", light.intensity, 0.f, 2.f);
            light.warmth = coefficient(o, "warmth", light.warmth, 0.f, 1.f);
        }
    } else if (!j.value("headlight").toBool(true)) {
        // Settings from before the light kit: one light fixed to the volume from `direction`.
        const QJsonArray d = j.value("direction").toArray();
        QVector3D v(-0.5f, -0.5f, 0.7071f);
        if (d.size() == 3) {
            const QVector3D given(float(d[0].toDouble()), float(d[1].toDouble()), float(d[2].toDouble()));
            if (std::isfinite(given.lengthSquared()) && given.lengthSquared() > 1e-8f) v = given;
        }
        v.normalize();
        l.followsCamera = false;
        l.light(LightRole::Head).enabled = false;
        Light& key = l.light(LightRole::Key);
        key = Light{true, qRadiansToDegrees(std::atan2(v.x(), -v.y())), qRadiansToDegrees(std::asin(std::clamp(v.z(), -1.f, 1.f))), 1.f, 0.5f};
    }
    return l;
}

TextureVolume TextureVolume::make(const Volume& volume, int maxDimension, std::uint64_t maxVoxels) {
    return make(volume, volume.primary().normalised16().data(), maxDimension, maxVoxels);
}

TextureVolume TextureVolume::layout(const Volume& volume, int maxDimension, std::uint64_t maxVoxels) {
    TextureVolume t;
    const auto& d = volume.dimensions();
    const auto& s = volume.spacing();
    maxDimension = std::max(maxDimension, 2);
    for (int i = 0; i < 3; ++i) t.factor[std::size_t(i)] = (d[std::size_t(i)] + maxDimension - 1) / maxDimension;
    auto voxels = [&] {
        std::uint64_t n = 1;
        for (int i = 0; i < 3; ++i) n *= std::uint64_t((d[std::size_t(i)] + t.factor[std::size_t(i)] - 1) / t.factor[std::size_t(i)]);
        return n;
    };
    // Over the voxel budget: halve the finest axis (physically) first, so the texture stays as
    // isotropic as the data allows.
    while (voxels() > std::max<std::uint64_t>(maxVoxels, 8)) {
        int finest = 0;
        double best = 1e300;
        for (int i = 0; i < 3; ++i) {
            const auto k = std::size_t(i);
            if (d[k] / t.factor[k] < 2) continue;
            const double sp = s[k] * t.factor[k];
            if (sp < best) best = sp, finest = i;
        }
        t.factor[std::size_t(finest)] *= 2;
    }
    for (int i = 0; i < 3; ++i) {
        const auto k = std::size_t(i);
        t.dims[k] = (d[k] + t.factor[k] - 1) / t.factor[k];
        t.spacing[i] = float(s[k] * double(d[k]) / double(t.dims[k]));  // the texture spans the same box
    }
    if (t.downsampled())
        t.notice = QCoreApplication::translate("tfd::TextureVolume",
                                               "The volume (%1 x %2 x %3) exceeds the GPU's limits; it is shown downsampled to %4 x %5 x %6. "
                                               "Measurements and the CPU renderer use the full data.")
                       .arg(d[0])
                       .arg(d[1])
                       .arg(d[2])
                       .arg(t.dims[0])
                       .arg(t.dims[1])
                       .arg(t.dims[2]);
    return t;
}

namespace {

// Fills t.data, a downsampled texture, by a box filter over the source voxels each texel covers
// (fewer at the far edges); `word(i)` is voxel i's normalised word.
template <class Word>
void boxFilter(TextureVolume& t, const Volume& volume, Word word) {
    const auto& d = volume.dimensions();
    t.data.resize(t.voxelCount());
    const int fx = t.factor[0], fy = t.factor[1], fz = t.factor[2];  // not a structured binding: clang 14 cannot capture those
    detail::parallelFor(t.dims[2], detail::threadCount(), [&](int z0, int z1) {
        for (int z = z0; z < z1; ++z)
            for (int y = 0; y < t.dims[1]; ++y)
                for (int x = 0; x < t.dims[0]; ++x) {
                    std::uint64_t sum = 0, count = 0;
                    for (int k = z * fz; k < std::min(d[2], (z + 1) * fz); ++k)
                        for (int j = y * fy; j < std::min(d[1], (y + 1) * fy); ++j)
                            for (int i = x * fx; i < std::min(d[0], (x + 1) * fx); ++i, ++count) sum += word(volume.index(i, j, k));
                    t.data[std::size_t(x) + std::size_t(t.dims[0]) * (std::size_t(y) + std::size_t(t.dims[1]) * std::size_t(z))] =
                        static_cast<std::uint16_t>((sum + count / 2) / std::max<std::uint64_t>(count, 1));
                }
    });
}

}  // namespace

TextureVolume TextureVolume::make(const Volume& volume, const std::uint16_t* source, int maxDimension, std::uint64_t maxVoxels) {
    TextureVolume t = layout(volume, maxDimension, maxVoxels);
    if (!t.downsampled())
        t.data.assign(source, source + volume.voxelCount());
    else
        boxFilter(t, volume, [source](std::size_t i) { return source[i]; });
    return t;
}

TextureVolume TextureVolume::make(const Volume& volume, const ScalarField& field, int maxDimension, std::uint64_t maxVoxels) {
    TextureVolume t = layout(volume, maxDimension, maxVoxels);
    if (!t.downsampled()) {
        t.data = field.normalised16();
        return t;
    }
    // The field's normalisation (ScalarField::normalised16()) voxel by voxel, without its cache:
    // a volume too large for the GPU is the one whose full-size copy would cost the most.
    const ValueRange r = field.range();
    const double scale = r.span() > 0.0 ? 65535.0 / r.span() : 0.0;
    visitTyped(field, [&](const auto* values) {
        boxFilter(t, volume, [&](std::size_t i) {
            const double v = double(values[i]);
            return std::isfinite(v) ? static_cast<std::uint16_t>(std::lround(std::clamp((v - r.min) * scale, 0.0, 65535.0))) : std::uint16_t(0);
        });
    });
    return t;
}

NativeTexels NativeTexels::of(const ScalarField& field) {
    NativeTexels t;
    double full = 0.0;  // the value a texel of 1.0 stands for
    switch (field.type()) {
        case ScalarType::UInt8: t.format = Format::UNorm8, full = 255.0; break;
        case ScalarType::UInt16: t.format = Format::UNorm16, full = 65535.0; break;
        case ScalarType::Int16: t.format = Format::SNorm16, full = 32767.0; break;
        default: return t;
    }
    // normalised16() maps [min, max] to [0, 1] and a flat field to 0.
    const ValueRange r = field.range();
    const double span = r.span();
    t.scale = span > 0.0 ? float(full / span) : 0.f;
    t.offset = span > 0.0 ? float(-r.min / span) : 0.f;
    return t;
}

namespace {

// The block grid's shape and the value range of every block (apron included) through `at`,
// which gives a voxel's value at (x, y, z) in any type; `store` keeps a block's minimum and maximum.
template <class At, class Store>
void forEachBlockRange(const std::array<int, 3>& blocks, int b, const Volume::Dimensions& dims, At at, Store store) {
    using T = decltype(at(0, 0, 0));
    detail::parallelFor(blocks[2], detail::threadCount(), [&](int bz0, int bz1) {
        for (int bz = bz0; bz < bz1; ++bz)
            for (int by = 0; by < blocks[1]; ++by)
                for (int bx = 0; bx < blocks[0]; ++bx) {
                    T lo = at(bx * b, by * b, bz * b), hi = lo;
                    // Voxels [b*k, b*(k+1)] on each axis: the block and its one-voxel apron.
                    for (int z = bz * b; z <= std::min(dims[2] - 1, (bz + 1) * b); ++z)
                        for (int y = by * b; y <= std::min(dims[1] - 1, (by + 1) * b); ++y)
                            for (int x = bx * b; x <= std::min(dims[0] - 1, (bx + 1) * b); ++x) {
                                const T v = at(x, y, z);
                                lo = std::min(lo, v);
                                hi = std::max(hi, v);
                            }
                    store(std::size_t(bx) + std::size_t(blocks[0]) * (std::size_t(by) + std::size_t(blocks[1]) * std::size_t(bz)), lo, hi);
                }
    });
}

}  // namespace

BlockRanges BlockRanges::shaped(const Volume::Dimensions& dims, int blockSize) {
    BlockRanges r;
    r.m_blockSize = std::max(blockSize, 1);
    for (std::size_t i = 0; i < 3; ++i) r.m_blocks[i] = (dims[i] + r.m_blockSize - 1) / r.m_blockSize;
    const std::size_t count = std::size_t(r.m_blocks[0]) * std::size_t(r.m_blocks[1]) * std::size_t(r.m_blocks[2]);
    r.m_min.assign(count, 65535);
    r.m_max.assign(count, 0);
    return r;
}

BlockRanges BlockRanges::compute(const ScalarField& field, const Volume::Dimensions& dims, int blockSize) {
    BlockRanges r = shaped(dims, blockSize);
    const ValueRange range = field.range();
    const double scale = range.span() > 0.0 ? 65535.0 / range.span() : 0.0;
    auto word = [&](double v, bool up) {
        if (!std::isfinite(v)) return std::uint16_t(up ? 65535 : 0);  // a float block with NaN: the whole range
        const double w = std::clamp((v - range.min) * scale, 0.0, 65535.0);
        return std::uint16_t(up ? std::ceil(w) : std::floor(w));
    };
    visitTyped(field, [&](const auto* data) {
        auto at = [&](int x, int y, int z) {
            return data[std::size_t(x) + std::size_t(dims[0]) * (std::size_t(y) + std::size_t(dims[1]) * std::size_t(z))];
        };
        forEachBlockRange(r.m_blocks, r.m_blockSize, dims, at, [&](std::size_t i, auto lo, auto hi) {
            r.m_min[i] = word(double(lo), false);
            r.m_max[i] = word(double(hi), true);
        });
    });
    return r;
}

BlockRanges BlockRanges::compute(const std::uint16_t* data, const Volume::Dimensions& dims, int blockSize) {
    BlockRanges r = shaped(dims, blockSize);
    auto at = [&](int x, int y, int z) {
        return data[std::size_t(x) + std::size_t(dims[0]) * (std::size_t(y) + std::size_t(dims[1]) * std::size_t(z))];
    };
    forEachBlockRange(r.m_blocks, r.m_blockSize, dims, at, [&](std::size_t i, std::uint16_t lo, std::uint16_t hi) {
        r.m_min[i] = lo;
        r.m_max[i] = hi;
    });
    return r;
}

std::vector<std::uint8_t> BlockRanges::occupancy(const std::vector<Rgba>& table, float tableScale, float tableOffset) const {
    const int n = int(table.size());
    // Running count of entries with opacity: a block is occupied when its table interval holds one.
    std::vector<int> opaque(std::size_t(n) + 1, 0);
    for (int i = 0; i < n; ++i) opaque[std::size_t(i) + 1] = opaque[std::size_t(i)] + (table[std::size_t(i)].a > 0.f ? 1 : 0);
    auto entry = [&](std::uint16_t v, bool up) {
        const float u = std::clamp(float(v) / 65535.f * tableScale + tableOffset, 0.f, float(std::max(n - 1, 0)));
        return up ? std::min(n - 1, int(std::ceil(u))) : int(std::floor(u));
    };
    std::vector<std::uint8_t> occupied(m_min.size(), 0);
    if (n == 0) return occupied;
    for (std::size_t i = 0; i < m_min.size(); ++i) {
        if (m_min[i] > m_max[i]) continue;
        const int lo = entry(m_min[i], false), hi = entry(m_max[i], true);
        occupied[i] = opaque[std::size_t(hi) + 1] - opaque[std::size_t(lo)] > 0 ? 255 : 0;
    }
    return occupied;
}

std::vector<std::uint8_t> BlockRanges::occupancy2D(const BlockRanges& second, const std::vector<Rgba>& table, int width, int height,
                                                   const TableMapping& first, const TableMapping& other) const {
    std::vector<std::uint8_t> occupied(m_min.size(), 0);
    if (width <= 0 || height <= 0 || table.size() != std::size_t(width) * std::size_t(height) || second.m_min.size() != m_min.size()) {
        std::fill(occupied.begin(), occupied.end(), std::uint8_t(255));  // no test possible: nothing is skipped
        return occupied;
    }
    // Summed-area table of entries with opacity: a block is occupied when its rectangle of table
    // entries (both quantities' ranges in the block, one entry wider for the bilinear lookup)
    // holds one.
    std::vector<int> sat(std::size_t(width + 1) * std::size_t(height + 1), 0);
    auto at = [&](int i, int j) -> int& { return sat[std::size_t(j) * std::size_t(width + 1) + std::size_t(i)]; };
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i)
            at(i + 1, j + 1) = at(i, j + 1) + at(i + 1, j) - at(i, j) + (table[std::size_t(j) * std::size_t(width) + std::size_t(i)].a > 0.f ? 1 : 0);
    auto entry = [](std::uint16_t v, const TableMapping& m, int n, bool up) {
        const float u = std::clamp(float(v) / 65535.f * m.scale + m.offset, 0.f, float(std::max(n - 1, 0)));
        return up ? std::min(n - 1, int(std::ceil(u))) : int(std::floor(u));
    };
    for (std::size_t b = 0; b < m_min.size(); ++b) {
        if (m_min[b] > m_max[b] || second.m_min[b] > second.m_max[b]) continue;
        const int i0 = entry(m_min[b], first, width, false), i1 = entry(m_max[b], first, width, true);
        const int j0 = entry(second.m_min[b], other, height, false), j1 = entry(second.m_max[b], other, height, true);
        const int count = at(i1 + 1, j1 + 1) - at(i0, j1 + 1) - at(i1 + 1, j0) + at(i0, j0);
        occupied[b] = count > 0 ? 255 : 0;
    }
    return occupied;
}

std::vector<std::uint8_t> BlockRanges::distanceToOccupied(const std::vector<std::uint8_t>& occupied) const {
    const int nx = m_blocks[0], ny = m_blocks[1], nz = m_blocks[2];
    std::vector<std::uint8_t> d(m_min.size(), 255);
    if (occupied.size() != d.size()) return std::vector<std::uint8_t>(d.size(), 0);  // nothing known: nothing skipped
    for (std::size_t i = 0; i < d.size(); ++i)
        if (occupied[i]) d[i] = 0;
    // A chamfer transform with unit weights over the 26-neighbourhood is exact for the chessboard
    // metric: a forward raster pass takes the 13 neighbours before each block, a backward pass the
    // 13 after it. Per row, the 12 of them in earlier rows (three of the row before, nine of the
    // layer before) are independent of the row and go first, over whole rows (vectorised); only
    // the neighbour in the row itself is a running minimum. A 128^3-block grid (a 512^3 volume)
    // takes about 25 ms, and it runs on every TF edit that changes the occupied blocks.
    const std::size_t row = std::size_t(nx), layer = row * std::size_t(ny);
    std::vector<std::uint8_t> nearest(row + 2), spread(row);
    auto pass = [&](int sign) {
        for (int zi = 0; zi < nz; ++zi)
            for (int yi = 0; yi < ny; ++yi) {
                const int z = sign > 0 ? zi : nz - 1 - zi, y = sign > 0 ? yi : ny - 1 - yi;
                std::uint8_t* here = &d[std::size_t(z) * layer + std::size_t(y) * row];
                // The minimum over the earlier rows' blocks at x (nearest[x + 1], padded with 255).
                std::fill(nearest.begin(), nearest.end(), std::uint8_t(255));
                auto take = [&](int ry, int rz) {
                    if (ry < 0 || rz < 0 || ry >= ny || rz >= nz) return;
                    const std::uint8_t* r = &d[std::size_t(rz) * layer + std::size_t(ry) * row];
                    for (std::size_t x = 0; x < row; ++x) nearest[x + 1] = std::min(nearest[x + 1], r[x]);
                };
                take(y - sign, z);
                for (int dy = -1; dy <= 1; ++dy) take(y + dy, z - sign);
                for (std::size_t x = 0; x < row; ++x) {
                    const std::uint8_t m = std::min(std::min(nearest[x], nearest[x + 1]), nearest[x + 2]);
                    spread[x] = std::min(here[x], std::uint8_t(m == 255 ? 255 : m + 1));
                }
                if (sign > 0) {
                    for (std::size_t x = 0; x < row; ++x) here[x] = x > 0 && spread[x] > here[x - 1] + 1 ? std::uint8_t(here[x - 1] + 1) : spread[x];
                } else {
                    for (std::size_t x = row; x-- > 0;)
                        here[x] = x + 1 < row && spread[x] > here[x + 1] + 1 ? std::uint8_t(here[x + 1] + 1) : spread[x];
                }
            }
    };
    pass(1);
    pass(-1);
    return d;
}

namespace {

template <class T>
std::vector<std::uint8_t> normalsOf(const T* data, const Volume::Dimensions& dims, const QVector3D& spacing, int first, int last) {
    first = std::clamp(first, 0, dims[2]);
    last = std::clamp(last, first, dims[2]);
    const std::size_t sx = 1, sy = std::size_t(dims[0]), sz = sy * std::size_t(dims[1]);
    std::vector<std::uint8_t> out(sz * std::size_t(last - first) * 4);
    const std::size_t origin = sz * std::size_t(first);  // the first slice's voxel index
    detail::parallelFor(last - first, detail::threadCount(), [&](int z0, int z1) {
        for (int z = first + z0; z < first + z1; ++z)
            for (int y = 0; y < dims[1]; ++y)
                for (int x = 0; x < dims[0]; ++x) {
                    const std::size_t i = std::size_t(x) * sx + std::size_t(y) * sy + std::size_t(z) * sz;
                    auto diff = [&](int c, int n, std::size_t stride, float h) {
                        const std::size_t lo = c > 0 ? i - stride : i, hi = c < n - 1 ? i + stride : i;
                        const int span = (c > 0 ? 1 : 0) + (c < n - 1 ? 1 : 0);
                        return span ? (float(data[hi]) - float(data[lo])) / (float(span) * h) : 0.f;
                    };
                    const QVector3D g(diff(x, dims[0], sx, spacing.x()), diff(y, dims[1], sy, spacing.y()), diff(z, dims[2], sz, spacing.z()));
                    const float len = g.length();
                    std::uint8_t* o = &out[(i - origin) * 4];
                    if (!(len > 0.f)) {  // also NaN (a float field's non-finite values)
                        o[0] = o[1] = o[2] = 128;
                        o[3] = 0;
                        continue;
                    }
                    for (int c = 0; c < 3; ++c) o[c] = static_cast<std::uint8_t>(std::lround(std::clamp(g[c] / len * 127.5f + 127.5f, 0.f, 255.f)));
                    o[3] = 255;
                }
    });
    return out;
}

}  // namespace

std::vector<std::uint8_t> gradientNormals(const std::uint16_t* data, const Volume::Dimensions& dims, const QVector3D& spacing) {
    return normalsOf(data, dims, spacing, 0, dims[2]);
}

std::vector<std::uint8_t> gradientNormals(const ScalarField& field, const Volume::Dimensions& dims, const QVector3D& spacing) {
    return gradientNormals(field, dims, spacing, 0, dims[2]);
}

std::vector<std::uint8_t> gradientNormals(const std::uint16_t* data, const Volume::Dimensions& dims, const QVector3D& spacing, int z0, int z1) {
    return normalsOf(data, dims, spacing, z0, z1);
}

std::vector<std::uint8_t> gradientNormals(const ScalarField& field, const Volume::Dimensions& dims, const QVector3D& spacing, int z0, int z1) {
    std::vector<std::uint8_t> out;
    visitTyped(field, [&](const auto* data) { out = normalsOf(data, dims, spacing, z0, z1); });
    return out;
}

TableMapping TableMapping::of(const ValueRange& tableRange, int n, const ValueRange& dataRange) {
    const double span = tableRange.span() > 0.0 ? tableRange.span() : 1.0;
    return {float(dataRange.span() / span * n), float((dataRange.min - tableRange.min) / span * n) - 0.5f};
}

AxisTexture AxisTexture::of(const Volume& volume, const TableAxis& axis) {
    AxisTexture t;
    if (!axis.derived) {
        const ScalarField& field = volume.field(axis.field);
        t.data = field.normalised16().data();
        t.range = field.range();
        return t;
    }
    const DerivedField& d = *axis.derived;
    t.range = d.range(0);
    if (d.storage() == DerivedField::Storage::UInt16 && d.components() == 1) {
        t.data = d.words();
        return t;
    }
    // Another layout: component 0, quantised over its range.
    t.owned.resize(d.voxelCount());
    const double lo = t.range.min, scale = t.range.span() > 0 ? 65535.0 / t.range.span() : 0.0;
    for (std::size_t i = 0; i < d.voxelCount(); ++i) {
        const double v = d.value(i, 0);
        t.owned[i] = std::isfinite(v) ? std::uint16_t(std::lround(std::clamp((v - lo) * scale, 0.0, 65535.0))) : 0;
    }
    t.data = t.owned.data();
    return t;
}

}  // namespace tfd
