#include "LabelsPlugin.h"

#include "LabelMapTransferFunction.h"
#include "LabelTfCliCommand.h"
#include "LabelsPanel.h"

namespace tfd::labels {

void LabelsPlugin::initialize(PluginContext& context) {
    m_context = &context;
    registerLabelMapKind();
}

void LabelsPlugin::shutdown() { TransferFunction::unregisterKind(LabelMapTransferFunction::kindName()); }

QWidget* LabelsPlugin::createPanel(QWidget* parent) {
    m_panel = new LabelsPanel(*m_context, parent);
    return m_panel;
}

std::vector<std::shared_ptr<CliCommand>> LabelsPlugin::cliCommands() { return {std::make_shared<LabelTfCliCommand>()}; }

}  // namespace tfd::labels
