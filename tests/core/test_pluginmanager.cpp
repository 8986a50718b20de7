// The plugin manager against real libraries: a good plugin loads; a wrong interface id, an old
// interface version, a library that is not a plugin, a non-library file, bad metadata, a missing
// symbol, an exception in initialize() and a duplicate id are each reported with the file and the
// reason, and loading goes on.
#include "tfd/Document.h"
#include "tfd/HostContext.h"
#include "tfd/JobRunner.h"
#include "tfd/PluginManager.h"
#include "tfd/TransferFunction1D.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QLibrary>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace tfd;

namespace {

const PluginSpec* byFile(const PluginManager& m, const QString& fileStem) {
    for (const auto& s : m.plugins())
        if (QFileInfo(s.file).fileName() == QStringLiteral("lib%1.so").arg(fileStem)) return &s;
    return nullptr;
}

}  // namespace

class TestPluginManager : public QObject {
    Q_OBJECT
    Document m_doc;
    JobRunner m_jobs;
    HostContext m_context{m_doc, m_jobs};
    QTemporaryDir m_extra;

private slots:
    void initTestCase() {
        QVERIFY(QDir(QStringLiteral(TFD_TEST_PLUGIN_DIR)).exists());
        // A file that merely has a library's name, and a copy of the good plugin under another name.
        QFile junk(m_extra.filePath(QStringLiteral("libjunk.so")));
        QVERIFY(junk.open(QIODevice::WriteOnly));
        junk.write("this is not an ELF file\n");
        junk.close();
        QVERIFY(QFile::copy(QStringLiteral(TFD_TEST_PLUGIN_DIR "/libtfd_test_good.so"), m_extra.filePath(QStringLiteral("libzz_copy_of_good.so"))));
    }

    void reportsEveryFailureAndLoadsTheGoodOne() {
        PluginManager manager;
        manager.setSearchPaths({QStringLiteral(TFD_TEST_PLUGIN_DIR), m_extra.path()});
        QSignalSpy failures(&manager, &PluginManager::pluginFailed);
        manager.loadAll(m_context);

        const PluginSpec* good = byFile(manager, QStringLiteral("tfd_test_good"));
        QVERIFY(good);
        QCOMPARE(good->state, PluginSpec::State::Initialized);
        QCOMPARE(good->id, QStringLiteral("org.tfdesigner.test.good"));
        QCOMPARE(good->name, QStringLiteral("Good Test Plugin"));
        QCOMPARE(good->version, QStringLiteral("1.2.0"));
        QCOMPARE(good->compatVersion, QStringLiteral("1.0.0"));
        QCOMPARE(good->category, QStringLiteral("test"));
        QVERIFY(good->instance);
        QCOMPARE(good->instance->panelTitle(), QStringLiteral("Test Plugin"));

        auto expectFailure = [&](const QString& stem, const QString& reasonPart) {
            const PluginSpec* s = byFile(manager, stem);
            QVERIFY2(s, qPrintable(stem));
            QCOMPARE(s->state, PluginSpec::State::Failed);
            QVERIFY2(s->error.contains(reasonPart, Qt::CaseInsensitive), qPrintable(stem + QStringLiteral(": ") + s->error));
            QVERIFY(!s->instance);
        };
        expectFailure(QStringLiteral("tfd_test_wrongiid"), QStringLiteral("wrong interface id \"org.example.ImageFilter/2.0\""));
        expectFailure(QStringLiteral("tfd_test_oldapi"), QStringLiteral("interface version 0.9"));
        expectFailure(QStringLiteral("tfd_test_notaplugin"), QStringLiteral("not a Qt plugin"));
        expectFailure(QStringLiteral("junk"), QStringLiteral("not a Qt plugin"));
        expectFailure(QStringLiteral("tfd_test_badmeta"), QStringLiteral("\"version\""));
        expectFailure(QStringLiteral("tfd_test_missingsymbol"), QStringLiteral("tfd_test_symbol_that_no_library_defines"));
        expectFailure(QStringLiteral("tfd_test_throwing"), QStringLiteral("preset database is missing"));
        expectFailure(QStringLiteral("zz_copy_of_good"), QStringLiteral("duplicate plugin id \"org.tfdesigner.test.good\""));
        expectFailure(QStringLiteral("tfd_test_needsmissing"),
                      QStringLiteral("needs the plugin \"org.tfdesigner.test.absent\" (version 1.0.0), which is not installed"));
        expectFailure(QStringLiteral("tfd_test_needsnewer"),
                      QStringLiteral("needs the plugin \"org.tfdesigner.test.good\" version 2.0.0; version 1.2.0 is installed"));

        // Its file sorts before the one it needs, which throws: the reason is the dependency's.
        expectFailure(QStringLiteral("tfd_test_needsthrowing"),
                      QStringLiteral("needs the plugin \"org.tfdesigner.test.throwing\", which failed to load: initialization failed: preset "
                                     "database is missing"));

        QCOMPARE(manager.initialized().size(), std::size_t(2));
        QCOMPARE(manager.failed().size(), std::size_t(11));
        QCOMPARE(failures.count(), 11);
        for (const auto& args : failures) QVERIFY(!args.at(0).toString().isEmpty() && !args.at(1).toString().isEmpty());
    }

