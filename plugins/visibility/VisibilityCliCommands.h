#pragma once
// The visibility designer's commands (issue 26):
//   tfdesigner-cli visibility VOLUME --tf TF [--size WxH] [--azimuth A --elevation E] [--json]
//     the TF's visibility histogram from that view: bins in data units, visibility per bin and the
//     sum (= the image's summed pixel opacity), and the share of each range the TF makes opaque;
//   tfdesigner-cli visible VOLUME --tf TF (--range LO,HI | --balance) -o out.json [--size ...]
//     the visibility-driven TF ("Make visible" on the range, or "Balance"), with the shares before
//     and after.
// Measured by the CPU reference (the CLI has no GL context of its own to lend the plugin).

#include "tfd/PluginInterface.h"

namespace tfd::visibility {

class VisibilityCliCommand final : public CliCommand {
public:
    QString name() const override { return QStringLiteral("visibility"); }
    QString synopsis() const override {
        return QStringLiteral("visibility VOLUME --tf TF [--size WxH] [--azimuth A] [--elevation E] [--zoom Z] [--json]");
    }
    QString summary() const override { return QStringLiteral("how much of each value range reaches the image (visibility histogram)"); }
    int run(const QStringList& arguments, CliContext& context) override;
};

class VisibleCliCommand final : public CliCommand {
public:
    QString name() const override { return QStringLiteral("visible"); }
    QString synopsis() const override {
        return QStringLiteral("visible VOLUME --tf TF (--range LO,HI | --balance) -o out.json [--size WxH] [--azimuth A] [--elevation E] [--json]");
    }
    QString summary() const override { return QStringLiteral("a TF that makes a value range visible, or balances visibility"); }
    int run(const QStringList& arguments, CliContext& context) override;
};

}  // namespace tfd::visibility
