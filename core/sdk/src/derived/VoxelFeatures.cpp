#include "tfd/VoxelFeatures.h"

#include "tfd/Derivatives.h"
#include "tfd/Occlusion.h"

#include "tfd/Parallel.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <optional>
#include <random>

namespace tfd::features {

namespace {

struct AttributeNames {
    Attribute attribute;
    const char* name;
};
constexpr AttributeNames kNames[] = {
    {Attribute::Scalar, "scalar"},      {Attribute::Gradient, "gradient"},   {Attribute::SecondDerivative, "d2"}, {Attribute::LocalMean, "mean"},
    {Attribute::LocalStdDev, "stddev"}, {Attribute::LocalSkewness, "skew"},  {Attribute::PositionX, "x"},         {Attribute::PositionY, "y"},
    {Attribute::PositionZ, "z"},        {Attribute::Occlusion, "occlusion"},
};

// Planes [z0, z1) of the primary field as floats in [0, 1].
std::vector<float> normalisedPrimary(const Volume& volume, int z0, int z1) {
    const auto& n16 = volume.primary().normalised16();
    const auto& d = volume.dimensions();
    const std::size_t plane = std::size_t(d[0]) * std::size_t(d[1]), begin = std::size_t(z0) * plane;
    std::vector<float> f(std::size_t(z1 - z0) * plane);
    for (std::size_t i = 0; i < f.size(); ++i) f[i] = float(n16[begin + i]) * (1.f / 65535.f);
    return f;
}

// Box means along the rows of a block: `rows` rows of `width` contiguous floats, row i replaced by
// the mean of rows i - r .. i + r (the first and last rows replicated beyond the ends). Running
// sums in double over a copy of the block, a row at a time, so every access is contiguous.
void boxRows(float* block, int rows, int width, int r, std::vector<float>& copy, std::vector<double>& sum) {
    const std::size_t w = std::size_t(width);
    copy.assign(block, block + std::size_t(rows) * w);
    sum.assign(w, 0.0);
    auto row = [&](int i) { return copy.data() + std::size_t(std::clamp(i, 0, rows - 1)) * w; };
    for (int i = -r; i <= r; ++i) {
        const float* src = row(i);
        for (std::size_t x = 0; x < w; ++x) sum[x] += src[x];
    }
    const double inv = 1.0 / double(2 * r + 1);
    for (int i = 0; i < rows; ++i) {
        float* out = block + std::size_t(i) * w;
        for (std::size_t x = 0; x < w; ++x) out[x] = float(sum[x] * inv);
        const float *in = row(i + r + 1), *gone = row(i - r);
        for (std::size_t x = 0; x < w; ++x) sum[x] += double(in[x]) - double(gone[x]);
    }
}

// In-place box mean over (2r+1) voxels along each axis, borders replicated: three separable
// passes. Along x, line by line; along y and z, whole rows at a time (a plane's rows; a column of
// planes' rows gathered for one y), which keeps a 512^2 x 136 scan's passes memory-bound instead of
// a cache miss per voxel.
void boxMean(std::vector<float>& data, const Volume::Dimensions& d, int r) {
    const int nx = d[0], ny = d[1], nz = d[2];
    const std::size_t sx = std::size_t(nx), sxy = sx * std::size_t(ny);
    const int threads = detail::threadCount();
    // x: each line is a block of nx rows one float wide would be wasteful; lines directly.
    detail::parallelFor(ny * nz, threads, [&](int begin, int end) {
        std::vector<double> line(sx);
        for (int l = begin; l < end; ++l) {
            float* p = data.data() + std::size_t(l) * sx;
            for (int i = 0; i < nx; ++i) line[std::size_t(i)] = p[i];
            auto at = [&](int i) { return line[std::size_t(std::clamp(i, 0, nx - 1))]; };
            double sum = 0.0;
            for (int i = -r; i <= r; ++i) sum += at(i);
            const double inv = 1.0 / double(2 * r + 1);
            for (int i = 0; i < nx; ++i) {
                p[i] = float(sum * inv);
                sum += at(i + r + 1) - at(i - r);
            }
        }
    });
    // y: the rows of each plane.
    detail::parallelFor(nz, threads, [&](int begin, int end) {
        std::vector<float> copy;
        std::vector<double> sum;
        for (int z = begin; z < end; ++z) boxRows(data.data() + std::size_t(z) * sxy, ny, nx, r, copy, sum);
    });
    // z: for each y, its row in every plane, gathered into a block of nz rows and put back.
    detail::parallelFor(ny, threads, [&](int begin, int end) {
        std::vector<float> block(std::size_t(nz) * sx), copy;
        std::vector<double> sum;
        for (int y = begin; y < end; ++y) {
            for (int z = 0; z < nz; ++z) {
                const float* src = data.data() + std::size_t(z) * sxy + std::size_t(y) * sx;
                std::copy(src, src + sx, block.data() + std::size_t(z) * sx);
            }
            boxRows(block.data(), nz, nx, r, copy, sum);
            for (int z = 0; z < nz; ++z) {
                const float* src = block.data() + std::size_t(z) * sx;
                std::copy(src, src + sx, data.data() + std::size_t(z) * sxy + std::size_t(y) * sx);
            }
        }
    });
}

// One attribute's raw value at a voxel. Read on the fly where the volume or a derived field holds
// it (scalar, derivatives, positions, fields), so a clinical scan's signatures cost their own
// 16-bit words and no float copy per attribute (issue 24: 22 bytes a voxel for scalar, g and h).
using AttributeReader = std::function<float(std::size_t)>;

// Gradient magnitude or second derivative along the gradient of the normalised primary field:
// the shared derived fields (central differences per finest voxel, no smoothing) over the data
// range, so they measure the same slopes as the normalised scalar.
// `both`: the second derivative is wanted too, so the first request computes both in one pass.
AttributeReader derivative(const std::shared_ptr<const Volume>& volume, DerivedData* store, bool second, bool both, const JobControl* control) {
    const derived::Derivatives d = derived::derivatives(store, volume, 0, 0.0, second || both, control);
    std::shared_ptr<const DerivedField> f = second ? d.second : d.gradient;
    const double span = volume->primary().range().span();
    const float scale = float(span > 0 ? 1.0 / span : 1.0);
    return [f = std::move(f), scale](std::size_t i) { return f->value(i) * scale; };
}

// Local mean, standard deviation or cube root of the third central moment over the box. The box
// mean of one radius serves every statistic of that radius (a mean and a spread at the same
// radius cost three box passes, not four).
class LocalStatistics {
public:
    LocalStatistics(const std::vector<float>& f, const Volume::Dimensions& dims) : m_f(f), m_dims(dims) {}

