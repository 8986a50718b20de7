#pragma once
// The Rendering dock's "Cropping" group: the cropping box on or off, keep its inside or scoop it
// out, its six faces as numbers (voxel indices, or mm from the grid's first face), "Whole volume"
// and "Crop to box". Every change is an undoable edit of the document's box; the 3D view's face
// handles edit the same box, and this group follows them.

#include <QGroupBox>

#include <array>
#include <functional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QPushButton;

namespace tfd {
class Document;
class JobRunner;
struct CropBox;
}  // namespace tfd

namespace tfd::app {

class CropBoxPanel : public QGroupBox {
    Q_OBJECT
public:
    explicit CropBoxPanel(Document* document, QWidget* parent = nullptr);

    enum class Units { Voxels, Millimetres };

    // Crop to box: the box's voxels copied on `jobs` (a 1,500-slice CT is 750 MB), then swapped in
    // as one undoable step (Document::cropVolume). Nothing happens when the box is off or whole.
    // A reduced copy's box is read again from its file at full resolution; `failed` gets the
    // message when that read fails (the file moved, it does not fit).
    static void cropToBox(Document& document, JobRunner& jobs, const std::function<void(const QString&)>& failed = {});

signals:
    // "Crop to box": the window makes the sub-volume (a job, undoable).
    void cropToBoxRequested();

private:
    void showBox();   // from the document into the controls
    void applyBox();  // from the controls into the document
    Units units() const;

    Document* m_doc;
    bool m_updating = false;
    QCheckBox* m_enabled;
    QComboBox *m_keep, *m_units;
    std::array<QDoubleSpinBox*, 6> m_bounds{};  // x from, x to, y from, ...
    QPushButton *m_whole, *m_crop;
};

}  // namespace tfd::app
