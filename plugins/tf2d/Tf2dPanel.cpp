#include "Tf2dPanel.h"

#include "WidgetVisibility.h"

#include "tfd/JobRunner.h"

#include <QBoxLayout>
#include <QColorDialog>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QResizeEvent>
#include <QStandardItemModel>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>

namespace tfd::tf2d {

namespace {

using tf2d::Attribute;
using tf2d::TransferFunction2D;
using tf2d::Widget;
using Shape = Widget::Shape;

enum Pair { ValueGradient = 0, ValueSecond = 1, TwoFields = 2, ValueOcclusion = 3 };

QString pairKey(const TransferFunction2D& tf) { return QStringLiteral("%1|%2|%3").arg(tf.field()).arg(tf.x().name(), tf.y().name()); }

}  // namespace

Tf2dPanel::Tf2dPanel(PluginContext& context, QWidget* parent) : QWidget(parent), m_context(context) {
    setObjectName(QStringLiteral("tf2dPanel"));
    auto* layout = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    m_pair = new QComboBox(this);
    m_pair->setObjectName(QStringLiteral("tf2dAttributes"));
    m_pair->addItems({tr("Value × gradient magnitude"), tr("Value × second derivative"), tr("Field × field"), tr("Value × occlusion")});
    m_pair->setItemData(
        ValueOcclusion,
        tr("The occlusion spectrum: each voxel's mean occupancy around it (computed in the background; the Visibility designer sets its radius)"),
        Qt::ToolTipRole);
    m_fieldA = new QComboBox(this);
    m_fieldA->setObjectName(QStringLiteral("tf2dFieldA"));
    m_fieldB = new QComboBox(this);
    m_fieldB->setObjectName(QStringLiteral("tf2dFieldB"));
    m_shape = new QComboBox(this);
    m_shape->setObjectName(QStringLiteral("tf2dShape"));
    m_shape->addItems({tr("Triangle"), tr("Rectangle"), tr("Gaussian")});
    m_shape->setToolTip(tr("The shape a double-click on the histogram adds"));
    m_new = new QPushButton(tr("New 2D TF"), this);
    m_new->setObjectName(QStringLiteral("tf2dNew"));
    m_new->setToolTip(tr("Make the active transfer function an empty 2D TF over these attributes"));
    m_delete = new QPushButton(tr("Delete"), this);
    auto* fit = new QPushButton(tr("Fit"), this);
    m_makeVisible = new QPushButton(tr("Make visible"), this);
    m_makeVisible->setObjectName(QStringLiteral("tf2dMakeVisible"));
    m_makeVisible->setToolTip(
        tr("Lower the opacity of the widgets that hide the selected one (and raise its own if needed), keeping every "
           "widget's place and shape"));
    top->addWidget(new QLabel(tr("Attributes"), this));
    top->addWidget(m_pair);
    top->addWidget(m_fieldA);
    top->addWidget(m_fieldB);
    top->addSpacing(8);
    top->addWidget(new QLabel(tr("Add"), this));
    top->addWidget(m_shape);
    top->addStretch();
    for (QPushButton* b : {m_new, m_delete, fit, m_makeVisible}) top->addWidget(b);
    layout->addLayout(top);
    m_view = new Histogram2DView(&context.document(), &context.interaction(), this);
    // The histogram and the numbers side by side in a wide dock (the bottom one), stacked in a
    // narrow one: the histogram keeps the height either way.
    m_body = new QBoxLayout(QBoxLayout::TopToBottom);
    m_body->addWidget(m_view, 1);
    layout->addLayout(m_body, 1);

    m_editor = new QWidget(this);
    m_editorRow = new QBoxLayout(QBoxLayout::LeftToRight, m_editor);
    m_editorRow->setContentsMargins(0, 0, 0, 0);
    m_form = new QFormLayout;
    m_numberGrid = new QGridLayout;
    QGridLayout* numbers = m_numberGrid;
    for (int k = 0; k < 6; ++k) {
        m_numberLabels[k] = new QLabel(m_editor);
        m_numbers[k] = new QDoubleSpinBox(m_editor);
        m_numbers[k]->setRange(-1e9, 1e9);
        m_numbers[k]->setDecimals(3);
        m_numbers[k]->setKeyboardTracking(false);
        numbers->addWidget(m_numberLabels[k], k / 3, (k % 3) * 2);
        numbers->addWidget(m_numbers[k], k / 3, (k % 3) * 2 + 1);
        connect(m_numbers[k], &QDoubleSpinBox::valueChanged, this, [this] { editSelected(); });
    }
    m_opacity = new QDoubleSpinBox(m_editor);
    m_opacity->setObjectName(QStringLiteral("tf2dOpacity"));
    m_opacity->setRange(0.0, 1.0);
    m_opacity->setSingleStep(0.05);
    m_falloff = new QDoubleSpinBox(m_editor);
    m_falloff->setRange(0.0, 1.0);
    m_falloff->setSingleStep(0.05);
    m_falloff->setToolTip(tr("The part of the widget's half size over which its opacity ramps up from the edge"));
    m_colour = new QToolButton(m_editor);
    m_colour->setToolTip(tr("The widget's colour"));
    for (QDoubleSpinBox* b : {m_opacity, m_falloff}) {
        b->setKeyboardTracking(false);
        connect(b, &QDoubleSpinBox::valueChanged, this, [this] { editSelected(); });
    }
    m_form->addRow(tr("Opacity"), m_opacity);
    m_form->addRow(tr("Falloff"), m_falloff);
    m_form->addRow(tr("Colour"), m_colour);
    m_editorRow->addLayout(numbers, 3);
    m_editorRow->addLayout(m_form, 1);
    m_editorRow->addStretch(0);
    m_body->addWidget(m_editor, 0, Qt::AlignTop);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("tf2dStatus"));
    m_status->setWordWrap(true);
    layout->addWidget(m_status);

