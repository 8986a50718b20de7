#include "GeneticPlugin.h"
#include "GalleryCliCommand.h"
#include "GalleryPanel.h"

namespace tfd::genetic {

QWidget* GeneticPlugin::createPanel(QWidget* parent) {
    m_panel = new GalleryPanel(*m_context, parent);
    return m_panel;
}

QJsonObject GeneticPlugin::saveState() const { return m_panel ? m_panel->saveState() : QJsonObject(); }

std::vector<std::shared_ptr<CliCommand>> GeneticPlugin::cliCommands() { return {std::make_shared<GalleryCliCommand>()}; }

void GeneticPlugin::restoreState(const QJsonObject& state) {
    if (m_panel) m_panel->restoreState(state);
}

}  // namespace tfd::genetic
