#include "LabelTfCliCommand.h"

#include "LabelMapTransferFunction.h"

#include "tfd/JobRunner.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <set>

namespace tfd::labels {

namespace {
// Output is English on purpose: scripts parse it, and it must not change with the locale.
QString text(const char* s) { return QString::fromUtf8(s); }
}  // namespace

int LabelTfCliCommand::run(const QStringList& arguments, CliContext& context) {
    QCommandLineParser parser;
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")}, text("The label-map TF to write (.json)."),
                                    QStringLiteral("file"));
    const QCommandLineOption hide(QStringLiteral("hide"), text("Label values to leave hidden, comma-separated."), QStringLiteral("V,V,..."));
    const QCommandLineOption opacity(QStringLiteral("opacity"), text("Every label's opacity, 0 to 1 (default 1)."), QStringLiteral("A"),
                                     QStringLiteral("1"));
    const QCommandLineOption json(QStringLiteral("json"), text("Print the labels as JSON."));
    parser.addOptions({output, hide, opacity, json});
    if (!parser.parse(QStringList{name()} + arguments)) {
        context.err() << parser.errorText() << Qt::endl;
        return 2;
    }
    if (parser.positionalArguments().size() != 1 || !parser.isSet(output)) {
        context.err() << text("usage: tfdesigner-cli %1").arg(synopsis()) << Qt::endl;
        return 2;
    }
    bool ok = false;
    const double alpha = parser.value(opacity).toDouble(&ok);
    if (!ok || alpha < 0.0 || alpha > 1.0) {
        context.err() << text("--opacity is 0 to 1.") << Qt::endl;
        return 2;
    }
    std::set<int> hidden;
    for (const QString& v : parser.value(hide).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const int value = v.trimmed().toInt(&ok);
        if (!ok) {
            context.err() << text("--hide takes label values, not \"%1\".").arg(v) << Qt::endl;
            return 2;
        }
        hidden.insert(value);
    }
    // The label file read onto its own grid: only its segments are wanted.
    const QString path = parser.positionalArguments().front();
    QString why;
    const auto grid = context.readVolume(path, &why);
    if (!grid) {
        context.err() << why << Qt::endl;
        return 1;
    }
    NullJobControl control;
    const auto labels = context.readLabelMap(path, *grid, control, &why);
    if (!labels) {
        context.err() << why << Qt::endl;
        return 1;
    }
    LabelMapTransferFunction tf = LabelMapTransferFunction::forSegments(segmentsOf(*labels));
    for (LabelStyle& s : tf.styles()) {
        s.opacity = alpha;
        s.visible = !hidden.count(s.value);
    }
    QSaveFile file(parser.value(output));
    if (!file.open(QIODevice::WriteOnly) || file.write(QJsonDocument(tf.toJson()).toJson()) < 0 || !file.commit()) {
        context.err() << text("%1: cannot be written (%2).").arg(parser.value(output), file.errorString()) << Qt::endl;
        return 1;
    }
    if (parser.isSet(json)) {
        context.out() << QJsonDocument(tf.toJson()).toJson(QJsonDocument::Compact) << Qt::endl;
    } else {
        context.out() << text("%1: %2 labels from %3").arg(parser.value(output)).arg(tf.styles().size()).arg(path) << Qt::endl;
        for (const LabelStyle& s : tf.styles())
            context.out() << text("  %1 %2 %3%4").arg(s.value).arg(s.colour.name(), s.name, s.visible ? QString() : text(" (hidden)")) << Qt::endl;
    }
    return 0;
}

}  // namespace tfd::labels
