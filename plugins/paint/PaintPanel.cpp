#include "PaintPanel.h"

#include "tfd/LabelMap.h"

#include "FitTransferFunction.h"

#include "tfd/Document.h"
#include "tfd/JobRunner.h"
#include "tfd/Occlusion.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QToolButton>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>

namespace tfd::paint {

namespace {

// The strokes' layer on the slice views.
const QString kStrokesLayer = QStringLiteral("paint");

// One stroke on the undo stack: the voxels it changed, put back or forward. Strokes on another
// grid (the volume changed since) are left alone.
class StrokeCommand final : public QUndoCommand {
public:
    StrokeCommand(QPointer<PaintPanel> panel, Volume::Dimensions dims, std::vector<VoxelChange> changes, const QString& text)
        : QUndoCommand(text), m_panel(std::move(panel)), m_dims(dims), m_changes(std::move(changes)) {}
    void undo() override {
        if (m_panel) m_panel->applyStroke(m_dims, m_changes, false);
    }
    void redo() override {
        // The stroke is on the mask already when it is pushed.
        if (m_first) {
            m_first = false;
            return;
        }
        if (m_panel) m_panel->applyStroke(m_dims, m_changes, true);
    }

private:
    QPointer<PaintPanel> m_panel;
    Volume::Dimensions m_dims;
    std::vector<VoxelChange> m_changes;
    bool m_first = true;
};

QString swatch(const QColor& c) { return QStringLiteral("background-color: %1;").arg(c.name()); }

}  // namespace

PaintPanel::PaintPanel(PluginContext& context, QWidget* parent) : QWidget(parent), m_context(context) {
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("Paint what to keep and what to hide on the slices; a classifier learns the difference from the painted "
                                "voxels' features and shows every voxel like the kept ones."),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);

    auto* tools = new QHBoxLayout;
    m_tools = new QButtonGroup(this);
    m_tools->setExclusive(false);  // a second click puts the brush down
    auto tool = [&](const QString& text, const QString& tip, Tool t) {
        auto* b = new QToolButton(this);
        b->setText(text);
        b->setToolTip(tip);
        b->setCheckable(true);
        b->setToolButtonStyle(Qt::ToolButtonTextOnly);
        tools->addWidget(b);
        m_tools->addButton(b, int(t));
        return b;
    };
    setObjectName(QStringLiteral("paintPanel"));
    m_keep = tool(tr("Keep"), tr("Paint voxels to keep (left drag on a slice; Ctrl+wheel resizes)"), Tool::Keep);
    m_hide = tool(tr("Hide"), tr("Paint voxels to hide"), Tool::Hide);
    m_erase = tool(tr("Erase"), tr("Erase strokes under the brush"), Tool::Erase);
    m_keep->setObjectName(QStringLiteral("paintKeep"));
    m_hide->setObjectName(QStringLiteral("paintHide"));
    m_erase->setObjectName(QStringLiteral("paintErase"));
    tools->addStretch(1);
    layout->addLayout(tools);
    connect(m_tools, &QButtonGroup::idClicked, this, [this](int id) { setTool(m_tool == Tool(id) ? Tool::None : Tool(id)); });

    auto* form = new QFormLayout;
    m_radius = new QDoubleSpinBox(this);
    m_radius->setObjectName(QStringLiteral("paintRadius"));
    m_radius->setRange(0.5, 50.0);
    m_radius->setDecimals(1);
    m_radius->setSuffix(tr(" mm"));
    m_radius->setValue(4.0);
    connect(m_radius, &QDoubleSpinBox::valueChanged, this, &PaintPanel::updateBrush);
    form->addRow(tr("Brush radius"), m_radius);
    m_counts = new QLabel(this);
    m_counts->setObjectName(QStringLiteral("paintCounts"));
    form->addRow(tr("Painted"), m_counts);
    m_colour = new QPushButton(this);
    m_colour->setToolTip(tr("The colour the kept voxels render in"));
    m_colour->setStyleSheet(swatch(m_keepColour));
    connect(m_colour, &QPushButton::clicked, this, &PaintPanel::chooseColour);
    m_opacity = new QDoubleSpinBox(this);
    m_opacity->setRange(0.05, 1.0);
    m_opacity->setSingleStep(0.05);
    m_opacity->setValue(0.8);
    auto* look = new QHBoxLayout;
    look->addWidget(m_colour);
    look->addWidget(m_opacity);
    form->addRow(tr("Keep colour, opacity"), look);
    layout->addLayout(form);

