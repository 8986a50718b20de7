#include "Exporter.h"

#include "ExportImageDialog.h"
#include "MovieDialog.h"
#include "UserMessages.h"
#include "VolumeView.h"
#include "tfd/ColourLegend.h"
#include "tfd/Document.h"
#include "tfd/ParaViewExport.h"
#include "tfd/TfFileDetails.h"
#include "tfd/TfFormats.h"
#include "tfd/VolumeIO.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QImageWriter>
#include <QInputDialog>

namespace tfd::app {

Exporter::Exporter(Document& document, VolumeView& view, JobRunner& jobs, UserMessages& messages, QWidget* dialogParent)
    : QObject(dialogParent), m_doc(document), m_view(view), m_jobs(jobs), m_messages(messages), m_dialogParent(dialogParent) {}

bool Exporter::importTransferFunction(const QString& path) {
    QString error;
    std::optional<ValueRange> range;
    if (m_doc.volume()) range = m_doc.volume()->primary().range();
    // A ParaView preset file of several maps: the user picks one by name.
    QString map;
    const QStringList maps = paraViewMapNames(path);
    if (maps.size() > 1) {
        QInputDialog chooser(m_dialogParent);
        chooser.setObjectName(QStringLiteral("paraViewMapChooser"));
        chooser.setWindowTitle(tr("Import Transfer Function"));
        chooser.setLabelText(tr("%1 holds %2 colour maps. Import:").arg(QFileInfo(path).fileName()).arg(maps.size()));
        chooser.setComboBoxItems(maps);
        if (chooser.exec() != QDialog::Accepted) return false;
        map = chooser.textValue();
    }
    auto tf = TfFormats::read(path, TfReadOptions{range, map}, &error);
    if (!tf) {
        m_messages.showError(tr("Import Transfer Function"), error);
        return false;
    }
    m_doc.editTransferFunction(std::move(tf), map.isEmpty() ? tr("Import %1").arg(QFileInfo(path).fileName())
                                                            : tr("Import %1 from %2").arg(map, QFileInfo(path).fileName()));
    // Slicer keeps the shading with the TF: the view takes it, and says so.
    if (const auto shading = slicerShading(path)) {
        gl::RenderSettings settings = m_view.settings();
        settings.shading = shading->shade;
        settings.lighting.ambient = shading->ambient;
        settings.lighting.diffuse = shading->diffuse;
        settings.lighting.specular = shading->specular;
        settings.lighting.shininess = shading->power;
        m_view.setSettings(settings);
        m_messages.showNotice(tr("Imported %1 with its shading: %2, ambient %3, diffuse %4, specular %5, power %6 (View > Rendering).")
                                  .arg(QFileInfo(path).fileName(), shading->shade ? tr("on") : tr("off"))
                                  .arg(double(shading->ambient))
                                  .arg(double(shading->diffuse))
                                  .arg(double(shading->specular))
                                  .arg(double(shading->power)));
    }
    m_messages.showStatus(tr("Imported %1").arg(path), 5000);
    return true;
}

bool Exporter::exportTransferFunction(const QString& path) {
    QString error;
    // Slicer's files keep the view's shading too.
    const gl::RenderSettings& settings = m_view.settings();
    const SlicerShading shading{settings.shading, settings.lighting.ambient, settings.lighting.diffuse, settings.lighting.specular,
                                settings.lighting.shininess};
    // Classified over the open volume: a plugin's kind with one colour per value goes to other
    // tools' formats as its 1D table.
    std::optional<ClassifyContext> context;
    if (m_doc.volume()) context.emplace(ClassifyContext{*m_doc.volume(), &m_doc.derived()});
    const ClassifyContext* classify = context ? &*context : nullptr;
    if (!TfFormats::write(m_doc.transferFunction(), path, TfWriteOptions{classify, shading}, &error)) {
        m_messages.showError(tr("Export Transfer Function"), error);
        return false;
    }
    m_messages.showStatus(tr("Exported %1").arg(path), 5000);
    // What the other tool's format could not keep, said where the user looks, until dismissed.
    const auto format = TfFormats::formatForPath(path, &m_doc.transferFunction(), classify);
    const QStringList lost = format ? TfFormats::lostIn(m_doc.transferFunction(), *format, classify) : QStringList{};
    if (!lost.isEmpty()) {
        m_messages.showNotice(tr("Exported %1; the format cannot hold: %2.").arg(QFileInfo(path).fileName(), lost.join(QStringLiteral("; "))));
    }
    return true;
}

// Offered for every TF with one colour per value, of whichever kind (its classification says).
bool Exporter::hasLegend() const { return m_doc.volume() && legendTransferFunction(m_doc.transferFunction(), *m_doc.volume()) != nullptr; }

void Exporter::exportImage() {
    ExportImageDialog options(m_view.size(), hasLegend(), m_dialogParent);
    if (options.exec() != QDialog::Accepted) return;
    const QString path = QFileDialog::getSaveFileName(m_dialogParent, tr("Export Image"), QStringLiteral("tfdesigner.png"), tr("PNG images (*.png)"));
    if (!path.isEmpty()) exportImageTo(path, options.imageSize(), options.legend());
}

bool Exporter::exportImageTo(const QString& path, QSize size, bool legend) {
    QImage image = m_view.renderImage(size);
    if (legend && m_doc.volume()) paintColourLegend(image, m_doc.transferFunction(), *m_doc.volume());
    QImageWriter writer(path, "png");
    if (!writer.write(image)) {
        m_messages.showError(tr("Export Image"), tr("%1: %2").arg(path, writer.errorString()));
        return false;
    }
    m_messages.showStatus(tr("Exported %1 (%2 x %3)").arg(path).arg(size.width()).arg(size.height()), 5000);
    return true;
}

void Exporter::exportMovie() {
    if (!m_doc.volume()) return;
    MovieDialog options(m_view.size(), int(m_doc.history()->nodeIds().size()), hasLegend(), m_dialogParent);
    if (options.exec() != QDialog::Accepted) return;
    const QString path = QFileDialog::getSaveFileName(m_dialogParent, tr("Export Movie"), QStringLiteral("tfdesigner.mp4"),
                                                      tr("MP4 video, H.264 (*.mp4);;WebM video, VP9 (*.webm);;PNG frames (a folder name)"));
    if (path.isEmpty()) return;
    MovieRequest request = options.request();
    exportMovieTo(path, request);
}

int Exporter::exportMovieTo(const QString& path, MovieRequest request) {
    if (!m_doc.volume()) return 0;
    request.volume = m_doc.volume();
    request.start = m_doc.viewState();
    request.tf = m_doc.transferFunctionShared();
    for (int id : m_doc.history()->nodeIds()) request.walk.push_back(m_doc.history()->node(id)->tf);
    // The view's classification, sample distance, shading and background, at the movie's size.
    request.render = gl::referenceOptions(m_view.settings(), request.render.size);
    request.path = path;
    auto error = std::make_shared<QString>();
    // In the background, with the job bar's progress and cancel; the view stays usable.
    return m_jobs.run<MovieResult>(
        tr("Movie %1").arg(QFileInfo(path).fileName()),
        [request, error](JobControl& control) {
            auto result = Movie::make(request, control, error.get());
            if (!result) throw std::runtime_error(error->toStdString());
            return *result;
        },
        [this, path](const JobOutcome& outcome, std::optional<MovieResult>& result) {
            if (outcome.status == JobOutcome::Status::Finished && result) {
                m_messages.showStatus(tr("Exported %1: %2 frames in %3 s").arg(path).arg(result->frames).arg(result->totalSeconds, 0, 'f', 1), 8000);
                emit movieExported(path, true);
            } else {
                if (outcome.status == JobOutcome::Status::Failed)
                    m_messages.showError(tr("Export Movie"), outcome.error);
                else
                    m_messages.showStatus(tr("The movie %1 was cancelled.").arg(path), 5000);
                emit movieExported(path, false);
            }
        });
}

bool Exporter::exportToParaView(const QString& directory) {
    if (!m_doc.volume()) return false;
    ParaViewExportRequest request;
    request.volume = m_doc.volume().get();
    request.tf = &m_doc.transferFunction();
    request.view = m_doc.viewState();
    request.render = gl::referenceOptions(m_view.settings(), m_view.size());
    request.sourcePath = VolumeIO::pathOf(m_doc.volumeSource());
    request.referenceOriginal = true;  // the file the user opened, when ParaView reads it
    request.directory = directory;
    QString error;
    const auto result = ParaViewExport::write(request, &error);
    if (!result) {
        m_messages.showError(tr("Export to ParaView"), error);
        return false;
    }
    QString text = tr("Exported to ParaView in %1: run \"pvpython %2\" (or pvbatch, or mpiexec -n N pvbatch, with --screenshot out.png).")
                       .arg(directory, QFileInfo(result->scriptPath).fileName());
    if (!result->notes.isEmpty()) text += QLatin1Char(' ') + tr("ParaView does not get: %1.").arg(result->notes.join(QStringLiteral("; ")));
    m_messages.showNotice(text);
    return true;
}

}  // namespace tfd::app
