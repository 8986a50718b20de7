#include "Tf2dCliCommand.h"

#include "Histogram2D.h"

#include "tfd/Document.h"

#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace tfd::tf2d {

namespace {
QString text(const char* s) { return QString::fromUtf8(s); }
}  // namespace

int Tf2dCliCommand::run(const QStringList& arguments, CliContext& context) {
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
