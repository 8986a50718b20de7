#include "BenchRenderCommand.h"
#include "CliOutput.h"
#include "CutOptions.h"

#include "render/LevelOfDetail.h"
#include "render/OffscreenRenderer.h"

#include "tfd/CpuRenderer.h"
#include "tfd/LabelMapIO.h"
#include "tfd/MemoryAccount.h"
#include "tfd/PreIntegration.h"
#include "tfd/Presets.h"
#include "tfd/TfFormats.h"
#include "tfd/TransferFunction.h"
#include "tfd/VolumeIO.h"

#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <optional>

namespace cli {

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double msSince(const QElapsedTimer& timer) { return double(timer.nsecsElapsed()) * 1e-6; }

struct BenchOptions {
    QString volume, tf, labels;
    QSize size;
    int frames = 30;
    double azimuthStep = 2.0;
    QString mode;  // pre-integration: post, simplified, full
    tfd::gl::RenderSettings settings;
    bool interactive = false;  // frames adapt as the view's do while the user drags
    std::optional<CropRequest> crop;
    tfd::ClippingPlanes planes;
    bool json = false;
};

// Parses the arguments; nullopt (with the exit status in `status`) on --help or a usage error.
std::optional<BenchOptions> parseOptions(const QStringList& arguments, int& status) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        text("Median milliseconds per frame of a GL back-end, the camera turning by --azimuth "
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
    const QCommandLineOption interactiveOption(
        QStringLiteral("interactive"),
        text("Frames as the view draws them while the user rotates: samples and resolution adapted to the measured frame time for 20 "
             "frames per second (the view's level of detail)."));
    const QCommandLineOption noSkipOption(QStringLiteral("no-skipping"), text("Ray caster without empty-space skipping."));
    const QCommandLineOption jsonOption(QStringLiteral("json"), text("One JSON object on stdout."));
    const QCommandLineOption blendOption(QStringLiteral("blend"), text("composite, mip, minip or average (projections: 1D TFs, the ray caster)."),
                                         QStringLiteral("MODE"), QStringLiteral("composite"));
    const QCommandLineOption cropOption(QStringLiteral("crop"), text("Keep only the voxels x0..x1, y0..y1, z0..z1 (indices, inclusive)."),
                                        QStringLiteral("x0,x1,y0,y1,z0,z1"));
    const QCommandLineOption cropOutsideOption(QStringLiteral("crop-outside"), text("Scoop the --crop box out instead of keeping it."));
    const QCommandLineOption planeOption(QStringLiteral("plane"),
                                         text("A clipping plane: a point (mm from the volume's centre) and the normal towards the side removed."),
                                         QStringLiteral("x,y,z,nx,ny,nz"));
    const QCommandLineOption lightsOption(QStringLiteral("lights"), text("The light kit: default, studio or flat."), QStringLiteral("preset"),
                                          QStringLiteral("default"));
    const QCommandLineOption planesRemoveOption(QStringLiteral("planes-remove"), text("any (default) or all: which voxels the planes remove."),
                                                QStringLiteral("any|all"), QStringLiteral("any"));
    const QCommandLineOption occlusionOption(QStringLiteral("ao"), text("Ambient occlusion at strength S, 0 to 1 (with --shading)."),
                                             QStringLiteral("S"));
    const QCommandLineOption shadowsOption(QStringLiteral("shadows"), text("Shadows from the key light at strength S, 0 to 1 (with --shading)."),
                                           QStringLiteral("S"));
    const QCommandLineOption labelsOption(QStringLiteral("labels"), text("A label map beside the volume, for a label-map --tf."),
                                          QStringLiteral("file"));
    parser.addOptions({volumeOption,      tfOption,    sizeOption,         stepOption,   shadingOption,   backendOption, framesOption,
                       azimuthOption,     preOption,   interactiveOption,  noSkipOption, jsonOption,      blendOption,   cropOption,
                       cropOutsideOption, planeOption, planesRemoveOption, lightsOption, occlusionOption, shadowsOption, labelsOption});
    auto usage = [&](const QString& message) -> std::optional<BenchOptions> {
        err() << message << Qt::endl;
        status = 2;
        return std::nullopt;
    };
    if (!parser.parse(arguments)) return usage(parser.errorText());
    if (parser.isSet(QStringLiteral("help"))) {
        out() << parser.helpText();
        status = 0;
        return std::nullopt;
    }
    BenchOptions o;
    const QStringList wh = parser.value(sizeOption).split(QLatin1Char('x'));
    const int w = wh.value(0).toInt(), h = wh.size() > 1 ? wh.value(1).toInt() : w;
    if (w < 1 || h < 1 || w > 16384 || h > 16384 || wh.size() > 2) return usage(text("--size must be N or WxH, from 1 to 16384."));
    o.size = QSize(w, h);
    bool okStep = false, okFrames = false, okAzimuth = false;
    const double step = parser.value(stepOption).toDouble(&okStep);
    o.frames = parser.value(framesOption).toInt(&okFrames);
    o.azimuthStep = parser.value(azimuthOption).toDouble(&okAzimuth);
    if (!okStep || !(step >= 0.05 && step <= 16.0) || !okFrames || o.frames < 1 || o.frames > 100000 || !okAzimuth)
        return usage(text("--step takes 0.05 to 16 voxels, --frames a count from 1, --azimuth degrees."));
    const auto backend = tfd::gl::backendFromName(parser.value(backendOption));
    if (!backend) return usage(text("--backend is raycast or slicer, not \"%1\".").arg(parser.value(backendOption)));
    o.mode = parser.value(preOption);
    if (o.mode != QLatin1String("post") && o.mode != QLatin1String("simplified") && o.mode != QLatin1String("full"))
        return usage(text("--preintegration is post, simplified or full."));
    const auto blend = tfd::blendModeFromName(parser.value(blendOption));
    if (!blend) return usage(text("--blend is composite, mip, minip or average, not \"%1\".").arg(parser.value(blendOption)));
    o.volume = parser.value(volumeOption);
    o.tf = parser.value(tfOption);
    o.labels = parser.value(labelsOption);
    o.json = parser.isSet(jsonOption);
    tfd::gl::RenderSettings& s = o.settings;
    s.backend = *backend;
    s.stepVoxels = float(step);
    s.shading = parser.isSet(shadingOption);
    s.preIntegration = o.mode == QLatin1String("post")         ? tfd::gl::PreIntegrationMode::Post
                       : o.mode == QLatin1String("simplified") ? tfd::gl::PreIntegrationMode::Simplified
                                                               : tfd::gl::PreIntegrationMode::Full;
    s.emptySpaceSkipping = !parser.isSet(noSkipOption);
    s.blend = *blend;
    const auto lights = tfd::Lighting::presetFromName(parser.value(lightsOption));
    if (!lights) return usage(text("--lights is default, studio or flat, not \"%1\".").arg(parser.value(lightsOption)));
    s.lighting = tfd::Lighting::preset(*lights);
    {
        QString error;
        const auto terms = parseIllumination(parser.value(occlusionOption), parser.value(shadowsOption), &error);
        if (!terms) return usage(error);
        s.lighting.illumination = *terms;
    }
    if (parser.isSet(cropOption)) {
        QString error;
        o.crop = parseCrop(parser.value(cropOption), parser.isSet(cropOutsideOption), &error);
        if (!o.crop) return usage(error);
    }
    {
        QString error;
        const auto planes = parsePlanes(parser.values(planeOption), parser.value(planesRemoveOption), &error);
        if (!planes) return usage(error);
        o.planes = *planes;
    }
    o.interactive = parser.isSet(interactiveOption);
    return o;
}

struct Timings {
    double uploadMs = 0, msPerFrame = 0, editToFrameMs = 0, thumbnailsMs = 0, thumbnailsCpuMs = 0, fullTableMs = 0;
    // The visibility histogram (issue 26) of the last frame's view, GL at the frame's size and at
    // the view's fraction (VolumeView::kVisibilityScale per axis); -1 without storage buffers.
    double visibilityMs = -1, visibilityScaledMs = -1;
    double lodQuality = 1.0, lodResolution = 1.0, lodStepFactor = 1.0;  // where --interactive settled
    int slices = 0;
    QImage last;
    // What the GL path holds once it has drawn (before the CPU reference's thumbnails, which
    // normalise the volume again), and the process's peak resident size at that point.
    tfd::MemoryAccount memory;
    std::size_t peakAfterGl = 0;
};

// The edits and gallery TFs are made on the classification's table, so the benchmark measures
// any TF kind whose classification is a 1D table the same way.
tfd::Table1D scaledLastEntry(const tfd::Table1D& table, float factor) {
    tfd::Table1D edited = table;
    auto& entries = edited.table;
    for (auto it = entries.rbegin(); it != entries.rend(); ++it)
        if (it->a > 0.f) {
            it->a = std::clamp(it->a * factor, 0.f, 1.f);
            break;
        }
    return edited;
}

tfd::Table1D shifted(const tfd::Table1D& table, double by) {
    tfd::Table1D moved = table;
    moved.axis.range.min += by;
    moved.axis.range.max += by;
    return moved;
}

// Frames on a turning camera after two warm-up frames (shader caches, tables).
void timeFrames(tfd::gl::OffscreenRenderer& gl, const BenchOptions& o, tfd::ViewState& view, Timings& t) {
    for (int i = 0; i < 2; ++i) gl.renderer().draw(o.size, view, o.settings);
    gl.finish();
    std::vector<double> times;
    QElapsedTimer timer;
    // --interactive: the view's level of detail, settling over the first frames (not timed).
    tfd::gl::LevelOfDetail lod;
    const int settle = o.interactive ? 8 : 0;
    for (int i = 0; i < o.frames + settle; ++i) {
        view.camera.azimuth = float(std::fmod(o.azimuthStep * (i + 1), 360.0));
        tfd::gl::RenderSettings settings = o.settings;
        if (o.interactive) {
            const auto r = lod.reduction();
            settings.stepVoxels *= r.stepFactor;
            settings.resolutionScale = r.resolutionScale;
            settings.interactive = true;
        }
        timer.restart();
        t.slices = gl.renderer().draw(o.size, view, settings);
        gl.finish();
        const double ms = msSince(timer);
        if (o.interactive) lod.measured(ms);
        if (i >= settle) times.push_back(ms);
    }
    t.msPerFrame = median(times);
    t.lodQuality = lod.quality();
    t.lodResolution = lod.reduction().resolutionScale;
    t.lodStepFactor = lod.reduction().stepFactor;
    t.last = gl.image();
}

// The view's visibility histogram, GL (atomics), median of 5, at the frame's size and at half of it
// per axis (what the 3D view measures after each full frame).
void timeVisibility(tfd::gl::OffscreenRenderer& gl, const BenchOptions& o, const tfd::ViewState& view, Timings& t) {
    if (!gl.renderer().supportsVisibility()) return;
    for (const bool scaled : {false, true}) {
        const QSize size = scaled ? QSize(o.size.width() / 2, o.size.height() / 2) : o.size;
        std::vector<double> times;
        QElapsedTimer timer;
        for (int i = 0; i < 6; ++i) {
            timer.restart();
            (void)gl.renderer().measureVisibility(size, view, o.settings);  // reads back: the GPU has finished
            if (i > 0) times.push_back(msSince(timer));                     // the first compiles the variant
        }
        (scaled ? t.visibilityScaledMs : t.visibilityMs) = median(times);
    }
}

// A TF edit to the updated frame: the table(s) rebuilt and uploaded, then one frame.
void timeEdits(tfd::gl::OffscreenRenderer& gl, const BenchOptions& o, const tfd::Volume& volume, const tfd::Classification& base,
               const tfd::ViewState& view, Timings& t) {
    const auto* table = base.as<tfd::Table1D>();
    std::vector<double> times;
    QElapsedTimer timer;
    for (int i = 0; i < std::min(o.frames, 10); ++i) {
        const tfd::Classification edited = table ? tfd::Classification(scaledLastEntry(*table, i % 2 ? 1.05f : 0.95f)) : base;
        timer.restart();
        gl.renderer().uploadClassification(volume, edited);
        gl.renderer().draw(o.size, view, o.settings);
        gl.finish();
        times.push_back(msSince(timer));
    }
    t.editToFrameMs = median(times);
}

// The thumbnail service's work: 36 TFs (shifted copies) at 128 x 128 with the gallery's settings
// (shaded, simplified pre-integration, thumbnailStep), each read back; and the CPU reference
// doing the same with thumbnailOptions.
void timeThumbnails(tfd::gl::OffscreenRenderer& gl, const BenchOptions& o, const tfd::Volume& volume, const tfd::Classification& base,
                    const tfd::ViewState& view, Timings& t) {
    std::vector<tfd::Classification> gallery;
    const auto* table = base.as<tfd::Table1D>();
    for (int i = 0; i < 36; ++i)
        gallery.push_back(table ? tfd::Classification(shifted(*table, (i - 18) * volume.primary().range().span() / 200.0)) : base);
    const QSize thumb(128, 128);
    const tfd::gl::RenderSettings settings = tfd::gl::thumbnailSettings(o.settings, volume, thumb);
    QElapsedTimer timer;
    timer.start();
    gl.begin(thumb);
    for (const auto& c : gallery) {
        gl.renderer().uploadClassification(volume, c);
        gl.renderer().draw(thumb, view, settings);
        (void)gl.image();
    }
    gl.end();
    t.thumbnailsMs = msSince(timer);
    timer.restart();
    const tfd::RenderOptions cpu = tfd::thumbnailOptions(volume, thumb);
    for (const auto& c : gallery) (void)tfd::renderVolume(volume, c, view, cpu);
    t.thumbnailsCpuMs = msSince(timer);
}

void timeTables(const BenchOptions& o, const tfd::Classification& base, Timings& t) {
    const auto* table = base.as<tfd::Table1D>();
    if (!table) return;
    std::vector<double> times;
    QElapsedTimer timer;
    for (int i = 0; i < 20; ++i) {
        timer.restart();
        const auto full = tfd::FullPreIntegrationTable::build(table->table, o.settings.stepVoxels);
        times.push_back(msSince(timer));
    }
    t.fullTableMs = median(times);
}

int litPixels(const QImage& image, const QColor& background) {
    int lit = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) lit += image.pixelColor(x, y) != background;
    return lit;
}

