#include "BandsPlugin.h"
#include "BandsCommand.h"
#include "BandsPanel.h"
#include "BandsTransferFunction.h"

namespace example {

void BandsPlugin::initialize(tfd::PluginContext& context) {
    m_context = &context;
    // The host unregisters the kind when it unloads the plugin (the factory is this plugin's code).
    tfd::TransferFunction::registerKind(BandsTransferFunction::kindName(), [](const QJsonObject& json, QString* error) {
        return std::unique_ptr<tfd::TransferFunction>(BandsTransferFunction::fromJsonBands(json, error));
    });
}

QWidget* BandsPlugin::createPanel(QWidget* parent) { return new BandsPanel(*m_context, parent); }

std::vector<std::shared_ptr<tfd::CliCommand>> BandsPlugin::cliCommands() { return {std::make_shared<BandsCommand>()}; }

}  // namespace example
