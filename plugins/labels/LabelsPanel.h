#pragma once
// The label designer's panel (issue 27): opens a label map beside the image (a .seg.nrrd, a
// TotalSegmentator or nnU-Net NIfTI, a painted classification saved as a label), lists its labels
// with their names, colours and voxel counts, and edits each label's visibility, colour, opacity
// and optional 1D TF over the image's values inside it. Every edit is one undoable TF change of
// the "label-map" kind; the labels can also be drawn over the slices.

#include "LabelMapTransferFunction.h"

#include "tfd/InteractionState.h"
#include "tfd/PluginInterface.h"

#include <QWidget>

#include <map>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace tfd::labels {

class LabelsPanel : public QWidget {
    Q_OBJECT
public:
    explicit LabelsPanel(PluginContext& context, QWidget* parent = nullptr);

    // Reads `path` on the job runner; on success it becomes the document's label map and every
    // label shows in its own colour (loaded() is emitted), else the status says why (failed()).
    Q_INVOKABLE void openLabelMap(const QString& path);
    bool saveLabelMap(const QString& path, QString* error);
    bool isBusy() const { return m_busy; }
    // The styles shown (the document's label-map TF's, or the label map's segments).
    const std::vector<LabelStyle>& styles() const { return m_styles; }
    // Edits through the panel's own path (one undo step each).
    void setLabelVisible(int value, bool visible);
    void setColour(int value, const QColor& colour);
    void setOpacity(int value, double opacity);
    // A preset id (TfPreset::all()) or empty for the solid colour.
    void setValueTf(int value, const QString& presetId);
    // The 1D TF in a TF file (any format the host or a plugin reads: our JSON, ParaView, Slicer,
    // Inviwo, ImageVis3D...; a TF of another kind as its 1D table over the volume) inside label
    // `value`; false with the problem, naming the file, in `error`. The panel's "From a TF file..."
    // asks for the path.
    bool setValueTfFromFile(int value, const QString& path, QString* error = nullptr);
    void setShownOnSlices(bool on);

signals:
    void loaded();
    void failed(const QString& why);

private:
    void volumeChanged();
    void labelMapChanged();
    void transferFunctionChanged();
    void rebuildList();
    void updateEditor();
    void updateOverlay();
    // Makes `styles` the document's TF, as one undo step named `text`.
    void apply(std::vector<LabelStyle> styles, const QString& text);
    LabelStyle* styleOf(int value);
    int selectedValue() const;
    std::shared_ptr<const DerivedField> labelMap() const;

    PluginContext& m_context;
    std::vector<LabelStyle> m_styles;
    std::map<int, std::size_t> m_counts;  // voxels per label value
    bool m_busy = false;
    bool m_updating = false;
    QPushButton* m_open;
    QPushButton* m_save;
    QLabel* m_status;
    QTreeWidget* m_list;
    QPushButton* m_colour;
    QDoubleSpinBox* m_opacity;
    QComboBox* m_valueTf;
    QPushButton* m_showAll;
    QPushButton* m_hideAll;
    QCheckBox* m_onSlices;
};

}  // namespace tfd::labels
