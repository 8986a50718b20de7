#include "SomCliCommand.h"

#include "SomReduction.h"

#include "tfd/Document.h"

#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>

#include <cmath>
#include <optional>

namespace tfd::som {

namespace {

// Output is English on purpose: scripts parse it, and it must not change with the locale.
QString text(const char* s) { return QString::fromUtf8(s); }

struct SomOptions {
    QStringList positional;
    QString attributes, weights, map, steps1, steps2, background, output;
    std::uint64_t seed = 1;
};

std::optional<SomOptions> parseOptions(const QStringList& arguments, QTextStream& err) {
    QCommandLineParser parser;
    const QCommandLineOption attributes(QStringLiteral("attributes"), text("Signature attributes."), QStringLiteral("list"));
    const QCommandLineOption weights(QStringLiteral("weights"), text("Attribute weights."), QStringLiteral("list"));
    const QCommandLineOption map(QStringLiteral("map"), text("grid:WxH or sphere:F."), QStringLiteral("map"));
    const QCommandLineOption steps1(QStringLiteral("steps1"), text("Stage-1 steps."), QStringLiteral("N"));
    const QCommandLineOption steps2(QStringLiteral("steps2"), text("Stage-2 steps."), QStringLiteral("N"));
    const QCommandLineOption seed(QStringLiteral("seed"), text("Random seed."), QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption background(QStringLiteral("background"), text("Remove background below this normalised value."), QStringLiteral("T"));
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")}, text("Output file."), QStringLiteral("file"));
    parser.addOptions({attributes, weights, map, steps1, steps2, seed, background, output});
    if (!parser.parse(QStringList{QStringLiteral("som")} + arguments)) {
        err << parser.errorText() << Qt::endl;
        return std::nullopt;
    }
    return SomOptions{parser.positionalArguments(),
                      parser.value(attributes),
                      parser.value(weights),
                      parser.value(map),
                      parser.value(steps1),
                      parser.value(steps2),
                      parser.value(background),
                      parser.value(output),
                      parser.value(seed).toULongLong()};
}

// The signature's attributes and weights from --attributes and --weights; false (printed) on error.
bool signatureFrom(const SomOptions& o, SignatureParameters& signature, QTextStream& err) {
    if (!o.attributes.isEmpty()) {
        signature.attributes.clear();
        for (const QString& name : o.attributes.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            const auto spec = parseSomAttribute(name);
            if (!spec) {
                err << text("Unknown attribute \"%1\" (scalar, gradient, d2, mean, stddev, skew, x, y, z, field:K, occlusion).").arg(name)
                    << Qt::endl;
                return false;
            }
            signature.attributes.push_back(*spec);
        }
    }
    if (!o.weights.isEmpty()) {
        const QStringList w = o.weights.split(QLatin1Char(','), Qt::SkipEmptyParts);
        if (w.size() != qsizetype(signature.attributes.size())) {
            err << text("--weights gives %1 weights for %2 attributes.").arg(w.size()).arg(signature.attributes.size()) << Qt::endl;
            return false;
        }
        for (qsizetype i = 0; i < w.size(); ++i) {
            bool ok = false;
            const double v = w[i].toDouble(&ok);
            if (!ok || !(v >= 0.0) || !std::isfinite(v)) {
                err << text("Weight \"%1\" is not a non-negative number.").arg(w[i]) << Qt::endl;
                return false;
            }
            signature.attributes[std::size_t(i)].weight = v;
        }
    }
    if (!o.background.isEmpty()) {
        bool ok = false;
        signature.backgroundThreshold = o.background.toDouble(&ok);
        signature.removeBackground = true;
        if (!ok || signature.backgroundThreshold < 0 || signature.backgroundThreshold > 1) {
            err << text("--background must be a threshold from 0 to 1 (normalised value).") << Qt::endl;
            return false;
        }
    }
    return true;
}

// The training steps from --steps1 and --steps2; false (printed) on error.
bool stepsFrom(const SomOptions& o, SomTrainingParameters& params, QTextStream& err) {
    for (auto [value, target] : {std::pair{o.steps1, &params.steps1}, std::pair{o.steps2, &params.steps2}}) {
        if (value.isEmpty()) continue;
        bool ok = false;
        const long long v = value.toLongLong(&ok);
        if (!ok || v < 0 || v > 1'000'000'000LL) {
            err << text("Step counts must be whole numbers from 0 to 1e9, not \"%1\".").arg(value) << Qt::endl;
            return false;
        }
        *target = v;
    }
    return true;
}

void reportTraining(const SomModel& model, const Signatures& sig, const SomTopology& topology, const SomTrainingParameters& params,
                    std::size_t caseCount, double sigSeconds, QTextStream& out) {
    out << text("signatures: %1 voxels, %2 attributes, %3 background, %4 s")
               .arg(sig.voxelCount())
               .arg(sig.dimension())
               .arg(sig.backgroundCount())
               .arg(sigSeconds, 0, 'f', 3)
        << Qt::endl;
    out << text("map: %1 (%2 cells), %3 training cases").arg(topology.text()).arg(topology.cellCount()).arg(caseCount) << Qt::endl;
    out << text("stage 1: %1 steps, %2 s, QE %3, TE %4")
               .arg(params.steps1)
               .arg(model.report.seconds1, 0, 'f', 3)
               .arg(model.report.afterStage1.quantizationError, 0, 'f', 5)
               .arg(model.report.afterStage1.topographicError, 0, 'f', 4)
        << Qt::endl;
    out << text("stage 2: %1 steps, %2 s, QE %3, TE %4")
               .arg(params.steps2)
               .arg(model.report.seconds2, 0, 'f', 3)
               .arg(model.report.afterStage2.quantizationError, 0, 'f', 5)
               .arg(model.report.afterStage2.topographicError, 0, 'f', 4)
        << Qt::endl;
}

int train(const SomOptions& o, CliContext& context) {
    QTextStream& err = context.err();
    if (o.positional.size() < 2 || o.output.isEmpty()) {
        err << text(
                   "Usage: som train VOLUME [--attributes scalar,gradient,d2] [--weights 1,1,0.7] [--map grid:32x32|sphere:10] "
                   "[--steps1 N] [--steps2 N] [--seed S] [--background T] -o map.json")
            << Qt::endl;
        return 2;
    }
    SomModel model;
    if (!signatureFrom(o, model.signature, err)) return 2;
    const auto topology = SomTopology::parse(o.map.isEmpty() ? QStringLiteral("grid:32x32") : o.map);
    if (!topology) {
        err << text("--map must be grid:WxH (2 to 64 per side) or sphere:F (1 to 40 subdivisions), not \"%1\".").arg(o.map) << Qt::endl;
        return 2;
    }
    SomTrainingParameters params = SomTrainingParameters::defaultsFor(*topology);
    params.seed = o.seed;
    if (!stepsFrom(o, params, err)) return 2;
    const auto volume = context.openVolume(o.positional[1]);
    if (!volume) return 1;
    try {
        QElapsedTimer timer;
        timer.start();
        const auto sigProgress = context.progress(text("signatures"));
        // No store: the command's g and h are dropped once the signatures hold them (4 bytes a voxel
        // less for the rest of the run; 1.5 GB on a 512 x 512 x 1500 CT).
        const Signatures sig = Signatures::compute(volume, nullptr, model.signature, {}, sigProgress.get());
        const double sigSeconds = double(timer.elapsed()) / 1000.0;
        model.ranges = sig.ranges();
        model.primaryRange = volume->primary().range();
        const std::vector<float> cases = sig.sampleCases(1'000'000, params.seed);
        const std::size_t caseCount = cases.size() / std::size_t(sig.dimension());
        model.map = std::make_shared<SomMap>(topology, sig.weights(), params.seed);
        const auto trainProgress = context.progress(text("training"));
        model.report = model.map->train(cases.data(), caseCount, params, trainProgress.get());
        reportTraining(model, sig, *topology, params, caseCount, sigSeconds, context.out());
    } catch (const std::exception& e) {
        err << QString::fromStdString(e.what()) << Qt::endl;
        return 1;
    }
    QFile f(o.output);
    if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(model.toJson()).toJson(QJsonDocument::Compact)) < 0) {
        err << text("Cannot write %1: %2").arg(o.output, f.errorString()) << Qt::endl;
        return 1;
    }
    context.out() << text("wrote %1").arg(o.output) << Qt::endl;
    return 0;
}

std::optional<SomModel> readModel(const QString& path, QTextStream& err) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        err << text("Cannot read %1: %2").arg(path, f.errorString()) << Qt::endl;
        return std::nullopt;
    }
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &parseError);
    QString error;
    auto model = doc.isObject() ? SomModel::fromJson(doc.object(), &error) : std::nullopt;
    if (!model) err << text("%1: %2").arg(path, doc.isObject() ? error : parseError.errorString()) << Qt::endl;
    return model;
}

