#pragma once
// The 3D view's rendering settings as an undo step on the document's stack (back-end,
// projection, shading, lights...): they are the view's, not the document's, so the command holds
// the view. Edits of one control in a row (spin-box clicks) merge into one step.

#include "render/GlVolumeRenderer.h"

#include <QPointer>
#include <QUndoCommand>

namespace tfd::app {

class VolumeView;

class SetRenderSettingsCommand : public QUndoCommand {
public:
    // The shell's command id, below the plugins' range (tfd::kFirstPluginCommandId).
    static constexpr int kId = 1900;

    SetRenderSettingsCommand(VolumeView* view, const gl::RenderSettings& before, const gl::RenderSettings& after, const QString& text);
    void redo() override;
    void undo() override;
    int id() const override { return kId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    QPointer<VolumeView> m_view;
    gl::RenderSettings m_before, m_after;
};

}  // namespace tfd::app
