#pragma once
// The smallest useful TF Designer plugin: a panel whose buttons change the current 1D transfer
// function through the document, so every change lands on the undo stack.
#include <tfd/SDK.h>

#include <QObject>

class OpacityToolsPlugin : public QObject, public tfd::TFDesignerPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "example.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)
public:
    void initialize(tfd::PluginContext& context) override { m_context = &context; }
    QWidget* createPanel(QWidget* parent) override;
    QString panelTitle() const override { return tr("Opacity Tools"); }

private:
    void transformOpacity(const QString& text, float (*f)(float));
    tfd::PluginContext* m_context = nullptr;
};
