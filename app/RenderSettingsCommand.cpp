#include "RenderSettingsCommand.h"

#include "VolumeView.h"

namespace tfd::app {

SetRenderSettingsCommand::SetRenderSettingsCommand(VolumeView* view, const gl::RenderSettings& before, const gl::RenderSettings& after,
                                                   const QString& text)
    : QUndoCommand(text), m_view(view), m_before(before), m_after(after) {}

void SetRenderSettingsCommand::redo() {
    if (m_view) m_view->setSettings(m_after);
    setObsolete(m_before == m_after);
}

void SetRenderSettingsCommand::undo() {
    if (m_view) m_view->setSettings(m_before);
}

bool SetRenderSettingsCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const SetRenderSettingsCommand*>(other);  // same id: same class
    if (o->m_view != m_view || o->text() != text()) return false;
    m_after = o->m_after;
    setObsolete(m_before == m_after);
    return true;
}

}  // namespace tfd::app
