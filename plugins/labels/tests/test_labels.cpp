// Label maps against what is known by construction: a voxelised sphere whose smooth surface must
// lie on the analytic sphere, and whose render's silhouette must lie on the analytic circle (a
// staircase of voxel faces strays by up to sqrt(3)/2 voxel); the .seg.nrrd round trip with 3D
// Slicer's keys; labels on another grid placed by geometry; files that lie, refused by name; the
// TF kind's JSON, rows and surface; and the Philips head CT labelled by HU thresholds, rendered.
#include "LabelMapTransferFunction.h"
#include "LabelScenes.h"

#include "TestData.h"
#include "tfd/CpuRenderer.h"
#include "tfd/LabelMapIO.h"
#include "tfd/Presets.h"
#include "tfd/VolumeIO.h"

#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QMatrix4x4>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace tfd;
using namespace tfd::labels;
using namespace tfd::labels::test;

namespace {

// The trilinear membership of a surface at grid coordinates (voxel centres at integers), in [0, 1].
float membershipAt(const LabelSurface& s, double x, double y, double z) {
    const auto& d = s.dimensions();
    x = std::clamp(x, 0.0, double(d[0] - 1));
    y = std::clamp(y, 0.0, double(d[1] - 1));
    z = std::clamp(z, 0.0, double(d[2] - 1));
    const int x0 = std::min(int(x), d[0] - 2), y0 = std::min(int(y), d[1] - 2), z0 = std::min(int(z), d[2] - 2);
    const double tx = x - x0, ty = y - y0, tz = z - z0;
    double v = 0;
    for (int k = 0; k < 8; ++k) {
        const int dx = k & 1, dy = (k >> 1) & 1, dz = (k >> 2) & 1;
        const double w = (dx ? tx : 1 - tx) * (dy ? ty : 1 - ty) * (dz ? tz : 1 - tz);
        v += w * s.membership(std::size_t(x0 + dx) + std::size_t(d[0]) * (std::size_t(y0 + dy) + std::size_t(d[1]) * std::size_t(z0 + dz)));
    }
    return float(v / 255.0);
}

std::shared_ptr<const LabelSurface> prepared(const LabelMapTransferFunction& tf, const std::shared_ptr<Volume>& volume, DerivedData& derived) {
    tf.prepare({volume, &derived, nullptr});
    const auto labels = derived.find<DerivedField>(kLabelMapKey);
    return labels ? derived.find<LabelSurface>(tf.surfaceKey(*labels)) : nullptr;
}

// A scene's labels as the document holds them, every segment shown (the kind's default styles):
// the classification both renderers draw, or a refusal.
Classification classifiedScene(const SphereScene& scene, DerivedData& derived) {
    derived.reset(scene.volume);
    derived.insert(scene.volume, kLabelMapKey, scene.labels);
    const LabelMapTransferFunction tf = LabelMapTransferFunction::forSegments(segmentsOf(*scene.labels));
    if (!prepared(tf, scene.volume, derived)) return Classification::refused(QStringLiteral("no label surface was prepared"));
    return tf.classification({*scene.volume, &derived});
}

QString writeVolume(const Volume& v, const QString& path) {
    QString error;
    if (!VolumeIO::write(v, path, &error)) qWarning("%s", qPrintable(error));
    return path;
}

}  // namespace

class TestLabels : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString path(const QString& name) const { return m_dir.filePath(name); }

