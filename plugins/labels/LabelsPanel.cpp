#include "LabelsPanel.h"

#include "tfd/Document.h"
#include "tfd/InteractionState.h"
#include "tfd/JobRunner.h"
#include "tfd/Presets.h"
#include "tfd/TfFileFormat.h"
#include "tfd/TransferFunction1D.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPointer>
#include <QPushButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVBoxLayout>

namespace tfd::labels {

namespace {

// The value TF list's entry that asks for a file.
constexpr char kFromFile[] = "file:";
// The label map's layer on the slices (the Paint panel's strokes are another, drawn over it).
const QString kOverlayLayer = QStringLiteral("labels");

QIcon swatch(const QColor& colour) {
    QPixmap pixmap(14, 14);
    pixmap.fill(colour);
    QPainter painter(&pixmap);
    painter.setPen(QColor(0, 0, 0, 120));
    painter.drawRect(0, 0, 13, 13);
    return QIcon(pixmap);
}

const LabelMapTransferFunction* labelTf(const Document& doc) { return dynamic_cast<const LabelMapTransferFunction*>(&doc.transferFunction()); }

}  // namespace

LabelsPanel::LabelsPanel(PluginContext& context, QWidget* parent) : QWidget(parent), m_context(context) {
    setObjectName(QStringLiteral("labelsPanel"));
    auto* layout = new QVBoxLayout(this);
    auto* files = new QHBoxLayout;
    m_open = new QPushButton(tr("Open label map..."), this);
    m_open->setObjectName(QStringLiteral("labelsOpen"));
    m_open->setToolTip(
        tr("A 3D Slicer segmentation (.seg.nrrd), a DICOM Segmentation (binary or fractional), or a NIfTI, NRRD or MetaImage volume of "
           "integer labels (TotalSegmentator, nnU-Net), or a classification's probability (labelled above 0.5)."));
    m_save = new QPushButton(tr("Save..."), this);
    m_save->setObjectName(QStringLiteral("labelsSave"));
    m_save->setToolTip(
        tr("Save the label map as a .seg.nrrd (3D Slicer opens it as a segmentation) or a binary DICOM Segmentation (.dcm), "
           "with each label's name and colour."));
    files->addWidget(m_open);
    files->addWidget(m_save);
    layout->addLayout(files);
    m_status = new QLabel(tr("No label map. Open one, or save a painted classification as a label in the Paint panel."), this);
    m_status->setObjectName(QStringLiteral("labelsStatus"));
    m_status->setWordWrap(true);
    layout->addWidget(m_status);

    m_list = new QTreeWidget(this);
    m_list->setObjectName(QStringLiteral("labelsList"));
    m_list->setColumnCount(3);
    m_list->setHeaderLabels({tr("Label"), tr("Voxels"), tr("Opacity")});
    m_list->setRootIsDecorated(false);
    m_list->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_list->setToolTip(tr("Tick a label to show it; its colour, opacity and values below."));
    layout->addWidget(m_list, 1);

    auto* form = new QFormLayout;
    m_colour = new QPushButton(this);
    m_colour->setObjectName(QStringLiteral("labelsColour"));
    form->addRow(tr("Colour:"), m_colour);
    m_opacity = new QDoubleSpinBox(this);
    m_opacity->setObjectName(QStringLiteral("labelsOpacity"));
    m_opacity->setRange(0.0, 1.0);
    m_opacity->setSingleStep(0.05);
    m_opacity->setDecimals(2);
    m_opacity->setKeyboardTracking(false);  // one undo step per value entered, not per key
    form->addRow(tr("Opacity:"), m_opacity);
    m_valueTf = new QComboBox(this);
    m_valueTf->setObjectName(QStringLiteral("labelsValueTf"));
    m_valueTf->setToolTip(
        tr("Inside the label, colour and opacity from a 1D TF over the image's values (times the label's opacity), "
           "or the label's solid colour."));
    form->addRow(tr("Values inside:"), m_valueTf);
    layout->addLayout(form);
    auto* all = new QHBoxLayout;
    m_showAll = new QPushButton(tr("Show all"), this);
    m_showAll->setObjectName(QStringLiteral("labelsShowAll"));
    m_hideAll = new QPushButton(tr("Hide all"), this);
    m_hideAll->setObjectName(QStringLiteral("labelsHideAll"));
    all->addWidget(m_showAll);
    all->addWidget(m_hideAll);
    layout->addLayout(all);
    m_onSlices = new QCheckBox(tr("Show the labels on the slices"), this);
    m_onSlices->setObjectName(QStringLiteral("labelsOnSlices"));
    layout->addWidget(m_onSlices);

    connect(m_open, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open Label Map"), {}, tr("Label maps (*.seg.nrrd *.nrrd *.nhdr *.nii *.nii.gz *.mha *.mhd *.dcm);;All files (*)"));
        if (!path.isEmpty()) openLabelMap(path);
    });
    connect(m_save, &QPushButton::clicked, this, [this] {
        QString path = QFileDialog::getSaveFileName(this, tr("Save Label Map"), QStringLiteral("labels.seg.nrrd"),
                                                    tr("Segmentation (*.seg.nrrd);;DICOM Segmentation (*.dcm)"));
        if (path.isEmpty()) return;
        if (!path.endsWith(QLatin1String(".nrrd")) && !path.endsWith(QLatin1String(".dcm"))) path += QStringLiteral(".seg.nrrd");
        QString error;
        m_status->setText(saveLabelMap(path, &error) ? tr("Saved %1.").arg(QFileInfo(path).fileName()) : error);
    });
    connect(m_list, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
        if (m_updating || column != 0) return;
        // After the view's event: the edit rebuilds the list, and the item view still holds the
        // item it is changing.
        const int value = item->data(0, Qt::UserRole).toInt();
        const bool visible = item->checkState(0) == Qt::Checked;
        QMetaObject::invokeMethod(
            this, [this, value, visible] { setLabelVisible(value, visible); }, Qt::QueuedConnection);
    });
    connect(m_list, &QTreeWidget::currentItemChanged, this, &LabelsPanel::updateEditor);
    connect(m_colour, &QPushButton::clicked, this, [this] {
        const int value = selectedValue();
        const LabelStyle* style = styleOf(value);
        if (!style) return;
        const QColor colour = QColorDialog::getColor(style->colour, this, tr("Label Colour"));
        if (colour.isValid()) setColour(value, colour);
    });
    connect(m_opacity, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!m_updating) setOpacity(selectedValue(), v);
    });
    connect(m_valueTf, &QComboBox::activated, this, [this](int index) {
        const QString id = m_valueTf->itemData(index).toString();
        if (id != QLatin1String(kFromFile)) {
            setValueTf(selectedValue(), id);
            return;
        }
        QStringList filters;
        for (const TfFileFormat& f : TfFileFormat::all())
            if (f.read && !f.filter.isEmpty() && !filters.contains(f.filter)) filters.append(f.filter);
        filters.append(tr("All files (*)"));
        const QString path = QFileDialog::getOpenFileName(this, tr("A TF for the Values inside the Label"), {}, filters.join(QStringLiteral(";;")));
        QString error;
        if (path.isEmpty() || !setValueTfFromFile(selectedValue(), path, &error)) updateEditor();  // back to what the label has
        if (!error.isEmpty()) m_status->setText(error);
    });
    m_valueTf->setPlaceholderText(tr("its own TF"));
    connect(m_showAll, &QPushButton::clicked, this, [this] {
        auto styles = m_styles;
        for (auto& s : styles) s.visible = true;
        apply(std::move(styles), tr("Show all labels"));
    });
    connect(m_hideAll, &QPushButton::clicked, this, [this] {
        auto styles = m_styles;
        for (auto& s : styles) s.visible = false;
        apply(std::move(styles), tr("Hide all labels"));
    });
    connect(m_onSlices, &QCheckBox::toggled, this, [this](bool) { updateOverlay(); });

    Document& doc = m_context.document();
    connect(&doc, &Document::volumeChanged, this, &LabelsPanel::volumeChanged);
    connect(&doc, &Document::transferFunctionChanged, this, &LabelsPanel::transferFunctionChanged);
    connect(&doc, &Document::derivedDataChanged, this, [this](const QString& key) {
        if (key.isEmpty() || key == kLabelMapKey) labelMapChanged();
    });
    volumeChanged();
}

