#include "Tf2dCliCommand.h"

#include "Histogram2D.h"
#include "WidgetVisibility.h"

#include "tfd/Document.h"

#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace tfd::tf2d {

namespace {

QString text(const char* s) { return QString::fromUtf8(s); }

QJsonArray sharesJson(const std::vector<double>& shares) {
    QJsonArray out;
    for (double s : shares) out.append(s);
    return out;
}

// `tf2d visible VOLUME --tf TF --widget K -o out.json [--size WxH] [--json]`: "Make visible" on
// widget K (from 1, as the panel numbers them) of a 2D TF, seen from the volume's home view.
int runVisible(const QStringList& arguments, CliContext& context, const QString& usage) {
    QCommandLineParser parser;
    const QCommandLineOption tfOption(QStringLiteral("tf"), text("The 2D TF (.json)."), QStringLiteral("file"));
    const QCommandLineOption widgetOption(QStringLiteral("widget"), text("The widget to make visible, from 1."), QStringLiteral("K"));
    const QCommandLineOption size(QStringLiteral("size"), text("The rays measured, WxH."), QStringLiteral("WxH"), QStringLiteral("128x128"));
    const QCommandLineOption json(QStringLiteral("json"), text("Print JSON."));
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")}, text("The TF made (.json)."), QStringLiteral("file"));
    parser.addOptions({tfOption, widgetOption, size, json, output});
    const bool parsed = parser.parse(arguments);
    bool okWidget = false;
    const int widget = parser.value(widgetOption).toInt(&okWidget);
    if (!parsed || parser.positionalArguments().size() != 2 || !parser.isSet(tfOption) || parser.value(output).isEmpty() || !okWidget) {
        context.err() << (parser.errorText().isEmpty() ? usage : parser.errorText()) << Qt::endl;
        return 2;
    }
    const QStringList wh = parser.value(size).split(QLatin1Char('x'));
    const int w = wh.value(0).toInt(), h = wh.value(1).toInt();
    if (wh.size() != 2 || w < 8 || h < 8 || w > 4096 || h > 4096) {
        context.err() << text("--size: \"%1\" is not WxH from 8 to 4096.").arg(parser.value(size)) << Qt::endl;
        return 2;
    }
    const auto volume = context.openVolume(parser.positionalArguments()[1]);
    if (!volume) return 1;
    QString why;
    const auto read = context.readTransferFunction(parser.value(tfOption), &why);
    if (!read) {
        context.err() << why << Qt::endl;
        return 1;
    }
    const auto* tf = dynamic_cast<const TransferFunction2D*>(read.get());
    if (!tf) {
        context.err() << text("%1: a %2 TF, not a 2D TF (the visible command edits 1D TFs).").arg(parser.value(tfOption), read->kind()) << Qt::endl;
        return 1;
    }
    const int target = widget - 1;
    if (target < 0 || target >= int(tf->widgets().size())) {
        context.err() << text("--widget: %1 is not one of the TF's %2 widgets.").arg(target + 1).arg(tf->widgets().size()) << Qt::endl;
        return 2;
    }
    DerivedData& derived = context.document().derived();
    tf->prepare({volume, &derived, nullptr});
    const auto x = tf->rangeOf(tf->x(), *volume, &derived), y = tf->rangeOf(tf->y(), *volume, &derived);
    if (!x || !y) {
        context.err() << text("%1: its attributes cannot be read from this volume.").arg(parser.value(tfOption)) << Qt::endl;
        return 1;
    }
    VisibilityOptions options;
    options.size = QSize(w, h);
    QElapsedTimer timer;
    timer.start();
    const auto progress = context.progress(text("make visible"));
    const auto design = makeWidgetVisible(*tf, target, *x, *y, context.visibilityEvaluator(options), progress.get(), &why);
    const qint64 ms = timer.elapsed();
    if (!design) {
        context.err() << why << Qt::endl;
        return 1;
    }
    QJsonObject out = design->tf.toJson();
    QJsonObject summary{{"mode", "make-visible"},
                        {"widget", target + 1},
                        {"before", design->before},
                        {"after", design->after},
                        {"sharesBefore", sharesJson(design->sharesBefore)},
                        {"sharesAfter", sharesJson(design->sharesAfter)},
                        {"evaluations", design->evaluations},
                        {"milliseconds", double(ms)}};
    out.insert("visibility", summary);
    QFile file(parser.value(output));
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(QJsonDocument(out).toJson()) < 0) {
        context.err() << text("%1: cannot be written (%2).").arg(parser.value(output), file.errorString()) << Qt::endl;
        return 1;
    }
    if (parser.isSet(json)) {
        summary.insert("output", parser.value(output));
        context.out() << QJsonDocument(summary).toJson(QJsonDocument::Compact) << Qt::endl;
    } else {
        context.out() << text("%1: share of widget %2 %3 % -> %4 % (%5 evaluations, %6 ms)")
                             .arg(parser.value(output))
                             .arg(target + 1)
                             .arg(100.0 * design->before, 0, 'f', 1)
                             .arg(100.0 * design->after, 0, 'f', 1)
                             .arg(design->evaluations)
                             .arg(ms)
                      << Qt::endl;
    }
    return 0;
}

}  // namespace

