// ParaView's colour maps, read as ParaView reads them. Unit checks against values ParaView 5.11's
// own vtkColorTransferFunction and vtkPiecewiseFunction give (probed once with pvpython and
// written here), the linearisation's tolerance on every bundled map, and, where Debian's paraview
// is installed, every bundled map and a file using HSV, Step, midpoints and sharpness sampled by
// ParaView itself at 1024 points against our reading (within 1/255), and our written file read
// back by ParaView the same way.
#include "FileSupport.h"
#include "tfd/ColourMaps.h"
#include "tfd/TfFileDetails.h"
#include "tfd/TfFormats.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace tfd;

namespace {

std::unique_ptr<TransferFunction1D> as1D(std::unique_ptr<TransferFunction> tf) {
    if (!dynamic_cast<TransferFunction1D*>(tf.get())) return nullptr;
    return std::unique_ptr<TransferFunction1D>(static_cast<TransferFunction1D*>(tf.release()));
}

// One map of a ParaView preset file, by name (empty: the first).
std::unique_ptr<TransferFunction1D> readMap(const QString& path, const QString& name, QString* error) {
    return as1D(TfFormats::read(path, TfReadOptions{std::nullopt, name}, error));
}

std::unique_ptr<TransferFunction1D> parse(const QByteArray& bytes, const QString& format, std::optional<ValueRange> range, QString* error) {
    return as1D(TfFormats::parse(bytes, format, TfReadOptions{range, {}}, error));
}

QStringList lostIn(const TransferFunction& tf, const QString& format) { return TfFormats::lostIn(tf, TfFormats::formatByName(format).value()); }

const QString kBundled = QStringLiteral(TFD_SOURCE_DIR "/resources/colourmaps/paraview-5.11.json");
const QString kSampler = QStringLiteral(TFD_SOURCE_DIR "/tests/data/paraview_sample_colourmap.py");

float maxDifference(const Rgb& a, const Rgb& b) { return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])}); }

// A preset file exercising what the bundled maps do not: HSV, Step, opacity midpoints and
// sharpness (0, between, 1) and a map range that is not [0, 1].
QByteArray craftedPresets() {
    const QJsonArray maps{
        QJsonObject{{"Name", "hsv-wrap"},
                    {"ColorSpace", "HSV"},
                    {"RGBPoints", QJsonArray{-50, 1, 0, 0.2, 0, 0, 1, 0.1, 150, 0.9, 0.8, 0.1}},
                    {"Points", QJsonArray{-50, 0, 0.3, 0.7, 40, 0.8, 0.5, 0.0, 150, 0.2, 0.5, 0.0}}},
        QJsonObject{{"Name", "step-and-sharp"},
                    {"ColorSpace", "Step"},
                    {"RGBPoints", QJsonArray{0, 0, 0, 0, 10, 1, 0, 0, 25, 0, 1, 0, 40, 0, 0, 1}},
                    {"Points", QJsonArray{0, 0.1, 0.6, 1.0, 20, 0.9, 0.2, 0.4, 40, 0.3, 0.5, 0.0}}},
        QJsonObject{{"Name", "lab-blue-yellow"},
                    {"ColorSpace", "Lab"},
                    {"RGBPoints", QJsonArray{0, 0.05, 0.1, 0.8, 1000, 1, 0.9, 0.1}},
                    {"Points", QJsonArray{0, 0, 0.5, 0, 1000, 1, 0.5, 0}}},
        QJsonObject{{"Name", "diverging-green-purple"}, {"ColorSpace", "Diverging"}, {"RGBPoints", QJsonArray{-1, 0.1, 0.6, 0.2, 1, 0.5, 0.1, 0.6}}},
    };
    return QJsonDocument(maps).toJson();
}

// ParaView's samples of each named map of `path`: 1024 RGBA rows per map.
std::map<QString, std::vector<Rgba>> paraViewSamples(const QString& pvpython, const QString& path, const QStringList& names, QString* error) {
    // ParaView keeps imported presets in its user settings: a fresh settings folder for each run,
    // so no earlier run's map of the same name answers.
    QTemporaryDir settings;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("HOME"), settings.path());
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), settings.path());
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(pvpython, QStringList{kSampler, path, QStringLiteral("1024")} + names);
    if (!p.waitForFinished(300000) || p.exitCode() != 0) {
        *error = QString::fromUtf8(p.readAllStandardError());
        return {};
    }
    std::map<QString, std::vector<Rgba>> out;
    QString current;
    for (const QString& line : QString::fromUtf8(p.readAllStandardOutput()).split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
        if (line.startsWith(QLatin1String("# "))) {
            current = line.mid(2);
            continue;
        }
        const QStringList f = line.split(QLatin1Char(' '));
        if (f.size() == 4) out[current].push_back({f[0].toFloat(), f[1].toFloat(), f[2].toFloat(), f[3].toFloat()});
    }
    return out;
}

