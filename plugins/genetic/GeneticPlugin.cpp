#include "GeneticPlugin.h"
#include "GalleryPanel.h"

namespace tfd::plugins {

QWidget* GeneticPlugin::createPanel(QWidget* parent) {
    m_panel = new GalleryPanel(*m_context, parent);
    return m_panel;
}

QJsonObject GeneticPlugin::saveState() const { return m_panel ? m_panel->saveState() : QJsonObject(); }

void GeneticPlugin::restoreState(const QJsonObject& state) {
    if (m_panel) m_panel->restoreState(state);
}

}  // namespace tfd::plugins
