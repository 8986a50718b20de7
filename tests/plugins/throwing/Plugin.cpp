#include "../TestPluginBase.h"

#include <stdexcept>

class ThrowingPlugin : public TestPluginBase {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "plugin.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)
public:
    void initialize(tfd::PluginContext&) override { throw std::runtime_error("preset database is missing"); }
};

#include "Plugin.moc"
