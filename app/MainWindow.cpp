#include "MainWindow.h"
#include "DicomBrowserDialog.h"
#include "MprPanel.h"
#include "RawImportDialog.h"
#include "RenderSettingsPanel.h"

#include "AboutPluginsDialog.h"
#include "ExportImageDialog.h"
#include "JobProgressWidget.h"
#include "MovieDialog.h"
#include "PreferencesDialog.h"
#include "VolumeView.h"
#include "WorkspaceLayout.h"
#include "tfd/ColourLegend.h"
#include "tfd/CpuRenderer.h"
#include "tfd/HostContext.h"
#include "tfd/MemoryAccount.h"
#include "tfd/Movie.h"
#include "tfd/ParaViewExport.h"

#include "tfd/Session.h"
#include "tfd/TfFormats.h"
#include "tfd/Version.h"
#include "tfd/VolumeIO.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QImageWriter>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoView>

namespace tfd::app {

namespace {
constexpr int kMaxRecentFiles = 10;

// A dock's content in a scroll area: a panel that wants more room than its dock has scrolls
// instead of pushing the 3D view (or the window) aside.
QWidget* scrollable(QWidget* panel) {
    auto* scroll = new QScrollArea;
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    return scroll;
}
const QString kRecentKey = QStringLiteral("files/recent");
}  // namespace

MainWindow::MainWindow(const QStringList& pluginPaths, QWidget* parent) : QMainWindow(parent) {
    setObjectName(QStringLiteral("MainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/tfdesigner/icons/tfdesigner.svg")));
    setAcceptDrops(true);
    setDockNestingEnabled(true);

