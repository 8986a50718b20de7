#include "SessionController.h"

#include "UserMessages.h"
#include "tfd/Document.h"
#include "tfd/PluginManager.h"
#include "tfd/Session.h"
#include "tfd/VolumeIO.h"

#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QTimer>
#include <QUndoStack>

namespace tfd::app {

namespace {
constexpr int kMaxRecentFiles = 10;
const QString kRecentKey = QStringLiteral("files/recent");
}  // namespace

SessionController::SessionController(Document& document, const PluginManager& plugins, UserMessages& messages, QWidget* dialogParent,
                                     QMenu* recentMenu)
    : QObject(dialogParent), m_doc(document), m_plugins(plugins), m_messages(messages), m_dialogParent(dialogParent), m_recentMenu(recentMenu) {
    // Autosave: a few seconds after a change, and at most once a minute, to the recovery file.
    m_autosave = new QTimer(this);
    m_autosave->setSingleShot(true);
    connect(m_autosave, &QTimer::timeout, this, &SessionController::autosaveNow);
    connect(m_doc.undoStack(), &QUndoStack::indexChanged, this, &SessionController::scheduleAutosave);
    connect(m_doc.history(), &HistoryTree::changed, this, &SessionController::scheduleAutosave);
    rebuildRecentMenu();
}

void SessionController::setRenderSettingsAccess(std::function<QJsonObject()> save, std::function<void(const QJsonObject&)> restore) {
    m_saveRender = std::move(save);
    m_restoreRender = std::move(restore);
}

QJsonObject SessionController::pluginStates() const {
    // What the session held for plugins not loaded now goes back as it came.
    QJsonObject states = m_unloadedPluginStates;
    for (const PluginSpec* spec : m_plugins.initialized()) {
        const QJsonObject state = spec->instance->saveState();
        if (!state.isEmpty()) states.insert(spec->id, state);
    }
    return states;
}

void SessionController::volumeOpened() {
    if (!m_pending.isEmpty()) apply(std::exchange(m_pending, QString()));
}

void SessionController::apply(const QString& path) {
    QString why;
    auto contents = Session::load(path, &why);
    if (!contents) return m_messages.showError(tr("Open Session"), why);
    if (!Session::cropAsSaved(*contents, m_doc, &why)) return m_messages.showError(tr("Open Session"), tr("%1: %2").arg(path, why));
    const QString expected = contents->volumeChecksum, actual = m_doc.volumeChecksum();
    if (!expected.isEmpty() && expected != actual) {
        const auto answer = QMessageBox::question(
            m_dialogParent, tr("Open Session"),
            tr("%1 is not the volume this session was made with (its checksum differs). Apply the session's transfer functions to it anyway?")
                .arg(m_doc.volumeSource()),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
        if (answer != QMessageBox::Yes) return;
    }
    const QJsonObject plugins = contents->plugins;
    const QJsonObject render = contents->render;
    QStringList notes;
    if (!Session::apply(std::move(*contents), m_doc, &why, &notes)) return m_messages.showError(tr("Open Session"), why);
    m_unloadedPluginStates = plugins;
    if (!render.isEmpty() && m_restoreRender) m_restoreRender(render);
    for (const PluginSpec* spec : m_plugins.initialized()) {
        m_unloadedPluginStates.remove(spec->id);
        if (plugins.contains(spec->id)) spec->instance->restoreState(plugins.value(spec->id).toObject());
    }
    for (auto it = m_unloadedPluginStates.begin(); it != m_unloadedPluginStates.end(); ++it)
        notes << tr("The state of the plugin \"%1\" is kept unchanged: the plugin is not loaded.").arg(it.key());
    // Which plugin a kept-unchanged TF needs, and what became of it (the plugins' "kinds").
    QStringList missingKinds;
    auto noteKind = [&](const TransferFunction& tf) {
        if (!TransferFunction::isKindRegistered(tf.kind()) && !missingKinds.contains(tf.kind())) missingKinds << tf.kind();
    };
    noteKind(m_doc.transferFunction());
    for (int id : m_doc.history()->nodeIds())
        if (const HistoryNode* node = m_doc.history()->node(id); node && node->tf) noteKind(*node->tf);
    for (const QString& kind : std::as_const(missingKinds)) notes << m_plugins.explainMissingKind(kind);
    m_notes = notes;
    if (!notes.isEmpty()) {
        notes.removeDuplicates();
        qWarning("%s", qPrintable(notes.join(QLatin1Char('\n'))));
        m_messages.showNotice(notes.join(QLatin1Char(' ')));
    }
    if (path.endsWith(QLatin1String(".recovered"))) {
        // Recovered work is unsaved work: no session path, and closing will ask.
        QFile::remove(path);
        m_messages.showStatus(tr("Recovered the autosaved work."), 8000);
        return;
    }
    m_path = path;
    m_doc.undoStack()->setClean();
    m_messages.showStatus(tr("Session %1 opened").arg(path), 5000);
}

void SessionController::setAutosaveSchedule(int delayMs, int minIntervalMs) {
    m_autosaveDelayMs = std::max(0, delayMs);
    m_autosaveIntervalMs = std::max(m_autosaveDelayMs, minIntervalMs);
}

void SessionController::scheduleAutosave() {
    if (m_autosave->isActive() || !m_doc.volume()) return;
    const qint64 since = m_sinceAutosave.isValid() ? m_sinceAutosave.elapsed() : m_autosaveIntervalMs;
    m_autosave->start(int(std::max<qint64>(m_autosaveDelayMs, m_autosaveIntervalMs - since)));
}

bool SessionController::autosaveNow() {
    QString error;
    m_sinceAutosave.start();
    if (!Session::save(m_doc, Session::recoveryPath(), &error, pluginStates(), m_saveRender ? m_saveRender() : QJsonObject())) {
        m_messages.showStatus(tr("Autosave failed: %1").arg(error), 8000);
        return false;
    }
    return true;
}

bool SessionController::offerRecovery() {
    const QStringList files = Session::orphanedRecoveryFiles();
    if (files.isEmpty()) return false;
    const QString& newest = files.first();
    const QString policy = qEnvironmentVariable("TFD_RECOVERY");
    bool accept = policy == QLatin1String("accept");
    if (policy.isEmpty()) {
        accept = QMessageBox::question(m_dialogParent, tr("Recover Work"),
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
    open(kept);
    return true;
}

bool SessionController::save(const QString& path) {
    QString error;
    if (!Session::save(m_doc, path, &error, pluginStates(), m_saveRender ? m_saveRender() : QJsonObject())) {
        m_messages.showError(tr("Save Session"), error);
        return false;
    }
    m_path = path;
    m_doc.undoStack()->setClean();
    addRecentFile(path);
    m_messages.showStatus(tr("Session saved to %1").arg(path), 5000);
    return true;
}

void SessionController::open(const QString& path) {
    QString error;
    auto contents = Session::load(path, &error);
    if (!contents) return m_messages.showError(tr("Open Session"), error);
    QString source = contents->volumeSource;
    if (source.isEmpty()) return m_messages.showError(tr("Open Session"), tr("%1: the session names no volume.").arg(path));
    if (!VolumeIO::isSample(source) && !QFileInfo::exists(VolumeIO::pathOf(source))) {
        // The volume has moved: ask where it is now (the checksum is verified once it is open).
        source = QFileDialog::getOpenFileName(m_dialogParent, tr("Where is %1 now?").arg(QFileInfo(VolumeIO::pathOf(source)).fileName()),
                                              QFileInfo(path).absolutePath(), VolumeIO::nameFilters().join(";;"));
        if (source.isEmpty()) return;
    }
    m_pending = path;
    if (source == m_doc.volumeSource() && m_doc.volume())
        volumeOpened();
    else
        emit openSourceRequested(source);
}

bool SessionController::mayClose() {
    if (m_doc.undoStack()->isClean() || qEnvironmentVariableIsSet("TFD_NO_CLOSE_PROMPT")) return true;
    const auto answer = QMessageBox::question(m_dialogParent, tr("Unsaved Changes"),
                                              tr("The transfer function has changed since the session was last saved. Save the session first?"),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Cancel) return false;
    if (answer == QMessageBox::Discard) return true;
    const QString path = m_path.isEmpty() ? QFileDialog::getSaveFileName(m_dialogParent, tr("Save Session"), {}, tr("TF Designer sessions (*.tfds)"))
                                          : m_path;
    return !path.isEmpty() && save(path);
}

void SessionController::addRecentFile(const QString& path) {
    QSettings settings;
    QStringList recent = settings.value(kRecentKey).toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > kMaxRecentFiles) recent.removeLast();
    settings.setValue(kRecentKey, recent);
    rebuildRecentMenu();
}

void SessionController::rebuildRecentMenu() {
    m_recentMenu->clear();
    const QStringList recent = QSettings().value(kRecentKey).toStringList();
    for (const QString& path : recent) {
        m_recentMenu
            ->addAction(QFileInfo(path).fileName(), this,
                        [this, path] {
                            if (path.endsWith(QLatin1String(".tfds")))
                                open(path);
                            else
                                emit openSourceRequested(path);  // recent entries are sources: a DICOM series, raw parameters included
                        })
            ->setToolTip(VolumeIO::pathOf(path).isEmpty() ? path : VolumeIO::pathOf(path));
    }
    m_recentMenu->setEnabled(!recent.isEmpty());
}

}  // namespace tfd::app
