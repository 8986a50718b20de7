// tfdesigner-cli: TF Designer without a display. Commands:
//   info [PATH...] [--series N] [--raw SPEC] [--json]
//                            every DICOM series (and skipped file) of a folder, DICOMDIR or file, or
//                            one volume: dimensions, type, spacing, origin, direction, value range
//   convert PATH [--series N | --series N,M,... | --all] [--volume V] [--raw SPEC] -o OUT.nrrd|.nhdr|.mha|.mhd|.nii|.nii.gz
//                            writes one volume with its full geometry
//   render [PATH] [--tf TF] -o out.png [--size WxH] [--azimuth A] [--elevation E] [--step S]
//          [--shading] [--no-preintegration | --full-preintegration]
//                            one image through the CPU reference renderer (no display needed)
//   bench-render [--volume PATH] [--tf TF] [--size N] [--step S] [--shading] [--backend raycast|slicer]
//                [--frames N] [--azimuth A] [--preintegration post|simplified|full] [--interactive]
//                            median ms/frame of a GL back-end on a turning camera (needs a display)
//   plugins [--json]         the plugins the application would load, and why any failed
//   boundary [PATH] [--json] sigma, boundary values and p(v) (Kindlmann-Durkin boundary emphasis)
//   gallery [PATH] [--seed S] [--count N] -o sheet.png
//                            the level-1 gallery rendered by the CPU renderer as one contact sheet
//   tf convert IN OUT [--range MIN MAX] [--format NAME]
//                            converts a TF between TF Designer, ParaView, Slicer, ImageVis3D and
//                            Voreen formats (chosen by extension, or --format for OUT)
//   som train VOLUME [--attributes A,B,..] [--weights W,..] [--map grid:WxH|sphere:F]
//             [--steps1 N] [--steps2 N] [--seed S] [--background T] -o map.json
//                            trains a self-organizing map on the voxel signatures (QE/TE, times)
//   som reduce VOLUME map.json -o coords.nrrd
//                            map coordinates of every voxel through the map's RBF interpolant
// No PATH means the built-in sample.

#include "tfd/BoundaryEmphasis.h"
#include "tfd/CpuRenderer.h"
#include "tfd/Document.h"
#include "tfd/GalleryDesign.h"
#include "tfd/HostContext.h"
#include "tfd/JobRunner.h"
#include "tfd/PluginManager.h"
#include "tfd/SomReduction.h"
#include "tfd/TfFormats.h"
#include "tfd/Version.h"
#include "tfd/VolumeIO.h"

#include "CliOutput.h"
#include "ImportCommands.h"
#include "BenchRenderCommand.h"
#include "RenderCommand.h"

#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFile>
#include <QCoreApplication>
#include <QGuiApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QPainter>
#include <QTextStream>

#include <cmath>
#include <optional>
#include <random>

#include <cstdio>

