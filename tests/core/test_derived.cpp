// The render contract and the derived data against independent answers: derivatives of fields
// with closed-form gradients, the store's sharing, dropping and persistence, classifications that
// cannot be drawn (named, never an empty picture), local statistics computed a slab at a time
// against boxes summed directly, a 2D table that does not depend on its second
// axis against the equivalent 1D table, and a kind no plugin provides kept byte for byte.
#include "tfd/Classification.h"
#include "tfd/CpuRenderer.h"
#include "tfd/Derivatives.h"
#include "tfd/DerivedData.h"
#include "tfd/Document.h"
#include "tfd/TransferFunction1D.h"
#include "tfd/VoxelFeatures.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTest>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

using namespace tfd;

namespace {

// f(x, y, z) = a x + b y^2 over an anisotropic grid (spacing 1, 1, 2 mm): g = |(a, 2 b y, 0)| per
// finest voxel (1 mm), h along the gradient = (2 b (2 b y)^2) / g^2 in the interior.
std::shared_ptr<Volume> analyticVolume(double a, double b) {
    auto v = std::make_shared<Volume>(Volume::Dimensions{24, 20, 10});
    v->setSpacing({1.0, 1.0, 2.0});
    auto& f = v->addField(QStringLiteral("f"), ScalarType::Float32);
    for (int z = 0; z < 10; ++z)
        for (int y = 0; y < 20; ++y)
            for (int x = 0; x < 24; ++x) f.as<float>()[v->index(x, y, z)] = float(a * x + b * y * y);
    return v;
}

// Values rise as x^2: the gradient grows along x, so a table over (value, gradient) can tell the
// low-x voxels from the high-x ones by their gradient as well.
std::shared_ptr<Volume> parabolaVolume(int n) {
    auto v = std::make_shared<Volume>(Volume::Dimensions{n, n, n});
    auto& f = v->addField(QStringLiteral("parabola"), ScalarType::UInt8);
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) f.as<std::uint8_t>()[v->index(x, y, z)] = std::uint8_t(255 * x * x / ((n - 1) * (n - 1)));
    return v;
}

std::shared_ptr<Volume> rampVolume(int n) {
    auto v = std::make_shared<Volume>(Volume::Dimensions{n, n, n});
    auto& f = v->addField(QStringLiteral("ramp"), ScalarType::UInt8);
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) f.as<std::uint8_t>()[v->index(x, y, z)] = std::uint8_t(255 * x / (n - 1));
    return v;
}

class FakeKind final : public TransferFunction {
public:
    QString kind() const override { return QStringLiteral("test-refuses"); }
    std::unique_ptr<TransferFunction> clone() const override { return std::make_unique<FakeKind>(); }
    QJsonObject toJson() const override { return {{"kind", kind()}}; }
    bool equals(const TransferFunction& other) const override { return other.kind() == kind(); }
    Classification classify(const ClassifyContext&) const override { return Classification::refused(QStringLiteral("its data is not computed")); }
};

double meanDifference(const QImage& a, const QImage& b) {
    double sum = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            sum += std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) + std::abs(qBlue(p) - qBlue(q));
        }
    return sum / (3.0 * a.width() * a.height());
}

}  // namespace

class TestDerived : public QObject {
    Q_OBJECT

private slots:
    void derivativesMatchTheClosedForm() {
        const double a = 3.0, b = 0.5;
        const auto v = analyticVolume(a, b);
        const auto d = derived::computeDerivatives(*v, 0, 0.0, true);
        QVERIFY(d.gradient && d.second);
        for (int y = 2; y < 18; y += 3)
            for (int x = 2; x < 22; x += 5) {
                const std::size_t i = v->index(x, y, 5);
                const double gy = 2 * b * y, g = std::hypot(a, gy);
                // 16-bit quantisation over the field's range: a part in 65535 of it.
                QVERIFY2(std::abs(d.gradient->value(i) - g) < 1e-3 * g + d.gradient->range().span() / 65535.0,
                         qPrintable(QStringLiteral("g at %1,%2: %3 vs %4").arg(x).arg(y).arg(d.gradient->value(i)).arg(g)));
                const double h = 2 * b * gy * gy / (g * g);
                QVERIFY2(std::abs(d.second->value(i) - h) < 1e-3 + d.second->range().span() / 65535.0,
                         qPrintable(QStringLiteral("h at %1,%2: %3 vs %4").arg(x).arg(y).arg(d.second->value(i)).arg(h)));
            }
        // The z spacing is 2 mm: a slope along z in value per mm is reported per finest voxel (1 mm).
        auto vz = std::make_shared<Volume>(Volume::Dimensions{6, 6, 12});
        vz->setSpacing({1.0, 1.0, 2.0});
        auto& f = vz->addField(QStringLiteral("z"), ScalarType::Float32);
        for (int z = 0; z < 12; ++z)
            for (int y = 0; y < 6; ++y)
                for (int x = 0; x < 6; ++x) f.as<float>()[vz->index(x, y, z)] = float(4.0 * z);  // 2 per mm
        const auto dz = derived::computeDerivatives(*vz, 0, 0.0, false);
        QVERIFY(std::abs(dz.gradient->value(vz->index(3, 3, 6)) - 2.0) < 1e-3);
    }

