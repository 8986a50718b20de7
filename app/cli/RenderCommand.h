#pragma once
// tfdesigner-cli render: one image of a volume with a TF through the CPU reference renderer
// (no GL context needed), with the camera, size, step and shading given; and the same scene
// handed to ParaView.

#include "CutOptions.h"

#include <QString>

#include <functional>

namespace cli {

struct RenderArguments {
    QString source;                                                  // a VolumeIO source
    QString tfPath;                                                  // any format TfFormats reads; empty: the modality's default
    QString tfMap;                                                   // which map of a ParaView preset file (empty: the first)
    std::function<QString(const QString& kind)> explainMissingKind;  // which plugin a TF kind needs
    QString labels;                                                  // a label map file for the TF (render)
    QString output;                                                  // .png
    QString size = QStringLiteral("512x512");
    double azimuth = 30.0, elevation = 20.0, step = 0.5;
    bool shading = false, preIntegrated = true, fullPreIntegration = false;
    bool legend = false;                           // a colour legend in data units at the right edge
    QString blend = QStringLiteral("composite");   // composite, mip, minip or average
    std::optional<CropRequest> crop;               // --crop (and --crop-outside)
    QStringList planes;                            // --plane x,y,z,nx,ny,nz, each
    QString planesRemove = QStringLiteral("any");  // --planes-remove any|all
    QString lights = QStringLiteral("default");    // --lights default|studio|flat
    QString occlusion, shadows;                    // --ao S, --shadows S (empty: off)
    // movie
    int frames = 120, framesPerSecond = 30;
    double degrees = 360.0;
    QString motion = QStringLiteral("azimuth");  // azimuth, elevation or clip
};

int commandRender(const RenderArguments& args);
// tfdesigner-cli export-paraview: the volume, the TF as ParaView JSON and a pvpython script that
// renders the same view in ParaView (pvpython, pvbatch, mpiexec pvbatch). `output` is the folder.
int commandExportParaView(const RenderArguments& args, bool referenceOriginal);
// tfdesigner-cli movie: a turntable (azimuth or elevation) or a clipping-plane sweep, rendered by
// the CPU renderer and written as MP4 (H.264), WebM (VP9) or numbered PNGs.
int commandMovie(const RenderArguments& args);

}  // namespace cli
