#include "VisibilityCliCommands.h"

#include "VisibilityDesign.h"

#include "tfd/Document.h"

#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>
#include <optional>

namespace tfd::visibility {

namespace {

// Output is English on purpose: scripts parse it, and it must not change with the locale.
QString text(const char* s) { return QString::fromUtf8(s); }

struct Common {
    QCommandLineOption tf{QStringLiteral("tf"), text("The transfer function file."), QStringLiteral("file")};
    QCommandLineOption size{QStringLiteral("size"), text("Image size of the rays."), QStringLiteral("WxH"), QStringLiteral("128x128")};
    QCommandLineOption azimuth{QStringLiteral("azimuth"), text("Camera azimuth, degrees."), QStringLiteral("A")};
    QCommandLineOption elevation{QStringLiteral("elevation"), text("Camera elevation, degrees."), QStringLiteral("E")};
    QCommandLineOption zoom{QStringLiteral("zoom"), text("Camera zoom."), QStringLiteral("Z")};
    QCommandLineOption json{QStringLiteral("json"), text("Print JSON.")};
    void add(QCommandLineParser& parser) const { parser.addOptions({tf, size, azimuth, elevation, zoom, json}); }
};

// The view of --azimuth, --elevation, --zoom over the document's; false (printed) on a bad number.
bool cameraFrom(const QCommandLineParser& parser, const Common& o, Camera& camera, QTextStream& err) {
    for (const auto& [option, value] :
         {std::pair{&o.azimuth, &camera.azimuth}, std::pair{&o.elevation, &camera.elevation}, std::pair{&o.zoom, &camera.zoom}}) {
        if (!parser.isSet(*option)) continue;
        bool ok = false;
        const float v = parser.value(*option).toFloat(&ok);
        if (!ok || !std::isfinite(v)) {
            err << text("--%1: \"%2\" is not a number.").arg(option->names().front(), parser.value(*option)) << Qt::endl;
            return false;
        }
        *value = v;
    }
    camera.elevation = std::clamp(camera.elevation, -90.f, 90.f);
    if (!(camera.zoom > 0.f)) camera.zoom = 1.f;
    return true;
}

std::optional<QSize> sizeFrom(const QString& value, QTextStream& err) {
    const QStringList wh = value.split(QLatin1Char('x'));
    const int w = wh.value(0).toInt(), h = wh.value(1).toInt();
    if (wh.size() != 2 || w < 8 || h < 8 || w > 4096 || h > 4096) {
        err << text("--size: \"%1\" is not WxH from 8 to 4096.").arg(value) << Qt::endl;
        return std::nullopt;
    }
    return QSize(w, h);
}

QJsonArray rangesJson(const std::vector<VisibleRange>& ranges) {
    QJsonArray out;
    for (const VisibleRange& r : ranges) out.append(QJsonObject{{"min", r.range.min}, {"max", r.range.max}, {"share", r.share}});
    return out;
}

// What both commands share: the volume, the TF and the evaluator from the options.
struct Setup {
    std::shared_ptr<const Volume> volume;
    std::unique_ptr<TransferFunction> tf;
    VisibilityEvaluator evaluate;
    QSize size;
};

int prepare(const QCommandLineParser& parser, const Common& o, CliContext& context, Setup& setup) {
    if (parser.positionalArguments().size() != 1 || !parser.isSet(o.tf)) return 2;
    const auto size = sizeFrom(parser.value(o.size), context.err());
    if (!size) return 2;
    setup.volume = context.openVolume(parser.positionalArguments().front());
    if (!setup.volume) return 1;
    QString why;
    setup.tf = context.readTransferFunction(parser.value(o.tf), &why);
    if (!setup.tf) {
        context.err() << why << Qt::endl;
        return 1;
    }
    VisibilityOptions options;
    options.size = *size;
    Camera camera = context.document().viewState().camera;
    if (!cameraFrom(parser, o, camera, context.err())) return 2;
    options.camera = camera;
    setup.evaluate = context.visibilityEvaluator(options);
    setup.size = *size;
    return 0;
}

}  // namespace

int VisibilityCliCommand::run(const QStringList& arguments, CliContext& context) {
    QCommandLineParser parser;
    const Common o;
    o.add(parser);
    if (!parser.parse(QStringList{name()} + arguments)) {
        context.err() << parser.errorText() << Qt::endl;
        return 2;
    }
    Setup setup;
    if (const int status = prepare(parser, o, context, setup); status != 0) {
        if (status == 2) context.err() << text("usage: tfdesigner-cli %1").arg(synopsis()) << Qt::endl;
        return status;
    }
    QElapsedTimer timer;
    timer.start();
    const VisibilityHistogram histogram = setup.evaluate(*setup.tf, nullptr);
    const qint64 ms = timer.elapsed();
    if (histogram.isEmpty()) {
        context.err() << text("%1: the TF cannot be drawn over this volume.").arg(parser.value(o.tf)) << Qt::endl;
        return 1;
    }
    const ClassifyContext classify{*setup.volume, &context.document().derived()};
    const auto asTable = setup.tf->toOneDimensional(&classify);
    const std::vector<VisibleRange> ranges = asTable && !histogram.isTwoDimensional() ? sharesOf(histogram, opaqueRanges(*asTable))
                                                                                      : std::vector<VisibleRange>();
    if (parser.isSet(o.json)) {
        QJsonObject json = histogram.toJson();
        json.insert("ranges", rangesJson(ranges));
        json.insert("milliseconds", double(ms));
        context.out() << QJsonDocument(json).toJson(QJsonDocument::Compact) << Qt::endl;
        return 0;
    }
    context.out() << text("visibility over %1 (%2 bins, %3 x %4 rays): total %5 = summed pixel opacity %6, %7 ms")
                         .arg(histogram.xLabel)
                         .arg(histogram.width * histogram.height)
                         .arg(histogram.pixels.width())
                         .arg(histogram.pixels.height())
                         .arg(histogram.total(), 0, 'f', 2)
                         .arg(histogram.accumulatedAlpha, 0, 'f', 2)
                         .arg(ms)
                  << Qt::endl;
    for (const VisibleRange& r : ranges)
        context.out() << text("  [%1, %2]: %3 %").arg(r.range.min, 0, 'g', 6).arg(r.range.max, 0, 'g', 6).arg(100.0 * r.share, 0, 'f', 1) << Qt::endl;
    return 0;
}

int VisibleCliCommand::run(const QStringList& arguments, CliContext& context) {
    QCommandLineParser parser;
    const Common o;
    o.add(parser);
    const QCommandLineOption range(QStringLiteral("range"), text("The value range to make visible."), QStringLiteral("LO,HI"));
    const QCommandLineOption balanceOption(QStringLiteral("balance"), text("Spread visibility evenly instead."));
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")}, text("Output TF file (.json)."), QStringLiteral("file"));
    parser.addOptions({range, balanceOption, output});
    if (!parser.parse(QStringList{name()} + arguments)) {
        context.err() << parser.errorText() << Qt::endl;
        return 2;
    }
    const bool balancing = parser.isSet(balanceOption);
    std::optional<ValueRange> target;
    if (parser.isSet(range)) {
        const QStringList parts = parser.value(range).split(QLatin1Char(','));
        bool okLo = false, okHi = false;
        const double lo = parts.value(0).toDouble(&okLo), hi = parts.value(1).toDouble(&okHi);
        if (parts.size() != 2 || !okLo || !okHi || !std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
            context.err() << text("--range: \"%1\" is not LO,HI with LO < HI.").arg(parser.value(range)) << Qt::endl;
            return 2;
        }
        target = ValueRange{lo, hi};
    }
    Setup setup;
    int status = balancing == target.has_value() || !parser.isSet(output) ? 2 : prepare(parser, o, context, setup);
    if (status != 0) {
        if (status == 2) context.err() << text("usage: tfdesigner-cli %1").arg(synopsis()) << Qt::endl;
        return status;
    }
    const ClassifyContext classify{*setup.volume, &context.document().derived()};
    const auto tf = setup.tf->toOneDimensional(&classify);
    if (!tf) {
        context.err()
            << text("%1: a %2 TF has no 1D form over this volume; visibility-driven opacity edits 1D TFs.").arg(parser.value(o.tf), setup.tf->kind())
            << Qt::endl;
        return 1;
    }
    QElapsedTimer timer;
    timer.start();
    const auto progress = context.progress(balancing ? text("balance") : text("make visible"));
    QString why;
    const auto design = balancing ? balance(*tf, setup.evaluate, progress.get(), &why)
                                  : makeVisible(*tf, *target, setup.evaluate, progress.get(), &why);
    const qint64 ms = timer.elapsed();
    if (!design) {
        context.err() << why << Qt::endl;
        return 1;
    }
    QJsonObject out = design->tf.toJson();
    QJsonObject summary{{"mode", balancing ? "balance" : "make-visible"},
                        {balancing ? "spreadBefore" : "before", design->before},
                        {balancing ? "spreadAfter" : "after", design->after},
                        {"rangesBefore", rangesJson(design->rangesBefore)},
                        {"rangesAfter", rangesJson(design->rangesAfter)},
                        {"evaluations", design->evaluations},
                        {"milliseconds", double(ms)}};
    if (target) summary.insert("range", QJsonArray{target->min, target->max});
    out.insert("visibility", summary);
    QFile file(parser.value(output));
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(QJsonDocument(out).toJson()) < 0) {
        context.err() << text("%1: cannot be written (%2).").arg(parser.value(output), file.errorString()) << Qt::endl;
        return 1;
    }
    if (parser.isSet(o.json)) {
        summary.insert("output", parser.value(output));
        context.out() << QJsonDocument(summary).toJson(QJsonDocument::Compact) << Qt::endl;
    } else if (balancing) {
        context.out() << text("%1: spread from even %2 -> %3 over %4 ranges (%5 evaluations, %6 ms)")
                             .arg(parser.value(output))
                             .arg(design->before, 0, 'f', 3)
                             .arg(design->after, 0, 'f', 3)
                             .arg(design->rangesAfter.size())
                             .arg(design->evaluations)
                             .arg(ms)
                      << Qt::endl;
    } else {
        context.out() << text("%1: share of [%2, %3] %4 % -> %5 % (%6 evaluations, %7 ms)")
                             .arg(parser.value(output))
                             .arg(target->min)
                             .arg(target->max)
                             .arg(100.0 * design->before, 0, 'f', 1)
                             .arg(100.0 * design->after, 0, 'f', 1)
                             .arg(design->evaluations)
                             .arg(ms)
                      << Qt::endl;
    }
    return 0;
}

}  // namespace tfd::visibility