std::shared_ptr<const DerivedField> LabelsPanel::labelMap() const { return m_context.document().derived().find<DerivedField>(kLabelMapKey); }

void LabelsPanel::volumeChanged() {
    m_valueTf->clear();
    m_valueTf->addItem(tr("Solid colour"), QString());
    const auto volume = m_context.document().volume();
    for (const TfPreset& preset : TfPreset::all())
        if (preset.modality.isEmpty() || !volume || preset.modality == volume->modality) m_valueTf->addItem(preset.name, preset.id);
    m_valueTf->addItem(tr("From a TF file..."), QString::fromLatin1(kFromFile));
    labelMapChanged();
}

void LabelsPanel::labelMapChanged() {
    const auto labels = labelMap();
    m_counts.clear();
    if (!labels) {
        if (!labelTf(m_context.document())) m_styles.clear();
        m_status->setText(tr("No label map. Open one, or save a painted classification as a label in the Paint panel."));
        rebuildList();
        updateOverlay();
        return;
    }
    for (const auto& [value, count] : voxelCounts(*labels)) m_counts[value] = count;
    const std::vector<Segment> segments = segmentsOf(*labels);
    const QString file = QFileInfo(sourceOf(*labels)).fileName();
    m_status->setText(segments.size() == 1 ? tr("1 label from %1.").arg(file) : tr("%1 labels from %2.").arg(segments.size()).arg(file));
    // Segments the TF does not style yet (a label added from the Paint panel) join it, shown.
    const LabelMapTransferFunction* tf = labelTf(m_context.document());
    std::vector<LabelStyle> styles = tf ? tf->styles() : LabelMapTransferFunction::forSegments(segments).styles();
    bool added = false;
    for (const Segment& s : segments)
        if (std::none_of(styles.begin(), styles.end(), [&](const LabelStyle& st) { return st.value == s.value; })) {
            styles.push_back({s.value, s.name, s.colour, 1.0, true, std::nullopt});
            added = true;
        }
    if (tf && added) {
        apply(std::move(styles), tr("Add labels"));
        return;
    }
    m_styles = std::move(styles);
    rebuildList();
    updateOverlay();
}

