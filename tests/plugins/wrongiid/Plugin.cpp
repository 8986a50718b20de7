#include "../TestPluginBase.h"

// A Qt plugin of some other application.
class WrongIidPlugin : public TestPluginBase {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID "org.example.ImageFilter/2.0" FILE "plugin.json")
};

#include "Plugin.moc"
