#pragma once

// The shell's main window: the 3D view in the centre, one dock per plugin panel, the menus,
// the status bar with background-job progress, recent files, drag and drop, window state.

#include "render/OffscreenRenderer.h"
#include "tfd/DicomImport.h"
#include "tfd/Document.h"
#include "tfd/JobRunner.h"
#include "tfd/MemoryAccount.h"
#include "tfd/Movie.h"
#include "tfd/PluginManager.h"

#include <QElapsedTimer>
#include <QJsonObject>

#include <QMainWindow>
#include <QTimer>

#include <memory>

class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;

namespace tfd {
class HostContext;
}

namespace tfd::app {

class MprPanel;
class VolumeView;
class WorkspaceLayout;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // pluginPaths: where to look for plugins (empty: PluginManager::defaultSearchPaths()).
    explicit MainWindow(const QStringList& pluginPaths = {}, QWidget* parent = nullptr);
    ~MainWindow() override;

    Document& document() { return m_doc; }
    JobRunner& jobs() { return m_jobs; }
    const PluginManager& plugins() const { return m_plugins; }
    VolumeView* view() const { return m_view; }
    // Every copy of the open volume the window holds: its fields, derived data, the 3D view's and
    // the thumbnail service's textures (Help > Memory, --memory-report).
    MemoryAccount memoryAccount() const;
    PluginContext& pluginContext();  // what the plugins see (tests drive the services through it)
    MprPanel* slices() const { return m_mpr; }
    QList<QDockWidget*> pluginDocks() const { return m_pluginDocks; }
    WorkspaceLayout& workspace() { return *m_workspace; }
    // What the last session opened could not show (TF kinds and plugin states whose plugin is not
    // loaded): kept unchanged and saved back.
    const QStringList& sessionNotes() const { return m_sessionNotes; }

    // Opens a volume source (file, folder, or "sample:") in the background.
    void openSource(const QString& source);
    // What the user picked or dropped: a session, a DICOM folder / DICOMDIR / file (scanned in
    // the background, the browser shown when it holds several series), a raw file (the raw
    // dialog when its name does not say enough), several files (one multi-field volume), or any
    // other volume file.
    void openPaths(const QStringList& paths);
    bool saveSession(const QString& path);
    void openSession(const QString& path);
    bool importTransferFunction(const QString& path);
    bool exportTransferFunction(const QString& path);
    // The main view as a PNG of `size`, with a colour legend when asked (File > Export Image).
    bool exportImageTo(const QString& path, QSize size, bool legend);
    // A movie of the main view in the background (File > Export Movie); returns the job's id.
    // `request` gives the motion, frames, rate, turn, size and legend; movieExported follows.
    int exportMovieTo(const QString& path, MovieRequest request);
    // The volume, TF and a pvpython script for the same view (File > Export to ParaView).
    bool exportToParaView(const QString& directory);
    // A note over the 3D view with a Dismiss button (session notes, what an export dropped).
    void showNotice(const QString& text);
    void exportMovie();
    // Writes the recovery file now (autosave does this on its own after changes).
    bool autosaveNow();
    // Autosave's schedule: `delay` after a change, at most once per `minInterval` (3 s and 60 s;
    // tests shorten them to see the timer fire).
    void setAutosaveSchedule(int delayMs, int minIntervalMs);
    // Offers the recovery files crashed sessions left behind; returns whether one was opened.
    // TFD_RECOVERY=accept|discard answers without asking (tests, scripts).
    bool offerRecovery();

signals:
    void volumeOpened(const QString& source);
    // A DICOM scan finished; the browser comes next when it found several series.
    void dicomScanned(const QString& path, int seriesCount);
    void openFailed(const QString& message);
    void movieExported(const QString& path, bool written);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    void createPluginDocks();
    void createFieldSelector();
    void createSliceDock();
    void createRenderDock();
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void updateTitle();
    void showError(const QString& title, const QString& text);
    void exportImage();
    void showAboutPlugins();
    void showPreferences();
    void showAbout();
    // Help > Memory: where the open volume's memory goes (MemoryAccount).
    void showMemory();
    void scheduleAutosave();
    QJsonObject pluginStates() const;
    void applySession(const QString& path);
    void scanDicom(const QString& path);
    void openScannedSeries(const QString& path, std::shared_ptr<const dicom::ScanResult> scan, int index);
    void finishOpening(const QString& source, const std::shared_ptr<Volume>& volume);
    void showImportWarnings(const QString& source, const Volume& volume);

    Document m_doc;
    JobRunner m_jobs;
    PluginManager m_plugins;
    std::unique_ptr<HostContext> m_context;
    // The thumbnail service's GL renderer: its own context, so the main view is never disturbed.
    std::unique_ptr<gl::OffscreenRenderer> m_thumbnailGl;
    std::weak_ptr<const Volume> m_thumbnailVolume;
    bool m_thumbnailGlFailed = false;
    std::vector<QImage> renderThumbnailsGl(const std::vector<std::shared_ptr<const TransferFunction>>& tfs, const ViewState& view,
                                           const ThumbnailOptions& options);
    VolumeView* m_view = nullptr;
    std::unique_ptr<WorkspaceLayout> m_workspace;
    MprPanel* m_mpr = nullptr;
    QDockWidget* m_renderDock = nullptr;
    QDockWidget* m_sliceDock = nullptr;
    QMenu* m_viewMenu = nullptr;
    QMenu* m_recentMenu = nullptr;
    QLabel* m_volumeLabel = nullptr;
    QComboBox* m_fieldSelector = nullptr;
    QList<QDockWidget*> m_pluginDocks;
    QString m_sessionPath;
    QString m_pendingSession;  // a session waiting for its volume to load
    QJsonObject m_unloadedPluginStates;
    QStringList m_sessionNotes;
    int m_loadJob = 0;
    int m_scanJob = 0;
    QTimer* m_autosave = nullptr;
    int m_autosaveDelayMs = 3'000, m_autosaveIntervalMs = 60'000;
    QElapsedTimer m_sinceAutosave;
};

}  // namespace tfd::app