void LabelsPanel::transferFunctionChanged() {
    if (const LabelMapTransferFunction* tf = labelTf(m_context.document())) {
        m_styles = tf->styles();
        rebuildList();
        updateOverlay();
    }
}

void LabelsPanel::rebuildList() {
    m_updating = true;
    const int selected = selectedValue();
    // The same labels as listed: their rows are updated in place (an edit keeps the selection
    // and the scroll position); other labels: the list is made again.
    bool same = m_list->topLevelItemCount() == int(m_styles.size());
    for (int i = 0; same && i < m_list->topLevelItemCount(); ++i)
        same = m_list->topLevelItem(i)->data(0, Qt::UserRole).toInt() == m_styles[std::size_t(i)].value;
    if (!same) m_list->clear();
    QTreeWidgetItem* current = nullptr;
    for (std::size_t row = 0; row < m_styles.size(); ++row) {
        const LabelStyle& s = m_styles[row];
        auto* item = same ? m_list->topLevelItem(int(row)) : new QTreeWidgetItem(m_list);
        item->setText(0, QStringLiteral("%1  %2").arg(s.value).arg(s.name));
        item->setIcon(0, swatch(s.colour));
        item->setData(0, Qt::UserRole, s.value);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(0, s.visible ? Qt::Checked : Qt::Unchecked);
        const auto count = m_counts.find(s.value);
        item->setText(1, count == m_counts.end() ? QStringLiteral("0") : QLocale().toString(qulonglong(count->second)));
        item->setText(2, QStringLiteral("%1 %").arg(qRound(s.opacity * 100.0)));
        item->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
        item->setTextAlignment(2, Qt::AlignRight | Qt::AlignVCenter);
        if (s.value == selected || !current) current = item;
    }
    if (current && current != m_list->currentItem()) m_list->setCurrentItem(current);
    m_updating = false;
    const bool has = !m_styles.empty();
    m_save->setEnabled(bool(labelMap()));
    for (QWidget* w : std::initializer_list<QWidget*>{m_colour, m_opacity, m_valueTf, m_showAll, m_hideAll, m_onSlices}) w->setEnabled(has);
    updateEditor();
}

