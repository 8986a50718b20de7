#pragma once
// The visibility designer's panel (issue 26): what the main view is made of (the share of the
// visibility of each range the TF makes opaque, from the view's own histogram after each full
// frame), "Make visible" on a value range (the 1D editor's selection, or typed) and "Balance", each
// a background search with progress and cancel that ends in one undoable edit and a history
// snapshot, with the shares before and after; and the occlusion field (the occlusion spectrum's
// second axis) computed in the background at a chosen radius.

#include "VisibilityDesign.h"

#include "tfd/PluginInterface.h"

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTreeWidget;

namespace tfd::visibility {

class VisibilityPanel : public QWidget {
    Q_OBJECT
public:
    explicit VisibilityPanel(PluginContext& context, QWidget* parent = nullptr);

    void setTarget(ValueRange range);
    ValueRange target() const;
    // Start the searches (as the buttons do); the edit lands when the job finishes.
    void makeVisible();
    void balance();
    void computeOcclusion();
    bool isBusy() const { return m_busy; }
    // The last search's result, for the tests and the status line.
    const std::optional<VisibilityDesign>& lastDesign() const { return m_last; }
    QJsonObject saveState() const;
    void restoreState(const QJsonObject& state);

signals:
    void designed();
    void occlusionComputed();

private:
    void showShares();
    void run(bool balancing);
    void updateButtons();
    PluginContext& m_context;
    QTreeWidget* m_ranges;
    QLabel* m_summary;
    QDoubleSpinBox* m_low;
    QDoubleSpinBox* m_high;
    QPushButton* m_useSelection;
    QPushButton* m_makeVisible;
    QPushButton* m_balance;
    QLabel* m_result;
    QSpinBox* m_radius;
    QPushButton* m_occlusion;
    QLabel* m_occlusionStatus;
    bool m_busy = false;
    std::optional<VisibilityDesign> m_last;
};

}  // namespace tfd::visibility
