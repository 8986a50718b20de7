#pragma once
// The paint designer's command (issue 27):
//   tfdesigner-cli classify VOLUME (--keep KEEP --hide HIDE | --apply MODEL) -o PROBABILITY
//       [--model MODEL_OUT] [--tf-out TF_OUT] [--classifier-tf TF_OUT] [--occlusion] [--colour C] [--json]
// trains the classifier on mask volumes on the volume's grid (non-zero is painted), or applies a
// saved one to another volume of the same modality, and writes the keep probability as a float
// volume (NRRD, MetaImage or NIfTI by the suffix). --tf-out fits the nearest 1D or 2D TF and
// reports its IoU; --classifier-tf writes the classifier as a TF that `render --tf` draws.

#include "tfd/PluginInterface.h"

namespace tfd::paint {

class ClassifyCliCommand final : public CliCommand {
public:
    QString name() const override { return QStringLiteral("classify"); }
    QString synopsis() const override {
        return QStringLiteral(
            "classify VOLUME (--keep MASK --hide MASK | --apply MODEL) -o PROBABILITY [--model OUT] [--tf-out TF] [--classifier-tf TF] "
            "[--occlusion] [--colour C] [--json]");
    }
    QString summary() const override { return QStringLiteral("train a classifier on painted masks; write the keep probability and a TF"); }
    int run(const QStringList& arguments, CliContext& context) override;
};

}  // namespace tfd::paint
