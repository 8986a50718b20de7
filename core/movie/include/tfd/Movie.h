#pragma once
#include "tfd/tfmovie_export.h"
// What a movie shows and how it is made: the frames of a turntable (about the vertical axis, or
// in elevation), of a clipping-plane sweep, or of a walk through history nodes, rendered by the
// CPU reference renderer on one thread while the previous frame is encoded on another, so the
// encoding hides behind the rendering.

#include "tfd/CpuRenderer.h"
#include "tfd/JobRunner.h"
#include "tfd/TransferFunction.h"
#include "tfd/ViewState.h"
#include "tfd/Volume.h"

#include <QCoreApplication>

#include <memory>
#include <vector>

namespace tfd {

class DerivedData;

// CropSweep: the crop box's top face (grid z) from where it is down to the box's bottom, the
// volume peeled away slice by slice (the whole volume when no box is on).
enum class MovieMotion { Azimuth, Elevation, ClipSweep, HistoryWalk, CropSweep };

struct MovieFrame {
    ViewState view;
    std::shared_ptr<const TransferFunction> tf;
};

struct MovieRequest {
    std::shared_ptr<const Volume> volume;
    MovieMotion motion = MovieMotion::Azimuth;
    ViewState start;                                            // the camera and clipping plane to start from
    std::shared_ptr<const TransferFunction> tf;                 // for the motions that keep one TF
    std::vector<std::shared_ptr<const TransferFunction>> walk;  // HistoryWalk: the nodes' TFs, in order
    int frames = 120;
    int framesPerSecond = 30;
    double degrees = 360.0;  // Azimuth, Elevation: the turn over the whole movie
    RenderOptions render;    // size, step, shading, lighting, background
    bool legend = false;     // a colour legend on each frame (1D TFs)
    QString path;            // .mp4, .webm, or a PNG pattern / folder
};

struct MovieResult {
    int frames = 0;
    double renderSeconds = 0;  // the frames alone
    double totalSeconds = 0;   // with encoding and writing
};

class TFMOVIE_EXPORT Movie {
    Q_DECLARE_TR_FUNCTIONS(tfd::Movie)

public:
    // The frames a request describes (the views and TFs; nothing rendered).
    static std::vector<MovieFrame> frames(const MovieRequest& request);
    // Renders and writes the whole movie; progress per frame, cancel between frames (the file
    // written so far is removed). nullopt with `error` set on failure or cancel.
    static std::optional<MovieResult> make(const MovieRequest& request, JobControl& control, QString* error);
    static std::optional<MovieMotion> motionByName(const QString& name);  // azimuth, elevation, clip, crop, history
};

}  // namespace tfd