    std::vector<float> statistic(int radius, Attribute which) {
        const std::vector<float>& m1 = mean(radius);
        if (which == Attribute::LocalMean) return m1;
        const std::size_t n = m_f.size();
        std::vector<float> m2(n);
        for (std::size_t i = 0; i < n; ++i) m2[i] = m_f[i] * m_f[i];
        boxMean(m2, m_dims, radius);
        if (which == Attribute::LocalStdDev) {
            for (std::size_t i = 0; i < n; ++i) m2[i] = std::sqrt(std::max(0.f, m2[i] - m1[i] * m1[i]));
            return m2;
        }
        std::vector<float> m3(n);
        for (std::size_t i = 0; i < n; ++i) m3[i] = m_f[i] * m_f[i] * m_f[i];
        boxMean(m3, m_dims, radius);
        for (std::size_t i = 0; i < n; ++i) {
            const double m = m1[i];
            const double mu3 = double(m3[i]) - 3.0 * m * double(m2[i]) + 2.0 * m * m * m;
            m3[i] = float(std::cbrt(mu3));
        }
        return m3;
    }

private:
    const std::vector<float>& mean(int radius) {
        auto it = m_means.find(radius);
        if (it != m_means.end()) return it->second;
        std::vector<float> m1 = m_f;
        boxMean(m1, m_dims, radius);
        return m_means.emplace(radius, std::move(m1)).first->second;
    }
    const std::vector<float>& m_f;
    Volume::Dimensions m_dims;
    std::map<int, std::vector<float>> m_means;
};

AttributeReader positions(const Volume& volume, int axis) {
    const auto& d = volume.dimensions();
    const float scale = d[axis] > 1 ? 1.f / float(d[axis] - 1) : 0.f;
    const std::size_t nx = std::size_t(d[0]), nxy = nx * std::size_t(d[1]);
    return [axis, scale, nx, nxy](std::size_t i) {
        const std::size_t c = axis == 0 ? i % nx : axis == 1 ? (i / nx) % (nxy / nx) : i / nxy;
        return float(c) * scale;
    };
}

AttributeReader fieldValues(const Volume& volume, int field) {
    if (field < 0 || field >= volume.fieldCount())
        throw VolumeError(QCoreApplication::translate("tfd::features", "The volume has no field %1 (it has %2).")
                              .arg(field)
                              .arg(volume.fieldCount())
                              .toStdString());
    AttributeReader at;
    visitTyped(volume.field(field), [&](const auto* p) { at = [p](std::size_t i) { return float(p[i]); }; });
    return at;
}

// The normalisation range is measured on the voxels 0, stride, 2 stride, ...: about 400,000 of them.
std::size_t sampleStride(std::size_t count) { return std::max<std::size_t>(1, count / 400000); }

ValueRange rangeOfSample(std::vector<float> sample, double clipPercentile);

// The normalisation range: exact min/max of finite values, or percentiles of a strided sample.
ValueRange measureRange(const AttributeReader& v, std::size_t count, double clipPercentile) {
    std::vector<float> sample;
    const std::size_t stride = sampleStride(count);
    sample.reserve(count / stride + 1);
    for (std::size_t i = 0; i < count; i += stride)
        if (const float x = v(i); std::isfinite(x)) sample.push_back(x);
    return rangeOfSample(std::move(sample), clipPercentile);
}

ValueRange rangeOfSample(std::vector<float> sample, double clipPercentile) {
    if (sample.empty()) return {0.0, 1.0};
    ValueRange r;
    if (clipPercentile <= 0.0) {
        const auto [lo, hi] = std::minmax_element(sample.begin(), sample.end());
        r = {double(*lo), double(*hi)};
    } else {
        const std::size_t k = std::size_t(double(sample.size() - 1) * clipPercentile / 100.0);
        std::nth_element(sample.begin(), sample.begin() + std::ptrdiff_t(k), sample.end());
        const double lo = sample[k];
        std::nth_element(sample.begin(), sample.begin() + std::ptrdiff_t(sample.size() - 1 - k), sample.end());
        r = {lo, double(sample[sample.size() - 1 - k])};
    }
    if (!(r.span() > 0.0)) r.max = r.min + 1.0;
    return r;
}

// A local statistic's value at one voxel, summed over its box directly (borders replicated, as
// boxMean's): how the normalisation range of a spread or a skewness is measured on the strided
// sample without the statistic of the whole volume.
float boxStatisticAt(const Volume& volume, std::size_t index, int r, Attribute which) {
    const auto& d = volume.dimensions();
    const std::uint16_t* n16 = volume.primary().normalised16().data();
    const std::size_t sx = std::size_t(d[0]), sxy = sx * std::size_t(d[1]);
    const int x = int(index % sx), y = int((index / sx) % std::size_t(d[1])), z = int(index / sxy);
    double s1 = 0.0, s2 = 0.0, s3 = 0.0;
    for (int dz = -r; dz <= r; ++dz) {
        const std::size_t pz = std::size_t(std::clamp(z + dz, 0, d[2] - 1)) * sxy;
        for (int dy = -r; dy <= r; ++dy) {
            const std::uint16_t* row = n16 + pz + std::size_t(std::clamp(y + dy, 0, d[1] - 1)) * sx;
            for (int dx = -r; dx <= r; ++dx) {
                const float f = float(row[std::clamp(x + dx, 0, d[0] - 1)]) * (1.f / 65535.f);
                s1 += f;
                s2 += double(f * f);
                s3 += double(f * f * f);
            }
        }
    }
    const double n = double(2 * r + 1) * double(2 * r + 1) * double(2 * r + 1);
    const double m1 = s1 / n, m2 = s2 / n, m3 = s3 / n;
    if (which == Attribute::LocalStdDev) return float(std::sqrt(std::max(0.0, m2 - m1 * m1)));
    if (which == Attribute::LocalSkewness) return float(std::cbrt(m3 - 3.0 * m1 * m2 + 2.0 * m1 * m1 * m1));
    return float(m1);
}

ValueRange measureLocalRange(const Volume& volume, int r, Attribute which, double clipPercentile) {
    const std::size_t count = volume.voxelCount(), stride = sampleStride(count);
    std::vector<float> sample((count + stride - 1) / stride);
    detail::parallelFor(64, detail::threadCount(), [&](int c0, int c1) {
        const std::size_t begin = sample.size() * std::size_t(c0) / 64, end = sample.size() * std::size_t(c1) / 64;
        for (std::size_t k = begin; k < end; ++k) sample[k] = boxStatisticAt(volume, k * stride, r, which);
    });
    sample.erase(std::remove_if(sample.begin(), sample.end(), [](float x) { return !std::isfinite(x); }), sample.end());
    return rangeOfSample(std::move(sample), clipPercentile);
}

bool isLocalStatistic(Attribute a) { return a == Attribute::LocalMean || a == Attribute::LocalStdDev || a == Attribute::LocalSkewness; }

bool isDerived(Attribute a) {
    return a == Attribute::Gradient || a == Attribute::SecondDerivative || a == Attribute::LocalStdDev || a == Attribute::LocalSkewness;
}

}  // namespace

QString attributeName(const AttributeSpec& spec) {
    if (spec.attribute == Attribute::Field) return QStringLiteral("field:%1").arg(spec.field);
    for (const auto& n : kNames)
        if (n.attribute == spec.attribute) {
            const QString name = QString::fromLatin1(n.name);
            return isLocalStatistic(spec.attribute) && spec.radius > 0 ? name + QStringLiteral(":%1").arg(spec.radius) : name;
        }
    return {};
}

std::optional<AttributeSpec> parseAttribute(const QString& name) {
    const QString s = name.trimmed().toLower();
    if (s.startsWith(QLatin1String("field:"))) {
        bool ok = false;
        const int k = s.mid(6).toInt(&ok);
        if (!ok || k < 0) return std::nullopt;
        return AttributeSpec{Attribute::Field, k, 1.0};
    }
    for (const auto& n : kNames) {
        if (s == QLatin1String(n.name)) return AttributeSpec{n.attribute, 0, 1.0};
        if (isLocalStatistic(n.attribute) && s.startsWith(QLatin1String(n.name) + QLatin1Char(':'))) {
            bool ok = false;
            const int r = s.mid(int(std::strlen(n.name)) + 1).toInt(&ok);
            if (!ok || r < 1 || r > 16) return std::nullopt;
            return AttributeSpec{n.attribute, 0, 1.0, r};
        }
    }
    return std::nullopt;
}

QJsonObject FeatureParameters::toJson() const {
    QJsonArray attrs;
    for (const auto& a : attributes) attrs.append(QJsonObject{{"name", attributeName(a)}, {"weight", a.weight}});
    return {{"attributes", attrs},
            {"neighbourhoodRadius", neighbourhoodRadius},
            {"removeBackground", removeBackground},
            {"backgroundThreshold", backgroundThreshold},
            {"clipPercentile", clipPercentile}};
}

std::optional<FeatureParameters> FeatureParameters::fromJson(const QJsonObject& json, QString* error) {
    FeatureParameters p;
    p.attributes.clear();
    for (const auto& v : json.value("attributes").toArray()) {
        const auto spec = parseAttribute(v.toObject().value("name").toString());
        if (!spec) {
            if (error)
                *error =
                    QCoreApplication::translate("tfd::features", "Unknown signature attribute \"%1\".").arg(v.toObject().value("name").toString());
            return std::nullopt;
        }
        AttributeSpec s = *spec;
        s.weight = v.toObject().value("weight").toDouble(1.0);
        p.attributes.push_back(s);
    }
    if (p.attributes.empty()) {
        if (error) *error = QCoreApplication::translate("tfd::features", "The signature has no attributes.");
        return std::nullopt;
    }
    p.neighbourhoodRadius = std::clamp(json.value("neighbourhoodRadius").toInt(1), 1, 8);
    p.removeBackground = json.value("removeBackground").toBool(false);
    p.backgroundThreshold = json.value("backgroundThreshold").toDouble(0.05);
    p.clipPercentile = std::clamp(json.value("clipPercentile").toDouble(0.1), 0.0, 10.0);
    return p;
}

std::vector<std::uint8_t> growBackground(const Volume& volume, double threshold) {
    const auto& n16 = volume.primary().normalised16();
    const auto& d = volume.dimensions();
    const std::uint16_t limit = std::uint16_t(std::clamp(threshold, 0.0, 1.0) * 65535.0);
    std::vector<std::uint8_t> mask(n16.size(), 0);
    std::vector<std::size_t> queue;
    auto seed = [&](int x, int y, int z) {
        const std::size_t i = volume.index(x, y, z);
        if (!mask[i] && n16[i] <= limit) {
            mask[i] = 1;
            queue.push_back(i);
        }
    };
    for (int z = 0; z < d[2]; ++z)
        for (int y = 0; y < d[1]; ++y)
            for (int x = 0; x < d[0]; ++x)
                if (x == 0 || y == 0 || z == 0 || x == d[0] - 1 || y == d[1] - 1 || z == d[2] - 1) seed(x, y, z);
    // Breadth-first growth through 6-connected voxels under the threshold.
    const std::size_t sx = 1, sy = std::size_t(d[0]), sz = std::size_t(d[0]) * std::size_t(d[1]);
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const std::size_t i = queue[head];
        const int x = int(i % sy), y = int((i / sy) % std::size_t(d[1])), z = int(i / sz);
        auto visit = [&](std::size_t j) {
            if (!mask[j] && n16[j] <= limit) {
                mask[j] = 1;
                queue.push_back(j);
            }
        };
        if (x > 0) visit(i - sx);
        if (x < d[0] - 1) visit(i + sx);
        if (y > 0) visit(i - sy);
        if (y < d[1] - 1) visit(i + sy);
        if (z > 0) visit(i - sz);
        if (z < d[2] - 1) visit(i + sz);
    }
    return mask;
}

