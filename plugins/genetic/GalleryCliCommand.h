#pragma once
// `tfdesigner-cli gallery [PATH] [--seed S] [--count N] [--palette random|tissue] [--size N]
// [--azimuth A --elevation E] [--tf-dir DIR] [--json] -o sheet.png`: the level-1 gallery as a
// contact sheet, drawn with the thumbnail settings the app uses (shaded, pre-integrated): coverage
// of the boundaries, one tile per look, captions saying what each emphasises; with --tf-dir, each
// tile's TF as DIR/tile-NN.json (native, what `render --tf` reads).

#include "tfd/PluginInterface.h"

namespace tfd::genetic {

class GalleryCliCommand final : public CliCommand {
public:
    QString name() const override { return QStringLiteral("gallery"); }
    QString synopsis() const override {
        return QStringLiteral(
            "gallery [PATH] [--seed S] [--count N] [--palette random|tissue] [--size N]\n"
            "        [--azimuth A --elevation E] [--no-visibility] [--tf-dir DIR] [--json] -o sheet.png");
    }
    QString summary() const override { return QStringLiteral("the boundary-emphasis gallery as a contact sheet (one tile per look)"); }
    int run(const QStringList& arguments, CliContext& context) override;
};

}  // namespace tfd::genetic
