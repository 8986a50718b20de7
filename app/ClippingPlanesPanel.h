#pragma once
// The Rendering dock's "Clipping planes" group: up to six planes, each with on/off, flip, its
// slice inset and removal; which one is active (the probe, Ctrl+drags in the 3D view, a
// double-click in the slice views and the clipping-plane sweep act on it) and its offset in mm;
// whether a voxel goes when any plane removes it or only when all do (a wedge). Every change is
// an undoable edit of the document's planes; this group follows the view's drags and undo.

#include <QGroupBox>

#include <vector>

class QButtonGroup;
class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QPushButton;

namespace tfd {
class Document;
struct ClippingPlanes;
}  // namespace tfd

namespace tfd::app {

class ClippingPlanesPanel : public QGroupBox {
    Q_OBJECT
public:
    explicit ClippingPlanesPanel(Document* document, QWidget* parent = nullptr);

    // A plane facing the viewer through the volume's centre (its near half removed), added as the
    // active one; nothing when there are six.
    static void addPlaneFacingTheViewer(Document& document);

private:
    void showPlanes();  // from the document into the controls
    void edit(const ClippingPlanes& planes, const QString& text);
    void rebuildRows(int count);

    Document* m_doc;
    bool m_updating = false;
    QComboBox* m_combination;
    QDoubleSpinBox* m_offset;
    QPushButton* m_add;
    QGridLayout* m_rows;
    QButtonGroup* m_activeGroup;
    std::vector<QWidget*> m_rowWidgets;
    int m_rowCount = -1;
};

}  // namespace tfd::app