    connect(m_new, &QPushButton::clicked, this, &Tf2dPanel::startNew);
    connect(m_delete, &QPushButton::clicked, m_view, &Histogram2DView::removeSelected);
    connect(fit, &QPushButton::clicked, m_view, &Histogram2DView::fitToHistogram);
    connect(m_makeVisible, &QPushButton::clicked, this, [this] { makeSelectedVisible(); });
    connect(m_shape, &QComboBox::currentIndexChanged, this, [this](int i) {
        m_view->setShape(i == 0 ? Shape::Triangle : i == 1 ? Shape::Rectangle : Shape::Gaussian);
    });
    for (QComboBox* c : {m_pair, m_fieldA, m_fieldB}) connect(c, &QComboBox::activated, this, [this] { applyAttributes(); });
    connect(m_colour, &QToolButton::clicked, this, [this] {
        const auto* tf = current();
        const int s = m_view->selected();
        if (!tf || s < 0 || s >= int(tf->widgets().size())) return;
        const Rgba c0 = tf->widgets()[std::size_t(s)].colour;
        const QColor c = QColorDialog::getColor(QColor::fromRgbF(c0.r, c0.g, c0.b), this, tr("Widget Colour"));
        if (!c.isValid()) return;
        std::vector<Widget> widgets = tf->widgets();
        widgets[std::size_t(s)].colour = {float(c.redF()), float(c.greenF()), float(c.blueF()), c0.a};
        auto edited = std::make_unique<TransferFunction2D>(*tf);
        edited->setWidgets(std::move(widgets));
        m_context.document().editTransferFunction(std::move(edited), tr("Widget colour"));
    });
    connect(m_view, &Histogram2DView::selectionChanged, this, &Tf2dPanel::showSelected);
    connect(m_view, &Histogram2DView::hoverChanged, m_status, &QLabel::setText);
    Document& doc = m_context.document();
    connect(&doc, &Document::volumeChanged, this, [this] {
        fillFieldChoices();
        m_view->setHistogram(nullptr);
        m_histogramVolume.reset();
        requestHistogram();
    });
    connect(&doc, &Document::transferFunctionChanged, this, &Tf2dPanel::onTfChanged);
    fillFieldChoices();
    onTfChanged();
    requestHistogram();
}

