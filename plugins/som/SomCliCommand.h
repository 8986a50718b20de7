#pragma once
// `tfdesigner-cli som train VOLUME ... -o map.json` trains a self-organizing map on the voxel
// signatures (QE/TE and times reported); `tfdesigner-cli som reduce VOLUME map.json -o
// coords.nrrd` writes every voxel's map coordinates through the map's RBF interpolant.

#include "tfd/PluginInterface.h"

namespace tfd::som {

class SomCliCommand final : public CliCommand {
public:
    QString name() const override { return QStringLiteral("som"); }
    QString synopsis() const override {
        return QStringLiteral(
            "som train VOLUME [--attributes scalar,gradient,d2] [--weights 1,1,0.7]\n"
            "          [--map grid:32x32|sphere:10] [--steps1 N --steps2 N --seed S] [--background T] -o map.json\n"
            "som reduce VOLUME map.json -o coords.nrrd");
    }
    QString summary() const override { return QStringLiteral("train a self-organizing map on voxel signatures; map coordinates of every voxel"); }
    int run(const QStringList& arguments, CliContext& context) override;
};

}  // namespace tfd::som
