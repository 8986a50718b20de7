#include "GalleryCliCommand.h"

#include "BoundaryEmphasis.h"
#include "GalleryDesign.h"

#include "tfd/Document.h"
#include "tfd/TransferFunction1D.h"

#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>

#include <cmath>
#include <optional>
#include <random>

namespace tfd::genetic {

namespace {

QString text(const char* s) { return QString::fromUtf8(s); }

struct GalleryArguments {
    QString source;
    quint64 seed = 2007;
    int count = 36;
    int tileSize = 128;
    QString palette = QStringLiteral("random");
    std::optional<Camera> camera;
    QString output;
    QString tfDir;  // each tile's TF written there, when set
    bool json = false;
    bool visibility = true;  // group by what each candidate makes visible (--no-visibility: by look only)
};

std::optional<GalleryArguments> parseArguments(const QStringList& arguments, const QString& usage, QTextStream& err) {
    QCommandLineParser parser;
    const QCommandLineOption seed(QStringLiteral("seed"), text("Random seed."), QStringLiteral("S"), QStringLiteral("2007"));
    const QCommandLineOption count(QStringLiteral("count"), text("Number of candidate thumbnails."), QStringLiteral("N"), QStringLiteral("36"));
    const QCommandLineOption palette(QStringLiteral("palette"), text("random, tissue or a colour map (viridis, inferno, cool-to-warm, ...)."),
                                     QStringLiteral("name"), QStringLiteral("random"));
    const QCommandLineOption size(QStringLiteral("size"), text("Tile size in pixels."), QStringLiteral("N"));
    const QCommandLineOption azimuth(QStringLiteral("azimuth"), text("Camera azimuth, degrees."), QStringLiteral("A"), QStringLiteral("30"));
    const QCommandLineOption elevation(QStringLiteral("elevation"), text("Camera elevation, degrees."), QStringLiteral("E"), QStringLiteral("20"));
    const QCommandLineOption json(QStringLiteral("json"), text("Print JSON."));
    const QCommandLineOption noVisibility(QStringLiteral("no-visibility"), text("Group candidates by look only."));
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")}, text("The sheet (PNG)."), QStringLiteral("file"));
    const QCommandLineOption tfDir(QStringLiteral("tf-dir"), text("Write each tile's TF there as tile-NN.json."), QStringLiteral("DIR"));
    parser.addOptions({seed, count, palette, size, azimuth, elevation, json, noVisibility, output, tfDir});
    auto fail = [&](const QString& why) -> std::optional<GalleryArguments> {
        err << why << Qt::endl;
        return std::nullopt;
    };
    if (!parser.parse(QStringList{QStringLiteral("gallery")} + arguments)) return fail(parser.errorText());
    if (parser.positionalArguments().size() > 1) return fail(text("usage: tfdesigner-cli ") + usage);
    GalleryArguments g;
    g.source = parser.positionalArguments().value(0);
    bool ok = false;
    g.count = parser.value(count).toInt(&ok);
    if (!ok || g.count < 1 || g.count > 400) return fail(text("--count must be a whole number from 1 to 400."));
    g.seed = parser.value(seed).toULongLong();
    g.output = parser.value(output);
    if (g.output.isEmpty()) return fail(text("gallery needs -o sheet.png"));
    g.json = parser.isSet(json);
    g.tfDir = parser.value(tfDir);
    g.visibility = !parser.isSet(noVisibility);
    g.palette = parser.value(palette);
    if (TfGenerationParameters probe; !setPalette(g.palette, probe)) {
        QStringList names;
        for (const auto& p : palettes()) names << p.first;
        return fail(text("--palette is one of: %1.").arg(names.join(QStringLiteral(", "))));
    }
    if (parser.isSet(size)) {
        g.tileSize = parser.value(size).section(QLatin1Char('x'), 0, 0).toInt(&ok);
        if (!ok || g.tileSize < 32 || g.tileSize > 1024) return fail(text("--size is the tile size in pixels, 32 to 1024."));
    }
    if (parser.isSet(azimuth) || parser.isSet(elevation)) {
        Camera c;
        c.azimuth = parser.value(azimuth).toFloat();
        c.elevation = parser.value(elevation).toFloat();
        g.camera = c;
    }
    return g;
}

// The sheet: tiles in a square-ish grid, each captioned with what it emphasises and how many
// near-duplicates it folds.
QImage drawSheet(const genetic::GalleryAssembly& gallery, int tile, QJsonArray& tileList, std::vector<genetic::LookSignature>& looks,
                 QRgb background) {
    const int tiles = int(gallery.thumbnails().size());
    const int columns = std::max(1, int(std::ceil(std::sqrt(double(std::max(1, tiles)))))), rows = (tiles + columns - 1) / columns;
    constexpr int kGap = 4, kCaption = 14;
    QImage sheet(columns * (tile + kGap) + kGap, std::max(1, rows) * (tile + kGap + kCaption) + kGap, QImage::Format_RGB32);
    sheet.fill(QColor(12, 12, 14));
    QPainter painter(&sheet);
    QFont font = painter.font();
    font.setPixelSize(10);
    painter.setFont(font);
    for (int i = 0; i < tiles; ++i) {
        const auto& t = gallery.tiles()[std::size_t(i)];
        const auto& design = gallery.design(i);
        const int x = kGap + (i % columns) * (tile + kGap), y = kGap + (i / columns) * (tile + kGap + kCaption);
        painter.drawImage(x, y, gallery.thumbnails()[std::size_t(i)]);
        QString caption = design.label();
        if (t.members.size() > 1) caption += text("  x%1").arg(t.members.size());
        const genetic::Revealed* seen = gallery.revealed(i);
        const auto shows = seen ? seen->most() : std::nullopt;
        const auto hidden = seen ? seen->least() : std::nullopt;
        if (shows) caption += text("  %1-%2").arg(shows->range.min, 0, 'f', 0).arg(shows->range.max, 0, 'f', 0);
        painter.setPen(QColor(200, 200, 210));
        painter.drawText(QRect(x, y + tile, tile, kCaption), Qt::AlignCenter, caption);
        looks.push_back(genetic::LookSignature::of(gallery.thumbnails()[std::size_t(i)], background));
        QJsonArray bs, mats;
        for (const auto& e : design.emphasis) (e.kind == Emphasis::Kind::Boundary ? bs : mats).append(e.index);
        auto rangeJson = [](const std::optional<VisibleRange>& r) {
            return r ? QJsonValue(QJsonObject{{"min", r->range.min}, {"max", r->range.max}, {"share", r->share}}) : QJsonValue();
        };
        tileList.append(QJsonObject{{"label", design.label()},
                                    {"boundaries", bs},
                                    {"materials", mats},
                                    {"buriedFrom", double(design.buriedFrom)},
                                    {"count", int(t.members.size())},
                                    {"visible", looks.back().visibleFraction},
                                    {"speckle", looks.back().speckleFraction},
                                    {"mostVisible", rangeJson(shows)},
                                    {"leastVisible", rangeJson(hidden)}});
    }
    return sheet;
}

// How many different most visible ranges the tiles show (sameTarget groups them).
int distinctTargets(const genetic::GalleryAssembly& gallery) {
    std::vector<const genetic::Revealed*> targets;
    for (int i = 0; i < int(gallery.tiles().size()); ++i) {
        const genetic::Revealed* r = gallery.revealed(i);
        if (!r || !r->most()) continue;
        if (std::none_of(targets.begin(), targets.end(), [&](const genetic::Revealed* t) { return genetic::sameTarget(t, r); })) targets.push_back(r);
    }
    return int(targets.size());
}

}  // namespace

int GalleryCliCommand::run(const QStringList& arguments, CliContext& context) {
    const auto g = parseArguments(arguments, synopsis(), context.err());
    if (!g) return 2;
    const auto volume = context.openVolume(g->source);
    if (!volume) return 1;
    Document& doc = context.document();
    const TransferFunction1D base = doc.transferFunction1D() ? *doc.transferFunction1D()
                                                             : TransferFunction1D::defaultFor(volume->primary(), volume->modality);
    QElapsedTimer analysisTimer;
    analysisTimer.start();
    const auto analysis = BoundaryAnalysis::obtain(&doc.derived(), volume, base.range(), BoundaryParameters{});
    const qint64 analysisMs = analysisTimer.elapsed();
    std::mt19937_64 rng(g->seed);
    TfGenerationParameters gen;
    setPalette(g->palette, gen);
    gen.modality = volume->modality;
    gen.tableSize = base.tableSize();
    ThumbnailOptions options;
    options.camera = g->camera.value_or(Camera::home(volume->direction()));
    const QRgb background = context.thumbnailBackground().rgb();
    auto render = [&](const std::vector<std::shared_ptr<const TransferFunction>>& shared, QSize size, std::vector<VisibilityHistogram>* visibility) {
        ThumbnailOptions o = options;
        o.size = size;
        if (visibility) o.visibility = std::make_shared<std::vector<VisibilityHistogram>>();
        std::vector<QImage> images = context.renderThumbnails(shared, o);
        if (visibility) *visibility = std::move(*o.visibility);
        return images;
    };
    QElapsedTimer timer;
    timer.start();
    genetic::SelectionRules rules;
    rules.count = g->count;
    // Each candidate's visibility measured with its preview (same rays).
    auto assembly = genetic::GalleryAssembly::fresh(analysis, gen, rules, rng, background);
    // Buried designs need what each candidate makes visible: with visibility only.
    if (g->visibility) assembly.allowBuried(*volume, base.field());
    const auto built = genetic::buildGallery(std::move(assembly), QSize(g->tileSize, g->tileSize), render, g->visibility);
    const qint64 ms = timer.elapsed();
    QJsonArray tileList;
    std::vector<genetic::LookSignature> looks;
    const QImage sheet = drawSheet(built, g->tileSize, tileList, looks, background);
    if (!sheet.save(g->output)) {
        context.err() << text("%1: cannot be written.").arg(g->output) << Qt::endl;
        return 1;
    }
    if (!g->tfDir.isEmpty()) {
        // Each tile's TF as a native file: what the app opens from the tile, for `render --tf`.
        if (!QDir().mkpath(g->tfDir)) {
            context.err() << text("%1: the folder cannot be made.").arg(g->tfDir) << Qt::endl;
            return 1;
        }
        for (int i = 0; i < int(built.tiles().size()); ++i) {
            const QString path = QDir(g->tfDir).filePath(QStringLiteral("tile-%1.json").arg(i + 1, 2, 10, QLatin1Char('0')));
            const auto drawn = built.design(i).drawn();
            QFile file(path);
            if (!drawn || !file.open(QIODevice::WriteOnly) || file.write(QJsonDocument(drawn->toJson()).toJson()) < 0) {
                context.err() << text("%1: cannot be written.").arg(path) << Qt::endl;
                return 1;
            }
            QJsonObject entry = tileList[i].toObject();
            entry["file"] = path;
            tileList[i] = entry;
        }
    }
    const int distinct = genetic::distinctLooks(looks);
    const int tiles = int(built.thumbnails().size());
    if (g->json) {
        context.out() << QJsonDocument(QJsonObject{{"sheet", g->output},
                                                   {"seed", double(g->seed)},
                                                   {"tiles", tileList},
                                                   {"candidates", int(built.candidates().size())},
                                                   {"distinct_looks", distinct},
                                                   {"distinct_targets", distinctTargets(built)},
                                                   {"boundaries", int(analysis->boundaries.size())},
                                                   {"sigma", analysis->sigma},
                                                   {"milliseconds", double(ms)},
                                                   {"analysis_milliseconds", double(analysisMs)}})
                             .toJson(QJsonDocument::Compact)
                      << Qt::endl;
        return 0;
    }
    context.out() << text("%1: %2 tiles (%3 distinct looks) from %4 candidates over %5 boundaries, seed %6, sigma %7 voxels, %8 ms")
                         .arg(g->output)
                         .arg(tiles)
                         .arg(distinct)
                         .arg(built.candidates().size())
                         .arg(analysis->boundaries.size())
                         .arg(g->seed)
                         .arg(analysis->sigma, 0, 'f', 2)
                         .arg(ms)
                  << Qt::endl;
    return 0;
}

}  // namespace tfd::genetic
