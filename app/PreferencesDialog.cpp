#include "PreferencesDialog.h"

#include "Translations.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QMessageBox>
#include <QSettings>

namespace tfd::app {

PreferencesDialog::PreferencesDialog(QWidget* parent) : QDialog(parent), m_language(new QComboBox(this)) {
    setWindowTitle(tr("Preferences"));
    auto* form = new QFormLayout(this);
    m_language->setObjectName(QStringLiteral("languageCombo"));
    m_language->addItem(tr("System default"), QStringLiteral("system"));
    m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
    m_language->addItem(QStringLiteral("Português (Brasil)"), QStringLiteral("pt_BR"));
    const int index = m_language->findData(Translations::configuredLanguage());
    m_language->setCurrentIndex(index < 0 ? 0 : index);
    form->addRow(tr("&Language:"), m_language);
    form->addRow(new QLabel(tr("A new language takes effect the next time TF Designer starts."), this));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

void PreferencesDialog::accept() {
    Translations::setConfiguredLanguage(m_language->currentData().toString());
    QDialog::accept();
}

}  // namespace tfd::app
