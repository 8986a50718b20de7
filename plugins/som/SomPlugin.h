#pragma once
#include "tfd/PluginInterface.h"

#include <QObject>
#include <QPointer>

namespace tfd::som {

class SomPanel;

class SomPlugin : public QObject, public TFDesignerPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "som.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)
public:
    // Registers the map TF kind ("som-map"), so sessions, history and the CLI read it.
    void initialize(PluginContext& context) override;
    void shutdown() override;
    QWidget* createPanel(QWidget* parent) override;
    QString panelTitle() const override { return tr("SOM Map"); }
    QJsonObject saveState() const override;
    void restoreState(const QJsonObject& state) override;
    std::vector<std::shared_ptr<CliCommand>> cliCommands() override;

private:
    PluginContext* m_context = nullptr;
    QPointer<SomPanel> m_panel;
};

}  // namespace tfd::som