const TransferFunction2D* Tf2dPanel::current() const { return dynamic_cast<const TransferFunction2D*>(&m_context.document().transferFunction()); }

void Tf2dPanel::fillFieldChoices() {
    const auto& volume = m_context.document().volume();
    const int n = volume ? volume->fieldCount() : 0;
    for (QComboBox* c : {m_fieldA, m_fieldB}) {
        const QSignalBlocker block(c);
        c->clear();
        for (int f = 0; f < n; ++f) c->addItem(volume->field(f).name().isEmpty() ? tr("field %1").arg(f) : volume->field(f).name());
    }
    if (n > 1) m_fieldB->setCurrentIndex(1);
    m_fieldA->setVisible(n > 1);
    m_fieldB->setVisible(n > 1 && m_pair->currentIndex() == TwoFields);
    // Two fields need a multivariate volume.
    auto* model = qobject_cast<QStandardItemModel*>(m_pair->model());
    if (model) model->item(TwoFields)->setEnabled(n > 1);
}

TransferFunction2D Tf2dPanel::fromChoices() const {
    TransferFunction2D tf;
    const int a = std::max(0, m_fieldA->currentIndex()), b = std::max(0, m_fieldB->currentIndex());
    tf.setField(a);
    if (m_pair->currentIndex() == TwoFields)
        tf.setAttributes({Attribute::Kind::Field, a}, {Attribute::Kind::Field, b});
    else
        tf.setAttributes({Attribute::Kind::Value, 0}, {m_pair->currentIndex() == ValueSecond      ? Attribute::Kind::SecondDerivative
                                                       : m_pair->currentIndex() == ValueOcclusion ? Attribute::Kind::Occlusion
                                                                                                  : Attribute::Kind::GradientMagnitude,
                                                       0});
    return tf;
}

void Tf2dPanel::startNew() {
    if (!m_context.document().volume()) return;
    auto tf = std::make_unique<TransferFunction2D>(fromChoices());
    // Gaussians turn in the histogram's proportions.
    if (const auto& h = m_view->histogram(); h && h->xAttribute == tf->x() && h->yAttribute == tf->y()) tf->setAspect(h->y.span() / h->x.span());
    m_context.document().editTransferFunction(std::move(tf), tr("New 2D TF"));
}

void Tf2dPanel::applyAttributes() {
    m_fieldB->setVisible(m_fieldA->count() > 1 && m_pair->currentIndex() == TwoFields);
    // A 2D TF that is active changes its attributes (one edit); otherwise only the histogram.
    if (const auto* tf = current()) {
        const TransferFunction2D choice = fromChoices();
        if (!(choice.x() == tf->x()) || !(choice.y() == tf->y()) || choice.field() != tf->field()) {
            auto edited = std::make_unique<TransferFunction2D>(*tf);
            edited->setField(choice.field());
            edited->setAttributes(choice.x(), choice.y());
            m_context.document().editTransferFunction(std::move(edited), tr("2D TF attributes"));
        }
    }
    refreshHistogram();
}

void Tf2dPanel::updateButtons() {
    const auto* tf = current();
    const int s = m_view->selected();
    m_delete->setEnabled(tf);
    m_makeVisible->setEnabled(tf && s >= 0 && s < int(tf->widgets().size()) && m_searchJob == 0);
}

