#pragma once
// The gallery's undo commands: switching between the levels, and putting a TF into the gallery as
// a new tile. Plain QUndoCommands holding a guarded pointer to the model, so a command that
// outlives its gallery (the app closing) does nothing.

#include "GalleryModel.h"

#include <QPointer>
#include <QUndoCommand>

namespace tfd::genetic {

// Level 2 on the tile `id`, or back to level 1 with -1.
class GalleryLevelCommand : public QUndoCommand {
public:
    GalleryLevelCommand(GalleryModel* model, int id, const QString& text, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    QPointer<GalleryModel> m_model;
    int m_before, m_after;
};

class AddGalleryTileCommand : public QUndoCommand {
public:
    AddGalleryTileCommand(GalleryModel* model, int index, GalleryTile tile, const QString& text, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    int tileId() const { return m_id; }

private:
    QPointer<GalleryModel> m_model;
    int m_index;
    GalleryTile m_tile;
    int m_id = -1;
};

}  // namespace tfd::genetic
