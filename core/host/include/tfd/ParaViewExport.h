#pragma once
#include "tfd/tfhost_export.h"
// A design handed to ParaView: the volume (.vti, or the original file where ParaView reads it),
// the TF as ParaView JSON and a pvpython script that sets up the same volume representation:
// TF, scalar opacity unit distance, shading coefficients, background and camera. The script
// runs under pvpython, pvbatch and `mpiexec -n N pvbatch` (distributed rendering, IceT
// compositing), so data past one machine is rendered with exactly the design made here.
//
// What ParaView's volume representation cannot take is said in `notes`: the clipping plane,
// TF kinds other than 1D, a volume's direction matrix when the data is written as .vti (our
// renderers draw the grid axis-aligned).

#include "tfd/CpuRenderer.h"
#include "tfd/TransferFunction1D.h"
#include "tfd/ViewState.h"
#include "tfd/Volume.h"

#include <QCoreApplication>
#include <QStringList>

namespace tfd {

struct ParaViewExportRequest {
    const Volume* volume = nullptr;
    const TransferFunction* tf = nullptr;
    ViewState view;
    RenderOptions render;            // size, step, shading, lighting, background
    QString sourcePath;              // the volume's file, for referencing it instead of copying
    bool referenceOriginal = false;  // point the script at sourcePath when ParaView reads its format
    QString directory;               // created if missing
};

struct ParaViewExportResult {
    QString dataPath, tfPath, scriptPath;
    QStringList notes;  // what ParaView does not get, one phrase each
};

class TFHOST_EXPORT ParaViewExport {
    Q_DECLARE_TR_FUNCTIONS(tfd::ParaViewExport)

public:
    static std::optional<ParaViewExportResult> write(const ParaViewExportRequest& request, QString* error);
    // File suffixes ParaView 5.11 opens as image data with the readers the script relies on.
    static bool paraViewReads(const QString& path);
};

}  // namespace tfd
