#pragma once
// Sessions for the shell: save and open (.tfds), with the plugins' states, and a session whose
// volume is still loading applied once it opens; autosave to the recovery file a few seconds after
// a change, and the offer to recover after a crash; the recent-files menu.

#include <QElapsedTimer>
#include <QJsonObject>
#include <QObject>
#include <QStringList>

#include <functional>

class QMenu;
class QTimer;
class QWidget;

namespace tfd {
class Document;
class PluginManager;
}  // namespace tfd

namespace tfd::app {

class UserMessages;

class SessionController : public QObject {
    Q_OBJECT
public:
    // `dialogParent` owns the questions and file dialogs; `recentMenu` is filled and kept current.
    SessionController(Document& document, const PluginManager& plugins, UserMessages& messages, QWidget* dialogParent, QMenu* recentMenu);

    bool save(const QString& path);
    // Opens the session's volume (asking where it is when it moved) and applies the session once
    // the volume is open; applies it at once when that volume is already open.
    void open(const QString& path);
    // The window calls these as loading ends: a waiting session is applied, or dropped.
    void volumeOpened();
    void volumeAbandoned() { m_pending.clear(); }
    QString path() const { return m_path; }
    // What the last session opened could not show (TF kinds and plugin states whose plugin is not
    // loaded): kept unchanged and saved back.
    const QStringList& notes() const { return m_notes; }

    void addRecentFile(const QString& path);
    // Before the window closes: unsaved changes are offered a save (TFD_NO_CLOSE_PROMPT skips the
    // question); false when the user cancels or the save fails.
    bool mayClose();

    // The 3D view's rendering settings go with the session: `save` gives them as JSON, `restore`
    // takes them back (not undoable: opening a session starts over).
    void setRenderSettingsAccess(std::function<QJsonObject()> save, std::function<void(const QJsonObject&)> restore);

    // Writes the recovery file now (autosave does this on its own after changes).
    bool autosaveNow();
    // Autosave's schedule: `delay` after a change, at most once per `minInterval` (3 s and 60 s).
    void setAutosaveSchedule(int delayMs, int minIntervalMs);
    // Offers the recovery files crashed sessions left behind; returns whether one was opened.
    // TFD_RECOVERY=accept|discard answers without asking (tests, scripts).
    bool offerRecovery();

signals:
    // A volume to open: the session's, or a recent file's.
    void openSourceRequested(const QString& source);

private:
    void apply(const QString& path);
    QJsonObject pluginStates() const;
    void scheduleAutosave();
    void rebuildRecentMenu();

    Document& m_doc;
    const PluginManager& m_plugins;
    std::function<QJsonObject()> m_saveRender;
    std::function<void(const QJsonObject&)> m_restoreRender;
    UserMessages& m_messages;
    QWidget* m_dialogParent;
    QMenu* m_recentMenu;
    QString m_path;
    QString m_pending;  // a session waiting for its volume to load
    QJsonObject m_unloadedPluginStates;
    QStringList m_notes;
    QTimer* m_autosave = nullptr;
    int m_autosaveDelayMs = 3'000, m_autosaveIntervalMs = 60'000;
    QElapsedTimer m_sinceAutosave;
};

}  // namespace tfd::app
