#pragma once
// The undo commands of the document. They are plain QUndoCommands (not QObjects) holding
// immutable TF states, so undo and redo are exact and cheap to merge.

#include "tfd/Document.h"

#include <QUndoCommand>

namespace tfd {

enum CommandId { kSetTransferFunctionId = 1001, kSetClippingPlaneId = 1002 };

class TFCORE_EXPORT SetTransferFunctionCommand : public QUndoCommand {
public:
    SetTransferFunctionCommand(Document* doc, std::shared_ptr<const TransferFunction> before,
                               std::shared_ptr<const TransferFunction> after, const QString& text,
                               EditPhase phase, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override { return kSetTransferFunctionId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* m_doc;
    std::shared_ptr<const TransferFunction> m_before, m_after;
    bool m_open;      // a drag still in progress: later drag edits merge into this command
    bool m_fromDrag;  // made by a drag (Dragging or Finished); only those merge
};

class TFCORE_EXPORT SetClippingPlaneCommand : public QUndoCommand {
public:
    SetClippingPlaneCommand(Document* doc, const ClippingPlane& before, const ClippingPlane& after, const QString& text,
                            EditPhase phase, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override { return kSetClippingPlaneId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* m_doc;
    ClippingPlane m_before, m_after;
    bool m_open;
    bool m_fromDrag;
};

class TFCORE_EXPORT AddHistoryNodeCommand : public QUndoCommand {
public:
    AddHistoryNodeCommand(Document* doc, int parent, std::shared_ptr<const TransferFunction> tf, QImage snapshot,
                          const QString& label, QUndoCommand* parentCommand = nullptr);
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

// Groups the commands pushed during its lifetime into one undo step.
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
