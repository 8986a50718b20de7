#include "PaintCliCommand.h"

#include "ClassifierTransferFunction.h"
#include "FitTransferFunction.h"
#include "PaintStrokes.h"

#include "tfd/Document.h"
#include "tfd/Occlusion.h"

#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

namespace tfd::paint {

namespace {

// Output is English on purpose: scripts parse it, and it must not change with the locale.
QString text(const char* s) { return QString::fromUtf8(s); }

bool writeJson(const QString& path, const QJsonObject& json, QTextStream& err) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(QJsonDocument(json).toJson()) < 0 || !file.commit()) {
        err << text("%1: cannot be written (%2).").arg(path, file.errorString()) << Qt::endl;
        return false;
    }
    return true;
}

std::optional<QJsonObject> readJson(const QString& path, QTextStream& err) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        err << text("%1: cannot be read (%2).").arg(path, file.errorString()) << Qt::endl;
        return std::nullopt;
    }
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(file.read(64 << 20), &parseError);
    if (!doc.isObject()) {
        err << text("%1: not a JSON object (%2).").arg(path, parseError.errorString()) << Qt::endl;
        return std::nullopt;
    }
    return doc.object();
}

// The probability as a float volume on the scan's grid and geometry.
std::unique_ptr<Volume> probabilityVolume(const Volume& volume, const DerivedField& probability) {
    auto out = std::make_unique<Volume>(volume.dimensions());
    out->setSpacing(volume.spacing());
    out->setOrigin(volume.origin());
    out->setDirection(volume.direction());
    out->description = text("keep probability (tfdesigner-cli classify)");
    ScalarField& f = out->addField(text("keep probability"), ScalarType::Float32);
    float* p = f.as<float>();
    for (std::size_t i = 0; i < probability.voxelCount(); ++i) p[i] = probability.value(i);
    f.invalidateStatistics();
    return out;
}

}  // namespace

