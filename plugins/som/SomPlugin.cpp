#include "SomPlugin.h"
#include "SomPanel.h"

namespace tfd::plugins {

QWidget* SomPlugin::createPanel(QWidget* parent) {
    m_panel = new SomPanel(*m_context, parent);
    return m_panel;
}

QJsonObject SomPlugin::saveState() const { return m_panel ? m_panel->saveState() : QJsonObject(); }

void SomPlugin::restoreState(const QJsonObject& state) {
    if (m_panel) m_panel->restoreState(state);
}

}  // namespace tfd::plugins
