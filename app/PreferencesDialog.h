#pragma once
// Edit > Preferences: the interface language (system default, English, Brazilian Portuguese).

#include <QDialog>

class QComboBox;

namespace tfd::app {

class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    explicit PreferencesDialog(QWidget* parent = nullptr);
    void accept() override;

private:
    QComboBox* m_language;
};

}  // namespace tfd::app