    m_context = std::make_unique<HostContext>(
        m_doc, m_jobs, [this](QSize size) { return m_view->renderImage(size); },
        [this](const QString& message, int timeout) { statusBar()->showMessage(message, timeout); });
    m_view = new VolumeView(&m_doc, &m_context->interaction(), this);
    m_workspace = std::make_unique<WorkspaceLayout>(this, m_view);
    m_context->setThumbnailRenderer(
        [this](const auto& tfs, const ViewState& view, const ThumbnailOptions& options) { return renderThumbnailsGl(tfs, view, options); });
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
            statusBar()->showMessage(tr("Rendering with %1").arg(description), 5000);
    });
    connect(&m_doc, &Document::volumeChanged, this, &MainWindow::updateTitle);
    connect(m_doc.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);

    createActions();
    createFieldSelector();
    if (!pluginPaths.isEmpty()) m_plugins.setSearchPaths(pluginPaths);
    m_plugins.loadAll(*m_context);
    for (const PluginSpec* failed : m_plugins.failed()) qWarning("Plugin %s: %s", qPrintable(failed->file), qPrintable(failed->error));
    createPluginDocks();
    createSliceDock();
    createRenderDock();
    if (!m_plugins.failed().empty())
        statusBar()->showMessage(tr("%n plugin(s) could not be loaded: see Plugins > About Plugins.", nullptr, int(m_plugins.failed().size())), 8000);

    // Autosave: a few seconds after a change, and at most once a minute, to the recovery file.
    m_autosave = new QTimer(this);
    m_autosave->setSingleShot(true);
    connect(m_autosave, &QTimer::timeout, this, &MainWindow::autosaveNow);
    connect(m_doc.undoStack(), &QUndoStack::indexChanged, this, &MainWindow::scheduleAutosave);
    connect(m_doc.history(), &HistoryTree::changed, this, &MainWindow::scheduleAutosave);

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
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    rebuildRecentMenu();
    file->addSeparator();
    QAction* openSessionAction = file->addAction(tr("Open Sess&ion..."), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open Session"), {}, tr("TF Designer sessions (*.tfds)"));
        if (!path.isEmpty()) openSession(path);
    });
    openSessionAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    QAction* save = file->addAction(tr("Save Session &As..."), this, [this] {
        QString path = QFileDialog::getSaveFileName(this, tr("Save Session"), m_sessionPath, tr("TF Designer sessions (*.tfds)"));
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
    file->addAction(tr("&Export Image..."), this, &MainWindow::exportImage)->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    file->addAction(tr("Export &Movie..."), this, &MainWindow::exportMovie);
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
    edit->addAction(tr("&Preferences..."), this, &MainWindow::showPreferences)->setShortcut(QKeySequence::Preferences);

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    m_viewMenu->addAction(tr("&Reset Camera"), this, [this] { RenderSettingsPanel::resetCamera(m_doc); })->setShortcut(QKeySequence(Qt::Key_Home));
    QAction* shading = m_viewMenu->addAction(tr("&Shading"));
    shading->setCheckable(true);
    shading->setChecked(m_view->shading());
    connect(shading, &QAction::toggled, m_view, &VolumeView::setShading);
    QAction* preIntegration = m_viewMenu->addAction(tr("&Pre-integration"));
    preIntegration->setCheckable(true);
    preIntegration->setChecked(m_view->preIntegration());
    preIntegration->setToolTip(tr("Integrate the TF between samples: thin TF features show without rings"));
    connect(preIntegration, &QAction::toggled, m_view, &VolumeView::setPreIntegration);
    connect(m_view, &VolumeView::settingsChanged, this, [this, shading, preIntegration] {
        shading->setChecked(m_view->shading());
        preIntegration->setChecked(m_view->preIntegration());
    });
    QAction* mapHighQuality = m_viewMenu->addAction(tr("High-Quality &Map TFs"));
    mapHighQuality->setObjectName(QStringLiteral("mapHighQualityAction"));
    mapHighQuality->setCheckable(true);
    mapHighQuality->setChecked(m_view->mapHighQuality());
    mapHighQuality->setToolTip(
        tr("Map TFs (looked up through per-voxel map coordinates): evaluate the TF at every voxel and "
           "shade with the opacity gradient (slower to update; the live preview keeps the fast path)"));
    connect(mapHighQuality, &QAction::toggled, m_view, &VolumeView::setMapHighQuality);
    QAction* clip = m_viewMenu->addAction(tr("&Clipping Plane"));
    clip->setCheckable(true);
    clip->setToolTip(tr("Ctrl+drag in the view sweeps the plane"));
    connect(clip, &QAction::triggered, this, [this](bool on) {
        ClippingPlane c = m_doc.viewState().clip;
        c.enabled = on;
        m_doc.editClippingPlane(c, on ? tr("Enable clipping plane") : tr("Disable clipping plane"));
    });
    connect(&m_doc, &Document::viewStateChanged, clip, [this, clip] { clip->setChecked(m_doc.viewState().clip.enabled); });
    m_viewMenu->addAction(tr("Reset &Layout"), this, [this] { m_workspace->resetLayout(); });
    m_viewMenu->addSeparator();
    auto* undoDock = new QDockWidget(tr("Undo History"), this);
    undoDock->setObjectName(QStringLiteral("dock_undo_history"));
    undoDock->setWidget(new QUndoView(m_doc.undoStack(), undoDock));
    addDockWidget(Qt::RightDockWidgetArea, undoDock);
    undoDock->hide();
    m_viewMenu->addAction(undoDock->toggleViewAction());

    QMenu* plugins = menuBar()->addMenu(tr("&Plugins"));
    plugins->addAction(tr("&About Plugins..."), this, &MainWindow::showAboutPlugins);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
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

std::vector<QImage> MainWindow::renderThumbnailsGl(const std::vector<std::shared_ptr<const TransferFunction>>& tfs, const ViewState& view,
                                                   const ThumbnailOptions& options) {
    const auto& volume = m_doc.volume();
    if (!volume || m_thumbnailGlFailed) return {};
    if (!m_thumbnailGl) {
        m_thumbnailGl = std::make_unique<gl::OffscreenRenderer>();
        QString error;
        if (!m_thumbnailGl->initialize(&error)) {
            qWarning("GL thumbnails unavailable (%s); the CPU renderer draws them", qPrintable(error));
            m_thumbnailGl.reset();
            m_thumbnailGlFailed = true;
            return {};
        }
        // Tiles are at most a few hundred pixels: 256^3 texels resolve them, and a clinical scan's
        // second full-resolution copy (its own textures, its own context) is not needed.
        m_thumbnailGl->renderer().setVoxelLimit(std::uint64_t(1) << 24);
    }
    const QSize size = options.size;
    if (!m_thumbnailGl->begin(size)) return {};
    gl::GlVolumeRenderer& r = m_thumbnailGl->renderer();
    if (m_thumbnailVolume.lock() != volume || !r.canDraw()) {
        r.uploadVolume(*volume);
        m_thumbnailVolume = volume;
    }
    // As the CPU reference draws thumbnails (thumbnailOptions), with the main view's lighting.
    const gl::RenderSettings s = gl::thumbnailSettings(m_view->settings(), *volume, size, options.shading);
    std::vector<QImage> images;
    for (const auto& tf : tfs) {
        if (!tf) {
            images.emplace_back();
            continue;
        }
        r.uploadClassification(*volume, m_doc.classify(*tf));
        if (!r.canDraw()) {  // the CPU path draws the batch, marking what cannot be drawn
            m_thumbnailGl->end();
            return {};
        }
        r.draw(size, view, s);
        images.push_back(m_thumbnailGl->image());
    }
    m_thumbnailGl->end();
    return images;
}

void MainWindow::createRenderDock() {
    m_renderDock = new QDockWidget(tr("Rendering"), this);
    m_renderDock->setObjectName(QStringLiteral("dock_rendering"));
    m_renderDock->setWidget(scrollable(new RenderSettingsPanel(m_view, &m_doc, m_renderDock)));
    addDockWidget(Qt::RightDockWidgetArea, m_renderDock);
    // A tab beside the right-hand designers, so the 3D view keeps its width.
    for (QDockWidget* other : std::as_const(m_pluginDocks))
        if (dockWidgetArea(other) == Qt::RightDockWidgetArea) {
            tabifyDockWidget(other, m_renderDock);
            other->raise();
            break;
        }
    m_viewMenu->addAction(m_renderDock->toggleViewAction());
    QMenu* views = m_viewMenu->addMenu(tr("Standard &Views"));
    const std::pair<StandardView, QString> named[] = {{StandardView::Anterior, tr("&Anterior")}, {StandardView::Posterior, tr("&Posterior")},
                                                      {StandardView::Left, tr("&Left")},         {StandardView::Right, tr("&Right")},
                                                      {StandardView::Superior, tr("&Superior")}, {StandardView::Inferior, tr("&Inferior")}};
    int key = 1;
    for (const auto& [view, name] : named) {
        QAction* action = views->addAction(name, this, [this, v = view] { RenderSettingsPanel::lookFrom(m_doc, v); });
        action->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key(Qt::Key_0 + key++)));
    }
    QAction* perspective = m_viewMenu->addAction(tr("P&erspective Projection"));
    perspective->setObjectName(QStringLiteral("perspectiveAction"));
    perspective->setCheckable(true);
    perspective->setChecked(m_doc.viewState().camera.perspective);
    connect(perspective, &QAction::toggled, this, [this](bool on) {
        Camera c = m_doc.viewState().camera;
        if (c.perspective == on) return;
        c.perspective = on;
        m_doc.setCamera(c);
    });
    connect(&m_doc, &Document::viewStateChanged, perspective, [this, perspective] { perspective->setChecked(m_doc.viewState().camera.perspective); });
    connect(m_view, &VolumeView::noticeChanged, this, [this](const QString& notice) {
        if (!notice.isEmpty()) statusBar()->showMessage(notice, 15000);
    });
}

