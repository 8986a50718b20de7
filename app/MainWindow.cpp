#include "MainWindow.h"

#include "AboutPluginsDialog.h"
#include "CropBoxPanel.h"
#include "Exporter.h"
#include "FieldSelector.h"
#include "JobProgressWidget.h"
#include "MprPanel.h"
#include "PreferencesDialog.h"
#include "RenderSettingsPanel.h"
#include "SessionController.h"
#include "UserGuideDialog.h"
#include "ViewActions.h"
#include "VolumeOpener.h"
#include "VolumeView.h"
#include "WorkspaceLayout.h"
#include "tfd/HostContext.h"
#include "tfd/Session.h"
#include "tfd/TfFormats.h"
#include "tfd/Version.h"
#include "tfd/VolumeIO.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QUndoView>

namespace tfd::app {

namespace {

// A dock's content in a scroll area: a panel that wants more room than its dock has scrolls
// instead of pushing the 3D view (or the window) aside.
QWidget* scrollable(QWidget* panel) {
    auto* scroll = new QScrollArea;
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    return scroll;
}
}  // namespace

MainWindow::MainWindow(const QStringList& pluginPaths, QWidget* parent) : QMainWindow(parent) {
    setObjectName(QStringLiteral("MainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/tfdesigner/icons/tfdesigner.svg")));
    setAcceptDrops(true);
    setDockNestingEnabled(true);

    m_context = std::make_unique<HostContext>(
        m_doc, m_jobs, [this](QSize size) { return m_view->renderImage(size); },
        [this](const QString& message, int timeout) { showStatus(message, timeout); });
    m_view = new VolumeView(&m_doc, &m_context->interaction(), &m_jobs, this);
    m_workspace = std::make_unique<WorkspaceLayout>(this, m_view);
    m_thumbnails = std::make_unique<gl::GlThumbnailService>(m_doc, [this] { return m_view->settings(); });
    m_context->setThumbnailRenderer(
        [this](const auto& tfs, const ViewState& view, const ThumbnailOptions& options) { return m_thumbnails->render(tfs, view, options); });
    m_context->setWorkspace(m_workspace.get());
    m_context->setThumbnailBackground(m_view->settings().background);
    connect(m_view, &VolumeView::settingsChanged, this, [this] { m_context->setThumbnailBackground(m_view->settings().background); });

    m_volumeLabel = new QLabel(this);
    statusBar()->addPermanentWidget(m_volumeLabel);
    statusBar()->addPermanentWidget(new JobProgressWidget(&m_jobs, this));
    connect(m_view, &VolumeView::glReady, this, [this](bool ok, const QString& description) {
        if (!ok)
            showError(tr("3D view"), description);
        else
            showStatus(tr("Rendering with %1").arg(description), 5000);
    });
    connect(&m_doc, &Document::volumeChanged, this, &MainWindow::updateTitle);
    connect(m_doc.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);

    createControllers();
    createActions();
    addToolBar(new FieldSelector(m_doc, this));
    if (!pluginPaths.isEmpty()) m_plugins.setSearchPaths(pluginPaths);
    m_plugins.loadAll(*m_context);
    for (const PluginSpec* failed : m_plugins.failed()) qWarning("Plugin %s: %s", qPrintable(failed->file), qPrintable(failed->error));
    createPluginDocks();
    createSliceDock();
    createRenderDock();
    if (!m_plugins.failed().empty())
        showStatus(tr("%n plugin(s) could not be loaded: see Plugins > About Plugins.", nullptr, int(m_plugins.failed().size())), 8000);

    // The default arrangement (View > Reset Layout brings it back), then what the user left.
    QSettings settings;
    const QRect screen = QGuiApplication::primaryScreen() ? QGuiApplication::primaryScreen()->availableGeometry() : QRect(0, 0, 1600, 1000);
    resize(std::min(1600, screen.width()), std::min(1000, screen.height()));
    m_workspace->captureDefault();
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    updateTitle();
}