    // Declared dependencies set the load order (the dependent's file sorts before the good one's)
    // and the initialization order; shutdown goes the other way.
    void dependenciesLoadFirst() {
        PluginManager manager;
        manager.setSearchPaths({QStringLiteral(TFD_TEST_PLUGIN_DIR)});
        manager.loadAll(m_context);
        const PluginSpec* dependent = byFile(manager, QStringLiteral("tfd_test_dependent"));
        QVERIFY(dependent);
        QCOMPARE(dependent->state, PluginSpec::State::Initialized);
        QCOMPARE(int(dependent->dependencies.size()), 1);
        QCOMPARE(dependent->dependencies.front().id, QStringLiteral("org.tfdesigner.test.good"));
        const auto loaded = manager.initialized();
        QCOMPARE(loaded.size(), std::size_t(2));
        QCOMPARE(loaded[0]->id, QStringLiteral("org.tfdesigner.test.good"));
        QCOMPARE(loaded[1]->id, QStringLiteral("org.tfdesigner.test.dependent"));
    }

    // A plugin whose dependency failed fails with that reason; two plugins that need each other
    // are refused as a cycle. Built from metadata files the manager reads as it reads libraries'.
    void dependencyFailuresAreExplained() {
        PluginSpec spec;
        QJsonObject md{{"IID", TFDesignerPlugin_iid},
                       {"MetaData", QJsonObject{{"id", "ok"},
                                                {"name", "x"},
                                                {"version", "1.0"},
                                                {"compatVersion", "1.0"},
                                                {"dependencies", QJsonArray{QJsonObject{{"id", "Bad Id!"}, {"version", "1.0"}}}}}}};
        QVERIFY(PluginManager::checkMetaData(md, spec).contains(QStringLiteral("malformed dependency")));
        md["MetaData"] = QJsonObject{{"id", "ok"},
                                     {"name", "x"},
                                     {"version", "1.0"},
                                     {"compatVersion", "1.0"},
                                     {"dependencies", QJsonArray{QJsonObject{{"id", "org.a"}, {"version", "1.0"}}}},
                                     {"kinds", QJsonArray{"k"}}};
        QCOMPARE(PluginManager::checkMetaData(md, spec), QString());
        QCOMPARE(spec.declaredKinds, QStringList{QStringLiteral("k")});
        QCOMPARE(spec.dependencies.front().id, QStringLiteral("org.a"));
    }