int LabelsPanel::selectedValue() const {
    const QTreeWidgetItem* item = m_list->currentItem();
    return item ? item->data(0, Qt::UserRole).toInt() : -1;
}

LabelStyle* LabelsPanel::styleOf(int value) {
    for (LabelStyle& s : m_styles)
        if (s.value == value) return &s;
    return nullptr;
}

void LabelsPanel::updateEditor() {
    if (m_updating && m_list->currentItem() == nullptr) return;
    const LabelStyle* style = styleOf(selectedValue());
    const bool wasUpdating = m_updating;
    m_updating = true;
    if (style) {
        m_colour->setIcon(swatch(style->colour));
        m_colour->setText(style->colour.name());
        m_opacity->setValue(style->opacity);
        int index = 0;
        if (style->tf) {
            index = -1;
            const auto volume = m_context.document().volume();
            for (int i = 1; i < m_valueTf->count() && volume; ++i)
                if (const TfPreset* p = TfPreset::byId(m_valueTf->itemData(i).toString()); p && p->apply(volume->field(0)).equals(*style->tf))
                    index = i;
        }
        m_valueTf->setCurrentIndex(index);
    }
    m_updating = wasUpdating;
}

void LabelsPanel::apply(std::vector<LabelStyle> styles, const QString& text) {
    Document& doc = m_context.document();
    if (!doc.volume()) return;
    const LabelMapTransferFunction* tf = labelTf(doc);
    doc.editTransferFunction(std::make_unique<LabelMapTransferFunction>(std::move(styles), tf ? tf->field() : 0), text);
}

void LabelsPanel::setLabelVisible(int value, bool visible) {
    auto styles = m_styles;
    for (auto& s : styles)
        if (s.value == value) s.visible = visible;
    apply(std::move(styles), visible ? tr("Show a label") : tr("Hide a label"));
}

void LabelsPanel::setColour(int value, const QColor& colour) {
    auto styles = m_styles;
    for (auto& s : styles)
        if (s.value == value) s.colour = colour;
    apply(std::move(styles), tr("Label colour"));
}

void LabelsPanel::setOpacity(int value, double opacity) {
    auto styles = m_styles;
    for (auto& s : styles)
        if (s.value == value) s.opacity = opacity;
    apply(std::move(styles), tr("Label opacity"));
}

void LabelsPanel::setValueTf(int value, const QString& presetId) {
    const auto volume = m_context.document().volume();
    if (!volume) return;
    auto styles = m_styles;
    const TfPreset* preset = presetId.isEmpty() ? nullptr : TfPreset::byId(presetId);
    for (auto& s : styles)
        if (s.value == value) s.tf = preset ? std::optional<TransferFunction1D>(preset->apply(volume->field(0))) : std::nullopt;
    apply(std::move(styles), tr("Label values"));
}

bool LabelsPanel::setValueTfFromFile(int value, const QString& path, QString* error) {
    const auto volume = m_context.document().volume();
    const QString name = QFileInfo(path).fileName();
    auto fail = [&](const QString& why) {
        if (error) *error = tr("%1: %2").arg(name, why);
        return false;
    };
    if (!volume || !styleOf(value)) return fail(tr("there is no label %1 to give it to.").arg(value));
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return fail(file.errorString());
    const QByteArray bytes = file.readAll();
    const TfReadOptions options{volume->field(0).range(), {}};
    std::unique_ptr<TransferFunction> tf;
    QString why = tr("no TF format claims this file name.");
    for (const TfFileFormat& format : TfFileFormat::forPath(path)) {
        if (!format.read) continue;
        if ((tf = format.read(bytes, options, &why))) break;
    }
    if (!tf) return fail(why);
    // A kind that is not a 1D table over values (a 2D TF, a label map) has none to give inside a label.
    const ClassifyContext context{*volume, &m_context.document().derived()};
    std::unique_ptr<TransferFunction1D> oneD = tf->toOneDimensional(&context);
    if (!oneD) return fail(tr("a %1 TF is not a 1D TF over the image's values.").arg(tf->kind()));
    auto styles = m_styles;
    for (auto& s : styles)
        if (s.value == value) s.tf = *oneD;
    apply(std::move(styles), tr("Label values"));
    m_status->setText(tr("Label %1 draws the values inside it through %2.").arg(value).arg(name));
    return true;
}

