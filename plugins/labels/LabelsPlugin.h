#pragma once
#include "tfd/PluginInterface.h"

#include <QObject>
#include <QPointer>

namespace tfd::labels {

class LabelsPanel;

// Label maps with a TF per label (issue 27): the panel, the "label-map" TF kind and the
// `label-tf` command that writes a label-map TF from a label file's segments.
class LabelsPlugin : public QObject, public TFDesignerPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TFDesignerPlugin_iid FILE "labels.json")
    Q_INTERFACES(tfd::TFDesignerPlugin)
public:
    void initialize(PluginContext& context) override;
    QWidget* createPanel(QWidget* parent) override;
    QString panelTitle() const override { return tr("Labels"); }
    void shutdown() override;
    std::vector<std::shared_ptr<CliCommand>> cliCommands() override;

private:
    PluginContext* m_context = nullptr;
    QPointer<LabelsPanel> m_panel;
};

}  // namespace tfd::labels