    m_auto = new QCheckBox(tr("Train after each stroke"), this);
    m_auto->setChecked(true);
    m_auto->setObjectName(QStringLiteral("paintAutoTrain"));
    layout->addWidget(m_auto);
    m_occlusion = new QCheckBox(tr("Use the occlusion field"), this);
    m_occlusion->setToolTip(tr("Adds the occlusion spectrum's field (computed once, radius 4) to the features"));
    layout->addWidget(m_occlusion);
    auto* buttons = new QHBoxLayout;
    m_train = new QPushButton(tr("Train"), this);
    m_makeTf = new QPushButton(tr("Make TF"), this);
    m_makeTf->setToolTip(tr("Fit the nearest 1D or 2D TF to the classification, to edit and share"));
    m_clear = new QPushButton(tr("Clear strokes"), this);
    m_train->setObjectName(QStringLiteral("paintTrain"));
    m_makeTf->setObjectName(QStringLiteral("paintMakeTf"));
    m_clear->setObjectName(QStringLiteral("paintClear"));
    buttons->addWidget(m_train);
    buttons->addWidget(m_makeTf);
    buttons->addWidget(m_clear);
    layout->addLayout(buttons);
    m_saveLabel = new QPushButton(tr("Save as label"), this);
    m_saveLabel->setObjectName(QStringLiteral("paintSaveLabel"));
    m_saveLabel->setToolTip(
        tr("Add the classification (its voxels above 0.5) to the label map as a new label, named and coloured as the "
           "kept voxels (Labels panel)"));
    m_exportSeg = new QPushButton(tr("Export DICOM SEG..."), this);
    m_exportSeg->setObjectName(QStringLiteral("paintExportSeg"));
    m_exportSeg->setToolTip(
        tr("Write the classification's probability as a fractional DICOM Segmentation, in the scan's frame of reference, for "
           "a PACS or another viewer"));
    auto* outputs = new QHBoxLayout;
    outputs->addWidget(m_saveLabel);
    outputs->addWidget(m_exportSeg);
    layout->addLayout(outputs);
    connect(m_saveLabel, &QPushButton::clicked, this, &PaintPanel::saveAsLabel);
    connect(m_exportSeg, &QPushButton::clicked, this, [this] {
        QString path = QFileDialog::getSaveFileName(this, tr("Export the Classification as DICOM SEG"), QStringLiteral("classification.dcm"),
                                                    tr("DICOM Segmentation (*.dcm)"));
        if (path.isEmpty()) return;
        if (!path.endsWith(QLatin1String(".dcm"), Qt::CaseInsensitive)) path += QStringLiteral(".dcm");
        exportSegmentation(path);
    });
    connect(m_train, &QPushButton::clicked, this, &PaintPanel::train);
    connect(m_makeTf, &QPushButton::clicked, this, &PaintPanel::makeTransferFunction);
    connect(m_clear, &QPushButton::clicked, this, &PaintPanel::clearStrokes);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("paintStatus"));
    m_status->setWordWrap(true);
    // Room for three lines, so a long result is not clipped in a short dock.
    m_status->setMinimumHeight(3 * m_status->fontMetrics().lineSpacing());
    m_status->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    layout->addWidget(m_status);
    layout->addStretch(1);

    connect(&m_context.document(), &Document::volumeChanged, this, &PaintPanel::volumeChanged);
    connect(&m_context.interaction(), &InteractionState::painted, this, &PaintPanel::onPainted);
    // The host clears the brush with a new volume; the buttons follow.
    connect(&m_context.interaction(), &InteractionState::brushChanged, this, [this] {
        const auto& brush = m_context.interaction().brush();
        if (!brush && m_tool != Tool::None) {
            m_tool = Tool::None;
            updateButtons();
        }
        // Ctrl+wheel on a slice resizes the brush through the interaction state.
        if (brush && std::abs(brush->radiusMm - m_radius->value()) > 1e-6) m_radius->setValue(brush->radiusMm);
    });
    volumeChanged();
}

PaintPanel::~PaintPanel() {
    if (m_tool != Tool::None) m_context.interaction().setBrush(std::nullopt);
}

