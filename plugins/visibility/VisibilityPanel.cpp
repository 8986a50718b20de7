#include "VisibilityPanel.h"

#include "tfd/Document.h"
#include "tfd/InteractionState.h"
#include "tfd/JobRunner.h"
#include "tfd/Occlusion.h"
#include "tfd/TransferFunction1D.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QSpinBox>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>

namespace tfd::visibility {

namespace {

// Searches measure at this size: a stated fraction of a view (a 512 x 512 view: a quarter per axis),
// enough to rank candidates, small enough for 30 of them in about a second on ch2.
constexpr int kSearchPixels = 128;

QString percent(double share) { return QStringLiteral("%1 %").arg(100.0 * share, 0, 'f', share < 0.1 ? 1 : 0); }

QString rangeText(const ValueRange& r) { return QStringLiteral("[%1, %2]").arg(r.min, 0, 'g', 5).arg(r.max, 0, 'g', 5); }

}  // namespace

VisibilityPanel::VisibilityPanel(PluginContext& context, QWidget* parent) : QWidget(parent), m_context(context) {
    auto* layout = new QVBoxLayout(this);
    m_summary = new QLabel(this);
    m_summary->setWordWrap(true);
    layout->addWidget(m_summary);
    m_ranges = new QTreeWidget(this);
    m_ranges->setObjectName(QStringLiteral("visibleRanges"));
    m_ranges->setHeaderLabels({tr("Range with opacity"), tr("Share of what is seen")});
    m_ranges->setRootIsDecorated(false);
    m_ranges->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_ranges->setToolTip(tr("Click a range to make it the target."));
    layout->addWidget(m_ranges, 1);

    auto* design = new QGroupBox(tr("Visibility-driven opacity"), this);
    auto* form = new QFormLayout(design);
    auto* rangeRow = new QHBoxLayout;
    m_low = new QDoubleSpinBox(design);
    m_high = new QDoubleSpinBox(design);
    m_low->setObjectName(QStringLiteral("targetLow"));
    m_high->setObjectName(QStringLiteral("targetHigh"));
    for (QDoubleSpinBox* box : {m_low, m_high}) {
        box->setRange(-1e9, 1e9);
        box->setDecimals(2);
    }
    m_useSelection = new QPushButton(tr("From the plot"), design);
    m_useSelection->setToolTip(tr("The interval selected on the 1D editor's plot"));
    rangeRow->addWidget(m_low);
    rangeRow->addWidget(m_high);
    rangeRow->addWidget(m_useSelection);
    form->addRow(tr("Target range"), rangeRow);
    auto* buttons = new QHBoxLayout;
    m_makeVisible = new QPushButton(tr("Make visible"), design);
    m_makeVisible->setObjectName(QStringLiteral("makeVisible"));
    m_makeVisible->setToolTip(tr("Lower the opacity of what hides the target range (and raise the target's if needed), keeping the TF's shape"));
    m_balance = new QPushButton(tr("Balance"), design);
    m_balance->setObjectName(QStringLiteral("balance"));
    m_balance->setToolTip(tr("Scale each range with opacity so each takes an equal share of what is seen"));
    buttons->addWidget(m_makeVisible);
    buttons->addWidget(m_balance);
    form->addRow(buttons);
    m_result = new QLabel(design);
    m_result->setObjectName(QStringLiteral("visibilityResult"));
    m_result->setWordWrap(true);
    form->addRow(m_result);
    layout->addWidget(design);

    auto* spectrum = new QGroupBox(tr("Occlusion spectrum"), this);
    auto* sform = new QFormLayout(spectrum);
    m_radius = new QSpinBox(spectrum);
    m_radius->setRange(1, 32);
    m_radius->setValue(4);
    m_radius->setSuffix(tr(" voxels"));
    sform->addRow(tr("Radius"), m_radius);
    m_occlusion = new QPushButton(tr("Compute occlusion"), spectrum);
    m_occlusion->setObjectName(QStringLiteral("computeOcclusion"));
    m_occlusion->setToolTip(tr(
        "Each voxel's mean occupancy within the radius: offered as the 2D designer's second axis (value x occlusion) and as a SOM signature element"));
    sform->addRow(m_occlusion);
    m_occlusionStatus = new QLabel(spectrum);
    m_occlusionStatus->setWordWrap(true);
    sform->addRow(m_occlusionStatus);
    layout->addWidget(spectrum);

    InteractionState& interaction = m_context.interaction();
    connect(&interaction, &InteractionState::viewVisibilityChanged, this, &VisibilityPanel::showShares);
    connect(&m_context.document(), &Document::transferFunctionChanged, this, &VisibilityPanel::showShares);
    connect(&interaction, &InteractionState::selectedRangeChanged, this, [this] {
        if (const auto& r = m_context.interaction().selectedRange()) setTarget(*r);
        updateButtons();
    });
    connect(&interaction, &InteractionState::makeVisibleRequested, this, [this](ValueRange r) {
        setTarget(r);
        makeVisible();
    });
    connect(m_useSelection, &QPushButton::clicked, this, [this] {
        if (const auto& r = m_context.interaction().selectedRange()) setTarget(*r);
    });
    connect(m_ranges, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
        setTarget({item->data(0, Qt::UserRole).toDouble(), item->data(0, Qt::UserRole + 1).toDouble()});
    });
    connect(m_makeVisible, &QPushButton::clicked, this, &VisibilityPanel::makeVisible);
    connect(m_balance, &QPushButton::clicked, this, &VisibilityPanel::balance);
    connect(m_occlusion, &QPushButton::clicked, this, &VisibilityPanel::computeOcclusion);
    connect(&m_context.document(), &Document::volumeChanged, this, [this] {
        m_last.reset();
        m_result->clear();
        m_occlusionStatus->clear();
        if (const auto& v = m_context.document().volume()) {
            const ValueRange r = v->primary().range();
            for (QDoubleSpinBox* box : {m_low, m_high}) box->setSingleStep(std::max(r.span() / 200.0, 1e-3));
            setTarget({r.min + 0.6 * r.span(), r.max});
        }
        showShares();
    });
    if (const auto& v = m_context.document().volume())
        setTarget({v->primary().range().min + 0.6 * v->primary().range().span(), v->primary().range().max});
    showShares();
}

