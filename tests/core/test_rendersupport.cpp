// The renderers' CPU-side parts, against brute force or analytic references: the texture a volume
// is uploaded as (box-filtered when over the GPU limits), the min/max block grid and its occupancy
// for empty-space skipping, gradient normals, lighting settings, and the camera (angles against an
// independent lookAt, the trackball, standard views in patient LPS).

#include "tfd/RenderSupport.h"
#include "tfd/TransferFunction1D.h"
#include "tfd/ViewState.h"

#include <QJsonArray>
#include <QTest>

#include <cmath>
#include <random>

using namespace tfd;

namespace {

std::shared_ptr<Volume> randomVolume(Volume::Dimensions dims, unsigned seed) {
    auto v = std::make_shared<Volume>(dims);
    auto& f = v->addField(QStringLiteral("v"), ScalarType::UInt16);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> value(0, 65535);
    auto* d = f.as<std::uint16_t>();
    for (std::size_t i = 0; i < v->voxelCount(); ++i) d[i] = std::uint16_t(value(rng));
    d[0] = 0;
    d[1] = 65535;  // the full range, so normalisation is the identity
    return v;
}

bool fuzzyEqual(const QMatrix4x4& a, const QMatrix4x4& b, float tolerance = 1e-4f) {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            if (std::abs(a(r, c) - b(r, c)) > tolerance * std::max(1.f, std::abs(b(r, c)))) return false;
    return true;
}

QVector3D rotate(const Camera& c, const QVector3D& v) { return c.rotationMatrix().mapVector(v); }

}  // namespace

class TestRenderSupport : public QObject {
    Q_OBJECT
private slots:
    void textureWithinLimitsIsTheNormalisedField() {
        auto v = randomVolume({9, 7, 5}, 1);
        const auto t = TextureVolume::make(*v, 64, 1u << 20);
        QVERIFY(!t.downsampled());
        QVERIFY(t.notice.isEmpty());
        QCOMPARE(t.data, v->primary().normalised16());
    }

    void textureOverTheLimitsIsBoxFiltered() {
        auto v = randomVolume({10, 9, 4}, 2);
        v->setSpacing({1.0, 2.0, 3.0});
        const auto t = TextureVolume::make(*v, 4, 1u << 20);
        QCOMPARE(t.factor, (std::array<int, 3>{3, 3, 1}));
        QCOMPARE(t.dims, (Volume::Dimensions{4, 3, 4}));
        QVERIFY(t.notice.contains(QLatin1String("10 x 9 x 4")));
        // The texture spans the same box.
        QCOMPARE(t.spacing.x() * 4.f, 10.f);
        QCOMPARE(t.spacing.y() * 3.f, 18.f);
        const auto& src = v->primary().normalised16();
        for (int z = 0; z < 4; ++z)
            for (int y = 0; y < 3; ++y)
                for (int x = 0; x < 4; ++x) {
                    double sum = 0;
                    int n = 0;
                    for (int j = y * 3; j < std::min(9, y * 3 + 3); ++j)
                        for (int i = x * 3; i < std::min(10, x * 3 + 3); ++i, ++n) sum += src[v->index(i, j, z)];
                    QCOMPARE(int(t.data[std::size_t(x + 4 * (y + 3 * z))]), int(std::lround(sum / n)));
                }
        // A voxel budget halves the finest axis first.
        const auto b = TextureVolume::make(*v, 64, 200);
        QVERIFY(b.dims[0] * b.dims[1] * b.dims[2] <= 200);
        QCOMPARE(b.factor[0], 2);
        QCOMPARE(b.factor[2], 1);
    }

    // A field read in its own type (int16 over a CT's range, uint8, float): the texel map, the
    // block ranges and the box filter agree with what the normalised words give.
    void ownTypeReadsAgreeWithTheNormalisedWords_data() {
        QTest::addColumn<int>("type");
        for (ScalarType t : {ScalarType::Int16, ScalarType::UInt8, ScalarType::UInt16, ScalarType::Float32})
            QTest::newRow(qPrintable(scalarTypeName(t))) << int(t);
    }