void PaintPanel::volumeChanged() {
    const auto& volume = m_context.document().volume();
    m_strokes = volume ? StrokeMask(volume->dimensions()) : StrokeMask();
    m_model.reset();
    m_lastIou.reset();
    m_pending.clear();
    m_status->clear();
    if (m_tool != Tool::None) setTool(Tool::None);
    updateOverlay();
    updateCounts();
    updateButtons();
}

std::uint8_t PaintPanel::toolLabel() const { return m_tool == Tool::Keep ? kKeep : m_tool == Tool::Hide ? kHide : kUnpainted; }

void PaintPanel::setTool(Tool tool) {
    if (!m_context.document().volume()) tool = Tool::None;
    m_tool = tool;
    updateBrush();
    updateButtons();
}

void PaintPanel::setBrushRadius(double mm) { m_radius->setValue(mm); }
double PaintPanel::brushRadius() const { return m_radius->value(); }
void PaintPanel::setAutoTrain(bool on) { m_auto->setChecked(on); }

void PaintPanel::updateBrush() {
    InteractionState& interaction = m_context.interaction();
    if (m_tool == Tool::None) {
        interaction.setBrush(std::nullopt);
        return;
    }
    PaintBrush brush;
    brush.label = m_tool == Tool::Hide ? kHide : kKeep;
    brush.erase = m_tool == Tool::Erase;
    brush.radiusMm = m_radius->value();
    brush.colour = m_tool == Tool::Keep ? m_keepColour : m_tool == Tool::Hide ? QColor(70, 140, 255) : QColor(255, 255, 255);
    interaction.setBrush(brush);
}

void PaintPanel::onPainted(const BrushDab& dab) {
    const auto& volume = m_context.document().volume();
    if (!volume || m_strokes.labels()->empty()) return;
    // A stroke whose brush was put down before its end still lands, as one step.
    if (m_tool == Tool::None && dab.phase != BrushDab::Phase::End) return;
    const std::uint8_t label = toolLabel();
    if (dab.phase == BrushDab::Phase::Begin) {
        m_pending.clear();
        m_strokes.dab(*volume, dab.centre, dab.axis, m_radius->value(), label, &m_pending);
    } else if (dab.axis >= 0 && m_tool != Tool::None) {  // an End off the image has no place
        m_strokes.line(*volume, m_lastDab, dab.centre, dab.axis, m_radius->value(), label, &m_pending);
    }
    m_lastDab = dab.centre;
    updateOverlay();
    updateCounts();
    if (dab.phase != BrushDab::Phase::End) return;
    if (!m_pending.empty()) {
        const std::uint8_t painted = m_pending.front().after;
        const QString text = painted == kKeep ? tr("Paint keep stroke") : painted == kHide ? tr("Paint hide stroke") : tr("Erase strokes");
        m_context.undoStack().push(new StrokeCommand(this, volume->dimensions(), std::move(m_pending), text));
    }
    m_pending.clear();
    updateButtons();
    if (m_auto->isChecked() && m_strokes.keepCount() > 0 && m_strokes.hideCount() > 0) train();
}

void PaintPanel::applyStroke(const Volume::Dimensions& dims, const std::vector<VoxelChange>& changes, bool forward) {
    if (dims != m_strokes.dimensions()) return;
    if (forward)
        m_strokes.reapply(changes);
    else
        m_strokes.revert(changes);
    updateOverlay();
    updateCounts();
    updateButtons();
}

void PaintPanel::clearStrokes() {
    if (m_strokes.isEmpty()) return;
    std::vector<VoxelChange> changes;
    const auto& labels = *m_strokes.labels();
    for (std::size_t i = 0; i < labels.size(); ++i)
        if (labels[i]) changes.push_back({i, labels[i], kUnpainted});
    m_strokes.clear();
    m_context.undoStack().push(new StrokeCommand(this, m_strokes.dimensions(), std::move(changes), tr("Clear strokes")));
    updateOverlay();
    updateCounts();
    updateButtons();
}

void PaintPanel::updateOverlay() {
    if (m_strokes.labels()->empty()) {
        m_context.interaction().setLabelOverlay(kStrokesLayer, nullptr);
        return;
    }
    auto overlay = std::make_shared<LabelOverlay>();
    overlay->labels = m_strokes.labels();
    overlay->colours = {QColor(), m_keepColour, QColor(70, 140, 255)};
    overlay->opacity = 0.55f;
    overlay->layer = 1;  // over a label map's layer: the strokes being painted stay in sight
    m_context.interaction().setLabelOverlay(kStrokesLayer, std::move(overlay));
}

