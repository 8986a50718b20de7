#include "GalleryPanel.h"

#include "tfd/ColourMaps.h"
#include "tfd/InteractionState.h"

#include "GalleryCommands.h"

#include "Genetic.h"
#include "tfd/Commands.h"
#include "tfd/JobRunner.h"

#include <QAction>
#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QLabel>
#include <QMenu>
#include <QPointer>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QStackedWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <limits>

namespace tfd::genetic {

namespace {
constexpr int kDefaultCount = 36;
const QString kSelf = QStringLiteral("org.tfdesigner.genetic");
// Level 2 brings the source system's editors forward: manual design and boundary emphasis; for a
// 2D tile (a buried design, a 2D child), the 2D designer.
const QStringList kLevelTwoPanels{QStringLiteral("org.tfdesigner.manual"), QStringLiteral("org.tfdesigner.boundary")};
const QStringList kLevelTwoPanels2D{QStringLiteral("org.tfdesigner.tf2d")};

// A value range for the user: the tissue its middle is for CT (Hounsfield units), the values else.
QString rangeName(const ValueRange& r, const Volume* volume) {
    const double mid = 0.5 * (r.min + r.max);
    if (volume && volume->modality.compare(QLatin1String("CT"), Qt::CaseInsensitive) == 0) {
        const QString name = mid < -900   ? GalleryPanel::tr("air")
                             : mid < -400 ? GalleryPanel::tr("lung")
                             : mid < -30  ? GalleryPanel::tr("fat")
                             : mid < 150  ? GalleryPanel::tr("soft tissue")
                             : mid < 400  ? GalleryPanel::tr("dense tissue")
                                          : GalleryPanel::tr("bone");
        return GalleryPanel::tr("%1 (%2 to %3 HU)").arg(name).arg(r.min, 0, 'f', 0).arg(r.max, 0, 'f', 0);
    }
    return GalleryPanel::tr("values %1 to %2").arg(r.min, 0, 'g', 4).arg(r.max, 0, 'g', 4);
}

// A buried design's tile (GalleryDesign.h): its label says so.
bool buried(const GalleryTile& t) { return t.label.endsWith(QLatin1String(" inside")); }

// The tile's caption: what it makes most visible, and how much of what it shows that is.
QString caption(const GalleryTile& t, const Volume* volume) {
    if (!t.shows) return {};
    return (buried(t) ? GalleryPanel::tr("inside: %1 · %2 %") : GalleryPanel::tr("%1 · %2 %"))
        .arg(rangeName(t.shows->range, volume))
        .arg(100.0 * t.shows->share, 0, 'f', 0);
}

QString describe(const GalleryTile& t, const Volume* volume) {
    QString text = t.label.isEmpty() || t.label == QLatin1String("-") ? GalleryPanel::tr("a child of the genetic operators")
                                                                      : GalleryPanel::tr("emphasises %1").arg(t.label);
    if (buried(t)) text += GalleryPanel::tr(", only where it lies inside (away from air: value x occlusion)");
    if (t.shows)
        text += GalleryPanel::tr("; most visible: %1 (%2 % of what it shows)")
                    .arg(rangeName(t.shows->range, volume))
                    .arg(100.0 * t.shows->share, 0, 'f', 0);
    if (t.hidden && t.shows && t.hidden->range != t.shows->range)
        text +=
            GalleryPanel::tr("; Reveal brings %1 forward (%2 % now)").arg(rangeName(t.hidden->range, volume)).arg(100.0 * t.hidden->share, 0, 'f', 1);
    if (t.count > 1) text += GalleryPanel::tr("; stands for %1 near-duplicates (More Like This shows variations)").arg(t.count);
    return text;
}
}  // namespace

GalleryPanel::GalleryPanel(PluginContext& context, QWidget* parent)
    : QWidget(parent),
      m_context(context),
      m_doc(context.document()),
      m_model(this),
      m_stack(new QStackedWidget(this)),
      m_grid(new ThumbnailGrid(this)),
      m_seed(new QSpinBox(this)),
      m_count(new QSpinBox(this)),
      m_palette(new QComboBox(this)),
      m_tileSize(new QComboBox(this)),
      m_view(new QComboBox(this)),
      m_evolve(new QPushButton(tr("Evolve"), this)),
      m_boundary(new QPushButton(tr("Boundary Emphasis"), this)),
      m_more(new QPushButton(tr("More Like This"), this)),
      m_save(new QPushButton(tr("Save Picks"), this)),
      m_fromActive(new QPushButton(tr("Evolve Active TF"), this)),
      m_status(new QLabel(this)),
      m_levelLabel(new QLabel(this)),
      m_backAction(new QAction(tr("Back to Gallery"), this)),
      m_keepAction(new QAction(tr("Keep as New Tile"), this)) {
    setObjectName(QStringLiteral("galleryPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* tools = new QGridLayout;
    m_boundary->setObjectName(QStringLiteral("boundaryEmphasisButton"));
    m_boundary->setToolTip(tr("Fill the gallery from the data's boundaries (Kindlmann-Durkin): one tile per look"));
    m_evolve->setObjectName(QStringLiteral("evolveButton"));
    m_evolve->setToolTip(tr("Keep the selected thumbnails as parents and fill the gallery with their children"));
    m_more->setObjectName(QStringLiteral("moreLikeThisButton"));
    m_more->setToolTip(tr("Fill the gallery with variations of the selected thumbnail"));
    m_save->setObjectName(QStringLiteral("savePicksButton"));
    m_save->setToolTip(tr("Add the selected thumbnails' TFs to the history tree"));
    tools->addWidget(m_boundary, 0, 0);
    tools->addWidget(m_evolve, 0, 1);
    tools->addWidget(m_more, 1, 0);
    tools->addWidget(m_save, 1, 1);
    m_fromActive->setObjectName(QStringLiteral("evolveActiveButton"));
    m_fromActive->setToolTip(tr("Make the TF in the main view (1D or 2D) the gallery's parent: a 2D TF's children fill the gallery"));
    tools->addWidget(m_fromActive, 2, 0, 1, 2);
    layout->addLayout(tools);

    auto* options = new QGridLayout;
    m_palette->setObjectName(QStringLiteral("paletteCombo"));
    for (const auto& [name, title] : palettes()) {
        const ColourMap* map = ColourMap::byId(name);
        m_palette->addItem(map ? QIcon(QPixmap::fromImage(colourMapStrip(*map, QSize(32, 12)))) : QIcon(), title, name);
    }
    m_palette->setToolTip(
        tr("Random: two colours per boundary, so colour jumps there (the thesis). Tissue: CT colours by "
           "Hounsfield unit, MR grey to white. A colour map: each material its map colour by value. From the next Boundary Emphasis on."));
    m_tileSize->setObjectName(QStringLiteral("thumbnailSizeCombo"));
    for (int side : {96, 128, 160, 192}) m_tileSize->addItem(tr("%1 px").arg(side), side);
    m_tileSize->setCurrentIndex(1);
    m_tileSize->setToolTip(tr("The thumbnails' size"));
    m_view->setObjectName(QStringLiteral("thumbnailViewCombo"));
    m_view->addItem(tr("As the 3D view"), -1);
    const std::pair<StandardView, QString> named[] = {{StandardView::Anterior, tr("Anterior")}, {StandardView::Posterior, tr("Posterior")},
                                                      {StandardView::Left, tr("Left")},         {StandardView::Right, tr("Right")},
                                                      {StandardView::Superior, tr("Superior")}, {StandardView::Inferior, tr("Inferior")}};
    for (const auto& [view, name] : named) m_view->addItem(name, int(view));
    m_view->setToolTip(tr("The direction the thumbnails look from"));
    m_seed->setObjectName(QStringLiteral("seedSpin"));
    m_seed->setRange(0, std::numeric_limits<int>::max());
    m_seed->setValue(2007);
    m_seed->setToolTip(tr("The random generator's seed: the same seed, data and picks give the same gallery"));
    m_count->setRange(4, 100);
    m_count->setValue(kDefaultCount);
    m_count->setToolTip(tr("Tiles in the gallery at most, from the next Boundary Emphasis or Evolve on"));
    options->addWidget(new QLabel(tr("Colours"), this), 0, 0);
    options->addWidget(m_palette, 0, 1);
    options->addWidget(new QLabel(tr("View"), this), 0, 2);
    options->addWidget(m_view, 0, 3);
    options->addWidget(new QLabel(tr("Tiles"), this), 1, 0);
    options->addWidget(m_count, 1, 1);
    options->addWidget(new QLabel(tr("Size"), this), 1, 2);
    options->addWidget(m_tileSize, 1, 3);
    options->addWidget(new QLabel(tr("Seed"), this), 2, 0);
    options->addWidget(m_seed, 2, 1);
    options->setColumnStretch(1, 1);
    options->setColumnStretch(3, 1);
    // Narrow docks: the combos show what fits and give the rest in their lists.
    for (QComboBox* c : {m_palette, m_tileSize, m_view}) {
        c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        c->setMinimumContentsLength(6);
    }
    for (QSpinBox* b : {m_count, m_seed}) b->setMinimumWidth(60);
    layout->addLayout(options);

    auto* scroll = new QScrollArea(this);
    scroll->setWidget(m_grid);
    scroll->setWidgetResizable(true);
    m_stack->addWidget(scroll);
    auto* level2 = new QWidget(this);
    auto* l2 = new QVBoxLayout(level2);
    m_levelLabel->setWordWrap(true);
    auto* back = new QPushButton(tr("Back to Gallery"), level2);
    back->setObjectName(QStringLiteral("backToGalleryButton"));
    auto* keep = new QPushButton(tr("Keep as New Tile"), level2);
    keep->setObjectName(QStringLiteral("keepAsNewTileButton"));
    connect(back, &QPushButton::clicked, m_backAction, &QAction::trigger);
    connect(keep, &QPushButton::clicked, m_keepAction, &QAction::trigger);
    l2->addWidget(m_levelLabel);
    l2->addWidget(back);
    l2->addWidget(keep);
    l2->addStretch();
    m_stack->addWidget(level2);
    layout->addWidget(m_stack, 1);
    m_status->setWordWrap(true);
    layout->addWidget(m_status);

    m_backAction->setObjectName(QStringLiteral("backToGalleryAction"));
    m_backAction->setToolTip(tr("Back to the gallery; its tiles are as they were"));
    m_keepAction->setObjectName(QStringLiteral("keepAsNewTileAction"));
    m_keepAction->setToolTip(tr("Back to the gallery, with the TF as you edited it added as a new tile"));
    connect(m_backAction, &QAction::triggered, this, [this] { backToGallery(false); });
    connect(m_keepAction, &QAction::triggered, this, [this] { backToGallery(true); });
    connect(m_boundary, &QPushButton::clicked, this, &GalleryPanel::generate);
    connect(m_evolve, &QPushButton::clicked, this, &GalleryPanel::evolve);
    connect(m_more, &QPushButton::clicked, this, [this] {
        if (m_grid->selection().size() == 1) moreLikeThis(*m_grid->selection().begin());
    });
    connect(m_save, &QPushButton::clicked, this, &GalleryPanel::savePicksToHistory);
    connect(m_fromActive, &QPushButton::clicked, this, &GalleryPanel::adoptCurrentTf);
    connect(m_grid, &ThumbnailGrid::selectionChanged, this, &GalleryPanel::refreshButtons);
    connect(m_grid, &ThumbnailGrid::activated, this, &GalleryPanel::openTile);
    connect(m_grid, &ThumbnailGrid::menuRequested, this, &GalleryPanel::showTileMenu);
    connect(m_tileSize, &QComboBox::currentIndexChanged, this, [this] {
        m_grid->setPreferredTileSize(std::min(m_tileSize->currentData().toInt(), 128));
        rerenderThumbnails();
    });
    connect(m_view, &QComboBox::currentIndexChanged, this, &GalleryPanel::rerenderThumbnails);
    connect(&m_model, &GalleryModel::tilesChanged, this, &GalleryPanel::showTiles);
    connect(&m_model, &GalleryModel::thumbnailChanged, this, [this](int i) { m_grid->setImage(i, m_model.tiles()[std::size_t(i)].thumbnail); });
    connect(&m_model, &GalleryModel::levelChanged, this, &GalleryPanel::applyLevel);
    connect(&m_doc, &Document::volumeChanged, this, [this] {
        // A new volume: the old gallery no longer means anything (the undo stack is cleared too).
        m_analysis.reset();
        m_assembly.reset();
        ++m_generation;
        m_model.setTiles({});
        // Level 1 starts filled, as in the source system: generate once the volume is in.
        QTimer::singleShot(0, this, &GalleryPanel::generate);
    });
    m_status->setText(tr("Press \"Boundary Emphasis\" to fill the gallery."));
    refreshButtons();
}

quint32 GalleryPanel::seed() const { return quint32(m_seed->value()); }
void GalleryPanel::setSeed(quint32 seed) { m_seed->setValue(int(std::min<quint32>(seed, quint32(std::numeric_limits<int>::max())))); }
void GalleryPanel::setCount(int count) { m_count->setValue(count); }
void GalleryPanel::setPalette(const QString& name) { m_palette->setCurrentIndex(std::max(0, m_palette->findData(name))); }
void GalleryPanel::setThumbnailSize(int side) {
    const int i = m_tileSize->findData(side);
    if (i >= 0) m_tileSize->setCurrentIndex(i);
}

std::vector<std::shared_ptr<const TransferFunction>> GalleryPanel::population() const {
    std::vector<std::shared_ptr<const TransferFunction>> out;
    for (const auto& t : m_model.tiles()) out.push_back(t.tf);
    return out;
}

std::vector<QImage> GalleryPanel::thumbnails() const {
    std::vector<QImage> out;
    for (const auto& t : m_model.tiles()) out.push_back(t.thumbnail);
    return out;
}

void GalleryPanel::refreshButtons() {
    const bool idle = !isBusy() && m_doc.volume() != nullptr && m_model.level() == 1;
    m_boundary->setEnabled(!m_analysing && !m_assembly && m_doc.volume() != nullptr && m_model.level() == 1);
    m_evolve->setEnabled(idle && !m_grid->selection().empty());
    m_more->setEnabled(idle && m_grid->selection().size() == 1);
    m_save->setEnabled(!m_grid->selection().empty());
    m_fromActive->setEnabled(idle);
}

TfGenerationParameters GalleryPanel::generation() const {
    TfGenerationParameters gen;
    boundary::setPalette(m_palette->currentData().toString(), gen);
    if (const auto& v = m_doc.volume()) gen.modality = v->modality;
    if (const auto* tf = m_doc.transferFunction1D()) gen.tableSize = tf->tableSize();
    return gen;
}

ThumbnailOptions GalleryPanel::thumbnailOptions(int side) const {
    ThumbnailOptions o;
    o.size = QSize(side, side);
    if (const int view = m_view->currentData().toInt(); view >= 0 && m_doc.volume()) {
        Camera c = m_doc.viewState().camera;
        c.setStandardView(StandardView(view), m_doc.volume()->direction());
        o.camera = c;
    }
    return o;
}

void GalleryPanel::withAnalysis(std::function<void(std::shared_ptr<const BoundaryAnalysis>)> next) {
    const auto volume = m_doc.volume();
    if (!volume) return;
    if (m_analysis) {
        next(m_analysis);
        return;
    }
    const TransferFunction1D* current = m_doc.transferFunction1D();
    BoundaryParameters params;
    params.field = m_doc.activeField();
    const ValueRange range = current && current->field() == params.field ? current->range() : volume->field(params.field).range();
    m_analysing = true;
    refreshButtons();
    m_status->setText(tr("Analysing boundaries..."));
    auto result = std::make_shared<std::shared_ptr<const BoundaryAnalysis>>();
    const int generation = m_generation;
    DerivedData* store = &m_doc.derived();
    m_context.jobs().submit(
        tr("Boundary emphasis"),
        [store, volume, range, params, result](JobControl& control) { *result = BoundaryAnalysis::obtain(store, volume, range, params, &control); },
        [self = QPointer<GalleryPanel>(this), result, generation, next = std::move(next)](const JobOutcome& outcome) {
            if (!self || generation != self->m_generation) return;
            self->m_analysing = false;
            if (outcome.status != JobOutcome::Status::Finished) {
                self->m_status->setText(outcome.status == JobOutcome::Status::Cancelled ? tr("Cancelled.") : outcome.error);
                self->refreshButtons();
                return;
            }
            self->m_analysis = *result;
            next(self->m_analysis);
        });
}

void GalleryPanel::generate() {
    if (!m_doc.volume() || m_analysing || m_assembly || m_model.level() != 1) return;
    m_rng.seed(seed());
    withAnalysis([this](const std::shared_ptr<const BoundaryAnalysis>& analysis) {
        genetic::SelectionRules rules;
        rules.count = m_count->value();
        // The assembly draws from a generator of its own, seeded from ours.
        auto assembly = std::make_shared<genetic::GalleryAssembly>(genetic::GalleryAssembly::fresh(
            analysis, generation(), rules, std::mt19937_64(m_rng()), m_context.renderer().thumbnailBackground().rgb()));
        // What lies inside (the brain under ch2's scalp) as tiles of its own.
        if (const auto& volume = m_doc.volume()) assembly->allowBuried(*volume, m_doc.activeField());
        run(std::move(assembly), {},
            tr("%n boundar(ies) found (sigma %1 mm); one tile per look. Pick parents and press Evolve, or open a tile.", nullptr,
               int(analysis->boundaries.size()))
                .arg(analysis->sigmaMm(), 0, 'f', 2));
    });
}

void GalleryPanel::evolve() {
    const auto& picks = m_grid->selection();
    if (picks.empty() || m_model.level() != 1 || isBusy()) return;
    std::vector<TransferFunction1D> parents;
    std::vector<QImage> parentImages;
    std::vector<genetic::Design> candidates;
    std::vector<const GalleryTile*> widgetParents;
    for (int i : picks) {
        const GalleryTile& t = m_model.tiles()[std::size_t(i)];
        if (const auto* one = dynamic_cast<const TransferFunction1D*>(t.tf.get())) {
            parents.push_back(*one);
            parentImages.push_back(t.thumbnail);
            candidates.push_back({*one, t.emphasis});
        } else {
            widgetParents.push_back(&t);
        }
    }
    if (!widgetParents.empty()) {
        if (!parents.empty()) {
            m_status->setText(tr("Pick parents of one kind: 1D tables and 2D widgets do not cross."));
            return;
        }
        return evolveWidgets(widgetParents, std::max(m_count->value(), int(widgetParents.size())),
                             tr("Evolved from %n 2D parent(s).", nullptr, int(widgetParents.size())));
    }
    const int p = int(parents.size()), count = std::max(m_count->value(), p);
    // Children: crossover and M1-M4 as ever; more of them than places, grouped by look, so the
    // new population aims at different looks too.
    auto children = genetic::evolve(parents, p + genetic::kCandidatesPerTile * std::max(1, count - p), {}, m_rng);
    for (std::size_t i = parents.size(); i < children.size(); ++i) candidates.push_back({std::move(children[i]), {}});
    genetic::SelectionRules rules;
    rules.count = count;
    rules.reserved = p;
    run(std::make_shared<genetic::GalleryAssembly>(std::move(candidates), 0, rules, m_context.renderer().thumbnailBackground().rgb()), parentImages,
        tr("Evolved from %n parent(s).", nullptr, p));
}

void GalleryPanel::moreLikeThis(int index) {
    if (index < 0 || index >= int(m_model.tiles().size()) || m_model.level() != 1 || isBusy()) return;
    const GalleryTile t = m_model.tiles()[std::size_t(index)];
    const auto* one = dynamic_cast<const TransferFunction1D*>(t.tf.get());
    if (!one) return evolveWidgets({&m_model.tiles()[std::size_t(index)]}, m_count->value(), tr("Variations of tile %1.").arg(index + 1));
    withAnalysis([this, t, one = *one, index](const std::shared_ptr<const BoundaryAnalysis>& analysis) {
        const genetic::Design design{one, t.emphasis};
        std::vector<genetic::Design> candidates{design};
        auto variations = genetic::variationsOf(design, *analysis, genetic::kCandidatesPerTile * std::max(1, m_count->value() - 1), generation(),
                                                m_rng);
        candidates.insert(candidates.end(), variations.begin(), variations.end());
        genetic::SelectionRules rules;
        rules.count = m_count->value();
        rules.reserved = 1;
        rules.threshold = genetic::kNearlyIdentical;  // variations of one look: only copies fold
        run(std::make_shared<genetic::GalleryAssembly>(std::move(candidates), 0, rules, m_context.renderer().thumbnailBackground().rgb()),
            {t.thumbnail}, tr("Variations of tile %1.").arg(index + 1));
    });
}

// The widget operators on 2D TFs (their documented JSON): the parents first, then their children,
// whose thumbnails the renderer draws as they come.
void GalleryPanel::evolveWidgets(const std::vector<const GalleryTile*>& parents, int count, const QString& message) {
    std::vector<QJsonObject> json;
    for (const GalleryTile* t : parents) json.push_back(t->tf->toJson());
    std::vector<GalleryTile> tiles;
    for (const GalleryTile* t : parents) tiles.push_back({-1, t->tf, {}, t->label, 1, t->thumbnail, t->shows, t->hidden});
    const std::vector<QJsonObject> children = genetic::evolveWidgets(json, std::max(count, int(parents.size())), m_rng);
    for (std::size_t i = parents.size(); i < children.size(); ++i) {
        QString error;
        if (auto tf = TransferFunction::fromJson(children[i], &error))
            tiles.push_back({-1, std::shared_ptr<const TransferFunction>(std::move(tf)), {}, tr("2D child"), 1, {}, std::nullopt, std::nullopt});
    }
    ++m_generation;
    m_model.setTiles(std::move(tiles));
    m_status->setText(message);
}

// Makes the active TF (of any kind the operators know) the gallery's one parent, for Evolve.
void GalleryPanel::adoptCurrentTf() {
    if (m_model.level() != 1 || isBusy()) return;
    const auto tf = m_doc.transferFunctionShared();
    const GalleryTile tile{-1, tf, {}, tr("current TF"), 1, {}, std::nullopt, std::nullopt};
    if (dynamic_cast<const TransferFunction1D*>(tf.get())) {
        std::vector<GalleryTile> tiles{tile};
        m_model.setTiles(std::move(tiles));
    } else {
        evolveWidgets({&tile}, m_count->value(), tr("Children of the active 2D TF."));
    }
    m_grid->setSelection({0});
}

void GalleryPanel::run(std::shared_ptr<genetic::GalleryAssembly> assembly, std::vector<QImage> reservedImages, QString message) {
    m_assembly = std::move(assembly);
    m_reservedImages = std::move(reservedImages);
    m_doneMessage = std::move(message);
    refreshButtons();
    advance(++m_generation);
}

void GalleryPanel::advance(int generation) {
    if (!m_assembly || generation != m_generation) return;
    auto done = [self = QPointer<GalleryPanel>(this), generation](auto&& apply) {
        return [self, generation, apply](std::vector<QImage> images) {
            if (!self || generation != self->m_generation || !self->m_assembly) return;
            apply(*self, std::move(images));
        };
    };
    const auto previews = m_assembly->previewRequests();
    if (!previews.empty()) {
        m_status->setText(tr("Looking at %n candidate(s)...", nullptr, int(previews.size())));
        std::vector<std::shared_ptr<const TransferFunction>> tfs = previews;
        // Each candidate's visibility, measured with its preview (the same rays; issue 26).
        ThumbnailOptions options = thumbnailOptions(genetic::kPreviewSize);
        auto visibility = std::make_shared<std::vector<VisibilityHistogram>>();
        options.visibility = visibility;
        m_context.renderer().renderThumbnails(std::move(tfs), options,
                                              done([generation, visibility](GalleryPanel& p, const std::vector<QImage>& images) {
                                                  p.m_assembly->setPreviews(images, *visibility);
                                                  if (p.m_assembly->previewRequests().empty())
                                                      // Parents keep the thumbnails they had.
                                                      for (int t = 0; t < int(p.m_assembly->tiles().size()); ++t) {
                                                          const int d = p.m_assembly->tiles()[std::size_t(t)].design;
                                                          if (d < int(p.m_reservedImages.size()) && !p.m_reservedImages[std::size_t(d)].isNull())
                                                              p.m_assembly->setThumbnail(t, p.m_reservedImages[std::size_t(d)]);
                                                      }
                                                  p.advance(generation);
                                              }));
        return;
    }
    const std::vector<int> pending = m_assembly->pendingTiles();
    if (pending.empty()) {
        if (m_assembly->settle())
            advance(generation);
        else
            finish();
        return;
    }
    m_status->setText(tr("Rendering %n thumbnail(s)...", nullptr, int(pending.size())));
    std::vector<std::shared_ptr<const TransferFunction>> tfs;
    for (int t : pending) tfs.push_back(m_assembly->design(t).drawn());
    m_context.renderer().renderThumbnails(std::move(tfs), thumbnailOptions(m_tileSize->currentData().toInt()),
                                          done([pending, generation](GalleryPanel& p, std::vector<QImage> images) {
                                              for (std::size_t i = 0; i < pending.size() && i < images.size(); ++i)
                                                  p.m_assembly->setThumbnail(pending[i], images[i]);
                                              if (p.m_assembly->settle())
                                                  p.advance(generation);
                                              else
                                                  p.finish();
                                          }));
}

void GalleryPanel::finish() {
    const auto assembly = std::move(m_assembly);
    m_assembly.reset();
    std::vector<GalleryTile> tiles;
    for (int t = 0; t < int(assembly->tiles().size()); ++t) {
        const genetic::Design& d = assembly->design(t);
        GalleryTile tile{-1,
                         d.drawn(),
                         d.emphasis,
                         d.label(),
                         int(assembly->tiles()[std::size_t(t)].members.size()),
                         assembly->thumbnails()[std::size_t(t)],
                         std::nullopt,
                         std::nullopt};
        if (!tile.tf) continue;  // a buried design whose 2D kind went away meanwhile
        if (const genetic::Revealed* seen = assembly->revealed(t)) {
            tile.shows = seen->most();
            // "Reveal" is the 1D "Make visible"; a buried tile has already left out what hid it.
            if (!d.buried()) tile.hidden = seen->least();
        }
        tiles.push_back(std::move(tile));
    }
    m_model.setTiles(std::move(tiles));
    m_status->setText(m_doneMessage);
    refreshButtons();
    emit thumbnailsReady();
}

void GalleryPanel::showTiles() {
    const auto& tiles = m_model.tiles();
    m_grid->setCount(int(tiles.size()));
    for (int i = 0; i < int(tiles.size()); ++i) {
        const auto& t = tiles[std::size_t(i)];
        m_grid->setImage(i, t.thumbnail);
        m_grid->setDetails(i, t.count, tr("Tile %1: %2").arg(i + 1).arg(describe(t, m_doc.volume().get())), caption(t, m_doc.volume().get()));
    }
    renderMissingThumbnails();
    refreshButtons();
    emit populationChanged();
}

void GalleryPanel::renderMissingThumbnails() {
    const int side = m_tileSize->currentData().toInt();
    for (const auto& t : m_model.tiles()) {
        if (!t.thumbnail.isNull()) continue;
        ++m_pendingThumbnails;
        const int id = t.id, generation = m_generation;
        m_context.renderer().renderThumbnails({t.tf}, thumbnailOptions(side),
                                              [self = QPointer<GalleryPanel>(this), id, generation](std::vector<QImage> images) {
                                                  if (!self) return;
                                                  if (generation == self->m_generation && !images.empty())
                                                      self->m_model.setThumbnail(self->m_model.indexOf(id), images.front());
                                                  if (--self->m_pendingThumbnails == 0) {
                                                      self->refreshButtons();
                                                      emit self->thumbnailsReady();
                                                  }
                                              });
    }
}

void GalleryPanel::rerenderThumbnails() {
    if (m_model.tiles().empty() || m_assembly) return;
    ++m_generation;
    // Same tiles, new pictures: the ids (commands refer to them) stay.
    for (int i = 0; i < int(m_model.tiles().size()); ++i) m_model.setThumbnail(i, QImage());
    renderMissingThumbnails();
}

void GalleryPanel::showTileMenu(int index, const QPoint& globalPos) {
    QMenu menu(this);
    menu.addAction(tr("Open (Level 2)"), this, [this, index] { openTile(index); });
    menu.addAction(tr("More Like This"), this, [this, index] { moreLikeThis(index); })->setEnabled(!isBusy() && m_model.level() == 1);
    menu.addAction(tr("Save to History"), this, [this, index] {
        const GalleryTile& t = m_model.tiles()[std::size_t(index)];
        m_doc.saveToHistory(t.tf, t.thumbnail, tr("Gallery TF %1 (%2)").arg(index + 1).arg(t.label));
    });
    const GalleryTile& tile = m_model.tiles()[std::size_t(index)];
    QAction* reveal = menu.addAction(tr("Reveal"), this, [this, index] { revealTile(index); });
    reveal->setEnabled(tile.hidden.has_value() && !isBusy());
    reveal->setToolTip(tile.hidden ? tr("Open the tile and make %1 visible").arg(rangeName(tile.hidden->range, m_doc.volume().get())) : QString());
    menu.exec(globalPos);
}

void GalleryPanel::revealTile(int index) {
    if (index < 0 || index >= int(m_model.tiles().size())) return;
    const GalleryTile t = m_model.tiles()[std::size_t(index)];
    if (!t.hidden) return;
    // The tile's TF in the large view, then the Visibility designer's "Make visible" on the range it
    // shows least: its own undo step and snapshot when the search lands.
    openTile(index);
    m_context.interaction().requestMakeVisible(t.hidden->range);
}

void GalleryPanel::openTile(int index) {
    if (index < 0 || index >= int(m_model.tiles().size())) return;
    const GalleryTile t = m_model.tiles()[std::size_t(index)];
    const QString name = tr("Open gallery TF %1").arg(index + 1);
    UndoMacroGuard guard(m_doc.undoStack(), name);
    m_doc.undoStack()->push(new GalleryLevelCommand(&m_model, t.id, name));
    m_doc.editTransferFunction(t.tf->clone(), name);
    // The history tree keeps what was opened, with its thumbnail.
    m_doc.saveToHistory(t.tf, t.thumbnail, tr("Gallery TF %1 (%2)").arg(index + 1).arg(t.label));
}

void GalleryPanel::backToGallery(bool keepAsNewTile) {
    if (m_model.level() != 2) return;
    const int index = m_model.indexOf(m_model.editing());
    const GalleryTile* opened = m_model.tile(m_model.editing());
    const std::shared_ptr<const TransferFunction> current = m_doc.transferFunctionShared();
    UndoMacroGuard guard(m_doc.undoStack(), keepAsNewTile ? tr("Back to the gallery with a new tile") : tr("Back to the gallery"));
    if (opened && current && !current->equals(*opened->tf))
        m_doc.saveToHistory(m_context.renderer().snapshot(QSize(192, 144)), tr("Gallery TF %1, refined").arg(index + 1));
    if (keepAsNewTile && current && opened) {
        GalleryTile tile{-1, current, opened->emphasis, opened->label + QStringLiteral("'"), 1, {}, std::nullopt, std::nullopt};
        m_doc.undoStack()->push(new AddGalleryTileCommand(&m_model, index + 1, std::move(tile), tr("Add the edited TF to the gallery")));
    }
    m_doc.undoStack()->push(new GalleryLevelCommand(&m_model, -1, tr("Back to the gallery")));
}

void GalleryPanel::applyLevel() {
    const bool two = m_model.level() == 2;
    m_stack->setCurrentIndex(two ? 1 : 0);
    WorkspaceServices& workspace = m_context.workspace();
    if (two) {
        const int index = m_model.indexOf(m_model.editing());
        const GalleryTile* opened = m_model.tile(m_model.editing());
        const bool oneD = !opened || dynamic_cast<const TransferFunction1D*>(opened->tf.get());
        const QString text = (oneD ? tr("Level 2: gallery TF %1 is in the main view. Refine it with the manual editor and boundary emphasis; "
                                        "the other tiles are not affected.")
                                   : tr("Level 2: gallery TF %1 (2D) is in the main view. Refine it with the 2D designer; "
                                        "the other tiles are not affected."))
                                 .arg(index + 1);
        m_levelLabel->setText(text);
        workspace.focusPanels(oneD ? kLevelTwoPanels : kLevelTwoPanels2D, {kSelf});
        workspace.showBanner(text, {m_backAction, m_keepAction});
    } else {
        workspace.showBanner({}, {});
        workspace.restoreLayout();
    }
    refreshButtons();
}

void GalleryPanel::savePicksToHistory() {
    std::vector<int> picks(m_grid->selection().begin(), m_grid->selection().end());
    if (picks.empty()) return;
    UndoMacroGuard guard(m_doc.undoStack(), tr("Save gallery picks to history"));
    for (int i : picks) {
        const GalleryTile& t = m_model.tiles()[std::size_t(i)];
        m_doc.saveToHistory(t.tf, t.thumbnail, tr("Gallery TF %1 (%2)").arg(i + 1).arg(t.label));
    }
}

QJsonObject GalleryPanel::saveState() const {
    QJsonArray tiles;
    for (const auto& t : m_model.tiles()) {
        QJsonArray emphasis;
        for (const Emphasis& e : t.emphasis)
            emphasis.append(QJsonObject{{"kind", e.kind == Emphasis::Kind::Boundary ? "boundary" : "material"},
                                        {"index", e.index},
                                        {"part", int(e.part)},
                                        {"opacity", QJsonArray{e.minOpacity, e.maxOpacity}}});
        tiles.append(QJsonObject{{"tf", t.tf->toJson()}, {"label", t.label}, {"count", t.count}, {"emphasis", emphasis}});
    }
    QJsonArray selected;
    for (int i : m_grid->selection()) selected.append(i);
    return {{"seed", int(seed())},
            {"count", m_count->value()},
            {"palette", m_palette->currentData().toString()},
            {"thumbnailSize", m_tileSize->currentData().toInt()},
            {"view", m_view->currentData().toInt()},
            {"tiles", tiles},
            {"selected", selected}};
}

void GalleryPanel::restoreState(const QJsonObject& state) {
    setSeed(quint32(state.value("seed").toInt(int(seed()))));
    m_count->setValue(state.value("count").toInt(m_count->value()));
    // By name; sessions written before colour maps kept the palette as 0 (random) or 1 (tissue).
    const QJsonValue palette = state.value("palette");
    setPalette(palette.isString() ? palette.toString() : palette.toInt() == 1 ? QStringLiteral("tissue") : QStringLiteral("random"));
    setThumbnailSize(state.value("thumbnailSize").toInt(128));
    m_view->setCurrentIndex(std::max(0, m_view->findData(state.value("view").toInt(-1))));
    std::vector<GalleryTile> tiles;
    auto read = [&](const QJsonObject& tfJson, GalleryTile tile) {
        QString error;
        if (auto tf = TransferFunction::fromJson(tfJson, &error)) {
            tile.tf = std::shared_ptr<const TransferFunction>(std::move(tf));
            tiles.push_back(std::move(tile));
        }
    };
    for (const auto& v : state.value("tiles").toArray()) {
        const QJsonObject o = v.toObject();
        GalleryTile tile;
        tile.label = o.value("label").toString();
        tile.count = std::max(1, o.value("count").toInt(1));
        for (const auto& e : o.value("emphasis").toArray()) {
            const QJsonObject eo = e.toObject();
            Emphasis em;
            em.kind = eo.value("kind").toString() == QLatin1String("material") ? Emphasis::Kind::Material : Emphasis::Kind::Boundary;
            em.index = eo.value("index").toInt();
            em.part = Emphasis::Part(std::clamp(eo.value("part").toInt(), 0, 2));
            em.minOpacity = float(eo.value("opacity").toArray().at(0).toDouble(0.2));
            em.maxOpacity = float(eo.value("opacity").toArray().at(1).toDouble(0.9));
            tile.emphasis.push_back(em);
        }
        read(o.value("tf").toObject(), std::move(tile));
    }
    // Sessions from before tiles: a list of TFs.
    for (const auto& v : state.value("population").toArray()) read(v.toObject(), GalleryTile());
    if (tiles.empty()) return;
    ++m_generation;
    m_assembly.reset();
    m_model.setTiles(std::move(tiles));
    std::set<int> selected;
    for (const auto& v : state.value("selected").toArray())
        if (v.toInt() >= 0 && v.toInt() < int(m_model.tiles().size())) selected.insert(v.toInt());
    m_grid->setSelection(selected);
}

}  // namespace tfd::genetic
