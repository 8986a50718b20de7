#include "SomPanel.h"
#include "tfd/ColourMaps.h"

#include "tfd/Document.h"
#include "tfd/InteractionState.h"
#include "tfd/JobRunner.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace tfd::som {

namespace {

// Reports a sub-range [from, to] of the job's progress.
class SubProgress final : public JobControl {
public:
    SubProgress(JobControl& outer, double from, double to) : m_outer(outer), m_from(from), m_to(to) {}
    void setProgress(double f) override { m_outer.setProgress(m_from + (m_to - m_from) * std::clamp(f, 0.0, 1.0)); }
    bool isCancelled() const override { return m_outer.isCancelled(); }

private:
    JobControl& m_outer;
    double m_from, m_to;
};

struct AttributeRow {
    SomAttributeSpec spec;
    bool checked;
};

QString attributeLabel(const SomAttributeSpec& spec, const Volume* volume) {
    switch (spec.attribute) {
        case SomAttribute::Scalar: return SomPanel::tr("Scalar value");
        case SomAttribute::Gradient: return SomPanel::tr("Gradient magnitude");
        case SomAttribute::SecondDerivative: return SomPanel::tr("Second derivative");
        case SomAttribute::LocalMean: return SomPanel::tr("Local mean");
        case SomAttribute::LocalStdDev: return SomPanel::tr("Local standard deviation");
        case SomAttribute::LocalSkewness: return SomPanel::tr("Local third moment (cube root)");
        case SomAttribute::PositionX: return SomPanel::tr("Position x");
        case SomAttribute::PositionY: return SomPanel::tr("Position y");
        case SomAttribute::PositionZ: return SomPanel::tr("Position z");
        case SomAttribute::Occlusion: return SomPanel::tr("Occlusion (the occlusion spectrum)");
        case SomAttribute::Field:
            return SomPanel::tr("Field %1: %2")
                .arg(spec.field)
                .arg(volume && spec.field < volume->fieldCount() ? volume->field(spec.field).name() : QString());
    }
    return {};
}

}  // namespace

SomPanel::SomPanel(PluginContext& context, QWidget* parent) : QWidget(parent), m_context(context) {
    setObjectName(QStringLiteral("somPanel"));
    buildUi();
    fillAttributes();
    Document& doc = m_context.document();
    connect(&doc, &Document::volumeChanged, this, [this] {
        m_context.jobs().cancel(m_job);
        m_model = {};
        m_coords.reset();
        m_mapView->setMap(nullptr, {}, 0);
        m_context.interaction().setSliceColouring(nullptr);
        m_status->setText(tr("Not trained."));
        fillAttributes();
    });
    connect(&doc, &Document::transferFunctionChanged, this, [this] { m_mapView->setTransferFunction(currentMapTf()); });
    connect(&m_context.interaction(), &InteractionState::probeChanged, this, &SomPanel::onProbe);
    connect(&m_context.interaction(), &InteractionState::probeClicked, this, &SomPanel::onProbeClicked);
    connect(m_mapView, &MapView::gaussianChanged, this, &SomPanel::updatePreview);
    connect(m_mapView, &MapView::gaussianLeft, this, &SomPanel::clearPreview);
    connect(m_mapView, &MapView::commitRequested, this, &SomPanel::commitGaussian);
}

void SomPanel::buildUi() {
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(buildTrainingGroup());
    layout->addWidget(buildDesignGroup(), 1);
    refreshElementChoices();
}

QGroupBox* SomPanel::buildTrainingGroup() {
    auto* settings = new QGroupBox(tr("Map and training"), this);
    auto* form = new QFormLayout(settings);
    addMapRow(form, settings);
    addSignatureRows(form, settings);
    addTrainingRows(form, settings);
    return settings;
}

