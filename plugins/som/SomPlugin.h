#pragma once
#include "tfd/PluginInterface.h"

#include <QObject>
#include <QPointer>

namespace tfd::plugins {

class SomPanel;

class SomPlugin : public QObject, public TFDesignerPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "som.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)
public:
    void initialize(PluginContext& context) override { m_context = &context; }
    QWidget* createPanel(QWidget* parent) override;
    QString panelTitle() const override { return tr("SOM Map"); }
    QJsonObject saveState() const override;
    void restoreState(const QJsonObject& state) override;

private:
    PluginContext* m_context = nullptr;
    QPointer<SomPanel> m_panel;
};

}  // namespace tfd::plugins