namespace {

using cli::err;
using cli::StderrProgress;
using cli::out;
using cli::text;


int commandPlugins(bool json) {
    tfd::Document document;
    tfd::JobRunner jobs;
    tfd::HostContext context(document, jobs);
    tfd::PluginManager manager;
    manager.loadAll(context);
    if (json) {
        QJsonArray list;
        for (const auto& spec : manager.plugins()) {
            const bool ok = spec.state == tfd::PluginSpec::State::Initialized;
            list.append(QJsonObject{{"file", spec.file}, {"id", spec.id}, {"name", spec.name}, {"version", spec.version},
                                    {"category", spec.category}, {"loaded", ok}, {"error", spec.error}});
        }
        out() << QJsonDocument(QJsonObject{{"searchPaths", QJsonArray::fromStringList(manager.searchPaths())}, {"plugins", list}})
                     .toJson(QJsonDocument::Indented);
    } else {
        out() << text("Searched: %1").arg(manager.searchPaths().join(QStringLiteral(", "))) << '\n';
        for (const auto& spec : manager.plugins()) {
            if (spec.state == tfd::PluginSpec::State::Initialized)
                out() << text("loaded  %1 %2 (%3)  %4").arg(spec.id, spec.version, spec.category, spec.file) << '\n';
            else
                out() << text("FAILED  %1: %2").arg(spec.file, spec.error) << '\n';
        }
        out().flush();
    }
    manager.shutdownAll();
    return manager.failed().empty() ? 0 : 3;
}

std::shared_ptr<tfd::Volume> openOrFail(const QString& source) {
    tfd::NullJobControl control;
    QString error;
    auto volume = tfd::VolumeIO::open(source, control, &error);
    if (!volume) err() << error << Qt::endl;
    return volume;
}

int commandBoundary(const QStringList& args, bool json) {
    auto volume = openOrFail(args.value(1, tfd::VolumeIO::sampleSource()));
    if (!volume) return 1;
    const auto tf = tfd::TransferFunction1D::defaultFor(volume->primary(), volume->modality);
    const auto a = tfd::BoundaryAnalysis::compute(*volume, tf.range());
    auto arr = [](const std::vector<double>& v) {
        QJsonArray out;
        for (double x : v) out.append(std::isfinite(x) ? QJsonValue(x) : QJsonValue());
        return out;
    };
    if (json) {
        QJsonArray boundaries, materials;
        for (const auto& b : a.boundaries)
            boundaries.append(QJsonObject{{"centre", b.centre}, {"lower", b.lower}, {"upper", b.upper}, {"width", b.width()},
                                          {"strength", b.strength}, {"below", b.below}, {"above", b.above},
                                          {"voxels", double(b.voxels)}});
        for (const auto& m : a.materials)
            materials.append(QJsonObject{{"value", m.value}, {"prominence", m.prominence}, {"fraction", m.fraction}, {"spread", m.spread},
                                         {"implicit", m.implicit}, {"minor", m.minor}});
        out() << QJsonDocument(QJsonObject{{"sigma", a.sigma}, {"sigma_mm", a.sigmaMm()}, {"sigma_measured", a.sigmaMeasured},
                                           {"voxel_size_mm", a.voxelSize}, {"kernel", a.kernel}, {"values", arr(a.binCentres)},
                                           {"g", arr(a.g)}, {"h", arr(a.h)}, {"p", arr(a.p)},
                                           {"boundary_values", arr(a.boundaryValues)}, {"boundaries", boundaries},
                                           {"materials", materials}})
                     .toJson(QJsonDocument::Compact)
              << Qt::endl;
        return 0;
    }
    out() << text("sigma: %1 voxels, %2 mm (measured with the filters: %3 voxels; voxel %4 mm)")
                 .arg(a.sigma).arg(a.sigmaMm()).arg(a.sigmaMeasured).arg(a.voxelSize)
          << '\n'
          << text("g max: %1, h range: [%2, %3]").arg(a.gMax).arg(a.hMin).arg(a.hMax) << '\n'
          << text("materials:");
    for (const auto& m : a.materials) out() << ' ' << m.value << (m.implicit ? "*" : m.minor ? "'" : "");
    out() << '\n' << text("%1 boundaries (centre [interval] strength, materials below/above):").arg(a.boundaries.size()) << '\n';
    for (const auto& b : a.boundaries)
        out() << text("  %1 [%2, %3] g %4, %5 / %6")
                     .arg(b.centre, 0, 'f', 1).arg(b.lower, 0, 'f', 1).arg(b.upper, 0, 'f', 1).arg(b.strength, 0, 'f', 2)
                     .arg(b.below).arg(b.above)
              << '\n';
    out() << text("value\tcount\tg\th\tp") << '\n';
    for (std::size_t i = 0; i < a.binCentres.size(); ++i)
        out() << a.binCentres[i] << '\t' << a.counts[i] << '\t' << a.g[i] << '\t' << a.h[i] << '\t'
              << (std::isfinite(a.p[i]) ? QString::number(a.p[i]) : QStringLiteral("-")) << '\n';
    out().flush();
    return 0;
}

struct GalleryArguments {
    quint64 seed = 2007;
    int count = 36;
    int tileSize = 128;
    QString palette = QStringLiteral("random");
    std::optional<tfd::Camera> camera;
    QString output;
    bool json = false;
};

// The level-1 gallery as a contact sheet, drawn by the CPU reference renderer with the thumbnail
// settings the app uses (shaded, pre-integrated): coverage of the boundaries, grouped by look.
int commandGallery(const QStringList& args, const GalleryArguments& g) {
    if (g.output.isEmpty()) {
        err() << text("gallery needs -o sheet.png") << Qt::endl;
        return 2;
    }
    auto volume = openOrFail(args.value(1, tfd::VolumeIO::sampleSource()));
    if (!volume) return 1;
    const auto base = tfd::TransferFunction1D::defaultFor(volume->primary(), volume->modality);
    QElapsedTimer analysisTimer;
    analysisTimer.start();
    const auto a = tfd::BoundaryAnalysis::compute(*volume, base.range());
    const qint64 analysisMs = analysisTimer.elapsed();
    std::mt19937_64 rng(g.seed);
    tfd::TfGenerationParameters gen;
    gen.colours = g.palette == QLatin1String("tissue") ? tfd::BoundaryColours::Tissue : tfd::BoundaryColours::Random;
    gen.modality = volume->modality;
    gen.tableSize = base.tableSize();
    tfd::ViewState view;
    view.camera = g.camera.value_or(tfd::Camera::home(volume->direction()));
    const QColor background = tfd::RenderOptions{}.background;
    auto render = [&](const std::vector<tfd::TransferFunction1D>& tfs, QSize size) {
        std::vector<QImage> images;
        const tfd::RenderOptions options = tfd::thumbnailOptions(*volume, size);
        for (const auto& tf : tfs) images.push_back(tfd::renderVolume(*volume, tf, view, options));
        return images;
    };
    QElapsedTimer timer;
    timer.start();
    tfd::gallery::SelectionRules rules;
    rules.count = g.count;
    const auto gallery = tfd::gallery::buildGallery(
        tfd::gallery::GalleryAssembly::fresh(std::make_shared<tfd::BoundaryAnalysis>(a), gen, rules, rng, background.rgb()),
        QSize(g.tileSize, g.tileSize), render);
    const qint64 ms = timer.elapsed();
    const int tiles = int(gallery.thumbnails().size());
    const int columns = std::max(1, int(std::ceil(std::sqrt(double(std::max(1, tiles)))))), rows = (tiles + columns - 1) / columns;
    constexpr int kGap = 4, kCaption = 14;
    const int tile = g.tileSize;
    QImage sheet(columns * (tile + kGap) + kGap, std::max(1, rows) * (tile + kGap + kCaption) + kGap, QImage::Format_RGB32);
    sheet.fill(QColor(12, 12, 14));
    QPainter painter(&sheet);
    QFont font = painter.font();
    font.setPixelSize(10);
    painter.setFont(font);
    QJsonArray tileList;
    std::vector<tfd::gallery::LookSignature> looks;
    for (int i = 0; i < tiles; ++i) {
        const auto& t = gallery.tiles()[std::size_t(i)];
        const auto& design = gallery.design(i);
        const int x = kGap + (i % columns) * (tile + kGap), y = kGap + (i / columns) * (tile + kGap + kCaption);
        painter.drawImage(x, y, gallery.thumbnails()[std::size_t(i)]);
        QString caption = design.label();
        if (t.members.size() > 1) caption += text("  x%1").arg(t.members.size());
        painter.setPen(QColor(200, 200, 210));
        painter.drawText(QRect(x, y + tile, tile, kCaption), Qt::AlignCenter, caption);
        looks.push_back(tfd::gallery::LookSignature::of(gallery.thumbnails()[std::size_t(i)], background.rgb()));
        QJsonArray bs, mats;
        for (const auto& e : design.emphasis) (e.kind == tfd::Emphasis::Kind::Boundary ? bs : mats).append(e.index);
        tileList.append(QJsonObject{{"boundaries", bs}, {"materials", mats}, {"count", int(t.members.size())}, {"visible", looks.back().visibleFraction},
                                    {"speckle", looks.back().speckleFraction}});
    }
    painter.end();
    if (!sheet.save(g.output)) {
        err() << text("%1: cannot be written.").arg(g.output) << Qt::endl;
        return 1;
    }
    const int distinct = tfd::gallery::distinctLooks(looks);
    if (g.json) {
        out() << QJsonDocument(QJsonObject{{"sheet", g.output}, {"seed", double(g.seed)}, {"tiles", tileList},
                                           {"candidates", int(gallery.candidates().size())}, {"distinct_looks", distinct},
                                           {"boundaries", int(a.boundaries.size())}, {"sigma", a.sigma}, {"milliseconds", double(ms)},
                                           {"analysis_milliseconds", double(analysisMs)}})
                     .toJson(QJsonDocument::Compact)
              << Qt::endl;
        return 0;
    }
    out() << text("%1: %2 tiles (%3 distinct looks) from %4 candidates over %5 boundaries, seed %6, sigma %7 voxels, %8 ms")
                 .arg(g.output).arg(tiles).arg(distinct).arg(gallery.candidates().size()).arg(a.boundaries.size()).arg(g.seed)
                 .arg(a.sigma, 0, 'f', 2).arg(ms)
          << Qt::endl;
    return 0;
}

int commandTfConvert(const QStringList& args, const QStringList& range, const QString& format) {
    if (args.size() != 4 || args[1] != QLatin1String("convert")) {
        err() << text("usage: tfdesigner-cli tf convert IN OUT [--range MIN MAX] [--format NAME]") << Qt::endl;
        return 2;
    }
    std::optional<tfd::ValueRange> r;
    if (!range.isEmpty()) {
        bool ok1 = false, ok2 = false;
        const QStringList mm = range.join(QLatin1Char(' ')).split(QRegularExpression(QStringLiteral("[ ,]+")), Qt::SkipEmptyParts);
        const double lo = mm.value(0).toDouble(&ok1), hi = mm.value(1).toDouble(&ok2);
        if (!ok1 || !ok2 || !(hi > lo)) {
            err() << text("--range needs two numbers MIN MAX with MIN < MAX.") << Qt::endl;
            return 2;
        }
        r = tfd::ValueRange{lo, hi};
    }
    std::optional<tfd::TfFormats::Format> outFormat;
    if (!format.isEmpty()) {
        outFormat = tfd::TfFormats::formatByName(format);
        if (!outFormat) {
            err() << text("Unknown --format \"%1\" (native, paraview, slicer-vp, slicer-json, imagevis3d, voreen).").arg(format) << Qt::endl;
            return 2;
        }
    }
    QString error;
    auto tf = tfd::TfFormats::read(args[2], r, &error);
    if (!tf) {
        err() << error << Qt::endl;
        return 1;
    }
    if (!tfd::TfFormats::write(*tf, args[3], &error, outFormat)) {
        err() << error << Qt::endl;
        return 1;
    }
    out() << text("%1 -> %2: %3 points over [%4, %5]").arg(args[2], args[3]).arg(tf->points().size()).arg(tf->range().min).arg(tf->range().max)
          << Qt::endl;
    return 0;
}


struct SomOptions {
    QString attributes, weights, map, steps1, steps2, background, output;
    std::uint64_t seed = 1;
};

std::shared_ptr<tfd::Volume> openVolume(const QString& source) {
    tfd::NullJobControl control;
    QString error;
    auto volume = tfd::VolumeIO::open(source, control, &error);
    if (!volume) err() << error << Qt::endl;
    return volume;
}

int commandSomTrain(const QStringList& args, const SomOptions& o) {
    if (args.size() < 3 || o.output.isEmpty()) {
        err() << text("Usage: som train VOLUME [--attributes scalar,gradient,d2] [--weights 1,1,0.7] [--map grid:32x32|sphere:10] "
                      "[--steps1 N] [--steps2 N] [--seed S] [--background T] -o map.json")
              << Qt::endl;
        return 2;
    }
    tfd::SomModel model;
    if (!o.attributes.isEmpty()) {
        model.signature.attributes.clear();
        for (const QString& name : o.attributes.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            const auto spec = tfd::parseSomAttribute(name);
            if (!spec) {
                err() << text("Unknown attribute \"%1\" (scalar, gradient, d2, mean, stddev, skew, x, y, z, field:K).").arg(name) << Qt::endl;
                return 2;
            }
            model.signature.attributes.push_back(*spec);
        }
    }
    if (!o.weights.isEmpty()) {
        const QStringList w = o.weights.split(QLatin1Char(','), Qt::SkipEmptyParts);
        if (w.size() != qsizetype(model.signature.attributes.size())) {
            err() << text("--weights gives %1 weights for %2 attributes.").arg(w.size()).arg(model.signature.attributes.size()) << Qt::endl;
            return 2;
        }
        for (qsizetype i = 0; i < w.size(); ++i) {
            bool ok = false;
            const double v = w[i].toDouble(&ok);
            if (!ok || !(v >= 0.0) || !std::isfinite(v)) {
                err() << text("Weight \"%1\" is not a non-negative number.").arg(w[i]) << Qt::endl;
                return 2;
            }
            model.signature.attributes[std::size_t(i)].weight = v;
        }
    }
    if (!o.background.isEmpty()) {
        bool ok = false;
        model.signature.backgroundThreshold = o.background.toDouble(&ok);
        model.signature.removeBackground = true;
        if (!ok || model.signature.backgroundThreshold < 0 || model.signature.backgroundThreshold > 1) {
            err() << text("--background must be a threshold from 0 to 1 (normalised value).") << Qt::endl;
            return 2;
        }
    }
    const auto topology = tfd::SomTopology::parse(o.map.isEmpty() ? QStringLiteral("grid:32x32") : o.map);
    if (!topology) {
        err() << text("--map must be grid:WxH (2 to 64 per side) or sphere:F (1 to 40 subdivisions), not \"%1\".").arg(o.map) << Qt::endl;
        return 2;
    }
    tfd::SomTrainingParameters params = tfd::SomTrainingParameters::defaultsFor(*topology);
    params.seed = o.seed;
    for (auto [text_, target] : {std::pair{o.steps1, &params.steps1}, std::pair{o.steps2, &params.steps2}}) {
        if (text_.isEmpty()) continue;
        bool ok = false;
        const long long v = text_.toLongLong(&ok);
        if (!ok || v < 0 || v > 1'000'000'000LL) {
            err() << text("Step counts must be whole numbers from 0 to 1e9, not \"%1\".").arg(text_) << Qt::endl;
            return 2;
        }
        *target = v;
    }
    auto volume = openVolume(args[2]);
    if (!volume) return 1;
    try {
        QElapsedTimer timer;
        timer.start();
        StderrProgress sigProgress(text("signatures"));
        const tfd::Signatures sig = tfd::Signatures::compute(*volume, model.signature, {}, &sigProgress);
        const double sigSeconds = double(timer.elapsed()) / 1000.0;
        model.ranges = sig.ranges();
        const std::vector<float> cases = sig.sampleCases(1'000'000, params.seed);
        const std::size_t caseCount = cases.size() / std::size_t(sig.dimension());
        model.map = std::make_shared<tfd::SomMap>(topology, sig.weights(), params.seed);
        StderrProgress trainProgress(text("training"));
        model.report = model.map->train(cases.data(), caseCount, params, &trainProgress);
        out() << text("signatures: %1 voxels, %2 attributes, %3 background, %4 s")
                     .arg(sig.voxelCount()).arg(sig.dimension()).arg(sig.backgroundCount()).arg(sigSeconds, 0, 'f', 3)
              << Qt::endl;
        out() << text("map: %1 (%2 cells), %3 training cases").arg(topology->text()).arg(topology->cellCount()).arg(caseCount) << Qt::endl;
        out() << text("stage 1: %1 steps, %2 s, QE %3, TE %4")
                     .arg(params.steps1).arg(model.report.seconds1, 0, 'f', 3)
                     .arg(model.report.afterStage1.quantizationError, 0, 'f', 5).arg(model.report.afterStage1.topographicError, 0, 'f', 4)
              << Qt::endl;
        out() << text("stage 2: %1 steps, %2 s, QE %3, TE %4")
                     .arg(params.steps2).arg(model.report.seconds2, 0, 'f', 3)
                     .arg(model.report.afterStage2.quantizationError, 0, 'f', 5).arg(model.report.afterStage2.topographicError, 0, 'f', 4)
              << Qt::endl;
    } catch (const std::exception& e) {
        err() << QString::fromStdString(e.what()) << Qt::endl;
        return 1;
    }
    QFile f(o.output);
    if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(model.toJson()).toJson(QJsonDocument::Compact)) < 0) {
        err() << text("Cannot write %1: %2").arg(o.output, f.errorString()) << Qt::endl;
        return 1;
    }
    out() << text("wrote %1").arg(o.output) << Qt::endl;
    return 0;
}