// Our reading of a map, sampled where the sampler samples ParaView's.
std::vector<Rgba> ourSamples(const TransferFunction1D& tf, double lo, double hi) {
    std::vector<Rgba> out;
    for (int i = 0; i < 1024; ++i) out.push_back(tf.evaluate(lo + (hi - lo) * i / 1023.0));
    return out;
}

float worst(const std::vector<Rgba>& a, const std::vector<Rgba>& b, bool withAlpha, int* where) {
    float w = 0.f;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        float d = maxDifference({a[i].r, a[i].g, a[i].b}, {b[i].r, b[i].g, b[i].b});
        if (withAlpha) d = std::max(d, std::abs(a[i].a - b[i].a));
        if (d > w) w = d, *where = int(i);
    }
    return w;
}

struct MapInfo {
    QString name;
    double lo, hi;
    bool opacity;
};

std::vector<MapInfo> mapsOf(const QByteArray& json) {
    std::vector<MapInfo> out;
    for (const auto& v : QJsonDocument::fromJson(json).array()) {
        const QJsonArray rgb = v.toObject().value("RGBPoints").toArray();
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (qsizetype i = 0; i < rgb.size(); i += 4) lo = std::min(lo, rgb[i].toDouble()), hi = std::max(hi, rgb[i].toDouble());
        out.push_back({v.toObject().value("Name").toString(), lo, hi, v.toObject().contains("Points")});
    }
    return out;
}

}  // namespace

class TestColourMaps : public QObject {
    Q_OBJECT
private slots:
    void stepTakesTheUpperNodesColourAfterEachNode() {
        // vtkColorTransferFunction, Step, nodes red at 0, blue at 1, green at 2 (pvpython):
        // 0 -> red, 0.25 .. 1 -> blue, 1.5 .. 2 -> green.
        ColourRamp ramp{ColourSpace::Step, false, {{0, {1, 0, 0}}, {1, {0, 0, 1}}, {2, {0, 1, 0}}}};
        QCOMPARE(ramp.at(0.0), (Rgb{1, 0, 0}));
        QCOMPARE(ramp.at(0.25), (Rgb{0, 0, 1}));
        QCOMPARE(ramp.at(1.0), (Rgb{0, 0, 1}));
        QCOMPARE(ramp.at(1.5), (Rgb{0, 1, 0}));
        QCOMPARE(ramp.at(9.0), (Rgb{0, 1, 0}));
    }

    void opacityHonoursMidpointAndSharpness() {
        // vtkPiecewiseFunction: (0, 0, midpoint 0.3, sharpness 0.7), (1, 1); pvpython gives
        // 0.0, 0.5, 0.9875, 0.9998, 1.0 at 0.1, 0.3, 0.5, 0.7, 0.9.
        const std::vector<OpacityNode> nodes{{0, 0.f, 0.3f, 0.7f}, {1, 1.f, 0.5f, 0.f}};
        const double expected[] = {0.0, 0.5, 0.9875, 0.9998, 1.0};
        const double at[] = {0.1, 0.3, 0.5, 0.7, 0.9};
        for (int i = 0; i < 5; ++i) QVERIFY2(std::abs(opacityAt(nodes, at[i]) - expected[i]) < 6e-5, qPrintable(QString::number(at[i])));
        // Sharpness 0 with midpoint 0.5 is linear; sharpness 1 a step at the midpoint.
        QCOMPARE(opacityAt({{0, 0.f, 0.5f, 0.f}, {2, 1.f}}, 0.5), 0.25f);
        QCOMPARE(opacityAt({{0, 0.f, 0.25f, 1.f}, {4, 1.f}}, 0.9), 0.f);
        QCOMPARE(opacityAt({{0, 0.f, 0.25f, 1.f}, {4, 1.f}}, 1.1), 1.f);
    }

