#include "ManualEditorPanel.h"

#include <optional>

#include "tfd/ColourMaps.h"
#include "tfd/PluginInterface.h"
#include "tfd/Presets.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QPointer>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

namespace tfd::manual {

ManualEditorPanel::ManualEditorPanel(Document* document, InteractionState* interaction, PluginContext* context, QWidget* parent)
    : QWidget(parent),
      m_doc(document),
      m_context(context),
      m_plot(new TransferFunctionPlot(document, interaction, this)),
      m_presets(new QComboBox(this)),
      m_value(new QDoubleSpinBox(this)),
      m_opacity(new QDoubleSpinBox(this)),
      m_colour(new QToolButton(this)),
      m_scale(new QDoubleSpinBox(this)),
      m_hover(new QLabel(this)) {
    setObjectName(QStringLiteral("manualEditorPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);

    // Tools.
    auto* tools = new QHBoxLayout;
    auto* points = new QToolButton(this);
    points->setText(tr("Points"));
    points->setObjectName(QStringLiteral("pointsModeButton"));
    points->setToolTip(tr("Add, move and remove control points"));
    auto* draw = new QToolButton(this);
    draw->setText(tr("Draw"));
    draw->setObjectName(QStringLiteral("drawModeButton"));
    draw->setToolTip(tr("Draw the opacity curve with the mouse"));
    for (QToolButton* b : {points, draw}) b->setCheckable(true);
    points->setChecked(true);
    auto* modes = new QButtonGroup(this);
    modes->addButton(points);
    modes->addButton(draw);
    connect(points, &QToolButton::toggled, this, [this](bool on) {
        if (on) m_plot->setMode(TransferFunctionPlot::Mode::Points);
    });
    connect(draw, &QToolButton::toggled, this, [this](bool on) {
        if (on) m_plot->setMode(TransferFunctionPlot::Mode::Draw);
    });

    auto* log = new QCheckBox(tr("Log histogram"), this);
    log->setChecked(true);
    connect(log, &QCheckBox::toggled, m_plot, &TransferFunctionPlot::setLogHistogram);
    auto* visibility = new QCheckBox(tr("Visibility"), this);
    visibility->setObjectName(QStringLiteral("showVisibility"));
    visibility->setChecked(true);
    visibility->setToolTip(tr("Show what each value adds to the 3D view (its visibility histogram, orange)"));
    connect(visibility, &QCheckBox::toggled, m_plot, &TransferFunctionPlot::setShowVisibility);
    auto* fitData = new QToolButton(this);
    fitData->setText(tr("Fit data"));
    fitData->setToolTip(tr("Zoom to the values that hold 99.8% of the voxels"));
    connect(fitData, &QToolButton::clicked, m_plot, &TransferFunctionPlot::fitToData);
    auto* fitWindow = new QToolButton(this);
    fitWindow->setText(tr("Fit window"));
    fitWindow->setToolTip(tr("Show the transfer function's whole range"));
    connect(fitWindow, &QToolButton::clicked, m_plot, &TransferFunctionPlot::fitToWindow);

    auto* shapes = new QToolButton(this);
    shapes->setText(tr("Shape"));
    shapes->setToolTip(tr("Insert a shape over the selected interval (or the middle of the view)"));
    shapes->setPopupMode(QToolButton::InstantPopup);
    auto* shapeMenu = new QMenu(shapes);
    const std::pair<QString, manual::Shape> shapeList[] = {{tr("Triangle"), manual::Shape::Triangle},
                                                           {tr("Trapezoid"), manual::Shape::Trapezoid},
                                                           {tr("Ramp"), manual::Shape::Ramp},
                                                           {tr("Gaussian"), manual::Shape::Gaussian}};
    for (const auto& [label, shape] : shapeList) shapeMenu->addAction(label, this, [this, s = shape] { m_plot->insertShape(s, 0.6f); });
    shapes->setMenu(shapeMenu);

    auto* paint = new QToolButton(this);
    paint->setText(tr("Paint..."));
    paint->setToolTip(tr("Paint the selected interval with a colour (full at its centre, fading to its ends)"));
    connect(paint, &QToolButton::clicked, this, [this] {
        const QColor c = QColorDialog::getColor(Qt::red, this, tr("Interval Colour"));
        m_plot->paintInterval(c);
    });
    m_scale->setRange(0.05, 20.0);
    m_scale->setSingleStep(0.05);
    m_scale->setValue(1.25);
    m_scale->setPrefix(QStringLiteral("x"));
    m_scale->setToolTip(tr("Factor for the interval's opacities (Up/Down keys in the plot scale by 1.1)"));
    auto* scale = new QToolButton(this);
    scale->setText(tr("Scale"));
    connect(scale, &QToolButton::clicked, this, [this] { m_plot->scaleInterval(float(m_scale->value())); });
    auto* makeVisible = new QToolButton(this);
    makeVisible->setObjectName(QStringLiteral("makeIntervalVisible"));
    makeVisible->setText(tr("Make visible"));
    makeVisible->setToolTip(tr("Lower what hides the selected interval in the 3D view (the Visibility designer)"));
    connect(makeVisible, &QToolButton::clicked, this, [this, interaction] {
        if (const auto i = m_plot->interval(); i && interaction) interaction->requestMakeVisible({i->lo, i->hi});
    });
    for (QWidget* w :
         {static_cast<QWidget*>(paint), static_cast<QWidget*>(scale), static_cast<QWidget*>(m_scale), static_cast<QWidget*>(makeVisible)})
        w->setEnabled(false);
    connect(m_plot, &TransferFunctionPlot::selectionChanged, this, [this, paint, scale, makeVisible, interaction] {
        const bool has = m_plot->interval().has_value();
        paint->setEnabled(has);
        scale->setEnabled(has);
        m_scale->setEnabled(has);
        makeVisible->setEnabled(has && interaction);
    });

    m_presets->setObjectName(QStringLiteral("presetCombo"));
    m_presets->setIconSize(QSize(48, 36));
    m_presets->setToolTip(tr("Apply a preset transfer function"));
    connect(m_presets, &QComboBox::activated, this, [this](int index) {
        const QString id = m_presets->itemData(index).toString();
        if (!id.isEmpty()) applyPreset(id);
        m_presets->setCurrentIndex(0);
    });

    tools->addWidget(points);
    tools->addWidget(draw);
    tools->addSpacing(8);
    tools->addWidget(log);
    tools->addWidget(visibility);
    tools->addWidget(fitData);
    tools->addWidget(fitWindow);
    tools->addSpacing(8);
    tools->addWidget(shapes);
    tools->addWidget(paint);
    tools->addWidget(m_scale);
    tools->addWidget(scale);
    tools->addWidget(makeVisible);
    tools->addStretch();
    tools->addWidget(m_presets);
    layout->addLayout(tools);
    layout->addWidget(m_plot, 1);

    // Status and numeric entry of the selected point.
    auto* row = new QHBoxLayout;
    m_hover->setObjectName(QStringLiteral("hoverLabel"));
    m_hover->setMinimumWidth(300);
    connect(m_plot, &TransferFunctionPlot::hoverChanged, m_hover, &QLabel::setText);
    row->addWidget(m_hover, 1);
    m_value->setObjectName(QStringLiteral("pointValue"));
    m_value->setDecimals(2);
    m_value->setRange(-1e9, 1e9);
    m_opacity->setObjectName(QStringLiteral("pointOpacity"));
    m_opacity->setDecimals(3);
    m_opacity->setRange(0.0, 1.0);
    m_opacity->setSingleStep(0.01);
    m_colour->setObjectName(QStringLiteral("pointColour"));
    m_colour->setToolTip(tr("Colour of the selected point"));
    row->addWidget(new QLabel(tr("Value"), this));
    row->addWidget(m_value);
    row->addWidget(new QLabel(tr("Opacity"), this));
    row->addWidget(m_opacity);
    row->addWidget(m_colour);
    connect(m_value, &QDoubleSpinBox::editingFinished, this, &ManualEditorPanel::commitPointEditor);
    connect(m_opacity, &QDoubleSpinBox::editingFinished, this, &ManualEditorPanel::commitPointEditor);
    connect(m_colour, &QToolButton::clicked, this, [this] {
        const QColor c = QColorDialog::getColor(m_pointColour, this, tr("Control Point Colour"));
        if (!c.isValid()) return;
        m_pointColour = c;
        commitPointEditor();
    });
    layout->addLayout(row);

    connect(m_plot, &TransferFunctionPlot::selectionChanged, this, &ManualEditorPanel::refreshPointEditor);
    connect(m_doc, &Document::volumeChanged, this, &ManualEditorPanel::refreshPresets);
    // Presets preview over the field being worked on.
    connect(m_doc, &Document::viewStateChanged, this, [this] {
        if (m_doc->activeField() != m_presetField) refreshPresets();
    });
    refreshPointEditor();
    refreshPresets();
}

void ManualEditorPanel::applyPreset(const QString& id) {
    const auto& volume = m_doc->volume();
    if (!volume) return;
    if (id.startsWith(QLatin1String("colourmap:"))) {
        // A colour map recolours the TF being edited and keeps its opacity.
        const ColourMap* map = ColourMap::byId(id.mid(10));
        const TransferFunction1D* current = m_doc->transferFunction1D();
        if (!map || !current) return;
        m_doc->editTransferFunction(std::make_unique<TransferFunction1D>(recoloured(*current, *map)), tr("Colour map \"%1\"").arg(map->name));
        return;
    }
    std::optional<TfPreset> window;
    if (id.startsWith(QLatin1String("window:"))) {
        const int index = id.mid(7).toInt();
        if (index >= 0 && index < int(volume->windows.size()))
            window = TfPreset::fromWindow(volume->windows[std::size_t(index)], index, volume->invertedDisplay);
    }
    const TfPreset* preset = window ? &*window : TfPreset::byId(id);
    if (!preset) return;
    m_doc->editTransferFunction(std::make_unique<TransferFunction1D>(overActiveField(*preset)), tr("Apply preset \"%1\"").arg(preset->name));
}

TransferFunction1D ManualEditorPanel::overActiveField(const TfPreset& preset) const {
    const int field = std::min(m_doc->activeField(), m_doc->volume()->fieldCount() - 1);
    TransferFunction1D tf = preset.apply(m_doc->volume()->field(field));
    tf.setField(field);
    return tf;
}

void ManualEditorPanel::refreshPresets() {
    m_presetField = m_doc->activeField();
    m_presets->clear();
    m_presets->addItem(tr("Presets..."), QString());
    const auto& volume = m_doc->volume();
    std::vector<std::shared_ptr<const TransferFunction>> previews;
    for (const TfPreset& p : TfPreset::all()) {
        // CT presets only mean something for data in Hounsfield units.
        if (p.units == TfPreset::Units::Hounsfield && (!volume || volume->modality != QLatin1String("CT"))) continue;
        m_presets->addItem(p.name, p.id);
        if (volume) previews.push_back(std::make_shared<TransferFunction1D>(overActiveField(p)));
    }
    // The windows the data itself carries (DICOM presets), after the built-in ones.
    if (volume)
        for (int i = 0; i < int(volume->windows.size()); ++i) {
            const TfPreset p = TfPreset::fromWindow(volume->windows[std::size_t(i)], i, volume->invertedDisplay);
            m_presets->addItem(p.name, p.id);
            previews.push_back(std::make_shared<TransferFunction1D>(overActiveField(p)));
        }
    // Colour maps (ParaView's library) after the TFs: each recolours the current TF.
    m_presets->insertSeparator(m_presets->count());
    for (const ColourMap& map : ColourMap::all()) {
        m_presets->addItem(QIcon(QPixmap::fromImage(colourMapStrip(map, m_presets->iconSize()))), map.name, QStringLiteral("colourmap:") + map.id);
        QString origin = map.creator.isEmpty() ? tr("from ParaView 5.11's presets") : tr("by %1, from ParaView 5.11's presets").arg(map.creator);
        if (!map.licence.isEmpty()) origin += tr("; licence %1").arg(map.licence);
        m_presets->setItemData(m_presets->count() - 1, tr("Recolour the transfer function with %1 (%2), keeping its opacity").arg(map.name, origin),
                               Qt::ToolTipRole);
    }
    if (!m_context || previews.empty()) return;
    // Previews render in the background and arrive when they are ready.
    m_context->renderer().renderThumbnails(previews, QSize(96, 72), [combo = QPointer<QComboBox>(m_presets)](std::vector<QImage> images) {
        if (!combo) return;
        for (int i = 0; i < int(images.size()) && i + 1 < combo->count(); ++i)
            combo->setItemIcon(i + 1, QIcon(QPixmap::fromImage(images[std::size_t(i)])));
    });
}

void ManualEditorPanel::refreshPointEditor() {
    const TransferFunction1D* tf = m_doc->transferFunction1D();
    const int sel = m_plot->selectedPoint();
    const bool has = tf && sel >= 0 && sel < int(tf->points().size());
    for (QWidget* w : {static_cast<QWidget*>(m_value), static_cast<QWidget*>(m_opacity), static_cast<QWidget*>(m_colour)}) w->setEnabled(has);
    if (!has) return;
    const ControlPoint& p = tf->points()[std::size_t(sel)];
    m_updating = true;
    m_value->setRange(tf->range().min, tf->range().max);
    m_value->setValue(p.value);
    m_opacity->setValue(double(p.colour.a));
    m_pointColour = QColor::fromRgbF(p.colour.r, p.colour.g, p.colour.b);
    QPixmap swatch(16, 16);
    swatch.fill(m_pointColour);
    m_colour->setIcon(QIcon(swatch));
    m_updating = false;
}

void ManualEditorPanel::commitPointEditor() {
    if (m_updating) return;
    const TransferFunction1D* tf = m_doc->transferFunction1D();
    const int sel = m_plot->selectedPoint();
    if (!tf || sel < 0 || sel >= int(tf->points().size())) return;
    m_plot->editSelectedPoint(m_value->value(), float(m_opacity->value()), m_pointColour);
}

}  // namespace tfd::manual
