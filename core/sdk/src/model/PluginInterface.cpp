#include "tfd/PluginInterface.h"

namespace tfd {

// The interfaces' destructors, here so that their vtables live in the SDK.
RenderServices::~RenderServices() = default;
PluginContext::~PluginContext() = default;
WorkspaceServices::~WorkspaceServices() = default;
CliContext::~CliContext() = default;
CliCommand::~CliCommand() = default;
TFDesignerPlugin::~TFDesignerPlugin() = default;

}  // namespace tfd
