// The paint classifier against truths it does not see: the sample phantom's materials as they
// were painted (before the blur and the noise), and the Philips head CT's HU thresholds. Strokes
// are discs on a few slices, as a user paints them; the test measures the classification over
// the whole volume, the fitted TF's IoU, reuse on another grid, and the session form.
#include "ClassifierTransferFunction.h"
#include "FitTransferFunction.h"
#include "PaintClassifier.h"
#include "PaintStrokes.h"
#include "PhantomStrokes.h"

#include "TestData.h"
#include "tfd/SamplePhantom.h"
#include "tfd/VolumeIO.h"

#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTest>

using namespace tfd;
using namespace tfd::paint;
using namespace tfd::paint::test;

namespace {

struct Scores {
    double accuracy = 0, recall = 0, precision = 0, iou = 0;
};

template <class Truth>
Scores score(const DerivedField& probability, Truth&& truth) {
    std::size_t tp = 0, fp = 0, fn = 0, tn = 0;
    const std::uint16_t half = probability.quantise(0.5f);
    for (std::size_t i = 0; i < probability.voxelCount(); ++i) {
        const bool kept = probability.words()[i] > half, want = truth(i);
        tp += kept && want;
        fp += kept && !want;
        fn += !kept && want;
        tn += !kept && !want;
    }
    Scores s;
    s.accuracy = double(tp + tn) / double(probability.voxelCount());
    s.recall = tp + fn ? double(tp) / double(tp + fn) : 1.0;
    s.precision = tp + fp ? double(tp) / double(tp + fp) : 1.0;
    s.iou = tp + fp + fn ? double(tp) / double(tp + fp + fn) : 1.0;
    return s;
}

std::shared_ptr<const Volume> openCt() {
    NullJobControl control;
    QString error;
    std::shared_ptr<const Volume> v = VolumeIO::open(tfd::test::philipsCtFolder(), control, &error);
    if (!v) qWarning("%s", qPrintable(error));
    return v;
}

}  // namespace

class TestPaint : public QObject {
    Q_OBJECT
    static constexpr int kSize = 128;

private slots:
    void strokesPaintDiscsWithTheSpacingAndUndo() {
        Volume volume({20, 20, 10});
        volume.addField(QStringLiteral("v"), ScalarType::UInt8);
        volume.setSpacing({1.0, 2.0, 3.0});
        StrokeMask mask(volume.dimensions());
        std::vector<VoxelChange> changes;
        // 4 mm across z (axial): 4 voxels along x, 2 along y: an ellipse in voxels.
        mask.dab(volume, QVector3D(10, 10, 5), 2, 4.0, kKeep, &changes);
        QVERIFY(mask.keepCount() > 0);
        QCOMPARE(changes.size(), mask.keepCount());
        for (std::size_t i : mask.voxelsOf(kKeep)) {
            const int x = int(i % 20), y = int((i / 20) % 20), z = int(i / 400);
            QCOMPARE(z, 5);
            QVERIFY(std::pow((x - 10) / 4.0, 2) + std::pow((y - 10) / 2.0, 2) <= 1.0);
        }
        QVERIFY(mask.labels()->at(volume.index(14, 10, 5)) == kKeep);
        QVERIFY(mask.labels()->at(volume.index(10, 13, 5)) == kUnpainted);
        // A line leaves no gaps; erasing and undo put back exactly.
        std::vector<VoxelChange> line;
        mask.line(volume, QVector3D(2, 2, 5), QVector3D(18, 2, 5), 2, 1.0, kHide, &line);
        for (int x = 2; x <= 18; ++x) QCOMPARE(int(mask.labels()->at(volume.index(x, 2, 5))), int(kHide));
        const auto before = *mask.labels();
        std::vector<VoxelChange> erase;
        mask.dab(volume, QVector3D(10, 10, 5), 2, 10.0, kUnpainted, &erase);
        QCOMPARE(mask.keepCount(), std::size_t(0));
        mask.revert(erase);
        QVERIFY(*mask.labels() == before);
        mask.reapply(erase);
        QCOMPARE(mask.keepCount(), std::size_t(0));
        // Session form: byte for byte, and refused on another grid.
        mask.revert(erase);
        const QByteArray json = QJsonDocument(mask.toJson()).toJson(QJsonDocument::Compact);
        QString why;
        const auto back = StrokeMask::fromJson(mask.toJson(), volume.dimensions(), &why);
        QVERIFY2(back, qPrintable(why));
        QCOMPARE(QJsonDocument(back->toJson()).toJson(QJsonDocument::Compact), json);
        QCOMPARE(back->keepCount(), mask.keepCount());
        QVERIFY(!StrokeMask::fromJson(mask.toJson(), {20, 20, 11}, &why));
        QVERIFY(why.contains(QStringLiteral("20 x 20 x 10")));
    }