int Tf2dCliCommand::run(const QStringList& arguments, CliContext& context) {
    if (arguments.value(0) == QLatin1String("visible"))
        return runVisible(QStringList{name()} + arguments, context, text("usage: tfdesigner-cli ") + synopsis());
    QCommandLineParser parser;
    const QCommandLineOption attributes(QStringLiteral("attributes"), text("Two of value, gradient, d2, field:K."), QStringLiteral("A,B"),
                                        QStringLiteral("value,gradient"));
    const QCommandLineOption bins(QStringLiteral("bins"), text("Bins WxH."), QStringLiteral("WxH"), QStringLiteral("256x256"));
    const QCommandLineOption field(QStringLiteral("field"), text("The field whose value and derivatives are read."), QStringLiteral("K"),
                                   QStringLiteral("0"));
    const QCommandLineOption json(QStringLiteral("json"), text("Print JSON."));
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")}, text("The image (PNG)."), QStringLiteral("file"));
    parser.addOptions({attributes, bins, field, json, output});
    const QStringList usage{text("usage: tfdesigner-cli ") + synopsis()};
    if (!parser.parse(QStringList{name()} + arguments) || parser.positionalArguments().value(0) != QLatin1String("histogram") ||
        parser.positionalArguments().size() != 2 || parser.value(output).isEmpty()) {
        context.err() << (parser.errorText().isEmpty() ? usage.front() : parser.errorText()) << Qt::endl;
        return 2;
    }
    const QStringList names = parser.value(attributes).split(QLatin1Char(','));
    const auto x = tf2d::Attribute::parse(names.value(0)), y = tf2d::Attribute::parse(names.value(1));
    const QStringList wh = parser.value(bins).split(QLatin1Char('x'));
    const int w = wh.value(0).toInt(), h = wh.value(1).toInt();
    if (names.size() != 2 || !x || !y) {
        const QString bad = names.size() != 2 ? parser.value(attributes) : !x ? names[0] : names[1];
        context.err() << text("--attributes: \"%1\" is not two of value, gradient, d2, field:K.").arg(bad) << Qt::endl;
        return 2;
    }
    if (w < 2 || h < 2 || w > 4096 || h > 4096) {
        context.err() << text("--bins: \"%1\" is not WxH from 2 to 4096.").arg(parser.value(bins)) << Qt::endl;
        return 2;
    }
    const auto volume = context.openVolume(parser.positionalArguments()[1]);
    if (!volume) return 1;
    tf2d::TransferFunction2D tf;
    tf.setField(parser.value(field).toInt());
    if (tf.field() >= volume->fieldCount() || (x->kind == tf2d::Attribute::Kind::Field && x->field >= volume->fieldCount()) ||
        (y->kind == tf2d::Attribute::Kind::Field && y->field >= volume->fieldCount())) {
        context.err() << text("The volume has %1 field(s).").arg(volume->fieldCount()) << Qt::endl;
        return 2;
    }
    tf.setAttributes(*x, *y);
    QElapsedTimer timer;
    timer.start();
    const auto progress = context.progress(text("histogram"));
    const tf2d::Histogram2D hist = tf2d::Histogram2D::compute(volume, &context.document().derived(), tf, w, h, progress.get());
    const qint64 ms = timer.elapsed();
    if (!hist.image().save(parser.value(output))) {
        context.err() << text("%1: cannot be written.").arg(parser.value(output)) << Qt::endl;
        return 1;
    }
    std::size_t occupied = 0;
    for (std::uint32_t c : hist.counts) occupied += c > 0;
    if (parser.isSet(json)) {
        context.out() << QJsonDocument(QJsonObject{{"image", parser.value(output)},
                                                   {"attributes", QJsonArray{x->name(), y->name()}},
                                                   {"bins", QJsonArray{w, h}},
                                                   {"x", QJsonArray{hist.x.min, hist.x.max}},
                                                   {"y", QJsonArray{hist.y.min, hist.y.max}},
                                                   {"max_count", double(hist.maxCount)},
                                                   {"occupied_bins", double(occupied)},
                                                   {"voxels", double(volume->voxelCount())},
                                                   {"milliseconds", double(ms)}})
                             .toJson(QJsonDocument::Compact)
                      << Qt::endl;
        return 0;
    }
    context.out() << text("%1: %2 x %3 over [%4, %5] x [%6, %7], %8 of %9 bins occupied, %10 ms")
                         .arg(parser.value(output), x->name(), y->name())
                         .arg(hist.x.min)
                         .arg(hist.x.max)
                         .arg(hist.y.min)
                         .arg(hist.y.max)
                         .arg(occupied)
                         .arg(w * h)
                         .arg(ms)
                  << Qt::endl;
    return 0;
}

}  // namespace tfd::tf2d