    void ownTypeReadsAgreeWithTheNormalisedWords() {
        QFETCH(int, type);
        const ScalarType t = ScalarType(type);
        const Volume::Dimensions dims{19, 11, 8};
        auto v = std::make_shared<Volume>(dims);
        ScalarField& f = v->addField(QStringLiteral("v"), t);
        std::mt19937 rng(7);
        const double lo = t == ScalarType::UInt8 ? 3 : t == ScalarType::Int16 ? -1024 : 100, hi = t == ScalarType::UInt8 ? 250 : 3071;
        std::uniform_real_distribution<double> value(lo, hi);
        for (std::size_t i = 0; i < v->voxelCount(); ++i) {
            const double x = std::round(value(rng));
            switch (t) {
                case ScalarType::Int16: f.as<std::int16_t>()[i] = std::int16_t(x); break;
                case ScalarType::UInt8: f.as<std::uint8_t>()[i] = std::uint8_t(x); break;
                case ScalarType::UInt16: f.as<std::uint16_t>()[i] = std::uint16_t(x); break;
                default: f.as<float>()[i] = float(x) + 0.25f; break;
            }
        }
        // The texel GL samples (c / 255, c / 65535, c / 32767), mapped back, is the normalisation.
        const NativeTexels native = NativeTexels::of(f);
        QCOMPARE(native.format == NativeTexels::Format::None, t == ScalarType::Float32);
        const ValueRange r = f.range();
        if (native.format != NativeTexels::Format::None) {
            const double full = t == ScalarType::UInt8 ? 255.0 : t == ScalarType::UInt16 ? 65535.0 : 32767.0;
            for (std::size_t i = 0; i < v->voxelCount(); i += 97) {
                const double texel = f.value(i) / full;
                QVERIFY(std::abs(texel * native.scale + native.offset - (f.value(i) - r.min) / r.span()) < 1e-5);
            }
        }
        const BlockRanges fromField = BlockRanges::compute(f, dims, 4);
        const TextureVolume boxed = TextureVolume::make(*v, f, 8, 1u << 20);
        QCOMPARE(f.cacheBytes(), std::size_t(0));  // neither made the normalised copy
        const auto& words = f.normalised16();
        const BlockRanges fromWords = BlockRanges::compute(words.data(), dims, 4);
        QCOMPARE(fromField.blockCount(), fromWords.blockCount());
        for (std::size_t b = 0; b < fromWords.blockCount(); ++b) {
            // Rounded outwards: never narrower than the words' range, at most a word wider.
            QVERIFY(fromField.min(b) <= fromWords.min(b) && fromWords.min(b) - fromField.min(b) <= 1);
            QVERIFY(fromField.max(b) >= fromWords.max(b) && fromField.max(b) - fromWords.max(b) <= 1);
        }
        QCOMPARE(boxed.data, TextureVolume::make(*v, words.data(), 8, 1u << 20).data);
        QVERIFY(boxed.downsampled());
        // Normals from the field's own values point the way the words' do.
        const auto a = gradientNormals(f, dims, QVector3D(1, 1, 1)), n = gradientNormals(words.data(), dims, QVector3D(1, 1, 1));
        int off = 0;
        for (std::size_t i = 0; i < a.size(); ++i) off = std::max(off, std::abs(int(a[i]) - int(n[i])));
        QVERIFY2(off <= 2, qPrintable(QString::number(off)));
        // Slab by slab (as the renderer uploads them), the same bytes as the whole volume's.
        std::vector<std::uint8_t> slabs;
        for (int z = 0; z < dims[2]; z += 3) {
            const auto part = gradientNormals(f, dims, QVector3D(1, 1, 1), z, std::min(z + 3, dims[2]));
            QCOMPARE(part.size(), std::size_t(dims[0] * dims[1] * (std::min(z + 3, dims[2]) - z) * 4));
            slabs.insert(slabs.end(), part.begin(), part.end());
        }
        QCOMPARE(slabs, a);
    }

    void blockRangesCoverTheirVoxelsAndApron() {
        auto v = randomVolume({19, 11, 8}, 3);
        const auto& d = v->primary().normalised16();
        const auto r = BlockRanges::compute(d.data(), v->dimensions(), 4);
        QCOMPARE(r.blocks(), (std::array<int, 3>{5, 3, 2}));
        for (int bz = 0; bz < 2; ++bz)
            for (int by = 0; by < 3; ++by)
                for (int bx = 0; bx < 5; ++bx) {
                    std::uint16_t lo = 65535, hi = 0;
                    for (int z = bz * 4; z <= std::min(7, bz * 4 + 4); ++z)
                        for (int y = by * 4; y <= std::min(10, by * 4 + 4); ++y)
                            for (int x = bx * 4; x <= std::min(18, bx * 4 + 4); ++x) {
                                lo = std::min(lo, d[v->index(x, y, z)]);
                                hi = std::max(hi, d[v->index(x, y, z)]);
                            }
                    const std::size_t i = std::size_t(bx + 5 * (by + 3 * bz));
                    QCOMPARE(r.min(i), lo);
                    QCOMPARE(r.max(i), hi);
                }
    }

