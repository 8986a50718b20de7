#include "PaintClassifier.h"

#include "tfd/Occlusion.h"
#include "tfd/Parallel.h"
#include "tfd/Translate.h"

#include <Eigen/Dense>

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <iterator>
#include <random>

namespace tfd::paint {

namespace {

// lupdate files these under the enclosing namespace or class of each call.
QString tr(const char* text) { return translateFirst({"tfd::paint", "tfd::paint::ClassifierModel"}, text); }

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// The keep voxels' spread is at least this (in [0, 1] units: 0.1 % of the range), so a stroke on
// a perfectly flat region does not make the relative input a step.
constexpr float kMinSpread = 1e-3f;

// A feature set as an item of the derived data.
struct FeatureItem final : DerivedItem {
    features::FeatureSet set;
    std::size_t byteSize() const override { return set.voxelCount() * std::size_t(set.dimension()) * sizeof(std::uint16_t); }
};

QString hashOf(const QJsonObject& json) {
    return QString::fromLatin1(
        QCryptographicHash::hash(QJsonDocument(json).toJson(QJsonDocument::Compact), QCryptographicHash::Sha1).toHex().left(12));
}

QJsonArray rangesToJson(const std::vector<ValueRange>& ranges) {
    QJsonArray a;
    for (const ValueRange& r : ranges) a.append(QJsonArray{r.min, r.max});
    return a;
}

template <class T>
QJsonArray numbers(const std::vector<T>& v) {
    QJsonArray a;
    for (const T& x : v) a.append(double(x));
    return a;
}

template <class T>
std::vector<T> numbersOf(const QJsonValue& v) {
    std::vector<T> out;
    for (const auto& x : v.toArray()) out.push_back(T(x.toDouble()));
    return out;
}

// The two inputs of one feature's word: its value in [0, 1], and relative to the kept voxels.
void inputsOf(std::uint16_t word, float mean, float spread, float& linear, float& relative) {
    linear = float(word) * (1.f / 65535.f);
    relative = std::tanh((linear - mean) / (2.f * spread));
}

// Per-feature tables of both inputs over every word, for classifying millions of voxels.
std::vector<std::vector<std::array<float, 2>>> inputTables(const ClassifierModel& model) {
    std::vector<std::vector<std::array<float, 2>>> tables(std::size_t(model.featureCount()), std::vector<std::array<float, 2>>(65536));
    for (std::size_t f = 0; f < tables.size(); ++f)
        for (int w = 0; w < 65536; ++w) {
            auto& t = tables[f][std::size_t(w)];
            inputsOf(std::uint16_t(w), model.keepMean[f], model.keepSpread[f], t[0], t[1]);
        }
    return tables;
}

std::vector<std::size_t> drawn(const std::vector<std::size_t>& voxels, int most, std::mt19937_64& rng) {
    std::vector<std::size_t> out;
    std::sample(voxels.begin(), voxels.end(), std::back_inserter(out), std::size_t(std::max(1, most)), rng);
    return out;
}

}  // namespace

QJsonObject ClassifierModel::toJson() const {
    return {{"features", features.toJson()},
            {"primaryRange", QJsonArray{primaryRange.min, primaryRange.max}},
            {"ranges", rangesToJson(ranges)},
            {"keepMean", numbers(keepMean)},
            {"keepSpread", numbers(keepSpread)},
            {"hidden", kHidden},
            {"w1", numbers(w1)},
            {"b1", numbers(b1)},
            {"w2", numbers(w2)},
            {"b2", double(b2)}};
}

std::optional<ClassifierModel> ClassifierModel::fromJson(const QJsonObject& json, QString* error) {
    ClassifierModel m;
    const auto params = features::FeatureParameters::fromJson(json.value("features").toObject(), error);
    if (!params) return std::nullopt;
    m.features = *params;
    const QJsonArray pr = json.value("primaryRange").toArray();
    m.primaryRange = {pr.at(0).toDouble(0.0), pr.at(1).toDouble(1.0)};
    for (const auto& r : json.value("ranges").toArray()) m.ranges.push_back({r.toArray().at(0).toDouble(), r.toArray().at(1).toDouble()});
    m.keepMean = numbersOf<float>(json.value("keepMean"));
    m.keepSpread = numbersOf<float>(json.value("keepSpread"));
    m.w1 = numbersOf<float>(json.value("w1"));
    m.b1 = numbersOf<float>(json.value("b1"));
    m.w2 = numbersOf<float>(json.value("w2"));
    m.b2 = float(json.value("b2").toDouble());
    const std::size_t f = std::size_t(m.featureCount()), h = std::size_t(kHidden);
    const bool spreads = std::all_of(m.keepSpread.begin(), m.keepSpread.end(), [](float s) { return s >= kMinSpread; });
    if (json.value("hidden").toInt() != kHidden || m.ranges.size() != f || m.keepMean.size() != f || m.keepSpread.size() != f || !spreads ||
        m.w1.size() != h * 2 * f || m.b1.size() != h || m.w2.size() != h || !(m.primaryRange.span() > 0.0)) {
        if (error) *error = tr("The classifier is damaged: its weights, means or ranges do not fit its %1 features.").arg(f);
        return std::nullopt;
    }
    return m;
}

QString ClassifierModel::fingerprint() const { return hashOf(toJson()); }

std::vector<ValueRange> ClassifierModel::rangesOver(const Volume& volume) const {
    return features::restateRanges(features, ranges, primaryRange, volume);
}

features::FeatureParameters defaultFeatures(const Volume& volume, bool occlusion) {
    using features::Attribute;
    features::FeatureParameters p;
    p.attributes = {{Attribute::Scalar},
                    {Attribute::Gradient},
                    {Attribute::SecondDerivative},
                    {Attribute::LocalMean, 0, 1.0, 1},
                    {Attribute::LocalStdDev, 0, 1.0, 1},
                    {Attribute::LocalMean, 0, 1.0, 3},
                    {Attribute::LocalStdDev, 0, 1.0, 3}};
    if (occlusion) p.attributes.push_back({Attribute::Occlusion});
    for (int f = 1; f < volume.fieldCount(); ++f) p.attributes.push_back({Attribute::Field, f});
    return p;
}

std::shared_ptr<const features::FeatureSet> voxelFeatures(DerivedData* store, const std::shared_ptr<const Volume>& volume,
                                                          const features::FeatureParameters& parameters, const std::vector<ValueRange>& ranges,
                                                          JobControl* control) {
    auto compute = [&] {
        auto item = std::make_shared<FeatureItem>();
        item->set = features::FeatureSet::compute(volume, store, parameters, ranges, control);
        return item;
    };
    if (!store) {
        auto item = compute();
        return {item, &item->set};
    }
    const QString key = QStringLiteral("paint-features:") + hashOf({{"p", parameters.toJson()}, {"r", rangesToJson(ranges)}});
    const auto item = store->obtain<FeatureItem>(volume, key, [&]() -> std::shared_ptr<const FeatureItem> { return compute(); });
    return {item, &item->set};
}

TrainingResult train(const Volume& volume, const features::FeatureSet& features, const std::vector<std::size_t>& keep,
                     const std::vector<std::size_t>& hide, const ClassifierModel* start, const TrainingOptions& options, JobControl* control) {
    if (keep.empty() || hide.empty())
        throw VolumeError(tr("Paint both what to keep and what to hide before training (%1 kept, %2 hidden voxels).")
                              .arg(keep.size())
                              .arg(hide.size())
                              .toStdString());
    const int nf = features.dimension();
    constexpr int nh = ClassifierModel::kHidden;
    std::mt19937_64 rng(options.seed);
    const std::vector<std::size_t> ks = drawn(keep, options.maxPerClass, rng), hs = drawn(hide, options.maxPerClass, rng);
    const double share = std::clamp(options.backgroundShare, 0.0, 0.5);
    std::vector<std::size_t> bs;
    if (share > 0.0) {
        std::uniform_int_distribution<std::size_t> pick(0, features.voxelCount() - 1);
        for (int i = 0; i < options.maxPerClass; ++i) bs.push_back(pick(rng));
    }
    // Samples in order: keep, hide, background.
    const std::size_t nk = ks.size(), nkh = nk + hs.size();
    const Eigen::Index n = Eigen::Index(nkh + bs.size());
    auto voxelAt = [&](Eigen::Index j) {
        const auto u = std::size_t(j);
        return u < nk ? ks[u] : u < nkh ? hs[u - nk] : bs[u - nkh];
    };

    TrainingResult result;
    result.keepSamples = ks.size();
    result.hideSamples = hs.size();
    ClassifierModel& m = result.model;
    m.features = features.parameters();
    m.primaryRange = volume.primary().range();
    m.ranges = features.ranges();
    // The keep voxels' mean and spread of each feature, for the relative inputs.
    m.keepMean.assign(std::size_t(nf), 0.f);
    m.keepSpread.assign(std::size_t(nf), kMinSpread);
    for (int f = 0; f < nf; ++f) {
        double sum = 0.0, squares = 0.0;
        for (std::size_t voxel : ks) {
            const double v = features.voxel(voxel)[f] * (1.0 / 65535.0);
            sum += v;
            squares += v * v;
        }
        const double mean = sum / double(nk), variance = std::max(0.0, squares / double(nk) - mean * mean);
        m.keepMean[std::size_t(f)] = float(mean);
        m.keepSpread[std::size_t(f)] = std::max(kMinSpread, float(std::sqrt(variance)));
    }
    const int ni = 2 * nf;
    Eigen::MatrixXf x(ni, n);
    Eigen::RowVectorXf y(n), weight(n);
    for (Eigen::Index j = 0; j < n; ++j) {
        const std::uint16_t* v = features.voxel(voxelAt(j));
        for (int f = 0; f < nf; ++f) inputsOf(v[f], m.keepMean[std::size_t(f)], m.keepSpread[std::size_t(f)], x(2 * f, j), x(2 * f + 1, j));
        const auto u = std::size_t(j);
        y(j) = u < nk ? 1.f : 0.f;
        // Keep and hide weigh the same, however many voxels each has; the background its share.
        weight(j) = u < nk    ? float(0.5 * (1.0 - share * 0.5) / double(nk))
                    : u < nkh ? float(0.5 * (1.0 - share * 1.5) / double(hs.size()))
                              : float(share / double(bs.size()));
    }

    RowMatrix w1(nh, ni);
    Eigen::VectorXf b1(nh), w2(nh);
    float b2 = 0.f;
    const bool warm = start && start->isTrained() && start->features == m.features;
    if (warm) {
        w1 = Eigen::Map<const RowMatrix>(start->w1.data(), nh, ni);
        b1 = Eigen::Map<const Eigen::VectorXf>(start->b1.data(), nh);
        w2 = Eigen::Map<const Eigen::VectorXf>(start->w2.data(), nh);
        b2 = start->b2;
    } else {
        // He initialisation, seeded: the same strokes give the same model.
        std::normal_distribution<float> normal(0.f, 1.f);
        for (Eigen::Index i = 0; i < w1.size(); ++i) w1.data()[i] = normal(rng) * std::sqrt(2.f / float(ni));
        for (int i = 0; i < nh; ++i) {
            b1(i) = 0.05f * normal(rng);
            w2(i) = normal(rng) * std::sqrt(2.f / float(nh));
        }
    }
    const int epochs = options.epochs > 0 ? options.epochs : warm ? 150 : 500;
    // Adam (Kingma and Ba 2015) on the class-balanced cross-entropy, full batch, with a little L2.
    constexpr float kRate = 0.02f, kBeta1 = 0.9f, kBeta2 = 0.999f, kEps = 1e-7f, kDecay = 1e-5f;
    RowMatrix m1 = RowMatrix::Zero(nh, ni), v1 = RowMatrix::Zero(nh, ni);
    Eigen::VectorXf mb1 = Eigen::VectorXf::Zero(nh), vb1 = mb1, mw2 = mb1, vw2 = mb1;
    float mb2 = 0.f, vb2 = 0.f;
    Eigen::MatrixXf z1, a1;
    Eigen::RowVectorXf p(n);
    double loss = 0.0;
    for (int e = 1; e <= epochs; ++e) {
        z1 = (w1 * x).colwise() + b1;
        a1 = z1.cwiseMax(0.f);
        const Eigen::RowVectorXf z2 = (w2.transpose() * a1).array() + b2;
        p = (1.f + (-z2.array()).exp()).inverse().matrix();
        const Eigen::RowVectorXf dz2 = ((p - y).array() * weight.array()).matrix();
        const Eigen::VectorXf gw2 = a1 * dz2.transpose() + kDecay * w2;
        const float gb2 = dz2.sum();
        const Eigen::MatrixXf dz1 = ((w2 * dz2).array() * (z1.array() > 0.f).cast<float>()).matrix();
        const RowMatrix gw1 = dz1 * x.transpose() + kDecay * w1;
        const Eigen::VectorXf gb1 = dz1.rowwise().sum();
        const float c1 = 1.f - std::pow(kBeta1, float(e)), c2 = 1.f - std::pow(kBeta2, float(e));
        auto step = [&](auto& param, auto& mom, auto& var, const auto& grad) {
            mom = kBeta1 * mom + (1.f - kBeta1) * grad;
            var = kBeta2 * var + (1.f - kBeta2) * grad.cwiseProduct(grad);
            param -= (kRate * (mom / c1).array() / ((var / c2).array().sqrt() + kEps)).matrix();
        };
        step(w1, m1, v1, gw1);
        step(b1, mb1, vb1, gb1);
        step(w2, mw2, vw2, gw2);
        mb2 = kBeta1 * mb2 + (1.f - kBeta1) * gb2;
        vb2 = kBeta2 * vb2 + (1.f - kBeta2) * gb2 * gb2;
        b2 -= kRate * (mb2 / c1) / (std::sqrt(vb2 / c2) + kEps);
        if (e % 25 == 0 || e == epochs) {
            if (control) {
                control->throwIfCancelled();
                control->setProgress(double(e) / epochs);
            }
        }
        if (e == epochs) {
            const Eigen::ArrayXf pc = p.array().max(1e-7f).min(1.f - 1e-7f).transpose();
            const Eigen::ArrayXf yc = y.array().transpose();
            loss = -double((weight.array().transpose() * (yc * pc.log() + (1.f - yc) * (1.f - pc).log())).sum());
        }
    }
    std::size_t right = 0;
    for (Eigen::Index j = 0; j < Eigen::Index(nkh); ++j) right += (p(j) > 0.5f) == (y(j) > 0.5f);
    m.w1.assign(w1.data(), w1.data() + w1.size());
    m.b1.assign(b1.data(), b1.data() + b1.size());
    m.w2.assign(w2.data(), w2.data() + w2.size());
    m.b2 = b2;
    result.accuracy = double(right) / double(nkh);
    result.loss = loss;
    result.epochs = epochs;
    return result;
}

std::shared_ptr<DerivedField> classify(const features::FeatureSet& features, const ClassifierModel& model, JobControl* control) {
    if (!model.isTrained() || features.dimension() != model.featureCount())
        throw VolumeError(
            tr("The classifier reads %1 features; these voxels have %2.").arg(model.featureCount()).arg(features.dimension()).toStdString());
    const int nf = model.featureCount(), ni = model.inputCount();
    constexpr int nh = ClassifierModel::kHidden;
    const auto tables = inputTables(model);
    const Eigen::Map<const RowMatrix> w1(model.w1.data(), nh, ni);
    const Eigen::Map<const Eigen::VectorXf> b1(model.b1.data(), nh), w2(model.w2.data(), nh);
    auto out = std::make_shared<DerivedField>(features.dimensions(), 1, DerivedField::Storage::UInt16);
    out->setRange(0, {0.0, 1.0});
    out->description = tr("keep probability (painted classification)");
    std::uint16_t* words = out->words();
    const std::size_t voxels = features.voxelCount();
    constexpr std::size_t kBlock = 4096;
    const int blocks = int((voxels + kBlock - 1) / kBlock);
    std::atomic<bool> cancelled{false};
    detail::parallelFor(blocks, detail::threadCount(), [&](int begin, int end) {
        Eigen::MatrixXf x(ni, Eigen::Index(kBlock)), h;
        Eigen::RowVectorXf z;
        for (int b = begin; b < end && !cancelled; ++b) {
            const std::size_t i0 = std::size_t(b) * kBlock, count = std::min(kBlock, voxels - i0);
            const Eigen::Index c = Eigen::Index(count);
            for (Eigen::Index j = 0; j < c; ++j) {
                const std::uint16_t* v = features.voxel(i0 + std::size_t(j));
                for (int f = 0; f < nf; ++f) {
                    const auto& t = tables[std::size_t(f)][v[f]];
                    x(2 * f, j) = t[0];
                    x(2 * f + 1, j) = t[1];
                }
            }
            h.noalias() = w1 * x.leftCols(c);
            h = (h.colwise() + b1).cwiseMax(0.f);
            z.noalias() = w2.transpose() * h;
            for (Eigen::Index j = 0; j < c; ++j) {
                const float pr = 1.f / (1.f + std::exp(-(z(j) + model.b2)));
                words[i0 + std::size_t(j)] = std::uint16_t(std::lround(pr * 65535.f));
            }
            if ((b - begin) % 64 == 63 && control) {
                if (control->isCancelled()) cancelled = true;
                if (begin == 0) control->setProgress(double(b - begin) / double(std::max(1, end - begin)));
            }
        }
    });
    if (cancelled) throw JobCancelled{};
    return out;
}

QString probabilityKey(const ClassifierModel& model) { return QStringLiteral("paint-probability:") + model.fingerprint(); }

std::shared_ptr<const DerivedField> probability(DerivedData* store, const std::shared_ptr<const Volume>& volume, const ClassifierModel& model,
                                                JobControl* control) {
    auto compute = [&]() -> std::shared_ptr<const DerivedField> {
        std::unique_ptr<ScaledJobControl> part;
        if (control) part = std::make_unique<ScaledJobControl>(*control, 0.0, 0.7);
        const auto set = voxelFeatures(store, volume, model.features, model.rangesOver(*volume), part.get());
        if (control) part = std::make_unique<ScaledJobControl>(*control, 0.7, 1.0);
        return classify(*set, model, part.get());
    };
    if (!store) return compute();
    return store->obtain<DerivedField>(volume, probabilityKey(model), compute);
}

}  // namespace tfd::paint