int commandSomReduce(const QStringList& args, const SomOptions& o) {
    if (args.size() < 4 || o.output.isEmpty()) {
        err() << text("Usage: som reduce VOLUME map.json -o coords.nrrd") << Qt::endl;
        return 2;
    }
    QFile f(args[3]);
    if (!f.open(QIODevice::ReadOnly)) {
        err() << text("Cannot read %1: %2").arg(args[3], f.errorString()) << Qt::endl;
        return 1;
    }
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &parseError);
    QString error;
    auto model = doc.isObject() ? tfd::SomModel::fromJson(doc.object(), &error) : std::nullopt;
    if (!model) {
        err() << text("%1: %2").arg(args[3], doc.isObject() ? error : parseError.errorString()) << Qt::endl;
        return 1;
    }
    auto volume = openVolume(args[2]);
    if (!volume) return 1;
    try {
        QElapsedTimer timer;
        timer.start();
        const tfd::Signatures sig = tfd::Signatures::compute(*volume, model->signature, model->ranges);
        const double sigSeconds = double(timer.restart()) / 1000.0;
        const tfd::RbfMap rbf(*model->map);
        const double fitSeconds = double(timer.restart()) / 1000.0;
        StderrProgress reduceProgress(text("reduction"));
        auto coords = rbf.reduce(sig, model->id(QString()), &reduceProgress);
        const double reduceSeconds = double(timer.restart()) / 1000.0;
        if (!tfd::writeMapCoordinatesNrrd(*coords, *volume, o.output, &error)) {
            err() << error << Qt::endl;
            return 1;
        }
        out() << text("signatures %1 s; RBF fit %2 s (%3 centres, shape %4, LOO error %5); reduction %6 s; wrote %7")
                     .arg(sigSeconds, 0, 'f', 3).arg(fitSeconds, 0, 'f', 3).arg(rbf.centreCount()).arg(rbf.shape(), 0, 'g', 4)
                     .arg(rbf.leaveOneOutError(), 0, 'g', 3).arg(reduceSeconds, 0, 'f', 3).arg(o.output)
              << Qt::endl;
    } catch (const std::exception& e) {
        err() << QString::fromStdString(e.what()) << Qt::endl;
        return 1;
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    // bench-render needs a GL context, hence a GUI application; everything else runs headless.
    if (argc > 1 && qstrcmp(argv[1], "bench-render") == 0) {
        QGuiApplication app(argc, argv);
        QStringList arguments = app.arguments();
        arguments.removeAt(1);
        return cli::commandBenchRender(arguments);
    }
    // The gallery's contact sheet has captions: fonts need a GUI application, which the offscreen
    // platform gives without a display.
    const bool captions = argc > 1 && qstrcmp(argv[1], "gallery") == 0;
    if (captions && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    std::unique_ptr<QCoreApplication> application =
        captions ? std::make_unique<QGuiApplication>(argc, argv) : std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication& app = *application;
    QCoreApplication::setOrganizationName(QStringLiteral("TFDesigner"));
    QCoreApplication::setApplicationName(QStringLiteral("tfdesigner-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(TFD_VERSION_STRING));

    QCommandLineParser parser;
    parser.setApplicationDescription(text("TF Designer on the command line.\n\n"
                                        "Commands:\n"
                                        "  info [PATH...] [--series N] [--raw SPEC] [--json]\n"
                                        "                every DICOM series of a folder/DICOMDIR/file and the files skipped, or\n"
                                        "                one volume (several PATHs: one multi-field volume; none: the sample)\n"
                                        "  convert PATH [--series N | --series N,M,... | --all] [--volume V] [--raw SPEC] -o OUT\n"
                                        "                write .nrrd, .nhdr, .mha, .mhd, .nii or .nii.gz with full geometry; several\n"
                                        "                series from one scan with {index} or {number} in OUT\n"
                                        "  render [PATH] [--tf TF] -o out.png [--size WxH] [--azimuth A] [--elevation E]\n"
                                        "         [--step S] [--shading] [--no-preintegration | --full-preintegration]\n"
                                        "                one image through the CPU reference renderer\n"
                                        "  plugins       list the plugins found and why any failed to load\n"
                                        "  boundary [PATH] [--json]   sigma, boundary values and p(v)\n"
                                        "  gallery [PATH] [--seed S] [--count N] [--palette random|tissue] [--size N]\n"
                                        "          [--azimuth A --elevation E] [--json] -o sheet.png\n"
                                        "                the boundary-emphasis gallery as a contact sheet (one tile per look)\n"
                                        "  tf convert IN OUT [--range MIN MAX] [--format NAME]\n"
                                        "                convert a TF between native .json, ParaView .pv.json, Slicer .vp and\n"
                                        "                .vp.json, ImageVis3D .1dt and Voreen .tfi\n"
                                        "  som train VOLUME [--attributes scalar,gradient,d2] [--weights 1,1,0.7]\n"
                                        "            [--map grid:32x32|sphere:10] [--steps1 N --steps2 N --seed S] -o map.json\n"
                                        "                train a self-organizing map on voxel signatures\n"
                                        "  som reduce VOLUME map.json -o coords.nrrd\n"
                                        "                map coordinates of every voxel (3 x uint16 NRRD)"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("command"), text("info | plugins | tf convert"));
    QCommandLineOption json(QStringLiteral("json"), text("Print JSON instead of text."));
    parser.addOption(json);
    QCommandLineOption range(QStringLiteral("range"), text("Data range MIN MAX for formats without data units (tf convert)."),
                             QStringLiteral("min max"));
    parser.addOption(range);
    QCommandLineOption format(QStringLiteral("format"), text("Output format for tf convert."), QStringLiteral("name"));
    parser.addOption(format);
    QCommandLineOption seed(QStringLiteral("seed"), text("Random seed (gallery)."), QStringLiteral("S"), QStringLiteral("2007"));
    parser.addOption(seed);
    QCommandLineOption count(QStringLiteral("count"), text("Number of thumbnails (gallery)."), QStringLiteral("N"), QStringLiteral("36"));
    parser.addOption(count);
    QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")}, text("Output file."), QStringLiteral("file"));
    parser.addOption(output);
    QCommandLineOption attributes(QStringLiteral("attributes"), text("Signature attributes (som train)."), QStringLiteral("list"));
    QCommandLineOption weights(QStringLiteral("weights"), text("Attribute weights (som train)."), QStringLiteral("list"));
    QCommandLineOption mapOption(QStringLiteral("map"), text("grid:WxH or sphere:F (som train)."), QStringLiteral("map"));
    QCommandLineOption steps1(QStringLiteral("steps1"), text("Stage-1 steps (som train)."), QStringLiteral("N"));
    QCommandLineOption steps2(QStringLiteral("steps2"), text("Stage-2 steps (som train)."), QStringLiteral("N"));
    QCommandLineOption background(QStringLiteral("background"), text("Remove background below this normalised value (som train)."),
                                  QStringLiteral("T"));
    for (const auto* o : {&attributes, &weights, &mapOption, &steps1, &steps2, &background}) parser.addOption(*o);
    QCommandLineOption seriesOption(QStringLiteral("series"), text("DICOM series index, as info lists them (info, convert; a list N,M,... for convert)."),
                                    QStringLiteral("N"));
    QCommandLineOption rawOption(QStringLiteral("raw"), text("Read PATH as raw voxels: WxHxD:TYPE[:little|big[:HEADERBYTES[:SXxSYxSZ]]]."),
                                 QStringLiteral("spec"));
    parser.addOption(seriesOption);
    parser.addOption(rawOption);
    QCommandLineOption allOption(QStringLiteral("all"), text("Every series of a DICOM folder, from one scan (convert; -o with {index} or {number})."));
    QCommandLineOption volumeOption(QStringLiteral("volume"), text("Of a 4D DICOM series, only this volume (convert)."), QStringLiteral("V"));
    parser.addOption(allOption);
    parser.addOption(volumeOption);
    QCommandLineOption tfOption(QStringLiteral("tf"), text("Transfer function file, any format tf convert reads (render)."), QStringLiteral("file"));
    QCommandLineOption sizeOption(QStringLiteral("size"), text("Image size WxH (render)."), QStringLiteral("WxH"), QStringLiteral("512x512"));
    QCommandLineOption azimuthOption(QStringLiteral("azimuth"), text("Camera azimuth in degrees (render)."), QStringLiteral("A"), QStringLiteral("30"));
    QCommandLineOption elevationOption(QStringLiteral("elevation"), text("Camera elevation in degrees (render)."), QStringLiteral("E"), QStringLiteral("20"));
    QCommandLineOption stepOption(QStringLiteral("step"), text("Sample distance in voxels (render)."), QStringLiteral("S"), QStringLiteral("0.5"));
    QCommandLineOption shadingOption(QStringLiteral("shading"), text("Phong shading with gradient normals (render)."));
    QCommandLineOption noPreintegration(QStringLiteral("no-preintegration"), text("Post-classification instead of pre-integration (render)."));
    QCommandLineOption fullPreintegration(QStringLiteral("full-preintegration"),
                                          text("Full pre-integration, self-attenuation inside each slab (render)."));
    QCommandLineOption paletteOption(QStringLiteral("palette"), text("Colours of generated TFs: random or tissue (gallery)."),
                                     QStringLiteral("name"), QStringLiteral("random"));
    for (const auto* o : {&tfOption, &sizeOption, &azimuthOption, &elevationOption, &stepOption, &shadingOption, &noPreintegration,
                          &fullPreintegration, &paletteOption})
        parser.addOption(*o);
    parser.process(app);

    const QStringList args = parser.positionalArguments();
    const QString command = args.value(0);
    if (command == QLatin1String("info")) return cli::commandInfo(args.mid(1), parser.value(seriesOption), parser.value(rawOption), parser.isSet(json));
    if (command == QLatin1String("render")) {
        cli::RenderArguments r;
        QString error;
        r.source = cli::sourceFrom(args.mid(1), parser.value(seriesOption), parser.value(rawOption), &error);
        if (r.source.isEmpty()) {
            err() << error << Qt::endl;
            return 2;
        }
        r.tfPath = parser.value(tfOption);
        r.output = parser.value(output);
        r.size = parser.value(sizeOption);
        bool okA = false, okE = false, okS = false;
        r.azimuth = parser.value(azimuthOption).toDouble(&okA);
        r.elevation = parser.value(elevationOption).toDouble(&okE);
        r.step = parser.value(stepOption).toDouble(&okS);
        if (!okA || !okE || !okS) {
            err() << text("--azimuth, --elevation and --step take numbers.") << Qt::endl;
            return 2;
        }
        r.shading = parser.isSet(shadingOption);
        r.preIntegrated = !parser.isSet(noPreintegration);
        r.fullPreIntegration = parser.isSet(fullPreintegration);
        return cli::commandRender(r);
    }
    if (command == QLatin1String("convert")) {
        cli::ConvertArguments c;
        c.series = parser.value(seriesOption);
        c.all = parser.isSet(allOption);
        c.raw = parser.value(rawOption);
        c.output = parser.value(output);
        if (parser.isSet(volumeOption)) {
            bool ok = false;
            c.volume = parser.value(volumeOption).toInt(&ok);
            if (!ok || c.volume < 0) {
                err() << text("--volume takes a volume index of a 4D series (0, 1, ...).") << Qt::endl;
                return 2;
            }
        }
        return cli::commandConvert(args.mid(1), c);
    }
    if (command == QLatin1String("plugins")) return commandPlugins(parser.isSet(json));
    if (command == QLatin1String("boundary")) return commandBoundary(args, parser.isSet(json));
    if (command == QLatin1String("gallery")) {
        GalleryArguments g;
        bool ok = false;
        g.count = parser.value(count).toInt(&ok);
        if (!ok || g.count < 1 || g.count > 400) {
            err() << text("--count must be a whole number from 1 to 400.") << Qt::endl;
            return 2;
        }
        g.seed = parser.value(seed).toULongLong();
        g.output = parser.value(output);
        g.json = parser.isSet(json);
        g.palette = parser.value(paletteOption);
        if (g.palette != QLatin1String("random") && g.palette != QLatin1String("tissue")) {
            err() << text("--palette is random or tissue.") << Qt::endl;
            return 2;
        }
        if (parser.isSet(sizeOption)) {
            g.tileSize = parser.value(sizeOption).section(QLatin1Char('x'), 0, 0).toInt(&ok);
            if (!ok || g.tileSize < 32 || g.tileSize > 1024) {
                err() << text("--size is the tile size in pixels, 32 to 1024.") << Qt::endl;
                return 2;
            }
        }
        if (parser.isSet(azimuthOption) || parser.isSet(elevationOption)) {
            tfd::Camera c;
            c.azimuth = parser.value(azimuthOption).toFloat();
            c.elevation = parser.value(elevationOption).toFloat();
            g.camera = c;
        }
        return commandGallery(args, g);
    }
    if (command == QLatin1String("som")) {
        SomOptions o{parser.value(attributes), parser.value(weights), parser.value(mapOption), parser.value(steps1),
                     parser.value(steps2),     parser.value(background), parser.value(output), 1};
        o.seed = parser.isSet(seed) ? parser.value(seed).toULongLong() : 1;
        if (args.value(1) == QLatin1String("train")) return commandSomTrain(args, o);
        if (args.value(1) == QLatin1String("reduce")) return commandSomReduce(args, o);
        err() << text("som needs train or reduce.") << Qt::endl;
        return 2;
    }
    if (command == QLatin1String("tf")) {
        // "--range MIN MAX": the option takes MIN; MAX is the next positional argument.
        QStringList rest = args;
        QStringList rangeValues = parser.values(range);
        if (!rangeValues.isEmpty() && rest.size() == 5) rangeValues << rest.takeLast();
        return commandTfConvert(rest, rangeValues, parser.value(format));
    }
    err() << (command.isEmpty() ? text("No command given.") : text("Unknown command \"%1\".").arg(command)) << '\n'
          << parser.helpText();
    return 2;
}