// The map's topology and size; choosing the sphere resets the size and stage-2 steps to its defaults.
void SomPanel::addMapRow(QFormLayout* form, QWidget* parent) {
    auto* mapRow = new QHBoxLayout;
    m_mapKind = new QComboBox(parent);
    m_mapKind->setObjectName(QStringLiteral("somMapKind"));
    m_mapKind->addItem(tr("Grid"));
    m_mapKind->addItem(tr("Sphere"));
    m_mapSize = new QSpinBox(parent);
    m_mapSize->setObjectName(QStringLiteral("somMapSize"));
    m_mapSize->setRange(8, 64);
    m_mapSize->setValue(32);
    m_mapSize->setToolTip(tr("Grid: cells per side. Sphere: subdivisions per icosahedron edge (10 f^2 + 2 nodes)."));
    mapRow->addWidget(m_mapKind);
    mapRow->addWidget(m_mapSize);
    form->addRow(tr("Map"), mapRow);
    connect(m_mapKind, &QComboBox::currentIndexChanged, this, [this](int kind) {
        const bool sphere = kind == 1;
        m_mapSize->setRange(sphere ? 2 : 8, sphere ? 20 : 64);
        m_mapSize->setValue(sphere ? 10 : 32);
        m_steps2->setValue(sphere ? 5'250'000 : 4'500'000);
    });
}

// The signature's attributes with their weights, and the neighbourhood of the local statistics.
void SomPanel::addSignatureRows(QFormLayout* form, QWidget* parent) {
    m_attributes = new QTableWidget(0, 2, parent);
    m_attributes->setObjectName(QStringLiteral("somAttributes"));
    m_attributes->setHorizontalHeaderLabels({tr("Attribute"), tr("Weight")});
    m_attributes->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_attributes->verticalHeader()->hide();
    m_attributes->setMinimumHeight(120);
    form->addRow(tr("Signature"), m_attributes);
    m_radius = new QSpinBox(parent);
    m_radius->setRange(1, 8);
    m_radius->setValue(1);
    m_radius->setToolTip(tr("Half-width of the neighbourhood of the local statistics, in voxels"));
    form->addRow(tr("Neighbourhood radius"), m_radius);
}

