#pragma once
#include "tfd/PluginInterface.h"

#include <QObject>
#include <QPointer>

namespace tfd::paint {

class PaintPanel;

// Paint keep and hide strokes on the slices and get a TF (Tzeng, Lum and Ma 2005): the panel, the
// "paint-classifier" TF kind and the `classify` command.
class PaintPlugin : public QObject, public TFDesignerPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "paint.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)
public:
    void initialize(PluginContext& context) override;
    QWidget* createPanel(QWidget* parent) override;
    QString panelTitle() const override { return tr("Paint"); }
    void shutdown() override;
    QJsonObject saveState() const override;
    void restoreState(const QJsonObject& state) override;
    std::vector<std::shared_ptr<CliCommand>> cliCommands() override;

private:
    PluginContext* m_context = nullptr;
    QPointer<PaintPanel> m_panel;
};

}  // namespace tfd::paint
