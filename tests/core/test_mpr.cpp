// MPR geometry and window/level: a known voxel appears at the right pixel in each orientation,
// for an axial grid and for a grid stored in another order, and values map to grey as DICOM's
// window formula says.
#include "tfd/Mpr.h"

#include <QTest>

using namespace tfd;

namespace {

// 10 x 12 x 14 voxels, zero but for one bright voxel.
std::shared_ptr<Volume> volumeWithVoxel(const Volume::Matrix3& direction, const Mpr::Voxel& bright) {
    auto v = std::make_shared<Volume>(Volume::Dimensions{10, 12, 14});
    auto& f = v->addField(QStringLiteral("v"), ScalarType::Int16);
    f.as<std::int16_t>()[v->index(bright[0], bright[1], bright[2])] = 1000;
    v->setDirection(direction);
    v->setSpacing({0.5, 0.75, 2.0});
    return v;
}

QPoint brightestPixel(const QImage& image) {
    QPoint best;
    int value = -1;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (qGray(image.pixel(x, y)) > value) value = qGray(image.pixel(x, y)), best = {x, y};
    return best;
}

}  // namespace

class TestMpr : public QObject {
    Q_OBJECT
private slots:
    void axialGridInRadiologicalConvention() {
        const Mpr::Voxel bright{3, 4, 5};
        auto v = volumeWithVoxel({1, 0, 0, 0, 1, 0, 0, 0, 1}, bright);  // LPS-aligned, slices along z
        // Axial: x = grid x (patient left to the right), y = grid y (posterior down), slices along z.
        QCOMPARE(Mpr::sliceCount(*v, Mpr::Plane::Axial), 14);
        QCOMPARE(Mpr::imageSize(*v, Mpr::Plane::Axial), QSize(10, 12));
        QImage axial = Mpr::render(*v, Mpr::Plane::Axial, 5, 500, 1000);
        QCOMPARE(brightestPixel(axial), QPoint(3, 4));
        QCOMPARE(Mpr::pixelOf(*v, Mpr::Plane::Axial, bright), QPoint(3, 4));
        // Coronal: x = grid x, y = superior at the top, so z is flipped; slices along y.
        QCOMPARE(Mpr::sliceOf(*v, Mpr::Plane::Coronal, bright), 4);
        QCOMPARE(brightestPixel(Mpr::render(*v, Mpr::Plane::Coronal, 4, 500, 1000)), QPoint(3, 13 - 5));
        // Sagittal: x = grid y (posterior to the right), y = flipped z; slices along x.
        QCOMPARE(Mpr::sliceOf(*v, Mpr::Plane::Sagittal, bright), 3);
        QCOMPARE(brightestPixel(Mpr::render(*v, Mpr::Plane::Sagittal, 3, 500, 1000)), QPoint(4, 13 - 5));
        // Physical proportions: axial pixels are 0.5 x 0.75 mm.
        QCOMPARE(Mpr::pixelAspect(*v, Mpr::Plane::Axial), 0.5 / 0.75);
        // And back from a pixel to the voxel.
        QCOMPARE(Mpr::voxelAt(*v, Mpr::Plane::Sagittal, 3, QPoint(4, 8)), bright);
    }