// The field everything works on (a multivariate volume's, an RGB image's channel): shown only when
// the volume has several; choosing one is an undoable step (and a 1D TF over it).
void MainWindow::createFieldSelector() {
    auto* bar = addToolBar(tr("Field"));
    bar->setObjectName(QStringLiteral("fieldToolBar"));
    bar->setMovable(false);
    auto* label = new QLabel(tr(" Field "), bar);
    m_fieldSelector = new QComboBox(bar);
    m_fieldSelector->setObjectName(QStringLiteral("fieldSelector"));
    m_fieldSelector->setToolTip(tr("The field the transfer function, its histogram, boundary emphasis, the slice views and the probe use"));
    bar->addWidget(label);
    bar->addWidget(m_fieldSelector);
    auto refill = [this, bar] {
        const QSignalBlocker block(m_fieldSelector);
        m_fieldSelector->clear();
        const auto& volume = m_doc.volume();
        const int n = volume ? volume->fieldCount() : 0;
        for (int f = 0; f < n; ++f) m_fieldSelector->addItem(volume->field(f).name().isEmpty() ? tr("field %1").arg(f) : volume->field(f).name());
        m_fieldSelector->setCurrentIndex(m_doc.activeField());
        bar->setVisible(n > 1);
    };
    connect(&m_doc, &Document::volumeChanged, this, refill);
    connect(&m_doc, &Document::viewStateChanged, this, [this] {
        if (m_fieldSelector->currentIndex() == m_doc.activeField()) return;
        const QSignalBlocker block(m_fieldSelector);
        m_fieldSelector->setCurrentIndex(m_doc.activeField());
    });
    connect(m_fieldSelector, &QComboBox::activated, this, [this](int field) { m_doc.setActiveField(field); });
    refill();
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

void MainWindow::openSource(const QString& source) {
    if (m_loadJob) m_jobs.cancel(m_loadJob);
    statusBar()->showMessage(tr("Opening %1...").arg(source));
    auto error = std::make_shared<QString>();
    m_loadJob = m_jobs.run<std::shared_ptr<Volume>>(
        tr("Opening %1").arg(QFileInfo(source).fileName().isEmpty() ? source : QFileInfo(source).fileName()),
        [source, error](JobControl& control) { return VolumeIO::open(source, control, error.get()); },
        [this, source, error](const JobOutcome& outcome, std::optional<std::shared_ptr<Volume>>& volume) {
            m_loadJob = 0;
            if (outcome.status == JobOutcome::Status::Cancelled) {
                statusBar()->showMessage(tr("Opening %1 was cancelled.").arg(source), 5000);
                m_pendingSession.clear();
                return;
            }
            const QString why = outcome.status == JobOutcome::Status::Failed ? outcome.error : *error;
            if (!volume || !*volume) {
                m_pendingSession.clear();
                showError(tr("Open Volume"), why);
                emit openFailed(why);
                return;
            }
            finishOpening(source, *volume);
        });
}

void MainWindow::finishOpening(const QString& source, const std::shared_ptr<Volume>& volume) {
    m_doc.setVolume(volume, source);
    if (!VolumeIO::isSample(source)) addRecentFile(source);
    const auto& d = volume->dimensions();
    m_volumeLabel->setText(tr("%1 x %2 x %3 %4").arg(d[0]).arg(d[1]).arg(d[2]).arg(scalarTypeName(volume->primary().type())));
    statusBar()->showMessage(tr("Opened %1").arg(source), 5000);
    if (!volume->warnings.isEmpty()) showImportWarnings(source, *volume);
    // Clinical data (DICOM, with its window presets): the slice views are what its users read first.
    if (source.startsWith(QLatin1String("dicom-series:")) || !volume->windows.empty()) {
        m_sliceDock->show();
        m_sliceDock->raise();
    }
    if (!m_pendingSession.isEmpty()) applySession(std::exchange(m_pendingSession, QString()));
    emit volumeOpened(source);
}

void MainWindow::showImportWarnings(const QString& source, const Volume& volume) {
    // Not modal: the volume is open and usable; the notice says what was done to it.
    auto* box = new QMessageBox(QMessageBox::Information, tr("Opened with Notes"),
                                tr("%1 was opened; please note:").arg(QFileInfo(VolumeIO::pathOf(source)).fileName()), QMessageBox::Close, this);
    box->setObjectName(QStringLiteral("importWarnings"));
    box->setInformativeText(QStringLiteral("\u2022 ") + volume.warnings.join(QStringLiteral("\n\u2022 ")));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
}

void MainWindow::openPaths(const QStringList& paths) {
    if (paths.isEmpty()) return;
    if (paths.size() > 1) return openSource(VolumeIO::fieldsSource(paths));
    const QString& path = paths.front();
    const QFileInfo info(path);
    if (info.suffix().compare(QLatin1String("tfds"), Qt::CaseInsensitive) == 0) return openSession(path);
    const QString lower = info.fileName().toLower();
    const bool researchFormat = lower.endsWith(QLatin1String(".nrrd")) || lower.endsWith(QLatin1String(".nhdr")) ||
                                lower.endsWith(QLatin1String(".mha")) || lower.endsWith(QLatin1String(".mhd")) ||
                                lower.endsWith(QLatin1String(".nii")) || lower.endsWith(QLatin1String(".nii.gz")) ||
                                lower.endsWith(QLatin1String(".hdr"));
    if (!researchFormat && dicom::Importer::canOpen(path)) return scanDicom(path);
    if (!researchFormat && info.isFile()) {
        bool complete = false;
        RawParameters::guessFromName(path, info.size(), &complete);
        const QString suffix = info.suffix().toLower();
        const bool rawSuffix = suffix == QLatin1String("raw") || suffix == QLatin1String("img") || suffix == QLatin1String("dat") ||
                               suffix == QLatin1String("vol");
        if (!complete && (rawSuffix || !suffix.isEmpty())) {
            RawImportDialog dialog(path, this);
            if (dialog.exec() == QDialog::Accepted) openSource(dialog.source());
            return;
        }
    }
    openSource(path);
}

void MainWindow::scanDicom(const QString& path) {
    if (m_scanJob) m_jobs.cancel(m_scanJob);
    statusBar()->showMessage(tr("Looking for DICOM series in %1...").arg(path));
    m_scanJob = m_jobs.run<std::shared_ptr<const dicom::ScanResult>>(
        tr("Scanning %1").arg(QFileInfo(path).fileName()),
        [path](JobControl& control) { return std::make_shared<const dicom::ScanResult>(dicom::Importer::scan(path, control)); },
        [this, path](const JobOutcome& outcome, std::optional<std::shared_ptr<const dicom::ScanResult>>& scan) {
            m_scanJob = 0;
            if (outcome.status == JobOutcome::Status::Cancelled) return statusBar()->showMessage(tr("Scanning %1 was cancelled.").arg(path), 5000);
            if (outcome.status == JobOutcome::Status::Failed || !scan || !*scan) return showError(tr("Open DICOM"), outcome.error);
            const auto& result = **scan;
            int openable = 0, only = -1;
            for (int i = 0; i < int(result.series.size()); ++i)
                if (result.series[std::size_t(i)].refusal.isEmpty()) ++openable, only = i;
            emit dicomScanned(path, int(result.series.size()));
            if (openable == 1 && result.series.size() == 1) return openScannedSeries(path, *scan, only);
            if (result.series.empty()) {
                QStringList reasons;
                for (const auto& s : result.skipped) {
                    if (reasons.size() == 5) break;
                    reasons << QStringLiteral("%1: %2").arg(QFileInfo(s.file).fileName(), s.reason);
                }
                return showError(tr("Open DICOM"), tr("%1 holds no DICOM series that can be opened (%2 files skipped).\n%3")
                                                       .arg(path)
                                                       .arg(result.skipped.size())
                                                       .arg(reasons.join(QLatin1Char('\n'))));
            }
            DicomBrowserDialog browser(path, result, this);
            if (browser.exec() == QDialog::Accepted && browser.selectedIndex() >= 0) openScannedSeries(path, *scan, browser.selectedIndex());
        });
}

void MainWindow::openScannedSeries(const QString& path, std::shared_ptr<const dicom::ScanResult> scan, int index) {
    if (m_loadJob) m_jobs.cancel(m_loadJob);
    const QString source = VolumeIO::dicomSeriesSource(path, index);
    const dicom::Series& series = scan->series[std::size_t(index)];
    const QString label = series.seriesDescription.isEmpty() ? tr("series %1").arg(series.seriesNumber) : series.seriesDescription;
    statusBar()->showMessage(tr("Opening %1...").arg(label));
    auto error = std::make_shared<QString>();
    // The scan is kept: loading does not read the headers again.
    m_loadJob = m_jobs.run<std::shared_ptr<Volume>>(
        tr("Opening %1").arg(label),
        [scan, index, error](JobControl& control) { return dicom::Importer::load(scan->series[std::size_t(index)], control, error.get()); },
        [this, source, error, scan](const JobOutcome& outcome, std::optional<std::shared_ptr<Volume>>& volume) {
            m_loadJob = 0;
            if (outcome.status == JobOutcome::Status::Cancelled) return statusBar()->showMessage(tr("Opening was cancelled."), 5000);
            if (!volume || !*volume) {
                const QString why = outcome.status == JobOutcome::Status::Failed ? outcome.error : *error;
                showError(tr("Open DICOM"), why);
                emit openFailed(why);
                return;
            }
            if (!scan->skipped.empty())
                (*volume)->warnings << tr("%n file(s) in the folder were skipped (File > Open DICOM Folder lists them).", nullptr,
                                          int(scan->skipped.size()));
            finishOpening(source, *volume);
        });
}

QJsonObject MainWindow::pluginStates() const {
    // What the session held for plugins not loaded now goes back as it came.
    QJsonObject states = m_unloadedPluginStates;
    for (const PluginSpec* spec : m_plugins.initialized()) {
        const QJsonObject state = spec->instance->saveState();
        if (!state.isEmpty()) states.insert(spec->id, state);
    }
    return states;
}

void MainWindow::applySession(const QString& path) {
    QString why;
    auto contents = Session::load(path, &why);
    if (!contents) return showError(tr("Open Session"), why);
    const QString expected = contents->volumeChecksum, actual = m_doc.volumeChecksum();
    if (!expected.isEmpty() && expected != actual) {
        const auto answer = QMessageBox::question(
            this, tr("Open Session"),
            tr("%1 is not the volume this session was made with (its checksum differs). Apply the session's transfer functions to it anyway?")
                .arg(m_doc.volumeSource()),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
        if (answer != QMessageBox::Yes) return;
    }
    const QJsonObject plugins = contents->plugins;
    QStringList notes;
    if (!Session::apply(std::move(*contents), m_doc, &why, &notes)) return showError(tr("Open Session"), why);
    m_unloadedPluginStates = plugins;
    for (const PluginSpec* spec : m_plugins.initialized()) {
        m_unloadedPluginStates.remove(spec->id);
        if (plugins.contains(spec->id)) spec->instance->restoreState(plugins.value(spec->id).toObject());
    }
    for (auto it = m_unloadedPluginStates.begin(); it != m_unloadedPluginStates.end(); ++it)
        notes << tr("The state of the plugin \"%1\" is kept unchanged: the plugin is not loaded.").arg(it.key());
    m_sessionNotes = notes;
    if (!notes.isEmpty()) {
        notes.removeDuplicates();
        qWarning("%s", qPrintable(notes.join(QLatin1Char('\n'))));
        showNotice(notes.join(QLatin1Char(' ')));
    }
    if (path.endsWith(QLatin1String(".recovered"))) {
        // Recovered work is unsaved work: no session path, and closing will ask.
        QFile::remove(path);
        statusBar()->showMessage(tr("Recovered the autosaved work."), 8000);
        return;
    }
    m_sessionPath = path;
    m_doc.undoStack()->setClean();
    statusBar()->showMessage(tr("Session %1 opened").arg(path), 5000);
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

bool MainWindow::importTransferFunction(const QString& path) {
    QString error;
    std::optional<ValueRange> range;
    if (m_doc.volume()) range = m_doc.volume()->primary().range();
    // A ParaView preset file of several maps: the user picks one by name.
    QString map;
    const QStringList maps = TfFormats::paraViewMapNames(path);
    if (maps.size() > 1) {
        QInputDialog chooser(this);
        chooser.setObjectName(QStringLiteral("paraViewMapChooser"));
        chooser.setWindowTitle(tr("Import Transfer Function"));
        chooser.setLabelText(tr("%1 holds %2 colour maps. Import:").arg(QFileInfo(path).fileName()).arg(maps.size()));
        chooser.setComboBoxItems(maps);
        if (chooser.exec() != QDialog::Accepted) return false;
        map = chooser.textValue();
    }
    auto tf = TfFormats::readAny(path, range, &error, std::nullopt, map);
    if (!tf) {
        showError(tr("Import Transfer Function"), error);
        return false;
    }
    m_doc.editTransferFunction(std::move(tf), map.isEmpty() ? tr("Import %1").arg(QFileInfo(path).fileName())
                                                            : tr("Import %1 from %2").arg(map, QFileInfo(path).fileName()));
    // Slicer keeps the shading with the TF: the view takes it, and says so.
    if (const auto shading = TfFormats::slicerShading(path)) {
        gl::RenderSettings settings = m_view->settings();
        settings.shading = shading->shade;
        settings.lighting.ambient = shading->ambient;
        settings.lighting.diffuse = shading->diffuse;
        settings.lighting.specular = shading->specular;
        settings.lighting.shininess = shading->power;
        m_view->setSettings(settings);
        showNotice(tr("Imported %1 with its shading: %2, ambient %3, diffuse %4, specular %5, power %6 (View > Rendering).")
                       .arg(QFileInfo(path).fileName(), shading->shade ? tr("on") : tr("off"))
                       .arg(double(shading->ambient))
                       .arg(double(shading->diffuse))
                       .arg(double(shading->specular))
                       .arg(double(shading->power)));
    }
    statusBar()->showMessage(tr("Imported %1").arg(path), 5000);
    return true;
}

bool MainWindow::exportTransferFunction(const QString& path) {
    QString error;
    // Slicer's files keep the view's shading too.
    const gl::RenderSettings& settings = m_view->settings();
    const SlicerShading shading{settings.shading, settings.lighting.ambient, settings.lighting.diffuse, settings.lighting.specular,
                                settings.lighting.shininess};
    if (!TfFormats::writeAny(m_doc.transferFunction(), path, &error, std::nullopt, &shading)) {
        showError(tr("Export Transfer Function"), error);
        return false;
    }
    statusBar()->showMessage(tr("Exported %1").arg(path), 5000);
    // What the other tool's format could not keep, said where the user looks, until dismissed.
    const auto format = TfFormats::formatForPath(path);
    const QStringList lost = format ? TfFormats::lostIn(m_doc.transferFunction(), *format) : QStringList{};
    if (!lost.isEmpty()) {
        showNotice(tr("Exported %1; the format cannot hold: %2.").arg(QFileInfo(path).fileName(), lost.join(QStringLiteral("; "))));
    }
    return true;
}

void MainWindow::setAutosaveSchedule(int delayMs, int minIntervalMs) {
    m_autosaveDelayMs = std::max(0, delayMs);
    m_autosaveIntervalMs = std::max(m_autosaveDelayMs, minIntervalMs);
}

void MainWindow::scheduleAutosave() {
    if (m_autosave->isActive() || !m_doc.volume()) return;
    const qint64 since = m_sinceAutosave.isValid() ? m_sinceAutosave.elapsed() : m_autosaveIntervalMs;
    m_autosave->start(int(std::max<qint64>(m_autosaveDelayMs, m_autosaveIntervalMs - since)));
}

bool MainWindow::autosaveNow() {
    QString error;
    m_sinceAutosave.start();
    if (!Session::save(m_doc, Session::recoveryPath(), &error, pluginStates())) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(error), 8000);
        return false;
    }
    return true;
}

bool MainWindow::offerRecovery() {
    const QStringList files = Session::orphanedRecoveryFiles();
    if (files.isEmpty()) return false;
    const QString newest = files.first();
    const QString policy = qEnvironmentVariable("TFD_RECOVERY");
    bool accept = policy == QLatin1String("accept");
    if (policy.isEmpty()) {
        accept = QMessageBox::question(this, tr("Recover Work"),
                                       tr("TF Designer did not close normally. Recover the work autosaved at %1?")
                                           .arg(QFileInfo(newest).lastModified().toString(Qt::TextDate)),
                                       QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
    }
    // Keep the file being recovered until it is open; discard the older ones either way.
    for (const QString& f : files)
        if (f != newest || !accept) QFile::remove(f);
    if (!accept) return false;
    const QString kept = Session::recoveryPath() + QStringLiteral(".recovered");
    QFile::remove(kept);
    QFile::rename(newest, kept);
    openSession(kept);
    return true;
}

bool MainWindow::saveSession(const QString& path) {
    QString error;
    if (!Session::save(m_doc, path, &error, pluginStates())) {
        showError(tr("Save Session"), error);
        return false;
    }
    m_sessionPath = path;
    m_doc.undoStack()->setClean();
    addRecentFile(path);
    statusBar()->showMessage(tr("Session saved to %1").arg(path), 5000);
    return true;
}

void MainWindow::openSession(const QString& path) {
    QString error;
    auto contents = Session::load(path, &error);
    if (!contents) {
        showError(tr("Open Session"), error);
        return;
    }
    QString source = contents->volumeSource;
    if (source.isEmpty()) {
        showError(tr("Open Session"), tr("%1: the session names no volume.").arg(path));
        return;
    }
    if (!VolumeIO::isSample(source) && !QFileInfo::exists(VolumeIO::pathOf(source))) {
        // The volume has moved: ask where it is now (the checksum is verified once it is open).
        source = QFileDialog::getOpenFileName(this, tr("Where is %1 now?").arg(QFileInfo(VolumeIO::pathOf(source)).fileName()),
                                              QFileInfo(path).absolutePath(), VolumeIO::nameFilters().join(";;"));
        if (source.isEmpty()) return;
    }
    m_pendingSession = path;
    if (source == m_doc.volumeSource() && m_doc.volume())
        applySession(std::exchange(m_pendingSession, QString()));
    else
        openSource(source);
}

void MainWindow::addRecentFile(const QString& path) {
    QSettings settings;
    QStringList recent = settings.value(kRecentKey).toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > kMaxRecentFiles) recent.removeLast();
    settings.setValue(kRecentKey, recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    m_recentMenu->clear();
    const QStringList recent = QSettings().value(kRecentKey).toStringList();
    for (const QString& path : recent) {
        m_recentMenu
            ->addAction(QFileInfo(path).fileName(), this,
                        [this, path] {
                            if (path.endsWith(QLatin1String(".tfds")))
                                openSession(path);
                            else
                                openSource(path);  // recent entries are sources: a DICOM series, raw parameters included
                        })
            ->setToolTip(VolumeIO::pathOf(path).isEmpty() ? path : VolumeIO::pathOf(path));
    }
    m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::updateTitle() {
    const QString source = m_doc.volumeSource();
    const QString name = source.isEmpty() ? tr("No volume") : VolumeIO::isSample(source) ? tr("Sample phantom") : QFileInfo(source).fileName();
    setWindowTitle(tr("%1%2 - TF Designer").arg(name, m_doc.undoStack()->isClean() ? QString() : QStringLiteral(" *")));
}

void MainWindow::showError(const QString& title, const QString& text) {
    statusBar()->showMessage(text, 10000);
    // Not modal: an error must never block the event loop (or a test driving the window).
    auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
}

void MainWindow::exportImage() {
    ExportImageDialog options(m_view->size(), m_doc.transferFunction1D() != nullptr, this);
    if (options.exec() != QDialog::Accepted) return;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Image"), QStringLiteral("tfdesigner.png"), tr("PNG images (*.png)"));
    if (!path.isEmpty()) exportImageTo(path, options.imageSize(), options.legend());
}

bool MainWindow::exportImageTo(const QString& path, QSize size, bool legend) {
    QImage image = m_view->renderImage(size);
    if (legend && m_doc.volume()) paintColourLegend(image, m_doc.transferFunction(), *m_doc.volume());
    QImageWriter writer(path, "png");
    if (!writer.write(image)) {
        showError(tr("Export Image"), tr("%1: %2").arg(path, writer.errorString()));
        return false;
    }
    statusBar()->showMessage(tr("Exported %1 (%2 x %3)").arg(path).arg(size.width()).arg(size.height()), 5000);
    return true;
}

void MainWindow::exportMovie() {
    if (!m_doc.volume()) return;
    MovieDialog options(m_view->size(), int(m_doc.history()->nodeIds().size()), m_doc.transferFunction1D() != nullptr, this);
    if (options.exec() != QDialog::Accepted) return;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Movie"), QStringLiteral("tfdesigner.mp4"),
                                                      tr("MP4 video, H.264 (*.mp4);;WebM video, VP9 (*.webm);;PNG frames (a folder name)"));
    if (path.isEmpty()) return;
    MovieRequest request = options.request();
    exportMovieTo(path, request);
}

int MainWindow::exportMovieTo(const QString& path, MovieRequest request) {
    if (!m_doc.volume()) return 0;
    request.volume = m_doc.volume();
    request.start = m_doc.viewState();
    request.tf = m_doc.transferFunctionShared();
    for (int id : m_doc.history()->nodeIds()) request.walk.push_back(m_doc.history()->node(id)->tf);
    // The view's classification, sample distance, shading and background, at the movie's size.
    request.render = gl::referenceOptions(m_view->settings(), request.render.size);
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
                statusBar()->showMessage(tr("Exported %1: %2 frames in %3 s").arg(path).arg(result->frames).arg(result->totalSeconds, 0, 'f', 1),
                                         8000);
                emit movieExported(path, true);
            } else {
                if (outcome.status == JobOutcome::Status::Failed)
                    showError(tr("Export Movie"), outcome.error);
                else
                    statusBar()->showMessage(tr("The movie %1 was cancelled.").arg(path), 5000);
                emit movieExported(path, false);
            }
        });
}

