// tfdesigner-cli: TF Designer without a display. Built-in commands:
//   info [PATH...] [--series N] [--raw SPEC] [--json] [--memory]
//                            every DICOM series (and skipped file) of a folder, DICOMDIR or file, or
//                            one volume: dimensions, type, spacing, origin, direction, value range
//   convert PATH [--series N | --series N,M,... | --all] [--volume V] [--raw SPEC] -o OUT.nrrd|.nhdr|.mha|.mhd|.nii|.nii.gz|.vti
//                            writes volumes with their full geometry
//   render [PATH] [--tf TF] -o out.png [--size WxH] [--azimuth A] [--elevation E] [--step S]
//          [--shading] [--no-preintegration | --full-preintegration]
//                            one image through the CPU reference renderer (no display needed)
//   movie [PATH] [--tf TF] -o out.mp4 [--frames N] ...
//                            a turntable or clipping sweep through FFmpeg
//   export-paraview [PATH] [--tf TF] -o FOLDER ...
//                            the scene for ParaView: volume, TF (ParaView JSON), pvpython script
//   bench-render [--volume PATH] [--tf TF] ...
//                            median ms/frame of a GL back-end on a turning camera (needs a display)
//   plugins [--json]         the plugins the application would load, and why any failed
//   tf convert IN OUT [--range MIN MAX] [--format NAME]
//                            converts a TF between TF Designer, ParaView, Slicer, ImageVis3D and
//                            Voreen formats (chosen by extension, or --format for OUT)
// and the commands the loaded plugins provide (--help lists them).
// --plugin-path DIR (repeatable) loads plugins from DIR only, as the app's option does. No PATH
// means the built-in sample.

#include "tfd/PluginManager.h"
#include "tfd/TfFileDetails.h"
#include "tfd/TfFormats.h"
#include "tfd/Version.h"
#include "tfd/VolumeIO.h"

#include "BenchRenderCommand.h"
#include "CliHost.h"
#include "CliOutput.h"
#include "ImportCommands.h"
#include "RenderCommand.h"
#include "TfFiles.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QGuiApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

#include <optional>