int Tf2dPanel::makeSelectedVisible() {
    Document& doc = m_context.document();
    const auto* tf = current();
    const int target = m_view->selected();
    const auto volume = doc.volume();
    if (!tf || !volume || m_searchJob != 0 || target < 0 || target >= int(tf->widgets().size())) return 0;
    const auto x = tf->rangeOf(tf->x(), *volume, &doc.derived()), y = tf->rangeOf(tf->y(), *volume, &doc.derived());
    if (!x || !y) {
        m_status->setText(tr("The attributes' data is not computed yet; try again when the view has drawn this TF."));
        return 0;
    }
    VisibilityOptions options;
    options.size = QSize(128, 128);  // as the 1D search measures (the Visibility designer)
    const VisibilityEvaluator evaluate = m_context.renderer().visibilityEvaluator(options);
    auto result = std::make_shared<std::optional<WidgetVisibilityDesign>>();
    auto problem = std::make_shared<QString>();
    const TransferFunction2D start = *tf;
    m_status->setText(tr("Searching for the opacities that show widget %1...").arg(target + 1));
    m_searchJob = m_context.jobs().submit(
        tr("Make visible"),
        [start, target, x = *x, y = *y, evaluate, result, problem](JobControl& control) {
            *result = makeWidgetVisible(start, target, x, y, evaluate, &control, problem.get());
        },
        [self = QPointer<Tf2dPanel>(this), result, problem, target, volume, start](const JobOutcome& outcome) {
            if (!self) return;
            self->m_searchJob = 0;
            self->updateButtons();
            Document& d = self->m_context.document();
            if (outcome.status != JobOutcome::Status::Finished || !*result || d.volume() != volume) {
                self->m_status->setText(outcome.status == JobOutcome::Status::Cancelled ? tr("Cancelled.")
                                        : !outcome.error.isEmpty()                      ? outcome.error
                                                                                        : *problem);
                return;
            }
            if (!d.transferFunction().equals(start)) {
                // Edited meanwhile: the user's edit stands, the search's result is dropped.
                self->m_status->setText(tr("The TF changed during the search; nothing was applied."));
                return;
            }
            const WidgetVisibilityDesign& design = **result;
            const QString label = tr("Make widget %1 visible").arg(target + 1);
            // One undo step: the edit and its history snapshot.
            QUndoStack& undo = self->m_context.undoStack();
            undo.beginMacro(label);
            d.editTransferFunction(std::make_unique<TransferFunction2D>(design.tf), label);
            d.saveToHistory(self->m_context.renderer().snapshot(QSize(160, 160)), label);
            undo.endMacro();
            self->m_view->select(target);
            self->m_status->setText(tr("Share of widget %1: %2 % before, %3 % after (%4 views measured).")
                                        .arg(target + 1)
                                        .arg(100.0 * design.before, 0, 'f', 1)
                                        .arg(100.0 * design.after, 0, 'f', 1)
                                        .arg(design.evaluations));
        });
    updateButtons();
    return m_searchJob;
}

void Tf2dPanel::onTfChanged() {
    const auto* tf = current();
    updateButtons();
    if (tf) {
        // The choices follow the active 2D TF (undo, a session, an imported file).
        const QSignalBlocker b1(m_pair), b2(m_fieldA), b3(m_fieldB);
        m_pair->setCurrentIndex(tf->x().kind == Attribute::Kind::Field              ? TwoFields
                                : tf->y().kind == Attribute::Kind::SecondDerivative ? ValueSecond
                                : tf->y().kind == Attribute::Kind::Occlusion        ? ValueOcclusion
                                                                                    : ValueGradient);
        m_fieldA->setCurrentIndex(tf->x().kind == Attribute::Kind::Field ? tf->x().field : tf->field());
        if (tf->y().kind == Attribute::Kind::Field) m_fieldB->setCurrentIndex(tf->y().field);
        if (pairKey(*tf) != m_histogramKey) refreshHistogram();
    }
    showSelected();
}