int reduce(const SomOptions& o, CliContext& context) {
    QTextStream& err = context.err();
    if (o.positional.size() < 3 || o.output.isEmpty()) {
        err << text("Usage: som reduce VOLUME map.json -o coords.nrrd") << Qt::endl;
        return 2;
    }
    const auto model = readModel(o.positional[2], err);
    if (!model) return 1;
    const auto volume = context.openVolume(o.positional[1]);
    if (!volume) return 1;
    try {
        QElapsedTimer timer;
        timer.start();
        // Normalised as in training, in this volume's units.
        const Signatures sig = Signatures::compute(volume, nullptr, model->signature, model->rangesOver(*volume));
        const double sigSeconds = double(timer.restart()) / 1000.0;
        const RbfMap rbf(*model->map);
        const double fitSeconds = double(timer.restart()) / 1000.0;
        const auto reduceProgress = context.progress(text("reduction"));
        auto coords = rbf.reduce(sig, model->id(QString()), reduceProgress.get());
        const double reduceSeconds = double(timer.restart()) / 1000.0;
        QString error;
        if (!writeMapCoordinatesNrrd(*coords, *volume, o.output, &error)) {
            err << error << Qt::endl;
            return 1;
        }
        context.out() << text("signatures %1 s; RBF fit %2 s (%3 centres, shape %4, LOO error %5); reduction %6 s; wrote %7")
                             .arg(sigSeconds, 0, 'f', 3)
                             .arg(fitSeconds, 0, 'f', 3)
                             .arg(rbf.centreCount())
                             .arg(rbf.shape(), 0, 'g', 4)
                             .arg(rbf.leaveOneOutError(), 0, 'g', 3)
                             .arg(reduceSeconds, 0, 'f', 3)
                             .arg(o.output)
                      << Qt::endl;
    } catch (const std::exception& e) {
        err << QString::fromStdString(e.what()) << Qt::endl;
        return 1;
    }
    return 0;
}

}  // namespace

int SomCliCommand::run(const QStringList& arguments, CliContext& context) {
    const auto options = parseOptions(arguments, context.err());
    if (!options) return 2;
    const QString sub = options->positional.value(0);
    if (sub == QLatin1String("train")) return train(*options, context);
    if (sub == QLatin1String("reduce")) return reduce(*options, context);
    context.err() << text("som needs train or reduce.") << Qt::endl;
    return 2;
}

}  // namespace tfd::som
