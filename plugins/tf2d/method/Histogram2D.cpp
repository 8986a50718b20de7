#include "Histogram2D.h"

#include "tfd/Occlusion.h"

#include "tfd/Derivatives.h"
#include "tfd/Parallel.h"

#include <algorithm>
#include <cmath>

namespace tfd::tf2d {

namespace {

// Per-voxel values of one attribute in the TF's units, without a call per voxel where it matters.
struct AttributeReader {
    const ScalarField* field = nullptr;
    const DerivedField* derived = nullptr;
    double scale = 1.0;
    double at(std::size_t i) const { return derived ? double(derived->value(i)) * scale : field->value(i); }
};

AttributeReader readerOf(const Attribute& a, const TransferFunction2D& tf, const Volume& volume, const derived::Derivatives& d,
                         const DerivedField* occlusion) {
    AttributeReader r;
    if (a.kind == Attribute::Kind::Occlusion)
        r.derived = occlusion;
    else if (a.kind == Attribute::Kind::Value)
        r.field = &volume.field(tf.field());
    else if (a.kind == Attribute::Kind::Field)
        r.field = &volume.field(std::min(a.field, volume.fieldCount() - 1));
    else {
        r.derived = a.kind == Attribute::Kind::GradientMagnitude ? d.gradient.get() : d.second.get();
        r.scale = TransferFunction2D::unitScale(a, volume);
    }
    return r;
}

// The axis range: a field's own; a derivative's robust one (99.8th percentile of |value| on a
// sample), from 0 for the gradient, symmetric for the second derivative.
ValueRange axisRange(const Attribute& a, const AttributeReader& r, std::size_t voxels) {
    if (a.kind == Attribute::Kind::Occlusion) return {0.0, 1.0};
    if (r.field) {
        ValueRange range = r.field->range();
        if (!(range.span() > 0)) range.max = range.min + 1.0;
        return range;
    }
    std::vector<double> sample;
    const std::size_t step = std::max<std::size_t>(1, voxels / 200000) | 1;
    for (std::size_t i = 0; i < voxels; i += step) sample.push_back(std::abs(r.at(i)));
    const std::size_t k = std::min(sample.size() - 1, std::size_t(double(sample.size()) * 0.998));
    std::nth_element(sample.begin(), sample.begin() + std::ptrdiff_t(k), sample.end());
    const double m = std::max(sample[k], 1e-9);
    return a.kind == Attribute::Kind::GradientMagnitude ? ValueRange{0.0, m} : ValueRange{-m, m};
}

// The bin of each voxel along one axis, a block of voxels at a time: the field at its own type
// (no per-voxel type switch), 16-bit derived words through a table of 65536 bins. -1: no bin
// (not finite).
class AxisBinner {
public:
    AxisBinner(const AttributeReader& r, const ValueRange& range, int bins)
        : m_reader(r), m_min(range.min), m_scale(bins / range.span()), m_bins(bins) {
        if (r.derived && r.derived->storage() == DerivedField::Storage::UInt16) {
            m_lut.resize(65536);
            const ValueRange& q = r.derived->range(0);
            for (int w = 0; w < 65536; ++w) m_lut[std::size_t(w)] = bin((q.min + double(w) * (q.span() / 65535.0)) * r.scale);
        }
    }

    void fill(std::size_t begin, std::size_t end, int* out) const {
        if (!m_lut.empty()) {
            const std::uint16_t* w = m_reader.derived->words();
            for (std::size_t i = begin; i < end; ++i) *out++ = m_lut[w[i]];
        } else if (m_reader.derived) {
            for (std::size_t i = begin; i < end; ++i) *out++ = bin(m_reader.at(i));
        } else {
            visitTyped(*m_reader.field, [&](const auto* p) {
                for (std::size_t i = begin; i < end; ++i) *out++ = bin(double(p[i]));
            });
        }
    }

private:
    int bin(double v) const { return std::isfinite(v) ? std::clamp(int((v - m_min) * m_scale), 0, m_bins - 1) : -1; }

