#pragma once
// Plugins > About Plugins: every plugin found, loaded or not, with its metadata, file and, for
// failures, the reason.

#include <QDialog>

namespace tfd {
class PluginManager;
}

namespace tfd::app {

class AboutPluginsDialog : public QDialog {
    Q_OBJECT
public:
    AboutPluginsDialog(const PluginManager& plugins, QWidget* parent = nullptr);
};

}  // namespace tfd::app