void LabelsPanel::setShownOnSlices(bool on) { m_onSlices->setChecked(on); }

void LabelsPanel::updateOverlay() {
    InteractionState& interaction = m_context.interaction();
    const auto labels = labelMap();
    const auto volume = m_context.document().volume();
    if (!m_onSlices->isChecked() || !labels || !volume || labels->dimensions() != volume->dimensions()) {
        // Only its own overlay goes (the Paint panel's strokes stay).
        interaction.setLabelOverlay(kOverlayLayer, nullptr);
        return;
    }
    // The visible labels' rows, as the renderers colour them.
    const LabelMapTransferFunction tf(m_styles);
    const std::vector<std::uint8_t> rows = tf.rowOfValue();
    auto overlay = std::make_shared<LabelOverlay>();
    overlay->opacity = 0.45f;
    overlay->colours.assign(kMaxRows, QColor());
    for (const LabelStyle& s : m_styles)
        if (s.value > 0 && s.value < 65536 && rows[std::size_t(s.value)]) overlay->colours[rows[std::size_t(s.value)]] = s.colour;
    auto voxels = std::make_shared<std::vector<std::uint8_t>>(labels->voxelCount());
    const std::uint16_t* words = labels->words();
    for (std::size_t i = 0; i < voxels->size(); ++i) (*voxels)[i] = rows[words[i]];
    overlay->labels = std::move(voxels);
    interaction.setLabelOverlay(kOverlayLayer, std::move(overlay));
}

void LabelsPanel::openLabelMap(const QString& path) {
    Document& doc = m_context.document();
    const auto volume = doc.volume();
    if (!volume || m_busy) return;
    m_busy = true;
    m_open->setEnabled(false);
    m_status->setText(tr("Reading %1...").arg(QFileInfo(path).fileName()));
    auto result = std::make_shared<std::shared_ptr<DerivedField>>();
    auto error = std::make_shared<QString>();
    PluginContext* context = &m_context;
    m_context.jobs().submit(
        tr("Open the label map %1").arg(QFileInfo(path).fileName()),
        [context, path, volume, result, error](JobControl& control) { *result = context->readLabelMap(path, *volume, control, error.get()); },
        [self = QPointer<LabelsPanel>(this), volume, result, error](const JobOutcome& outcome) {
            if (!self) return;
            self->m_busy = false;
            self->m_open->setEnabled(true);
            Document& d = self->m_context.document();
            if (outcome.status != JobOutcome::Status::Finished || !*result || d.volume() != volume) {
                const QString why = !error->isEmpty() ? *error : outcome.error;
                self->m_status->setText(why);
                emit self->failed(why);
                return;
            }
            const std::vector<Segment> segments = segmentsOf(**result);
            d.derived().insert(volume, kLabelMapKey, *result);
            // Every label shown in its own colour: one undo step.
            self->apply(LabelMapTransferFunction::forSegments(segments).styles(), tr("Open a label map"));
            emit self->loaded();
        });
}

bool LabelsPanel::saveLabelMap(const QString& path, QString* error) {
    const auto labels = labelMap();
    const auto volume = m_context.document().volume();
    if (!labels || !volume) {
        if (error) *error = tr("There is no label map to save.");
        return false;
    }
    // The names and colours as the panel shows them.
    std::vector<Segment> segments;
    for (const LabelStyle& s : m_styles) segments.push_back({s.value, s.name, s.colour});
    std::vector<std::uint16_t> values(labels->words(), labels->words() + labels->voxelCount());
    const auto named = makeLabelField(labels->dimensions(), values, segments, path);
    return m_context.writeLabelMap(*named, *volume, path, error);
}

}  // namespace tfd::labels