    void occupancyMarksBlocksWhereTheTfHasOpacity() {
        // Two blocks: one with values in the lower quarter, one in the upper quarter; a TF opaque
        // only in the upper half.
        Volume v({16, 8, 8});
        auto& f = v.addField(QStringLiteral("v"), ScalarType::UInt16);
        auto* data = f.as<std::uint16_t>();
        for (int z = 0; z < 8; ++z)
            for (int y = 0; y < 8; ++y)
                for (int x = 0; x < 16; ++x) data[v.index(x, y, z)] = x < 8 ? std::uint16_t(1000 + x) : std::uint16_t(60000);
        data[0] = 0;
        const auto r = BlockRanges::compute(f.as<std::uint16_t>(), v.dimensions(), 8);
        TransferFunction1D tf(ValueRange{0, 65535});
        tf.setPoints({{32000, {1, 1, 1, 0}}, {33000, {1, 1, 1, 0.5f}}, {65535, {1, 1, 1, 0.5f}}});
        const auto m = TableMapping::of(tf.range(), tf.tableSize(), ValueRange{0, 65535});
        auto occupied = r.occupancy(tf.table(), m.scale, m.offset);
        // Block 0's apron reaches x = 8 (60000): it is occupied; a block of low values alone is not.
        QCOMPARE(int(occupied[0]), 255);
        QCOMPARE(int(occupied[1]), 255);
        const auto narrow = BlockRanges::compute(f.as<std::uint16_t>(), v.dimensions(), 4);
        occupied = narrow.occupancy(tf.table(), m.scale, m.offset);
        QCOMPARE(int(occupied[0]), 0);  // x 0..4: values 0..1004
        QCOMPARE(int(occupied[3]), 255);
        tf.setPoints({});
        for (auto o : narrow.occupancy(tf.table(), m.scale, m.offset)) QCOMPARE(int(o), 0);
    }

