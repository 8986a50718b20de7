#pragma once
// What leaves (and enters) the shell as files: transfer functions in every registered format (with
// Slicer's shading), the view as a PNG with its colour legend, a movie in the background, and a
// ParaView scene. Each says what the target format could not keep.

#include "tfd/JobRunner.h"
#include "tfd/Movie.h"

#include <QObject>
#include <QSize>

class QWidget;

namespace tfd {
class Document;
}

namespace tfd::app {

class UserMessages;
class VolumeView;

class Exporter : public QObject {
    Q_OBJECT
public:
    Exporter(Document& document, VolumeView& view, JobRunner& jobs, UserMessages& messages, QWidget* dialogParent);

    bool importTransferFunction(const QString& path);
    bool exportTransferFunction(const QString& path);
    // File > Export Image and File > Export Movie: their dialogs, then the export.
    void exportImage();
    void exportMovie();
    // The main view as a PNG of `size`, with a colour legend when asked.
    bool exportImageTo(const QString& path, QSize size, bool legend);
    // A movie of the main view in the background; returns the job's id. `request` gives the
    // motion, frames, rate, turn, size and legend; movieExported follows.
    int exportMovieTo(const QString& path, MovieRequest request);
    // The volume, TF and a pvpython script for the same view.
    bool exportToParaView(const QString& directory);

signals:
    void movieExported(const QString& path, bool written);

private:
    bool hasLegend() const;

    Document& m_doc;
    VolumeView& m_view;
    JobRunner& m_jobs;
    UserMessages& m_messages;
    QWidget* m_dialogParent;
};

}  // namespace tfd::app