void PaintPanel::updateCounts() {
    m_counts->setText(tr("%1 keep, %2 hide voxels")
                          .arg(QLocale().toString(qulonglong(m_strokes.keepCount())), QLocale().toString(qulonglong(m_strokes.hideCount()))));
}

void PaintPanel::updateButtons() {
    const bool volume = bool(m_context.document().volume());
    m_keep->setChecked(m_tool == Tool::Keep);
    m_hide->setChecked(m_tool == Tool::Hide);
    m_erase->setChecked(m_tool == Tool::Erase);
    for (QAbstractButton* b : m_tools->buttons()) b->setEnabled(volume);
    m_train->setEnabled(volume && !m_busy && m_strokes.keepCount() > 0 && m_strokes.hideCount() > 0);
    m_makeTf->setEnabled(volume && !m_busy && m_model.has_value());
    m_clear->setEnabled(!m_strokes.isEmpty());
    m_saveLabel->setEnabled(volume && !m_busy && m_model.has_value());
    m_exportSeg->setEnabled(volume && !m_busy && m_model.has_value());
}

void PaintPanel::chooseColour() {
    const QColor c = QColorDialog::getColor(m_keepColour, this, tr("Keep colour"));
    if (!c.isValid()) return;
    m_keepColour = c;
    m_colour->setStyleSheet(swatch(c));
    updateBrush();
    updateOverlay();
}

void PaintPanel::train() {
    Document& doc = m_context.document();
    const auto volume = doc.volume();
    if (!volume || m_strokes.keepCount() == 0 || m_strokes.hideCount() == 0) return;
    if (m_busy) {
        m_trainAgain = true;
        return;
    }
    m_busy = true;
    m_trainAgain = false;
    updateButtons();
    m_status->setText(tr("Training on %1 keep and %2 hide voxels...").arg(m_strokes.keepCount()).arg(m_strokes.hideCount()));
    // What the job reads, copied: the user may paint on meanwhile.
    auto keep = std::make_shared<std::vector<std::size_t>>(m_strokes.voxelsOf(kKeep));
    auto hide = std::make_shared<std::vector<std::size_t>>(m_strokes.voxelsOf(kHide));
    const bool occlusion = m_occlusion->isChecked();
    std::optional<ClassifierModel> start = m_model;
    DerivedData* store = &doc.derived();
    auto result = std::make_shared<std::optional<TrainingResult>>();
    auto timing = std::make_shared<qint64>(0);
    m_context.jobs().submit(
        tr("Train the paint classifier"),
        [volume, store, keep, hide, occlusion, start, result, timing](JobControl& control) {
            QElapsedTimer timer;
            timer.start();
            ScaledJobControl features(control, 0.0, 0.5);
            if (occlusion) derived::occlusion(store, volume, derived::OcclusionParameters{}, &features);
            const auto set = voxelFeatures(store, volume, defaultFeatures(*volume, occlusion), {}, &features);
            ScaledJobControl training(control, 0.5, 0.7);
            TrainingResult r = tfd::paint::train(*volume, *set, *keep, *hide, start ? &*start : nullptr, {}, &training);
            ScaledJobControl classifying(control, 0.7, 1.0);
            store->insert(volume, probabilityKey(r.model), classify(*set, r.model, &classifying));
            *result = std::move(r);
            *timing = timer.elapsed();
        },
        [self = QPointer<PaintPanel>(this), volume, result, timing](const JobOutcome& outcome) {
            if (!self) return;
            self->m_busy = false;
            Document& d = self->m_context.document();
            if (outcome.status != JobOutcome::Status::Finished || !*result || d.volume() != volume) {
                self->m_status->setText(outcome.status == JobOutcome::Status::Cancelled ? tr("Training cancelled.") : outcome.error);
                self->updateButtons();
                return;
            }
            const TrainingResult& r = **result;
            self->m_model = r.model;
            const QString label = tr("Train the paint classifier");
            QUndoStack& undo = self->m_context.undoStack();
            undo.beginMacro(label);
            d.editTransferFunction(std::make_unique<ClassifierTransferFunction>(r.model, self->m_keepColour, self->m_opacity->value()), label);
            d.saveToHistory(self->m_context.renderer().snapshot(QSize(160, 160)), label);
            undo.endMacro();
            self->m_status->setText(tr("Trained on %1 keep and %2 hide voxels in %3 s: %4 % of them right.")
                                        .arg(r.keepSamples)
                                        .arg(r.hideSamples)
                                        .arg(double(*timing) / 1000.0, 0, 'f', 1)
                                        .arg(100.0 * r.accuracy, 0, 'f', 1));
            self->updateButtons();
            emit self->trained();
            if (self->m_trainAgain) self->train();
        });
}