    void masksFromVolumesNeedTheGrid() {
        Volume volume({8, 8, 8});
        volume.addField(QStringLiteral("v"), ScalarType::Int16);
        Volume keep({8, 8, 8}), hide({8, 8, 8}), wrong({8, 8, 4});
        keep.addField(QStringLiteral("k"), ScalarType::UInt8).as<std::uint8_t>()[5] = 1;
        float* h = hide.addField(QStringLiteral("h"), ScalarType::Float32).as<float>();
        h[5] = 1.f;                                      // hide wins where both are painted
        h[7] = std::numeric_limits<float>::quiet_NaN();  // not painted
        h[9] = 0.5f;
        wrong.addField(QStringLiteral("w"), ScalarType::UInt8);
        QString why;
        const auto mask = StrokeMask::fromVolumes(volume, &keep, &hide, &why);
        QVERIFY(mask);
        QCOMPARE(mask->keepCount(), std::size_t(0));
        QCOMPARE(mask->hideCount(), std::size_t(2));
        QVERIFY(!StrokeMask::fromVolumes(volume, &wrong, &hide, &why));
        QVERIFY(why.contains(QStringLiteral("8 x 8 x 4")));
    }

    void phantomStrokesOnThreeSlicesClassifyTheBrain() {
        const std::shared_ptr<const Volume> volume = SamplePhantom::create(kSize);
        const StrokeMask strokes = phantomStrokes(*volume, kSize);
        const double painted = double(strokes.keepCount() + strokes.hideCount()) / double(volume->voxelCount());
        qInfo("painted %zu keep, %zu hide voxels (%.3f %% of the volume)", strokes.keepCount(), strokes.hideCount(), 100 * painted);
        QVERIFY(painted < 0.01);
        DerivedData store;
        store.reset(volume);
        QElapsedTimer timer;
        timer.start();
        const auto set = voxelFeatures(&store, volume, defaultFeatures(*volume, false));
        const qint64 featureMs = timer.restart();
        const TrainingResult trained = train(*volume, *set, strokes.voxelsOf(kKeep), strokes.voxelsOf(kHide), nullptr);
        const qint64 trainMs = timer.restart();
        const auto probability = classify(*set, trained.model);
        qInfo("features %lld ms, training %lld ms (%d epochs, %.1f %% right on the strokes), classifying %lld ms", featureMs, trainMs, trained.epochs,
              100 * trained.accuracy, timer.elapsed());
        QVERIFY(trained.accuracy > 0.98);
        const Scores s = score(*probability, [&](std::size_t i) { return isBrain(*volume, i, kSize); });
        // The blur mixes the brain's outer two voxels with the shell (900 HU): no classifier of
        // values keeps those, so recall counts the brain's unmixed voxels (within 3 HU of 30 HU
        // before the noise). Accuracy alone would pass a classifier that keeps nothing: the brain
        // is 1 % of the voxels.
        const Scores pure = score(*probability, [&](std::size_t i) { return isPureBrain(*volume, i, kSize); });
        qInfo("brain: accuracy %.4f, precision %.3f, IoU %.3f; unmixed brain kept %.3f", s.accuracy, s.precision, s.iou, pure.recall);
        QVERIFY(s.accuracy >= 0.95);
        QVERIFY(pure.recall >= 0.95);
        QVERIFY(s.precision >= 0.9);

        // Make TF: the nearest 1D TF; the brain's values are also those of the body's blurred
        // fat-to-soft-tissue edge, which only a 2D TF (value x gradient) leaves out. The 2D
        // designer is not loaded here, so the fit says so and gives the 1D TF (the CLI test
        // measures the 2D fit with the plugins loaded).
        const FittedEither fit = fitTransferFunction(volume, &store, *probability, QColor(230, 120, 60), 0.8);
        qInfo("fitted 1D TF: IoU %.3f with the classification, %d opaque bins; 2D: %s", fit.iou1d, fit.best.opaqueBins, qPrintable(fit.why2d));
        QCOMPARE(fit.best.tf->kind(), QStringLiteral("tf1d"));
        QVERIFY(fit.iou1d > 0.3);
        QCOMPARE(fit.iou2d, 0.0);
        QVERIFY(fit.why2d.contains(QStringLiteral("2D designer")));

        // A new stroke retrains from the last model: fewer epochs, as good.
        StrokeMask more = strokes;
        more.dab(*volume, QVector3D(float(voxelOf(0.3, kSize)), float(voxelOf(0.12, kSize)), float(voxelOf(-0.3, kSize))), 2, 4.0, kKeep, nullptr);
        timer.restart();
        const TrainingResult again = train(*volume, *set, more.voxelsOf(kKeep), more.voxelsOf(kHide), &trained.model);
        qInfo("retraining from the last model: %lld ms, %d epochs, %.1f %% right", timer.elapsed(), again.epochs, 100 * again.accuracy);
        QVERIFY(again.epochs < trained.epochs);
        QVERIFY(again.accuracy > 0.98);
    }

