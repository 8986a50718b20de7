// Under LANG=pt_BR.UTF-8 (set by ctest for this test) the main window comes up in Portuguese.
#include "MainWindow.h"
#include "Translations.h"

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
    }

    void englishWhenChosenInPreferences() {
        tfd::app::Translations::setConfiguredLanguage(QStringLiteral("en"));
        QCOMPARE(tfd::app::Translations::effectiveLocale().language(), QLocale::English);
        tfd::app::Translations::setConfiguredLanguage(QStringLiteral("system"));
    }
};

QTEST_MAIN(TestTranslations)
#include "test_translations.moc"
