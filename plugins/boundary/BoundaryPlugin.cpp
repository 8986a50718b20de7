#include "BoundaryPlugin.h"
#include "BoundaryCliCommand.h"
#include "BoundaryPanel.h"

namespace tfd::boundary {

QWidget* BoundaryPlugin::createPanel(QWidget* parent) { return new BoundaryPanel(*m_context, parent); }

std::vector<std::shared_ptr<CliCommand>> BoundaryPlugin::cliCommands() { return {std::make_shared<BoundaryCliCommand>()}; }

}  // namespace tfd::boundary