int ClassifyCliCommand::run(const QStringList& arguments, CliContext& context) {
    QCommandLineParser parser;
    const QCommandLineOption keepOption(QStringLiteral("keep"), text("Mask of the voxels to keep (non-zero is painted)."), QStringLiteral("file"));
    const QCommandLineOption hideOption(QStringLiteral("hide"), text("Mask of the voxels to hide."), QStringLiteral("file"));
    const QCommandLineOption applyOption(QStringLiteral("apply"), text("Apply a saved classifier instead of training."), QStringLiteral("file"));
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")},
                                    text("The probability volume to write (.dcm: a fractional DICOM Segmentation)."), QStringLiteral("file"));
    const QCommandLineOption modelOut(QStringLiteral("model"), text("Write the trained classifier (.json)."), QStringLiteral("file"));
    const QCommandLineOption tfOut(QStringLiteral("tf-out"), text("Write the nearest 1D or 2D TF (.json)."), QStringLiteral("file"));
    const QCommandLineOption classifierTf(QStringLiteral("classifier-tf"), text("Write the classifier as a TF (.json)."), QStringLiteral("file"));
    const QCommandLineOption occlusionOption(QStringLiteral("occlusion"), text("Add the occlusion field (radius 4) to the features."));
    const QCommandLineOption colourOption(QStringLiteral("colour"), text("The kept voxels' colour."), QStringLiteral("colour"),
                                          QStringLiteral("#e6783c"));
    const QCommandLineOption json(QStringLiteral("json"), text("Print JSON."));
    parser.addOptions({keepOption, hideOption, applyOption, output, modelOut, tfOut, classifierTf, occlusionOption, colourOption, json});
    if (!parser.parse(QStringList{name()} + arguments)) {
        context.err() << parser.errorText() << Qt::endl;
        return 2;
    }
    const bool applying = parser.isSet(applyOption);
    const bool training = parser.isSet(keepOption) && parser.isSet(hideOption);
    if (parser.positionalArguments().size() != 1 || applying == training || !parser.isSet(output)) {
        context.err() << text("usage: tfdesigner-cli %1").arg(synopsis()) << Qt::endl;
        return 2;
    }
    const QColor colour(parser.value(colourOption));
    if (!colour.isValid()) {
        context.err() << text("--colour: \"%1\" is not a colour.").arg(parser.value(colourOption)) << Qt::endl;
        return 2;
    }
    const auto volume = context.openVolume(parser.positionalArguments().front());
    if (!volume) return 1;
    DerivedData& store = context.document().derived();
    QJsonObject summary;
    QElapsedTimer timer;
    ClassifierModel model;
    std::shared_ptr<const DerivedField> probability;
    try {
        if (applying) {
            const auto saved = readJson(parser.value(applyOption), context.err());
            if (!saved) return 1;
            // A model file, or a classifier TF that holds one.
            QString why;
            auto m = ClassifierModel::fromJson(saved->contains("model") ? saved->value("model").toObject() : *saved, &why);
            if (!m) {
                context.err() << text("%1: %2").arg(parser.value(applyOption), why) << Qt::endl;
                return 1;
            }
            model = std::move(*m);
            timer.start();
            const auto progress = context.progress(text("classify"));
            probability = tfd::paint::probability(&store, volume, model, progress.get());
            summary.insert("classifyMs", double(timer.elapsed()));
        } else {
            QString why;
            const auto keep = context.readVolume(parser.value(keepOption), &why);
            const auto hide = keep ? context.readVolume(parser.value(hideOption), &why) : nullptr;
            const auto strokes = hide ? StrokeMask::fromVolumes(*volume, keep.get(), hide.get(), &why) : std::nullopt;
            if (!strokes) {
                context.err() << why << Qt::endl;
                return 1;
            }
            summary.insert("keepVoxels", qint64(strokes->keepCount()));
            summary.insert("hideVoxels", qint64(strokes->hideCount()));
            timer.start();
            const auto progress = context.progress(text("features"));
            if (parser.isSet(occlusionOption)) derived::occlusion(&store, volume, derived::OcclusionParameters{}, progress.get());
            const auto set = voxelFeatures(&store, volume, defaultFeatures(*volume, parser.isSet(occlusionOption)), {}, progress.get());
            summary.insert("featureMs", double(timer.restart()));
            const TrainingResult trained = train(*volume, *set, strokes->voxelsOf(kKeep), strokes->voxelsOf(kHide), nullptr);
            summary.insert("trainMs", double(timer.restart()));
            summary.insert("trainingAccuracy", trained.accuracy);
            summary.insert("epochs", trained.epochs);
            model = trained.model;
            auto field = classify(*set, model, nullptr);
            summary.insert("classifyMs", double(timer.elapsed()));
            store.insert(volume, probabilityKey(model), field);
            probability = std::move(field);
        }
    } catch (const VolumeError& e) {
        context.err() << QString::fromUtf8(e.what()) << Qt::endl;
        return 1;
    }
    QJsonArray names;
    for (const auto& a : model.features.attributes) names.append(features::attributeName(a));
    summary.insert("features", names);
    const std::uint16_t half = probability->quantise(0.5f);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < probability->voxelCount(); ++i) kept += probability->words()[i] > half;
    summary.insert("keptVoxels", qint64(kept));
    summary.insert("keptShare", double(kept) / double(probability->voxelCount()));

    QString why;
    // A .dcm: the probability as a fractional DICOM Segmentation (what a PACS keeps beside the
    // scan); any other suffix: a float volume with the scan's geometry.
    const bool segmentation = parser.value(output).endsWith(QLatin1String(".dcm"), Qt::CaseInsensitive);
    if (segmentation ? !context.writeProbabilitySegmentation(*probability, *volume, text("keep"), colour, parser.value(output), &why)
                     : !context.writeVolume(*probabilityVolume(*volume, *probability), parser.value(output), &why)) {
        context.err() << why << Qt::endl;
        return 1;
    }
    summary.insert("output", parser.value(output));
    if (parser.isSet(modelOut) && !writeJson(parser.value(modelOut), model.toJson(), context.err())) return 1;
    const ClassifierTransferFunction asTf(model, colour);
    if (parser.isSet(classifierTf) && !writeJson(parser.value(classifierTf), asTf.toJson(), context.err())) return 1;
    if (parser.isSet(tfOut)) {
        const FittedEither fit = fitTransferFunction(volume, &store, *probability, colour, 0.8);
        if (!writeJson(parser.value(tfOut), fit.best.tf->toJson(), context.err())) return 1;
        summary.insert("iou", fit.best.iou);
        summary.insert("iou1d", fit.iou1d);
        summary.insert("iou2d", fit.iou2d);
        summary.insert("tfKind", fit.best.tf->kind());
        summary.insert("opaqueBins", fit.best.opaqueBins);
    }
    if (parser.isSet(json)) {
        context.out() << QJsonDocument(summary).toJson(QJsonDocument::Compact) << Qt::endl;
        return 0;
    }
    context.out() << text("%1: %2 of %3 voxels kept (%4 %)")
                         .arg(parser.value(output))
                         .arg(kept)
                         .arg(probability->voxelCount())
                         .arg(100.0 * summary.value("keptShare").toDouble(), 0, 'f', 2)
                  << Qt::endl;
    if (!applying)
        context.out()
            << text("trained on %1 keep and %2 hide voxels: %3 % right on them, %4 epochs; features %5 ms, training %6 ms, classifying %7 ms")
                   .arg(summary.value("keepVoxels").toInteger())
                   .arg(summary.value("hideVoxels").toInteger())
                   .arg(100.0 * summary.value("trainingAccuracy").toDouble(), 0, 'f', 1)
                   .arg(summary.value("epochs").toInt())
                   .arg(summary.value("featureMs").toDouble())
                   .arg(summary.value("trainMs").toDouble())
                   .arg(summary.value("classifyMs").toDouble())
            << Qt::endl;
    if (parser.isSet(tfOut))
        context.out() << text("%1: the nearest TF (%2), IoU %3 with the classification (1D %4, 2D %5)")
                             .arg(parser.value(tfOut), summary.value("tfKind").toString())
                             .arg(summary.value("iou").toDouble(), 0, 'f', 3)
                             .arg(summary.value("iou1d").toDouble(), 0, 'f', 3)
                             .arg(summary.value("iou2d").toDouble(), 0, 'f', 3)
                      << Qt::endl;
    return 0;
}

}  // namespace tfd::paint