    // Thick slabs: a bright voxel 3 slices away shows in a slab MIP that reaches it (spacing 2 mm
    // along z: 3 slices need a 12 mm slab) and not in a 10 mm one; MinIP and mean of a ramp.
    void thickSlabsProjectTheSlicesAround() {
        const Mpr::Voxel bright{3, 4, 8};
        auto v = volumeWithVoxel({1, 0, 0, 0, 1, 0, 0, 0, 1}, bright);
        Mpr::Slab slab{Mpr::SlabMode::Maximum, 12.0};
        QCOMPARE(Mpr::slabSlices(*v, Mpr::Plane::Axial, 5, slab), (std::pair<int, int>{2, 8}));
        const QImage reaches = Mpr::render(*v, Mpr::Plane::Axial, 5, 500, 1000, 0, slab);
        QCOMPARE(brightestPixel(reaches), QPoint(3, 4));
        QCOMPARE(qGray(reaches.pixel(3, 4)), 255);
        slab.thicknessMm = 10.0;  // 2 slices either side: 3 to 7
        QCOMPARE(qGray(Mpr::render(*v, Mpr::Plane::Axial, 5, 500, 1000, 0, slab).pixel(3, 4)), 0);
        // Clamped at the volume's ends.
        QCOMPARE(Mpr::slabSlices(*v, Mpr::Plane::Axial, 1, Mpr::Slab{Mpr::SlabMode::Mean, 40.0}), (std::pair<int, int>{0, 11}));
        // A ramp along z (value 100 z): MinIP, mean and MIP of slices 3..7 around 5.
        auto ramp = std::make_shared<Volume>(Volume::Dimensions{4, 4, 14});
        auto& f = ramp->addField(QStringLiteral("z"), ScalarType::Int16);
        for (int z = 0; z < 14; ++z)
            for (int i = 0; i < 16; ++i) f.as<std::int16_t>()[std::size_t(z) * 16 + std::size_t(i)] = std::int16_t(100 * z);
        ramp->setSpacing({1.0, 1.0, 2.0});
        auto greyOf = [&](Mpr::SlabMode mode) {
            // Window 0..1400 linear: grey = value * 255 / 1400 (within a level).
            return qGray(Mpr::render(*ramp, Mpr::Plane::Axial, 5, 700.5, 1401.0, 0, Mpr::Slab{mode, 10.0}).pixel(1, 1));
        };
        QVERIFY(std::abs(greyOf(Mpr::SlabMode::Minimum) - 300 * 255 / 1400) <= 1);
        QVERIFY(std::abs(greyOf(Mpr::SlabMode::Mean) - 500 * 255 / 1400) <= 1);
        QVERIFY(std::abs(greyOf(Mpr::SlabMode::Maximum) - 700 * 255 / 1400) <= 1);
        QVERIFY(std::abs(greyOf(Mpr::SlabMode::Off) - 500 * 255 / 1400) <= 1);
    }

    void sagittallyStoredGrid() {
        // A sagittal acquisition: grid x runs posterior (LPS y), grid y runs inferior (-z), the
        // slices (grid z) run toward the patient's left (LPS x). Columns of the matrix: the axes.
        const Volume::Matrix3 direction{0, 0, 1, 1, 0, 0, 0, -1, 0};
        const Mpr::Voxel bright{2, 7, 9};
        auto v = volumeWithVoxel(direction, bright);
        // Axial slices step along grid y (superior-inferior); patient left is grid z.
        const auto axial = Mpr::mapping(*v, Mpr::Plane::Axial);
        QCOMPARE(axial.sliceAxis, 1);
        QCOMPARE(axial.xAxis, 2);
        QCOMPARE(axial.yAxis, 0);
        QCOMPARE(brightestPixel(Mpr::render(*v, Mpr::Plane::Axial, 7, 500, 1000)), QPoint(9, 2));
        // Sagittal is the stored plane: x = grid x (posterior), y = grid y (already inferior down).
        const auto sagittal = Mpr::mapping(*v, Mpr::Plane::Sagittal);
        QCOMPARE(sagittal.sliceAxis, 2);
        QVERIFY(!sagittal.flipX && !sagittal.flipY);
        QCOMPARE(brightestPixel(Mpr::render(*v, Mpr::Plane::Sagittal, 9, 500, 1000)), QPoint(2, 7));
    }

    void windowLevelAsDicomSpecifies() {
        // Centre 40, width 400 (soft tissue): below -160 black, above 239 white, linear between.
        QCOMPARE(Mpr::grey(-161, 40, 400), 0);
        QCOMPARE(Mpr::grey(-160, 40, 400), 0);
        QCOMPARE(Mpr::grey(240, 40, 400), 255);
        QCOMPARE(Mpr::grey(39.5, 40, 400), 128);  // the window's middle
        QCOMPARE(Mpr::grey(139.5, 40, 400), 191);
        // MONOCHROME1 data is shown inverted.
        auto v = volumeWithVoxel({1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0});
        v->invertedDisplay = true;
        QCOMPARE(qGray(Mpr::render(*v, Mpr::Plane::Axial, 0, 500, 1000).pixel(0, 0)), 0);
        QCOMPARE(qGray(Mpr::render(*v, Mpr::Plane::Axial, 0, 500, 1000).pixel(5, 5)), 255);
        // Default window: the data's first preset, else the full range.
        QCOMPARE(Mpr::defaultWindow(*v).second, 1001.0);
        v->windows.push_back({40, 400, QStringLiteral("SOFT TISSUE")});
        QCOMPARE(Mpr::defaultWindow(*v), (std::pair<double, double>{40, 400}));
    }
};

QTEST_GUILESS_MAIN(TestMpr)
#include "test_mpr.moc"
