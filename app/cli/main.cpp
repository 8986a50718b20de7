// tfdesigner-cli: TF Designer without a display. Commands:
//   info [PATH] [--json]     dimensions, type, spacing, origin, direction and value range
//   plugins [--json]         the plugins the application would load, and why any failed
//   boundary [PATH] [--json] sigma, boundary values and p(v) (Kindlmann-Durkin boundary emphasis)
//   gallery [PATH] [--seed S] [--count N] -o sheet.png
//                            the level-1 gallery rendered by the CPU renderer as one contact sheet
//   tf convert IN OUT [--range MIN MAX] [--format NAME]
//                            converts a TF between TF Designer, ParaView, Slicer, ImageVis3D and
//                            Voreen formats (chosen by extension, or --format for OUT)
// No PATH means the built-in sample.

#include "tfd/BoundaryEmphasis.h"
#include "tfd/CpuRenderer.h"
#include "tfd/Document.h"
#include "tfd/HostContext.h"
#include "tfd/JobRunner.h"
#include "tfd/PluginManager.h"
#include "tfd/TfFormats.h"
#include "tfd/Version.h"
#include "tfd/VolumeIO.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QPainter>
#include <QTextStream>

#include <cmath>
#include <random>

#include <cstdio>

namespace {

QTextStream& out() {
    static QTextStream s(stdout);
    return s;
}
QTextStream& err() {
    static QTextStream s(stderr);
    return s;
}
// Output is English on purpose: scripts parse it, and it must not change with the locale.
QString text(const char* s) { return QString::fromUtf8(s); }

QJsonArray array3(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

int commandInfo(const QStringList& args, bool json) {
    const QString source = args.value(1, tfd::VolumeIO::sampleSource());
    tfd::NullJobControl control;
    QString error;
    auto volume = tfd::VolumeIO::open(source, control, &error);
    if (!volume) {
        err() << error << Qt::endl;
        return 1;
    }
    const auto& d = volume->dimensions();
    const auto& field = volume->primary();
    const auto range = field.range();
    QJsonArray direction;
    for (double v : volume->direction()) direction.append(v);
    if (json) {
        QJsonArray fields;
        for (int i = 0; i < volume->fieldCount(); ++i) {
            const auto& f = volume->field(i);
            fields.append(QJsonObject{{"name", f.name()}, {"type", tfd::scalarTypeName(f.type())},
                                      {"range", QJsonArray{f.range().min, f.range().max}}});
        }
        const QJsonObject series{{"index", 0}, {"description", volume->description}, {"modality", volume->modality},
                                 {"files", 1}, {"dimensions", QJsonArray{d[0], d[1], d[2]}},
                                 {"spacing", array3(volume->spacing())}, {"origin", array3(volume->origin())},
                                 {"direction", direction}, {"type", tfd::scalarTypeName(field.type())},
                                 {"range", QJsonArray{range.min, range.max}}, {"fields", fields}, {"warnings", QJsonArray{}}};
        out() << QJsonDocument(QJsonObject{{"series", QJsonArray{series}}, {"skipped", QJsonArray{}}}).toJson(QJsonDocument::Indented);
        return 0;
    }
    const auto& s = volume->spacing();
    const auto& o = volume->origin();
    out() << text("Source:      %1").arg(source) << '\n'
          << text("Description: %1").arg(volume->description) << '\n'
          << text("Modality:    %1").arg(volume->modality) << '\n'
          << text("Dimensions:  %1 x %2 x %3 (%4 voxels)").arg(d[0]).arg(d[1]).arg(d[2]).arg(volume->voxelCount()) << '\n'
          << text("Type:        %1").arg(tfd::scalarTypeName(field.type())) << '\n'
          << text("Spacing:     %1 x %2 x %3").arg(s[0]).arg(s[1]).arg(s[2]) << '\n'
          << text("Origin:      %1, %2, %3").arg(o[0]).arg(o[1]).arg(o[2]) << '\n'
          << text("Value range: %1 .. %2").arg(range.min).arg(range.max) << '\n'
          << text("Fields:      %1").arg(volume->fieldCount()) << Qt::endl;
    return 0;
}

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
        out() << QJsonDocument(QJsonObject{{"sigma", a.sigma}, {"values", arr(a.binCentres)}, {"g", arr(a.g)}, {"h", arr(a.h)},
                                           {"p", arr(a.p)}, {"boundary_values", arr(a.boundaryValues)}})
                     .toJson(QJsonDocument::Compact)
              << Qt::endl;
        return 0;
    }
    out() << text("sigma: %1 voxels (measured with the filters: %2)").arg(a.sigma).arg(a.sigmaMeasured) << '\n'
          << text("g max: %1, h range: [%2, %3]").arg(a.gMax).arg(a.hMin).arg(a.hMax) << '\n'
          << text("boundary values:");
    for (double v : a.boundaryValues) out() << ' ' << v;
    out() << '\n' << text("value\tcount\tg\th\tp") << '\n';
    for (std::size_t i = 0; i < a.binCentres.size(); ++i)
        out() << a.binCentres[i] << '\t' << a.counts[i] << '\t' << a.g[i] << '\t' << a.h[i] << '\t'
              << (std::isfinite(a.p[i]) ? QString::number(a.p[i]) : QStringLiteral("-")) << '\n';
    out().flush();
    return 0;
}

