#pragma once
/// @file
/// The document: the volume, the active TF, the view state, the history tree of saved TFs and the
/// derived data designers computed from the volume. Every change of the TF, the clipping planes, the cropping box or
/// the history tree goes through a command on the undo stack (Commands.h); the document's own
/// mutators take a CommandKey that only commands can make, so nothing can change the document
/// behind the undo stack's back. Camera navigation is the one exception: orbiting a view is not
/// an edit. What the user is doing right now (probe, preview, dragging) is not the document's:
/// see InteractionState. No GL here.

#include "tfd/DerivedData.h"
#include "tfd/HistoryTree.h"
#include "tfd/TransferFunction.h"
#include "tfd/ViewState.h"
#include "tfd/Volume.h"

#include <QObject>
#include <QUndoStack>

#include <memory>
#include <optional>

namespace tfd {

class TransferFunction1D;

/// How an edit relates to its neighbours on the undo stack: a drag pushes Dragging edits while the
/// mouse moves and a Finished edit on release; they merge into one command.
enum class EditPhase { Single, Dragging, Finished };

/// Made only by the document's commands: the key to the document's mutators.
class CommandKey {
    CommandKey() = default;
    friend class Document;
    friend class SetTransferFunctionCommand;
    friend class SetClippingPlaneCommand;
    friend class SetCropBoxCommand;
    friend class CropVolumeCommand;
    friend class SetActiveFieldCommand;
    friend class AddHistoryNodeCommand;
    friend class DeleteHistoryBranchCommand;
    friend class SetCurrentHistoryNodeCommand;
};

class TFCORE_EXPORT Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    /// Opening a volume starts over: a default TF for its primary field, an empty undo stack,
    /// history tree and derived data, the default view.
    void setVolume(std::shared_ptr<const Volume> volume, const QString& source);
    const std::shared_ptr<const Volume>& volume() const { return m_volume; }
    const QString& volumeSource() const { return m_source; }

    const TransferFunction& transferFunction() const { return *m_tf; }
    std::shared_ptr<const TransferFunction> transferFunctionShared() const { return m_tf; }
    /// The active TF when it is 1D, otherwise nullptr.
    const TransferFunction1D* transferFunction1D() const;

    QUndoStack* undoStack() { return &m_undo; }
    /// The saved TFs. Read-only: the tree changes only through commands (saveToHistory(),
    /// restoreHistoryNode(), deleteHistoryBranch() or Commands.h).
    const HistoryTree* history() const { return &m_history; }
    const ViewState& viewState() const { return m_view; }

    /// Derived data of the current volume (gradients, map coordinates, analyses), shared by the
    /// designers; dropped when the volume changes; persistent fields are saved with the session.
    DerivedData& derived() { return m_derived; }
    const DerivedData& derived() const { return m_derived; }
    /// The context the TF classifies in: this volume and this derived data.
    Classification classify(const TransferFunction& tf) const;

    /// Undoable edits (each pushes a command).
    void editTransferFunction(std::unique_ptr<TransferFunction> tf, const QString& text, EditPhase phase = EditPhase::Single);
    /// The active clipping plane (viewState().clip()); editClippingPlanes: all of them.
    void editClippingPlane(const ClippingPlane& clip, const QString& text, EditPhase phase = EditPhase::Single);
    void editClippingPlanes(const ClippingPlanes& planes, const QString& text, EditPhase phase = EditPhase::Single);
    /// The cropping box, normalised (CropBox::normalised()).
    void editCropBox(const CropBox& crop, const QString& text, EditPhase phase = EditPhase::Single);
    /// Saves the active TF with a snapshot as a child of the current node; returns the node id.
    int saveToHistory(const QImage& snapshot, const QString& label = {});
    /// Saves a given TF (a gallery pick, say) rather than the active one.
    int saveToHistory(std::shared_ptr<const TransferFunction> tf, const QImage& snapshot, const QString& label);
    void restoreHistoryNode(int id);
    void deleteHistoryBranch(int id);

    /// The field designers, slice views and the probe work on (viewState().field). Choosing
    /// another one is one undoable step: the field, and a default 1D TF over it when the active
    /// TF is 1D over another field.
    int activeField() const { return m_view.field; }
    void setActiveField(int field);

    /// "Crop to box": the volume replaced by `cropped`, the voxels `range` of the current one
    /// (CropBox::voxelRange, cropVolume()), as one undoable step. The TF and the history stay, the
    /// derived data starts over, the crop box goes off, and the clipping planes stay where they were
    /// in the patient.
    void cropVolume(std::shared_ptr<const Volume> cropped, const std::array<int, 6>& range, const QString& text);
    /// The same for a box read again from the volume's file (a reduced copy's box at full
    /// resolution): `boxed` comes from `source` (VolumeIO's box: form), which sessions then save.
    void cropVolumeFromSource(std::shared_ptr<const Volume> boxed, const QString& source, const std::array<int, 6>& range, const QString& text);
    /// Where the volume lies in the grid of volumeSource() after Crop to box (nullopt: all of it);
    /// sessions save it, so that reopening crops the source again.
    const std::optional<std::array<int, 6>>& sourceCrop() const { return m_sourceCrop; }

    /// Navigation, not undoable.
    void setCamera(const Camera& camera);

    /// "sha1:<hex>" of the volume's dimensions, types and voxels; computed once per volume.
    QString volumeChecksum() const;

    /// Replaces the whole state (a session being opened): clears the undo stack. The history and
    /// the derived data are checked before anything changes; on failure nothing does.
    bool restoreState(std::unique_ptr<TransferFunction> tf, const ViewState& view, const QJsonObject& history, const QJsonObject& derived,
                      QString* error, QStringList* notes = nullptr);
    /// Only the TF and the view (the history and derived data stay): clears the undo stack.
    void restoreState(std::unique_ptr<TransferFunction> tf, const ViewState& view);

    /// For commands only.
    void applyTransferFunction(CommandKey, std::shared_ptr<const TransferFunction> tf);
    void applyClippingPlanes(CommandKey, const ClippingPlanes& planes);
    void applyCropBox(CommandKey, const CropBox& crop);
    void applyVolume(CommandKey, std::shared_ptr<const Volume> volume, const ViewState& view, const std::optional<std::array<int, 6>>& sourceCrop,
                     const QString& source);
    void applyActiveField(CommandKey, int field);
    HistoryTree& historyForEdit(CommandKey) { return m_history; }

signals:
    void volumeChanged();
    void transferFunctionChanged();
    void viewStateChanged();
    /// An edit is being pushed, as part of a drag or not (InteractionState follows it).
    void edited(tfd::EditPhase phase);
    /// Derived data under `key` was stored or dropped (empty: all of it).
    void derivedDataChanged(const QString& key);

private:
    // Crop to box, either form: one undoable step from the current volume to `volume`.
    void replaceVolume(std::shared_ptr<const Volume> volume, const std::array<int, 6>& range, const std::optional<std::array<int, 6>>& sourceCrop,
                       const QString& source, const QString& text);
    std::shared_ptr<const Volume> m_volume;
    QString m_source;
    std::shared_ptr<const TransferFunction> m_tf;
    QUndoStack m_undo;
    HistoryTree m_history;
    ViewState m_view;
    DerivedData m_derived;
    std::optional<std::array<int, 6>> m_sourceCrop;
    mutable QString m_checksum;
};

}  // namespace tfd