void VisibilityPanel::setTarget(ValueRange range) {
    if (range.max < range.min) std::swap(range.min, range.max);
    m_low->setValue(range.min);
    m_high->setValue(range.max);
}

ValueRange VisibilityPanel::target() const { return {std::min(m_low->value(), m_high->value()), std::max(m_low->value(), m_high->value())}; }

void VisibilityPanel::updateButtons() {
    const Document& doc = m_context.document();
    const bool ready = doc.volume() && !m_busy;
    m_makeVisible->setEnabled(ready);
    m_balance->setEnabled(ready);
    m_occlusion->setEnabled(ready);
    m_useSelection->setEnabled(m_context.interaction().selectedRange().has_value());
}

void VisibilityPanel::showShares() {
    m_ranges->clear();
    updateButtons();
    const auto histogram = m_context.interaction().viewVisibility();
    const Document& doc = m_context.document();
    if (!doc.volume()) {
        m_summary->setText(tr("Open a volume to see what its rendering is made of."));
        return;
    }
    if (!histogram || histogram->isEmpty()) {
        m_summary->setText(tr("The view's visibility is measured after each full frame."));
        return;
    }
    const double covered = histogram->pixels.isEmpty()
                               ? 0.0
                               : histogram->accumulatedAlpha / (double(histogram->pixels.width()) * histogram->pixels.height());
    m_summary->setText(tr("The view (%1 x %2 rays) is %3 opaque. What it shows, by %4:")
                           .arg(histogram->pixels.width())
                           .arg(histogram->pixels.height())
                           .arg(percent(covered), histogram->xLabel));
    if (histogram->isTwoDimensional()) return;
    // The TF's own 1D form when it has one (this runs on every edit of a drag); another kind's
    // 1D table only then.
    std::unique_ptr<TransferFunction1D> converted;
    const TransferFunction1D* tf = doc.transferFunction1D();
    if (!tf) {
        const ClassifyContext classify{*doc.volume(), &doc.derived()};
        converted = doc.transferFunction().toOneDimensional(&classify);
        tf = converted.get();
    }
    if (!tf) return;
    for (const VisibleRange& r : sharesOf(*histogram, opaqueRanges(*tf))) {
        auto* item = new QTreeWidgetItem(m_ranges, {rangeText(r.range), percent(r.share)});
        item->setData(0, Qt::UserRole, r.range.min);
        item->setData(0, Qt::UserRole + 1, r.range.max);
        const Rgba c = tf->evaluate(0.5 * (r.range.min + r.range.max));
        item->setData(0, Qt::DecorationRole, QColor::fromRgbF(c.r, c.g, c.b));
    }
}

void VisibilityPanel::makeVisible() { run(false); }
void VisibilityPanel::balance() { run(true); }