    AttributeReader m_reader;
    double m_min, m_scale;
    int m_bins;
    std::vector<int> m_lut;
};

}  // namespace

Histogram2D Histogram2D::compute(const std::shared_ptr<const Volume>& volume, DerivedData* store, const TransferFunction2D& tf, int width, int height,
                                 const JobControl* control) {
    Histogram2D h;
    h.width = std::max(2, width);
    h.height = std::max(2, height);
    h.xAttribute = tf.x();
    h.yAttribute = tf.y();
    const bool second = tf.x().kind == Attribute::Kind::SecondDerivative || tf.y().kind == Attribute::Kind::SecondDerivative;
    auto derivative = [](const Attribute& a) { return a.kind == Attribute::Kind::GradientMagnitude || a.kind == Attribute::Kind::SecondDerivative; };
    const bool anyDerivative = derivative(tf.x()) || derivative(tf.y());
    const derived::Derivatives d = anyDerivative ? derived::derivatives(store, volume, tf.field(), tf.kernel(), second, control)
                                                 : derived::Derivatives{};
    const Attribute* occluded = tf.x().kind == Attribute::Kind::Occlusion ? &tf.x() : tf.y().kind == Attribute::Kind::Occlusion ? &tf.y() : nullptr;
    const std::shared_ptr<const DerivedField> occlusion = occluded ? occlusionOf(*occluded, tf.field(), store, volume, control) : nullptr;
    const std::size_t n = volume->voxelCount();
    const AttributeReader rx = readerOf(tf.x(), tf, *volume, d, occlusion.get()), ry = readerOf(tf.y(), tf, *volume, d, occlusion.get());
    h.x = axisRange(tf.x(), rx, n);
    h.y = axisRange(tf.y(), ry, n);
    const AxisBinner binX(rx, h.x, h.width), binY(ry, h.y, h.height);
    const int threads = detail::threadCount();
    std::vector<std::vector<std::uint32_t>> partial(std::size_t(threads),
                                                    std::vector<std::uint32_t>(std::size_t(h.width) * std::size_t(h.height), 0));
    detail::parallelFor(threads, threads, [&](int t0, int t1) {
        constexpr std::size_t kBlock = 16384;
        std::vector<int> bx(kBlock), by(kBlock);
        for (int t = t0; t < t1; ++t) {
            auto& mine = partial[std::size_t(t)];
            const std::size_t begin = n * std::size_t(t) / std::size_t(threads), end = n * std::size_t(t + 1) / std::size_t(threads);
            for (std::size_t b = begin; b < end; b += kBlock) {
                if (control && control->isCancelled()) return;
                const std::size_t e = std::min(end, b + kBlock);
                binX.fill(b, e, bx.data());
                binY.fill(b, e, by.data());
                for (std::size_t k = 0; k < e - b; ++k)
                    if ((bx[k] | by[k]) >= 0) ++mine[std::size_t(by[k]) * std::size_t(h.width) + std::size_t(bx[k])];
            }
        }
    });
    if (control) control->throwIfCancelled();
    h.counts = std::move(partial[0]);
    for (int t = 1; t < threads; ++t)
        for (std::size_t i = 0; i < h.counts.size(); ++i) h.counts[i] += partial[std::size_t(t)][i];
    h.maxCount = h.counts.empty() ? 0 : *std::max_element(h.counts.begin(), h.counts.end());
    return h;
}

int Histogram2D::binX(double v) const { return std::clamp(int(std::floor((v - x.min) / x.span() * width)), 0, width - 1); }
int Histogram2D::binY(double v) const { return std::clamp(int(std::floor((v - y.min) / y.span() * height)), 0, height - 1); }

QImage Histogram2D::image() const {
    QImage img(width, height, QImage::Format_Grayscale8);
    const double top = std::log1p(double(std::max<std::uint32_t>(1, maxCount)));
    for (int j = 0; j < height; ++j) {
        uchar* line = img.scanLine(height - 1 - j);
        for (int i = 0; i < width; ++i) line[i] = uchar(std::lround(255.0 * std::log1p(double(count(i, j))) / top));
    }
    return img;
}

}  // namespace tfd::tf2d
