#include "BandsPlugin.h"
#include "BandsCliCommand.h"
#include "BandsFileFormat.h"
#include "BandsPanel.h"
#include "BandsTransferFunction.h"
#include "EdgeBandsTransferFunction.h"

namespace example {

void BandsPlugin::initialize(tfd::PluginContext& context) {
    m_context = &context;
    // The host unregisters the kind when it unloads the plugin (the factory is this plugin's code).
    tfd::TransferFunction::registerKind(BandsTransferFunction::kindName(), [](const QJsonObject& json, QString* error) {
        return std::unique_ptr<tfd::TransferFunction>(BandsTransferFunction::fromJsonBands(json, error));
    });
    // A 2D kind over derived data (the gradient magnitude), and a file format for the 1D one.
    tfd::TransferFunction::registerKind(EdgeBandsTransferFunction::kindName(), [](const QJsonObject& json, QString* error) {
        return std::unique_ptr<tfd::TransferFunction>(EdgeBandsTransferFunction::fromJsonEdgeBands(json, error));
    });
    tfd::TfFileFormat::add(bandsCsvFormat());
}

QWidget* BandsPlugin::createPanel(QWidget* parent) { return new BandsPanel(*m_context, parent); }

std::vector<std::shared_ptr<tfd::CliCommand>> BandsPlugin::cliCommands() { return {std::make_shared<BandsCliCommand>()}; }

}  // namespace example
