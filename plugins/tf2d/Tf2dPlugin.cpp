#include "Tf2dPlugin.h"
#include "Tf2dCliCommand.h"
#include "Tf2dFileFormats.h"
#include "Tf2dPanel.h"
#include "TransferFunction2D.h"

namespace tfd::tf2d {

void Tf2dPlugin::initialize(PluginContext& context) {
    m_context = &context;
    tf2d::registerKind();
    tf2d::registerFileFormats();  // ParaView's 2D boxes, Slicer's gradient opacity
}

QWidget* Tf2dPlugin::createPanel(QWidget* parent) {
    m_panel = new Tf2dPanel(*m_context, parent);
    return m_panel;
}

QJsonObject Tf2dPlugin::saveState() const { return m_panel ? m_panel->saveState() : QJsonObject(); }

void Tf2dPlugin::restoreState(const QJsonObject& state) {
    if (m_panel) m_panel->restoreState(state);
}

std::vector<std::shared_ptr<CliCommand>> Tf2dPlugin::cliCommands() { return {std::make_shared<Tf2dCliCommand>()}; }

}  // namespace tfd::tf2d
