#pragma once
// Opening a headerless file: dimensions, type, byte order, header bytes and spacing, pre-filled
// from names such as engine_256x256x128_uint8.raw; the expected size is checked against the file
// as the user types, and Open stays disabled until they agree.

#include "tfd/VolumeIO.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace tfd::app {

class RawImportDialog : public QDialog {
    Q_OBJECT
public:
    explicit RawImportDialog(const QString& path, QWidget* parent = nullptr);

    RawParameters parameters() const;
    QString source() const { return parameters().toSource(m_path); }

private:
    void updateCheck();

    QString m_path;
    qint64 m_fileSize = 0;
    QSpinBox* m_dims[3] = {};
    QDoubleSpinBox* m_spacing[3] = {};
    QComboBox* m_type = nullptr;
    QComboBox* m_endian = nullptr;
    QSpinBox* m_header = nullptr;
    QCheckBox* m_fromEnd = nullptr;
    QLabel* m_check = nullptr;
    QPushButton* m_open = nullptr;
};

}  // namespace tfd::app