    void phantomSoftTissueAndItsNearestTf() {
        // The body's soft tissue: a third of the volume, so accuracy over the whole volume
        // measures something; the nearest 1D TF agrees with the classification.
        const std::shared_ptr<const Volume> volume = SamplePhantom::create(kSize);
        const StrokeMask strokes = phantomSoftTissueStrokes(*volume, kSize);
        QVERIFY(double(strokes.keepCount() + strokes.hideCount()) < 0.01 * double(volume->voxelCount()));
        DerivedData store;
        store.reset(volume);
        const auto set = voxelFeatures(&store, volume, defaultFeatures(*volume, false));
        const TrainingResult trained = train(*volume, *set, strokes.voxelsOf(kKeep), strokes.voxelsOf(kHide), nullptr);
        const auto probability = classify(*set, trained.model);
        std::size_t soft = 0;
        const Scores s = score(*probability, [&](std::size_t i) {
            const bool is = materialOf(*volume, i, kSize) == SamplePhantom::kSoftTissue;
            soft += is;
            return is;
        });
        qInfo("soft tissue (%.0f %% of the volume): accuracy %.4f, recall %.3f, precision %.3f", 100.0 * double(soft) / double(volume->voxelCount()),
              s.accuracy, s.recall, s.precision);
        QVERIFY(s.accuracy >= 0.95);
        const FittedTransferFunction fit = fitTransferFunction1D(*volume, *probability, QColor(230, 120, 60), 0.8);
        qInfo("fitted 1D TF: IoU %.3f with the classification, %d opaque bins", fit.iou, fit.opaqueBins);
        QVERIFY(fit.iou >= 0.8);
    }

    void theModelIsReusedOnAnotherGrid() {
        const std::shared_ptr<const Volume> volume = SamplePhantom::create(kSize);
        const StrokeMask strokes = phantomStrokes(*volume, kSize);
        const auto set = voxelFeatures(nullptr, volume, defaultFeatures(*volume, false));
        const TrainingResult trained = train(*volume, *set, strokes.voxelsOf(kKeep), strokes.voxelsOf(kHide), nullptr);
        // The TF's JSON round-trips byte for byte and rebuilds the model exactly.
        registerClassifierKind();
        const ClassifierTransferFunction tf(trained.model, QColor(200, 100, 50), 0.7);
        const QByteArray json = QJsonDocument(tf.toJson()).toJson(QJsonDocument::Compact);
        QString why;
        const auto back = TransferFunction::fromJson(tf.toJson(), &why);
        QVERIFY2(back, qPrintable(why));
        QVERIFY(back->equals(tf));
        QCOMPARE(QJsonDocument(back->toJson()).toJson(QJsonDocument::Compact), json);
        // Another volume of the modality (a finer grid): the TF prepares its own classification,
        // with the saved normalisation, and draws it.
        constexpr int other = 96;
        const std::shared_ptr<const Volume> second = SamplePhantom::create(other);
        DerivedData store;
        store.reset(second);
        QVERIFY(!back->classify({*second, &store}).isDrawable());
        back->prepare({second, &store, nullptr});
        const Classification c = back->classify({*second, &store});
        QVERIFY2(c.isDrawable(), qPrintable(c.refusal()));
        QVERIFY(c.validate(*second).isEmpty());
        const auto probability = store.find<DerivedField>(probabilityKey(trained.model));
        QVERIFY(probability);
        const Scores s = score(*probability, [&](std::size_t i) { return isBrain(*second, i, other); });
        const Scores pure = score(*probability, [&](std::size_t i) { return isPureBrain(*second, i, other); });
        qInfo("reused on %d^3: accuracy %.4f, precision %.3f; unmixed brain kept %.3f", other, s.accuracy, s.precision, pure.recall);
        QVERIFY(s.accuracy >= 0.95);
        QVERIFY(pure.recall >= 0.9);
        QVERIFY(s.precision >= 0.8);
        // A damaged model is refused with the reason.
        QJsonObject broken = tf.toJson();
        QJsonObject model = broken.value("model").toObject();
        model.insert("w1", QJsonArray{1, 2, 3});
        broken.insert("model", model);
        QVERIFY(!TransferFunction::fromJson(broken, &why));
        QVERIFY(why.contains(QStringLiteral("damaged")));
        TransferFunction::unregisterKind(ClassifierTransferFunction::kindName());
    }