int Tf2dPanel::refreshHistogram() {
    Document& doc = m_context.document();
    const auto volume = doc.volume();
    if (!volume) return 0;
    if (!onScreen()) {
        watchDock();
        m_histogramDeferred = true;
        return 0;
    }
    m_histogramDeferred = false;
    const TransferFunction2D attributes = current() ? *current() : fromChoices();
    const QString key = pairKey(attributes);
    if (volume == m_histogramVolume && key == m_histogramKey && m_view->histogram()) return 0;
    m_histogramVolume = volume;
    m_histogramKey = key;
    m_context.jobs().cancel(m_job);
    const int generation = ++m_generation;
    m_status->setText(tr("Computing the joint histogram..."));
    auto result = std::make_shared<std::shared_ptr<const tf2d::Histogram2D>>();
    m_job = m_context.jobs().submit(
        tr("2D histogram"),
        [volume, store = &doc.derived(), attributes, result](JobControl& control) {
            *result = std::make_shared<const tf2d::Histogram2D>(tf2d::Histogram2D::compute(volume, store, attributes, 256, 256, &control));
        },
        [self = QPointer<Tf2dPanel>(this), result, generation](const JobOutcome& outcome) {
            if (!self || generation != self->m_generation) return;
            self->m_job = 0;
            if (outcome.status != JobOutcome::Status::Finished) {
                if (outcome.status == JobOutcome::Status::Failed) self->m_status->setText(outcome.error);
                return;
            }
            self->m_view->setHistogram(*result);
            self->m_status->setText(tr("%1 x %2 over %3 voxels: double-click to add a widget.")
                                        .arg((*result)->xAttribute.name(), (*result)->yAttribute.name())
                                        .arg(self->m_context.document().volume() ? self->m_context.document().volume()->voxelCount() : 0));
        });
    return m_job;
}

void Tf2dPanel::showSelected() {
    const auto* tf = current();
    const int s = m_view->selected();
    const bool has = tf && s >= 0 && s < int(tf->widgets().size());
    m_editor->setEnabled(has);
    updateButtons();
    if (!has) return;
    m_showing = true;
    const Widget& w = tf->widgets()[std::size_t(s)];
    const QString x = tf->x().name(), y = tf->y().name();
    QStringList labels;
    std::vector<double> values;
    if (w.shape == Shape::Rectangle) {
        labels = {tr("%1 from").arg(x), tr("%1 to").arg(x), QString(), tr("%1 from").arg(y), tr("%1 to").arg(y), QString()};
        values = {w.x0, w.x1, 0, w.y0, w.y1, 0};
    } else if (w.shape == Shape::Triangle) {
        labels = {tr("apex %1").arg(x), tr("half width"), QString(), tr("%1 from").arg(y), tr("%1 to").arg(y), QString()};
        values = {w.centreX, w.halfWidth, 0, w.y0, w.y1, 0};
    } else {
        labels = {tr("centre %1").arg(x), tr("sigma %1").arg(x), tr("angle"), tr("centre %1").arg(y), tr("sigma %1").arg(y), QString()};
        values = {w.centreX, w.sigmaX, w.angleDegrees, w.centreY, w.sigmaY, 0};
    }
    for (int k = 0; k < 6; ++k) {
        m_numberLabels[k]->setText(labels[k]);
        m_numberLabels[k]->setVisible(!labels[k].isEmpty());
        m_numbers[k]->setVisible(!labels[k].isEmpty());
        m_numbers[k]->setValue(values[std::size_t(k)]);
    }
    m_opacity->setValue(w.colour.a);
    m_falloff->setValue(w.falloff);
    m_falloff->setEnabled(w.shape != Shape::Gaussian);
    QPixmap swatch(16, 16);
    swatch.fill(QColor::fromRgbF(w.colour.r, w.colour.g, w.colour.b));
    m_colour->setIcon(QIcon(swatch));
    m_showing = false;
}

