#pragma once
#include "tfd/tfhost_export.h"
// Finds, checks, loads and initializes TF Designer plugins. Every library's metadata is read and
// checked before any is loaded; plugins are then loaded in dependency order (each after the
// plugins its metadata says it needs, as Qt Creator's plugin specs do). Every failure is recorded
// with the file and the reason (a missing or failed dependency, a cycle, a bad library), and
// loading goes on with the next plugin.

#include "tfd/PluginInterface.h"

#include <QJsonObject>
#include <QObject>
#include <QStringList>

#include <memory>
#include <vector>

class QPluginLoader;

namespace tfd {

struct TFHOST_EXPORT PluginSpec {
    enum class State { Found, Loaded, Initialized, Failed };
    QString file;
    QString id, name, version, compatVersion, description, category;
    QString dockArea;           // optional metadata: "left", "right" or "bottom" (the default)
    bool dockFront = false;     // optional metadata: the panel is the front tab of its area at first
    QStringList commands;       // metadata: the CLI commands it provides
    QStringList declaredKinds;  // metadata "kinds": the TF kinds it says it provides (read unloaded)
    struct Dependency {
        QString id, version;  // metadata "dependencies": [{"id": ..., "version": ...}]
    };
    std::vector<Dependency> dependencies;
    QStringList kinds;  // the TF kinds it registered in initialize(), unregistered at shutdown
    State state = State::Found;
    QString error;                         // why it failed, for the user
    TFDesignerPlugin* instance = nullptr;  // owned by its loader
    std::shared_ptr<QPluginLoader> loader;
};

class TFHOST_EXPORT PluginManager : public QObject {
    Q_OBJECT
public:
    explicit PluginManager(QObject* parent = nullptr);
    ~PluginManager() override;  // shuts plugins down

    // The bundled folder next to the executable (same relative place in the build and the install
    // tree), the folders of TFDESIGNER_PLUGIN_PATH (':'-separated), then the user's folder.
    static QStringList defaultSearchPaths();
    void setSearchPaths(const QStringList& paths) { m_paths = paths; }
    const QStringList& searchPaths() const { return m_paths; }

    void loadAll(PluginContext& context);
    void shutdownAll();

    const std::vector<PluginSpec>& plugins() const { return m_specs; }
    std::vector<const PluginSpec*> initialized() const;
    std::vector<const PluginSpec*> failed() const;

    // Checks a plugin's metadata (the object Qt stores for it) and returns the reason it is not
    // acceptable, or an empty string.
    static QString checkMetaData(const QJsonObject& qtMetaData, PluginSpec& spec);

    // Why the TF kind `kind` is not available, naming the plugin that declares it and what became
    // of it (failed, and why; loaded without registering it), or saying that none found declares
    // it; empty when the kind is registered.
    QString explainMissingKind(const QString& kind) const;

signals:
    void pluginFailed(const QString& file, const QString& reason);

private:
    struct Candidate;
    void load(Candidate& candidate, PluginContext& context);
    void fail(PluginSpec spec, const QString& reason);
    QStringList m_paths;
    std::vector<PluginSpec> m_specs;
};

}  // namespace tfd
