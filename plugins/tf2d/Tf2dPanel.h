#pragma once
// The 2D designer's panel: the attribute pair (value x gradient magnitude, value x second
// derivative, or two fields of a multivariate volume), the shape double-clicks add, the plot
// (Histogram2DView) and the numbers of the selected widget. The histogram is computed in the
// background (its derivatives come from, and go to, the document's derived data).

#include "Histogram2DView.h"

#include "tfd/PluginInterface.h"

#include <QJsonObject>
#include <QWidget>

class QBoxLayout;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGridLayout;
class QLabel;
class QPushButton;
class QToolButton;

namespace tfd::tf2d {

class Tf2dPanel : public QWidget {
    Q_OBJECT
public:
    Tf2dPanel(PluginContext& context, QWidget* parent = nullptr);

    Histogram2DView* view() const { return m_view; }
    // Makes the document's TF a new, empty 2D TF over the chosen attributes (one edit).
    void startNew();
    // Recomputes the histogram for the current attributes (a job; returns its id, 0 when idle).
    int refreshHistogram();
    void requestHistogram();  // refreshHistogram() once the event loop turns, if the panel is on screen
    bool onScreen() const;
    void watchDock();  // the dock's visibilityChanged, once the panel is in one
    bool histogramReady() const { return m_view->histogram() != nullptr && m_job == 0; }
    // "Make visible" on the selected widget (a job: lowers the widgets that hide it, raises it if
    // needed; one undo step and a history snapshot). Returns the job's id, 0 when it cannot start.
    int makeSelectedVisible();
    bool searching() const { return m_searchJob != 0; }

    QJsonObject saveState() const;
    void restoreState(const QJsonObject& state);

protected:
    void resizeEvent(QResizeEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    const tf2d::TransferFunction2D* current() const;
    tf2d::TransferFunction2D fromChoices() const;
    void fillFieldChoices();
    void onTfChanged();
    void showSelected();
    void editSelected();
    void applyAttributes();
    void updateButtons();

    PluginContext& m_context;
    Histogram2DView* m_view = nullptr;
    QComboBox* m_pair = nullptr;
    QComboBox* m_fieldA = nullptr;
    QComboBox* m_fieldB = nullptr;
    QComboBox* m_shape = nullptr;
    QPushButton* m_new = nullptr;
    QPushButton* m_delete = nullptr;
    QPushButton* m_makeVisible = nullptr;
    QLabel* m_status = nullptr;
    QFormLayout* m_form = nullptr;
    QDoubleSpinBox* m_numbers[6] = {};
    QLabel* m_numberLabels[6] = {};
    QDoubleSpinBox* m_opacity = nullptr;
    QDoubleSpinBox* m_falloff = nullptr;
    QToolButton* m_colour = nullptr;
    QWidget* m_editor = nullptr;
    QBoxLayout* m_body = nullptr;       // histogram and editor
    QBoxLayout* m_editorRow = nullptr;  // numbers and the opacity / falloff / colour form
    QGridLayout* m_numberGrid = nullptr;
    int m_job = 0;
    int m_searchJob = 0;
    int m_generation = 0;
    bool m_showing = false;
    std::shared_ptr<const Volume> m_histogramVolume;
    QString m_histogramKey;
    // The histogram is computed when the panel is shown: hidden (a dock tab behind another), it
    // would cost the volume's gradient field (2 bytes a voxel, issue 24) and a pass over the volume
    // for nothing the user sees.
    bool m_histogramDeferred = false;
    bool m_dockWatched = false;
};

}  // namespace tfd::tf2d