void Tf2dPanel::editSelected() {
    const auto* tf = current();
    const int s = m_view->selected();
    if (m_showing || !tf || s < 0 || s >= int(tf->widgets().size())) return;
    Widget w = tf->widgets()[std::size_t(s)];
    const double v[6] = {m_numbers[0]->value(), m_numbers[1]->value(), m_numbers[2]->value(),
                         m_numbers[3]->value(), m_numbers[4]->value(), m_numbers[5]->value()};
    if (w.shape == Shape::Rectangle)
        w.x0 = std::min(v[0], v[1]), w.x1 = std::max(v[0], v[1]), w.y0 = std::min(v[3], v[4]), w.y1 = std::max(v[3], v[4]);
    else if (w.shape == Shape::Triangle)
        w.centreX = v[0], w.halfWidth = std::max(v[1], 1e-9), w.y0 = std::max(0.0, v[3]), w.y1 = std::max(v[4], w.y0 + 1e-9);
    else
        w.centreX = v[0], w.sigmaX = std::max(v[1], 1e-9), w.angleDegrees = v[2], w.centreY = v[3], w.sigmaY = std::max(v[4], 1e-9);
    w.colour.a = float(m_opacity->value());
    w.falloff = float(m_falloff->value());
    if (w == tf->widgets()[std::size_t(s)]) return;
    std::vector<Widget> widgets = tf->widgets();
    widgets[std::size_t(s)] = w;
    auto edited = std::make_unique<TransferFunction2D>(*tf);
    edited->setWidgets(std::move(widgets));
    m_context.document().editTransferFunction(std::move(edited), tr("Edit widget"));
}

QJsonObject Tf2dPanel::saveState() const {
    return {{"pair", m_pair->currentIndex()},
            {"fieldA", m_fieldA->currentIndex()},
            {"fieldB", m_fieldB->currentIndex()},
            {"shape", m_shape->currentIndex()}};
}

void Tf2dPanel::restoreState(const QJsonObject& state) {
    if (state.isEmpty()) return;
    m_pair->setCurrentIndex(std::clamp(state.value("pair").toInt(), 0, int(ValueOcclusion)));
    if (state.value("fieldA").toInt() < m_fieldA->count()) m_fieldA->setCurrentIndex(state.value("fieldA").toInt());
    if (state.value("fieldB").toInt() < m_fieldB->count()) m_fieldB->setCurrentIndex(state.value("fieldB").toInt());
    m_shape->setCurrentIndex(std::clamp(state.value("shape").toInt(), 0, 2));
    onTfChanged();
    requestHistogram();
}

void Tf2dPanel::watchDock() {
    // A tab behind another in a dock stays "visible" to Qt with nothing of it on screen, and
    // coming to the front shows it no event: the dock says when its tab does.
    if (m_dockWatched) return;
    for (QWidget* w = parentWidget(); w; w = w->parentWidget())
        if (auto* dock = qobject_cast<QDockWidget*>(w)) {
            m_dockWatched = true;
            connect(dock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
                if (visible && m_histogramDeferred) requestHistogram();
            });
            return;
        }
}

void Tf2dPanel::requestHistogram() {
    watchDock();
    // Once the event loop turns: the window's start-up shows every tab of a dock (and a volume may
    // open meanwhile) before the current tab is raised.
    m_histogramDeferred = true;
    QTimer::singleShot(0, this, [this] {
        watchDock();  // the panel may have been put in its dock meanwhile
        if (m_histogramDeferred && onScreen()) refreshHistogram();
    });
}

bool Tf2dPanel::onScreen() const { return isVisible() && !visibleRegion().isEmpty(); }

void Tf2dPanel::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    if (m_histogramDeferred) requestHistogram();
}

void Tf2dPanel::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    const bool side = width() >= 2 * std::max(1, height()) && width() >= 900;
    if (side == (m_body->direction() == QBoxLayout::LeftToRight)) return;
    m_body->setDirection(side ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom);
    // Beside the histogram: two numbers per row (three rows, as low as the histogram may be);
    // under it: three.
    const int columns = side ? 2 : 3;
    for (int k = 0; k < 6; ++k) {
        m_numberGrid->removeWidget(m_numberLabels[k]);
        m_numberGrid->removeWidget(m_numbers[k]);
        m_numberGrid->addWidget(m_numberLabels[k], k / columns, (k % columns) * 2);
        m_numberGrid->addWidget(m_numbers[k], k / columns, (k % columns) * 2 + 1);
    }
}

}  // namespace tfd::tf2d
