#include "PaintPlugin.h"

#include "ClassifierTransferFunction.h"
#include "PaintCliCommand.h"
#include "PaintPanel.h"

namespace tfd::paint {

void PaintPlugin::initialize(PluginContext& context) {
    m_context = &context;
    registerClassifierKind();
}

void PaintPlugin::shutdown() { TransferFunction::unregisterKind(ClassifierTransferFunction::kindName()); }

QWidget* PaintPlugin::createPanel(QWidget* parent) {
    m_panel = new PaintPanel(*m_context, parent);
    return m_panel;
}

QJsonObject PaintPlugin::saveState() const { return m_panel ? m_panel->saveState() : QJsonObject(); }

void PaintPlugin::restoreState(const QJsonObject& state) {
    if (m_panel) m_panel->restoreState(state);
}

std::vector<std::shared_ptr<CliCommand>> PaintPlugin::cliCommands() { return {std::make_shared<ClassifyCliCommand>()}; }

}  // namespace tfd::paint
