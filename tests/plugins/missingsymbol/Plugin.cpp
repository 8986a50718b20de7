#include "../TestPluginBase.h"

// Defined nowhere: loading with all symbols resolved must fail cleanly.
extern "C" void tfd_test_symbol_that_no_library_defines();

class MissingSymbolPlugin : public TestPluginBase {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "plugin.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)
public:
    void initialize(tfd::PluginContext& context) override {
        TestPluginBase::initialize(context);
        tfd_test_symbol_that_no_library_defines();
    }
};

#include "Plugin.moc"