int commandGallery(const QStringList& args, quint64 seed, int count, const QString& output) {
    if (output.isEmpty()) {
        err() << text("gallery needs -o sheet.png") << Qt::endl;
        return 2;
    }
    auto volume = openOrFail(args.value(1, tfd::VolumeIO::sampleSource()));
    if (!volume) return 1;
    const auto base = tfd::TransferFunction1D::defaultFor(volume->primary(), volume->modality);
    const auto a = tfd::BoundaryAnalysis::compute(*volume, base.range());
    std::mt19937_64 rng(seed);
    const int columns = std::max(1, int(std::ceil(std::sqrt(double(count))))), rows = (count + columns - 1) / columns;
    constexpr int kTile = 128, kGap = 4;
    QImage sheet(columns * (kTile + kGap) + kGap, rows * (kTile + kGap) + kGap, QImage::Format_RGB32);
    sheet.fill(QColor(12, 12, 14));
    QPainter painter(&sheet);
    tfd::RenderOptions options;
    options.size = QSize(kTile, kTile);
    options.stepVoxels = 1.0f;
    for (int i = 0; i < count; ++i) {
        const auto tf = tfd::generateBoundaryTf(a, {}, rng);
        painter.drawImage(kGap + (i % columns) * (kTile + kGap), kGap + (i / columns) * (kTile + kGap),
                          tfd::renderVolume(*volume, tf, tfd::ViewState{}, options));
    }
    painter.end();
    if (!sheet.save(output)) {
        err() << text("%1: cannot be written.").arg(output) << Qt::endl;
        return 1;
    }
    out() << text("%1: %2 thumbnails, seed %3, sigma %4, %5 boundary values")
                 .arg(output).arg(count).arg(seed).arg(a.sigma).arg(a.boundaryValues.size())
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

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("TFDesigner"));
    QCoreApplication::setApplicationName(QStringLiteral("tfdesigner-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(TFD_VERSION_STRING));

    QCommandLineParser parser;
    parser.setApplicationDescription(text("TF Designer on the command line.\n\n"
                                        "Commands:\n"
                                        "  info [PATH]   describe a volume (the built-in sample without PATH)\n"
                                        "  plugins       list the plugins found and why any failed to load\n"
                                        "  boundary [PATH] [--json]   sigma, boundary values and p(v)\n"
                                        "  gallery [PATH] [--seed S] [--count N] -o sheet.png\n"
                                        "                the boundary-emphasis gallery as a contact sheet\n"
                                        "  tf convert IN OUT [--range MIN MAX] [--format NAME]\n"
                                        "                convert a TF between native .json, ParaView .pv.json, Slicer .vp and\n"
                                        "                .vp.json, ImageVis3D .1dt and Voreen .tfi"));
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
    parser.process(app);

    const QStringList args = parser.positionalArguments();
    const QString command = args.value(0);
    if (command == QLatin1String("info")) return commandInfo(args, parser.isSet(json));
    if (command == QLatin1String("plugins")) return commandPlugins(parser.isSet(json));
    if (command == QLatin1String("boundary")) return commandBoundary(args, parser.isSet(json));
    if (command == QLatin1String("gallery")) {
        bool ok = false;
        const int n = parser.value(count).toInt(&ok);
        if (!ok || n < 1 || n > 400) {
            err() << text("--count must be a whole number from 1 to 400.") << Qt::endl;
            return 2;
        }
        return commandGallery(args, parser.value(seed).toULongLong(), n, parser.value(output));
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
