#pragma once
// Opening volumes for the shell: what the user picked or dropped is routed (a session, a DICOM
// folder, DICOMDIR or file, a raw file, several files as one multi-field volume, any other volume
// file), DICOM is scanned and its series chosen in the browser, and loading runs in the
// background with progress and cancel. A volume that opened is handed on with volumeReady; what
// is done with it (the document, recent files, a waiting session) is the window's.

#include "tfd/DicomImport.h"
#include "tfd/JobRunner.h"
#include "tfd/Volume.h"

#include <QObject>

#include <memory>

class QWidget;

namespace tfd::app {

class UserMessages;

class VolumeOpener : public QObject {
    Q_OBJECT
public:
    // `dialogParent` owns the raw-import and DICOM-browser dialogs.
    VolumeOpener(JobRunner& jobs, UserMessages& messages, QWidget* dialogParent);

    // Opens a volume source (file, folder, "sample:", "dicom-series:...") in the background.
    void openSource(const QString& source);
    // Routes what the user picked or dropped (see the file comment).
    void openPaths(const QStringList& paths);

signals:
    void volumeReady(const QString& source, const std::shared_ptr<Volume>& volume);
    // Loading failed or was cancelled: whatever waited for the volume (a session) stops waiting.
    void openAbandoned();
    void openFailed(const QString& message);
    void sessionPicked(const QString& path);
    // A DICOM scan finished; the browser comes next when it found several series.
    void dicomScanned(const QString& path, int seriesCount);

private:
    void scanDicom(const QString& path);
    void openScannedSeries(const QString& path, const std::shared_ptr<const dicom::ScanResult>& scan, int index);
    void fail(const QString& title, const QString& why);
    // What the import did to the volume (resampled, skipped files, ...), in a non-modal box.
    void showImportWarnings(const QString& source, const Volume& volume);

    JobRunner& m_jobs;
    UserMessages& m_messages;
    QWidget* m_dialogParent;
    int m_loadJob = 0;
    int m_scanJob = 0;
};

}  // namespace tfd::app
