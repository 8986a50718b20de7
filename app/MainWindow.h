#pragma once

// The shell's main window composes: the 3D view in the centre, one dock per plugin panel, the
// menus, the status bar with background-job progress, drag and drop and window state. The work
// behind the menus is its controllers': VolumeOpener (opening, DICOM scans), SessionController
// (sessions, autosave, recovery, recent files), Exporter (TF, image, movie, ParaView), and the GL
// thumbnail service (render/GlThumbnailService).

#include "UserMessages.h"
#include "render/GlThumbnailService.h"
#include "tfd/Document.h"
#include "tfd/JobRunner.h"
#include "tfd/MemoryAccount.h"
#include "tfd/Movie.h"
#include "tfd/PluginManager.h"

#include <QMainWindow>

#include <memory>

class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;

namespace tfd {
class HostContext;
class InteractionState;
}  // namespace tfd

namespace tfd::app {

class Exporter;
class MprPanel;
class SessionController;
class VolumeOpener;
class VolumeView;
class WorkspaceLayout;

class MainWindow : public QMainWindow, public UserMessages {
    Q_OBJECT
public:
    // pluginPaths: where to look for plugins (empty: PluginManager::defaultSearchPaths()).
    explicit MainWindow(const QStringList& pluginPaths = {}, QWidget* parent = nullptr);
    ~MainWindow() override;

    Document& document() { return m_doc; }
    JobRunner& jobs() { return m_jobs; }
    const PluginManager& plugins() const { return m_plugins; }
    VolumeView* view() const { return m_view; }
    // What the views and designers share (the probe, the view's visibility, the selected range).
    InteractionState& interaction();
    // Every copy of the open volume the window holds: its fields, derived data, the 3D view's and
    // the thumbnail service's textures (Help > Memory, --memory-report).
    MemoryAccount memoryAccount() const;
    PluginContext& pluginContext();  // what the plugins see (tests drive the services through it)
    MprPanel* slices() const { return m_mpr; }
    QList<QDockWidget*> pluginDocks() const { return m_pluginDocks; }
    WorkspaceLayout& workspace() { return *m_workspace; }
    // What the last session opened could not show (TF kinds and plugin states whose plugin is not
    // loaded): kept unchanged and saved back.
    const QStringList& sessionNotes() const;

    // The shell's controllers (opening volumes, sessions, files out), composed here.
    VolumeOpener& opener() { return *m_opener; }
    SessionController& sessions() { return *m_sessions; }
    Exporter& exporter() { return *m_exporter; }

    // Opens a volume source (file, folder, or "sample:") in the background.
    void openSource(const QString& source);
    // What the user picked or dropped (VolumeOpener::openPaths).
    void openPaths(const QStringList& paths);
    bool saveSession(const QString& path);
    void openSession(const QString& path);
    bool importTransferFunction(const QString& path);
    bool exportTransferFunction(const QString& path);
    // The main view as a PNG of `size`, with a colour legend when asked (File > Export Image).
    bool exportImageTo(const QString& path, QSize size, bool legend);
    // A movie of the main view in the background (File > Export Movie); returns the job's id.
    int exportMovieTo(const QString& path, MovieRequest request);
    // The volume, TF and a pvpython script for the same view (File > Export to ParaView).
    bool exportToParaView(const QString& directory);
    // Writes the recovery file now (autosave does this on its own after changes).
    bool autosaveNow();
    // Autosave's schedule (tests shorten it to see the timer fire).
    void setAutosaveSchedule(int delayMs, int minIntervalMs);
    // Offers the recovery files crashed sessions left behind; returns whether one was opened.
    bool offerRecovery();

    // UserMessages: the status bar, a non-modal error box, a dismissable bar over the 3D view.
    void showStatus(const QString& text, int timeoutMs = 0) override;
    void showError(const QString& title, const QString& text) override;
    void showNotice(const QString& text) override;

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
    void createFileMenu();
    void createViewMenu();
    void createPluginDocks();
    void createFieldSelector();
    void createSliceDock();
    void createRenderDock();
    void createControllers();
    void updateTitle();
    void showAbout();
    // Help > Memory: where the open volume's memory goes (MemoryAccount).
    void showMemory();
    void finishOpening(const QString& source, const std::shared_ptr<Volume>& volume);

    Document m_doc;
    JobRunner m_jobs;
    PluginManager m_plugins;
    std::unique_ptr<HostContext> m_context;
    std::unique_ptr<gl::GlThumbnailService> m_thumbnails;
    VolumeView* m_view = nullptr;
    std::unique_ptr<WorkspaceLayout> m_workspace;
    VolumeOpener* m_opener = nullptr;
    SessionController* m_sessions = nullptr;
    Exporter* m_exporter = nullptr;
    MprPanel* m_mpr = nullptr;
    QDockWidget* m_renderDock = nullptr;
    QDockWidget* m_sliceDock = nullptr;
    QMenu* m_viewMenu = nullptr;
    QMenu* m_recentMenu = nullptr;
    QLabel* m_volumeLabel = nullptr;
    QComboBox* m_fieldSelector = nullptr;
    QList<QDockWidget*> m_pluginDocks;
};

}  // namespace tfd::app
