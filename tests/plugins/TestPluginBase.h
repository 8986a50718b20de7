#pragma once
// Shared body of the test plugins: each one only adds its metadata and the one thing it breaks.
#include "tfd/PluginInterface.h"

#include <QLabel>
#include <QObject>

class TestPluginBase : public QObject, public tfd::TFDesignerPlugin {
public:
    void initialize(tfd::PluginContext& context) override { m_context = &context; }
    QWidget* createPanel(QWidget* parent) override {
        auto* label = new QLabel(QStringLiteral("test plugin panel"), parent);
        label->setObjectName(QStringLiteral("testPluginPanel"));
        return label;
    }
    QString panelTitle() const override { return QStringLiteral("Test Plugin"); }

protected:
    tfd::PluginContext* m_context = nullptr;
};
