#pragma once
// The document: the volume, the active TF, the undo stack, the history tree and the view state.
// Every change of the TF, the clipping plane or the history tree goes through a command on the
// undo stack (Commands.h); the document's own mutators take a CommandKey that only commands can
// make, so nothing can change the document behind the undo stack's back. Camera navigation is the
// one exception: orbiting a view is not an edit. No GL here.

#include "tfd/HistoryTree.h"
#include "tfd/TransferFunction.h"
#include "tfd/ViewState.h"
#include "tfd/Volume.h"

#include <QObject>
#include <QColor>
#include <QUndoStack>

#include <functional>

#include <memory>
#include <optional>

namespace tfd {

class TransferFunction1D;

// A voxel under the user's pointer (on the clipping plane or a slice): the renderer reports it, the
// editors mark its value.
struct ProbeSample {
    QVector3D voxel;  // grid coordinates
    double value = 0.0;
};

// How an edit relates to its neighbours on the undo stack: a drag pushes Dragging edits while the
// mouse moves and a Finished edit on release; they merge into one command.
enum class EditPhase { Single, Dragging, Finished };

class CommandKey {
    CommandKey() = default;
    friend class SetTransferFunctionCommand;
    friend class SetClippingPlaneCommand;
    friend class AddHistoryNodeCommand;
    friend class DeleteHistoryBranchCommand;
    friend class SetCurrentHistoryNodeCommand;
};

class TFCORE_EXPORT Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    // Opening a volume starts over: a default TF for its primary field, an empty undo stack and
    // history tree, the default view.
    void setVolume(std::shared_ptr<const Volume> volume, const QString& source);
    const std::shared_ptr<const Volume>& volume() const { return m_volume; }
    const QString& volumeSource() const { return m_source; }

    const TransferFunction& transferFunction() const { return *m_tf; }
    std::shared_ptr<const TransferFunction> transferFunctionShared() const { return m_tf; }
    // The active TF when it is 1D, otherwise nullptr.
    const TransferFunction1D* transferFunction1D() const;

    QUndoStack* undoStack() { return &m_undo; }
    HistoryTree* history() { return &m_history; }
    const HistoryTree* history() const { return &m_history; }
    const ViewState& viewState() const { return m_view; }

    // Undoable edits (each pushes a command).
    void editTransferFunction(std::unique_ptr<TransferFunction> tf, const QString& text,
                              EditPhase phase = EditPhase::Single);
    void editClippingPlane(const ClippingPlane& clip, const QString& text, EditPhase phase = EditPhase::Single);
    // Saves the active TF with a snapshot as a child of the current node; returns the node id.
    int saveToHistory(const QImage& snapshot, const QString& label = {});
    // Saves a given TF (a gallery pick, say) rather than the active one.
    int saveToHistory(std::shared_ptr<const TransferFunction> tf, const QImage& snapshot, const QString& label);
    void restoreHistoryNode(int id);
    void deleteHistoryBranch(int id);

    // True while an editor drags (between its first Dragging edit and the Finished one):
    // renderers draw their fast previews meanwhile.
    bool isInteracting() const { return m_interacting; }

    // A designer's live preview (the SOM designer's Gaussian under the mouse): transient, not
    // undoable; renderers show it instead of the TF while it is set. nullptr ends the preview.
    void setPreviewTransferFunction(std::shared_ptr<const TransferFunction> tf);
    const std::shared_ptr<const TransferFunction>& previewTransferFunction() const { return m_preview; }
    // What renderers draw: the preview when there is one, otherwise the TF.
    const TransferFunction& displayedTransferFunction() const { return m_preview ? *m_preview : *m_tf; }

    // How the clipping plane's slice is coloured (the renderer's inset is grey otherwise): a designer
    // returns a colour for a voxel (grid coordinates) or nothing to keep the grey, blended over the
    // grey level by `opacity`. The SOM designer colours by map coordinates. Transient.
    using SliceColouring = std::function<std::optional<QColor>(const QVector3D& voxel)>;
    void setSliceColouring(SliceColouring colouring, float opacity = 0.6f);
    const SliceColouring& sliceColouring() const { return m_sliceColouring; }
    float sliceColouringOpacity() const { return m_sliceColouringOpacity; }

    // Navigation, not undoable.
    void setCamera(const Camera& camera);

    // The dual-domain probe: transient, not undoable. clickProbe() asks the editors to act on the
    // probed value (the manual editor raises its opacity, as one undoable edit).
    void setProbe(std::optional<ProbeSample> probe);
    const std::optional<ProbeSample>& probe() const { return m_probe; }
    void clickProbe(const ProbeSample& sample);

    // "sha1:<hex>" of the volume's dimensions, types and voxels; computed once per volume.
    QString volumeChecksum() const;

    // Replaces the whole state (a session being opened): clears the undo stack.
    void restoreState(std::unique_ptr<TransferFunction> tf, const ViewState& view);

    // For commands only.
    void applyTransferFunction(CommandKey, std::shared_ptr<const TransferFunction> tf);
    void applyClippingPlane(CommandKey, const ClippingPlane& clip);

signals:
    void volumeChanged();
    void transferFunctionChanged();
    void viewStateChanged();
    void probeChanged();
    void previewChanged();
    void sliceColouringChanged();
    void interactionChanged(bool interacting);
    void probeClicked(const tfd::ProbeSample& sample);

private:
    std::shared_ptr<const Volume> m_volume;
    QString m_source;
    std::shared_ptr<const TransferFunction> m_tf;
    QUndoStack m_undo;
    HistoryTree m_history;
    ViewState m_view;
    std::optional<ProbeSample> m_probe;
    std::shared_ptr<const TransferFunction> m_preview;
    SliceColouring m_sliceColouring;
    float m_sliceColouringOpacity = 0.6f;
    bool m_interacting = false;
    mutable QString m_checksum;
};

}  // namespace tfd