bool MainWindow::exportToParaView(const QString& directory) {
    if (!m_doc.volume()) return false;
    ParaViewExportRequest request;
    request.volume = m_doc.volume().get();
    request.tf = &m_doc.transferFunction();
    request.view = m_doc.viewState();
    request.render = gl::referenceOptions(m_view->settings(), m_view->size());
    request.sourcePath = VolumeIO::pathOf(m_doc.volumeSource());
    request.referenceOriginal = true;  // the file the user opened, when ParaView reads it
    request.directory = directory;
    QString error;
    const auto result = ParaViewExport::write(request, &error);
    if (!result) {
        showError(tr("Export to ParaView"), error);
        return false;
    }
    QString text = tr("Exported to ParaView in %1: run \"pvpython %2\" (or pvbatch, or mpiexec -n N pvbatch, with --screenshot out.png).")
                       .arg(directory, QFileInfo(result->scriptPath).fileName());
    if (!result->notes.isEmpty()) text += QLatin1Char(' ') + tr("ParaView does not get: %1.").arg(result->notes.join(QStringLiteral("; ")));
    showNotice(text);
    return true;
}

void MainWindow::showAboutPlugins() {
    AboutPluginsDialog dialog(m_plugins, this);
    dialog.exec();
}

void MainWindow::showPreferences() {
    PreferencesDialog dialog(this);
    dialog.exec();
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
    if (m_thumbnailGl)
        for (const auto& use : m_thumbnailGl->renderer().textureMemory())
            account.add(tr("thumbnails: %1").arg(what(use.what)), use.bytes, use.texture);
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
    if (!m_doc.undoStack()->isClean() && !qEnvironmentVariableIsSet("TFD_NO_CLOSE_PROMPT")) {
        const auto answer = QMessageBox::question(this, tr("Unsaved Changes"),
                                                  tr("The transfer function has changed since the session was last saved. Save the session first?"),
                                                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
        if (answer == QMessageBox::Cancel) return event->ignore();
        if (answer == QMessageBox::Save) {
            QString path = m_sessionPath.isEmpty() ? QFileDialog::getSaveFileName(this, tr("Save Session"), {}, tr("TF Designer sessions (*.tfds)"))
                                                   : m_sessionPath;
            if (path.isEmpty() || !saveSession(path)) return event->ignore();
        }
    }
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

}  // namespace tfd::app