    void streamedSlabsAndTheSampleAreTheWholeComputation() {
        // Noise over an anisotropic grid (spacing 0.7, 1, 2.3 mm: three different kernels), against
        // an independent reference: the Gaussian as one triple sum in double with clamped
        // positions, then central differences (half the forward difference at faces).
        const Volume::Dimensions dims{37, 29, 23};
        auto v = std::make_shared<Volume>(dims);
        v->setSpacing({0.7, 1.0, 2.3});
        auto& f = v->addField(QStringLiteral("noise"), ScalarType::Int16);
        std::uint32_t seed = 7;
        for (std::size_t i = 0; i < v->voxelCount(); ++i) {
            seed = seed * 1664525u + 1013904223u;
            f.as<std::int16_t>()[i] = std::int16_t(int(seed >> 20) - 2048);
        }
        const double kernel = 1.5;
        const double unit = 0.7;
        std::array<std::vector<double>, 3> k;
        for (int a = 0; a < 3; ++a) {
            const double sigma = kernel * unit / v->spacing()[std::size_t(a)];
            const int r = sigma < 0.1 ? 0 : std::max(1, int(std::ceil(3 * sigma)));
            double sum = 0;
            for (int i = -r; i <= r; ++i) k[std::size_t(a)].push_back(r == 0 ? 1.0 : std::exp(-0.5 * i * i / (sigma * sigma)));
            for (double w : k[std::size_t(a)]) sum += w;
            for (double& w : k[std::size_t(a)]) w /= sum;
        }
        auto at = [&](int x, int y, int z) {
            return double(
                f.as<std::int16_t>()[v->index(std::clamp(x, 0, dims[0] - 1), std::clamp(y, 0, dims[1] - 1), std::clamp(z, 0, dims[2] - 1))]);
        };
        std::vector<double> smooth(v->voxelCount());
        const int rx = int(k[0].size() / 2), ry = int(k[1].size() / 2), rz = int(k[2].size() / 2);
        for (int z = 0; z < dims[2]; ++z)
            for (int y = 0; y < dims[1]; ++y)
                for (int x = 0; x < dims[0]; ++x) {
                    double s = 0;
                    for (int c = -rz; c <= rz; ++c)
                        for (int b = -ry; b <= ry; ++b)
                            for (int a = -rx; a <= rx; ++a)
                                s += k[2][std::size_t(c + rz)] * k[1][std::size_t(b + ry)] * k[0][std::size_t(a + rx)] * at(x + a, y + b, z + c);
                    smooth[v->index(x, y, z)] = s;
                }
        auto sm = [&](int x, int y, int z) {
            return smooth[v->index(std::clamp(x, 0, dims[0] - 1), std::clamp(y, 0, dims[1] - 1), std::clamp(z, 0, dims[2] - 1))];
        };
        auto referenceG = [&](int x, int y, int z) {
            const double gx = 0.5 * unit / 0.7 * (sm(x + 1, y, z) - sm(x - 1, y, z)), gy = 0.5 * unit / 1.0 * (sm(x, y + 1, z) - sm(x, y - 1, z)),
                         gz = 0.5 * unit / 2.3 * (sm(x, y, z + 1) - sm(x, y, z - 1));
            return std::sqrt(gx * gx + gy * gy + gz * gz);
        };
        std::vector<float> streamedG(v->voxelCount(), -1.f), streamedH(v->voxelCount());
        std::vector<int> deliveries(std::size_t(dims[2]), 0);
        std::mutex lock;
        derived::streamDerivatives(*v, 0, kernel, true, [&](int worker, int z0, int z1, const float* g, const float* h) {
            QVERIFY(worker >= 0 && worker < derived::derivativeWorkers());
            const std::lock_guard<std::mutex> guard(lock);
            const std::size_t nxy = std::size_t(dims[0]) * std::size_t(dims[1]);
            std::copy_n(g, std::size_t(z1 - z0) * nxy, &streamedG[std::size_t(z0) * nxy]);
            std::copy_n(h, std::size_t(z1 - z0) * nxy, &streamedH[std::size_t(z0) * nxy]);
            for (int z = z0; z < z1; ++z) ++deliveries[std::size_t(z)];
        });
        for (int n : deliveries) QCOMPARE(n, 1);  // every plane once
        double worst = 0, top = 0;
        for (int z = 0; z < dims[2]; ++z)
            for (int y = 0; y < dims[1]; ++y)
                for (int x = 0; x < dims[0]; ++x) {
                    const double r = referenceG(x, y, z);
                    worst = std::max(worst, std::abs(double(streamedG[v->index(x, y, z)]) - r));
                    top = std::max(top, r);
                }
        qInfo("streamed g against the triple-sum reference: worst %.2e of a largest %.1f", worst, top);
        QVERIFY2(worst < 1e-4 * top, qPrintable(QString::number(worst)));
        // The sample is computed locally, voxel by voxel, and gives the very same floats.
        const derived::DerivativeSample sample = derived::sampleDerivatives(*v, 0, kernel, true);
        const std::size_t step = std::max<std::size_t>(1, v->voxelCount() / 200000) | 1;
        QCOMPARE(sample.g.size(), (v->voxelCount() + step - 1) / step);
        for (std::size_t s = 0; s < sample.g.size(); ++s) {
            QCOMPARE(sample.g[s], streamedG[s * step]);
            QCOMPARE(sample.absH[s], std::abs(streamedH[s * step]));
        }
        // And the stored words are the streamed values, quantised.
        const auto d = derived::computeDerivatives(*v, 0, kernel, true);
        const double gStep = d.gradient->range(0).span() / 65535.0;
        for (std::size_t i = 0; i < v->voxelCount(); i += 101) QVERIFY(std::abs(d.gradient->value(i) - streamedG[i]) <= gStep);
    }