FeatureSet FeatureSet::compute(const Volume& volume, const FeatureParameters& params, const std::vector<ValueRange>& ranges,
                               const JobControl* control) {
    // Not owned: nothing outlives this call, and without a store nothing is kept.
    const std::shared_ptr<const Volume> unowned(&volume, [](const Volume*) {});
    return compute(unowned, nullptr, params, ranges, control);
}

FeatureSet FeatureSet::compute(const std::shared_ptr<const Volume>& shared, DerivedData* store, const FeatureParameters& params,
                               const std::vector<ValueRange>& ranges, const JobControl* control) {
    const Volume& volume = *shared;
    if (params.attributes.empty()) throw VolumeError(QCoreApplication::translate("tfd::features", "The signature has no attributes.").toStdString());
    if (!ranges.empty() && ranges.size() != params.attributes.size())
        throw VolumeError(QCoreApplication::translate("tfd::features", "The saved map has %1 normalisation ranges for %2 attributes.")
                              .arg(ranges.size())
                              .arg(params.attributes.size())
                              .toStdString());
    FeatureSet s;
    s.m_n = int(params.attributes.size());
    s.m_voxels = volume.voxelCount();
    s.m_dims = volume.dimensions();
    s.m_params = params;
    s.m_values.resize(s.m_voxels * std::size_t(s.m_n));
    s.m_ranges.resize(std::size_t(s.m_n));
    const bool wantsSecond = std::any_of(params.attributes.begin(), params.attributes.end(),
                                         [](const AttributeSpec& a) { return a.attribute == Attribute::SecondDerivative; });
    auto* progress = const_cast<JobControl*>(control);
    const double steps = double(s.m_n + (params.removeBackground ? 1 : 0));
    int done = 0;
    // One attribute's values into its 16-bit words, voxels [begin, end) of the volume read at
    // [begin, end) - `offset` from `raw`.
    auto quantise = [&](int a, const AttributeReader& raw, std::size_t begin, std::size_t end, std::size_t offset) {
        const ValueRange& r = s.m_ranges[std::size_t(a)];
        const float lo = float(r.min), scale = float(65535.0 / r.span());
        const std::size_t n = std::size_t(s.m_n), count = end - begin;
        std::uint16_t* out = s.m_values.data();
        // In 64 parts over the cores: the readers are plain loads, so this pass is memory-bound.
        detail::parallelFor(64, detail::threadCount(), [&](int c0, int c1) {
            const std::size_t b = begin + count * std::size_t(c0) / 64, e = begin + count * std::size_t(c1) / 64;
            for (std::size_t i = b; i < e; ++i) {
                const float x = raw(i - offset);
                const float v = std::isfinite(x) ? (x - lo) * scale : 0.f;
                out[i * n + std::size_t(a)] = std::uint16_t(std::lround(std::clamp(v, 0.f, 65535.f)));
            }
        });
    };
    auto radiusOf = [&](const AttributeSpec& spec) { return spec.radius > 0 ? spec.radius : std::max(1, params.neighbourhoodRadius); };
    std::vector<int> local;  // the local statistics' attributes, computed together below
    for (int a = 0; a < s.m_n; ++a) {
        if (control) control->throwIfCancelled();
        const AttributeSpec& spec = params.attributes[std::size_t(a)];
        if (isLocalStatistic(spec.attribute)) {
            local.push_back(a);
            continue;
        }
        AttributeReader raw;
        switch (spec.attribute) {
            case Attribute::Scalar: {
                const std::uint16_t* n16 = volume.primary().normalised16().data();
                raw = [n16](std::size_t i) { return float(n16[i]) * (1.f / 65535.f); };
                break;
            }
            case Attribute::Gradient: raw = derivative(shared, store, false, wantsSecond, control); break;
            case Attribute::SecondDerivative: raw = derivative(shared, store, true, wantsSecond, control); break;
            case Attribute::PositionX: raw = positions(volume, 0); break;
            case Attribute::PositionY: raw = positions(volume, 1); break;
            case Attribute::PositionZ: raw = positions(volume, 2); break;
            case Attribute::Field: raw = fieldValues(volume, spec.field); break;
            case Attribute::Occlusion: {
                // Read where it lives (no float copy); computed and kept in the store when absent.
                std::shared_ptr<const DerivedField> f = derived::anyOcclusion(store, shared, 0, progress);
                raw = [f = std::move(f)](std::size_t i) { return f->value(i); };
                break;
            }
            default: break;
        }
        ValueRange r;
        if (!ranges.empty())
            r = ranges[std::size_t(a)];
        else if (spec.attribute == Attribute::Scalar || spec.attribute >= Attribute::PositionX)
            r = spec.attribute == Attribute::Field ? measureRange(raw, s.m_voxels, 0.0) : ValueRange{0.0, 1.0};
        else
            r = measureRange(raw, s.m_voxels, isDerived(spec.attribute) ? params.clipPercentile : 0.0);
        if (!(r.span() > 0.0)) r.max = r.min + 1.0;
        s.m_ranges[std::size_t(a)] = r;
        quantise(a, raw, 0, s.m_voxels, 0);
        if (progress) progress->setProgress(double(++done) / steps);
    }
    if (!local.empty()) {
        // The local statistics a slab of planes at a time, each slab with `reach` planes more on
        // either side, so its boxes see what they would over the whole volume: the float copy of
        // the primary field and the box means are a slab's, not the volume's (on a 1,500-slice
        // CT, 16 bytes a voxel less: 6 GB). Their normalisation ranges come first, from the strided
        // sample's boxes summed directly.
        int reach = 0;
        for (int a : local) {
            const AttributeSpec& spec = params.attributes[std::size_t(a)];
            reach = std::max(reach, radiusOf(spec));
            ValueRange r = !ranges.empty() ? ranges[std::size_t(a)]
                           : spec.attribute == Attribute::LocalMean
                               ? ValueRange{0.0, 1.0}
                               : measureLocalRange(volume, radiusOf(spec), spec.attribute, params.clipPercentile);
            if (!(r.span() > 0.0)) r.max = r.min + 1.0;
            s.m_ranges[std::size_t(a)] = r;
        }
        const auto& d = volume.dimensions();
        const std::size_t plane = std::size_t(d[0]) * std::size_t(d[1]);
        // About 16 M voxels a slab (a 256^3 volume in one; 64 planes of 512 x 512), each of its few
        // float buffers 64 MB.
        // (At least the boxes' own reach, at most the volume: a volume thinner than a box is one slab.)
        const int planes = int(
            std::min<std::size_t>(std::size_t(std::max(d[2], 1)),
                                  std::max<std::size_t>((std::size_t(1) << 24) / std::max<std::size_t>(plane, 1), std::size_t(2 * reach + 1))));
        for (int z0 = 0; z0 < d[2]; z0 += planes) {
            if (control) control->throwIfCancelled();
            const int z1 = std::min(d[2], z0 + planes), b0 = std::max(0, z0 - reach), b1 = std::min(d[2], z1 + reach);
            const std::vector<float> primary = normalisedPrimary(volume, b0, b1);
            LocalStatistics statistics(primary, Volume::Dimensions{d[0], d[1], b1 - b0});
            for (int a : local) {
                const AttributeSpec& spec = params.attributes[std::size_t(a)];
                const std::vector<float> statistic = statistics.statistic(radiusOf(spec), spec.attribute);
                quantise(
                    a, [v = statistic.data()](std::size_t i) { return v[i]; }, std::size_t(z0) * plane, std::size_t(z1) * plane,
                    std::size_t(b0) * plane);
            }
            if (progress) progress->setProgress((double(done) + double(local.size()) * double(z1) / double(d[2])) / steps);
        }
    }
    if (params.removeBackground) {
        s.m_background = growBackground(volume, params.backgroundThreshold);
        s.m_backgroundCount = std::size_t(std::count(s.m_background.begin(), s.m_background.end(), std::uint8_t(1)));
        if (progress) progress->setProgress(1.0);
    }
    return s;
}

