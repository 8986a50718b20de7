#pragma once
// The label designer's command (issue 27):
//   tfdesigner-cli label-tf LABELS -o labels.json [--hide V,V,...] [--opacity A] [--json]
// writes a label-map TF from a label file's segments (names and colours from a .seg.nrrd header,
// a colour per value otherwise), every label shown unless --hide lists it, which
// `render VOLUME --labels LABELS --label-tf labels.json` draws.

#include "tfd/PluginInterface.h"

namespace tfd::labels {

class LabelTfCliCommand final : public CliCommand {
public:
    QString name() const override { return QStringLiteral("label-tf"); }
    QString synopsis() const override { return QStringLiteral("label-tf LABELS -o labels.json [--hide V,V,...] [--opacity A] [--json]"); }
    QString summary() const override { return QStringLiteral("write a label-map TF (a colour and opacity per label) from a label file's segments"); }
    int run(const QStringList& arguments, CliContext& context) override;
};

}  // namespace tfd::labels
