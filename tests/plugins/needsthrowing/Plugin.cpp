#include "../TestPluginBase.h"

class NeedsThrowingPlugin : public TestPluginBase {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "plugin.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)
};

#include "Plugin.moc"
