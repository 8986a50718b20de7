#include "../TestPluginBase.h"

namespace {
int g_initializations = 0;
int g_shutdowns = 0;
}  // namespace

// What the plugin manager did to this plugin, read by test_pluginmanager through QLibrary (the same
// loaded image as the plugin loader's): each call must happen once per load, never twice.
extern "C" Q_DECL_EXPORT int tfd_test_good_initializations() { return g_initializations; }
extern "C" Q_DECL_EXPORT int tfd_test_good_shutdowns() { return g_shutdowns; }

class GoodPlugin : public TestPluginBase {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "plugin.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)

public:
    void initialize(tfd::PluginContext& context) override {
        TestPluginBase::initialize(context);
        ++g_initializations;
    }
    void shutdown() override { ++g_shutdowns; }
};

#include "Plugin.moc"