void report(const BenchOptions& o, const tfd::Volume& volume, const tfd::gl::OffscreenRenderer& gl, const QString& notice, const Timings& t) {
    const auto& d = volume.dimensions();
    const tfd::gl::RenderSettings& s = o.settings;
    if (o.json) {
        out() << QJsonDocument(QJsonObject{{"backend", tfd::gl::backendName(s.backend)},
                                           {"renderer", gl.description()},
                                           {"volume", QJsonArray{d[0], d[1], d[2]}},
                                           {"size", QJsonArray{o.size.width(), o.size.height()}},
                                           {"step", s.stepVoxels},
                                           {"shading", s.shading},
                                           {"preintegration", o.mode},
                                           {"blend", tfd::blendModeName(s.blend)},
                                           {"crop", o.crop ? QJsonValue(QJsonArray{o.crop->range[0], o.crop->range[1], o.crop->range[2],
                                                                                   o.crop->range[3], o.crop->range[4], o.crop->range[5]})
                                                           : QJsonValue()},
                                           {"cropOutside", o.crop && o.crop->outside},
                                           {"planes", o.planes.enabledCount()},
                                           {"msPerFrame", t.msPerFrame},
                                           {"visibilityMs", t.visibilityMs},
                                           {"visibilityHalfMs", t.visibilityScaledMs},
                                           {"fps", t.msPerFrame > 0 ? 1000.0 / t.msPerFrame : 0.0},
                                           {"slices", t.slices},
                                           {"uploadMs", t.uploadMs},
                                           {"editToFrameMs", t.editToFrameMs},
                                           {"fullTableMs", t.fullTableMs},
                                           {"thumbnails36Ms", t.thumbnailsMs},
                                           {"thumbnails36CpuMs", t.thumbnailsCpuMs},
                                           {"downsampleNotice", notice},
                                           {"interactive", o.interactive},
                                           {"lodQuality", t.lodQuality},
                                           {"lodResolution", t.lodResolution},
                                           {"lodStepFactor", t.lodStepFactor},
                                           {"litPixels", litPixels(t.last, s.background)},
                                           {"memory", t.memory.toJson()},
                                           {"peakResidentBytesGl", double(t.peakAfterGl)}})
                     .toJson(QJsonDocument::Compact)
              << Qt::endl;
        return;
    }
    out() << text("%1, %2 x %3 x %4 at %5 x %6, step %7, %8, %9 pre-integration: %10 ms/frame (%11 fps)%12")
                 .arg(tfd::gl::backendName(s.backend))
                 .arg(d[0])
                 .arg(d[1])
                 .arg(d[2])
                 .arg(o.size.width())
                 .arg(o.size.height())
                 .arg(double(s.stepVoxels))
                 .arg(s.shading ? text("shaded") : text("unshaded"), o.mode)
                 .arg(t.msPerFrame, 0, 'f', 1)
                 .arg(t.msPerFrame > 0 ? 1000.0 / t.msPerFrame : 0.0, 0, 'f', 1)
                 .arg(t.slices ? text(", %1 slices").arg(t.slices) : QString())
          << Qt::endl;
    if (o.interactive)
        out() << text("level of detail settled at %1 of the full cost: resolution x%2, step x%3")
                     .arg(t.lodQuality, 0, 'f', 3)
                     .arg(t.lodResolution, 0, 'f', 2)
                     .arg(t.lodStepFactor, 0, 'f', 2)
              << Qt::endl;
    out() << text("TF edit to frame: %1 ms; full pre-integration table: %2 ms; upload: %3 ms; on %4")
                 .arg(t.editToFrameMs, 0, 'f', 1)
                 .arg(t.fullTableMs, 0, 'f', 2)
                 .arg(t.uploadMs, 0, 'f', 0)
                 .arg(gl.description())
          << Qt::endl;
    out() << text("36 thumbnails at 128 x 128: GL %1 ms, CPU reference %2 ms").arg(t.thumbnailsMs, 0, 'f', 0).arg(t.thumbnailsCpuMs, 0, 'f', 0)
          << Qt::endl;
    if (!notice.isEmpty()) out() << notice << Qt::endl;
    out() << text("Memory after the GL frames (peak resident %1 MiB then):").arg(double(t.peakAfterGl) / 1048576.0, 0, 'f', 1) << Qt::endl;
    out() << t.memory.toLines().join(QLatin1Char('\n')) << Qt::endl;
}

}  // namespace

