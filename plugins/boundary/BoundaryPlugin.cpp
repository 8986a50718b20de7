#include "BoundaryPlugin.h"
#include "BoundaryCommand.h"
#include "BoundaryPanel.h"

namespace tfd::plugins {

QWidget* BoundaryPlugin::createPanel(QWidget* parent) { return new BoundaryPanel(*m_context, parent); }

std::vector<std::shared_ptr<CliCommand>> BoundaryPlugin::cliCommands() { return {std::make_shared<BoundaryCommand>()}; }

}  // namespace tfd::plugins
