#include "BenchRenderCommand.h"
#include "CliOutput.h"

#include "render/OffscreenRenderer.h"

#include "tfd/CpuRenderer.h"
#include "tfd/PreIntegration.h"
#include "tfd/TfFormats.h"
#include "tfd/VolumeIO.h"

#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>

namespace cli {

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int commandBenchRender(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(text("Median milliseconds per frame of a GL back-end, the camera turning by --azimuth "
                                          "degrees per frame."));
    parser.addHelpOption();
    const QCommandLineOption volumeOption(QStringLiteral("volume"), text("The volume (a file or source; default: the sample)."),
                                          QStringLiteral("PATH"), QStringLiteral("sample:"));
    const QCommandLineOption tfOption(QStringLiteral("tf"), text("The TF (any format TF Designer reads; default: the modality's)."),
                                      QStringLiteral("TF"));
    const QCommandLineOption sizeOption(QStringLiteral("size"), text("Image size: N or WxH."), QStringLiteral("N"), QStringLiteral("512"));
    const QCommandLineOption stepOption(QStringLiteral("step"), text("Sample distance in voxels."), QStringLiteral("S"), QStringLiteral("0.5"));
    const QCommandLineOption shadingOption(QStringLiteral("shading"), text("Blinn-Phong shading."));
    const QCommandLineOption backendOption(QStringLiteral("backend"), text("raycast or slicer."), QStringLiteral("NAME"), QStringLiteral("raycast"));
    const QCommandLineOption framesOption(QStringLiteral("frames"), text("Frames to time."), QStringLiteral("N"), QStringLiteral("30"));
    const QCommandLineOption azimuthOption(QStringLiteral("azimuth"), text("Degrees turned per frame."), QStringLiteral("A"), QStringLiteral("2"));
    const QCommandLineOption preOption(QStringLiteral("preintegration"), text("post, simplified or full."), QStringLiteral("MODE"),
                                       QStringLiteral("full"));
    const QCommandLineOption interactiveOption(QStringLiteral("interactive"),
                                               text("The reduced settings the view uses while the user rotates (a quarter of the samples, 0.4 of the resolution)."));
    const QCommandLineOption noSkipOption(QStringLiteral("no-skipping"), text("Ray caster without empty-space skipping."));
    const QCommandLineOption jsonOption(QStringLiteral("json"), text("One JSON object on stdout."));
    parser.addOptions({volumeOption, tfOption, sizeOption, stepOption, shadingOption, backendOption, framesOption, azimuthOption, preOption,
                       interactiveOption, noSkipOption, jsonOption});
    if (!parser.parse(arguments)) {
        err() << parser.errorText() << Qt::endl;
        return 2;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        out() << parser.helpText();
        return 0;
    }
    QSize size;
    {
        const QStringList wh = parser.value(sizeOption).split(QLatin1Char('x'));
        const int w = wh.value(0).toInt(), h = wh.size() > 1 ? wh.value(1).toInt() : w;
        if (w < 1 || h < 1 || w > 16384 || h > 16384 || wh.size() > 2) {
            err() << text("--size must be N or WxH, from 1 to 16384.") << Qt::endl;
            return 2;
        }
        size = QSize(w, h);
    }
    bool okStep = false, okFrames = false, okAzimuth = false;
    const double step = parser.value(stepOption).toDouble(&okStep);
    const int frames = parser.value(framesOption).toInt(&okFrames);
    const double azimuthStep = parser.value(azimuthOption).toDouble(&okAzimuth);
    if (!okStep || !(step >= 0.05 && step <= 16.0) || !okFrames || frames < 1 || frames > 100000 || !okAzimuth) {
        err() << text("--step takes 0.05 to 16 voxels, --frames a count from 1, --azimuth degrees.") << Qt::endl;
        return 2;
    }
    const auto backend = tfd::gl::backendFromName(parser.value(backendOption));
    if (!backend) {
        err() << text("--backend is raycast or slicer, not \"%1\".").arg(parser.value(backendOption)) << Qt::endl;
        return 2;
    }
    const QString mode = parser.value(preOption);
    if (mode != QLatin1String("post") && mode != QLatin1String("simplified") && mode != QLatin1String("full")) {
        err() << text("--preintegration is post, simplified or full.") << Qt::endl;
        return 2;
    }

    tfd::NullJobControl control;
    QString error;
    const QString source = parser.value(volumeOption);
    auto volume = tfd::VolumeIO::open(source, control, &error);
    if (!volume) {
        err() << error << Qt::endl;
        return 1;
    }
    std::unique_ptr<tfd::TransferFunction1D> tf;
    if (parser.isSet(tfOption)) {
        tf = tfd::TfFormats::read(parser.value(tfOption), volume->primary().range(), &error);
        if (!tf) {
            err() << error << Qt::endl;
            return 1;
        }
    } else {
        tf = std::make_unique<tfd::TransferFunction1D>(tfd::TransferFunction1D::defaultFor(volume->primary(), volume->modality));
    }

    tfd::gl::OffscreenRenderer gl;
    if (!gl.initialize(&error)) {
        err() << text("bench-render needs OpenGL 3.3 (run it under xvfb-run): %1").arg(error) << Qt::endl;
        return 1;
    }
    tfd::gl::RenderSettings settings;
    settings.backend = *backend;
    settings.stepVoxels = float(step);
    settings.shading = parser.isSet(shadingOption);
    settings.preIntegration = mode == QLatin1String("post")         ? tfd::gl::PreIntegrationMode::Post
                              : mode == QLatin1String("simplified") ? tfd::gl::PreIntegrationMode::Simplified
                                                                    : tfd::gl::PreIntegrationMode::Full;
    settings.emptySpaceSkipping = !parser.isSet(noSkipOption);
    if (parser.isSet(interactiveOption)) {  // as VolumeView::frameSettings
        settings.stepVoxels = std::max(settings.stepVoxels * 4.f, 2.f);
        settings.resolutionScale = 0.4f;
    }

    tfd::ViewState view;
    view.camera.elevation = 0.f;
    view.camera.azimuth = 0.f;
    QElapsedTimer timer;
    gl.begin(size);
    timer.start();
    gl.renderer().uploadVolume(*volume);
    gl.renderer().uploadTransferFunction(*tf, false);
    gl.finish();
    const double uploadMs = double(timer.nsecsElapsed()) * 1e-6;
    // Two frames to warm the shader caches and build the tables.
    for (int i = 0; i < 2; ++i) gl.renderer().draw(size, view, settings);
    gl.finish();
    std::vector<double> times;
    int slices = 0;
    for (int i = 0; i < frames; ++i) {
        view.camera.azimuth = float(std::fmod(azimuthStep * (i + 1), 360.0));
        timer.restart();
        slices = gl.renderer().draw(size, view, settings);
        gl.finish();
        times.push_back(double(timer.nsecsElapsed()) * 1e-6);
    }
    const QImage last = gl.image();
    // A TF edit to the updated frame: the table(s) rebuilt and uploaded, then one frame.
    std::vector<double> editTimes;
    for (int i = 0; i < std::min(frames, 10); ++i) {
        auto edited = *tf;
        auto points = edited.points();
        if (!points.empty()) {
            points.back().colour.a = std::clamp(points.back().colour.a * (i % 2 ? 1.05f : 0.95f), 0.f, 1.f);
            edited.setPoints(points);
        }
        timer.restart();
        gl.renderer().uploadTransferFunction(edited, false);
        gl.renderer().draw(size, view, settings);
        gl.finish();
        editTimes.push_back(double(timer.nsecsElapsed()) * 1e-6);
    }
    gl.end();
    // The thumbnail service's work: 36 TFs (shifted copies) at 128 x 128 with the gallery's
    // settings (shaded, simplified pre-integration, thumbnailStep), each read back; and the CPU
    // reference doing the same with thumbnailOptions.
    std::vector<tfd::TransferFunction1D> gallery;
    for (int i = 0; i < 36; ++i) {
        auto shifted = *tf;
        auto points = shifted.points();
        for (auto& p : points) p.value += (i - 18) * volume->primary().range().span() / 200.0;
        shifted.setPoints(points);
        gallery.push_back(shifted);
    }
    const tfd::gl::RenderSettings thumb = tfd::gl::thumbnailSettings(settings, *volume, QSize(128, 128));
    timer.restart();
    gl.begin(QSize(128, 128));
    for (const auto& t : gallery) {
        gl.renderer().uploadTransferFunction(t, false);
        gl.renderer().draw(QSize(128, 128), view, thumb);
        (void)gl.image();
    }
    gl.end();
    const double thumbnailsMs = double(timer.nsecsElapsed()) * 1e-6;
    timer.restart();
    const tfd::RenderOptions cpuThumb = tfd::thumbnailOptions(*volume, QSize(128, 128));
    for (const auto& t : gallery) (void)tfd::renderVolume(*volume, t, view, cpuThumb);
    const double thumbnailsCpuMs = double(timer.nsecsElapsed()) * 1e-6;
    std::vector<double> tableTimes;
    for (int i = 0; i < 20; ++i) {
        timer.restart();
        const auto table = tfd::FullPreIntegrationTable::build(tf->table(), settings.stepVoxels);
        tableTimes.push_back(double(timer.nsecsElapsed()) * 1e-6);
    }
    const double ms = median(times);
    const auto& d = volume->dimensions();
    if (parser.isSet(jsonOption)) {
        out() << QJsonDocument(QJsonObject{{"backend", tfd::gl::backendName(*backend)},
                                           {"renderer", gl.description()},
                                           {"volume", QJsonArray{d[0], d[1], d[2]}},
                                           {"size", QJsonArray{size.width(), size.height()}},
                                           {"step", settings.stepVoxels},
                                           {"shading", settings.shading},
                                           {"preintegration", mode},
                                           {"msPerFrame", ms},
                                           {"fps", ms > 0 ? 1000.0 / ms : 0.0},
                                           {"slices", slices},
                                           {"uploadMs", uploadMs},
                                           {"editToFrameMs", median(editTimes)},
                                           {"fullTableMs", median(tableTimes)},
                                           {"thumbnails36Ms", thumbnailsMs},
                                           {"thumbnails36CpuMs", thumbnailsCpuMs},
                                           {"downsampleNotice", gl.renderer().notice()},
                                           {"litPixels", [&] {
                                                int lit = 0;
                                                for (int y = 0; y < last.height(); ++y)
                                                    for (int x = 0; x < last.width(); ++x) lit += last.pixelColor(x, y) != settings.background;
                                                return lit;
                                            }()}})
                     .toJson(QJsonDocument::Compact)
              << Qt::endl;
    } else {
        out() << text("%1, %2 x %3 x %4 at %5 x %6, step %7, %8, %9 pre-integration: %10 ms/frame (%11 fps)%12")
                     .arg(tfd::gl::backendName(*backend))
                     .arg(d[0]).arg(d[1]).arg(d[2])
                     .arg(size.width()).arg(size.height())
                     .arg(double(settings.stepVoxels))
                     .arg(settings.shading ? text("shaded") : text("unshaded"), mode)
                     .arg(ms, 0, 'f', 1)
                     .arg(ms > 0 ? 1000.0 / ms : 0.0, 0, 'f', 1)
                     .arg(slices ? text(", %1 slices").arg(slices) : QString())
              << Qt::endl;
        out() << text("TF edit to frame: %1 ms; full pre-integration table: %2 ms; upload: %3 ms; on %4")
                     .arg(median(editTimes), 0, 'f', 1)
                     .arg(median(tableTimes), 0, 'f', 2)
                     .arg(uploadMs, 0, 'f', 0)
                     .arg(gl.description())
              << Qt::endl;
        out() << text("36 thumbnails at 128 x 128: GL %1 ms, CPU reference %2 ms").arg(thumbnailsMs, 0, 'f', 0).arg(thumbnailsCpuMs, 0, 'f', 0)
              << Qt::endl;
        if (!gl.renderer().notice().isEmpty()) out() << gl.renderer().notice() << Qt::endl;
    }
    return 0;
}

}  // namespace cli