private slots:
    void initTestCase() { registerLabelMapKind(); }

    void theSmoothSurfaceOfAVoxelisedSphereLiesOnTheSphere() {
        const SphereScene scene = sphereScene(64, 20.3);
        std::vector<std::uint8_t> rows(65536, 0);
        rows[1] = 1;
        const auto surface = LabelSurface::build(*scene.labels, scene.volume->spacing(), rows);
        const double c = 31.5;
        // The radius at which the membership crosses one half, along 400 directions spread over the
        // sphere (a Fibonacci lattice), against the analytic radius; and where the voxels' own
        // faces are (the last voxel inside along the direction, plus half a voxel).
        double smooth = 0, blocky = 0;
        for (int k = 0; k < 400; ++k) {
            const double zc = 1.0 - (k + 0.5) / 200.0, rxy = std::sqrt(1 - zc * zc), phi = k * 2.39996322972865332;
            const double dx = rxy * std::cos(phi), dy = rxy * std::sin(phi), dz = zc;
            double lo = scene.radius - 3, hi = scene.radius + 3;
            for (int it = 0; it < 40; ++it) {
                const double mid = 0.5 * (lo + hi);
                (membershipAt(*surface, c + dx * mid, c + dy * mid, c + dz * mid) > 0.5f ? lo : hi) = mid;
            }
            smooth = std::max(smooth, std::abs(lo - scene.radius));
            double faces = 0;
            for (double t = 0; t < scene.radius + 3; t += 0.01) {
                const int x = int(std::lround(c + dx * t)), y = int(std::lround(c + dy * t)), z = int(std::lround(c + dz * t));
                if (scene.labels->words()[scene.volume->index(x, y, z)]) faces = t;
            }
            blocky = std::max(blocky, std::abs(faces - scene.radius));
        }
        qInfo("sphere of radius %.1f voxels: the smooth surface strays by at most %.3f voxel, the voxels' faces by %.3f", scene.radius, smooth,
              blocky);
        QVERIFY2(smooth < 0.35, qPrintable(QString::number(smooth)));
        QVERIFY(smooth < blocky / 2);
        // Every voxel the blur reaches outside the sphere takes the sphere's row; far voxels none.
        for (std::size_t i = 0; i < surface->voxelCount(); ++i)
            if (surface->membership(i) > 0) QCOMPARE(int(surface->row(i)), 1);
        QCOMPARE(int(surface->row(0)), 0);
        QCOMPARE(int(surface->membership(0)), 0);
        // Deep inside: full membership, no trusted normal (the field is flat there).
        const std::size_t centre = scene.volume->index(32, 32, 32);
        QCOMPARE(int(surface->membership(centre)), 255);
        QCOMPARE(int(surface->normals()[centre][3]), 0);
        // On the surface the normal points along the radius.
        const std::size_t onSurface = scene.volume->index(32 + 20, 32, 32);
        const auto& n = surface->normals()[onSurface];
        QVERIFY(n[3] > 200);
        QVERIFY(n[0] < 40);  // -x: the membership falls outwards
    }

    void theRenderedSphereHasACircularSilhouette() {
        const SphereScene scene = sphereScene(64, 20.3);
        auto volume = scene.volume;
        DerivedData derived;
        const Classification classification = classifiedScene(scene, derived);
        QVERIFY2(classification.isDrawable(), qPrintable(classification.refusal()));
        QCOMPARE(classification.kind(), Classification::Kind::LabelMap);
        ViewState view;
        view.camera.azimuth = 23.f;
        view.camera.elevation = 31.f;
        RenderOptions options;
        options.size = QSize(400, 400);
        options.background = Qt::black;
        options.stepVoxels = 0.25f;
        QString error;
        const QImage image = renderVolume(*volume, classification, view, options, nullptr, &error);
        QVERIFY2(!image.isNull(), qPrintable(error));
        image.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/labels-sphere-cpu.png"));
        const Silhouette s = measureSilhouette(image, *volume, view, scene.radius, [](QRgb p) { return qGray(p) > 127; });
        const double pixelsPerVoxel = s.analyticRadius / scene.radius;
        qInfo("silhouette: analytic radius %.2f px, mean %.2f px, max deviation %.2f px (%.2f voxel), rms %.2f px over %d pixels", s.analyticRadius,
              s.meanRadius, s.maxDeviation, s.maxDeviation / pixelsPerVoxel, s.rmsDeviation, s.boundaryPixels);
        QVERIFY(s.boundaryPixels > 100);
        // A staircase of voxel faces strays by up to sqrt(3)/2 voxel; the smooth surface by less
        // than half of that, pixel quantisation included.
        QVERIFY2(s.maxDeviation / pixelsPerVoxel < 0.4, qPrintable(QString::number(s.maxDeviation)));
        QVERIFY(std::abs(s.meanRadius - s.analyticRadius) < 0.2 * pixelsPerVoxel);
    }

    // Where two visible labels meet, their colours blend across the cell by its corners' weights
    // (not the nearest voxel's: a staircase of voxel faces). A cylinder of label 1 inside a sphere
    // of label 2, seen along the cylinder's axis: the red-to-blue line against the analytic circle.
    void twoLabelsMeetWithoutAStaircase() {
        ViewState view;
        view.camera.azimuth = 23.f;
        view.camera.elevation = 31.f;
        view.camera.perspective = false;
        const QMatrix4x4 viewM = view.camera.viewMatrix(1.f);
        const QVector3D axis = viewM.inverted().map(QVector3D(0, 0, 0)).normalized();  // towards the eye
        const double rho = 9.3;
        const SphereScene scene = cylinderInSphereScene(48, 20.0, rho, axis);
        auto volume = scene.volume;
        DerivedData derived;
        const Classification classification = classifiedScene(scene, derived);
        QVERIFY2(classification.isDrawable(), qPrintable(classification.refusal()));
        RenderOptions options;
        options.size = QSize(400, 400);
        options.background = Qt::black;
        options.shading = false;
        options.stepVoxels = 0.25f;
        const QImage image = renderVolume(*volume, classification, view, options);
        QVERIFY(!image.isNull());
        image.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/labels-two-meet-cpu.png"));
        const MeetingLine line = measureMeetingLine(image, *volume, view, axis, rho);
        QCOMPARE(line.rays, 360);
        qInfo("labels meeting on a circle of radius %.1f voxels: max deviation %.3f voxel, rms %.3f voxel, roughness %.3f voxel", rho,
              line.maxDeviation, line.rmsDeviation, line.roughness);
        // Measured with the nearest voxel's row instead (before the labels blended): max 0.721,
        // rms 0.324, roughness 0.652 voxel; blended: 0.442, 0.269, 0.081.
        QVERIFY2(line.maxDeviation < 0.5, qPrintable(QString::number(line.maxDeviation)));
        QVERIFY2(line.roughness < 0.15, qPrintable(QString::number(line.roughness)));
    }

    void segNrrdRoundTripsWithSlicersKeys() {
        const SphereScene scene = sphereScene(24, 6.0);
        std::vector<std::uint16_t> values(scene.labels->words(), scene.labels->words() + scene.labels->voxelCount());
        for (std::size_t i = 0; i < values.size(); i += 7)
            if (!values[i]) values[i] = 5;
        const std::vector<Segment> segments{{1, QStringLiteral("left kidney"), QColor(185, 102, 83)},
                                            {5, QStringLiteral("speckle"), QColor(0, 145, 30)}};
        const auto field = makeLabelField(scene.volume->dimensions(), values, segments, QStringLiteral("test"));
        QString error;
        const QString file = path("round.seg.nrrd");
        QVERIFY2(LabelMapIO::write(*field, *scene.volume, file, &error), qPrintable(error));
        QFile header(file);
        QVERIFY(header.open(QIODevice::ReadOnly));
        const QByteArray head = header.read(4096);
        QVERIFY(head.contains("Segment0_Name:=left kidney"));
        QVERIFY(head.contains("Segment1_LabelValue:=5"));
        QVERIFY(head.contains("Segmentation_MasterRepresentation:=Binary labelmap"));
        NullJobControl control;
        const auto back = LabelMapIO::read(file, *scene.volume, control, &error);
        QVERIFY2(back, qPrintable(error));
        QVERIFY(std::equal(values.begin(), values.end(), back->words()));
        const auto read = segmentsOf(*back);
        QCOMPARE(read.size(), std::size_t(2));
        for (std::size_t i = 0; i < 2; ++i) {
            QCOMPARE(read[i].value, segments[i].value);
            QCOMPARE(read[i].name, segments[i].name);
            QCOMPARE(read[i].colour.name(), segments[i].colour.name());
        }
        // The same voxels read again are the same map (what surfaces are keyed by).
        QCOMPARE(back->meta.value("id").toString(), field->meta.value("id").toString());
        const auto counts = voxelCounts(*back);
        QCOMPARE(counts.size(), std::size_t(2));
    }

    void aDicomSegmentationRoundTripsThroughDcmseg() {
        // A binary DICOM SEG written through dcmseg (a frame per label and slice, positioned by
        // the image's geometry) and read back through dcmseg: the voxels, names and colours; on
        // an image two slices further on, every label lands two slices earlier.
        SphereScene scene = sphereScene(24, 6.0);
        scene.volume->setOrigin({-20.0, -30.0, 50.0});
        std::vector<std::uint16_t> values(scene.labels->words(), scene.labels->words() + scene.labels->voxelCount());
        for (int y = 0; y < 24; ++y) values[scene.volume->index(2, y, 20)] = 2;
        const auto field = makeLabelField(scene.volume->dimensions(), values,
                                          {{1, QStringLiteral("ball"), QColor(200, 60, 40)}, {2, QStringLiteral("rod"), QColor(40, 90, 230)}},
                                          QStringLiteral("t"));
        QString error;
        const QString file = path("labels.dcm");
        QVERIFY2(LabelMapIO::write(*field, *scene.volume, file, &error), qPrintable(error));
        NullJobControl control;
        const auto back = LabelMapIO::read(file, *scene.volume, control, &error);
        QVERIFY2(back, qPrintable(error));
        QVERIFY(std::equal(values.begin(), values.end(), back->words()));
        const auto segments = segmentsOf(*back);
        QCOMPARE(segments.size(), std::size_t(2));
        QCOMPARE(segments[0].name, QStringLiteral("ball"));
        QCOMPARE(segments[1].name, QStringLiteral("rod"));
        // CIELab and back: within a step or two of 8 bits.
        QVERIFY(std::abs(segments[1].colour.red() - 40) <= 2 && std::abs(segments[1].colour.blue() - 230) <= 2);
        Volume shifted(scene.volume->dimensions());
        shifted.addField(QStringLiteral("v"), ScalarType::UInt8);
        shifted.setOrigin({-20.0, -30.0, 52.0});
        const auto moved = LabelMapIO::read(file, shifted, control, &error);
        QVERIFY2(moved, qPrintable(error));
        QCOMPARE(int(moved->words()[shifted.index(2, 5, 18)]), 2);
        QCOMPARE(int(moved->words()[shifted.index(2, 5, 20)]), 0);
        // The frame of reference: a SEG written for an image of a DICOM series names the series'
        // one; read over an image in another, it is refused with both named (its coordinates mean
        // another patient space); over an image without one (NRRD, NIfTI), nothing to check.
        scene.volume->frameOfReference = QStringLiteral("1.2.826.0.1.3680043.2.1125.1.42");
        const QString framed = path("framed.dcm");
        QVERIFY2(LabelMapIO::write(*field, *scene.volume, framed, &error), qPrintable(error));
        QVERIFY2(LabelMapIO::read(framed, *scene.volume, control, &error), qPrintable(error));
        shifted.frameOfReference = QStringLiteral("1.2.826.0.1.3680043.2.1125.1.43");
        QVERIFY(!LabelMapIO::read(framed, shifted, control, &error));
        QVERIFY2(error.contains(QLatin1String("framed.dcm")) && error.contains(QLatin1String("another frame of reference")) &&
                     error.contains(scene.volume->frameOfReference) && error.contains(shifted.frameOfReference),
                 qPrintable(error));
        shifted.frameOfReference.clear();
        QVERIFY2(LabelMapIO::read(framed, shifted, control, &error), qPrintable(error));
        // A DICOM file that is not a segmentation: refused by name.
        TFD_REQUIRE_FILE(tfd::test::philipsCtFolder(), "tests/data/real");
        QDirIterator it(tfd::test::philipsCtFolder(), QDir::Files, QDirIterator::Subdirectories);
        QString slice;
        while (it.hasNext() && slice.isEmpty()) {
            const QString candidate = it.next();
            QFile f(candidate);
            if (f.open(QIODevice::ReadOnly) && f.read(132).mid(128, 4) == "DICM") slice = candidate;
        }
        QVERIFY(!slice.isEmpty());
        QVERIFY(!LabelMapIO::read(slice, *scene.volume, control, &error));
        QVERIFY2(error.contains(QFileInfo(slice).fileName()) && error.contains(QLatin1String("not a DICOM segmentation")), qPrintable(error));
        // The real series carries its frame of reference (pydicom reads the same UID from every
        // slice), and a SEG written over it names it and reads back over it.
        const auto ct = VolumeIO::open(tfd::test::philipsCtFolder(), control, &error);
        QVERIFY2(ct, qPrintable(error));
        QCOMPARE(ct->frameOfReference, QStringLiteral("1.3.46.670589.33.1.28113183791790987842.26931358731677349446"));
        std::vector<std::uint16_t> ctValues(ct->voxelCount(), 0);
        for (std::size_t i = 0; i < ct->voxelCount(); ++i) ctValues[i] = ct->primary().value(i) > 300 ? 1 : 0;
        const auto bone = makeLabelField(ct->dimensions(), ctValues, {{1, QStringLiteral("bone"), QColor(230, 220, 200)}}, QStringLiteral("ct"));
        const QString ctSeg = path("ct-bone.dcm");
        QVERIFY2(LabelMapIO::write(*bone, *ct, ctSeg, &error), qPrintable(error));
        const auto ctBack = LabelMapIO::read(ctSeg, *ct, control, &error);
        QVERIFY2(ctBack, qPrintable(error));
        QVERIFY(std::equal(ctValues.begin(), ctValues.end(), ctBack->words()));
        Volume other(ct->dimensions());
        other.addField(QStringLiteral("v"), ScalarType::UInt8);
        other.setOrigin(ct->origin());
        other.setSpacing(ct->spacing());
        other.setDirection(ct->direction());
        other.frameOfReference = QStringLiteral("1.2.3");
        QVERIFY(!LabelMapIO::read(ctSeg, other, control, &error));
        QVERIFY2(error.contains(ct->frameOfReference), qPrintable(error));
    }

    // A classification's probability as a fractional DICOM SEG (type PROBABILITY, 8 bits) through
    // dcmseg, read back through dcmseg as the label where above half (the reader's fractional
    // path), and checked by an independent reader, pydicom, where Debian's python3-pydicom is.
    void aProbabilityIsAFractionalSegmentation() {
        SphereScene scene = sphereScene(24, 6.0);
        scene.volume->setOrigin({-20.0, -30.0, 50.0});
        scene.volume->frameOfReference = QStringLiteral("1.2.826.0.1.3680043.2.1125.1.44");
        DerivedField probability(scene.volume->dimensions(), 1, DerivedField::Storage::UInt16);
        probability.setRange(0, {0.0, 1.0});
        for (int z = 0; z < 24; ++z)
            for (int y = 0; y < 24; ++y)
                for (int x = 0; x < 24; ++x) probability.words()[scene.volume->index(x, y, z)] = std::uint16_t(std::lround(65535.0 * x / 23.0));
        QString error;
        const QString file = path("probability.dcm");
        QVERIFY2(LabelMapIO::writeProbability(probability, *scene.volume, QStringLiteral("keep"), QColor(230, 120, 60), file, &error),
                 qPrintable(error));
        QVERIFY(!LabelMapIO::writeProbability(probability, *scene.volume, QStringLiteral("keep"), Qt::red, path("p.nrrd"), &error));
        QVERIFY2(error.contains(QLatin1String("p.nrrd")) && error.contains(QLatin1String(".dcm")), qPrintable(error));
        NullJobControl control;
        const auto back = LabelMapIO::read(file, *scene.volume, control, &error);
        QVERIFY2(back, qPrintable(error));
        // Stored as round(255 x / 23): above 127.5 from x = 12 on.
        for (int x = 0; x < 24; ++x) QCOMPARE(int(back->words()[scene.volume->index(x, 7, 9)]), x >= 12 ? 1 : 0);
        const auto segments = segmentsOf(*back);
        QCOMPARE(segments.size(), std::size_t(1));
        QCOMPARE(segments[0].name, QStringLiteral("keep"));
        QVERIFY(std::abs(segments[0].colour.red() - 230) <= 2 && std::abs(segments[0].colour.green() - 120) <= 2);
        QProcess python;
        python.start(QStringLiteral("/usr/bin/python3"),
                     {QStringLiteral("-c"),
                      QStringLiteral("import sys, pydicom\n"
                                     "d = pydicom.dcmread(sys.argv[1])\n"
                                     "a = d.pixel_array\n"
                                     "print(d.SegmentationType, d.SegmentationFractionalType, d.MaximumFractionalValue, "
                                     "d.NumberOfFrames, d.FrameOfReferenceUID, int(a.max()), int(a[9, 7, 12]))"),
                      file});
        if (!python.waitForFinished(60000) || python.exitCode() != 0) QSKIP("python3 with pydicom and numpy is needed for the independent check");
        const QStringList facts = QString::fromUtf8(python.readAllStandardOutput()).split(QLatin1Char(' '), Qt::SkipEmptyParts);
        QCOMPARE(facts.size(), 7);
        QCOMPARE(facts[0], QStringLiteral("FRACTIONAL"));
        QCOMPARE(facts[1], QStringLiteral("PROBABILITY"));
        QCOMPARE(facts[2], QStringLiteral("255"));
        QCOMPARE(facts[3], QStringLiteral("24"));  // a frame per slice: every slice has some probability
        QCOMPARE(facts[4], scene.volume->frameOfReference);
        QCOMPARE(facts[5], QStringLiteral("255"));
        QCOMPARE(facts[6].trimmed(), QString::number(std::lround(255.0 * 12 / 23.0)));
    }

    void labelsOnAnotherGridArePlacedByTheirGeometry() {
        // Labels at 2 mm over the image's 1 mm grid, with the origins of both voxel centres.
        Volume image(Volume::Dimensions{40, 40, 40});
        image.addField(QStringLiteral("v"), ScalarType::UInt8);
        image.setOrigin({10.0, -5.0, 3.0});
        Volume coarse(Volume::Dimensions{20, 20, 20});
        coarse.setSpacing({2.0, 2.0, 2.0});
        coarse.setOrigin({10.5, -4.5, 3.5});
        auto* l = coarse.addField(QStringLiteral("labels"), ScalarType::UInt8).as<std::uint8_t>();
        for (int z = 0; z < 20; ++z)
            for (int y = 0; y < 20; ++y)
                for (int x = 0; x < 20; ++x) l[coarse.index(x, y, z)] = std::uint8_t(x < 10 ? 3 : 4);
        NullJobControl control;
        QString error;
        const auto labels = LabelMapIO::read(writeVolume(coarse, path("coarse.nrrd")), image, control, &error);
        QVERIFY2(labels, qPrintable(error));
        QCOMPARE(labels->dimensions(), image.dimensions());
        // Image voxel x at 10 + x mm lies in coarse voxel round((x - 0.5) / 2).
        QCOMPARE(int(labels->words()[image.index(5, 7, 9)]), 3);
        QCOMPARE(int(labels->words()[image.index(30, 7, 9)]), 4);
        const auto segments = segmentsOf(*labels);
        QCOMPARE(segments.size(), std::size_t(2));
        QCOMPARE(segments[0].name, QStringLiteral("Label 3"));
        QVERIFY(segments[0].colour != segments[1].colour);
        // A grid far away overlaps nothing: refused, with both grids named.
        coarse.setOrigin({500.0, 500.0, 500.0});
        QVERIFY(!LabelMapIO::read(writeVolume(coarse, path("far.nrrd")), image, control, &error));
        QVERIFY2(error.contains(QLatin1String("far.nrrd")) && error.contains(QLatin1String("does not overlap")), qPrintable(error));
    }

    void badLabelFilesAreRefusedByName() {
        Volume image(Volume::Dimensions{8, 8, 8});
        image.addField(QStringLiteral("v"), ScalarType::UInt8);
        NullJobControl control;
        QString error;
        QVERIFY(!LabelMapIO::read(path("missing.seg.nrrd"), image, control, &error));
        QVERIFY2(error.contains(QLatin1String("missing.seg.nrrd")), qPrintable(error));
        // Negative labels.
        Volume negative(image.dimensions());
        negative.addField(QStringLiteral("l"), ScalarType::Int16).as<std::int16_t>()[17] = -3;
        QVERIFY(!LabelMapIO::read(writeVolume(negative, path("negative.nrrd")), image, control, &error));
        QVERIFY2(error.contains(QLatin1String("negative.nrrd")) && error.contains(QLatin1String("-3")), qPrintable(error));
        // Fractions beyond [0, 1] are not labels.
        Volume fractions(image.dimensions());
        float* f = fractions.addField(QStringLiteral("l"), ScalarType::Float32).as<float>();
        f[3] = 2.5f;
        f[4] = 0.25f;
        QVERIFY(!LabelMapIO::read(writeVolume(fractions, path("fractions.nii.gz")), image, control, &error));
        QVERIFY2(error.contains(QLatin1String("fractions.nii.gz")) && error.contains(QLatin1String("fractional")), qPrintable(error));
        // Not a volume at all.
        QFile text(path("notes.nrrd"));
        QVERIFY(text.open(QIODevice::WriteOnly));
        text.write("these are not labels\n");
        text.close();
        QVERIFY(!LabelMapIO::read(path("notes.nrrd"), image, control, &error));
        QVERIFY2(error.contains(QLatin1String("notes.nrrd")), qPrintable(error));
    }

    void aProbabilityBecomesOneLabelAndFloatIntegersAreLabels() {
        Volume image(Volume::Dimensions{8, 8, 8});
        image.addField(QStringLiteral("v"), ScalarType::UInt8);
        Volume probability(image.dimensions());
        float* p = probability.addField(QStringLiteral("p"), ScalarType::Float32).as<float>();
        for (std::size_t i = 0; i < image.voxelCount(); ++i) p[i] = float(i % 10) / 10.f;
        p[5] = std::numeric_limits<float>::quiet_NaN();
        NullJobControl control;
        QString error;
        const auto labels = LabelMapIO::read(writeVolume(probability, path("probability.nrrd")), image, control, &error);
        QVERIFY2(labels, qPrintable(error));
        for (std::size_t i = 0; i < image.voxelCount(); ++i) QCOMPARE(int(labels->words()[i]), i != 5 && i % 10 > 5 ? 1 : 0);
        QCOMPARE(segmentsOf(*labels).size(), std::size_t(1));
        // TotalSegmentator-style labels stored as floats.
        for (std::size_t i = 0; i < image.voxelCount(); ++i) p[i] = float(i % 3) * 7.f;
        const auto ints = LabelMapIO::read(writeVolume(probability, path("float-labels.nii.gz")), image, control, &error);
        QVERIFY2(ints, qPrintable(error));
        QCOMPARE(int(ints->words()[2]), 14);
        QCOMPARE(segmentsOf(*ints).size(), std::size_t(2));
    }

    void theTfKindRoundTripsAndClassifiesRows() {
        const SphereScene scene = sphereScene(24, 6.0);
        std::vector<std::uint16_t> values(scene.labels->words(), scene.labels->words() + scene.labels->voxelCount());
        for (int z = 0; z < 24; ++z)
            for (int y = 0; y < 24; ++y) values[scene.volume->index(1, y, z)] = 2;
        const auto field = makeLabelField(scene.volume->dimensions(), values,
                                          {{1, QStringLiteral("ball"), QColor(255, 0, 0)}, {2, QStringLiteral("wall"), QColor(0, 0, 255)}},
                                          QStringLiteral("t"));
        LabelMapTransferFunction tf = LabelMapTransferFunction::forSegments(segmentsOf(*field));
        TransferFunction1D ramp({0.0, 2300.0});
        ramp.setPoints({{0.0, Rgba{0.f, 1.f, 0.f, 0.f}}, {2300.0, Rgba{0.f, 1.f, 0.f, 1.f}}});
        tf.styles()[1].tf = ramp;
        tf.styles()[1].opacity = 0.5;
        QString error;
        const auto back = TransferFunction::fromJson(tf.toJson(), &error);
        QVERIFY2(back, qPrintable(error));
        QVERIFY(back->equals(tf));
        QCOMPARE(back->kind(), QStringLiteral("label-map"));
        // Without a label map: refused, saying so.
        DerivedData derived;
        auto volume = scene.volume;
        derived.reset(volume);
        const Classification none = tf.classification({*volume, &derived});
        QVERIFY(!none.isDrawable());
        QVERIFY2(none.refusal().contains(QLatin1String("label map")), qPrintable(none.refusal()));
        derived.insert(volume, kLabelMapKey, field);
        QVERIFY(prepared(tf, volume, derived));
        const Classification c = tf.classification({*volume, &derived});
        const auto* map = c.as<LabelMap>();
        QVERIFY(map);
        QCOMPARE(map->at(1, 100), (Rgba{1.f, 0.f, 0.f, 1.f}));
        // Row 2 from the label's 1D TF, times its opacity: half way along the range, a quarter.
        QVERIFY(std::abs(map->at(2, 128).a - 0.25f) < 0.01f);
        QCOMPARE(map->at(2, 128).g, 1.f);
        QCOMPARE(map->at(0, 5).a, 0.f);
        // Colours and opacities keep the surface; hiding a label makes another.
        const QString shown = tf.surfaceKey(*field);
        LabelMapTransferFunction recoloured = tf;
        recoloured.styles()[0].colour = Qt::yellow;
        QCOMPARE(recoloured.surfaceKey(*field), shown);
        LabelMapTransferFunction hidden = tf;
        hidden.styles()[1].visible = false;
        QVERIFY(hidden.surfaceKey(*field) != shown);
        QVERIFY(prepared(hidden, volume, derived));
        QVERIFY(!derived.find<LabelSurface>(shown));  // one surface kept at a time
        const Classification hiddenClassification = hidden.classification({*volume, &derived});
        const auto* hiddenMap = hiddenClassification.as<LabelMap>();
        QVERIFY(hiddenMap);
        QCOMPARE(int(hiddenMap->surface->row(scene.volume->index(1, 3, 3))), 0);
        // Broken content is named.
        QJsonObject broken = tf.toJson();
        QJsonArray list = broken.value("labels").toArray();
        QJsonObject first = list[0].toObject();
        first.insert("colour", "not-a-colour");
        list[0] = first;
        broken.insert("labels", list);
        QVERIFY(!TransferFunction::fromJson(broken, &error));
        QVERIFY2(error.contains(QLatin1String("not-a-colour")), qPrintable(error));
    }

    void thePhilipsCtLabelledByHuRendersEachLabelInItsColour() {
        TFD_REQUIRE_FILE(tfd::test::philipsCtFolder(), "tests/data/real");
        NullJobControl control;
        QString error;
        const auto volume = VolumeIO::open(tfd::test::philipsCtFolder(), control, &error);
        QVERIFY2(volume, qPrintable(error));
        // Bone above 300 HU, the soft-tissue inserts between 20 and 200 HU.
        std::vector<std::uint16_t> values(volume->voxelCount(), 0);
        std::size_t bone = 0, soft = 0;
        visitTyped(volume->primary(), [&](const auto* v) {
            for (std::size_t i = 0; i < values.size(); ++i) {
                const double hu = double(v[i]);
                if (hu > 300)
                    values[i] = 1, ++bone;
                else if (hu > 20 && hu < 200)
                    values[i] = 2, ++soft;
            }
        });
        QVERIFY(bone > 10000 && soft > 10000);
        const auto field = makeLabelField(volume->dimensions(), values,
                                          {{1, QStringLiteral("bone"), QColor(240, 220, 180)}, {2, QStringLiteral("inserts"), QColor(40, 200, 60)}},
                                          QStringLiteral("thresholds"));
        QVERIFY(LabelMapIO::write(*field, *volume, path("ct.seg.nrrd"), &error));
        const auto read = LabelMapIO::read(path("ct.seg.nrrd"), *volume, control, &error);
        QVERIFY2(read, qPrintable(error));
        DerivedData derived;
        derived.reset(volume);
        derived.insert(volume, kLabelMapKey, read);
        LabelMapTransferFunction tf = LabelMapTransferFunction::forSegments(segmentsOf(*read));
        tf.styles()[0].opacity = 0.15;  // see the inserts through the skull
        tf.prepare({volume, &derived, nullptr});
        const Classification c = tf.classification({*volume, &derived});
        QVERIFY2(c.isDrawable(), qPrintable(c.refusal()));
        RenderOptions options;
        options.size = QSize(320, 320);
        options.shading = true;
        options.background = Qt::black;
        ViewState view;
        view.camera.elevation = 60.f;
        const QImage image = renderVolume(*volume, c, view, options, nullptr, &error);
        QVERIFY2(!image.isNull(), qPrintable(error));
        image.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/labels-philips-ct.png"));
        int green = 0, pale = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QColor p = image.pixelColor(x, y);
                if (p.green() > 60 && p.green() > p.red() * 1.4 && p.green() > p.blue() * 1.4)
                    ++green;
                else if (p.red() > 40 && p.red() >= p.blue())
                    ++pale;
            }
        qInfo("Philips CT with labels: %d insert pixels, %d bone pixels", green, pale);
        QVERIFY(green > 500);
        QVERIFY(pale > 2000);
    }
};

QTEST_GUILESS_MAIN(TestLabels)
#include "test_labels.moc"