MainWindow::~MainWindow() {
    // A normal end leaves no recovery file behind; only a crash does.
    QFile::remove(Session::recoveryPath());
    m_jobs.cancelAll();
    m_jobs.waitForDone();
    // The controllers watch the document: they go before it does, not after with the window's
    // children.
    delete m_sessions;
    delete m_exporter;
    delete m_opener;
    // Panels belong to plugins' code: remove them before the plugins shut down.
    for (QDockWidget* dock : std::as_const(m_pluginDocks)) delete dock;
    m_pluginDocks.clear();
    m_plugins.shutdownAll();
}

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open Volume..."), this, [this] {
        // Several files at once become one multi-field volume (the fields of a simulation).
        const QStringList paths = QFileDialog::getOpenFileNames(this, tr("Open Volume (several files: one multi-field volume)"), {},
                                                                VolumeIO::nameFilters().join(";;"));
        if (!paths.isEmpty()) openPaths(paths);
    });
    open->setShortcut(QKeySequence::Open);
    file->addAction(tr("Open &DICOM Folder..."), this,
                    [this] {
                        const QString folder = QFileDialog::getExistingDirectory(this, tr("Open DICOM Folder (a PACS export, CD or USB)"));
                        if (!folder.isEmpty()) openPaths({folder});
                    })
        ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    file->addAction(tr("Open &Sample Volume"), this, [this] { openSource(VolumeIO::sampleSource()); });
    file->addMenu(m_recentMenu);
    file->addSeparator();
    QAction* openSessionAction = file->addAction(tr("Open Sess&ion..."), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open Session"), {}, tr("TF Designer sessions (*.tfds)"));
        if (!path.isEmpty()) openSession(path);
    });
    openSessionAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    QAction* save = file->addAction(tr("Save Session &As..."), this, [this] {
        QString path = QFileDialog::getSaveFileName(this, tr("Save Session"), m_sessions->path(), tr("TF Designer sessions (*.tfds)"));
        if (path.isEmpty()) return;
        if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".tfds");
        saveSession(path);
    });
    save->setShortcut(QKeySequence::SaveAs);
    file->addAction(tr("&Import Transfer Function..."), this,
                    [this] {
                        const QString path = QFileDialog::getOpenFileName(this, tr("Import Transfer Function"), {},
                                                                          TfFormats::nameFilters().join(";;"));
                        if (!path.isEmpty()) importTransferFunction(path);
                    })
        ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    file->addAction(tr("E&xport Transfer Function..."), this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export Transfer Function"), QStringLiteral("transfer-function.json"),
                                                          TfFormats::nameFilters().join(";;"));
        if (!path.isEmpty()) exportTransferFunction(path);
    });
    file->addAction(tr("&Export Image..."), m_exporter, &Exporter::exportImage)->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    file->addAction(tr("Export &Movie..."), m_exporter, &Exporter::exportMovie);
    file->addAction(tr("Export to &ParaView..."), this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Export to ParaView: choose a folder"));
        if (!dir.isEmpty()) exportToParaView(dir);
    });
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_doc.undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setObjectName(QStringLiteral("actionUndo"));
    QAction* redo = m_doc.undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    redo->setObjectName(QStringLiteral("actionRedo"));
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(tr("&Preferences..."), this, [this] { PreferencesDialog(this).exec(); })->setShortcut(QKeySequence::Preferences);

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    ViewActions::addTo(m_viewMenu, m_view, &m_doc);
    m_viewMenu->addAction(tr("Reset &Layout"), this, [this] { m_workspace->resetLayout(); });
    m_viewMenu->addSeparator();
    auto* undoDock = new QDockWidget(tr("Undo History"), this);
    undoDock->setObjectName(QStringLiteral("dock_undo_history"));
    undoDock->setWidget(new QUndoView(m_doc.undoStack(), undoDock));
    addDockWidget(Qt::RightDockWidgetArea, undoDock);
    undoDock->hide();
    m_viewMenu->addAction(undoDock->toggleViewAction());

    QMenu* plugins = menuBar()->addMenu(tr("&Plugins"));
    plugins->addAction(tr("&About Plugins..."), this, [this] { AboutPluginsDialog(m_plugins, this).exec(); });

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* guide = help->addAction(tr("&User Guide"), this, [this] { UserGuideDialog::showBeside(this); });
    guide->setObjectName(QStringLiteral("userGuideAction"));
    guide->setShortcut(QKeySequence::HelpContents);
    help->addAction(tr("&Memory..."), this, &MainWindow::showMemory);
    help->addAction(tr("&About TF Designer"), this, &MainWindow::showAbout);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::createPluginDocks() {
    m_viewMenu->addSeparator();
    QList<QDockWidget*> front;
    for (const PluginSpec* spec : m_plugins.initialized()) {
        QWidget* panel = nullptr;
        try {
            panel = spec->instance->createPanel(this);
        } catch (const std::exception& e) {
            qWarning("Plugin %s failed to create its panel: %s", qPrintable(spec->id), e.what());
        }
        if (!panel) continue;
        auto* dock = new QDockWidget(spec->instance->panelTitle(), this);
        dock->setObjectName(QStringLiteral("dock_") + spec->id);
        dock->setWidget(scrollable(panel));
        const Qt::DockWidgetArea area = spec->dockArea == QLatin1String("left")    ? Qt::LeftDockWidgetArea
                                        : spec->dockArea == QLatin1String("right") ? Qt::RightDockWidgetArea
                                                                                   : Qt::BottomDockWidgetArea;
        // Panels sharing an area are tabbed: each keeps a useful size.
        QDockWidget* sibling = nullptr;
        for (QDockWidget* other : std::as_const(m_pluginDocks))
            if (dockWidgetArea(other) == area) sibling = other;
        addDockWidget(area, dock);
        if (sibling) tabifyDockWidget(sibling, dock);
        m_viewMenu->addAction(dock->toggleViewAction());
        m_pluginDocks.append(dock);
        if (spec->dockFront) front.append(dock);
    }
    // Tabbing puts the last panel in front; the ones that ask to be first are raised instead.
    // A tab bar exists only once the window is laid out, so raise them when the event loop runs.
    QTimer::singleShot(0, this, [front] {
        for (QDockWidget* dock : front) dock->raise();
    });
}

