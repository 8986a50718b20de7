#pragma once
// The manual editor's panel: the TF plot with its tools (mode, histogram scale, fit, shapes,
// interval paint and scale, presets with previews) and numeric entry of the selected point.

#include "TransferFunctionPlot.h"
#include "tfd/Presets.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QToolButton;

namespace tfd {
class PluginContext;
}

namespace tfd::manual {

class ManualEditorPanel : public QWidget {
    Q_OBJECT
public:
    // `context` may be null (tests): presets then have no preview images.
    // `interaction` links the plot to the views' probe; both it and `context` may be null (tests).
    ManualEditorPanel(Document* document, InteractionState* interaction, PluginContext* context, QWidget* parent = nullptr);
    TransferFunctionPlot* plot() const { return m_plot; }
    void applyPreset(const QString& id);

private:
    void refreshPointEditor();
    void refreshPresets();
    // A preset over the field the document works on.
    TransferFunction1D overActiveField(const TfPreset& preset) const;
    void commitPointEditor();

    Document* m_doc;
    int m_presetField = 0;
    PluginContext* m_context;
    TransferFunctionPlot* m_plot;
    QComboBox* m_presets;
    QDoubleSpinBox* m_value;
    QDoubleSpinBox* m_opacity;
    QToolButton* m_colour;
    QColor m_pointColour;
    QDoubleSpinBox* m_scale;
    QLabel* m_hover;
    bool m_updating = false;
};

}  // namespace tfd::manual
