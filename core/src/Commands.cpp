#include "tfd/Commands.h"

#include <QCoreApplication>

namespace tfd {

SetTransferFunctionCommand::SetTransferFunctionCommand(Document* doc, std::shared_ptr<const TransferFunction> before,
                                                       std::shared_ptr<const TransferFunction> after, const QString& text,
                                                       EditPhase phase, QUndoCommand* parent)
    : QUndoCommand(text, parent), m_doc(doc), m_before(std::move(before)), m_after(std::move(after)),
      m_open(phase == EditPhase::Dragging), m_fromDrag(phase != EditPhase::Single) {}

void SetTransferFunctionCommand::redo() {
    m_doc->applyTransferFunction({}, m_after);
    // An edit that changes nothing (a click without a move) leaves no step behind.
    if (!m_open && m_before && m_after && m_before->equals(*m_after)) setObsolete(true);
}

void SetTransferFunctionCommand::undo() { m_doc->applyTransferFunction({}, m_before); }

bool SetTransferFunctionCommand::mergeWith(const QUndoCommand* other) {
    if (!m_open || other->id() != id()) return false;
    const auto* o = static_cast<const SetTransferFunctionCommand*>(other);
    if (o->m_doc != m_doc || !o->m_fromDrag) return false;
    m_after = o->m_after;
    m_open = o->m_open;
    if (!m_open && m_before->equals(*m_after)) setObsolete(true);
    return true;
}

SetClippingPlaneCommand::SetClippingPlaneCommand(Document* doc, const ClippingPlane& before, const ClippingPlane& after,
                                                 const QString& text, EditPhase phase, QUndoCommand* parent)
    : QUndoCommand(text, parent), m_doc(doc), m_before(before), m_after(after), m_open(phase == EditPhase::Dragging),
      m_fromDrag(phase != EditPhase::Single) {}

void SetClippingPlaneCommand::redo() {
    m_doc->applyClippingPlane({}, m_after);
    if (!m_open && m_before == m_after) setObsolete(true);
}

void SetClippingPlaneCommand::undo() { m_doc->applyClippingPlane({}, m_before); }

bool SetClippingPlaneCommand::mergeWith(const QUndoCommand* other) {
    if (!m_open || other->id() != id()) return false;
    const auto* o = static_cast<const SetClippingPlaneCommand*>(other);
    if (o->m_doc != m_doc || !o->m_fromDrag) return false;
    m_after = o->m_after;
    m_open = o->m_open;
    if (!m_open && m_before == m_after) setObsolete(true);
    return true;
}

AddHistoryNodeCommand::AddHistoryNodeCommand(Document* doc, int parent, std::shared_ptr<const TransferFunction> tf,
                                             QImage snapshot, const QString& label, QUndoCommand* parentCommand)
    : QUndoCommand(QCoreApplication::translate("tfd::Commands", "Save to history"), parentCommand), m_doc(doc),
      m_parent(parent), m_tf(std::move(tf)), m_snapshot(std::move(snapshot)), m_label(label),
      m_created(QDateTime::currentDateTimeUtc()) {}

void AddHistoryNodeCommand::redo() {
    HistoryTree* tree = m_doc->history();
    m_previousCurrent = tree->currentId();
    m_id = tree->addNode(m_parent, m_tf, m_snapshot, m_label, m_id, m_created);
    tree->setCurrent(m_id);
}

void AddHistoryNodeCommand::undo() {
    HistoryTree* tree = m_doc->history();
    tree->takeBranch(m_id);
    tree->setCurrent(m_previousCurrent);
}

DeleteHistoryBranchCommand::DeleteHistoryBranchCommand(Document* doc, int id, QUndoCommand* parent)
    : QUndoCommand(QCoreApplication::translate("tfd::Commands", "Delete history branch"), parent), m_doc(doc), m_id(id) {}

void DeleteHistoryBranchCommand::redo() { m_branch = m_doc->history()->takeBranch(m_id); }
void DeleteHistoryBranchCommand::undo() { m_doc->history()->restoreBranch(m_branch); }

SetCurrentHistoryNodeCommand::SetCurrentHistoryNodeCommand(Document* doc, int id, QUndoCommand* parent)
    : QUndoCommand(QCoreApplication::translate("tfd::Commands", "Select saved transfer function"), parent), m_doc(doc),
      m_before(doc->history()->currentId()), m_after(id) {}

void SetCurrentHistoryNodeCommand::redo() { m_doc->history()->setCurrent(m_after); }
void SetCurrentHistoryNodeCommand::undo() { m_doc->history()->setCurrent(m_before); }

}  // namespace tfd