    void derivativesThatDoNotFitAreRefusedWithTheFigures() {
        // 96^3 voxels need 3 MB for both 16-bit results (the smoothing holds a few planes); a 1 MB
        // limit refuses them with a message that names the volume and both figures, and nothing is
        // half-computed.
        auto v = std::make_shared<Volume>(Volume::Dimensions{96, 96, 96});
        v->addField(QStringLiteral("v"), ScalarType::Int16);
        qputenv("TFD_MEMORY_LIMIT_MB", "1");
        QString message;
        try {
            (void)derived::computeDerivatives(*v, 0, 0.5, true);
        } catch (const VolumeError& e) {
            message = QString::fromUtf8(e.what());
        }
        qunsetenv("TFD_MEMORY_LIMIT_MB");
        QVERIFY2(message.contains(QLatin1String("96 x 96 x 96")) && message.contains(QLatin1String("need 3 MB")) &&
                     message.contains(QLatin1String("only 1 MB")),
                 qPrintable(message));
        QVERIFY(derived::computeDerivatives(*v, 0, 0.5, true).second);  // with the memory, it runs
    }

    void theStoreSharesOneComputationAndDropsItWithTheVolume() {
        const std::shared_ptr<const Volume> v = rampVolume(16);
        DerivedData store;
        store.reset(v);
        std::atomic<int> computed{0};
        auto compute = [&] {
            ++computed;
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            return std::shared_ptr<const DerivedItem>(std::make_shared<DerivedField>(v->dimensions(), 1, DerivedField::Storage::Float32));
        };
        std::shared_ptr<const DerivedItem> first, second;
        std::thread t1([&] { first = store.obtain(v, QStringLiteral("k"), compute); });
        std::thread t2([&] { second = store.obtain(v, QStringLiteral("k"), compute); });
        t1.join();
        t2.join();
        QCOMPARE(computed.load(), 1);
        QCOMPARE(first.get(), second.get());
        QVERIFY(store.find(QStringLiteral("k")));
        // Another volume: everything goes, and an item for the old one is not stored.
        const std::shared_ptr<const Volume> w = rampVolume(8);
        store.reset(w);
        QVERIFY(!store.find(QStringLiteral("k")));
        QVERIFY(!store.insert(v, QStringLiteral("old"), first));
        QVERIFY(!store.find(QStringLiteral("old")));
        // A failing computation stores nothing and lets the next caller try.
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, store.obtain(w, QStringLiteral("x"), []() -> std::shared_ptr<const DerivedItem> {
            throw std::runtime_error("cancelled");
        }));
        QVERIFY(store.obtain(w, QStringLiteral("x"), compute));
    }

    void derivativesComeFromTheStoreOnce() {
        const std::shared_ptr<const Volume> v = rampVolume(12);
        DerivedData store;
        store.reset(v);
        const auto a = derived::derivatives(&store, v, 0, 0.5, true);
        const auto b = derived::derivatives(&store, v, 0, 0.5, false);
        QCOMPARE(a.gradient.get(), b.gradient.get());
        QVERIFY(store.find(derived::secondDerivativeKey(0, 0.5)));
        QVERIFY(!store.find(derived::gradientMagnitudeKey(0, 1.0)));
    }

    void persistentFieldsRoundTripAndAreCheckedAgainstTheGrid() {
        const std::shared_ptr<const Volume> v = rampVolume(10);
        DerivedData store;
        store.reset(v);
        auto f = std::make_shared<DerivedField>(v->dimensions(), 3, DerivedField::Storage::UInt16);
        for (std::size_t i = 0; i < f->voxelCount() * 3; ++i) f->words()[i] = std::uint16_t(i * 7);
        f->persistent = true;
        f->meta = {{"topology", "grid"}};
        store.insert(v, QStringLiteral("coords"), f);
        store.insert(v, QStringLiteral("scratch"), std::make_shared<DerivedField>(v->dimensions(), 1, DerivedField::Storage::Float32));
        const QJsonObject json = store.persistentToJson();
        QCOMPARE(json.keys(), QStringList{QStringLiteral("coords")});
        DerivedData restored;
        restored.reset(v);
        QString error;
        QVERIFY2(restored.restorePersistent(json, &error), qPrintable(error));
        const auto back = restored.find<DerivedField>(QStringLiteral("coords"));
        QVERIFY(back);
        QVERIFY(std::equal(f->words(), f->words() + f->voxelCount() * 3, back->words()));
        QCOMPARE(back->meta.value("topology").toString(), QStringLiteral("grid"));
        // Byte for byte when written again.
        QCOMPARE(QJsonDocument(restored.persistentToJson()).toJson(), QJsonDocument(json).toJson());
        DerivedData other;
        other.reset(rampVolume(9));
        QVERIFY(!other.restorePersistent(json, &error));
        QVERIFY2(error.contains(QStringLiteral("coords")), qPrintable(error));
    }

    void refusalsNameTheKindAndNeverDrawAnEmptyBox() {
        const auto v = rampVolume(16);
        FakeKind tf;
        QString error;
        const QImage image = renderVolume(*v, tf, ViewState{}, RenderOptions{}, nullptr, nullptr, &error);
        QVERIFY(image.isNull());
        QVERIFY2(error.contains(QStringLiteral("test-refuses")) && error.contains(QStringLiteral("not computed")), qPrintable(error));
        // A classification that does not fit the volume is refused as well.
        Table2D bad;
        bad.width = bad.height = 4;
        bad.table.resize(3);
        QVERIFY(!Classification(bad).validate(*v).isEmpty());
        CoordinateLookup lookup;
        lookup.coordinates = std::make_shared<DerivedField>(Volume::Dimensions{4, 4, 4}, 3, DerivedField::Storage::UInt16);
        lookup.resolution = 2;
        lookup.texels.resize(4);
        QVERIFY(renderVolume(*v, Classification(lookup), ViewState{}, RenderOptions{}, nullptr, &error).isNull());
        QVERIFY2(error.contains(QStringLiteral("coordinates")), qPrintable(error));
    }

    void aTableFlatAlongItsSecondAxisDrawsAsTheOneDimensionalTable() {
        const std::shared_ptr<const Volume> v = parabolaVolume(32);
        TransferFunction1D tf({0, 255}, 64);
        tf.setPoints({{60, {0.9f, 0.4f, 0.1f, 0.0f}}, {120, {0.9f, 0.4f, 0.1f, 0.5f}}, {200, {0.2f, 0.6f, 1.0f, 0.3f}}});
        const Classification one = tf.classification({*v, nullptr});
        QVERIFY(one.as<Table1D>());
        Table2D two;
        two.width = 64;
        two.height = 8;
        two.x.range = {0, 255};
        const auto g = derived::computeDerivatives(*v, 0, 0.0, false);
        two.y.derived = g.gradient;
        // The table spans the gradients that occur (the field's own range has headroom above them).
        double steepest = 0;
        for (std::size_t i = 0; i < v->voxelCount(); ++i) steepest = std::max(steepest, double(g.gradient->value(i)));
        two.y.range = {0.0, steepest};
        for (int j = 0; j < two.height; ++j) two.table.insert(two.table.end(), tf.table().begin(), tf.table().end());
        RenderOptions options;
        options.size = QSize(96, 96);
        options.preIntegrated = false;  // a 2D table is post-classified
        ViewState view;
        view.camera.azimuth = 35;
        const QImage a = renderVolume(*v, one, view, options), b = renderVolume(*v, Classification(two), view, options);
        QVERIFY(!a.isNull() && !b.isNull());
        QVERIFY2(meanDifference(a, b) < 0.5, qPrintable(QString::number(meanDifference(a, b))));
        // And it does depend on the second axis when the table does: transparent at high gradient
        // (where the visible values lie).
        for (int j = two.height / 2; j < two.height; ++j)
            for (int i = 0; i < two.width; ++i) two.table[std::size_t(j * two.width + i)].a = 0.f;
        const QImage c = renderVolume(*v, Classification(two), view, options);
        QVERIFY2(meanDifference(a, c) > 2.0, qPrintable(QString::number(meanDifference(a, c))));
    }

    void aKindNoPluginProvidesIsKeptUnchanged() {
        QJsonObject json;
        json.insert("kind", "from-a-missing-plugin");
        json.insert("payload", QJsonArray({1, 2.5, QStringLiteral("x")}));
        json.insert("nested", QJsonObject{{"a", true}});
        QString error, note;
        QVERIFY(!TransferFunction::fromJson(json, &error));
        auto kept = TransferFunction::fromJsonKeepingUnknown(json, &error, &note);
        QVERIFY(kept);
        QVERIFY2(note.contains(QStringLiteral("from-a-missing-plugin")), qPrintable(note));
        QCOMPARE(kept->kind(), QStringLiteral("from-a-missing-plugin"));
        QCOMPARE(QJsonDocument(kept->toJson()).toJson(QJsonDocument::Compact), QJsonDocument(json).toJson(QJsonDocument::Compact));
        const auto v = rampVolume(8);
        const Classification c = kept->classification({*v, nullptr});
        QVERIFY(!c.isDrawable());
        QVERIFY(c.refusal().contains(QStringLiteral("from-a-missing-plugin")));
    }

    void theDocumentDropsDerivedDataWithItsVolume() {
        Document doc;
        doc.setVolume(rampVolume(8), QStringLiteral("sample:8"));
        doc.derived().insert(doc.volume(), QStringLiteral("k"),
                             std::make_shared<DerivedField>(Volume::Dimensions{8, 8, 8}, 1, DerivedField::Storage::Float32));
        QVERIFY(doc.derived().find(QStringLiteral("k")));
        doc.setVolume(rampVolume(8), QStringLiteral("sample:8"));
        QVERIFY(!doc.derived().find(QStringLiteral("k")));
    }

    // The local statistics are computed a slab of planes at a time (16 M voxels), each slab with
    // its boxes' reach of planes more: on a volume of two slabs and a part, the voxels on either
    // side of each seam and at both ends hold the box mean and spread summed directly over the
    // whole volume (borders replicated), read through the ranges measured on the strided sample.
    void localStatisticsBySlabsMatchBoxesOverTheWholeVolume() {
        const Volume::Dimensions d{256, 256, 300};
        auto volume = std::make_shared<Volume>(d);
        auto* f = volume->addField(QStringLiteral("f"), ScalarType::UInt8).as<std::uint8_t>();
        for (int z = 0; z < d[2]; ++z)
            for (int y = 0; y < d[1]; ++y)
                for (int x = 0; x < d[0]; ++x) f[volume->index(x, y, z)] = std::uint8_t((x * 7 + y * 13 + z * 29 + (x * z) % 17) % 251);
        volume->field(0).invalidateStatistics();
        features::FeatureParameters p;
        p.attributes = {{features::Attribute::LocalMean, 0, 1.0, 3},
                        {features::Attribute::LocalStdDev, 0, 1.0, 3},
                        {features::Attribute::LocalStdDev, 0, 1.0, 1}};
        p.clipPercentile = 0.0;
        const features::FeatureSet set = features::FeatureSet::compute(*volume, p);
        const double lo = volume->primary().range().min, span = volume->primary().range().span();
        auto box = [&](int x, int y, int z, int r) {
            double s1 = 0, s2 = 0;
            for (int k = -r; k <= r; ++k)
                for (int j = -r; j <= r; ++j)
                    for (int i = -r; i <= r; ++i) {
                        const double v =
                            (f[volume->index(std::clamp(x + i, 0, d[0] - 1), std::clamp(y + j, 0, d[1] - 1), std::clamp(z + k, 0, d[2] - 1))] - lo) /
                            span;
                        s1 += v;
                        s2 += v * v;
                    }
            const double n = std::pow(2.0 * r + 1, 3.0), m = s1 / n;
            return std::pair{m, std::sqrt(std::max(0.0, s2 / n - m * m))};
        };
        double worst = 0;
        for (int z : {0, 1, 2, 3, 4, 60, 61, 62, 63, 64, 65, 66, 67, 250, 255, 256, 257, 295, 297, 299})
            for (int y : {0, 3, 100, 255})
                for (int x : {0, 1, 128, 254, 255}) {
                    const std::size_t i = volume->index(x, y, z);
                    const auto [mean3, sd3] = box(x, y, z, 3);
                    const auto [mean1, sd1] = box(x, y, z, 1);
                    // (A value beyond the range measured on the sample is held at its end.)
                    const auto off = [&](int a, double expected) {
                        const ValueRange& r = set.ranges()[std::size_t(a)];
                        return std::abs(r.min + set.value(i, a) * r.span() - std::clamp(expected, r.min, r.max));
                    };
                    worst = std::max({worst, off(0, mean3), off(1, sd3), off(2, sd1)});
                }
        qInfo("worst deviation from the direct boxes: %.2g", worst);
        QVERIFY2(worst < 2e-5, qPrintable(QString::number(worst)));
        // A volume thinner than a box (two planes, radius 3) is one slab: the boxes replicate its faces.
        const Volume::Dimensions t{12, 10, 2};
        auto thin = std::make_shared<Volume>(t);
        auto* g = thin->addField(QStringLiteral("g"), ScalarType::UInt8).as<std::uint8_t>();
        for (std::size_t i = 0; i < thin->voxelCount(); ++i) g[i] = std::uint8_t((i * 37) % 200);
        thin->field(0).invalidateStatistics();
        features::FeatureParameters q;
        q.attributes = {{features::Attribute::LocalMean, 0, 1.0, 3}};
        const features::FeatureSet thinSet = features::FeatureSet::compute(*thin, q);
        const double tlo = thin->primary().range().min, tspan = thin->primary().range().span();
        double sum = 0;
        for (int k = -3; k <= 3; ++k)
            for (int j = -3; j <= 3; ++j)
                for (int i = -3; i <= 3; ++i)
                    sum += (g[thin->index(std::clamp(5 + i, 0, 11), std::clamp(4 + j, 0, 9), std::clamp(1 + k, 0, 1))] - tlo) / tspan;
        QVERIFY(std::abs(thinSet.value(thin->index(5, 4, 1), 0) - sum / 343.0) < 2e-5);
    }
};

QTEST_GUILESS_MAIN(TestDerived)
#include "test_derived.moc"
