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
#include <QVector3D>

#include <functional>
#include <memory>
#include <optional>

namespace tfd {

class Document;
enum class EditPhase;

/// A voxel under the user's pointer (on the clipping plane or a slice): the views report it, the
/// editors mark its value.
struct ProbeSample {
    QVector3D voxel;  ///< grid coordinates
    double value = 0.0;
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
    std::shared_ptr<const VisibilityHistogram> m_viewVisibility, m_rayVisibility;
    std::optional<ValueRange> m_selectedRange;
};

}  // namespace tfd