std::vector<ValueRange> restateRanges(const FeatureParameters& params, const std::vector<ValueRange>& ranges, const ValueRange& measuredOn,
                                      const Volume& volume) {
    const ValueRange now = volume.primary().range();
    if (now == measuredOn || !(now.span() > 0.0) || !(measuredOn.span() > 0.0)) return ranges;
    const double scale = measuredOn.span() / now.span();
    std::vector<ValueRange> out = ranges;
    for (std::size_t i = 0; i < out.size() && i < params.attributes.size(); ++i) {
        ValueRange& r = out[i];
        switch (params.attributes[i].attribute) {
            case Attribute::Scalar:
            case Attribute::LocalMean:  // positions on the value axis: through data units
                r = {(measuredOn.min + r.min * measuredOn.span() - now.min) / now.span(),
                     (measuredOn.min + r.max * measuredOn.span() - now.min) / now.span()};
                break;
            case Attribute::Gradient:
            case Attribute::SecondDerivative:
            case Attribute::LocalStdDev:
            case Attribute::LocalSkewness:  // per unit of the value range: rescaled
                r = {r.min * scale, r.max * scale};
                break;
            default: break;  // positions, other fields (data units) and occlusion (an occupancy) as they are
        }
    }
    return out;
}

std::vector<float> FeatureSet::weights() const {
    std::vector<float> w;
    for (const auto& a : m_params.attributes) w.push_back(float(std::max(0.0, a.weight)));
    return w;
}

std::vector<float> FeatureSet::sampleCases(std::size_t maxCases, std::uint64_t seed) const {
    const std::size_t n = std::size_t(m_n);
    const std::size_t foreground = m_voxels - m_backgroundCount;
    std::vector<float> cases;
    if (foreground == 0) return cases;
    auto push = [&](std::size_t i) {
        for (std::size_t a = 0; a < n; ++a) cases.push_back(float(m_values[i * n + a]) * (1.f / 65535.f));
    };
    if (foreground <= maxCases) {
        // Every foreground voxel, in a seeded random order.
        std::vector<std::size_t> order;
        order.reserve(foreground);
        for (std::size_t i = 0; i < m_voxels; ++i)
            if (!isBackground(i)) order.push_back(i);
        std::mt19937_64 rng(seed);
        std::shuffle(order.begin(), order.end(), rng);
        cases.reserve(order.size() * n);
        for (std::size_t i : order) push(i);
        return cases;
    }
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<std::size_t> pick(0, m_voxels - 1);
    cases.reserve(maxCases * n);
    while (cases.size() < maxCases * n) {
        const std::size_t i = pick(rng);
        if (!isBackground(i)) push(i);
    }
    return cases;
}

}  // namespace tfd::features