    void distanceToOccupiedIsTheChessboardDistance() {
        // Against brute force on random grids (a 13 x 9 x 7 block grid with sparse occupied
        // blocks, so distances grow past 1), including the grid without any occupied block.
        Volume::Dimensions dims{13 * 4, 9 * 4, 7 * 4};
        std::vector<std::uint16_t> data(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]), 0);
        const auto r = BlockRanges::compute(data.data(), dims, 4);
        QCOMPARE(r.blocks(), (std::array<int, 3>{13, 9, 7}));
        std::mt19937 random(7);
        for (int trial = 0; trial < 4; ++trial) {
            std::vector<std::uint8_t> occupied(r.blockCount(), 0);
            if (trial > 0)
                for (auto& o : occupied) o = random() % (trial * 12) == 0 ? 255 : 0;
            const auto d = r.distanceToOccupied(occupied);
            QCOMPARE(d.size(), occupied.size());
            for (int z = 0; z < 7; ++z)
                for (int y = 0; y < 9; ++y)
                    for (int x = 0; x < 13; ++x) {
                        int best = 255;
                        for (int oz = 0; oz < 7; ++oz)
                            for (int oy = 0; oy < 9; ++oy)
                                for (int ox = 0; ox < 13; ++ox)
                                    if (occupied[std::size_t(ox + 13 * (oy + 9 * oz))])
                                        best = std::min(best, std::max({std::abs(x - ox), std::abs(y - oy), std::abs(z - oz)}));
                        QCOMPARE(int(d[std::size_t(x + 13 * (y + 9 * z))]), best);
                    }
            if (trial == 3) QVERIFY(*std::max_element(d.begin(), d.end()) >= 3);  // sparse enough to test chains
        }
        // A mask of the wrong size skips nothing.
        for (auto v : r.distanceToOccupied({})) QCOMPARE(int(v), 0);
    }

    void gradientNormalsOfARamp() {
        // v = 100 x + 50 z with spacing (1, 1, 2): the gradient per mm is (100, 0, 25).
        Volume::Dimensions dims{6, 5, 4};
        std::vector<std::uint16_t> data(6 * 5 * 4);
        for (int z = 0; z < 4; ++z)
            for (int y = 0; y < 5; ++y)
                for (int x = 0; x < 6; ++x) data[std::size_t(x + 6 * (y + 5 * z))] = std::uint16_t(100 * x + 50 * z);
        const auto n = gradientNormals(data.data(), dims, QVector3D(1, 1, 2));
        const QVector3D expected = QVector3D(100, 0, 25).normalized();
        for (std::size_t i = 0; i < data.size(); ++i) {
            const QVector3D got(float(n[i * 4]) / 127.5f - 1.f, float(n[i * 4 + 1]) / 127.5f - 1.f, float(n[i * 4 + 2]) / 127.5f - 1.f);
            QVERIFY((got - expected).length() < 0.02f);
            QCOMPARE(int(n[i * 4 + 3]), 255);
        }
        std::vector<std::uint16_t> flat(data.size(), 7);
        const auto z = gradientNormals(flat.data(), dims, QVector3D(1, 1, 1));
        QCOMPARE(int(z[3]), 0);
    }

    void lightingRoundTripsAndRejectsNonsense() {
        Lighting l = Lighting::preset(LightPreset::Studio);
        l.ambient = 0.1f;
        l.specular = 0.7f;
        l.shininess = 80.f;
        l.followsCamera = false;
        l.light(LightRole::Back).warmth = 0.9f;
        QCOMPARE(Lighting::fromJson(l.toJson()), l);
        QCOMPARE(l.matchingPreset(), std::nullopt);
        QCOMPARE(Lighting::preset(LightPreset::Flat).matchingPreset(), std::optional(LightPreset::Flat));
        QCOMPARE(Lighting{}.matchingPreset(), std::optional(LightPreset::Default));
        const Lighting bad = Lighting::fromJson(
            QJsonObject{{"ambient", -3},
                        {"shininess", 1e9},
                        {"lights", QJsonArray{QJsonObject{{"intensity", 50}}, QJsonObject{}, QJsonObject{}, QJsonObject{}}}});
        QCOMPARE(bad.ambient, 0.f);
        QCOMPARE(bad.shininess, 512.f);
        QCOMPARE(bad.light(LightRole::Key).intensity, 2.f);
        // Settings from before the kit: a light fixed to the volume from "direction" is the key
        // light, fixed to the volume, pointing there.
        const Lighting old = Lighting::fromJson(QJsonObject{{"headlight", false}, {"direction", QJsonArray{0, -1, 1}}});
        QVERIFY(!old.followsCamera && !old.light(LightRole::Head).enabled && old.light(LightRole::Key).enabled);
        const auto resolved = old.resolve(QMatrix4x4());
        QCOMPARE(int(resolved.size()), 1);
        QVERIFY((resolved[0].toLight - QVector3D(0, -1, 1).normalized()).length() < 1e-5f);
    }

    // The kit's lights: the head light at the eye; a camera light at azimuth 90 comes from the
    // view's right whatever the camera; warmth tints cool to warm through white.
    void lightKitResolvesForTheCamera() {
        Lighting l = Lighting::preset(LightPreset::Studio);
        Camera cam;
        cam.azimuth = 70.f;
        cam.elevation = -10.f;
        l.light(LightRole::Key).azimuth = 90.f;
        l.light(LightRole::Key).elevation = 0.f;
        const auto lights = l.resolve(cam.rotationMatrix());
        QCOMPARE(int(lights.size()), 4);
        const QVector3D right = cam.rotationMatrix().inverted().mapVector(QVector3D(1, 0, 0));
        QVERIFY((lights[0].toLight - right).length() < 1e-5f);
        QVERIFY(lights[3].atEye);
        QCOMPARE(Light{}.colour(), QVector3D(1, 1, 1));
        Light warm{true, 0, 0, 1, 1}, cool{true, 0, 0, 1, 0};
        QVERIFY(warm.colour().x() > warm.colour().z());
        QVERIFY(cool.colour().z() > cool.colour().x());
        Light off = warm;
        off.enabled = false;
        l.light(LightRole::Key) = off;
        QCOMPARE(int(l.resolve(cam.rotationMatrix()).size()), 3);
    }

    void cameraAnglesMatchALookAt() {
        // The angles against an independent construction: lookAt from the eye on the sphere.
        for (float az : {0.f, 30.f, -75.f, 160.f})
            for (float el : {-60.f, 0.f, 20.f, 80.f}) {
                Camera c;
                c.azimuth = az;
                c.elevation = el;
                c.pan = QVector2D(0.1f, -0.2f);
                QMatrix4x4 look;
                look.lookAt(c.eyePosition(10.f), QVector3D(0, 0, 0), QVector3D(0, 1, 0));
                QMatrix4x4 panning;
                panning.translate(1.f, -2.f, 0.f);
                const QMatrix4x4 reference = panning * look * QMatrix4x4(1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1);
                QVERIFY2(fuzzyEqual(c.viewMatrix(10.f), reference), qPrintable(QStringLiteral("az %1 el %2").arg(az).arg(el)));
            }
    }

    void trackballComposesRotationsInTheViewFrame() {
        Camera c;
        std::mt19937 rng(5);
        std::uniform_real_distribution<float> angle(-40.f, 40.f);
        for (int i = 0; i < 50; ++i) {
            const QQuaternion q = QQuaternion::fromEulerAngles(angle(rng), angle(rng), angle(rng));
            QMatrix4x4 qm;
            qm.rotate(q);
            const QMatrix4x4 expected = qm * c.rotationMatrix();
            c.rotateInView(q);
            QVERIFY(fuzzyEqual(c.rotationMatrix(), expected, 2e-3f));
            QVERIFY(c.elevation >= -90.f && c.elevation <= 90.f);
        }
        // Through the pole: straight down, then on.
        Camera top;
        top.elevation = 89.f;
        QMatrix4x4 before = top.rotationMatrix();
        const QQuaternion up = QQuaternion::fromAxisAndAngle(1, 0, 0, 2.f);
        QMatrix4x4 um;
        um.rotate(up);
        top.rotateInView(up);
        QVERIFY(fuzzyEqual(top.rotationMatrix(), um * before, 2e-3f));
    }

    void homeCameraStandsThePatientUp() {
        QCOMPARE(Camera::home({1, 0, 0, 0, 1, 0, 0, 0, 1}), Camera{});
        // A sagittal grid: superior still points up the screen, the front half faces the viewer,
        // and the turn is the default camera's (the same angles between the views).
        const std::array<double, 9> sagittal{0, 0, 1, -1, 0, 0, 0, -1, 0};
        const Camera c = Camera::home(sagittal);
        auto grid = [&](QVector3D lps) {
            return QVector3D(float(sagittal[0] * lps.x() + sagittal[3] * lps.y() + sagittal[6] * lps.z()),
                             float(sagittal[1] * lps.x() + sagittal[4] * lps.y() + sagittal[7] * lps.z()),
                             float(sagittal[2] * lps.x() + sagittal[5] * lps.y() + sagittal[8] * lps.z()));
        };
        const Camera lps;
        for (const QVector3D& axis : {QVector3D(1, 0, 0), QVector3D(0, 1, 0), QVector3D(0, 0, 1)})
            QVERIFY((rotate(c, grid(axis)) - rotate(lps, axis)).length() < 1e-4f);
    }

    void standardViewsLookFromThePatientSide() {
        const std::array<double, 9> identity{1, 0, 0, 0, 1, 0, 0, 0, 1};
        // Grid axes as a sagittal acquisition lays them: i = -P (anterior), j = -S, k = L.
        const std::array<double, 9> sagittal{0, 0, 1, -1, 0, 0, 0, -1, 0};
        for (const auto& d : {identity, sagittal}) {
            auto grid = [&](QVector3D lps) {  // an LPS direction in grid coordinates: D^T v
                return QVector3D(float(d[0] * lps.x() + d[3] * lps.y() + d[6] * lps.z()), float(d[1] * lps.x() + d[4] * lps.y() + d[7] * lps.z()),
                                 float(d[2] * lps.x() + d[5] * lps.y() + d[8] * lps.z()));
            };
            const QVector3D L(1, 0, 0), P(0, 1, 0), S(0, 0, 1);
            struct Case {
                StandardView view;
                QVector3D towardsViewer, up, right;
            };
            // The viewer's right: the patient's left seen from the front, their right from behind.
            for (const Case& k :
                 {Case{StandardView::Anterior, -P, S, L}, Case{StandardView::Posterior, P, S, -L}, Case{StandardView::Left, L, S, P},
                  Case{StandardView::Right, -L, S, -P}, Case{StandardView::Superior, S, -P, -L}, Case{StandardView::Inferior, -S, -P, L}}) {
                Camera c;
                c.zoom = 1.7f;
                c.setStandardView(k.view, d);
                QCOMPARE(c.zoom, 1.7f);
                QVERIFY((rotate(c, grid(k.towardsViewer)) - QVector3D(0, 0, 1)).length() < 1e-4f);
                QVERIFY((rotate(c, grid(k.up)) - QVector3D(0, 1, 0)).length() < 1e-4f);
                QVERIFY((rotate(c, grid(k.right)) - QVector3D(1, 0, 0)).length() < 1e-4f);
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestRenderSupport)
#include "test_rendersupport.moc"
