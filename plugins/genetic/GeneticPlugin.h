#pragma once
#include "tfd/PluginInterface.h"

#include <QObject>
#include <QPointer>

namespace tfd::genetic {

class GalleryPanel;

class GeneticPlugin : public QObject, public TFDesignerPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "genetic.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)
public:
    void initialize(PluginContext& context) override { m_context = &context; }
    QWidget* createPanel(QWidget* parent) override;
    QString panelTitle() const override { return tr("Gallery"); }
    QJsonObject saveState() const override;
    void restoreState(const QJsonObject& state) override;
    std::vector<std::shared_ptr<CliCommand>> cliCommands() override;

private:
    PluginContext* m_context = nullptr;
    QPointer<GalleryPanel> m_panel;
};

}  // namespace tfd::genetic