void VisibilityPanel::run(bool balancing) {
    Document& doc = m_context.document();
    if (!doc.volume() || m_busy) return;
    const ClassifyContext classify{*doc.volume(), &doc.derived()};
    std::shared_ptr<const TransferFunction1D> tf = doc.transferFunction().toOneDimensional(&classify);
    if (!tf) {
        m_result->setText(tr("Visibility-driven opacity edits 1D TFs; a %1 TF has none over this volume.").arg(doc.transferFunction().kind()));
        return;
    }
    VisibilityOptions options;
    options.size = QSize(kSearchPixels, kSearchPixels);
    VisibilityEvaluator evaluate = m_context.renderer().visibilityEvaluator(options);
    const ValueRange goal = target();
    auto result = std::make_shared<std::optional<VisibilityDesign>>();
    auto problem = std::make_shared<QString>();
    m_busy = true;
    updateButtons();
    m_result->setText(balancing ? tr("Balancing...") : tr("Searching for the opacity that shows %1...").arg(rangeText(goal)));
    const auto volume = doc.volume();
    m_context.jobs().submit(
        balancing ? tr("Balance visibility") : tr("Make visible"),
        [tf, evaluate, goal, balancing, result, problem](JobControl& control) {
            *result = balancing ? tfd::visibility::balance(*tf, evaluate, &control, problem.get())
                                : tfd::visibility::makeVisible(*tf, goal, evaluate, &control, problem.get());
        },
        [self = QPointer<VisibilityPanel>(this), result, problem, balancing, goal, volume](const JobOutcome& outcome) {
            if (!self) return;
            self->m_busy = false;
            self->updateButtons();
            Document& d = self->m_context.document();
            if (outcome.status != JobOutcome::Status::Finished || !*result || d.volume() != volume) {
                self->m_result->setText(outcome.status == JobOutcome::Status::Cancelled ? tr("Cancelled.")
                                        : !outcome.error.isEmpty()                      ? outcome.error
                                                                                        : *problem);
                return;
            }
            const VisibilityDesign& design = **result;
            self->m_last = design;
            const QString label = balancing ? tr("Balance visibility") : tr("Make %1 visible").arg(rangeText(goal));
            // One undo step: the edit and its history snapshot.
            QUndoStack& undo = self->m_context.undoStack();
            undo.beginMacro(label);
            d.editTransferFunction(std::make_unique<TransferFunction1D>(design.tf), label);
            d.saveToHistory(self->m_context.renderer().snapshot(QSize(160, 160)), label);
            undo.endMacro();
            if (balancing) {
                QStringList shares;
                for (const VisibleRange& r : design.rangesAfter) shares << percent(r.share);
                self->m_result->setText(tr("Spread from even: %1 before, %2 after. Shares now %3.")
                                            .arg(design.before, 0, 'f', 2)
                                            .arg(design.after, 0, 'f', 2)
                                            .arg(shares.join(QStringLiteral(", "))));
            } else {
                self->m_result->setText(tr("Share of %1: %2 before, %3 after.").arg(rangeText(goal), percent(design.before), percent(design.after)));
            }
            emit self->designed();
        });
}

void VisibilityPanel::computeOcclusion() {
    Document& doc = m_context.document();
    const auto volume = doc.volume();
    if (!volume || m_busy) return;
    derived::OcclusionParameters p;
    p.field = doc.activeField();
    p.radius = m_radius->value();
    DerivedData* store = &doc.derived();
    m_busy = true;
    updateButtons();
    m_occlusionStatus->setText(tr("Computing occlusion (radius %1)...").arg(p.radius));
    m_context.jobs().submit(
        tr("Occlusion field"), [store, volume, p](JobControl& c) { derived::occlusion(store, volume, p, &c); },
        [self = QPointer<VisibilityPanel>(this), p](const JobOutcome& outcome) {
            if (!self) return;
            self->m_busy = false;
            self->updateButtons();
            if (outcome.status != JobOutcome::Status::Finished) {
                self->m_occlusionStatus->setText(outcome.status == JobOutcome::Status::Cancelled ? tr("Cancelled.") : outcome.error);
                return;
            }
            self->m_occlusionStatus->setText(
                tr("Occlusion (radius %1) is ready: choose \"occlusion\" as the 2D designer's second attribute, or a SOM signature element. "
                   "It is saved with the session.")
                    .arg(p.radius));
            emit self->occlusionComputed();
        });
}

QJsonObject VisibilityPanel::saveState() const { return {{"radius", m_radius->value()}, {"low", m_low->value()}, {"high", m_high->value()}}; }

void VisibilityPanel::restoreState(const QJsonObject& state) {
    if (state.contains("radius")) m_radius->setValue(state.value("radius").toInt(4));
    if (state.contains("low") && state.contains("high")) setTarget({state.value("low").toDouble(), state.value("high").toDouble()});
}

}  // namespace tfd::visibility
