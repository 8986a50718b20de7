#include "GalleryCommands.h"

namespace tfd::genetic {

GalleryLevelCommand::GalleryLevelCommand(GalleryModel* model, int id, const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent), m_model(model), m_before(model->editing()), m_after(id) {}

void GalleryLevelCommand::redo() {
    if (m_model) m_model->setEditing(m_after);
}

void GalleryLevelCommand::undo() {
    if (m_model) m_model->setEditing(m_before);
}

AddGalleryTileCommand::AddGalleryTileCommand(GalleryModel* model, int index, GalleryTile tile, const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent), m_model(model), m_index(index), m_tile(std::move(tile)) {}

void AddGalleryTileCommand::redo() {
    if (m_model) m_id = m_model->insertTile(m_index, m_tile, m_id);
}

void AddGalleryTileCommand::undo() {
    if (m_model) m_model->removeTile(m_id);
}

}  // namespace tfd::genetic