    void divergingPassesThroughWhiteAndLabIsNotRgb() {
        // Cool to Warm (Moreland): ParaView gives 0.86501 grey at the middle, and 0.55352, 0.68841,
        // 0.99492 at a quarter (pvpython).
        const ColourMap* coolWarm = ColourMap::byId(QStringLiteral("cool-to-warm"));
        QVERIFY(coolWarm);
        QCOMPARE(coolWarm->ramp.space, ColourSpace::Diverging);
        QVERIFY(maxDifference(coolWarm->at(0.5), {0.86501f, 0.86502f, 0.86501f}) < 2e-4f);
        QVERIFY(maxDifference(coolWarm->at(0.25), {0.55352f, 0.68841f, 0.99492f}) < 2e-4f);
        // Blue to yellow in Lab does not go through RGB's grey midpoint.
        ColourRamp lab{ColourSpace::Lab, false, {{0, {0, 0, 1}}, {1, {1, 1, 0}}}};
        QVERIFY(maxDifference(lab.at(0.5), {0.5f, 0.5f, 0.5f}) > 0.05f);
        QCOMPARE(lab.at(0.0), (Rgb{0, 0, 1}));
    }

    void lineariseStaysWithinItsToleranceOnEveryBundledMap() {
        QVERIFY(ColourMap::all().size() >= 18);
        for (const ColourMap& map : ColourMap::all()) {
            const std::vector<ControlPoint> pts = linearise(map.ramp, {});
            TransferFunction1D tf({0.0, 1.0});
            tf.setPoints(pts);
            float w = 0.f;
            for (int i = 0; i <= 8192; ++i) {
                const double x = i / 8192.0;
                // Just above a Step map's node its colour jumps; the sample there is the jump.
                const Rgba c = tf.evaluate(x);
                w = std::max(w, maxDifference({c.r, c.g, c.b}, map.at(x)));
            }
            QVERIFY2(w <= 0.26f / 255.f || map.ramp.space == ColourSpace::Step,
                     qPrintable(map.name + QStringLiteral(": ") + QString::number(w * 255)));
            QVERIFY2(pts.size() < 4000, qPrintable(map.name));
        }
    }

    void bundledMapsSayWhereTheyComeFrom() {
        const ColourMap* viridis = ColourMap::byId(QStringLiteral("viridis"));
        QVERIFY(viridis);
        QCOMPARE(viridis->name, QStringLiteral("Viridis (matplotlib)"));
        QCOMPARE(viridis->licence, QStringLiteral("CC0"));
        QVERIFY(viridis->source.contains(QLatin1String("BIDS/colormap")));
        for (const char* id : {"magma", "inferno", "plasma", "cividis", "turbo", "cool-to-warm", "black-body-radiation", "jet"})
            QVERIFY2(ColourMap::byId(QLatin1String(id)), id);
        QCOMPARE(ColourMap::byId(QStringLiteral("Viridis (matplotlib)")), viridis);
        // viridis starts dark purple and ends yellow (matplotlib's table).
        QVERIFY(maxDifference(viridis->at(0.0), {0.267004f, 0.004874f, 0.329415f}) < 1e-6f);
        QVERIFY(maxDifference(viridis->at(1.0), {0.993248f, 0.906157f, 0.143936f}) < 1e-6f);
    }

    void recolouringKeepsTheOpacityCurve() {
        TransferFunction1D tf({-1000.0, 3000.0});
        tf.setPoints({{-1000, {1, 1, 1, 0}}, {200, {1, 1, 1, 0}}, {400, {1, 0, 0, 0.6f}}, {3000, {1, 1, 1, 0.9f}}});
        // Visible from 200 (where the ramp up starts) to the end: the map spans that.
        QCOMPARE(visibleRange(tf).min, 200.0);
        QCOMPARE(visibleRange(tf).max, 3000.0);
        const ColourMap& inferno = *ColourMap::byId(QStringLiteral("inferno"));
        const TransferFunction1D out = recoloured(tf, inferno);
        for (double x = -1000; x <= 3000; x += 37) {
            QVERIFY(std::abs(out.evaluate(x).a - tf.evaluate(x).a) < 1e-5f);
            const Rgba c = out.evaluate(x);
            QVERIFY(maxDifference({c.r, c.g, c.b}, inferno.at(std::max(0.0, (x - 200) / 2800))) <= 0.3f / 255.f);
        }
        // Nothing visible: the whole range.
        TransferFunction1D clear({0.0, 10.0});
        clear.setPoints({{0, {1, 1, 1, 0}}, {10, {1, 1, 1, 0}}});
        QCOMPARE(visibleRange(clear).max, 10.0);
        const QImage strip = colourMapStrip(inferno, QSize(64, 4));
        QCOMPARE(strip.pixelColor(0, 0).red(), int(std::lround(inferno.at(0)[0] * 255)));
        QVERIFY(strip.pixelColor(63, 3).red() > 200);  // inferno ends pale yellow
    }

