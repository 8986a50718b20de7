#include "RenderCommand.h"
#include "CliOutput.h"
#include "TfFiles.h"

#include "tfd/CpuRenderer.h"
#include "tfd/DerivedData.h"
#include "tfd/Presets.h"
#include "tfd/TfFormats.h"
#include "tfd/TransferFunction.h"
#include "tfd/VolumeIO.h"

#include <QElapsedTimer>
#include <QRegularExpression>

namespace cli {

int commandRender(const RenderArguments& a) {
    if (a.output.isEmpty()) {
        err() << text("render needs -o image.png") << Qt::endl;
        return 2;
    }
    static const QRegularExpression sizeForm(QStringLiteral("^(\\d+)x(\\d+)$"));
    const auto size = sizeForm.match(a.size);
    if (!size.hasMatch() || size.captured(1).toInt() < 1 || size.captured(2).toInt() < 1 || size.captured(1).toInt() > 16384 ||
        size.captured(2).toInt() > 16384) {
        err() << text("--size must be WxH, each from 1 to 16384 (e.g. 3840x2160).") << Qt::endl;
        return 2;
    }
    if (!(a.step > 0.01 && a.step <= 16.0)) {
        err() << text("--step must be a sample distance in voxels from 0.01 to 16.") << Qt::endl;
        return 2;
    }
    tfd::NullJobControl control;
    QString error;
    auto volume = tfd::VolumeIO::open(a.source, control, &error);
    if (!volume) {
        err() << error << Qt::endl;
        return 1;
    }
    std::unique_ptr<tfd::TransferFunction> tf;
    if (a.tfPath.isEmpty()) {
        tf = tfd::defaultTransferFunction(*volume);
    } else {
        // Any kind: a plugin's own kind reads through the factory its plugin registered.
        tf = readTransferFunction(a.tfPath, a.tfMap, volume->primary().range(), &error);
        if (!tf) {
            err() << error << Qt::endl;
            return 1;
        }
    }
    tfd::ViewState view;
    view.camera.azimuth = float(a.azimuth);
    view.camera.elevation = float(a.elevation);
    tfd::RenderOptions options;
    options.size = QSize(size.captured(1).toInt(), size.captured(2).toInt());
    options.stepVoxels = float(a.step);
    options.shading = a.shading;
    options.preIntegrated = a.preIntegrated || a.fullPreIntegration;
    options.fullPreIntegration = a.fullPreIntegration;
    QElapsedTimer timer;
    timer.start();
    // What the TF's classification reads (a 2D TF's gradient magnitude) is computed first.
    tfd::DerivedData derived;
    derived.reset(volume);
    try {
        tf->prepare({volume, &derived, nullptr});
    } catch (const std::exception& e) {
        err() << QString::fromUtf8(e.what()) << Qt::endl;
        return 1;
    }
    const QImage image = tfd::renderVolume(*volume, *tf, view, options, nullptr, &derived, &error);
    const double ms = double(timer.nsecsElapsed()) * 1e-6;
    if (image.isNull()) {
        err() << error << Qt::endl;
        return 1;
    }
    if (!image.save(a.output)) {
        err() << text("%1: cannot be written.").arg(a.output) << Qt::endl;
        return 1;
    }
    out() << text("%1: %2 x %3, CPU reference renderer, %4 ms").arg(a.output).arg(image.width()).arg(image.height()).arg(ms, 0, 'f', 0) << Qt::endl;
    return 0;
}

}  // namespace cli
