#pragma once
// The example's CLI command:
//   tfdesigner-cli bands [--volume PATH | --range MIN MAX] --band CENTRE:WIDTH:#RRGGBB:OPACITY ...
//                        -o bands.json [--as-1d one.json] [--edge FROM:TO]
// writes a bands TF (this plugin's kind) and, with --as-1d, the same table as a TF Designer 1D TF,
// so scripts can check that the kind renders as its table says; with --edge, an edge-bands TF (the
// 2D kind: the bands on boundaries only).
#include <tfd/SDK.h>

namespace example {

class BandsCliCommand final : public tfd::CliCommand {
public:
    QString name() const override { return QStringLiteral("bands"); }
    QString synopsis() const override {
        return QStringLiteral(
            "bands [--volume PATH | --range MIN MAX] --band CENTRE:WIDTH:#RRGGBB:OPACITY ... -o bands.json [--as-1d one.json] [--edge FROM:TO]");
    }
    QString summary() const override { return QStringLiteral("write a bands TF (the example plugin's kind)"); }
    int run(const QStringList& arguments, tfd::CliContext& context) override;
};

}  // namespace example
