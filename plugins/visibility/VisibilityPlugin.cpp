#include "VisibilityPlugin.h"

#include "VisibilityCliCommands.h"
#include "VisibilityPanel.h"

namespace tfd::visibility {

QWidget* VisibilityPlugin::createPanel(QWidget* parent) {
    m_panel = new VisibilityPanel(*m_context, parent);
    return m_panel;
}

QJsonObject VisibilityPlugin::saveState() const { return m_panel ? m_panel->saveState() : QJsonObject(); }

void VisibilityPlugin::restoreState(const QJsonObject& state) {
    if (m_panel) m_panel->restoreState(state);
}

std::vector<std::shared_ptr<CliCommand>> VisibilityPlugin::cliCommands() {
    return {std::make_shared<VisibilityCliCommand>(), std::make_shared<VisibleCliCommand>()};
}

}  // namespace tfd::visibility
