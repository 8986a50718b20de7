#pragma once
#include "tfd/PluginInterface.h"

#include <QObject>
#include <QPointer>

namespace tfd::visibility {

class VisibilityPanel;

// Visibility histograms and visibility-driven TFs (Correa and Ma 2011), and the occlusion spectrum's
// field (Correa and Ma 2009): the panel, and the `visibility` and `visible` commands.
class VisibilityPlugin : public QObject, public TFDesignerPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "visibility.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)
public:
    void initialize(PluginContext& context) override { m_context = &context; }
    QWidget* createPanel(QWidget* parent) override;
    QString panelTitle() const override { return tr("Visibility"); }
    QJsonObject saveState() const override;
    void restoreState(const QJsonObject& state) override;
    std::vector<std::shared_ptr<CliCommand>> cliCommands() override;

private:
    PluginContext* m_context = nullptr;
    QPointer<VisibilityPanel> m_panel;
};

}  // namespace tfd::visibility
