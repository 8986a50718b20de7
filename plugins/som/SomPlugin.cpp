#include "SomPlugin.h"
#include "MapTransferFunction.h"
#include "SomCliCommand.h"
#include "SomPanel.h"

namespace tfd::som {

void SomPlugin::initialize(PluginContext& context) {
    m_context = &context;
    registerMapKind();
}

void SomPlugin::shutdown() { TransferFunction::unregisterKind(MapTransferFunction::kindName()); }

std::vector<std::shared_ptr<CliCommand>> SomPlugin::cliCommands() { return {std::make_shared<SomCliCommand>()}; }

QWidget* SomPlugin::createPanel(QWidget* parent) {
    m_panel = new SomPanel(*m_context, parent);
    return m_panel;
}

QJsonObject SomPlugin::saveState() const { return m_panel ? m_panel->saveState() : QJsonObject(); }

void SomPlugin::restoreState(const QJsonObject& state) {
    if (m_panel) m_panel->restoreState(state);
}

}  // namespace tfd::som