int commandBenchRender(const QStringList& arguments) {
    int status = 0;
    const auto options = parseOptions(arguments, status);
    if (!options) return status;
    const BenchOptions& o = *options;

    tfd::NullJobControl control;
    QString error;
    auto volume = tfd::VolumeIO::open(o.volume, control, &error);
    if (!volume) {
        err() << error << Qt::endl;
        return 1;
    }
    std::unique_ptr<tfd::TransferFunction> tf = o.tf.isEmpty()
                                                    ? tfd::defaultTransferFunction(*volume)
                                                    : tfd::TfFormats::read(o.tf, tfd::TfReadOptions{volume->primary().range(), {}}, &error);
    if (!tf) {
        err() << error << Qt::endl;
        return 1;
    }
    tfd::DerivedData derived;
    derived.reset(volume);
    if (!o.labels.isEmpty()) {
        const auto labels = tfd::labels::LabelMapIO::read(o.labels, *volume, control, &error);
        if (!labels) {
            err() << error << Qt::endl;
            return 1;
        }
        derived.insert(volume, tfd::labels::kLabelMapKey, labels);
    }
    tf->prepare({volume, &derived, nullptr});
    const tfd::Classification base = tf->classification({*volume, &derived});
    if (!base.isDrawable()) {
        err() << base.refusal() << Qt::endl;
        return 1;
    }

    tfd::gl::OffscreenRenderer gl;
    if (!gl.initialize(&error)) {
        err() << text("bench-render needs OpenGL 3.3 (run it under xvfb-run): %1").arg(error) << Qt::endl;
        return 1;
    }
    tfd::ViewState view;
    view.camera.elevation = 0.f;
    view.camera.azimuth = 0.f;
    if (o.crop) {
        const auto box = cropBoxFor(*o.crop, volume->dimensions(), &error);
        if (!box) {
            err() << error << Qt::endl;
            return 2;
        }
        view.crop = *box;
    }
    view.clipping = o.planes;
    Timings t;
    QElapsedTimer timer;
    gl.begin(o.size);
    timer.start();
    gl.renderer().uploadVolume(*volume);
    gl.renderer().uploadClassification(*volume, base);
    gl.finish();
    t.uploadMs = msSince(timer);
    if (!gl.renderer().canDraw()) {
        err() << gl.renderer().drawError() << Qt::endl;
        gl.end();
        return 1;
    }
    timeFrames(gl, o, view, t);
    if (!gl.renderer().lastDrawFailure().isEmpty()) {
        err() << gl.renderer().lastDrawFailure() << Qt::endl;
        gl.end();
        return 1;
    }
    timeVisibility(gl, o, view, t);
    timeEdits(gl, o, *volume, base, view, t);
    gl.end();
    t.memory.addVolume(*volume);
    t.memory.addDerived(derived);
    for (const auto& use : gl.renderer().textureMemory()) t.memory.add(use.what, use.bytes, use.texture);
    t.peakAfterGl = tfd::MemoryAccount::peakResidentBytes();
    timeThumbnails(gl, o, *volume, base, view, t);
    timeTables(o, base, t);
    report(o, *volume, gl, gl.renderer().notice(), t);
    return 0;
}

}  // namespace cli
