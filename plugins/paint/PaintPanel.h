#pragma once
// The paint designer's panel (issue 27): a keep brush, a hide brush and an eraser for the slice
// views (Ctrl+wheel on a slice resizes the brush), the painted voxels counted, and a classifier
// trained in the background after each stroke (or on "Train"), warm-started from the last model;
// its probability renders at once in the keep colour. "Make TF" fits the nearest 1D TF and says
// its IoU. Strokes are undoable, each training and each fit is one undo step with a history
// snapshot, and strokes and model are kept with the session.

#include "ClassifierTransferFunction.h"
#include "PaintStrokes.h"

#include "tfd/InteractionState.h"
#include "tfd/PluginInterface.h"

#include <QWidget>

#include <optional>

class QButtonGroup;
class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QToolButton;

namespace tfd::paint {

class PaintPanel : public QWidget {
    Q_OBJECT
public:
    enum class Tool { None, Keep, Hide, Erase };
    explicit PaintPanel(PluginContext& context, QWidget* parent = nullptr);
    ~PaintPanel() override;

    void setTool(Tool tool);
    Tool tool() const { return m_tool; }
    void setBrushRadius(double mm);
    double brushRadius() const;
    void setAutoTrain(bool on);
    const StrokeMask& strokes() const { return m_strokes; }
    // Starts training (as the button does); the TF lands when the job finishes.
    void train();
    // Fits the nearest 1D TF to the current probability and makes it the document's TF.
    void makeTransferFunction();
    void clearStrokes();
    // Adds the classification shown (above 0.5) to the document's label map as a new label in the
    // keep colour; returns its value.
    std::optional<int> saveAsLabel();
    // Writes the classification shown as a fractional DICOM Segmentation (one segment in the keep
    // colour, in the scan's frame of reference) in the background; the button asks for the path.
    // `finished` says how it went.
    void exportSegmentation(const QString& path);
    bool isBusy() const { return m_busy; }
    const std::optional<ClassifierModel>& model() const { return m_model; }
    std::optional<double> lastIou() const { return m_lastIou; }
    QJsonObject saveState() const;
    void restoreState(const QJsonObject& state);

    // Applied by the undo stack's stroke commands.
    void applyStroke(const Volume::Dimensions& dims, const std::vector<VoxelChange>& changes, bool forward);

signals:
    void trained();
    void fitted();
    void exported(bool ok);

private:
    void volumeChanged();
    void onPainted(const BrushDab& dab);
    void updateBrush();
    void updateOverlay();
    void updateCounts();
    void updateButtons();
    std::uint8_t toolLabel() const;
    void chooseColour();
    std::shared_ptr<const DerivedField> shownProbability() const;

    PluginContext& m_context;
    StrokeMask m_strokes;
    Tool m_tool = Tool::None;
    std::vector<VoxelChange> m_pending;  // the stroke being painted
    QVector3D m_lastDab;
    std::optional<ClassifierModel> m_model;
    std::optional<double> m_lastIou;
    bool m_busy = false;
    bool m_trainAgain = false;  // a stroke ended while training: train once more afterwards
    QColor m_keepColour{230, 120, 60};
    QButtonGroup* m_tools;
    QToolButton* m_keep;
    QToolButton* m_hide;
    QToolButton* m_erase;
    QDoubleSpinBox* m_radius;
    QLabel* m_counts;
    QCheckBox* m_auto;
    QCheckBox* m_occlusion;
    QPushButton* m_train;
    QPushButton* m_colour;
    QDoubleSpinBox* m_opacity;
    QPushButton* m_makeTf;
    QPushButton* m_clear;
    QPushButton* m_saveLabel;
    QPushButton* m_exportSeg;
    QLabel* m_status;
};

}  // namespace tfd::paint
