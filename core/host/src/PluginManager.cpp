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
    for (const QJsonValue& c : md.value(QStringLiteral("commands")).toArray()) spec.commands << c.toString();
    static const QRegularExpression idRe(QStringLiteral("^[a-z0-9][a-z0-9._-]*$"));
    if (!idRe.match(spec.id).hasMatch()) return tr("metadata has a missing or malformed \"id\" (\"%1\")").arg(spec.id);
    if (spec.name.isEmpty()) return tr("metadata has no \"name\"");
    if (!isVersion(spec.version)) return tr("metadata has a missing or malformed \"version\" (\"%1\")").arg(spec.version);
    if (!isVersion(spec.compatVersion)) return tr("metadata has a missing or malformed \"compatVersion\" (\"%1\")").arg(spec.compatVersion);
    if (compareVersions(spec.compatVersion, spec.version) > 0)
        return tr("\"compatVersion\" %1 is newer than \"version\" %2").arg(spec.compatVersion, spec.version);
    return {};
}

void PluginManager::loadAll(PluginContext& context) {
    for (const QString& dir : std::as_const(m_paths)) {
        const QFileInfoList files = QDir(dir).entryInfoList({QStringLiteral("*.so")}, QDir::Files, QDir::Name);
        for (const QFileInfo& f : files) loadOne(f.absoluteFilePath(), context);
    }
}

void PluginManager::loadOne(const QString& file, PluginContext& context) {
    PluginSpec spec;
    spec.file = file;
    auto fail = [&](const QString& reason) {
        spec.state = PluginSpec::State::Failed;
        spec.error = reason;
        spec.instance = nullptr;
        if (spec.loader && spec.loader->isLoaded()) spec.loader->unload();
        emit pluginFailed(file, reason);
        m_specs.push_back(std::move(spec));
    };
    auto loader = std::make_shared<QPluginLoader>(file);
    // Resolve every symbol at load time: a missing one is reported now, not as a crash later.
    loader->setLoadHints(QLibrary::ResolveAllSymbolsHint);
    if (QString why = checkMetaData(loader->metaData(), spec); !why.isEmpty()) return fail(why);
    for (const auto& other : m_specs)
        if (other.state != PluginSpec::State::Failed && other.id == spec.id)
            return fail(tr("duplicate plugin id \"%1\" (already loaded from %2)").arg(spec.id, other.file));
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
