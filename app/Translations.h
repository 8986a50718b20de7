#pragma once
// Loads the interface translations: Qt's own and the application's (embedded .qm files), for the
// language chosen in the preferences or, by default, the system locale.

#include <QLocale>
#include <QString>

class QCoreApplication;

namespace tfd::app {

struct Translations {
    static QString configuredLanguage();  // "system", "en" or "pt_BR"
    static void setConfiguredLanguage(const QString& language);
    static QLocale effectiveLocale();
    // Installs translators on the application; returns the language actually loaded ("en" when
    // no translation matched).
    static QString install(QCoreApplication& app);
};

}  // namespace tfd::app