    void ctStrokesOnTwoSlicesSeparateSoftTissueAndSkull() {
        TFD_REQUIRE_FILE(tfd::test::philipsCtFolder(), "tests/data/real");
        const auto volume = openCt();
        QVERIFY(volume);
        const auto& d = volume->dimensions();
        const ScalarField& hu = volume->primary();
        // The Philips scan is a head phantom: a skull around air with soft-tissue inserts (60 to
        // 100 HU), the "brain" here. Two slices through the inserts; strokes placed as a user
        // places them: discs on inserts (an area of soft-tissue values), and on the skull where a
        // line from the centre first meets bone.
        StrokeMask strokes(d);
        for (const int z : {d[2] / 2 - 2, d[2] / 2 + 2}) {
            auto soft = [&](int x, int y) {
                for (int j = -6; j <= 6; ++j)
                    for (int i = -6; i <= 6; ++i) {
                        const double v = hu.value(volume->index(x + i, y + j, z));
                        if (v < 30 || v > 200) return false;
                    }
                return true;
            };
            int inserts = 0;
            for (int y = d[1] / 4; y < 3 * d[1] / 4 && inserts < 6; y += 12)
                for (int x = d[0] / 4; x < 3 * d[0] / 4 && inserts < 6; x += 12)
                    if (soft(x, y)) {
                        strokes.dab(*volume, QVector3D(float(x), float(y), float(z)), 2, 2.5, kKeep, nullptr);
                        ++inserts;
                    }
            const int cx = d[0] / 2, cy = d[1] / 2;
            for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
                int x = cx, y = cy;
                while (x > 0 && y > 0 && x < d[0] - 1 && y < d[1] - 1 && hu.value(volume->index(x, y, z)) < 600) {
                    x += dx;
                    y += dy;
                }
                strokes.dab(*volume, QVector3D(float(x + 2 * dx), float(y + 2 * dy), float(z)), 2, 2.5, kHide, nullptr);
            }
        }
        qInfo("CT %d x %d x %d: painted %zu keep, %zu hide voxels", d[0], d[1], d[2], strokes.keepCount(), strokes.hideCount());
        std::size_t keepInBrainRange = 0;
        std::vector<double> keptHu;
        for (std::size_t i : strokes.voxelsOf(kKeep)) {
            keepInBrainRange += hu.value(i) >= 0 && hu.value(i) <= 200;
            keptHu.push_back(hu.value(i));
        }
        // The HU window of what was painted (the inserts differ: one is near water and not
        // painted): its 1st to 99th percentile, widened by 10 HU.
        std::sort(keptHu.begin(), keptHu.end());
        const double low = keptHu[keptHu.size() / 100] - 10, high = keptHu[keptHu.size() * 99 / 100] + 10;
        qInfo("the painted inserts' window: %.0f to %.0f HU", low, high);
        QVERIFY2(keepInBrainRange > strokes.keepCount() * 9 / 10, "the keep strokes are not on soft tissue");
        QVERIFY(strokes.hideCount() > 0);
        DerivedData store;
        store.reset(volume);
        const auto set = voxelFeatures(&store, volume, defaultFeatures(*volume, false));
        const TrainingResult trained = train(*volume, *set, strokes.voxelsOf(kKeep), strokes.voxelsOf(kHide), nullptr);
        const auto probability = classify(*set, trained.model);
        qInfo("trained: %.1f %% right on the strokes", 100 * trained.accuracy);
        // Inside the head (above -200 HU): the painted window kept, bone hidden, as HU thresholds say.
        std::size_t inside = 0, agree = 0, boneKept = 0, bone = 0;
        const std::uint16_t half = probability->quantise(0.5f);
        for (std::size_t i = 0; i < volume->voxelCount(); ++i) {
            const double v = hu.value(i);
            if (v < -200) continue;
            ++inside;
            const bool kept = probability->words()[i] > half;
            agree += kept == (v >= low && v <= high);
            if (v >= 300) {
                ++bone;
                boneKept += kept;
            }
        }
        const double agreement = double(agree) / double(inside);
        qInfo("agreement with the painted window inside the head: %.3f; bone kept: %.4f", agreement, double(boneKept) / double(bone));
        QVERIFY(agreement >= 0.9);
        // The nearest 1D TF: the inserts. HU band also holds the skull.s blurred faces, which it cannot leave out.
        const FittedTransferFunction fit = fitTransferFunction1D(*volume, *probability, QColor(230, 120, 60), 0.8);
        qInfo("fitted 1D TF: IoU %.3f, %d opaque bins", fit.iou, fit.opaqueBins);
        QVERIFY(fit.iou >= 0.5);
        QVERIFY(double(boneKept) / double(bone) < 0.02);
    }
};

QTEST_GUILESS_MAIN(TestPaint)
#include "test_paint.moc"
