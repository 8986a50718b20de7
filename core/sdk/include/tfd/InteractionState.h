#pragma once
/// @file
/// What the user is doing right now, shared between the host's views and the designers but not
/// part of the document: the voxel under the pointer (the dual-domain probe), a designer's live
/// preview TF, how the clipping plane's slice is coloured, and whether an editor is dragging.
/// None of it is undoable or saved. The host owns one; plugins reach it through
/// PluginContext::interaction().

#include "tfd/Classification.h"
#include "tfd/TransferFunction.h"
#include "tfd/Visibility.h"
#include "tfd/tfcore_export.h"

#include <QColor>
#include <QObject>
#include <QString>
#include <QVector3D>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace tfd {

class Document;
enum class EditPhase;

/// A voxel under the user's pointer (on the clipping plane or a slice): the views report it, the
/// editors mark its value.
struct ProbeSample {
    QVector3D voxel;  ///< grid coordinates
    double value = 0.0;
};

/// A brush for painting labels on the slice views (the paint designer's keep and hide strokes):
/// while one is set, a left drag on a slice paints instead of moving the crosshair, and Ctrl+wheel
/// resizes it.
struct PaintBrush {
    int label = 1;       ///< the label painted, 1 to 255
    bool erase = false;  ///< removes every label under the brush instead
    double radiusMm = 3.0;
    QColor colour{255, 200, 0};  ///< the brush outline on the slices
};

/// One dab of a stroke: a disc of the brush's radius, on the slice through `centre` (grid
/// coordinates) across `axis` (0: x, sagittal; 1: y, coronal; 2: z, axial). A stroke is a Begin
/// dab, Continue dabs as the pointer moves, and an End dab where it is released.
struct BrushDab {
    enum class Phase { Begin, Continue, End };
    QVector3D centre;
    int axis = 2;
    PaintBrush brush;
    Phase phase = Phase::Begin;
};

/// Labels on the volume's grid (x fastest; 0 is none), drawn over the slices' grey in each label's
/// colour: painted strokes, a label map.
struct LabelOverlay {
    std::shared_ptr<const std::vector<std::uint8_t>> labels;
    std::vector<QColor> colours;  ///< indexed by label; an invalid colour is not drawn
    float opacity = 0.5f;
    /// Among the slice views' layers, a higher one draws over a lower one (ties: in the order set).
    int layer = 0;
    /// The colour of a label, or none (label 0, beyond the list, or invalid).
    std::optional<QColor> colourOf(std::uint8_t label) const {
        if (label == 0 || label >= colours.size() || !colours[label].isValid()) return std::nullopt;
        return colours[label];
    }
};

class TFCORE_EXPORT InteractionState : public QObject {
    Q_OBJECT
public:
    /// Follows `document`: a new volume clears the probe and the preview; an edit's phase sets
    /// isInteracting().
    explicit InteractionState(Document& document, QObject* parent = nullptr);
    ~InteractionState() override;

    /// The dual-domain probe. clickProbe() asks the editors to act on the probed value (the manual
    /// editor raises its opacity, as one undoable edit).
    void setProbe(std::optional<ProbeSample> probe);
    const std::optional<ProbeSample>& probe() const { return m_probe; }
    void clickProbe(const ProbeSample& sample);

    /// A designer's live preview (the SOM designer's Gaussian under the mouse); renderers show it
    /// instead of the document's TF while it is set. nullptr ends the preview.
    void setPreviewTransferFunction(std::shared_ptr<const TransferFunction> tf);
    const std::shared_ptr<const TransferFunction>& previewTransferFunction() const { return m_preview; }
    /// What renderers draw: the preview when there is one, otherwise the document's TF.
    std::shared_ptr<const TransferFunction> displayedTransferFunction() const;
    /// The displayed TF classified over the document's volume and validated against it, once per
    /// change of the TF, the preview, the volume or the derived data, and shared by the host (which
    /// prepares what it waits for) and every view (which uploads it): a classification may build a
    /// 65536-entry or a 2D table. Null without a volume or a TF. GUI thread.
    std::shared_ptr<const ValidatedClassification> displayedClassification() const;