void PaintPanel::makeTransferFunction() {
    Document& doc = m_context.document();
    const auto volume = doc.volume();
    if (!volume || !m_model || m_busy) return;
    // The classification shown (a training undone shows an earlier one), else the last trained.
    const auto* shown = dynamic_cast<const ClassifierTransferFunction*>(&doc.transferFunction());
    const ClassifierModel& model = shown ? shown->model() : *m_model;
    const auto probability = doc.derived().find<DerivedField>(probabilityKey(model));
    if (!probability) {
        m_status->setText(tr("Train again first: the classification is no longer in memory."));
        return;
    }
    m_busy = true;
    updateButtons();
    auto fit = std::make_shared<FittedEither>();
    const QColor colour = m_keepColour;
    const double opacity = m_opacity->value();
    DerivedData* store = &doc.derived();
    m_context.jobs().submit(
        tr("Make TF from the classification"),
        [volume, store, probability, colour, opacity, fit](JobControl& control) {
            *fit = fitTransferFunction(volume, store, *probability, colour, opacity, &control);
        },
        [self = QPointer<PaintPanel>(this), volume, fit](const JobOutcome& outcome) {
            if (!self) return;
            self->m_busy = false;
            self->updateButtons();
            Document& d = self->m_context.document();
            if (outcome.status != JobOutcome::Status::Finished || !fit->best.tf || d.volume() != volume) {
                self->m_status->setText(outcome.error);
                return;
            }
            self->m_lastIou = fit->best.iou;
            const bool twoD = fit->best.tf->kind() != TransferFunction1D::kindName();
            const QString label = tr("Make TF from the classification");
            QUndoStack& undo = self->m_context.undoStack();
            undo.beginMacro(label);
            d.editTransferFunction(std::move(fit->best.tf), label);
            d.saveToHistory(self->m_context.renderer().snapshot(QSize(160, 160)), label);
            undo.endMacro();
            self->m_status->setText((twoD ? tr("The nearest TF is a 2D TF (value x gradient): IoU %1 with the classification; a 1D TF "
                                               "reaches %2.")
                                          : tr("The nearest TF is a 1D TF: IoU %1 with the classification (2D: %2)."))
                                        .arg(fit->best.iou, 0, 'f', 3)
                                        .arg(twoD                   ? QString::number(fit->iou1d, 'f', 3)
                                             : fit->why2d.isEmpty() ? QString::number(fit->iou2d, 'f', 3)
                                                                    : fit->why2d));
            emit self->fitted();
        });
}

// The probability of the classification shown (a training undone shows an earlier one), else of
// the last trained; null when it is no longer in memory.
std::shared_ptr<const DerivedField> PaintPanel::shownProbability() const {
    const Document& doc = m_context.document();
    if (!m_model) return nullptr;
    const auto* shown = dynamic_cast<const ClassifierTransferFunction*>(&doc.transferFunction());
    return doc.derived().find<DerivedField>(probabilityKey(shown ? shown->model() : *m_model));
}

