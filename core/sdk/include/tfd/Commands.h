#pragma once
/// @file
/// The undo commands of the document. They are plain QUndoCommands (not QObjects) holding
/// immutable states, so undo and redo are exact and cheap to merge. ValueCommand is the shape of
/// every "set one value" edit: a drag's edits merge into one step, and a step that changes
/// nothing is dropped; plugins derive their own value commands from it.

#include "tfd/Document.h"

#include <QUndoCommand>

namespace tfd {

/// Ids of the SDK's mergeable commands. Plugins pick theirs above kFirstPluginCommandId.
enum CommandId {
    kSetTransferFunctionId = 1001,
    kSetClippingPlaneId = 1002,
    kSetActiveFieldId = 1003,
    kSetCropBoxId = 1004,
    kFirstPluginCommandId = 2000
};

/// Sets one value, remembering the one before. Phases as EditPhase: a Dragging command stays
/// open and absorbs the next Dragging or Finished command of the same id and target; a Single or
/// Finished one is closed. A closed command whose before and after are the same is obsolete (a
/// click without a move leaves no step). Derived classes say how to apply a value, when two
/// values are the same, and whether another command edits the same target.
template <class Value, int Id>
class ValueCommand : public QUndoCommand {
public:
    ValueCommand(Value before, Value after, const QString& text, EditPhase phase, QUndoCommand* parent = nullptr)
        : QUndoCommand(text, parent),
          m_before(std::move(before)),
          m_after(std::move(after)),
          m_open(phase == EditPhase::Dragging),
          m_fromDrag(phase != EditPhase::Single) {}

    void redo() override {
        apply(m_after);
        if (!m_open && same(m_before, m_after)) setObsolete(true);
    }
    void undo() override { apply(m_before); }
    int id() const override { return Id; }
    bool mergeWith(const QUndoCommand* other) override {
        if (!m_open || other->id() != id()) return false;
        const auto* o = static_cast<const ValueCommand*>(other);  // same id: same class
        if (!o->m_fromDrag || !sameTarget(*o)) return false;
        m_after = o->m_after;
        m_open = o->m_open;
        if (!m_open && same(m_before, m_after)) setObsolete(true);
        return true;
    }
    const Value& before() const { return m_before; }
    const Value& after() const { return m_after; }

protected:
    virtual void apply(const Value& value) = 0;
    virtual bool same(const Value& a, const Value& b) const = 0;
    virtual bool sameTarget(const ValueCommand& other) const = 0;

private:
    Value m_before, m_after;
    bool m_open;      // a drag still in progress: later drag edits merge into this command
    bool m_fromDrag;  // made by a drag (Dragging or Finished); only those merge
};

class TFCORE_EXPORT SetTransferFunctionCommand final : public ValueCommand<std::shared_ptr<const TransferFunction>, kSetTransferFunctionId> {
public:
    SetTransferFunctionCommand(Document* doc, std::shared_ptr<const TransferFunction> before, std::shared_ptr<const TransferFunction> after,
                               const QString& text, EditPhase phase, QUndoCommand* parent = nullptr);

protected:
    void apply(const std::shared_ptr<const TransferFunction>& tf) override;
    bool same(const std::shared_ptr<const TransferFunction>& a, const std::shared_ptr<const TransferFunction>& b) const override;
    bool sameTarget(const ValueCommand& other) const override;

private:
    Document* m_doc;
};

/// The clipping planes, all of them (one plane's edit is the set with that plane changed).
class TFCORE_EXPORT SetClippingPlaneCommand final : public ValueCommand<ClippingPlanes, kSetClippingPlaneId> {
public:
    SetClippingPlaneCommand(Document* doc, const ClippingPlanes& before, const ClippingPlanes& after, const QString& text, EditPhase phase,
                            QUndoCommand* parent = nullptr);

protected:
    void apply(const ClippingPlanes& planes) override;
    bool same(const ClippingPlanes& a, const ClippingPlanes& b) const override { return a == b; }
    bool sameTarget(const ValueCommand& other) const override;

private:
    Document* m_doc;
};

class TFCORE_EXPORT SetCropBoxCommand final : public ValueCommand<CropBox, kSetCropBoxId> {
public:
    SetCropBoxCommand(Document* doc, const CropBox& before, const CropBox& after, const QString& text, EditPhase phase,
                      QUndoCommand* parent = nullptr);

protected:
    void apply(const CropBox& crop) override;
    bool same(const CropBox& a, const CropBox& b) const override { return a == b; }
    bool sameTarget(const ValueCommand& other) const override;

private:
    Document* m_doc;
};

class TFCORE_EXPORT SetActiveFieldCommand final : public ValueCommand<int, kSetActiveFieldId> {
public:
    SetActiveFieldCommand(Document* doc, int before, int after, const QString& text, QUndoCommand* parent = nullptr);

protected:
    void apply(const int& field) override;
    bool same(const int& a, const int& b) const override { return a == b; }
    bool sameTarget(const ValueCommand& other) const override;

private:
    Document* m_doc;
};

/// Crop to box: one volume for another, with the view, the source and the source crop each goes
/// with (a box read again from the file has a source of its own).
class TFCORE_EXPORT CropVolumeCommand : public QUndoCommand {
public:
    struct State {
        std::shared_ptr<const Volume> volume;
        ViewState view;
        std::optional<std::array<int, 6>> sourceCrop;
        QString source;
    };
    CropVolumeCommand(Document* doc, State before, State after, const QString& text, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Document* m_doc;
    State m_before, m_after;
};

class TFCORE_EXPORT AddHistoryNodeCommand : public QUndoCommand {
public:
    AddHistoryNodeCommand(Document* doc, int parent, std::shared_ptr<const TransferFunction> tf, QImage snapshot, const QString& label,
                          QUndoCommand* parentCommand = nullptr);
    void redo() override;
    void undo() override;
    int nodeId() const { return m_id; }

private:
    Document* m_doc;
    int m_parent;
    std::shared_ptr<const TransferFunction> m_tf;
    QImage m_snapshot;
    QString m_label;
    QDateTime m_created;
    int m_id = -1;
    int m_previousCurrent = -1;
};

class TFCORE_EXPORT DeleteHistoryBranchCommand : public QUndoCommand {
public:
    DeleteHistoryBranchCommand(Document* doc, int id, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Document* m_doc;
    int m_id;
    HistoryTree::Branch m_branch;
};

class TFCORE_EXPORT SetCurrentHistoryNodeCommand : public QUndoCommand {
public:
    SetCurrentHistoryNodeCommand(Document* doc, int id, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Document* m_doc;
    int m_before, m_after;
};

/// Groups the commands pushed during its lifetime into one undo step.
class TFCORE_EXPORT UndoMacroGuard {
public:
    UndoMacroGuard(QUndoStack* stack, const QString& text) : m_stack(stack) { m_stack->beginMacro(text); }
    ~UndoMacroGuard() { m_stack->endMacro(); }
    UndoMacroGuard(const UndoMacroGuard&) = delete;
    UndoMacroGuard& operator=(const UndoMacroGuard&) = delete;

private:
    QUndoStack* m_stack;
};

}  // namespace tfd