    void importPicksAMapByNameAndSaysWhichExist() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("maps.json"));
        QVERIFY(test::writeFile(path, craftedPresets()));
        QCOMPARE(paraViewMapNames(path), (QStringList{QStringLiteral("hsv-wrap"), QStringLiteral("step-and-sharp"), QStringLiteral("lab-blue-yellow"),
                                                      QStringLiteral("diverging-green-purple")}));
        QString error;
        auto lab = readMap(path, QStringLiteral("lab-blue-yellow"), &error);
        QVERIFY2(lab, qPrintable(error));
        QCOMPARE(lab->range().max, 1000.0);
        QVERIFY(!readMap(path, QStringLiteral("nope"), &error));
        QVERIFY2(error.contains(QLatin1String("nope")) && error.contains(QLatin1String("step-and-sharp")) && error.contains(path), qPrintable(error));
        QVERIFY(!parse("[{\"Name\": \"x\", \"ColorSpace\": \"CMYK\", \"RGBPoints\": [0, 0, 0, 0, 1, 1, 1, 1]}]", QStringLiteral("paraview"),
                       std::nullopt, &error));
        QVERIFY2(error.contains(QLatin1String("CMYK")), qPrintable(error));
        // The first map when no name is given, as before.
        auto first = readMap(path, {}, &error);
        QVERIFY(first);
        QCOMPARE(first->range().min, -50.0);
    }

    void exportsSayWhatTheFormatCannotHold() {
        TransferFunction1D tf({0.0, 100.0}, 1024);
        tf.setField(1);
        tf.setPoints({{0, {0, 0, 0, 0}}, {100, {1, 1, 1, 1}}});
        QVERIFY(lostIn(tf, QStringLiteral("native")).isEmpty());
        const QStringList pv = lostIn(tf, QStringLiteral("paraview"));
        QCOMPARE(pv.size(), 2);  // which field, and the table size
        QVERIFY(lostIn(tf, QStringLiteral("voreen")).join(' ').contains(QLatin1String("1/255")));
        QVERIFY(lostIn(tf, QStringLiteral("inviwo")).join(' ').contains(QLatin1String("fractions")));
        TransferFunction1D plain({0.0, 100.0});
        QVERIFY(lostIn(plain, QStringLiteral("paraview")).isEmpty());
        QVERIFY(lostIn(plain, QStringLiteral("slicer-json")).isEmpty());
    }

    void inviwoRoundTripsAndReadsBothLayouts() {
        TransferFunction1D tf({-1000.0, 3000.0});
        tf.setPoints({{-1000, {0, 0, 0, 0}}, {200, {0.8f, 0.2f, 0.1f, 0.3f}}, {3000, {1, 1, 0.9f, 0.95f}}});
        QString error;
        auto back = parse(TfFormats::serialise(tf, QStringLiteral("inviwo"), {}, &error).value(), QStringLiteral("inviwo"),
                          ValueRange{-1000.0, 3000.0}, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->points().size(), tf.points().size());
        for (std::size_t i = 0; i < tf.points().size(); ++i) {
            QVERIFY(std::abs(back->points()[i].value - tf.points()[i].value) < 1e-6);
            QCOMPARE(back->points()[i].colour, tf.points()[i].colour);
        }
        // Absolute positions (type 1) are data values; the old InviwoTreeData layout is read.
        const QByteArray absolute =
            "<?xml version=\"1.0\" ?><InviwoWorkspace version=\"2\"><maskMin content=\"0\" /><maskMax content=\"1\" /><type content=\"1\" />"
            "<Points><Point><pos content=\"120\" /><rgba x=\"1\" y=\"0\" z=\"0\" w=\"0.5\" /></Point>"
            "<Point><pos content=\"400\" /><rgba x=\"0\" y=\"1\" z=\"0\" w=\"1\" /></Point></Points></InviwoWorkspace>";
        auto abs = parse(absolute, QStringLiteral("inviwo"), ValueRange{0.0, 1000.0}, &error);
        QVERIFY2(abs, qPrintable(error));
        QCOMPARE(abs->points().front().value, 120.0);
        const QByteArray old =
            "<?xml version=\"1.0\" ?><InviwoTreeData version=\"1.0\"><maskMin content=\"0\" /><maskMax content=\"1\" /><dataPoints>"
            "<point><pos x=\"0.25\" y=\"0.5\" /><rgba x=\"1\" y=\"0\" z=\"0\" w=\"0.5\" /></point></dataPoints></InviwoTreeData>";
        auto older = parse(old, QStringLiteral("inviwo"), ValueRange{0.0, 100.0}, &error);
        QVERIFY2(older, qPrintable(error));
        QCOMPARE(older->points().front().value, 25.0);
        QVERIFY(!parse("<VoreenData/>", QStringLiteral("inviwo"), std::nullopt, &error));
        QVERIFY2(error.contains(QLatin1String("VoreenData")), qPrintable(error));
        QCOMPARE(TfFormats::formatForPath(QStringLiteral("a.ITF"))->name, QStringLiteral("inviwo"));
    }

    void paraViewSamplesEveryMapAsWeReadIt() {
        const QString pvpython = QStandardPaths::findExecutable(QStringLiteral("pvpython"));
        if (pvpython.isEmpty()) QFAIL("Debian's paraview (pvpython) is not installed: the comparison with ParaView's own sampling is not run");
        QTemporaryDir dir;
        const QString crafted = dir.filePath(QStringLiteral("crafted.json"));
        QVERIFY(test::writeFile(crafted, craftedPresets()));
        QFile bundledFile(kBundled);
        QVERIFY(bundledFile.open(QIODevice::ReadOnly));
        const QByteArray bundledJson = bundledFile.readAll();
        for (const auto& [path, json] : {std::pair{kBundled, bundledJson}, std::pair{crafted, craftedPresets()}}) {
            const std::vector<MapInfo> maps = mapsOf(json);
            QStringList names;
            for (const MapInfo& m : maps) names << m.name;
            QString error;
            const auto theirs = paraViewSamples(pvpython, path, names, &error);
            QVERIFY2(theirs.size() == maps.size(), qPrintable(error));
            for (const MapInfo& m : maps) {
                auto tf = readMap(path, m.name, &error);
                QVERIFY2(tf, qPrintable(error));
                int where = 0;
                const float w = worst(ourSamples(*tf, m.lo, m.hi), theirs.at(m.name), m.opacity, &where);
                QVERIFY2(w <= 1.f / 255.f, qPrintable(QStringLiteral("%1: %2/255 at sample %3").arg(m.name).arg(w * 255).arg(where)));
            }
        }
    }

    void paraViewReadsWhatWeWriteBackTheSame() {
        const QString pvpython = QStandardPaths::findExecutable(QStringLiteral("pvpython"));
        if (pvpython.isEmpty()) QFAIL("Debian's paraview (pvpython) is not installed: the round trip through ParaView's reader is not run");
        QTemporaryDir dir;
        const QString crafted = dir.filePath(QStringLiteral("crafted.json"));
        QVERIFY(test::writeFile(crafted, craftedPresets()));
        QString error;
        // A diverging map, a Step one with a sharp opacity step, and Lab: read, written back as
        // ParaView JSON (RGB points), and sampled by ParaView against our own sampling.
        for (const MapInfo& m : mapsOf(craftedPresets())) {
            auto tf = readMap(crafted, m.name, &error);
            QVERIFY2(tf, qPrintable(error));
            const QString out = dir.filePath(QStringLiteral("back-%1.json").arg(m.name));
            QVERIFY2(TfFormats::write(*tf, out, {}, &error, QStringLiteral("paraview")), qPrintable(error));
            const auto theirs = paraViewSamples(pvpython, out, {QStringLiteral("TF Designer")}, &error);
            QVERIFY2(theirs.size() == 1, qPrintable(error));
            int where = 0;
            const float w = worst(ourSamples(*tf, m.lo, m.hi), theirs.begin()->second, true, &where);
            QVERIFY2(w <= 1.f / 255.f, qPrintable(QStringLiteral("%1 written back: %2/255 at sample %3").arg(m.name).arg(w * 255).arg(where)));
        }
    }
};

QTEST_GUILESS_MAIN(TestColourMaps)
#include "test_colourmaps.moc"