PluginContext& MainWindow::pluginContext() { return *m_context; }

void MainWindow::createRenderDock() {
    m_renderDock = new QDockWidget(tr("Rendering"), this);
    m_renderDock->setObjectName(QStringLiteral("dock_rendering"));
    auto* renderPanel = new RenderSettingsPanel(m_view, &m_doc, m_renderDock);
    connect(renderPanel->cropPanel(), &CropBoxPanel::cropToBoxRequested, this,
            [this] { CropBoxPanel::cropToBox(m_doc, m_jobs, [this](const QString& why) { showError(tr("Crop to Box"), why); }); });
    m_renderDock->setWidget(scrollable(renderPanel));
    addDockWidget(Qt::RightDockWidgetArea, m_renderDock);
    // A tab beside the right-hand designers, so the 3D view keeps its width.
    for (QDockWidget* other : std::as_const(m_pluginDocks))
        if (dockWidgetArea(other) == Qt::RightDockWidgetArea) {
            tabifyDockWidget(other, m_renderDock);
            other->raise();
            break;
        }
    m_viewMenu->addAction(m_renderDock->toggleViewAction());
    connect(m_view, &VolumeView::noticeChanged, this, [this](const QString& notice) {
        if (!notice.isEmpty()) showStatus(notice, 15000);
    });
}

