#include "Translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QSettings>
#include <QTranslator>

namespace tfd::app {

namespace {
const QString kLanguageKey = QStringLiteral("ui/language");
}

QString Translations::configuredLanguage() { return QSettings().value(kLanguageKey, QStringLiteral("system")).toString(); }

void Translations::setConfiguredLanguage(const QString& language) { QSettings().setValue(kLanguageKey, language); }

QLocale Translations::effectiveLocale() {
    const QString language = configuredLanguage();
    return language == QLatin1String("system") ? QLocale::system() : QLocale(language);
}

QString Translations::install(QCoreApplication& app) {
    const QLocale locale = effectiveLocale();
    QLocale::setDefault(locale);
    auto* qt = new QTranslator(&app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        app.installTranslator(qt);
    auto* own = new QTranslator(&app);
    if (own->load(locale, QStringLiteral("tfdesigner"), QStringLiteral("_"), QStringLiteral(":/i18n"))) {
        app.installTranslator(own);
        return own->language();
    }
    return QStringLiteral("en");
}

}  // namespace tfd::app
