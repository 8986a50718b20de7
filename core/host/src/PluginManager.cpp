#include "tfd/PluginManager.h"
#include "tfd/TransferFunction.h"
#include "tfd/Version.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QPluginLoader>
#include <QRegularExpression>
#include <QStandardPaths>

#include <exception>

namespace tfd {

namespace {

bool isVersion(const QString& v) {
    static const QRegularExpression re(QStringLiteral("^\\d+(\\.\\d+){0,2}$"));
    return re.match(v).hasMatch();
}

int compareVersions(const QString& a, const QString& b) {
    const QStringList x = a.split('.'), y = b.split('.');
    for (int i = 0; i < 3; ++i) {
        const int xi = i < x.size() ? x[i].toInt() : 0, yi = i < y.size() ? y[i].toInt() : 0;
        if (xi != yi) return xi < yi ? -1 : 1;
    }
    return 0;
}

}  // namespace

PluginManager::PluginManager(QObject* parent) : QObject(parent) { m_paths = defaultSearchPaths(); }

PluginManager::~PluginManager() { shutdownAll(); }

QStringList PluginManager::defaultSearchPaths() {
    QStringList paths;
    const QString appDir = QCoreApplication::applicationDirPath();
    if (!appDir.isEmpty()) paths << QDir::cleanPath(appDir + QStringLiteral("/" TFD_BIN_TO_PLUGIN_DIR));
    const QString env = qEnvironmentVariable("TFDESIGNER_PLUGIN_PATH");
    for (const QString& p : env.split(QLatin1Char(':'), Qt::SkipEmptyParts)) paths << QDir::cleanPath(p);
    const QString user = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
    if (!user.isEmpty()) paths << user + QStringLiteral("/tfdesigner/plugins");
    paths.removeDuplicates();
    return paths;
}

QString PluginManager::checkMetaData(const QJsonObject& qt, PluginSpec& spec) {
    if (qt.isEmpty()) return tr("not a Qt plugin (no plugin metadata found)");
    const QString iid = qt.value(QStringLiteral("IID")).toString();
    if (iid != QLatin1String(TFDesignerPlugin_iid)) {
        const QString prefix = QStringLiteral("org.tfdesigner.TFDesignerPlugin/");
        if (iid.startsWith(prefix))
            return tr("built for plugin interface version %1, but this application provides %2")
                .arg(iid.mid(prefix.size()), QStringLiteral("%1.%2").arg(kPluginApiMajor).arg(kPluginApiMinor));
        return tr("wrong interface id \"%1\" (expected \"%2\")").arg(iid, QLatin1String(TFDesignerPlugin_iid));
    }
    const QJsonObject md = qt.value(QStringLiteral("MetaData")).toObject();
    spec.id = md.value(QStringLiteral("id")).toString();
    spec.name = md.value(QStringLiteral("name")).toString();
    spec.version = md.value(QStringLiteral("version")).toString();
    spec.compatVersion = md.value(QStringLiteral("compatVersion")).toString();
    spec.description = md.value(QStringLiteral("description")).toString();
    spec.category = md.value(QStringLiteral("category")).toString();
    spec.dockArea = md.value(QStringLiteral("dockArea")).toString();
    spec.dockFront = md.value(QStringLiteral("dockFront")).toBool(false);
    for (const auto& c : md.value(QStringLiteral("commands")).toArray()) spec.commands << c.toString();
    for (const auto& k : md.value(QStringLiteral("kinds")).toArray()) spec.declaredKinds << k.toString();
    spec.dependencies.clear();
    for (const auto& d : md.value(QStringLiteral("dependencies")).toArray())
        spec.dependencies.push_back({d.toObject().value(QStringLiteral("id")).toString(), d.toObject().value(QStringLiteral("version")).toString()});
    static const QRegularExpression idRe(QStringLiteral("^[a-z0-9][a-z0-9._-]*$"));
    if (!idRe.match(spec.id).hasMatch()) return tr("metadata has a missing or malformed \"id\" (\"%1\")").arg(spec.id);
    if (spec.name.isEmpty()) return tr("metadata has no \"name\"");
    if (!isVersion(spec.version)) return tr("metadata has a missing or malformed \"version\" (\"%1\")").arg(spec.version);
    if (!isVersion(spec.compatVersion)) return tr("metadata has a missing or malformed \"compatVersion\" (\"%1\")").arg(spec.compatVersion);
    if (compareVersions(spec.compatVersion, spec.version) > 0)
        return tr("\"compatVersion\" %1 is newer than \"version\" %2").arg(spec.compatVersion, spec.version);
    for (const auto& d : spec.dependencies)
        if (!idRe.match(d.id).hasMatch() || !isVersion(d.version))
            return tr("metadata has a malformed dependency (\"%1\" version \"%2\"): each needs an \"id\" and a \"version\"").arg(d.id, d.version);
    for (const QString& k : std::as_const(spec.declaredKinds))
        if (k.isEmpty()) return tr("metadata \"kinds\" holds an empty name");
    return {};
}

struct PluginManager::Candidate {
    PluginSpec spec;
    std::shared_ptr<QPluginLoader> loader;
    QString error;  // set once it cannot be loaded
    bool done = false;
};

void PluginManager::fail(PluginSpec spec, const QString& reason) {
    spec.state = PluginSpec::State::Failed;
    spec.error = reason;
    spec.instance = nullptr;
    if (spec.loader && spec.loader->isLoaded()) spec.loader->unload();
    emit pluginFailed(spec.file, reason);
    m_specs.push_back(std::move(spec));
}

void PluginManager::loadAll(PluginContext& context) {
    // Every library's metadata first, read without loading it.
    std::vector<Candidate> found;
    for (const QString& dir : std::as_const(m_paths)) {
        const QFileInfoList files = QDir(dir).entryInfoList({QStringLiteral("*.so")}, QDir::Files, QDir::Name);
        for (const QFileInfo& f : files) {
            Candidate c;
            c.spec.file = f.absoluteFilePath();
            c.loader = std::make_shared<QPluginLoader>(c.spec.file);
            // Resolve every symbol at load time: a missing one is reported now, not as a crash later.
            c.loader->setLoadHints(QLibrary::ResolveAllSymbolsHint);
            c.error = checkMetaData(c.loader->metaData(), c.spec);
            auto sameId = [&](const PluginSpec& other) { return other.state != PluginSpec::State::Failed && other.id == c.spec.id; };
            for (const auto& other : found)
                if (c.error.isEmpty() && other.error.isEmpty() && other.spec.id == c.spec.id)
                    c.error = tr("duplicate plugin id \"%1\" (already loaded from %2)").arg(c.spec.id, other.spec.file);
            for (const auto& other : m_specs)
                if (c.error.isEmpty() && sameId(other))
                    c.error = tr("duplicate plugin id \"%1\" (already loaded from %2)").arg(c.spec.id, other.file);
            found.push_back(std::move(c));
        }
    }
    // A dependency not settled yet (once a candidate is settled its spec lives in m_specs).
    auto pendingById = [&](const QString& id) -> const Candidate* {
        for (const auto& c : found)
            if (!c.done && c.error.isEmpty() && c.spec.id == id) return &c;
        return nullptr;
    };
    // Then in dependency order: a pass loads each plugin whose dependencies are all initialized,
    // and fails each whose dependency is missing, too old or new, or failed; what a pass cannot
    // settle waits on itself (a cycle).
    for (bool progress = true; progress;) {
        progress = false;
        for (auto& c : found) {
            if (c.done) continue;
            QString why = c.error;
            bool ready = true;
            for (const auto& d : c.spec.dependencies) {
                if (!why.isEmpty()) break;
                const PluginSpec *loaded = nullptr, *failed = nullptr;
                for (const auto& s : m_specs) {
                    if (s.id != d.id) continue;
                    if (s.state == PluginSpec::State::Initialized) loaded = &s;
                    if (s.state == PluginSpec::State::Failed && !failed) failed = &s;
                }
                const Candidate* pending = loaded ? nullptr : pendingById(d.id);
                const PluginSpec* provider = loaded ? loaded : pending ? &pending->spec : failed;
                if (!provider) {
                    why = tr("needs the plugin \"%1\" (version %2), which is not installed").arg(d.id, d.version);
                } else if (compareVersions(d.version, provider->version) > 0 || compareVersions(d.version, provider->compatVersion) < 0) {
                    why = tr("needs the plugin \"%1\" version %2; version %3 is installed (compatible back to %4)")
                              .arg(d.id, d.version, provider->version, provider->compatVersion);
                } else if (!loaded && pending) {
                    ready = false;
                } else if (!loaded) {
                    why = tr("needs the plugin \"%1\", which failed to load: %2").arg(d.id, failed->error);
                }
            }
            if (!why.isEmpty()) {
                c.done = progress = true;
                fail(std::move(c.spec), why);
            } else if (ready) {
                c.done = progress = true;
                load(c, context);
            }
        }
    }
    for (auto& c : found) {
        if (c.done) continue;
        QStringList needs;
        for (const auto& d : c.spec.dependencies) needs << d.id;
        fail(std::move(c.spec), tr("its dependencies form a cycle (it needs %1, which need it in turn)").arg(needs.join(QStringLiteral(", "))));
    }
}

void PluginManager::load(Candidate& candidate, PluginContext& context) {
    PluginSpec spec = std::move(candidate.spec);
    auto loader = candidate.loader;
    auto fail = [&](const QString& reason) {
        spec.loader = loader;
        this->fail(std::move(spec), reason);
    };
    spec.loader = loader;
    QObject* root = loader->instance();
    if (!root) return fail(tr("cannot be loaded: %1").arg(loader->errorString()));
    spec.instance = qobject_cast<TFDesignerPlugin*>(root);
    if (!spec.instance) return fail(tr("its root object does not implement the TF Designer plugin interface"));
    spec.state = PluginSpec::State::Loaded;
    // The kinds it registers are its own: they go when it goes (their factories are its code).
    const QStringList kindsBefore = TransferFunction::registeredKinds();
    auto registeredSince = [&] {
        QStringList added;
        for (const QString& k : TransferFunction::registeredKinds())
            if (!kindsBefore.contains(k)) added << k;
        return added;
    };
    auto dropKinds = [&] {
        for (const QString& k : registeredSince()) TransferFunction::unregisterKind(k);
    };
    try {
        spec.instance->initialize(context);
    } catch (const std::exception& e) {
        dropKinds();
        return fail(tr("initialization failed: %1").arg(QString::fromUtf8(e.what())));
    } catch (...) {
        dropKinds();
        return fail(tr("initialization failed with an unknown exception"));
    }
    spec.kinds = registeredSince();
    spec.state = PluginSpec::State::Initialized;
    m_specs.push_back(std::move(spec));
}

void PluginManager::shutdownAll() {
    for (auto it = m_specs.rbegin(); it != m_specs.rend(); ++it) {
        if (it->state != PluginSpec::State::Initialized) continue;
        try {
            it->instance->shutdown();
        } catch (...) {
            // A plugin failing on the way out must not stop the others from shutting down.
        }
        for (const QString& k : std::as_const(it->kinds)) TransferFunction::unregisterKind(k);
        it->state = PluginSpec::State::Loaded;
    }
}

QString PluginManager::explainMissingKind(const QString& kind) const {
    if (TransferFunction::isKindRegistered(kind)) return {};
    for (const auto& s : m_specs) {
        if (!s.declaredKinds.contains(kind)) continue;
        const QString plugin = tr("\"%1\" (%2, %3)").arg(s.name, s.id, s.file);
        if (s.state == PluginSpec::State::Failed)
            return tr("The transfer function kind \"%1\" is provided by the plugin %2, which failed to load: %3").arg(kind, plugin, s.error);
        return tr("The transfer function kind \"%1\" is declared by the plugin %2, which is loaded but did not register it.").arg(kind, plugin);
    }
    return tr("The transfer function kind \"%1\" is provided by no plugin found in %2.").arg(kind, m_paths.join(QStringLiteral(", ")));
}

std::vector<const PluginSpec*> PluginManager::initialized() const {
    std::vector<const PluginSpec*> out;
    for (const auto& s : m_specs)
        if (s.state == PluginSpec::State::Initialized) out.push_back(&s);
    return out;
}

std::vector<const PluginSpec*> PluginManager::failed() const {
    std::vector<const PluginSpec*> out;
    for (const auto& s : m_specs)
        if (s.state == PluginSpec::State::Failed) out.push_back(&s);
    return out;
}

}  // namespace tfd
