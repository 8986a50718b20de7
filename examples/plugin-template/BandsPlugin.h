#pragma once
// The example plugin, a small TF method written against the installed SDK only: its own TF kind
// (BandsTransferFunction, registered in initialize()), a panel that edits it through undoable
// document edits, a CLI command, and the state it keeps in sessions. See docs/PLUGINS.md.
#include <tfd/SDK.h>

#include <QObject>
#include <QPointer>

namespace example {

class BandsPanel;

class BandsPlugin : public QObject, public tfd::TFDesignerPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "example.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)
public:
    void initialize(tfd::PluginContext& context) override;
    QWidget* createPanel(QWidget* parent) override;
    QString panelTitle() const override { return tr("Bands (example)"); }
    std::vector<std::shared_ptr<tfd::CliCommand>> cliCommands() override;

private:
    tfd::PluginContext* m_context = nullptr;
};

}  // namespace example
