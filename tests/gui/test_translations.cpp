// Under LANG=pt_BR.UTF-8 (set by ctest for this test) the main window comes up in Portuguese.
#include "MainWindow.h"
#include "Translations.h"

#include "tfd/Classification.h"
#include "tfd/Translate.h"

#include <QApplication>
#include <QMenuBar>
#include <QTest>

class TestTranslations : public QObject {
    Q_OBJECT
private slots:
    void menusArePortuguese() {
        QCOMPARE(QLocale::system().name(), QStringLiteral("pt_BR"));
        QCOMPARE(tfd::app::Translations::install(*qApp), QStringLiteral("pt_BR"));
        tfd::app::MainWindow w;
        QStringList titles;
        for (QAction* a : w.menuBar()->actions()) titles << a->text();
        QCOMPARE(titles, (QStringList{QStringLiteral("&Arquivo"), QStringLiteral("&Editar"), QStringLiteral("E&xibir"), QStringLiteral("&Plugins"),
                                      QStringLiteral("Aj&uda")}));
        // Plural forms and arguments translate too.
        QCOMPARE(QCoreApplication::translate("tfd::app::MainWindow", "Opened %1").arg(QStringLiteral("x")), QStringLiteral("Aberto: x"));
        // Messages of code outside classes, which lupdate files under the enclosing scope: the
        // core's (a free helper's message in namespace tfd) and the DICOM importer's (members and
        // free functions of tfd::dicom). Every message being translated is test_translations_complete.
        QCOMPARE(tfd::Classification::kindName(tfd::Classification::Kind::Table2D), QStringLiteral("tabela 2D"));
        QCOMPARE(tfd::translateFirst({"tfd::Classification", "tfd"}, "its %1 axis has an empty range").arg(QStringLiteral("y")),
                 QStringLiteral("seu eixo y tem um intervalo vazio"));
        QCOMPARE(tfd::translateFirst({"tfd::dicom::Importer", "tfd::dicom", "tfd::dicom::internal"}, "trigger time %1 ms").arg(400),
                 QStringLiteral("tempo de disparo 400 ms"));
        QCOMPARE(tfd::translateFirst({"tfd::dicom::Importer", "tfd::dicom"}, " through %n directory file(s)", nullptr, 2),
                 QStringLiteral(" por 2 arquivos de diretório"));
    }

    void englishWhenChosenInPreferences() {
        tfd::app::Translations::setConfiguredLanguage(QStringLiteral("en"));
        QCOMPARE(tfd::app::Translations::effectiveLocale().language(), QLocale::English);
        tfd::app::Translations::setConfiguredLanguage(QStringLiteral("system"));
    }
};

QTEST_MAIN(TestTranslations)
#include "test_translations.moc"
