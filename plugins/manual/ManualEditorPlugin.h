#pragma once
#include "tfd/PluginInterface.h"

#include <QObject>

namespace tfd::manual {

class ManualEditorPlugin : public QObject, public TFDesignerPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "manual.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)
public:
    void initialize(PluginContext& context) override { m_context = &context; }
    QWidget* createPanel(QWidget* parent) override;
    QString panelTitle() const override { return tr("Transfer Function"); }

private:
    PluginContext* m_context = nullptr;
};

}  // namespace tfd::manual