namespace {

using cli::err;
using cli::out;
using cli::text;

const QStringList kBuiltins{QStringLiteral("info"),    QStringLiteral("convert"), QStringLiteral("render"),          QStringLiteral("bench-render"),
                            QStringLiteral("plugins"), QStringLiteral("tf"),      QStringLiteral("export-paraview"), QStringLiteral("movie")};

// The command line split: --plugin-path folders taken out, the command found (the first word
// that is not an option), everything else kept in order.
struct Invocation {
    QStringList pluginPaths;
    QString command;
    QStringList arguments;  // program name first, the command removed
};

Invocation split(const QStringList& argv) {
    Invocation in;
    in.arguments << argv.value(0);
    for (qsizetype i = 1; i < argv.size(); ++i) {
        const QString& a = argv[i];
        if (a == QLatin1String("--plugin-path") && i + 1 < argv.size())
            in.pluginPaths << argv[++i];
        else if (a.startsWith(QLatin1String("--plugin-path=")))
            in.pluginPaths << a.mid(14);
        else if (in.command.isEmpty() && !a.startsWith(QLatin1Char('-')))
            in.command = a;
        else
            in.arguments << a;
    }
    return in;
}

QString builtinHelp() {
    return text(
        "Commands:\n"
        "  info [PATH...] [--series N] [--raw SPEC] [--json] [--memory]\n"
        "                every DICOM series of a folder/DICOMDIR/file and the files skipped, or\n"
        "                one volume (several PATHs: one multi-field volume; none: the sample)\n"
        "  convert PATH [--series N | --series N,M,... | --all] [--volume V] [--raw SPEC] -o OUT\n"
        "                write .nrrd, .nhdr, .mha, .mhd, .nii, .nii.gz or .vti with full geometry; several\n"
        "                series from one scan with {index} or {number} in OUT\n"
        "  render [PATH] [--tf TF] -o out.png [--size WxH] [--azimuth A] [--elevation E]\n"
        "         [--step S] [--shading] [--no-preintegration | --full-preintegration] [--blend mip|minip|average] [--legend]\n"
        "         [--crop x0,x1,y0,y1,z0,z1 [--crop-outside]] [--plane x,y,z,nx,ny,nz ...] [--planes-remove any|all]\n"
        "         [--lights default|studio|flat] [--ao S] [--shadows S]\n"
        "                one image through the CPU reference renderer (any TF kind a loaded\n"
        "                plugin provides)\n"
        "  export-paraview [PATH] [--tf TF] -o FOLDER [--size WxH] [--azimuth A] [--elevation E]\n"
        "         [--shading] [--reference]\n"
        "                the volume (.vti, or with --reference the original file), the TF as ParaView\n"
        "                JSON and render.py, which pvpython, pvbatch and mpiexec pvbatch run to draw\n"
        "                the same view in ParaView\n"
        "  movie [PATH] [--tf TF] -o out.mp4|out.webm|frames/ [--frames N] [--fps F]\n"
        "         [--motion azimuth|elevation|clip|crop] [--degrees D] [--size WxH] [--legend] [--shading]\n"
        "                a turntable, a clipping-plane sweep or a crop-box sweep, encoded with FFmpeg (H.264, VP9) or as\n"
        "                numbered PNGs\n"
        "  bench-render [--volume PATH] [--tf TF] [--backend raycast|slicer] ... (--help for all)\n"
        "                GL frame times on a turning camera (needs a display)\n"
        "  plugins [--json]\n"
        "                list the plugins found and why any failed to load\n"
        "  tf convert IN OUT [--range MIN MAX] [--format NAME]\n"
        "                convert a TF between native .json, ParaView .pv.json, Slicer .vp and\n"
        "                .vp.json, ImageVis3D .1dt, Voreen .tfi and Inviwo .itf (--map NAME: a map of a\n"
        "                ParaView preset file)\n");
}

QString pluginHelp(cli::CliHost& host) {
    QString help = text("\nCommands from plugins:\n");
    if (host.commands().empty()) help += text("  (none: no loaded plugin provides a command)\n");
    for (const auto& p : host.commands()) {
        const QStringList lines = p.command->synopsis().split(QLatin1Char('\n'));
        for (const QString& line : lines) help += text("  ") + line + QLatin1Char('\n');
        help += text("                %1 [%2]\n").arg(p.command->summary(), p.plugin->id);
    }
    help += text("\n--plugin-path DIR loads plugins from DIR only (repeatable).\n");
    return help;
}

int commandPlugins(cli::CliHost& host, bool json) {
    tfd::PluginManager& manager = host.plugins();
    if (json) {
        QJsonArray list;
        for (const auto& spec : manager.plugins()) {
            const bool ok = spec.state == tfd::PluginSpec::State::Initialized;
            list.append(QJsonObject{{"file", spec.file},
                                    {"id", spec.id},
                                    {"name", spec.name},
                                    {"version", spec.version},
                                    {"category", spec.category},
                                    {"loaded", ok},
                                    {"error", spec.error}});
        }
        QJsonArray commands;
        for (const auto& p : host.commands()) commands.append(QJsonObject{{"name", p.command->name()}, {"plugin", p.plugin->id}});
        out() << QJsonDocument(
                     QJsonObject{{"searchPaths", QJsonArray::fromStringList(manager.searchPaths())}, {"plugins", list}, {"commands", commands}})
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
    return manager.failed().empty() ? 0 : 3;
}

int commandTfConvert(const QStringList& args, const QStringList& range, const QString& format, const QString& map,
                     const std::function<QString(const QString&)>& explainMissingKind) {
    if (args.size() != 3 || args[0] != QLatin1String("convert")) {
        err() << text("usage: tfdesigner-cli tf convert IN OUT [--range MIN MAX] [--format NAME] [--map NAME]") << Qt::endl;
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
    if (!format.isEmpty() && !tfd::TfFormats::formatByName(format)) {
        err() << text("Unknown --format \"%1\" (%2).").arg(format, tfd::TfFormats::formatNames().join(QStringLiteral(", "))) << Qt::endl;
        return 2;
    }
    QString error;
    auto tf = cli::readTransferFunction(args[1], map, r, &error, explainMissingKind);
    // Slicer to Slicer keeps the shading the file records.
    tfd::TfWriteOptions options;
    options.shading = tfd::slicerShading(args[1]);
    if (!tf || !tfd::TfFormats::write(*tf, args[2], options, &error, format)) {
        err() << error << Qt::endl;
        return 1;
    }
    cli::noteWhatIsLost(*tf, args[2], format);
    out() << text("%1 -> %2: %3").arg(args[1], args[2], tfd::TfFormats::describe(*tf)) << Qt::endl;
    return 0;
}

struct BuiltinOptions {
    QCommandLineOption json{QStringLiteral("json"), text("Print JSON instead of text.")};
    QCommandLineOption memory{QStringLiteral("memory"),
                              text("The memory account of each volume: its fields and caches, and the 3D view's textures on a GPU and "
                                   "under a software rasteriser (info).")};
    QCommandLineOption range{QStringLiteral("range"), text("Data range MIN MAX for formats without data units (tf convert)."),
                             QStringLiteral("min max")};
    QCommandLineOption format{QStringLiteral("format"), text("Output format for tf convert."), QStringLiteral("name")};
    QCommandLineOption output{{QStringLiteral("o"), QStringLiteral("output")}, text("Output file."), QStringLiteral("file")};
    QCommandLineOption series{QStringLiteral("series"), text("DICOM series index, as info lists them (info, convert; a list N,M,... for convert)."),
                              QStringLiteral("N")};
    QCommandLineOption raw{QStringLiteral("raw"), text("Read PATH as raw voxels: WxHxD:TYPE[:little|big[:HEADERBYTES[:SXxSYxSZ]]]."),
                           QStringLiteral("spec")};
    QCommandLineOption all{QStringLiteral("all"), text("Every series of a DICOM folder, from one scan (convert; -o with {index} or {number}).")};
    QCommandLineOption volume{QStringLiteral("volume"), text("Of a 4D DICOM series, only this volume (convert)."), QStringLiteral("V")};
    QCommandLineOption map{QStringLiteral("map"), text("Which colour map of a ParaView preset file, by name (tf convert, render)."),
                           QStringLiteral("name")};
    QCommandLineOption tf{QStringLiteral("tf"), text("Transfer function file, any format tf convert reads, any loaded kind (render)."),
                          QStringLiteral("file")};
    QCommandLineOption size{QStringLiteral("size"), text("Image size WxH (render)."), QStringLiteral("WxH"), QStringLiteral("512x512")};
    QCommandLineOption azimuth{QStringLiteral("azimuth"), text("Camera azimuth in degrees (render)."), QStringLiteral("A"), QStringLiteral("30")};
    QCommandLineOption elevation{QStringLiteral("elevation"), text("Camera elevation in degrees (render)."), QStringLiteral("E"),
                                 QStringLiteral("20")};
    QCommandLineOption step{QStringLiteral("step"), text("Sample distance in voxels (render)."), QStringLiteral("S"), QStringLiteral("0.5")};
    QCommandLineOption shading{QStringLiteral("shading"), text("Phong shading with gradient normals (render).")};
    QCommandLineOption noPre{QStringLiteral("no-preintegration"), text("Post-classification instead of pre-integration (render).")};
    QCommandLineOption legend{QStringLiteral("legend"), text("Paint a colour legend in data units at the right edge (render, movie).")};
    QCommandLineOption frames{QStringLiteral("frames"), text("Frames of the movie (movie)."), QStringLiteral("N"), QStringLiteral("120")};
    QCommandLineOption fps{QStringLiteral("fps"), text("Frames per second (movie)."), QStringLiteral("F"), QStringLiteral("30")};
    QCommandLineOption motion{QStringLiteral("motion"),
                              text("azimuth, elevation (turntables), clip (a clipping-plane sweep) or crop (the crop box's top face down) (movie)."),
                              QStringLiteral("name"), QStringLiteral("azimuth")};
    QCommandLineOption degrees{QStringLiteral("degrees"), text("The turn over the whole movie (movie)."), QStringLiteral("D"), QStringLiteral("360")};
    QCommandLineOption reduce{
        QStringLiteral("reduce"),
        text("Open a reduced copy, every NxNxN block averaged while streaming (raw, NRRD, MetaImage, appended raw .vti); files too large "
             "for the free memory are reduced to fit without it (render, movie, export-paraview)."),
        QStringLiteral("N")};
    QCommandLineOption reference{QStringLiteral("reference"),
                                 text("Point the ParaView script at the original volume file instead of writing .vti (export-paraview).")};
    QCommandLineOption fullPre{QStringLiteral("full-preintegration"), text("Full pre-integration, self-attenuation inside each slab (render).")};
    QCommandLineOption blend{QStringLiteral("blend"),
                             text("composite (default), mip, minip or average: a projection of the value with the 1D TF's colour (render, movie)."),
                             QStringLiteral("mode"), QStringLiteral("composite")};
    QCommandLineOption crop{QStringLiteral("crop"),
                            text("Keep only the voxels x0..x1, y0..y1, z0..z1 (indices, inclusive) (render, movie, export-paraview)."),
                            QStringLiteral("x0,x1,y0,y1,z0,z1")};
    QCommandLineOption cropOutside{QStringLiteral("crop-outside"), text("Scoop the --crop box out instead of keeping it.")};
    QCommandLineOption plane{QStringLiteral("plane"),
                             text("A clipping plane: a point on it (mm from the volume's centre) and the normal towards the side removed; up "
                                  "to six (render, movie, export-paraview)."),
                             QStringLiteral("x,y,z,nx,ny,nz")};
    QCommandLineOption lights{QStringLiteral("lights"),
                              text("The light kit: default (a head light), studio (key, fill, back, head) or flat (render, movie, export-paraview)."),
                              QStringLiteral("preset"), QStringLiteral("default")};
    QCommandLineOption occlusion{
        QStringLiteral("ao"), text("Ambient occlusion at strength S, 0 to 1 (with --shading; render, movie, export-paraview)."), QStringLiteral("S")};
    QCommandLineOption shadows{QStringLiteral("shadows"),
                               text("Shadows from the key light at strength S, 0 to 1 (with --shading and --lights studio; render, movie, "
                                    "export-paraview)."),
                               QStringLiteral("S")};
    QCommandLineOption labels{
        QStringLiteral("labels"),
        text("A label map beside the volume (a .seg.nrrd, a DICOM SEG, or a NIfTI / NRRD of integer labels) for a label-map TF (render)."),
        QStringLiteral("file")};
    QCommandLineOption labelTf{
        QStringLiteral("label-tf"),
        text("The label-map TF for --labels: each label's colour, opacity and optional 1D TF (render; `label-tf` writes one)."),
        QStringLiteral("file")};
    QCommandLineOption planesRemove{QStringLiteral("planes-remove"),
                                    text("any: a voxel goes when any --plane removes it (default); all: only when every one does (a wedge)."),
                                    QStringLiteral("any|all"), QStringLiteral("any")};

    void addTo(QCommandLineParser& parser) const {
        parser.addOptions({json,    memory,    range, format,      output, series,       raw,       all,       volume,  map,    tf,     size,
                           azimuth, elevation, step,  shading,     noPre,  fullPre,      reference, legend,    frames,  fps,    motion, degrees,
                           reduce,  blend,     crop,  cropOutside, plane,  planesRemove, lights,    occlusion, shadows, labels, labelTf});
    }
};

enum class SceneCommand { Render, ExportParaView, Movie };

int runRender(const QCommandLineParser& parser, const BuiltinOptions& o, const QStringList& paths,
              const std::function<QString(const QString&)>& explainMissingKind, SceneCommand command = SceneCommand::Render) {
    cli::RenderArguments r;
    r.explainMissingKind = explainMissingKind;
    QString error;
    r.source = cli::sourceFrom(paths, parser.value(o.series), parser.value(o.raw), &error);
    if (r.source.isEmpty()) {
        err() << error << Qt::endl;
        return 2;
    }
    if (parser.isSet(o.reduce)) {
        bool ok = false;
        const int factor = parser.value(o.reduce).toInt(&ok);
        if (!ok || factor < 1 || factor > 64) {
            err() << text("--reduce takes a whole number from 1 (the whole volume) to 64.") << Qt::endl;
            return 2;
        }
        r.source = tfd::VolumeIO::reducedSource(r.source, factor);
    }
    r.tfPath = parser.value(o.tf);
    r.tfMap = parser.value(o.map);
    r.labels = parser.value(o.labels);
    if (parser.isSet(o.labelTf)) {
        if (!r.tfPath.isEmpty()) {
            err() << text("--label-tf is the TF for --labels: give it or --tf, not both.") << Qt::endl;
            return 2;
        }
        r.tfPath = parser.value(o.labelTf);
    }
    if (!r.labels.isEmpty() && r.tfPath.isEmpty()) {
        err()
            << text("--labels needs --label-tf labels.json (`tfdesigner-cli label-tf %1 -o labels.json` writes one from its segments).").arg(r.labels)
            << Qt::endl;
        return 2;
    }
    r.output = parser.value(o.output);
    r.size = parser.value(o.size);
    bool okA = false, okE = false, okS = false;
    r.azimuth = parser.value(o.azimuth).toDouble(&okA);
    r.elevation = parser.value(o.elevation).toDouble(&okE);
    r.step = parser.value(o.step).toDouble(&okS);
    if (!okA || !okE || !okS) {
        err() << text("--azimuth, --elevation and --step take numbers.") << Qt::endl;
        return 2;
    }
    r.shading = parser.isSet(o.shading);
    r.preIntegrated = !parser.isSet(o.noPre);
    r.fullPreIntegration = parser.isSet(o.fullPre);
    r.blend = parser.value(o.blend);
    if (parser.isSet(o.crop)) {
        r.crop = cli::parseCrop(parser.value(o.crop), parser.isSet(o.cropOutside), &error);
        if (!r.crop) {
            err() << error << Qt::endl;
            return 2;
        }
    } else if (parser.isSet(o.cropOutside)) {
        err() << text("--crop-outside needs --crop x0,x1,y0,y1,z0,z1.") << Qt::endl;
        return 2;
    }
    r.planes = parser.values(o.plane);
    r.planesRemove = parser.value(o.planesRemove);
    r.lights = parser.value(o.lights);
    r.occlusion = parser.value(o.occlusion);
    r.shadows = parser.value(o.shadows);
    r.legend = parser.isSet(o.legend);
    bool okF = false, okR = false, okD = false;
    r.frames = parser.value(o.frames).toInt(&okF);
    r.framesPerSecond = parser.value(o.fps).toInt(&okR);
    r.degrees = parser.value(o.degrees).toDouble(&okD);
    r.motion = parser.value(o.motion);
    if (!okF || !okR || !okD) {
        err() << text("--frames, --fps and --degrees take numbers.") << Qt::endl;
        return 2;
    }
    switch (command) {
        case SceneCommand::ExportParaView: return cli::commandExportParaView(r, parser.isSet(o.reference));
        case SceneCommand::Movie: return cli::commandMovie(r);
        case SceneCommand::Render: break;
    }
    return cli::commandRender(r);
}

int runConvert(const QCommandLineParser& parser, const BuiltinOptions& o, const QStringList& paths) {
    cli::ConvertArguments c;
    c.series = parser.value(o.series);
    c.all = parser.isSet(o.all);
    c.raw = parser.value(o.raw);
    c.output = parser.value(o.output);
    if (parser.isSet(o.volume)) {
        bool ok = false;
        c.volume = parser.value(o.volume).toInt(&ok);
        if (!ok || c.volume < 0) {
            err() << text("--volume takes a volume index of a 4D series (0, 1, ...).") << Qt::endl;
            return 2;
        }
    }
    return cli::commandConvert(paths, c);
}

// The built-in commands (and --help, --version, no command at all).
int runBuiltin(const Invocation& in, cli::CliHost& host) {
    QCommandLineParser parser;
    parser.setApplicationDescription(text("TF Designer on the command line.\n\n") + builtinHelp());
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption version = parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("command"), text("a built-in command, or one a plugin provides (--help lists them)"));
    BuiltinOptions o;
    o.addTo(parser);
    if (!parser.parse(in.arguments)) {
        err() << parser.errorText() << Qt::endl;
        return 2;
    }
    if (parser.isSet(version)) {
        out() << QCoreApplication::applicationName() << ' ' << QCoreApplication::applicationVersion() << Qt::endl;
        return 0;
    }
    if (parser.isSet(help) || in.command.isEmpty()) {
        (parser.isSet(help) ? out() : err()) << parser.helpText() << pluginHelp(host);
        return parser.isSet(help) ? 0 : 2;
    }
    const QStringList args = parser.positionalArguments();
    if (in.command == QLatin1String("info"))
        return cli::commandInfo(args, parser.value(o.series), parser.value(o.raw), parser.isSet(o.json), parser.isSet(o.memory));
    if (in.command == QLatin1String("convert")) return runConvert(parser, o, args);
    if (in.command == QLatin1String("plugins")) return commandPlugins(host, parser.isSet(o.json));
    // Plugins' TF kinds read and render.
    host.plugins();
    const auto explainMissingKind = [&host](const QString& kind) { return host.missingKind(kind); };
    if (in.command == QLatin1String("render")) return runRender(parser, o, args, explainMissingKind);
    if (in.command == QLatin1String("export-paraview")) return runRender(parser, o, args, explainMissingKind, SceneCommand::ExportParaView);
    if (in.command == QLatin1String("movie")) return runRender(parser, o, args, explainMissingKind, SceneCommand::Movie);
    // "--range MIN MAX": the option takes MIN; MAX is the next positional argument.
    QStringList rest = args;
    QStringList rangeValues = parser.values(o.range);
    if (!rangeValues.isEmpty() && rest.size() == 4) rangeValues << rest.takeLast();
    return commandTfConvert(rest, rangeValues, parser.value(o.format), parser.value(o.map), explainMissingKind);
}

void describeApplication() {
    QCoreApplication::setOrganizationName(QStringLiteral("TFDesigner"));
    QCoreApplication::setApplicationName(QStringLiteral("tfdesigner-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(TFD_VERSION_STRING));
}

}  // namespace

int main(int argc, char** argv) {
    QStringList argvList;
    for (int i = 0; i < argc; ++i) argvList << QString::fromLocal8Bit(argv[i]);
    const Invocation in = split(argvList);
    const bool builtin = in.command.isEmpty() || kBuiltins.contains(in.command);
    // bench-render needs a GL context (a display); plugins' commands and those that paint text
    // (render's and movie's legend) get a GUI application on the offscreen platform (fonts)
    // unless a platform is asked for; the rest runs headless.
    const bool paints = !builtin || in.command == QLatin1String("render") || in.command == QLatin1String("movie");
    if (paints && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    std::unique_ptr<QCoreApplication> app;
    if (in.command == QLatin1String("bench-render") || paints)
        app = std::make_unique<QGuiApplication>(argc, argv);
    else
        app = std::make_unique<QCoreApplication>(argc, argv);
    describeApplication();
    cli::CliHost host(in.pluginPaths);
    if (in.command == QLatin1String("bench-render")) {
        host.plugins();
        return cli::commandBenchRender(in.arguments);
    }
    if (builtin) return runBuiltin(in, host);
    if (const auto command = host.find(in.command)) return command->run(in.arguments.mid(1), host);
    err() << host.missingCommand(in.command) << Qt::endl;
    return 2;
}
