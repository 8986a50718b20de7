#include "BoundaryCliCommand.h"

#include "BoundaryEmphasis.h"

#include "tfd/Document.h"
#include "tfd/TransferFunction1D.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace tfd::boundary {

namespace {

// Output is English on purpose: scripts parse it, and it must not change with the locale.
QString text(const char* s) { return QString::fromUtf8(s); }

QJsonArray numbers(const std::vector<double>& v) {
    QJsonArray out;
    for (double x : v) out.append(std::isfinite(x) ? QJsonValue(x) : QJsonValue());
    return out;
}

void printJson(const BoundaryAnalysis& a, QTextStream& out) {
    QJsonArray boundaries, materials;
    for (const auto& b : a.boundaries)
        boundaries.append(QJsonObject{{"centre", b.centre},
                                      {"lower", b.lower},
                                      {"upper", b.upper},
                                      {"width", b.width()},
                                      {"strength", b.strength},
                                      {"below", b.below},
                                      {"above", b.above},
                                      {"voxels", double(b.voxels)}});
    for (const auto& m : a.materials)
        materials.append(QJsonObject{{"value", m.value},
                                     {"prominence", m.prominence},
                                     {"fraction", m.fraction},
                                     {"spread", m.spread},
                                     {"implicit", m.implicit},
                                     {"minor", m.minor}});
    out << QJsonDocument(QJsonObject{{"sigma", a.sigma},
                                     {"sigma_mm", a.sigmaMm()},
                                     {"sigma_measured", a.sigmaMeasured},
                                     {"voxel_size_mm", a.voxelSize},
                                     {"kernel", a.kernel},
                                     {"values", numbers(a.binCentres)},
                                     {"g", numbers(a.g)},
                                     {"h", numbers(a.h)},
                                     {"p", numbers(a.p)},
                                     {"boundary_values", numbers(a.boundaryValues)},
                                     {"boundaries", boundaries},
                                     {"materials", materials}})
               .toJson(QJsonDocument::Compact)
        << Qt::endl;
}

void printText(const BoundaryAnalysis& a, QTextStream& out) {
    out << text("sigma: %1 voxels, %2 mm (measured with the filters: %3 voxels; voxel %4 mm)")
               .arg(a.sigma)
               .arg(a.sigmaMm())
               .arg(a.sigmaMeasured)
               .arg(a.voxelSize)
        << '\n'
        << text("g max: %1, h range: [%2, %3]").arg(a.gMax).arg(a.hMin).arg(a.hMax) << '\n'
        << text("materials:");
    for (const auto& m : a.materials) out << ' ' << m.value << (m.implicit ? "*" : m.minor ? "'" : "");
    out << '\n' << text("%1 boundaries (centre [interval] strength, materials below/above):").arg(a.boundaries.size()) << '\n';
    for (const auto& b : a.boundaries)
        out << text("  %1 [%2, %3] g %4, %5 / %6")
                   .arg(b.centre, 0, 'f', 1)
                   .arg(b.lower, 0, 'f', 1)
                   .arg(b.upper, 0, 'f', 1)
                   .arg(b.strength, 0, 'f', 2)
                   .arg(b.below)
                   .arg(b.above)
            << '\n';
    out << text("value\tcount\tg\th\tp") << '\n';
    for (std::size_t i = 0; i < a.binCentres.size(); ++i)
        out << a.binCentres[i] << '\t' << a.counts[i] << '\t' << a.g[i] << '\t' << a.h[i] << '\t'
            << (std::isfinite(a.p[i]) ? QString::number(a.p[i]) : QStringLiteral("-")) << '\n';
    out.flush();
}

}  // namespace

int BoundaryCliCommand::run(const QStringList& arguments, CliContext& context) {
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), text("Print JSON instead of text."));
    parser.addOption(json);
    parser.addPositionalArgument(QStringLiteral("path"), text("The volume (default: the built-in sample)."));
    if (!parser.parse(QStringList{name()} + arguments) || parser.positionalArguments().size() > 1) {
        context.err() << (parser.errorText().isEmpty() ? text("usage: tfdesigner-cli ") + synopsis() : parser.errorText()) << Qt::endl;
        return 2;
    }
    const auto volume = context.openVolume(parser.positionalArguments().value(0));
    if (!volume) return 1;
    // Over the range of the TF the volume opens with, as the panel analyses it.
    const ValueRange range = context.document().transferFunction1D() ? context.document().transferFunction1D()->range() : volume->primary().range();
    const auto progress = context.progress(text("boundary analysis"));
    const auto a = BoundaryAnalysis::obtain(&context.document().derived(), volume, range, BoundaryParameters{}, progress.get());
    if (parser.isSet(json))
        printJson(*a, context.out());
    else
        printText(*a, context.out());
    return 0;
}

}  // namespace tfd::boundary