void MainWindow::createControllers() {
    m_opener = new VolumeOpener(m_jobs, *this, this);
    m_recentMenu = new QMenu(tr("Open &Recent"), this);
    m_sessions = new SessionController(m_doc, m_plugins, *this, this, m_recentMenu);
    // The 3D view's settings and the slice views' slab go with the session.
    m_sessions->setRenderSettingsAccess(
        [this] {
            QJsonObject json = gl::settingsToJson(m_view->settings());
            if (m_mpr) json.insert(QStringLiteral("slab"), m_mpr->slabToJson());
            return json;
        },
        [this](const QJsonObject& json) {
            m_view->setSettings(gl::settingsFromJson(json, m_view->settings()));
            if (m_mpr && json.value(QStringLiteral("slab")).isObject()) m_mpr->slabFromJson(json.value(QStringLiteral("slab")).toObject());
        });
    m_exporter = new Exporter(m_doc, *m_view, m_jobs, *this, this);
    connect(m_opener, &VolumeOpener::volumeReady, this, &MainWindow::finishOpening);
    connect(m_opener, &VolumeOpener::openAbandoned, m_sessions, &SessionController::volumeAbandoned);
    connect(m_opener, &VolumeOpener::sessionPicked, m_sessions, &SessionController::open);
    connect(m_opener, &VolumeOpener::openFailed, this, &MainWindow::openFailed);
    connect(m_opener, &VolumeOpener::dicomScanned, this, &MainWindow::dicomScanned);
    connect(m_sessions, &SessionController::openSourceRequested, m_opener, &VolumeOpener::openSource);
    connect(m_exporter, &Exporter::movieExported, this, &MainWindow::movieExported);
}

void MainWindow::openSource(const QString& source) { m_opener->openSource(source); }
void MainWindow::openPaths(const QStringList& paths) { m_opener->openPaths(paths); }
bool MainWindow::saveSession(const QString& path) { return m_sessions->save(path); }
void MainWindow::openSession(const QString& path) { m_sessions->open(path); }
const QStringList& MainWindow::sessionNotes() const { return m_sessions->notes(); }
bool MainWindow::autosaveNow() { return m_sessions->autosaveNow(); }
void MainWindow::setAutosaveSchedule(int delayMs, int minIntervalMs) { m_sessions->setAutosaveSchedule(delayMs, minIntervalMs); }
bool MainWindow::offerRecovery() { return m_sessions->offerRecovery(); }
bool MainWindow::importTransferFunction(const QString& path) { return m_exporter->importTransferFunction(path); }
bool MainWindow::exportTransferFunction(const QString& path) { return m_exporter->exportTransferFunction(path); }
bool MainWindow::exportImageTo(const QString& path, QSize size, bool legend) { return m_exporter->exportImageTo(path, size, legend); }
int MainWindow::exportMovieTo(const QString& path, MovieRequest request) { return m_exporter->exportMovieTo(path, std::move(request)); }
bool MainWindow::exportToParaView(const QString& directory) { return m_exporter->exportToParaView(directory); }

void MainWindow::finishOpening(const QString& source, const std::shared_ptr<Volume>& volume) {
    m_doc.setVolume(volume, source);
    if (!VolumeIO::isSample(source)) m_sessions->addRecentFile(source);
    const auto& d = volume->dimensions();
    m_volumeLabel->setText(tr("%1 x %2 x %3 %4").arg(d[0]).arg(d[1]).arg(d[2]).arg(scalarTypeName(volume->primary().type())));
    showStatus(tr("Opened %1").arg(source), 5000);
    // Clinical data (DICOM, with its window presets): the slice views are what its users read first.
    if (source.startsWith(QLatin1String("dicom-series:")) || !volume->windows.empty()) {
        m_sliceDock->show();
        m_sliceDock->raise();
    }
    m_sessions->volumeOpened();
    emit volumeOpened(source);
}

void MainWindow::showStatus(const QString& text, int timeoutMs) { statusBar()->showMessage(text, timeoutMs); }

