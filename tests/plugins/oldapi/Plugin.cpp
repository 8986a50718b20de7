#include "../TestPluginBase.h"

// Built against an older version of the plugin interface.
class OldApiPlugin : public TestPluginBase {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID "org.tfdesigner.TFDesignerPlugin/0.9" FILE "plugin.json")
};

#include "Plugin.moc"