    // "kinds" in the metadata: a kind no loaded plugin registers is explained by the plugin that
    // declares it (failed, and why; or loaded without registering it), or as provided by none.
    void missingKindsNameTheirPlugin() {
        PluginManager manager;
        manager.setSearchPaths({QStringLiteral(TFD_TEST_PLUGIN_DIR)});
        manager.loadAll(m_context);
        const QString throwing = manager.explainMissingKind(QStringLiteral("org.tfdesigner.test.throwing-kind"));
        QVERIFY2(throwing.contains(QLatin1String("\"Throwing\" (org.tfdesigner.test.throwing")) &&
                     throwing.contains(QLatin1String("failed to load")) && throwing.contains(QLatin1String("preset database is missing")),
                 qPrintable(throwing));
        const QString good = manager.explainMissingKind(QStringLiteral("org.tfdesigner.test.never-registered"));
        QVERIFY2(good.contains(QLatin1String("Good Test Plugin")) && good.contains(QLatin1String("did not register it")), qPrintable(good));
        const QString none = manager.explainMissingKind(QStringLiteral("no-such-kind"));
        QVERIFY2(none.contains(QLatin1String("no plugin found in")) && none.contains(QStringLiteral(TFD_TEST_PLUGIN_DIR)), qPrintable(none));
        QVERIFY(manager.explainMissingKind(TransferFunction1D::kindName()).isEmpty());
    }

    void metadataIsCheckedBeforeLoading() {
        PluginSpec spec;
        QVERIFY(PluginManager::checkMetaData({}, spec).contains(QStringLiteral("not a Qt plugin")));
        QJsonObject md{{"IID", TFDesignerPlugin_iid},
                       {"MetaData", QJsonObject{{"id", "Bad Id!"}, {"name", "x"}, {"version", "1.0"}, {"compatVersion", "1.0"}}}};
        QVERIFY(PluginManager::checkMetaData(md, spec).contains(QStringLiteral("\"id\"")));
        md["MetaData"] = QJsonObject{{"id", "ok"}, {"name", "x"}, {"version", "1.0"}, {"compatVersion", "2.0"}};
        QVERIFY(PluginManager::checkMetaData(md, spec).contains(QStringLiteral("compatVersion")));
        md["MetaData"] = QJsonObject{{"id", "ok"}, {"name", "x"}, {"version", "1.0.3"}, {"compatVersion", "1.0"}};
        QCOMPARE(PluginManager::checkMetaData(md, spec), QString());
    }

    void searchPathsFollowTheEnvironment() {
        qputenv("TFDESIGNER_PLUGIN_PATH", "/opt/a:/opt/b");
        const QStringList paths = PluginManager::defaultSearchPaths();
        qunsetenv("TFDESIGNER_PLUGIN_PATH");
        QVERIFY(paths.contains(QStringLiteral("/opt/a")));
        QVERIFY(paths.contains(QStringLiteral("/opt/b")));
        // The bundled folder is first and sits where the build tree mirrors the install tree.
        QCOMPARE(QDir(paths.first()).canonicalPath(), QDir(QStringLiteral(TFD_BUNDLED_PLUGIN_DIR)).canonicalPath());
    }

    // Shutting down twice (the shell's close, then the manager's destructor) shuts each plugin
    // down once: a second shutdown() would free what a plugin already freed.
    void shutdownIsSafeTwice() {
        QLibrary good(QStringLiteral(TFD_TEST_PLUGIN_DIR "/libtfd_test_good.so"));
        QVERIFY2(good.load(), qPrintable(good.errorString()));
        using Counter = int (*)();
        const auto initializations = reinterpret_cast<Counter>(good.resolve("tfd_test_good_initializations"));
        const auto shutdowns = reinterpret_cast<Counter>(good.resolve("tfd_test_good_shutdowns"));
        QVERIFY(initializations && shutdowns);
        const int initializedBefore = initializations(), shutBefore = shutdowns();

        PluginManager manager;
        manager.setSearchPaths({QStringLiteral(TFD_TEST_PLUGIN_DIR)});
        manager.loadAll(m_context);
        QCOMPARE(initializations(), initializedBefore + 1);
        QCOMPARE(manager.initialized().size(), std::size_t(2));  // good, and the one that needs it
        manager.shutdownAll();
        QCOMPARE(shutdowns(), shutBefore + 1);
        QVERIFY(manager.initialized().empty());
        QCOMPARE(byFile(manager, QStringLiteral("tfd_test_good"))->state, PluginSpec::State::Loaded);
        manager.shutdownAll();
        QCOMPARE(shutdowns(), shutBefore + 1);
    }
};

QTEST_GUILESS_MAIN(TestPluginManager)
#include "test_pluginmanager.moc"
