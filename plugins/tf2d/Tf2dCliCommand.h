#pragma once
// `tfdesigner-cli tf2d histogram VOLUME [--attributes value,gradient] [--bins WxH] -o hist.png [--json]`:
// the joint histogram of two attributes as an image (log-scaled counts, y upwards), with the
// axes' ranges and the time it took. (`render --tf file.tf2d.json` draws a 2D TF.)
// `tfdesigner-cli tf2d visible VOLUME --tf TF --widget K -o out.json [--size WxH] [--json]`: "Make
// visible" on widget K, with the widgets' visibility shares before and after.

#include "tfd/PluginInterface.h"

namespace tfd::tf2d {

class Tf2dCliCommand final : public CliCommand {
public:
    QString name() const override { return QStringLiteral("tf2d"); }
    QString synopsis() const override {
        return QStringLiteral(
            "tf2d histogram VOLUME [--attributes value,gradient] [--bins WxH] -o hist.png [--json] | "
            "tf2d visible VOLUME --tf TF --widget K -o out.json [--size WxH] [--json]");
    }
    QString summary() const override { return QStringLiteral("the joint histogram a 2D TF is designed over"); }
    int run(const QStringList& arguments, CliContext& context) override;
};

}  // namespace tfd::tf2d
