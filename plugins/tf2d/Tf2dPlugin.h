#pragma once
// The 2D TF designer: registers the "tf2d" kind, provides the panel and `tfdesigner-cli tf2d`.
#include "tfd/PluginInterface.h"

#include <QObject>
#include <QPointer>

namespace tfd::tf2d {

class Tf2dPanel;

class Tf2dPlugin : public QObject, public TFDesignerPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "tf2d.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)
public:
    void initialize(PluginContext& context) override;
    QWidget* createPanel(QWidget* parent) override;
    QString panelTitle() const override { return tr("2D Transfer Function"); }
    QJsonObject saveState() const override;
    void restoreState(const QJsonObject& state) override;
    std::vector<std::shared_ptr<CliCommand>> cliCommands() override;

private:
    PluginContext* m_context = nullptr;
    QPointer<Tf2dPanel> m_panel;
};

}  // namespace tfd::tf2d
