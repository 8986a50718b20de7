#include "tfd/Commands.h"

#include <QCoreApplication>

namespace tfd {

SetTransferFunctionCommand::SetTransferFunctionCommand(Document* doc, std::shared_ptr<const TransferFunction> before,
                                                       std::shared_ptr<const TransferFunction> after, const QString& text, EditPhase phase,
                                                       QUndoCommand* parent)
    : ValueCommand(std::move(before), std::move(after), text, phase, parent), m_doc(doc) {}

void SetTransferFunctionCommand::apply(const std::shared_ptr<const TransferFunction>& tf) { m_doc->applyTransferFunction({}, tf); }

bool SetTransferFunctionCommand::same(const std::shared_ptr<const TransferFunction>& a, const std::shared_ptr<const TransferFunction>& b) const {
    return a && b && a->equals(*b);
}

bool SetTransferFunctionCommand::sameTarget(const ValueCommand& other) const {
    return static_cast<const SetTransferFunctionCommand&>(other).m_doc == m_doc;
}

SetClippingPlaneCommand::SetClippingPlaneCommand(Document* doc, const ClippingPlanes& before, const ClippingPlanes& after, const QString& text,
                                                 EditPhase phase, QUndoCommand* parent)
    : ValueCommand(before, after, text, phase, parent), m_doc(doc) {}

void SetClippingPlaneCommand::apply(const ClippingPlanes& planes) { m_doc->applyClippingPlanes({}, planes); }

bool SetClippingPlaneCommand::sameTarget(const ValueCommand& other) const {
    return static_cast<const SetClippingPlaneCommand&>(other).m_doc == m_doc;
}

SetCropBoxCommand::SetCropBoxCommand(Document* doc, const CropBox& before, const CropBox& after, const QString& text, EditPhase phase,
                                     QUndoCommand* parent)
    : ValueCommand(before, after, text, phase, parent), m_doc(doc) {}

void SetCropBoxCommand::apply(const CropBox& crop) { m_doc->applyCropBox({}, crop); }

bool SetCropBoxCommand::sameTarget(const ValueCommand& other) const { return static_cast<const SetCropBoxCommand&>(other).m_doc == m_doc; }

SetActiveFieldCommand::SetActiveFieldCommand(Document* doc, int before, int after, const QString& text, QUndoCommand* parent)
    : ValueCommand(before, after, text, EditPhase::Single, parent), m_doc(doc) {}

void SetActiveFieldCommand::apply(const int& field) { m_doc->applyActiveField({}, field); }

bool SetActiveFieldCommand::sameTarget(const ValueCommand& other) const { return static_cast<const SetActiveFieldCommand&>(other).m_doc == m_doc; }

CropVolumeCommand::CropVolumeCommand(Document* doc, State before, State after, const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent), m_doc(doc), m_before(std::move(before)), m_after(std::move(after)) {}

void CropVolumeCommand::redo() { m_doc->applyVolume({}, m_after.volume, m_after.view, m_after.sourceCrop, m_after.source); }

void CropVolumeCommand::undo() { m_doc->applyVolume({}, m_before.volume, m_before.view, m_before.sourceCrop, m_before.source); }

AddHistoryNodeCommand::AddHistoryNodeCommand(Document* doc, int parent, std::shared_ptr<const TransferFunction> tf, QImage snapshot,
                                             const QString& label, QUndoCommand* parentCommand)
    : QUndoCommand(QCoreApplication::translate("tfd::Commands", "Save to history"), parentCommand),
      m_doc(doc),
      m_parent(parent),
      m_tf(std::move(tf)),
      m_snapshot(std::move(snapshot)),
      m_label(label),
      m_created(QDateTime::currentDateTimeUtc()) {}

void AddHistoryNodeCommand::redo() {
    HistoryTree* tree = &m_doc->historyForEdit({});
    m_previousCurrent = tree->currentId();
    m_id = tree->addNode(m_parent, m_tf, m_snapshot, m_label, m_id, m_created);
    tree->setCurrent(m_id);
}

void AddHistoryNodeCommand::undo() {
    HistoryTree* tree = &m_doc->historyForEdit({});
    tree->takeBranch(m_id);
    tree->setCurrent(m_previousCurrent);
}

DeleteHistoryBranchCommand::DeleteHistoryBranchCommand(Document* doc, int id, QUndoCommand* parent)
    : QUndoCommand(QCoreApplication::translate("tfd::Commands", "Delete history branch"), parent), m_doc(doc), m_id(id) {}

void DeleteHistoryBranchCommand::redo() { m_branch = m_doc->historyForEdit({}).takeBranch(m_id); }
void DeleteHistoryBranchCommand::undo() { m_doc->historyForEdit({}).restoreBranch(m_branch); }

SetCurrentHistoryNodeCommand::SetCurrentHistoryNodeCommand(Document* doc, int id, QUndoCommand* parent)
    : QUndoCommand(QCoreApplication::translate("tfd::Commands", "Select saved transfer function"), parent),
      m_doc(doc),
      m_before(doc->history()->currentId()),
      m_after(id) {}

void SetCurrentHistoryNodeCommand::redo() { m_doc->historyForEdit({}).setCurrent(m_after); }
void SetCurrentHistoryNodeCommand::undo() { m_doc->historyForEdit({}).setCurrent(m_before); }

}  // namespace tfd