void MainWindow::showError(const QString& title, const QString& text) {
    statusBar()->showMessage(text, 10000);
    auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
}

void MainWindow::createSliceDock() {
    m_sliceDock = new QDockWidget(tr("Slices (MPR)"), this);
    m_sliceDock->setObjectName(QStringLiteral("dock_mpr"));
    m_mpr = new MprPanel(&m_doc, &m_context->interaction(), m_sliceDock);
    m_sliceDock->setWidget(scrollable(m_mpr));
    QDockWidget* sibling = nullptr;
    for (QDockWidget* other : std::as_const(m_pluginDocks))
        if (dockWidgetArea(other) == Qt::LeftDockWidgetArea && !sibling) sibling = other;
    addDockWidget(Qt::LeftDockWidgetArea, m_sliceDock);
    if (sibling) {
        tabifyDockWidget(sibling, m_sliceDock);
        sibling->raise();  // the gallery stays in front; DICOM volumes bring the slices forward
    }
    m_viewMenu->addAction(m_sliceDock->toggleViewAction());
}

void MainWindow::showNotice(const QString& text) {
    // A bar over the 3D view until dismissed: not a dialog, so scripted runs never stop at it.
    auto* dismiss = new QAction(tr("Dismiss"), this);
    connect(dismiss, &QAction::triggered, this, [this, dismiss] {
        m_workspace->showBanner({}, {});
        dismiss->deleteLater();
    });
    m_workspace->showBanner(text, {dismiss});
}

void MainWindow::updateTitle() {
    const QString source = m_doc.volumeSource();
    const QString name = source.isEmpty() ? tr("No volume") : VolumeIO::isSample(source) ? tr("Sample phantom") : QFileInfo(source).fileName();
    setWindowTitle(tr("%1%2 - TF Designer").arg(name, m_doc.undoStack()->isClean() ? QString() : QStringLiteral(" *")));
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About TF Designer"),
                       tr("<h3>TF Designer %1</h3><p>Design transfer functions for direct volume rendering: "
                          "a gallery generated by boundary emphasis and evolved by picking parents, a manual editor, "
                          "a history tree, and self-organizing maps for multi-attribute data.</p>"
                          "<p>Renderer: %2</p>")
                           .arg(QStringLiteral(TFD_VERSION_STRING), m_view->glDescription()));
}

MemoryAccount MainWindow::memoryAccount() const {
    MemoryAccount account;
    if (const auto& volume = m_doc.volume()) account.addVolume(*volume);
    account.addDerived(m_doc.derived());
    auto what = [](const QString& use) { return QCoreApplication::translate("tfd::gl::GlVolumeRenderer", use.toUtf8().constData()); };
    for (const auto& use : m_view->textureMemory()) account.add(tr("3D view: %1").arg(what(use.what)), use.bytes, use.texture);
    for (const auto& use : m_thumbnails->textureMemory()) account.add(tr("thumbnails: %1").arg(what(use.what)), use.bytes, use.texture);
    return account;
}

void MainWindow::showMemory() {
    const MemoryAccount account = memoryAccount();
    QMessageBox box(QMessageBox::Information, tr("Memory"),
                    m_doc.volume() ? tr("Where the memory for the open volume goes (MiB):") : tr("No volume is open."), QMessageBox::Close, this);
    box.setInformativeText(QStringLiteral("<pre>%1</pre>").arg(account.toLines().join(QLatin1Char('\n')).toHtmlEscaped()));
    box.setObjectName(QStringLiteral("memoryDialog"));
    box.exec();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!m_sessions->mayClose()) return event->ignore();
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    QStringList paths;
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile()) paths << url.toLocalFile();
    if (paths.isEmpty()) return;
    openPaths(paths);
    event->acceptProposedAction();
}

InteractionState& MainWindow::interaction() { return m_context->interaction(); }

}  // namespace tfd::app
