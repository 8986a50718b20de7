#pragma once
#include "tfd/PluginInterface.h"

#include <QObject>

namespace tfd::boundary {

class BoundaryPlugin : public QObject, public TFDesignerPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "boundary.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)
public:
    void initialize(PluginContext& context) override { m_context = &context; }
    QWidget* createPanel(QWidget* parent) override;
    QString panelTitle() const override { return tr("Boundary Emphasis"); }
    std::vector<std::shared_ptr<CliCommand>> cliCommands() override;

private:
    PluginContext* m_context = nullptr;
};

}  // namespace tfd::boundary