    /// How the clipping plane's slice is coloured (grey otherwise): a colour for a voxel (grid
    /// coordinates) or nothing to keep the grey, blended over it by `opacity`.
    using SliceColouring = std::function<std::optional<QColor>(const QVector3D& voxel)>;
    void setSliceColouring(SliceColouring colouring, float opacity = 0.6f);
    const SliceColouring& sliceColouring() const { return m_sliceColouring; }
    float sliceColouringOpacity() const { return m_sliceColouringOpacity; }

    /// True while an editor drags (between its first Dragging edit and the Finished one):
    /// renderers draw their fast previews meanwhile.
    bool isInteracting() const { return m_interacting; }

    /// The main view's visibility histogram (Visibility.h): measured by the view after each full
    /// frame, in the background, for the TF it drew. Null before the first and after a new volume.
    void setViewVisibility(std::shared_ptr<const VisibilityHistogram> histogram);
    const std::shared_ptr<const VisibilityHistogram>& viewVisibility() const { return m_viewVisibility; }
    /// "What is this?": the visibility along the ray of one pixel the user pointed at in the 3D
    /// view (the value ranges that make that pixel); null when none.
    void setRayVisibility(std::shared_ptr<const VisibilityHistogram> ray);
    const std::shared_ptr<const VisibilityHistogram>& rayVisibility() const { return m_rayVisibility; }
    /// The value range the user selected on a TF plot (the 1D editor's interval), for designers
    /// that act on a range (visibility's "Make visible"); none when nothing is selected.
    void setSelectedRange(std::optional<ValueRange> range);
    const std::optional<ValueRange>& selectedRange() const { return m_selectedRange; }
    /// A request, from any panel or menu, that the designer that can do it make `range` visible.
    void requestMakeVisible(ValueRange range) { emit makeVisibleRequested(range); }

    /// The brush the slice views paint with; none: they do not paint. A new volume clears it.
    void setBrush(std::optional<PaintBrush> brush);
    const std::optional<PaintBrush>& brush() const { return m_brush; }
    /// What a slice view reports while the user paints; the designer that set the brush listens.
    void paint(const BrushDab& dab) { emit painted(dab); }
    /// Labels the slice views draw over the grey, a layer per owner (a designer's own name: the
    /// Labels panel's label map and the Paint panel's strokes show together), drawn by their
    /// `layer`; null removes the owner's. A new volume clears them all. Since 4.5.
    void setLabelOverlay(const QString& owner, std::shared_ptr<const LabelOverlay> overlay);
    std::shared_ptr<const LabelOverlay> labelOverlay(const QString& owner) const;
    /// Every layer, bottom first (by `layer`, then in the order the owners first set one).
    std::vector<std::shared_ptr<const LabelOverlay>> labelOverlays() const;

signals:
    void probeChanged();
    void probeClicked(const tfd::ProbeSample& sample);
    void previewChanged();
    void sliceColouringChanged();
    void interactionChanged(bool interacting);
    void viewVisibilityChanged();
    void rayVisibilityChanged();
    void selectedRangeChanged();
    void makeVisibleRequested(tfd::ValueRange range);
    void brushChanged();
    void painted(const tfd::BrushDab& dab);
    void labelOverlayChanged();

private:
    void onEdit(EditPhase phase);
    void forgetClassification() { m_classified.reset(); }
    Document& m_doc;
    // The displayed classification and what it was made from (a TF or volume replaced without a
    // signal cannot be served stale).
    mutable std::shared_ptr<const ValidatedClassification> m_classified;
    mutable const TransferFunction* m_classifiedTf = nullptr;
    mutable const Volume* m_classifiedVolume = nullptr;
    std::optional<ProbeSample> m_probe;
    std::shared_ptr<const TransferFunction> m_preview;
    SliceColouring m_sliceColouring;
    float m_sliceColouringOpacity = 0.6f;
    bool m_interacting = false;
    std::optional<PaintBrush> m_brush;
    std::vector<std::pair<QString, std::shared_ptr<const LabelOverlay>>> m_labelOverlays;  // bottom first
    std::shared_ptr<const VisibilityHistogram> m_viewVisibility, m_rayVisibility;
    std::optional<ValueRange> m_selectedRange;
};

}  // namespace tfd
