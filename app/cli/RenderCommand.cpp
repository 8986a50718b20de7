#include "RenderCommand.h"
#include "CliOutput.h"
#include "TfFiles.h"

#include "tfd/ColourLegend.h"
#include "tfd/CpuRenderer.h"
#include "tfd/DerivedData.h"
#include "tfd/LabelMapIO.h"
#include "tfd/Movie.h"
#include "tfd/MovieWriter.h"
#include "tfd/ParaViewExport.h"
#include "tfd/Presets.h"
#include "tfd/TfFormats.h"
#include "tfd/TransferFunction.h"
#include "tfd/VolumeIO.h"

#include <QElapsedTimer>
#include <QRegularExpression>

#include <optional>

namespace cli {

namespace {

// What render and export-paraview share: the size, the volume and the TF, checked.
struct Scene {
    QSize size;
    std::shared_ptr<tfd::Volume> volume;
    std::unique_ptr<tfd::TransferFunction> tf;
    tfd::ViewState view;
    tfd::RenderOptions options;
};

std::optional<Scene> loadScene(const RenderArguments& a, int* code) {
    *code = 2;
    static const QRegularExpression sizeForm(QStringLiteral("^(\\d+)x(\\d+)$"));
    const auto size = sizeForm.match(a.size);
    if (!size.hasMatch() || size.captured(1).toInt() < 1 || size.captured(2).toInt() < 1 || size.captured(1).toInt() > 16384 ||
        size.captured(2).toInt() > 16384) {
        err() << text("--size must be WxH, each from 1 to 16384 (e.g. 3840x2160).") << Qt::endl;
        return std::nullopt;
    }
    if (!(a.step > 0.01 && a.step <= 16.0)) {
        err() << text("--step must be a sample distance in voxels from 0.01 to 16.") << Qt::endl;
        return std::nullopt;
    }
    *code = 1;
    Scene scene;
    tfd::NullJobControl control;
    QString error;
    scene.volume = tfd::VolumeIO::open(a.source, control, &error);
    if (!scene.volume) {
        err() << error << Qt::endl;
        return std::nullopt;
    }
    if (a.tfPath.isEmpty()) {
        scene.tf = tfd::defaultTransferFunction(*scene.volume);
    } else {
        // Any kind: a plugin's own kind reads through the factory its plugin registered.
        scene.tf = readTransferFunction(a.tfPath, a.tfMap, scene.volume->primary().range(), &error, a.explainMissingKind);
        if (!scene.tf) {
            err() << error << Qt::endl;
            return std::nullopt;
        }
    }
    scene.view.camera.azimuth = float(a.azimuth);
    scene.view.camera.elevation = float(a.elevation);
    scene.options.size = QSize(size.captured(1).toInt(), size.captured(2).toInt());
    scene.options.stepVoxels = float(a.step);
    scene.options.shading = a.shading;
    scene.options.preIntegrated = a.preIntegrated || a.fullPreIntegration;
    scene.options.fullPreIntegration = a.fullPreIntegration;
    const auto blend = tfd::blendModeFromName(a.blend);
    if (!blend) {
        err() << text("--blend is composite, mip, minip or average, not \"%1\".").arg(a.blend) << Qt::endl;
        *code = 2;
        return std::nullopt;
    }
    scene.options.blend = *blend;
    if (a.crop) {
        const auto box = cropBoxFor(*a.crop, scene.volume->dimensions(), &error);
        if (!box) {
            err() << error << Qt::endl;
            *code = 2;
            return std::nullopt;
        }
        scene.view.crop = *box;
    }
    const auto planes = parsePlanes(a.planes, a.planesRemove, &error);
    if (!planes) {
        err() << error << Qt::endl;
        *code = 2;
        return std::nullopt;
    }
    scene.view.clipping = *planes;
    const auto lights = tfd::Lighting::presetFromName(a.lights);
    if (!lights) {
        err() << text("--lights is default, studio or flat, not \"%1\".").arg(a.lights) << Qt::endl;
        *code = 2;
        return std::nullopt;
    }
    scene.options.lighting = tfd::Lighting::preset(*lights);
    const auto terms = parseIllumination(a.occlusion, a.shadows, &error);
    if (!terms) {
        err() << error << Qt::endl;
        *code = 2;
        return std::nullopt;
    }
    scene.options.lighting.illumination = *terms;
    if (terms->any() && !a.shading) err() << text("note: --ao and --shadows apply to shaded frames (--shading)") << Qt::endl;
    return scene;
}

}  // namespace

int commandExportParaView(const RenderArguments& a, bool referenceOriginal) {
    if (a.output.isEmpty()) {
        err() << text("export-paraview needs -o FOLDER") << Qt::endl;
        return 2;
    }
    int code = 0;
    std::optional<Scene> scene = loadScene(a, &code);
    if (!scene) return code;
    tfd::ParaViewExportRequest request;
    request.volume = scene->volume.get();
    request.tf = scene->tf.get();
    request.view = scene->view;
    request.render = scene->options;
    request.sourcePath = tfd::VolumeIO::pathOf(a.source);
    request.referenceOriginal = referenceOriginal;
    request.directory = a.output;
    QString error;
    const auto result = tfd::ParaViewExport::write(request, &error);
    if (!result) {
        err() << error << Qt::endl;
        return 1;
    }
    if (!result->notes.isEmpty()) err() << text("note: ParaView does not get %1").arg(result->notes.join(QStringLiteral("; "))) << Qt::endl;
    out() << text("%1: volume %2, TF %3, script %4 (run: pvbatch %4 --screenshot out.png)")
                 .arg(a.output, result->dataPath, result->tfPath, result->scriptPath)
          << Qt::endl;
    return 0;
}

int commandMovie(const RenderArguments& a) {
    if (a.output.isEmpty()) {
        err() << text("movie needs -o out.mp4 (or .webm, or a folder / name with %04d for PNG frames)") << Qt::endl;
        return 2;
    }
    const auto motion = tfd::Movie::motionByName(a.motion);
    if (!motion || *motion == tfd::MovieMotion::HistoryWalk) {
        err() << text("--motion is azimuth, elevation, clip or crop (a walk through history nodes is in the app's File > Export Movie).") << Qt::endl;
        return 2;
    }
    if (a.frames < 1 || a.frames > 100000 || a.framesPerSecond < 1 || a.framesPerSecond > 240) {
        err() << text("--frames is 1 to 100000 and --fps 1 to 240.") << Qt::endl;
        return 2;
    }
    QString error;
    if (!tfd::MovieWriter::kindForPath(a.output, &error)) {
        err() << error << Qt::endl;
        return 2;
    }
    int code = 0;
    std::optional<Scene> scene = loadScene(a, &code);
    if (!scene) return code;
    tfd::MovieRequest request;
    request.volume = scene->volume;
    request.motion = *motion;
    request.start = scene->view;
    request.tf = std::shared_ptr<const tfd::TransferFunction>(std::move(scene->tf));
    request.frames = a.frames;
    request.framesPerSecond = a.framesPerSecond;
    request.degrees = a.degrees;
    request.render = scene->options;
    request.legend = a.legend;
    request.path = a.output;
    StderrProgress progress(text("movie"));
    const auto result = tfd::Movie::make(request, progress, &error);
    if (!result) {
        err() << error << Qt::endl;
        return 1;
    }
    out() << text("%1: %2 frames of %3 x %4 in %5 s (%6 s of it rendering, %7x that)")
                 .arg(a.output)
                 .arg(result->frames)
                 .arg(request.render.size.width())
                 .arg(request.render.size.height())
                 .arg(result->totalSeconds, 0, 'f', 2)
                 .arg(result->renderSeconds, 0, 'f', 2)
                 .arg(result->renderSeconds > 0 ? result->totalSeconds / result->renderSeconds : 0.0, 0, 'f', 3)
          << Qt::endl;
    return 0;
}

int commandRender(const RenderArguments& a) {
    if (a.output.isEmpty()) {
        err() << text("render needs -o image.png") << Qt::endl;
        return 2;
    }
    int code = 0;
    std::optional<Scene> scene = loadScene(a, &code);
    if (!scene) return code;
    auto& volume = scene->volume;
    auto& tf = scene->tf;
    const tfd::ViewState& view = scene->view;
    const tfd::RenderOptions& options = scene->options;
    QString error;
    QElapsedTimer timer;
    timer.start();
    // What the TF's classification reads (a 2D TF's gradient magnitude) is computed first.
    tfd::DerivedData derived;
    derived.reset(volume);
    if (!a.labels.isEmpty()) {
        // The label map goes where the app keeps it: the document's derived data.
        tfd::NullJobControl control;
        const auto labels = tfd::labels::LabelMapIO::read(a.labels, *volume, control, &error);
        if (!labels) {
            err() << error << Qt::endl;
            return 1;
        }
        derived.insert(volume, tfd::labels::kLabelMapKey, labels);
    }
    try {
        tf->prepare({volume, &derived, nullptr});
    } catch (const std::exception& e) {
        err() << QString::fromUtf8(e.what()) << Qt::endl;
        return 1;
    }
    QImage image = tfd::renderVolume(*volume, *tf, view, options, nullptr, &derived, &error);
    const double ms = double(timer.nsecsElapsed()) * 1e-6;
    if (image.isNull()) {
        err() << error << Qt::endl;
        return 1;
    }
    if (a.legend && !tfd::paintColourLegend(image, *tf, *volume)) {
        err() << text("note: no colour legend: a TF of kind \"%1\" has no single colour per value").arg(tf->kind()) << Qt::endl;
    }
    if (!image.save(a.output)) {
        err() << text("%1: cannot be written.").arg(a.output) << Qt::endl;
        return 1;
    }
    out() << text("%1: %2 x %3, CPU reference renderer, %4 ms").arg(a.output).arg(image.width()).arg(image.height()).arg(ms, 0, 'f', 0) << Qt::endl;
    return 0;
}

}  // namespace cli