void PaintPanel::exportSegmentation(const QString& path) {
    const auto volume = m_context.document().volume();
    const auto probability = shownProbability();
    if (!volume || !probability || m_busy) {
        m_status->setText(tr("Train first: there is no classification to export."));
        emit exported(false);
        return;
    }
    m_busy = true;
    updateButtons();
    m_status->setText(tr("Writing %1...").arg(QFileInfo(path).fileName()));
    auto error = std::make_shared<QString>();
    const QColor colour = m_keepColour;
    PluginContext* context = &m_context;
    m_context.jobs().submit(
        tr("Export the classification as DICOM SEG"),
        [context, volume, probability, colour, path, error](JobControl&) {
            if (!context->writeProbabilitySegmentation(*probability, *volume, tr("keep"), colour, path, error.get()) && error->isEmpty())
                *error = tr("%1 could not be written.").arg(path);
        },
        [self = QPointer<PaintPanel>(this), path, error](const JobOutcome& outcome) {
            if (!self) return;
            self->m_busy = false;
            self->updateButtons();
            const bool ok = outcome.status == JobOutcome::Status::Finished && error->isEmpty();
            self->m_status->setText(ok ? tr("Exported the classification to %1 (a fractional DICOM SEG).").arg(QFileInfo(path).fileName())
                                    : !error->isEmpty() ? *error
                                                        : outcome.error);
            emit self->exported(ok);
        });
}

std::optional<int> PaintPanel::saveAsLabel() {
    Document& doc = m_context.document();
    const auto volume = doc.volume();
    if (!volume || !m_model) return std::nullopt;
    const auto probability = shownProbability();
    if (!probability) {
        m_status->setText(tr("Train again first: the classification is no longer in memory."));
        return std::nullopt;
    }
    // Into the document's label map (a new one when there is none): the next free value, so the
    // labels already there stay; where they overlap, the painted label wins.
    const auto existing = doc.derived().find<DerivedField>(labels::kLabelMapKey);
    const bool fits = existing && existing->dimensions() == volume->dimensions();
    std::vector<labels::Segment> segments = fits ? labels::segmentsOf(*existing) : std::vector<labels::Segment>{};
    std::vector<std::uint16_t> values = fits ? std::vector<std::uint16_t>(existing->words(), existing->words() + existing->voxelCount())
                                             : std::vector<std::uint16_t>(volume->voxelCount(), 0);
    int value = 1;
    for (const labels::Segment& s : segments) value = std::max(value, s.value + 1);
    for (std::uint16_t v : values) value = std::max(value, int(v) + 1);
    if (value > 65535) {
        m_status->setText(tr("The label map has no free label value left."));
        return std::nullopt;
    }
    std::size_t count = 0;
    for (std::size_t i = 0; i < values.size(); ++i)
        if (probability->value(i) > 0.5f) values[i] = std::uint16_t(value), ++count;
    segments.push_back({value, tr("Painted %1").arg(value), m_keepColour});
    const QString source = fits ? labels::sourceOf(*existing) : tr("painted classification");
    doc.derived().insert(volume, labels::kLabelMapKey, labels::makeLabelField(volume->dimensions(), values, segments, source));
    m_status->setText(tr("Saved %1 voxels as label %2 of the label map (Labels panel).").arg(count).arg(value));
    return value;
}

QJsonObject PaintPanel::saveState() const {
    QJsonObject state{{"colour", m_keepColour.name()},
                      {"opacity", m_opacity->value()},
                      {"radius", m_radius->value()},
                      {"autoTrain", m_auto->isChecked()},
                      {"occlusion", m_occlusion->isChecked()}};
    if (!m_strokes.isEmpty()) state.insert("strokes", m_strokes.toJson());
    if (m_model) state.insert("model", m_model->toJson());
    return state;
}

void PaintPanel::restoreState(const QJsonObject& state) {
    if (const QColor c(state.value("colour").toString()); c.isValid()) {
        m_keepColour = c;
        m_colour->setStyleSheet(swatch(c));
    }
    m_opacity->setValue(state.value("opacity").toDouble(0.8));
    m_radius->setValue(state.value("radius").toDouble(4.0));
    m_auto->setChecked(state.value("autoTrain").toBool(true));
    m_occlusion->setChecked(state.value("occlusion").toBool(false));
    const auto& volume = m_context.document().volume();
    QStringList problems;
    if (volume && state.contains("strokes")) {
        QString why;
        if (auto mask = StrokeMask::fromJson(state.value("strokes").toObject(), volume->dimensions(), &why))
            m_strokes = std::move(*mask);
        else
            problems << why;
    }
    if (state.contains("model")) {
        QString why;
        if (auto model = ClassifierModel::fromJson(state.value("model").toObject(), &why))
            m_model = std::move(*model);
        else
            problems << why;
    }
    m_status->setText(problems.join(QLatin1Char(' ')));
    updateOverlay();
    updateCounts();
    updateButtons();
}

}  // namespace tfd::paint
