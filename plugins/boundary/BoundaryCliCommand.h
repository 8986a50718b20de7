#pragma once
// `tfdesigner-cli boundary [PATH] [--json]`: the boundary analysis of a volume (sigma, the
// materials, the boundaries as value intervals, and g(v), h(v), p(v) per bin).

#include "tfd/PluginInterface.h"

namespace tfd::boundary {

class BoundaryCliCommand final : public CliCommand {
public:
    QString name() const override { return QStringLiteral("boundary"); }
    QString synopsis() const override { return QStringLiteral("boundary [PATH] [--json]"); }
    QString summary() const override { return QStringLiteral("sigma, materials, boundary intervals and p(v) (Kindlmann-Durkin)"); }
    int run(const QStringList& arguments, CliContext& context) override;
};

}  // namespace tfd::boundary