// Training steps, seed, background removal, the Train button and the status line.
void SomPanel::addTrainingRows(QFormLayout* form, QWidget* parent) {
    m_steps1 = new QSpinBox(parent);
    m_steps1->setObjectName(QStringLiteral("somSteps1"));
    m_steps1->setRange(0, 1'000'000'000);
    m_steps1->setSingleStep(100'000);
    m_steps1->setGroupSeparatorShown(true);
    m_steps1->setValue(3'000'000);
    m_steps2 = new QSpinBox(parent);
    m_steps2->setObjectName(QStringLiteral("somSteps2"));
    m_steps2->setRange(0, 1'000'000'000);
    m_steps2->setSingleStep(100'000);
    m_steps2->setGroupSeparatorShown(true);
    m_steps2->setValue(4'500'000);
    form->addRow(tr("Stage 1 steps"), m_steps1);
    form->addRow(tr("Stage 2 steps"), m_steps2);
    m_seed = new QSpinBox(parent);
    m_seed->setRange(0, 1'000'000);
    m_seed->setValue(1);
    form->addRow(tr("Seed"), m_seed);
    auto* bgRow = new QHBoxLayout;
    m_background = new QCheckBox(tr("Remove background below"), parent);
    // On by default: scans are surrounded by air, which would otherwise own much of the map.
    m_background->setChecked(true);
    m_background->setToolTip(
        tr("Region growing from the volume's outer faces through voxels under the threshold; "
           "those voxels are not trained on and stay transparent"));
    m_backgroundThreshold = new QDoubleSpinBox(parent);
    m_backgroundThreshold->setRange(0.0, 1.0);
    m_backgroundThreshold->setSingleStep(0.01);
    m_backgroundThreshold->setDecimals(3);
    m_backgroundThreshold->setValue(0.05);
    bgRow->addWidget(m_background);
    bgRow->addWidget(m_backgroundThreshold);
    form->addRow(bgRow);
    m_trainButton = new QPushButton(tr("Train Map"), parent);
    m_trainButton->setObjectName(QStringLiteral("somTrainButton"));
    connect(m_trainButton, &QPushButton::clicked, this, [this] { train(); });
    form->addRow(m_trainButton);
    m_status = new QLabel(tr("Not trained."), parent);
    m_status->setObjectName(QStringLiteral("somStatus"));
    m_status->setWordWrap(true);
    form->addRow(m_status);
}

QGroupBox* SomPanel::buildDesignGroup() {
    auto* design = new QGroupBox(tr("Design on the map"), this);
    auto* dl = new QVBoxLayout(design);
    addMapViewRows(dl, design);
    addColourRow(dl, design);
    addSliceRow(dl, design);
    addDesignButtons(dl, design);
    return design;
}

// What the map shows (signature as RGB, the TF, the voxel histogram) and the map itself.
void SomPanel::addMapViewRows(QVBoxLayout* dl, QWidget* parent) {
    auto* viewRow = new QHBoxLayout;
    m_layer = new QComboBox(parent);
    m_layer->setObjectName(QStringLiteral("somLayer"));
    m_layer->addItems({tr("Signature as RGB"), tr("Transfer function"), tr("Voxel histogram")});
    viewRow->addWidget(new QLabel(tr("Show"), parent));
    viewRow->addWidget(m_layer, 1);
    for (int c = 0; c < 3; ++c) {
        m_elements[c] = new QComboBox(parent);
        m_elements[c]->setToolTip(tr("The signature element shown (and used as colour) in the %1 channel")
                                      .arg(c == 0   ? tr("red")
                                           : c == 1 ? tr("green")
                                                    : tr("blue")));
        viewRow->addWidget(m_elements[c]);
        connect(m_elements[c], &QComboBox::currentIndexChanged, this, [this] {
            m_mapView->setElements({m_elements[0]->currentIndex() - 1, m_elements[1]->currentIndex() - 1, m_elements[2]->currentIndex() - 1});
            if (m_mapView->isGaussianActive()) updatePreview();
        });
    }
    dl->addLayout(viewRow);
    m_mapView = new MapView(parent);
    dl->addWidget(m_mapView, 1);
    connect(m_layer, &QComboBox::currentIndexChanged, this, [this](int i) { m_mapView->setLayer(MapView::Layer(i)); });
}

// Where a Gaussian's colour comes from.
void SomPanel::addColourRow(QVBoxLayout* dl, QWidget* parent) {
    auto* colourRow = new QHBoxLayout;
    m_colourSource = new QComboBox(parent);
    m_colourSource->setObjectName(QStringLiteral("somColourSource"));
    m_colourSource->addItems(
        {tr("Constant colour"), tr("Map coordinates as RGB"), tr("Signature elements as RGB"), tr("Colour map over the red element")});
    // Which colour map, when the source is one.
    m_colourMap = new QComboBox(parent);
    m_colourMap->setObjectName(QStringLiteral("somColourMap"));
    m_colourMap->setToolTip(tr("The colour map, over the value of the signature element shown in red"));
    for (const ColourMap& map : ColourMap::all())
        m_colourMap->addItem(QIcon(QPixmap::fromImage(colourMapStrip(map, QSize(32, 12)))), map.name, map.id);
    m_colourMap->setVisible(false);
    m_colourButton = new QToolButton(parent);
    m_colourButton->setToolTip(tr("The constant colour"));
    auto paintSwatch = [this] {
        QPixmap swatch(16, 16);
        swatch.fill(m_colour);
        m_colourButton->setIcon(QIcon(swatch));
    };
    paintSwatch();
    connect(m_colourButton, &QToolButton::clicked, this, [this, paintSwatch] {
        const QColor c = QColorDialog::getColor(m_colour, this, tr("Gaussian Colour"));
        if (!c.isValid()) return;
        m_colour = c;
        paintSwatch();
        m_colourSource->setCurrentIndex(0);
    });
    connect(m_colourSource, &QComboBox::currentIndexChanged, this, [this] {
        m_colourMap->setVisible(MapColourSource(m_colourSource->currentIndex()) == MapColourSource::ColourMap);
        if (m_mapView->isGaussianActive()) updatePreview();
    });
    connect(m_colourMap, &QComboBox::currentIndexChanged, this, [this] {
        if (m_mapView->isGaussianActive()) updatePreview();
    });
    colourRow->addWidget(new QLabel(tr("Colour"), parent));
    colourRow->addWidget(m_colourSource, 1);
    colourRow->addWidget(m_colourMap, 1);
    colourRow->addWidget(m_colourButton);
    dl->addLayout(colourRow);
}

// The clipping plane's slice coloured by map position, and how strongly.
void SomPanel::addSliceRow(QVBoxLayout* dl, QWidget* parent) {
    auto* sliceRow = new QHBoxLayout;
    m_sliceColour = new QCheckBox(tr("Colour the clipping plane by map position"), parent);
    m_sliceColour->setObjectName(QStringLiteral("somSliceColour"));
    m_sliceColour->setChecked(true);
    m_sliceColour->setToolTip(
        tr("The clipping plane's slice shows each voxel's map coordinates as colour; "
           "hover it to see the voxel on the map, click it to move the Gaussian there"));
    m_sliceOpacity = new QDoubleSpinBox(parent);
    m_sliceOpacity->setRange(0.0, 1.0);
    m_sliceOpacity->setSingleStep(0.1);
    m_sliceOpacity->setValue(0.6);
    m_sliceOpacity->setToolTip(tr("Opacity of the map colours over the slice's grey levels"));
    connect(m_sliceColour, &QCheckBox::toggled, this, &SomPanel::applySliceColouring);
    connect(m_sliceOpacity, &QDoubleSpinBox::valueChanged, this, &SomPanel::applySliceColouring);
    sliceRow->addWidget(m_sliceColour, 1);
    sliceRow->addWidget(m_sliceOpacity);
    dl->addLayout(sliceRow);
}

void SomPanel::addDesignButtons(QVBoxLayout* dl, QWidget* parent) {
    auto* buttons = new QHBoxLayout;
    m_commitButton = new QPushButton(tr("Commit Gaussian (Space)"), parent);
    m_commitButton->setObjectName(QStringLiteral("somCommitButton"));
    connect(m_commitButton, &QPushButton::clicked, this, &SomPanel::commitGaussian);
    m_clearButton = new QPushButton(tr("Clear Map TF"), parent);
    m_clearButton->setObjectName(QStringLiteral("somClearButton"));
    connect(m_clearButton, &QPushButton::clicked, this, [this] {
        if (!m_coords) return;
        m_context.document().editTransferFunction(std::make_unique<MapTransferFunction>(m_coords->kind(), m_coords->id()), tr("Clear map TF"));
    });
    buttons->addWidget(m_commitButton);
    buttons->addWidget(m_clearButton);
    dl->addLayout(buttons);
}

void SomPanel::fillAttributes() {
    const Volume* volume = m_context.document().volume().get();
    std::vector<AttributeRow> rows;
    const bool multivariate = volume && volume->fieldCount() > 1;
    // The thesis's defaults: scalar, gradient, second derivative (1.3, 1.0, 0.7); for a
    // multivariate volume its fields, equally weighted.
    rows.push_back({{SomAttribute::Scalar, 0, 1.3}, !multivariate});
    rows.push_back({{SomAttribute::Gradient, 0, 1.0}, !multivariate});
    rows.push_back({{SomAttribute::SecondDerivative, 0, 0.7}, !multivariate});
    rows.push_back({{SomAttribute::LocalMean, 0, 1.3}, false});
    rows.push_back({{SomAttribute::LocalStdDev, 0, 1.0}, false});
    rows.push_back({{SomAttribute::LocalSkewness, 0, 0.7}, false});
    rows.push_back({{SomAttribute::PositionX, 0, 1.0}, false});
    rows.push_back({{SomAttribute::PositionY, 0, 1.0}, false});
    rows.push_back({{SomAttribute::PositionZ, 0, 1.0}, false});
    rows.push_back({{SomAttribute::Occlusion, 0, 1.0}, false});
    if (multivariate)
        for (int f = 0; f < volume->fieldCount(); ++f) rows.push_back({{SomAttribute::Field, f, 1.0}, true});
    m_attributes->setRowCount(int(rows.size()));
    for (int r = 0; r < int(rows.size()); ++r) {
        auto* item = new QTableWidgetItem(attributeLabel(rows[std::size_t(r)].spec, volume));
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
        item->setCheckState(rows[std::size_t(r)].checked ? Qt::Checked : Qt::Unchecked);
        item->setData(Qt::UserRole, somAttributeName(rows[std::size_t(r)].spec));
        m_attributes->setItem(r, 0, item);
        auto* weight = new QDoubleSpinBox(m_attributes);
        weight->setRange(0.0, 10.0);
        weight->setSingleStep(0.1);
        weight->setValue(rows[std::size_t(r)].spec.weight);
        m_attributes->setCellWidget(r, 1, weight);
    }
}

SignatureParameters SomPanel::signatureFromUi() const {
    SignatureParameters p;
    p.attributes.clear();
    for (int r = 0; r < m_attributes->rowCount(); ++r) {
        const QTableWidgetItem* item = m_attributes->item(r, 0);
        if (item->checkState() != Qt::Checked) continue;
        auto spec = parseSomAttribute(item->data(Qt::UserRole).toString());
        if (!spec) continue;
        spec->weight = static_cast<QDoubleSpinBox*>(m_attributes->cellWidget(r, 1))->value();
        p.attributes.push_back(*spec);
    }
    p.neighbourhoodRadius = m_radius->value();
    p.removeBackground = m_background->isChecked();
    p.backgroundThreshold = m_backgroundThreshold->value();
    return p;
}

std::vector<std::uint32_t> SomPanel::histogramOf(const MapCoordinates& coords, int res) {
    const bool sphere = coords.kind() == SomTopology::Kind::Sphere;
    std::vector<std::uint32_t> h(std::size_t(res) * std::size_t(res) * (sphere ? 6u : 1u), 0);
    for (std::size_t i = 0; i < coords.voxelCount(); ++i) {
        if (coords.isBackground(i)) continue;
        if (!sphere) {
            const int x = std::clamp(int(coords.channel(i, 0) * float(res)), 0, res - 1);
            const int y = std::clamp(int(coords.channel(i, 1) * float(res)), 0, res - 1);
            ++h[std::size_t(y) * std::size_t(res) + std::size_t(x)];
        } else {
            int face;
            float s, t;
            cubeMapAddress(QVector3D(coords.channel(i, 0), coords.channel(i, 1), coords.channel(i, 2)), face, s, t);
            const int x = std::clamp(int(s * float(res)), 0, res - 1), y = std::clamp(int(t * float(res)), 0, res - 1);
            ++h[std::size_t(face) * std::size_t(res) * std::size_t(res) + std::size_t(y) * std::size_t(res) + std::size_t(x)];
        }
    }
    return h;
}

int SomPanel::train() {
    Document& doc = m_context.document();
    auto volume = doc.volume();
    if (!volume) return 0;
    const SignatureParameters sig = signatureFromUi();
    if (sig.attributes.empty()) {
        m_status->setText(tr("Choose at least one attribute."));
        return 0;
    }
    const bool sphere = m_mapKind->currentIndex() == 1;
    auto topology = sphere ? SomTopology::sphere(m_mapSize->value()) : SomTopology::grid(m_mapSize->value(), m_mapSize->value());
    SomTrainingParameters params = SomTrainingParameters::defaultsFor(*topology);
    params.steps1 = m_steps1->value();
    params.steps2 = m_steps2->value();
    params.seed = std::uint64_t(m_seed->value());
    const QString checksum = doc.volumeChecksum();
    m_context.jobs().cancel(m_job);
    m_trainButton->setEnabled(false);
    m_status->setText(tr("Training %1 (%2 cells)...").arg(topology->text()).arg(topology->cellCount()));
    m_job = m_context.jobs().run<Result>(
        tr("Training the map"),
        [volume, store = &doc.derived(), sig, topology, params, checksum](JobControl& control) {
            Result r;
            QElapsedTimer timer;
            timer.start();
            SubProgress sigProgress(control, 0.0, 0.1);
            const Signatures signatures = Signatures::compute(volume, store, sig, {}, &sigProgress);
            r.model.signature = sig;
            r.model.ranges = signatures.ranges();
            r.model.primaryRange = volume->primary().range();
            const std::vector<float> cases = signatures.sampleCases(1'000'000, params.seed);
            r.model.map = std::make_shared<SomMap>(topology, signatures.weights(), params.seed);
            SubProgress trainProgress(control, 0.1, 0.85);
            r.model.report = r.model.map->train(cases.data(), cases.size() / std::size_t(signatures.dimension()), params, &trainProgress);
            control.throwIfCancelled();
            const RbfMap rbf(*r.model.map);
            control.setProgress(0.9);
            SubProgress reduceProgress(control, 0.9, 1.0);
            r.coords = rbf.reduce(signatures, r.model.id(checksum), &reduceProgress);
            r.histogram = histogramOf(*r.coords, MapTransferFunction::defaultResolution(topology->kind()));
            return r;
        },
        [this](const JobOutcome& outcome, std::optional<Result>& result) {
            m_trainButton->setEnabled(true);
            if (outcome.status != JobOutcome::Status::Finished || !result) {
                m_status->setText(outcome.status == JobOutcome::Status::Cancelled ? tr("Training cancelled.")
                                                                                  : tr("Training failed: %1").arg(outcome.error));
                emit trainingFinished(false);
                return;
            }
            adopt(std::move(*result), true);
            emit trainingFinished(true);
        });
    return m_job;
}

void SomPanel::adopt(Result result, bool startTf) {
    m_model = std::move(result.model);
    m_coords = std::move(result.coords);
    // In the document's derived data: the map TF's classification reads the coordinates there,
    // and the session saves them.
    Document& doc = m_context.document();
    doc.derived().insert(doc.volume(), MapCoordinates::derivedKey(m_coords->id()), m_coords->field());
    const auto kind = m_model.map->topology().kind();
    m_mapView->setMap(m_model.map, std::move(result.histogram), MapTransferFunction::defaultResolution(kind));
    refreshElementChoices();
    applySliceColouring();
    const auto& rep = m_model.report;
    m_status->setText(tr("%1: QE %2 after stage 1, %3 after stage 2; TE %4, %5; %6 s + %7 s.")
                          .arg(m_model.map->topology().text())
                          .arg(rep.afterStage1.quantizationError, 0, 'f', 4)
                          .arg(rep.afterStage2.quantizationError, 0, 'f', 4)
                          .arg(rep.afterStage1.topographicError, 0, 'f', 3)
                          .arg(rep.afterStage2.topographicError, 0, 'f', 3)
                          .arg(rep.seconds1, 0, 'f', 1)
                          .arg(rep.seconds2, 0, 'f', 1));
    if (startTf) m_context.document().editTransferFunction(std::make_unique<MapTransferFunction>(kind, m_coords->id()), tr("Start a map TF"));
    // The 3D view and the map show the (possibly restored) TF with the new coordinates.
    m_mapView->setTransferFunction(currentMapTf());
    m_context.interaction().setPreviewTransferFunction(nullptr);
}

void SomPanel::applySliceColouring() {
    InteractionState& interaction = m_context.interaction();
    if (!m_coords || !m_sliceColour->isChecked()) {
        interaction.setSliceColouring(nullptr);
        return;
    }
    std::weak_ptr<const MapCoordinates> weak = m_coords;
    const auto dims = m_coords->dimensions();
    interaction.setSliceColouring(
        [weak, dims](const QVector3D& voxel) -> std::optional<QColor> {
            const auto coords = weak.lock();
            if (!coords) return std::nullopt;
            const int x = std::clamp(int(std::lround(voxel.x())), 0, dims[0] - 1), y = std::clamp(int(std::lround(voxel.y())), 0, dims[1] - 1),
                      z = std::clamp(int(std::lround(voxel.z())), 0, dims[2] - 1);
            const std::size_t i = std::size_t(x) + std::size_t(dims[0]) * (std::size_t(y) + std::size_t(dims[1]) * std::size_t(z));
            if (coords->isBackground(i)) return std::nullopt;
            const QVector3D p(coords->channel(i, 0), coords->channel(i, 1), coords->kind() == SomTopology::Kind::Grid ? 0.f : coords->channel(i, 2));
            const Rgba c = MapTransferFunction::sourceColour({MapColourSource::MapCoordinates, {}, {0, 1, 2}}, coords->kind(), p, nullptr);
            return QColor::fromRgbF(c.r, c.g, c.b);
        },
        float(m_sliceOpacity->value()));
}

void SomPanel::refreshElementChoices() {
    const int n = m_model.map ? m_model.map->dimension() : 0;
    for (int c = 0; c < 3; ++c) {
        QSignalBlocker block(m_elements[c]);
        m_elements[c]->clear();
        m_elements[c]->addItem(tr("none"));
        for (int a = 0; a < n; ++a)
            m_elements[c]->addItem(attributeLabel(m_model.signature.attributes[std::size_t(a)], m_context.document().volume().get()));
        m_elements[c]->setCurrentIndex(c < n ? c + 1 : 0);
    }
    m_mapView->setElements({m_elements[0]->currentIndex() - 1, m_elements[1]->currentIndex() - 1, m_elements[2]->currentIndex() - 1});
}

MapColouring SomPanel::colouring() const {
    MapColouring c;
    c.source = MapColourSource(m_colourSource->currentIndex());
    c.colour = m_colour;
    c.elements = {m_elements[0]->currentIndex() - 1, m_elements[1]->currentIndex() - 1, m_elements[2]->currentIndex() - 1};
    c.colourMap = m_colourMap->currentData().toString();
    return c;
}

void SomPanel::setColouring(const MapColouring& c) {
    m_colour = c.colour;
    QPixmap swatch(16, 16);
    swatch.fill(m_colour);
    m_colourButton->setIcon(QIcon(swatch));
    for (int i = 0; i < 3; ++i) m_elements[i]->setCurrentIndex(std::clamp(c.elements[std::size_t(i)] + 1, 0, m_elements[i]->count() - 1));
    m_colourMap->setCurrentIndex(std::max(0, m_colourMap->findData(c.colourMap)));
    m_colourSource->setCurrentIndex(int(c.source));
}

std::shared_ptr<const MapTransferFunction> SomPanel::currentMapTf() const {
    if (!m_coords) return nullptr;
    auto tf = std::dynamic_pointer_cast<const MapTransferFunction>(m_context.document().transferFunctionShared());
    if (tf && tf->coordinatesId() == m_coords->id()) return tf;
    return nullptr;
}

void SomPanel::updatePreview() {
    if (!m_coords || !m_model.map) return;
    auto base = currentMapTf();
    const MapTransferFunction start = base ? *base : MapTransferFunction(m_coords->kind(), m_coords->id());
    auto preview = std::make_shared<const MapTransferFunction>(start.withGaussian(m_mapView->gaussian(), colouring(), m_model.map.get()));
    m_mapView->setTransferFunction(preview);
    m_context.interaction().setPreviewTransferFunction(preview);
}

void SomPanel::clearPreview() {
    m_context.interaction().setPreviewTransferFunction(nullptr);
    m_mapView->setTransferFunction(currentMapTf());
}

void SomPanel::commitGaussian() {
    if (!m_coords || !m_model.map || !m_mapView->isGaussianActive()) return;
    auto base = currentMapTf();
    const MapTransferFunction start = base ? *base : MapTransferFunction(m_coords->kind(), m_coords->id());
    const MapGaussian& g = m_mapView->gaussian();
    m_context.interaction().setPreviewTransferFunction(nullptr);
    m_context.document().editTransferFunction(
        std::make_unique<MapTransferFunction>(start.withGaussian(g, colouring(), m_model.map.get())),
        tr("Add Gaussian on the map (k %1, sigma %2)").arg(double(g.k), 0, 'f', 2).arg(double(g.sigma), 0, 'f', 3));
}

std::optional<QVector3D> SomPanel::mapPositionOfVoxel(const QVector3D& voxel) const {
    const auto& volume = m_context.document().volume();
    if (!m_coords || !volume || m_coords->dimensions() != volume->dimensions()) return std::nullopt;
    const auto& d = volume->dimensions();
    const int x = std::clamp(int(std::lround(voxel.x())), 0, d[0] - 1), y = std::clamp(int(std::lround(voxel.y())), 0, d[1] - 1),
              z = std::clamp(int(std::lround(voxel.z())), 0, d[2] - 1);
    const std::size_t i = volume->index(x, y, z);
    if (m_coords->isBackground(i)) return std::nullopt;
    if (m_coords->kind() == SomTopology::Kind::Grid) return QVector3D(m_coords->channel(i, 0), m_coords->channel(i, 1), 0.f);
    return QVector3D(m_coords->channel(i, 0), m_coords->channel(i, 1), m_coords->channel(i, 2)).normalized();
}

void SomPanel::onProbe() {
    const auto& probe = m_context.interaction().probe();
    m_mapView->setHoverMark(probe ? mapPositionOfVoxel(probe->voxel) : std::nullopt);
}

void SomPanel::onProbeClicked(const ProbeSample& sample) {
    // The spatial domain drives the map: the clicked voxel's map position becomes the centre.
    if (const auto p = mapPositionOfVoxel(sample.voxel)) {
        MapGaussian g = m_mapView->gaussian();
        g.centre = *p;
        m_mapView->setGaussian(g);
    }
}

QJsonObject SomPanel::saveState() const {
    if (!m_model.map) return {};
    const MapGaussian& g = m_mapView->gaussian();
    const MapColouring c = colouring();
    return {{"model", m_model.toJson()},
            {"gaussian", QJsonObject{{"centre", QJsonArray{g.centre.x(), g.centre.y(), g.centre.z()}}, {"sigma", g.sigma}, {"k", g.k}}},
            {"colouring", QJsonObject{{"source", int(c.source)},
                                      {"colour", c.colour.name()},
                                      {"elements", QJsonArray{c.elements[0], c.elements[1], c.elements[2]}},
                                      {"colourMap", c.colourMap}}},
            {"layer", int(m_mapView->layer())}};
}

void SomPanel::restoreState(const QJsonObject& state) {
    if (state.isEmpty()) return;
    QString error;
    auto model = SomModel::fromJson(state.value("model").toObject(), &error);
    if (!model) {
        m_status->setText(tr("The session's map could not be read: %1").arg(error));
        return;
    }
    Document& doc = m_context.document();
    auto volume = doc.volume();
    if (!volume) return;
    const QString checksum = doc.volumeChecksum();
    m_status->setText(tr("Restoring the session's map (no retraining)..."));
    const QJsonObject gaussian = state.value("gaussian").toObject();
    const QJsonObject colouringJson = state.value("colouring").toObject();
    const int layer = state.value("layer").toInt();
    m_context.jobs().cancel(m_job);
    m_job = m_context.jobs().run<Result>(
        tr("Restoring the map"),
        [volume, store = &doc.derived(), model = *model, checksum](JobControl& control) {
            Result r;
            r.model = model;
            const QString id = model.id(checksum);
            // The session keeps the coordinates with its derived data: then nothing is recomputed.
            if (auto saved = store->find<DerivedField>(MapCoordinates::derivedKey(id))) r.coords = MapCoordinates::fromField(saved);
            r.coordinatesFromSession = r.coords != nullptr;
            if (!r.coords) {
                SubProgress sigProgress(control, 0.0, 0.4);
                const Signatures signatures = Signatures::compute(volume, store, model.signature, model.rangesOver(*volume), &sigProgress);
                const RbfMap rbf(*model.map);
                SubProgress reduceProgress(control, 0.5, 1.0);
                r.coords = rbf.reduce(signatures, id, &reduceProgress);
            }
            r.histogram = histogramOf(*r.coords, MapTransferFunction::defaultResolution(model.map->topology().kind()));
            return r;
        },
        [this, gaussian, colouringJson, layer](const JobOutcome& outcome, std::optional<Result>& result) {
            if (outcome.status != JobOutcome::Status::Finished || !result) {
                m_status->setText(tr("Restoring the map failed: %1").arg(outcome.error));
                return;
            }
            const bool fromSession = result->coordinatesFromSession;
            adopt(std::move(*result), false);
            if (fromSession)
                m_status->setText(m_status->text() + QLatin1Char(' ') + tr("Map and voxel coordinates from the session: nothing recomputed."));
            MapColouring c;
            c.source = MapColourSource(std::clamp(colouringJson.value("source").toInt(), 0, int(MapColourSource::ColourMap)));
            c.colourMap = colouringJson.value("colourMap").toString(c.colourMap);
            c.colour = QColor(colouringJson.value("colour").toString(QStringLiteral("#e6c8a0")));
            const QJsonArray el = colouringJson.value("elements").toArray();
            for (int i = 0; i < 3; ++i) c.elements[std::size_t(i)] = el.at(i).toInt(i);
            setColouring(c);
            m_layer->setCurrentIndex(std::clamp(layer, 0, 2));
            const QJsonArray centre = gaussian.value("centre").toArray();
            MapGaussian g;
            g.centre = QVector3D(float(centre.at(0).toDouble(0.5)), float(centre.at(1).toDouble(0.5)), float(centre.at(2).toDouble()));
            g.sigma = float(gaussian.value("sigma").toDouble(0.08));
            g.k = float(gaussian.value("k").toDouble(0.5));
            m_mapView->setGaussian(g);
            clearPreview();
        });
}

}  // namespace tfd::som
