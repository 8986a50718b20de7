#include "GalleryPanel.h"

#include "tfd/Commands.h"
#include "tfd/JobRunner.h"

#include <QHBoxLayout>
#include <QJsonArray>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QStackedWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace tfd::plugins {

namespace {
constexpr int kThumbnailSize = 128;
constexpr int kDefaultCount = 36;
int columnsFor(int count) { return std::max(1, int(std::ceil(std::sqrt(double(count))))); }
}  // namespace

GalleryPanel::GalleryPanel(PluginContext& context, QWidget* parent)
    : QWidget(parent), m_context(context), m_doc(context.document()), m_stack(new QStackedWidget(this)),
      m_grid(new ThumbnailGrid(this)), m_seed(new QSpinBox(this)), m_count(new QSpinBox(this)),
      m_evolve(new QPushButton(tr("Evolve"), this)), m_boundary(new QPushButton(tr("Boundary Emphasis"), this)),
      m_save(new QPushButton(tr("Save Picks to History"), this)), m_status(new QLabel(this)), m_levelLabel(new QLabel(this)) {
    setObjectName(QStringLiteral("galleryPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* tools = new QHBoxLayout;
    m_boundary->setObjectName(QStringLiteral("boundaryEmphasisButton"));
    m_boundary->setToolTip(tr("Generate the gallery from the data's boundaries (Kindlmann-Durkin)"));
    m_evolve->setObjectName(QStringLiteral("evolveButton"));
    m_evolve->setToolTip(tr("Keep the selected thumbnails as parents and fill the gallery with their children"));
    m_save->setToolTip(tr("Add the selected thumbnails' TFs to the history tree"));
    m_seed->setObjectName(QStringLiteral("seedSpin"));
    m_seed->setRange(0, std::numeric_limits<int>::max());
    m_seed->setValue(2007);
    m_seed->setPrefix(tr("seed "));
    m_seed->setToolTip(tr("The random generator's seed: the same seed, data and picks give the same gallery"));
    m_count->setRange(4, 100);
    m_count->setValue(kDefaultCount);
    m_count->setPrefix(tr("size "));
    m_count->setToolTip(tr("Thumbnails in the gallery, from the next Boundary Emphasis or Evolve on"));
    tools->addWidget(m_boundary);
    tools->addWidget(m_evolve);
    tools->addWidget(m_save);
    tools->addStretch();
    tools->addWidget(m_count);
    tools->addWidget(m_seed);
    layout->addLayout(tools);

    auto* scroll = new QScrollArea(this);
    scroll->setWidget(m_grid);
    scroll->setWidgetResizable(true);
    m_stack->addWidget(scroll);
    auto* level2 = new QWidget(this);
    auto* l2 = new QVBoxLayout(level2);
    m_levelLabel->setWordWrap(true);
    auto* back = new QPushButton(tr("Back to Gallery"), level2);
    back->setObjectName(QStringLiteral("backToGalleryButton"));
    connect(back, &QPushButton::clicked, this, &GalleryPanel::backToGallery);
    l2->addWidget(m_levelLabel);
    l2->addWidget(back);
    l2->addStretch();
    m_stack->addWidget(level2);
    layout->addWidget(m_stack, 1);
    layout->addWidget(m_status);

    connect(m_boundary, &QPushButton::clicked, this, &GalleryPanel::generate);
    connect(m_evolve, &QPushButton::clicked, this, &GalleryPanel::evolve);
    connect(m_save, &QPushButton::clicked, this, &GalleryPanel::savePicksToHistory);
    connect(m_grid, &ThumbnailGrid::selectionChanged, this, &GalleryPanel::refreshButtons);
    connect(m_grid, &ThumbnailGrid::activated, this, &GalleryPanel::openTile);
    connect(&m_doc, &Document::volumeChanged, this, [this] {
        // A new volume: the old gallery no longer means anything.
        m_analysis.reset();
        m_population.clear();
        m_level = 1;
        m_editing = -1;
        m_stack->setCurrentIndex(0);
        ++m_generation;
        m_grid->setCount(0, 1);
        refreshButtons();
        // Level 1 starts filled, as in the source system: generate once the volume is in.
        QTimer::singleShot(0, this, &GalleryPanel::generate);
    });
    m_status->setText(tr("Press \"Boundary Emphasis\" to fill the gallery."));
    refreshButtons();
}

quint32 GalleryPanel::seed() const { return quint32(m_seed->value()); }
void GalleryPanel::setSeed(quint32 seed) { m_seed->setValue(int(std::min<quint32>(seed, quint32(std::numeric_limits<int>::max())))); }
void GalleryPanel::setCount(int count) { m_count->setValue(count); }

void GalleryPanel::refreshButtons() {
    const bool idle = !m_analysing;
    m_boundary->setEnabled(idle && m_doc.volume() != nullptr && m_level == 1);
    m_evolve->setEnabled(idle && m_level == 1 && !m_grid->selection().empty());
    m_save->setEnabled(!m_grid->selection().empty() || m_level == 2);
}

void GalleryPanel::generate() {
    const auto volume = m_doc.volume();
    const TransferFunction1D* current = m_doc.transferFunction1D();
    if (!volume || m_analysing) return;
    m_rng.seed(seed());
    const ValueRange range = current ? current->range() : volume->primary().range();
    m_analysing = true;
    refreshButtons();
    m_status->setText(tr("Analysing boundaries..."));
    const int count = m_count->value();
    auto population = std::make_shared<std::vector<TransferFunction1D>>();
    auto analysis = std::make_shared<std::shared_ptr<const BoundaryAnalysis>>();
    const int tableSize = current ? current->tableSize() : TransferFunction1D::kDefaultTableSize;
    // The generator runs on the job thread but only after the analysis, in one sequence, so the
    // result depends on the seed alone.
    auto rng = std::make_shared<std::mt19937_64>(m_rng);
    m_context.jobs().submit(
        tr("Boundary emphasis"),
        [volume, range, count, tableSize, population, analysis, rng](JobControl& control) {
            BoundaryParameters params;
            params.valueBins = std::min(tableSize, 512);
            *analysis = BoundaryAnalysis::cached(volume, range, params, &control);
            TfGenerationParameters gen;
            gen.tableSize = tableSize;
            for (int i = 0; i < count; ++i) population->push_back(generateBoundaryTf(**analysis, gen, *rng));
        },
        [self = QPointer<GalleryPanel>(this), population, analysis, rng](const JobOutcome& outcome) {
            if (!self) return;
            self->m_analysing = false;
            if (outcome.status != JobOutcome::Status::Finished) {
                self->m_status->setText(outcome.status == JobOutcome::Status::Cancelled ? tr("Cancelled.") : outcome.error);
                self->refreshButtons();
                return;
            }
            self->m_rng = *rng;
            self->m_analysis = *analysis;
            self->setPopulation(std::move(*population), {});
            self->m_status->setText(tr("%n boundary value(s) found; sigma %1 voxels. Pick parents and press Evolve.", nullptr,
                                       int(self->m_analysis->boundaryValues.size()))
                                        .arg(self->m_analysis->sigma, 0, 'f', 2));
        });
}

void GalleryPanel::evolve() {
    const auto& picks = m_grid->selection();
    if (picks.empty() || m_level != 1) return;
    std::vector<TransferFunction1D> parents;
    std::vector<QImage> parentImages;
    for (int i : picks) {
        parents.push_back(m_population[std::size_t(i)]);
        parentImages.push_back(m_thumbnails[std::size_t(i)]);
    }
    const int parentCount = int(parents.size());
    setPopulation(genetic::evolve(parents, std::max(m_count->value(), parentCount), {}, m_rng), parentImages);
    m_status->setText(tr("Evolved from %n parent(s).", nullptr, parentCount));
}

void GalleryPanel::setPopulation(std::vector<TransferFunction1D> population, const std::vector<QImage>& firstImages) {
    m_population = std::move(population);
    ++m_generation;
    m_grid->setCount(int(m_population.size()), columnsFor(int(m_population.size())));
    m_thumbnails.assign(m_population.size(), QImage());
    m_pendingThumbnails = 0;
    for (int i = 0; i < int(m_population.size()); ++i) {
        // Parents move to the first tiles unchanged: their thumbnails come with them.
        if (std::size_t(i) < firstImages.size() && !firstImages[std::size_t(i)].isNull()) {
            m_thumbnails[std::size_t(i)] = firstImages[std::size_t(i)];
            m_grid->setImage(i, firstImages[std::size_t(i)]);
        } else {
            renderTile(i);
        }
    }
    refreshButtons();
    emit populationChanged();
    if (m_pendingThumbnails == 0) emit thumbnailsReady();
}

void GalleryPanel::renderTile(int index) {
    ++m_pendingThumbnails;
    const int generation = m_generation;
    m_context.renderer().renderThumbnails({std::make_shared<TransferFunction1D>(m_population[std::size_t(index)])},
                                          QSize(kThumbnailSize, kThumbnailSize),
                                          [self = QPointer<GalleryPanel>(this), index, generation](std::vector<QImage> images) {
                                              if (!self || generation != self->m_generation) return;
                                              if (!images.empty()) {
                                                  self->m_thumbnails[std::size_t(index)] = images.front();
                                                  self->m_grid->setImage(index, images.front());
                                              }
                                              if (--self->m_pendingThumbnails == 0) emit self->thumbnailsReady();
                                          });
}

void GalleryPanel::openTile(int index) {
    if (index < 0 || index >= int(m_population.size())) return;
    m_level = 2;
    m_editing = index;
    m_doc.editTransferFunction(std::make_unique<TransferFunction1D>(m_population[std::size_t(index)]),
                               tr("Open gallery TF %1").arg(index + 1));
    m_levelLabel->setText(tr("Level 2: gallery TF %1 is in the main view. Refine it with the manual editor; the other "
                             "gallery TFs are not affected.").arg(index + 1));
    m_stack->setCurrentIndex(1);
    refreshButtons();
}

void GalleryPanel::backToGallery() {
    if (m_level != 2) return;
    if (const auto* tf = m_doc.transferFunction1D(); tf && m_editing >= 0 && m_editing < int(m_population.size())) {
        // Only the edited tile changes: the other TFs and thumbnails stay as they were.
        m_population[std::size_t(m_editing)] = *tf;
        renderTile(m_editing);
    }
    m_level = 1;
    m_editing = -1;
    m_stack->setCurrentIndex(0);
    refreshButtons();
    emit populationChanged();
}

void GalleryPanel::savePicksToHistory() {
    std::vector<int> picks(m_grid->selection().begin(), m_grid->selection().end());
    if (m_level == 2) {
        m_doc.saveToHistory(m_context.renderer().snapshot(QSize(192, 144)), tr("Gallery TF %1 (refined)").arg(m_editing + 1));
        return;
    }
    UndoMacroGuard guard(m_doc.undoStack(), tr("Save gallery picks to history"));
    for (int i : picks) {
        m_doc.saveToHistory(std::make_shared<TransferFunction1D>(m_population[std::size_t(i)]), m_thumbnails[std::size_t(i)],
                            tr("Gallery TF %1").arg(i + 1));
    }
}

QJsonObject GalleryPanel::saveState() const {
    QJsonArray tfs;
    for (const auto& tf : m_population) tfs.append(tf.toJson());
    QJsonArray selected;
    for (int i : m_grid->selection()) selected.append(i);
    return {{"seed", int(seed())}, {"count", m_count->value()}, {"population", tfs}, {"selected", selected}};
}

void GalleryPanel::restoreState(const QJsonObject& state) {
    setSeed(quint32(state.value("seed").toInt(int(seed()))));
    m_count->setValue(state.value("count").toInt(m_count->value()));
    std::vector<TransferFunction1D> population;
    for (const auto& v : state.value("population").toArray()) {
        QString error;
        if (auto tf = TransferFunction1D::fromJson1D(v.toObject(), &error)) population.push_back(*tf);
    }
    if (population.empty()) return;
    setPopulation(std::move(population), {});
    std::set<int> selected;
    for (const auto& v : state.value("selected").toArray()) selected.insert(v.toInt());
    m_grid->setSelection(selected);
}

}  // namespace tfd::plugins
